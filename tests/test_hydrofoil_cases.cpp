// The lifting free-surface cases in cut-down form: the
// translating hydrofoil (the INMESH report's Figure 8) and Duncan's (1983) hydrofoil, both on the coarse
// level of the Duncan resolution study (the body grid's level 0: 0.04 m surface spacing, 96
// body points, 7 220 points), Duncan's foil three chords deep against linear theory (level 0
// of cases/deep_foil), and resuming a lifting run from its checkpoint.
#include <gtest/gtest.h>

#include <cmath>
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

const fs::path cases = fs::path(SEGWAVE_SOURCE_DIR) / "cases";

fs::path fresh(const std::string& name) { return case_harness::test_output_dir("hydrofoil_" + name); }

// The committed case on level 0 of its grid, to end_time; the grid regenerated to
// `tolerance` (m) at every stage, a checkpoint every `checkpoint_every` steps.
fs::path translating(const fs::path& dir, double end_time, double tolerance = 1e-5, int checkpoint_every = 200) {
  std::ostringstream tol;
  tol << "tolerance = " << tolerance;
  return case_harness::case_variant(cases / "translating_hydrofoil" / "translating_hydrofoil.toml", dir,
                                    "translating_" + std::to_string(end_time) + ".toml",
                                    {{"tolerance = ", tol.str()},
                                     {"level = ", "level = 0"},
                                     {"end_time = ", "end_time = " + std::to_string(end_time)},
                                     {"output_every = ", "output_every = 20"},
                                     {"checkpoint_every = ", "checkpoint_every = " + std::to_string(checkpoint_every)}});
}

int run(const std::vector<std::string>& args, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int status = app::run_segwave(args, out, err);
  if (err_text) *err_text = err.str();
  return status;
}

using case_harness::ForceRow;
using case_harness::read_forces;

}  // namespace

