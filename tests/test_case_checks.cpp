// The checks the steady, linear and algebraic commands make before any work, as public entry
// points (the case-reader fuzz target calls them): the cases' own files pass; a bad file
// throws InputError with the file, line, key, value and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "algebraic_command.hpp"
#include "linear_command.hpp"
#include "run_command.hpp"
#include "segwave/core/error.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path source_dir(SEGWAVE_SOURCE_DIR);

template <class Check>
std::string message_of(Check check, const fs::path& file) {
  try {
    check(file);
  } catch (const segwave::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseChecks, TheCasesFilesPass) {
  EXPECT_NO_THROW(segwave::app::check_steady_case(source_dir / "cases/naca0012_steady/input.toml"));
  EXPECT_NO_THROW(segwave::app::check_linear_case(source_dir / "cases/linear_reference/duncan_naca0012.toml"));
  EXPECT_NO_THROW(segwave::app::check_algebraic_case(source_dir / "cases/algebraic_transition/input.toml"));
}

TEST(CaseChecks, ABadFileIsAnInputErrorNamingLineKeyAndValue) {
  const fs::path bad = source_dir / "tests/bad_input";
  const fs::path steady = bad / "steady/alpha_nan.toml", linear = bad / "linear/alpha_60.toml",
                 algebraic = bad / "algebraic/ni_1.toml";
  EXPECT_NE(message_of(segwave::app::check_steady_case, steady)
                .find(steady.string() + ":8: body.alpha_deg = nan: must be a finite number in (-90, 90)"),
            std::string::npos);
  EXPECT_NE(message_of(segwave::app::check_linear_case, linear)
                .find(linear.string() + ":9: body.alpha_deg = 60: must be in (-45, 45)"),
            std::string::npos);
  EXPECT_NE(message_of(segwave::app::check_algebraic_case, algebraic)
                .find(algebraic.string() + ":10: mesh.ni = 1: must be in [2, 1048576]"),
            std::string::npos);
}
