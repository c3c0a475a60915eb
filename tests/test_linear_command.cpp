// `segwave linear`: strict input checking (every problem with file, line and key; exit 1;
// nothing written) and the outputs of a good run against the library.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/linear/panel_solver.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

CommandRun run_linear_case(const std::string& text, const std::string& name, const fs::path& out_dir) {
  const fs::path dir = case_harness::test_output_dir("linear_" + name);
  const fs::path file = dir / (name + ".toml");
  std::ofstream(file) << text;
  std::ostringstream out, err;
  CommandRun r;
  r.status = segwave::app::run_segwave({"linear", file.string(), "--out", out_dir.string()}, out, err);
  r.out = out.str(), r.err = err.str();
  return r;
}

const char* const good_case = R"(# NACA 0012 at Duncan's depth and speed
[body]
section = "naca"
digits = "0012"
chord = 0.203
alpha_deg = 5.0
depth = 0.21

[stream]
speed = 0.8
gravity = 9.81

[panels]
count = 64

[elevation]
x_from = -0.5
x_to = 2.0
points = 251
)";

TEST(LinearCommand, BadInputListsEveryProblemWithLineAndKeyAndWritesNothing) {
  const std::string text = R"([body]
section = "naca"
digits = "0012"
chord = "long"
alpha_deg = 5.0
depth = 0.21
radius = 0.1
spin = 3

[stream]
speed = -0.8
surface = "wavy"

[panels]
count = 60
method = 2
)";
  const fs::path out_dir = case_harness::test_output_dir("linear_bad_out") / "never";
  const CommandRun r = run_linear_case(text, "bad", out_dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(out_dir));
  EXPECT_NE(r.err.find("bad.toml:4: body.chord = \"long\": expected a number in (0, 1e6], found a string"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:7: body.radius = 0.1: only for section = \"circle\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:8: body.spin = 3: unknown key (allowed in [body]: section, digits, chord, alpha_deg, radius, depth)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:11: stream.speed = -0.8: must be in (0, 1000]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:12: stream.surface = \"wavy\": must be one of \"kelvin\", \"unbounded\", \"rigid_lid\", \"zero_potential\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:15: panels.count = 60: must be a multiple of 8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:16: panels.method = 2: expected a string, found an integer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("7 problems"), std::string::npos) << r.err;
}

TEST(LinearCommand, MissingKeysBodyAboveTheSurfaceAndBadDigits) {
  const fs::path out_dir = case_harness::test_output_dir("linear_bad2_out") / "never";
  const CommandRun missing = run_linear_case("[body]\nsection = \"circle\"\n[stream]\ngravity = 9.81\n[extra]\n", "missing", out_dir);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("missing.toml:1: body.radius: missing (required in [body])"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("missing.toml:1: body.depth: missing (required in [body])"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("missing.toml:3: stream.speed: missing (required in [stream])"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("missing.toml:5: [extra]: unknown table (allowed at the top level: body, stream, panels, elevation)"), std::string::npos) << missing.err;
  const CommandRun above = run_linear_case(
      "[body]\nsection = \"circle\"\nradius = 0.1\ndepth = 0.05\n[stream]\nspeed = 0.8\n", "above", out_dir);
  EXPECT_EQ(above.status, 1);
  EXPECT_NE(above.err.find("above.toml:4: body.depth = 0.05: puts the body's top at y = "), std::string::npos) << above.err;
  const CommandRun digits = run_linear_case(
      "[body]\nsection = \"naca\"\ndigits = \"00x2\"\nchord = 0.2\ndepth = 0.3\n[stream]\nspeed = 0.8\n", "digits", out_dir);
  EXPECT_EQ(digits.status, 1);
  EXPECT_NE(digits.err.find("digits.toml:3: body.digits = \"00x2\": NACA designation '00x2'"), std::string::npos) << digits.err;
  const CommandRun syntax = run_linear_case("[body\n", "syntax", out_dir);
  EXPECT_EQ(syntax.status, 1);
  EXPECT_NE(syntax.err.find("syntax.toml:1:"), std::string::npos) << syntax.err;
  EXPECT_FALSE(fs::exists(out_dir));
}

TEST(LinearCommand, GoodRunWritesTheLevelsOrdersAndProfiles) {
  const fs::path out_dir = case_harness::test_output_dir("linear_good_out");
  const CommandRun r = run_linear_case(good_case, "good", out_dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(out_dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  // The finest level is the library's solution at 64 panels.
  const segwave::linear::LinearSolution s =
      segwave::linear::solve_linear(segwave::linear::naca_body("0012", 0.203, 5.0, 0.21, 64),
                                    {0.8, 9.81, segwave::linear::SurfaceModel::Kelvin},
                                    segwave::linear::PanelMethod::LinearVortex);
  const auto& res = j["results"];
  EXPECT_DOUBLE_EQ(res["lift_coefficient"]["value"].get<double>(), s.lift_coefficient);
  EXPECT_DOUBLE_EQ(res["amplitude"]["value"].get<double>(), s.amplitude);
  EXPECT_DOUBLE_EQ(res["wave_resistance"]["value"].get<double>(), s.wave_resistance);
  EXPECT_EQ(j["panels"]["levels"], nlohmann::json({16, 32, 64}));
  // Levels 16, 32, 64: the orders are near 2 already, and the extrapolated train within its
  // error bar of the converged value (8.3485 mm, docs/linear_reference.md).
  EXPECT_TRUE(res["amplitude"]["converging"].get<bool>());
  EXPECT_NEAR(res["amplitude"]["observed_order"].get<double>(), 2.0, 0.4);
  EXPECT_LT(std::abs(res["amplitude"]["extrapolated"].get<double>() - 8.3485e-3),
            res["amplitude"]["error_bar"].get<double>());
  EXPECT_TRUE(res.contains("lift_part_amplitude_per_degree"));
  EXPECT_NEAR(j["stream"]["wavelength"].get<double>(), 2 * std::numbers::pi * 0.64 / 9.81, 1e-14);
  // eta.csv: 251 stations from -0.5 to 2 m, the far train next to eta at the end.
  std::ifstream csv(out_dir / "eta.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x,eta,eta_train");
  int rows = 0;
  double x = 0, eta = 0, train = 0;
  while (std::getline(csv, line)) {
    char comma;
    std::istringstream ls(line);
    ls >> x >> comma >> eta >> comma >> train;
    ++rows;
  }
  EXPECT_EQ(rows, 251);
  EXPECT_DOUBLE_EQ(x, 2.0);
  EXPECT_NEAR(eta, train, 0.05 * s.amplitude);
  EXPECT_TRUE(fs::exists(out_dir / "body.csv"));
  EXPECT_LT(j["profile"]["first_trough"].get<double>(), 0.0);
}

}  // namespace
