// A resumed free-surface run writes what the uninterrupted run writes: the standing-wave
// tank for 200 steps (checkpoints every 50) against runs stopped at step 100 and resumed,
// in their own directory (CSV files byte for byte, grid.pvd, the checkpoint, the summary
// to 1e-12 relative), after a simulated kill (rows past the checkpoint, a half-written
// line, a temporary of a killed write), and into an empty directory (headers, the rows
// from the resume on, the summary over the whole run). Checkpoints of another case, with
// impossible steps, or of a damaged file are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/coupling/checkpoint.hpp"

using namespace segwave;
namespace fs = std::filesystem;

namespace {

const fs::path case_dir = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / "standing_wave_tank";
const char* const csv_files[] = {"free_surface.csv", "history.csv", "forces.csv", "grid.pvd"};

// The tank case with dt = 0.0113 s (its own), `steps` steps, checkpoints every 50.
fs::path tank(const fs::path& dir, int steps, const std::string& amplitude = "0.002") {
  return case_harness::case_variant(case_dir / "standing_wave_tank.toml", dir,
                                    "tank_" + std::to_string(steps) + "_" + amplitude + ".toml",
                                    {{"end_time = ", "end_time = " + std::to_string(steps * 0.0113)},
                                     {"checkpoint_every = ", "checkpoint_every = 50"},
                                     {"amplitude = ", "amplitude = " + amplitude},
                                     {"input = ", "input = \"" + (case_dir / "tank_grid.toml").string() + "\""}});
}

struct RunResult {
  int status = -1;
  std::string err;
};

RunResult run(const fs::path& input, const fs::path& out, const fs::path& resume = {}) {
  std::vector<std::string> args{"run", input.string(), "--out", out.string()};
  if (!resume.empty()) args.insert(args.end(), {"--resume", resume.string()});
  std::ostringstream o, e;
  const int status = app::run_segwave(args, o, e);
  return {status, e.str()};
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every number of two summaries agrees to 1e-12 relative, except the timings.
void expect_same_summary(const nlohmann::json& a, const nlohmann::json& b, const std::string& path = "") {
  ASSERT_EQ(a.type(), b.type()) << path;
  if (a.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (key == "runtime_seconds" || key == "timing" || key == "case") continue;
      ASSERT_TRUE(b.contains(key)) << path << "." << key;
      expect_same_summary(value, b[key], path + "." + key);
    }
    for (const auto& [key, value] : b.items()) EXPECT_TRUE(a.contains(key)) << path << "." << key;
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t k = 0; k < a.size(); ++k) expect_same_summary(a[k], b[k], path + "[" + std::to_string(k) + "]");
  } else if (a.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-12 * std::max(std::abs(x), std::abs(y))) << path << ": " << x << " vs " << y;
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

// Everything after the first `lines` lines of a file.
std::string tail_after(const std::string& text, std::size_t lines) {
  std::size_t p = 0;
  for (std::size_t k = 0; k < lines && p != std::string::npos; ++k) p = text.find('\n', p) + 1;
  return text.substr(p);
}

// Each test has its own directory (ctest runs them in parallel processes) with the
// uninterrupted run in full/.
class ResumeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = case_harness::test_output_dir(std::string("resume_") +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    ASSERT_EQ(run(tank(dir_, 200), dir_ / "full").status, 0);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(ResumeTest, StoppedAndResumedInItsDirectoryEqualsTheUninterruptedRun) {
  const fs::path out = dir_ / "stopped";
  ASSERT_EQ(run(tank(dir_, 100), out).status, 0);
  const RunResult r = run(tank(dir_, 200), out, out / "checkpoint.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : csv_files) EXPECT_EQ(slurp(out / f), slurp(dir_ / "full" / f)) << f;
  EXPECT_EQ(slurp(out / "checkpoint.txt"), slurp(dir_ / "full" / "checkpoint.txt"));
  expect_same_summary(case_harness::read_summary(dir_ / "full"), case_harness::read_summary(out));
}

TEST_F(ResumeTest, AfterAKillTheRowsPastTheCheckpointAndAHalfLineAreReplaced) {
  // A run killed at step 130: its last checkpoint is step 100's, its files hold the rows
  // to step 130, a half-written line and the temporary of an interrupted field write.
  const fs::path out = dir_ / "killed", at_100 = dir_ / "at_100";
  ASSERT_EQ(run(tank(dir_, 130), out).status, 0);
  ASSERT_EQ(run(tank(dir_, 100), at_100).status, 0);
  fs::copy_file(at_100 / "checkpoint.txt", out / "checkpoint.txt", fs::copy_options::overwrite_existing);
  std::ofstream(out / "history.csv", std::ios::app) << "1.4803,131,0,0.0039";
  std::ofstream(out / "fields" / ".grid_140_1.vts.tmp-4242-0") << "<?xml";
  const RunResult r = run(tank(dir_, 200), out, out / "checkpoint.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : csv_files) EXPECT_EQ(slurp(out / f), slurp(dir_ / "full" / f)) << f;
  EXPECT_FALSE(fs::exists(out / "fields" / ".grid_140_1.vts.tmp-4242-0"));
  expect_same_summary(case_harness::read_summary(dir_ / "full"), case_harness::read_summary(out));
}

TEST_F(ResumeTest, IntoAnEmptyDirectoryWithHeadersAndTheSummaryOfTheWholeRun) {
  const fs::path stopped = dir_ / "stopped_fresh", out = dir_ / "fresh";
  ASSERT_EQ(run(tank(dir_, 100), stopped).status, 0);
  const RunResult r = run(tank(dir_, 200), out, stopped / "checkpoint.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string full = slurp(dir_ / "full" / "history.csv"), resumed = slurp(out / "history.csv");
  // The header, then the rows of steps 100..200 of the uninterrupted run.
  EXPECT_EQ(resumed, full.substr(0, full.find('\n') + 1) + tail_after(full, 101));
  expect_same_summary(case_harness::read_summary(dir_ / "full"), case_harness::read_summary(out));
}

TEST_F(ResumeTest, ACheckpointOfAnotherCaseOrAnImpossibleStepIsRefused) {
  const fs::path cp = dir_ / "full" / "checkpoint.txt";
  RunResult r = run(tank(dir_, 200, "0.003"), dir_ / "other", cp);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(cp.string() + ":2: case fnv1a64-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the checkpoint belongs to another case"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "other"));
  // Step 200 of 200 with a shorter end_time: beyond the case's steps.
  r = run(tank(dir_, 150), dir_ / "beyond", cp);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("step 200, time 2.26"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("beyond this case's 150 steps"), std::string::npos) << r.err;
  // The step changed by hand: its time and its records no longer fit.
  std::string text = slurp(cp);
  const std::size_t a = text.find(" step 200 ");
  ASSERT_NE(a, std::string::npos);
  text.replace(a, 10, " step 199 ");
  std::ofstream(dir_ / "edited.txt") << text;
  r = run(tank(dir_, 200), dir_ / "edited", dir_ / "edited.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("step 199, time 2.26"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not step x dt"), std::string::npos) << r.err;
}

TEST(Checkpoint, WritesAndReadsEveryPartExactly) {
  const fs::path dir = case_harness::test_output_dir("checkpoint_roundtrip");
  coupling::Checkpoint c;
  c.case_id = "fnv1a64-0123456789abcdef";
  c.state.time = 0.1;
  c.state.step = 7;
  c.state.circulation = -1.0 / 3.0;
  c.state.x = {0.0, 0.5, 1.0};
  c.state.eta = {1e-300, -2.5e-3, 1.0 / 7.0};
  c.state.phi_s = {0.0, -0.0, 3.0};
  c.state.wake_jump = {0.25};
  c.grid.x = {0.0, 1.0};
  c.grid.y = {-1.0, 0.0};
  c.pressure = {{0.05, {1.0, 2.0}}, {0.1, {1.5, 2.5}}};
  c.series["energy"] = {1.0, 0.999999999999};
  c.series["empty"] = {};
  coupling::write_checkpoint(dir / "c.txt", c);
  const coupling::Checkpoint d = coupling::read_checkpoint(dir / "c.txt");
  EXPECT_EQ(d.case_id, c.case_id);
  EXPECT_EQ(d.state.time, c.state.time);
  EXPECT_EQ(d.state.step, c.state.step);
  EXPECT_EQ(d.state.circulation, c.state.circulation);
  EXPECT_EQ(d.state.eta, c.state.eta);
  EXPECT_EQ(d.state.phi_s, c.state.phi_s);
  EXPECT_EQ(d.state.wake_jump, c.state.wake_jump);
  EXPECT_EQ(d.grid.x, c.grid.x);
  EXPECT_EQ(d.grid.y, c.grid.y);
  ASSERT_EQ(d.pressure.size(), 2u);
  EXPECT_EQ(d.pressure[1].time, 0.1);
  EXPECT_EQ(d.pressure[1].phi, c.pressure[1].phi);
  EXPECT_EQ(d.series, c.series);
  // The file cut short anywhere is an error naming a line, never a shorter state.
  const std::string text = slurp(dir / "c.txt");
  for (std::size_t n = 0; n + 1 < text.size(); n += 7) {
    std::ofstream(dir / "cut.txt", std::ios::binary) << text.substr(0, n);
    try {
      coupling::read_checkpoint(dir / "cut.txt");
      ADD_FAILURE() << "a checkpoint cut at byte " << n << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.txt:"), std::string::npos) << e.what();
    }
  }
}
