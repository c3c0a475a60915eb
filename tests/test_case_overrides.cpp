// `segwave run CASE --set key=value`: overrides checked as the file is, the run they give
// identical to the run of the edited file, and the effective case written to the output
// (case.toml) repeating the run by itself.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace fs = std::filesystem;
namespace app = segwave::app;

namespace {

const fs::path naca_case = fs::path(SEGWAVE_SOURCE_DIR) / "cases/naca0012_steady/input.toml";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "case_overrides" / name;
  fs::remove_all(dir);
  return dir;
}

struct Outcome {
  int rc = -1;
  std::string out, err;
  nlohmann::json summary;
};

Outcome run(std::vector<std::string> args) {
  Outcome r;
  std::ostringstream out, err;
  r.rc = app::run_segwave(args, out, err);
  r.out = out.str();
  r.err = err.str();
  const auto at = std::find(args.begin(), args.end(), "--out");
  if (r.rc == 0 && at != args.end()) std::ifstream(fs::path(*(at + 1)) / "summary.json") >> r.summary;
  return r;
}

// The NACA 0012 case cut down to a small O-grid (a fast run).
const std::vector<std::string> small{"--set", "body.points=64", "--set", "grid.radial_points=41"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(CaseOverrides, AnOverrideRunsAsTheEditedFileAndCaseTomlRepeatsTheRun) {
  const fs::path dir = fresh_dir("naca");
  // The same case edited as text: the file the overrides describe.
  std::ifstream in(naca_case);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"points", "64"}, {"radial_points", "41"},
                                   {"speed", "2.5"}, {"alpha_deg", "3.0"}}) {
    const auto a = text.find("\n" + key + " = ");
    ASSERT_NE(a, std::string::npos) << key;
    text.replace(a + 1, text.find('\n', a + 1) - a - 1, key + " = " + value);
  }
  fs::create_directories(dir);
  std::ofstream(dir / "edited.toml") << text;

  const Outcome set = run(with({"run", naca_case.string(), "--out", (dir / "set").string(), "--set", "stream.speed=2.5",
                            "--set", "body.alpha_deg=3.0"},
                           small));
  ASSERT_EQ(set.rc, 0) << set.err;
  const Outcome edited = run({"run", (dir / "edited.toml").string(), "--out", (dir / "edited").string()});
  ASSERT_EQ(edited.rc, 0) << edited.err;
  EXPECT_NE(set.out.find("effective case"), std::string::npos) << set.out;
  EXPECT_NE(set.out.find("--set stream.speed=2.5"), std::string::npos) << set.out;
  for (const char* key : {"lift_coefficient", "drag_coefficient", "circulation"})
    EXPECT_EQ(set.summary[key].get<double>(), edited.summary[key].get<double>()) << key;

  // The circulation is linear in the speed (the lift coefficient is not changed by it).
  const Outcome unit = run(with({"run", naca_case.string(), "--out", (dir / "unit").string(), "--set",
                             "body.alpha_deg=3.0"},
                            small));
  ASSERT_EQ(unit.rc, 0) << unit.err;
  EXPECT_NEAR(set.summary["circulation"].get<double>() / unit.summary["circulation"].get<double>(), 2.5, 1e-10);
  EXPECT_NEAR(set.summary["lift_coefficient"].get<double>(), unit.summary["lift_coefficient"].get<double>(), 1e-10);

  // The output's case.toml is the effective case: it runs from there to the same figures.
  ASSERT_TRUE(fs::exists(dir / "set" / "case.toml"));
  const Outcome again = run({"run", (dir / "set" / "case.toml").string(), "--out", (dir / "again").string()});
  ASSERT_EQ(again.rc, 0) << again.err;
  for (const char* key : {"lift_coefficient", "drag_coefficient", "circulation"})
    EXPECT_EQ(again.summary[key].get<double>(), set.summary[key].get<double>()) << key;
}

TEST(CaseOverrides, BadOverridesAreCheckedAsTheFileIsAndWriteNothing) {
  const fs::path dir = fresh_dir("bad");
  struct Bad {
    std::string set, expected;
  };
  const std::vector<Bad> cases{
      {"stream.speed=\"fast\"", "--set:1: stream.speed = \"fast\": expected a number in [-1000, 1000], found a string"},
      {"stream.sped=1", "--set:1: stream.sped = 1: unknown key (allowed in [stream]: speed)"},
      {"stream.speed=", "--set"},
      {"body.digits.x=1", "--set: body.digits.x=1: body.digits is"},
      {"stream.speed=0", "--set:1: stream.speed = 0: must not be 0"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path out = dir / std::to_string(k);
    const Outcome r = run({"run", naca_case.string(), "--out", out.string(), "--set", cases[k].set});
    EXPECT_EQ(r.rc, 1) << cases[k].set;
    EXPECT_NE(r.err.find(cases[k].expected), std::string::npos) << cases[k].set << ":\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << cases[k].set << ": output written";
  }
}

TEST(CaseOverrides, AFreeSurfaceCaseOverrideGoesThroughItsReader) {
  const fs::path dir = fresh_dir("free_surface");
  const fs::path tank = fs::path(SEGWAVE_SOURCE_DIR) / "cases/standing_wave_tank/standing_wave_tank.toml";
  const Outcome r = run({"run", tank.string(), "--out", (dir / "out").string(), "--set", "free_surface.end_time=-1"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--set:1: free_surface.end_time = -1: must be in (0, 1e6]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}