TEST(TranslatingHydrofoilCase, CutDownImpulsiveStartBuildsCirculationAndWaves) {
  const fs::path dir = fresh("translating");
  std::string err;
  ASSERT_EQ(run({"run", translating(dir, 3.0).string(), "--out", (dir / "run").string()}, &err), 0) << err;
  const auto j = case_harness::read_summary(dir / "run");
  EXPECT_EQ(j["status"], "completed");
  for (const char* f : {"free_surface.csv", "history.csv", "forces.csv", "grid.pvd", "checkpoint.txt"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  const auto rows = read_forces(dir / "run" / "forces.csv");
  ASSERT_EQ(rows.size(), j["steps"].get<std::size_t>() + 1);
  // Stream +x, nose up: clockwise circulation; it grows without a reversal over the
  // first second (Wagner-like build-up), towards the full case's -0.054 m^2/s.
  EXPECT_EQ(rows.front().circulation, 0.0);
  for (std::size_t k = 1; k < rows.size() && rows[k].time < 1.0; ++k)
    EXPECT_LT(rows[k].circulation, rows[k - 1].circulation + 1e-12) << "t = " << rows[k].time;
  // Kutta-Joukowski against the pressure lift at 3 s: the free surface adds its own part.
  const double gamma = rows.back().circulation, cl = rows.back().cl;
  const double cl_kj = -2 * gamma / (0.8 * 0.203);
  std::printf("t = 3 s: Gamma %.5f, C_L %.4f (Kutta-Joukowski %.4f), C_D %.4f\n", gamma, cl, cl_kj, rows.back().cd);
  EXPECT_NEAR(cl, cl_kj, 0.1 * cl_kj);
}

TEST(TranslatingHydrofoilCase, ResumedLiftingRunEqualsTheUninterruptedRun) {
  // dt = 0.0224 s: 0.3 s is 14 steps, a checkpoint step with checkpoints every 7 (a run
  // continues after a checkpoint as a run resumed from it does), 0.6 s 27 steps.
  const fs::path dir = fresh("resume");
  ASSERT_EQ(run({"run", translating(dir, 0.6, 1e-5, 7).string(), "--out", (dir / "full").string()}), 0);
  ASSERT_EQ(run({"run", translating(dir, 0.3, 1e-5, 7).string(), "--out", (dir / "half").string()}), 0);
  std::string err;
  ASSERT_EQ(run({"run", translating(dir, 0.6, 1e-5, 7).string(), "--out", (dir / "half").string(), "--resume",
                 (dir / "half" / "checkpoint.txt").string()},
                &err),
            0)
      << err;
  const auto a = coupling::read_checkpoint(dir / "full" / "checkpoint.txt").state;
  const auto b = coupling::read_checkpoint(dir / "half" / "checkpoint.txt").state;
  ASSERT_EQ(a.step, b.step);
  ASSERT_FALSE(a.wake_jump.empty());
  // Bit for bit: the checkpoint carries the grid, the pressure history and the records.
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.phi_s, b.phi_s);
  EXPECT_EQ(a.wake_jump, b.wake_jump);
  EXPECT_EQ(a.circulation, b.circulation);
  // The time series too (free_surface.csv holds the stopped run's extra final profile).
  for (const char* f : {"history.csv", "forces.csv"}) {
    std::ifstream fa(dir / "full" / f), fb(dir / "half" / f);
    std::stringstream sa, sb;
    sa << fa.rdbuf();
    sb << fb.rdbuf();
    EXPECT_EQ(sa.str(), sb.str()) << f;
  }
}

TEST(DuncanCase, CutDownRunAgainstTheMeasuredProfile) {
  // The coarse level of the resolution study (level 0 of the body grid: 0.04 m surface
  // spacing, 96 body points, 7 220 points) to 8 s (the full case: level 1 to 12 s).
  // Tolerances the full study beats (docs/validation.md, level 2 to 12 s: wavelength
  // (zero-crossing) -8.0 %, first trough -10.3 %, first wave height -7.0 % against Duncan's
  // measurement); this run gives first trough -4.2 %, wave height -5.2 %, C_L 0.752 over
  // 6 to 8 s (its train is not yet steady near the end of the window).
  const fs::path dir = fresh("duncan");
  const fs::path file = case_harness::case_variant(
      cases / "duncan1983" / "resolution" / "coarse.toml", dir, "duncan_coarse.toml",
      {{"data = ", "data = \"" + (cases / "duncan1983" / "duncan1983_h21cm.txt").string() + "\""},
       {"end_time = ", "end_time = 8.0"},
       {"output_every = ", "output_every = 400"}});
  std::string err;
  ASSERT_EQ(run({"run", file.string(), "--out", (dir / "run").string()}, &err), 0) << err;
  const auto j = case_harness::read_summary(dir / "run");
  ASSERT_TRUE(j.contains("duncan")) << j.dump(2);
  const auto& d = j["duncan"];
  ASSERT_FALSE(d.contains("error")) << d.dump(2);
  const double wl = d["relative_difference"]["wavelength"], tr = d["relative_difference"]["first_trough"];
  const double h = d["computed"]["first_crest"].get<double>() - d["computed"]["first_trough"].get<double>();
  const double h_measured = d["measured"]["first_crest"].get<double>() - d["measured"]["first_trough"].get<double>();
  std::printf("Duncan, coarse, 8 s: wavelength %+.3f, first trough %+.3f, wave height %+.3f (relative)\n", wl, tr,
              h / h_measured - 1);
  EXPECT_NEAR(d["measured"]["wavelength"].get<double>(), 0.4095, 5e-4);
  EXPECT_LT(std::abs(wl), 0.12);
  EXPECT_LT(std::abs(tr), 0.15);
  EXPECT_LT(std::abs(h / h_measured - 1), 0.25);
  EXPECT_TRUE(fs::exists(dir / "run" / "duncan_profile.csv"));
}

TEST(DuncanCase, CutDownMomentumFluxDragAgainstThePressureDrag) {
  // The momentum balance between a section upstream (x = -0.9 m) and sections behind the
  // foil gives the drag (exact in a steady state of the continuous problem); on the coarse
  // level (level 0, to 12 s as the study) against the pressure drag, both last-quarter
  // means. The near-body figure is the mean over the sections 0.4 to 0.8 m (one wavelength:
  // a single section's error depends on its phase in the train). Level 0 gives -50 %
  // (its train carries half the momentum the drag puts in), level 1 -6.5 %, level 2 +2.1 %
  // (docs/validation.md, "Wave resistance"); the mass flux is the upstream one to 0.2 %.
  const fs::path dir = fresh("duncan_momentum_flux");
  const fs::path file = case_harness::case_variant(
      cases / "duncan1983" / "resolution" / "coarse.toml", dir, "duncan_coarse.toml",
      {{"data = ", "data = \"" + (cases / "duncan1983" / "duncan1983_h21cm.txt").string() + "\""},
       {"output_every = ", "output_every = 2000"}});
  std::string err;
  ASSERT_EQ(run({"run", file.string(), "--out", (dir / "run").string()}, &err), 0) << err;
  const auto j = case_harness::read_summary(dir / "run");
  ASSERT_TRUE(j.contains("momentum_flux")) << j.dump(2);
  const auto& m = j["momentum_flux"];
  const std::vector<double> x = m["sections"], cd = m["last_quarter_mean"]["drag_coefficient"];
  ASSERT_EQ(cd.size(), x.size());
  double near = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] >= 0.4 - 1e-9 && x[k] <= 0.8 + 1e-9) near += cd[k], ++n;
  ASSERT_EQ(n, 5);
  near /= n;
  const double pressure = m["pressure_drag_coefficient"];
  EXPECT_NEAR(pressure, j["last_quarter_mean"]["drag_coefficient"].get<double>(), 1e-15);
  std::printf("Duncan, coarse: momentum-flux drag %.5f (0.4 to 0.8 m), pressure drag %.5f: %+.3f\n", near, pressure,
              near / pressure - 1);
  EXPECT_LT(std::abs(near / pressure - 1), 0.55);
  EXPECT_LT(m["last_quarter_mean"]["max_relative_mass_flux_difference"].get<double>(), 3e-3);
  for (double c : cd) EXPECT_GT(c, 0.0);
}

