// What a user of the program notices first: --version, the usage line naming the program,
// the progress display of long grid generations and the generator's progress hook.
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string_view>

#include "commands.hpp"
#include "grid_generation.hpp"
#include "grid_input.hpp"
#include "progress_line.hpp"
#include "segwave_version.hpp"

using namespace segwave;
namespace fs = std::filesystem;

namespace {

// "segwave X.Y.Z", optionally " (git <12 hex digits>[-dirty])", then a newline. (Checked by
// hand: GCC 12's std::regex trips -Wmaybe-uninitialized in the sanitizer build.)
bool is_version_line(std::string_view s) {
  const auto digits = [&s](std::size_t min, bool hex) {
    std::size_t n = 0;
    while (n < s.size() && (hex ? std::isxdigit(static_cast<unsigned char>(s[n])) && !std::isupper(static_cast<unsigned char>(s[n]))
                                : std::isdigit(static_cast<unsigned char>(s[n]))))
      ++n;
    s.remove_prefix(n);
    return n >= min;
  };
  const auto literal = [&s](std::string_view t) {
    if (s.substr(0, t.size()) != t) return false;
    s.remove_prefix(t.size());
    return true;
  };
  if (!(literal("segwave ") && digits(1, false) && literal(".") && digits(1, false) && literal(".") && digits(1, false)))
    return false;
  if (literal(" (git ")) {
    const std::size_t before = s.size();
    if (!digits(12, true) || before - s.size() != 12) return false;
    literal("-dirty");
    if (!literal(")")) return false;
  }
  return s == "\n";
}

}  // namespace

TEST(Program, VersionIsTheProjectVersionAndTheCommit) {
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"--version"}, out, err), 0) << err.str();
  EXPECT_EQ(out.str(), app::version_string() + "\n");
  EXPECT_TRUE(is_version_line(out.str())) << out.str();
  EXPECT_EQ(out.str().substr(0, 8 + std::string(app::version).size()), std::string("segwave ") + app::version);
  EXPECT_TRUE(err.str().empty());
}

TEST(Program, UsageLinesNameTheProgram) {
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"--help"}, out, err), 0);
  EXPECT_NE(out.str().find("Usage: segwave [OPTIONS] SUBCOMMAND\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("--version"), std::string::npos);
  std::ostringstream sub_out;
  ASSERT_EQ(app::run_segwave({"grid", "--help"}, sub_out, err), 0);
  EXPECT_NE(sub_out.str().find("Usage: segwave grid [OPTIONS]"), std::string::npos) << sub_out.str();
  std::ostringstream none_out, none_err;
  EXPECT_EQ(app::run_segwave({}, none_out, none_err), 2);
  EXPECT_NE(none_err.str().find("Run 'segwave --help'"), std::string::npos);
}

// No delay, no interval: every update draws; a log line erases the display and redraws it.
TEST(ProgressLine, DrawsInPlaceAndKeepsALogAboveIt) {
  std::ostringstream display, log;
  {
    app::ProgressLine line(display, 0.0, 0.0);
    std::ostream& l = line.log(log);
    line.update("step 1");
    l << "record 1\n";
    line.update("step 22");
    line.update("step 3", true);
    line.finish();
    l << "after\n";  // nothing shown any more: nothing to erase
  }
  EXPECT_EQ(log.str(), "record 1\nafter\n");
  EXPECT_EQ(display.str(),
            "\rstep 1"               // drawn
            "\r      \r\rstep 1"     // erased for the log line, redrawn after it
            "\r      \r\rstep 22"    // replaced
            "\r       \r\rstep 3"    // forced final state
            "\n");
}

TEST(ProgressLine, ShortWorkPrintsNothing) {
  std::ostringstream display, log;
  {
    app::ProgressLine line(display);  // 1 s delay
    line.log(log) << "record\n";
    line.update("step 1");
    line.update("step 2", true);  // forcing draws only what was shown before
  }
  EXPECT_EQ(display.str(), "");
  EXPECT_EQ(log.str(), "record\n");
}

TEST(GenerationProgress, HookSeesEveryIterationRecord) {
  grid::GeneratedGrid g =
      app::prepare_grid(app::read_grid_input(fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml"));
  std::vector<grid::IterationRecord> seen;
  grid::GenerationOptions o;
  o.progress = [&seen](const grid::IterationRecord& r) { seen.push_back(r); };
  const grid::GenerationResult& r = app::generate_grid(g, o);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(seen.size(), r.history.size());
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].iteration, static_cast<int>(k) + 1);
    EXPECT_EQ(seen[k].max_change, r.history[k].max_change);
  }
  // An exception from the hook ends the generation and reaches the caller.
  grid::GeneratedGrid h =
      app::prepare_grid(app::read_grid_input(fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml"));
  o.progress = [](const grid::IterationRecord& rec) {
    if (rec.iteration == 2) throw std::runtime_error("stop");
  };
  EXPECT_THROW(app::generate_grid(h, o), std::runtime_error);
}
