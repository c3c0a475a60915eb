// segwave sweep: the product of two parameter lists over a small NACA 0012 case, run two at a
// time and under mpirun -n 2 to the same table; the figures against invariants of the flow
// (no lift at zero incidence, circulation linear in the speed, lift coefficient independent
// of it); resuming skips finished points; bad sweep files are refused whole.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace fs = std::filesystem;
namespace app = segwave::app;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "sweep" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path write_sweep(const fs::path& dir) {
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file) << "base = \"" << (fs::path(SEGWAVE_SOURCE_DIR) / "cases/naca0012_steady/input.toml").string()
                      << "\"\n"
                         "set = [\"body.points=48\", \"grid.radial_points=31\"]\n"
                         "figures = [\"lift_coefficient\", \"circulation\", \"drag_coefficient\"]\n"
                         "[[parameter]]\nkey = \"body.alpha_deg\"\nvalues = [0.0, 2.0, 4.0]\n"
                         "[[parameter]]\nkey = \"stream.speed\"\nvalues = [1.0, 2]\n"
                         "[[plot]]\nfile = \"lift.png\"\nx = \"body.alpha_deg\"\ny = [\"lift_coefficient\", \"circulation\"]\n"
                         "x_label = \"alpha (deg)\"\nreference = \"thin_airfoil.csv\"\nreference_label = \"2 pi alpha\"\n"
                         "log_y = [\"lift_coefficient\"]\n";
  std::ofstream(dir / "thin_airfoil.csv") << "body.alpha_deg,lift_coefficient\n0,0\n4,0.43864908449286\n";
  return file;
}

