// `segwave run` on time-dependent free-surface cases: the standing-wave tank in cut-down
// form, resuming from a checkpoint, and bad case files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/coupling/checkpoint.hpp"

using namespace segwave;
namespace fs = std::filesystem;

namespace {

const fs::path case_dir = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / "standing_wave_tank";

fs::path fresh(const std::string& name) { return case_harness::test_output_dir("fs_" + name); }

// The committed case with end_time replaced and the grid input made absolute.
fs::path tank_case(const fs::path& dir, double end_time) {
  return case_harness::case_variant(case_dir / "standing_wave_tank.toml", dir,
                                    "tank_" + std::to_string(end_time) + ".toml",
                                    {{"end_time = ", "end_time = " + std::to_string(end_time)},
                                     {"input = ", "input = \"" + (case_dir / "tank_grid.toml").string() + "\""}});
}

nlohmann::json summary(const fs::path& dir) { return case_harness::read_summary(dir); }

}  // namespace

TEST(StandingWaveTankCase, CutDownRunMatchesLinearDispersionAndKeepsEnergy) {
  const fs::path dir = fresh("tank");
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", tank_case(dir, 4.0).string(), "--out", (dir / "run").string()}, out, err), 0)
      << err.str();
  const auto j = summary(dir / "run");
  EXPECT_EQ(j["status"], "completed");
  // The full 20-period case gives 9.4e-4 and 6.8e-5 (README); 3.4 periods must not be worse
  // than these bounds.
  EXPECT_LT(std::abs(j["period_relative_error"].get<double>()), 1.5e-3);
  EXPECT_LT(j["energy_max_relative_deviation"].get<double>(), 1e-4);
  for (const char* f : {"free_surface.csv", "history.csv", "grid.pvd", "checkpoint.txt"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
}

TEST(StandingWaveTankCase, ResumedRunEqualsTheUninterruptedRun) {
  const fs::path dir = fresh("resume");
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", tank_case(dir, 2.26).string(), "--out", (dir / "full").string()}, out, err), 0);
  ASSERT_EQ(app::run_segwave({"run", tank_case(dir, 1.13).string(), "--out", (dir / "half").string()}, out, err), 0);
  ASSERT_EQ(app::run_segwave({"run", tank_case(dir, 2.26).string(), "--out", (dir / "resumed").string(), "--resume",
                              (dir / "half" / "checkpoint.txt").string()},
                             out, err),
            0)
      << err.str();
  const auto a = coupling::read_checkpoint(dir / "full" / "checkpoint.txt").state;
  const auto b = coupling::read_checkpoint(dir / "resumed" / "checkpoint.txt").state;
  EXPECT_EQ(a.step, b.step);
  double d = 0;
  for (std::size_t k = 0; k < a.eta.size(); ++k) d = std::max(d, std::abs(a.eta[k] - b.eta[k]));
  // Only the grid's warm start differs (it is regenerated to 1e-11 m at every stage).
  EXPECT_LT(d, 1e-10);
}

TEST(StandingWaveTankCase, BadCaseFileIsRejectedBeforeAnyOutput) {
  const fs::path dir = fresh("bad");
  std::ofstream(dir / "bad.toml") << "[grid]\ninput = \"nowhere.toml\"\nsurface = [[1, \"up\"]]\n"
                                     "[free_surface]\nend_time = -1\n";
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"run", (dir / "bad.toml").string(), "--out", (dir / "out").string()}, out, err), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
  const std::string e = err.str();
  EXPECT_NE(e.find("nowhere.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:3: grid.surface[1] = [1, \"up\"]: the side must be"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:5: free_surface.end_time = -1: must be in (0, 1e6]"), std::string::npos) << e;
}