TEST(DeepFoilCase, CutDownLiftWithinOnePercentOfLinearTheory) {
  // Duncan's foil three chords deep (cases/deep_foil) on level 0 of its grid (0.04 m surface
  // spacing, 96 body points), to 8 s as the full case: the lift, the mean over 6 to 8 s,
  // within 1 % of linear free-surface theory (segwave linear: 0.6212 +- 3e-5). The level-0
  // run gives 0.6166 (-0.74 %), the full case (level 1) 0.6177 (-0.57 %); with the bottom of
  // the Duncan case (1.5 m) the lift is 0.7 % lower (README.md).
  const fs::path dir = fresh("deep_foil");
  const fs::path file = case_harness::case_variant(cases / "deep_foil" / "deep_foil.toml", dir, "deep_foil_level0.toml",
                                                   {{"level = ", "level = 0"}, {"output_every = ", "output_every = 400"}});
  std::string err;
  ASSERT_EQ(run({"run", file.string(), "--out", (dir / "run").string()}, &err), 0) << err;
  const auto rows = read_forces(dir / "run" / "forces.csv");
  double sum = 0;
  int n = 0;
  for (const ForceRow& r : rows)
    if (r.time >= 6.0) sum += r.cl, ++n;
  ASSERT_GT(n, 50);
  const double cl = sum / n, linear = 0.6212;
  std::printf("deep foil, level 0: C_L %.5f (6 to 8 s), %+.2f %% of linear theory\n", cl, 100 * (cl / linear - 1));
  EXPECT_LT(std::abs(cl / linear - 1), 0.01);
  // The summary's last-quarter mean is the same mean.
  const auto j = case_harness::read_summary(dir / "run");
  EXPECT_NEAR(j["last_quarter_mean"]["lift_coefficient"].get<double>(), cl, 5e-5);
}