int sweep(const std::vector<std::string>& args, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  std::vector<std::string> a{"sweep"};
  a.insert(a.end(), args.begin(), args.end());
  a.insert(a.end(), {"--program", SEGWAVE_PROGRAM});
  const int rc = app::run_segwave(a, out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

}  // namespace

TEST(Sweep, ProductRunsTwoAtATimeResumesAndGivesTheSameTableUnderMpi) {
  const fs::path dir = fresh_dir("product");
  const fs::path file = write_sweep(dir);
  std::string out, err;
  ASSERT_EQ(sweep({file.string(), "--out", (dir / "j2").string(), "-j", "2"}, &out, &err), 0) << err;
  std::ifstream in(dir / "j2" / "sweep.json");
  const auto table = nlohmann::json::parse(in);
  ASSERT_EQ(table["points"].size(), 6u);  // 3 incidences x 2 speeds, the speed fastest
  std::map<std::pair<double, double>, nlohmann::json> figures;
  for (const auto& p : table["points"]) {
    ASSERT_EQ(p["exit"], 0) << p.dump();
    const double alpha = p["parameters"]["body.alpha_deg"], speed = p["parameters"]["stream.speed"];
    figures[std::pair{alpha, speed}] = p["figures"];
    // the row is the point's own summary
    std::ifstream s(dir / "j2" / p["dir"].get<std::string>() / "summary.json");
    const auto summary = nlohmann::json::parse(s);
    for (const char* f : {"lift_coefficient", "circulation", "drag_coefficient"}) EXPECT_EQ(p["figures"][f], summary[f]);
  }
  EXPECT_EQ(table["points"][1]["parameters"]["stream.speed"], 2);
  EXPECT_EQ(table["points"][2]["parameters"]["body.alpha_deg"], 2.0);
  const auto figure = [&figures](double alpha, double speed, const char* name) {
    return figures[std::pair{alpha, speed}][name].get<double>();
  };
  for (double speed : {1.0, 2.0}) EXPECT_LT(std::abs(figure(0.0, speed, "lift_coefficient")), 1e-9);
  for (double alpha : {2.0, 4.0}) {
    EXPECT_NEAR(figure(alpha, 2.0, "circulation") / figure(alpha, 1.0, "circulation"), 2.0, 1e-10) << alpha;
    EXPECT_NEAR(figure(alpha, 2.0, "lift_coefficient"), figure(alpha, 1.0, "lift_coefficient"), 1e-10) << alpha;
    EXPECT_GT(figure(alpha, 1.0, "lift_coefficient"), 0.0);
  }
  EXPECT_GT(figure(4.0, 1.0, "lift_coefficient"), figure(2.0, 1.0, "lift_coefficient"));
  const std::string csv = text_of(dir / "j2" / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "point,dir,body.alpha_deg,stream.speed,exit,lift_coefficient,circulation,drag_coefficient");
  // The [[plot]]: a PNG of the figures against the incidence, beside the table.
  const std::string png = text_of(dir / "j2" / "lift.png");
  EXPECT_GT(png.size(), 1000u) << out;
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n") << out;

  // Run again: every point is finished and skipped, the table is the same; a point whose
  // status is gone runs again.
  ASSERT_EQ(sweep({file.string(), "--out", (dir / "j2").string(), "-j", "2"}, &out, &err), 0) << err;
  std::size_t skipped = 0;
  for (std::size_t at = out.find("finished earlier, skipped"); at != std::string::npos;
       at = out.find("finished earlier, skipped", at + 1))
    ++skipped;
  EXPECT_EQ(skipped, 6u) << out;
  EXPECT_EQ(text_of(dir / "j2" / "sweep.csv"), csv);
  fs::remove(dir / "j2" / "point_003" / "status.json");
  ASSERT_EQ(sweep({file.string(), "--out", (dir / "j2").string(), "-j", "2"}, &out, &err), 0) << err;
  EXPECT_NE(out.find("point_003: completed"), std::string::npos) << out;
  EXPECT_EQ(out.find("point_002: completed"), std::string::npos) << out;
  EXPECT_EQ(text_of(dir / "j2" / "sweep.csv"), csv);

  // mpirun -n 2: the points spread over two ranks, rank 0 gathers the same table.
  // Under the sanitizer preset, leak detection is off for the ranks only: Open MPI keeps
  // allocations of its dlopen'ed plugins until exit (unknown modules, not suppressible by name).
  const std::string command = std::string("ASAN_OPTIONS=detect_leaks=0 mpirun -n 2 --allow-run-as-root --oversubscribe ") +
                              "-x ASAN_OPTIONS " + SEGWAVE_PROGRAM +
                              " sweep " + file.string() + " --out " + (dir / "mpi").string() + " -j 1 > " +
                              (dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << text_of(dir / "mpi.log");
  EXPECT_EQ(text_of(dir / "mpi" / "sweep.csv"), csv) << text_of(dir / "mpi.log");
  EXPECT_NE(text_of(dir / "mpi.log").find("over 2 MPI ranks"), std::string::npos) << text_of(dir / "mpi.log");
  EXPECT_EQ(text_of(dir / "mpi" / "lift.png").substr(0, 8), "\x89PNG\r\n\x1a\n") << text_of(dir / "mpi.log");
}

TEST(Sweep, BadSweepFilesAreRefusedWholeAndWriteNothing) {
  const fs::path dir = fresh_dir("bad");
  std::ofstream(dir / "bad.toml") << "base = \"missing.toml\"\ncombine = \"zip\"\nfigure = [\"cl\"]\n"
                                     "[[parameter]]\nkey = \"body.alpha_deg\"\nvalues = [1.0, 2.0]\n"
                                     "[[parameter]]\nkey = \"stream.speed\"\nvalues = [1.0, [2.0]]\n"
                                     "[[parameter]]\nkey = \"stream..speed\"\nvalues = [1.0]\n"
                                     "[[plot]]\nfile = \"cl.svg\"\nx = \"body.speed\"\ny = [\"cl\"]\nlog_y = [\"cd\"]\n";
  std::string out, err;
  EXPECT_EQ(sweep({(dir / "bad.toml").string(), "--out", (dir / "out").string()}, &out, &err), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const char* expected : {"bad.toml:1: base", "no case file", "figure = [\"cl\"]: unknown key",
                               "parameter[2].values[2] = [2]: expected a number, a string or true/false, found an array",
                               "stream..speed\": not a dotted case key", "needs lists of one length",
                               "plot[1].file = \"cl.svg\": a PNG file name", "plot[1].x = \"body.speed\": not a swept key (swept: body.alpha_deg, stream.speed, stream..speed)",
                               "plot[1].log_y = [\"cd\"]: \"cd\" is not one of y"})
    EXPECT_NE(err.find(expected), std::string::npos) << expected << "\n" << err;
}

// Under a launcher without the MPI module: a message naming the module and where it was
// looked for, exit 1, nothing written (the launcher's environment stands for mpirun here).
TEST(Sweep, MissingMpiModuleIsAnErrorNotAnAbort) {
  const fs::path dir = fresh_dir("no_module");
  const fs::path file = write_sweep(dir);
  const fs::path missing = dir / "nowhere" / "libsegwave_mpi.so";
  const std::string command = "OMPI_COMM_WORLD_SIZE=1 SEGWAVE_MPI_MODULE=" + missing.string() + " " + SEGWAVE_PROGRAM +
                              " sweep " + file.string() + " --out " + (dir / "out").string() + " > " +
                              (dir / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << text_of(dir / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 1) << text_of(dir / "log.txt");
  const std::string log = text_of(dir / "log.txt");
  EXPECT_NE(log.find("cannot load the MPI module libsegwave_mpi.so"), std::string::npos) << log;
  EXPECT_NE(log.find(missing.string() + ": no such file"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// The table of cases/<name>/cut_down.toml swept two at a time (empty if the sweep failed).
nlohmann::json cut_down_sweep(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  const fs::path file = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / name / "cut_down.toml";
  std::string out, err;
  EXPECT_EQ(sweep({file.string(), "--out", (dir / "out").string(), "-j", "2"}, &out, &err), 0) << err;
  std::ifstream in(dir / "out" / "sweep.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json{{"points", nlohmann::json::array()}};
}

// cases/foil_depth_sweep cut down (cut_down.toml): Duncan's foil at h/c = 1.034 and 2.0 from
// an impulsive start to t = 2 s, two at a time. The waves fall with depth: the final crest-to-
// trough height at h/c = 2 is below a quarter of that at h/c = 1.034 (0.135 measured; the
// steady trains of the full sweep and linear theory, exp(-k0 dh) = 0.05, fall faster still).
TEST(Sweep, FoilDepthCutDownWavesFallWithDepth) {
  const nlohmann::json table = cut_down_sweep("foil_depth_sweep");
  ASSERT_EQ(table["points"].size(), 2u);
  for (const auto& p : table["points"]) ASSERT_EQ(p["exit"], 0) << p.dump();
  const auto& shallow = table["points"][0], &deep = table["points"][1];
  EXPECT_EQ(shallow["parameters"]["body_grid.depth"], 0.21);
  EXPECT_EQ(deep["parameters"]["body_grid.depth"], 0.406);
  const double h_shallow = shallow["figures"]["wave_height"], h_deep = deep["figures"]["wave_height"];
  EXPECT_GT(h_shallow, 0.0);
  EXPECT_GT(h_deep, 0.0);
  EXPECT_LT(h_deep, 0.25 * h_shallow) << h_shallow << " " << h_deep;
  // Both ran the same steps (the time step depends on the stations and U only).
  EXPECT_EQ(shallow["figures"]["steps"], deep["figures"]["steps"]);
}

// cases/foil_froude_sweep cut down (cut_down.toml): Duncan's foil at h/c = 1.034, F = 0.5 and
// 1.0, from an impulsive start to t = 2 s, two at a time. The waves grow with the speed (the
// final surface's height more than doubles; 4.3 times measured), and at F = 1.0 the pressure
// drag over 1.5 < t < 2 s is the wave resistance of linear theory (R / rho = 4.570e-3 m^3/s^2,
// cases/linear_reference/wave_resistance.csv) within 10 % (+3.1 % measured; the full sweep's
// steady pressure drag is -1.0 % from it and its train's energy flux +1.9 %).
TEST(Sweep, FoilFroudeCutDownWaveResistanceAgainstLinearTheory) {
  const nlohmann::json table = cut_down_sweep("foil_froude_sweep");
  ASSERT_EQ(table["points"].size(), 2u);
  for (const auto& p : table["points"]) ASSERT_EQ(p["exit"], 0) << p.dump();
  const auto &slow = table["points"][0]["figures"], &fast = table["points"][1]["figures"];
  EXPECT_GT(fast["wave_height"].get<double>(), 2.0 * slow["wave_height"].get<double>());
  const double linear_resistance = 4.569856457e-3;  // R / rho at F = 1.0
  EXPECT_NEAR(fast["last_quarter_mean.drag_per_rho"].get<double>() / linear_resistance, 1.0, 0.10);
}
