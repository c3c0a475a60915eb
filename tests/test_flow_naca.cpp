// Flow solver: NACA 0012 at 5 degrees in an unbounded stream (cases/naca0012_steady, cut
// down), against thin-airfoil theory 2 pi alpha and a Hess-Smith panel method computed here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "grid_fixtures.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/section.hpp"
#include "segwave/grid/curve.hpp"

namespace {

using namespace segwave;
constexpr double pi = std::numbers::pi;

// Hess-Smith panel method (constant-strength source panels plus one uniform vortex
// sheet, Kutta: equal and opposite tangential velocity on the two trailing-edge panels);
// the section is placed at the angle of attack, stream U = 1 along +x. Returns C_L from
// Kutta-Joukowski, -2 Gamma / (U c), Gamma counter-clockwise = gamma * perimeter.
struct PanelSolution {
  double cl = 0;
  std::vector<double> vt;  ///< tangential velocity at the panel midpoints (along the node order)
};

PanelSolution hess_smith(const std::string& digits, double alpha_deg, int n) {
  const grid::Curve c = grid::make_naca(digits, grid::TrailingEdge::Sharp, {1.0, alpha_deg, {0.0, 0.0}});
  std::vector<grid::Point> p;
  for (int k = 0; k <= n; ++k) p.push_back(c.point_at_parameter(static_cast<double>(k) / n));  // closed: p[n] = p[0]
  std::vector<double> mx(n), my(n), tx(n), ty(n), len(n);
  for (int j = 0; j < n; ++j) {
    const double dx = p[j + 1].x - p[j].x, dy = p[j + 1].y - p[j].y;
    len[j] = std::hypot(dx, dy);
    tx[j] = dx / len[j], ty[j] = dy / len[j];
    mx[j] = 0.5 * (p[j].x + p[j + 1].x), my[j] = 0.5 * (p[j].y + p[j + 1].y);
  }
  // Velocity at control point i of unit source / unit (counter-clockwise) vortex density on panel j.
  auto influence = [&](int i, int j, double& su, double& sv, double& vu, double& vv) {
    const double ex = -ty[j], ey = tx[j];  // left normal (into the body for a counter-clockwise loop)
    const double rx = mx[i] - p[j].x, ry = my[i] - p[j].y;
    const double xi = rx * tx[j] + ry * ty[j], eta = rx * ex + ry * ey;
    const double r1 = std::hypot(xi, eta), r2 = std::hypot(xi - len[j], eta);
    const double beta = i == j ? -pi : std::atan2(eta, xi - len[j]) - std::atan2(eta, xi);
    const double lg = std::log(r1 / r2);
    su = (lg * tx[j] + beta * ex) / (2 * pi), sv = (lg * ty[j] + beta * ey) / (2 * pi);
    vu = (-beta * tx[j] + lg * ex) / (2 * pi), vv = (-beta * ty[j] + lg * ey) / (2 * pi);
  };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  for (int i = 0; i < n; ++i) {
    const double nx = ty[i], ny = -tx[i];  // outward normal
    for (int j = 0; j < n; ++j) {
      double su, sv, vu, vv;
      influence(i, j, su, sv, vu, vv);
      A(i, j) = su * nx + sv * ny;
      A(i, n) += vu * nx + vv * ny;
      if (i == 0 || i == n - 1) {
        A(n, j) += su * tx[i] + sv * ty[i];
        A(n, n) += vu * tx[i] + vv * ty[i];
      }
    }
    b(i) = -nx;
    if (i == 0 || i == n - 1) b(n) -= tx[i];
  }
  const Eigen::VectorXd x = A.partialPivLu().solve(b);
  double perimeter = 0;
  for (double l : len) perimeter += l;
  PanelSolution sol;
  sol.cl = -2.0 * x(n) * perimeter;
  for (int i = 0; i < n; ++i) {
    double v = tx[i];  // free stream (1, 0)
    for (int j = 0; j < n; ++j) {
      double su, sv, vu, vv;
      influence(i, j, su, sv, vu, vv);
      v += x(j) * (su * tx[i] + sv * ty[i]) + x(n) * (vu * tx[i] + vv * ty[i]);
    }
    sol.vt.push_back(v);
  }
  return sol;
}

double hess_smith_cl(const std::string& digits, double alpha_deg, int n) { return hess_smith(digits, alpha_deg, n).cl; }

}  // namespace

TEST(FlowNaca, HessSmithPanelMethodConverges) {
  const double c1 = hess_smith_cl("0012", 5.0, 200), c2 = hess_smith_cl("0012", 5.0, 400),
               c3 = hess_smith_cl("0012", 5.0, 800);
  std::printf("Hess-Smith NACA 0012 at 5 deg: CL %.5f (200 panels), %.5f (400), %.5f (800); first-order "
              "extrapolation %.5f\n", c1, c2, c3, 2 * c3 - c2);
  EXPECT_NEAR(c1, c2, 2e-3);
  EXPECT_LT(std::abs(c3 - c2), std::abs(c2 - c1));
  EXPECT_NEAR(c2, 0.60, 0.02);  // published inviscid values for NACA 0012 at 5 degrees are ~0.60
}

namespace {

struct CaseRun {
  int rc = -1;
  std::string err;
  nlohmann::json summary;
  std::vector<double> cp;  // surface.csv
};

// Runs cases/naca0012_steady/input.toml through `segwave run`, cut down to the given points.
CaseRun run_naca_case(int points, int radial, const std::string& name) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(SEGWAVE_SOURCE_DIR) / "cases/naca0012_steady/input.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  auto replace = [&](const std::string& key, const std::string& value) {
    const auto a = text.find("\n" + key + " = ");
    if (a == std::string::npos) throw std::runtime_error("no key " + key);
    const auto e = text.find('\n', a + 1);
    text.replace(a + 1, e - a - 1, key + " = " + value);
  };
  replace("points", std::to_string(points));
  replace("radial_points", std::to_string(radial));
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / name;
  fs::create_directories(dir);
  std::ofstream(dir / "input.toml") << text;
  std::ostringstream out, err;
  CaseRun r;
  r.rc = app::run_segwave({"run", (dir / "input.toml").string(), "--out", (dir / "out").string()}, out, err);
  r.err = err.str();
  if (r.rc != 0) return r;
  std::ifstream(dir / "out/summary.json") >> r.summary;
  std::ifstream csv(dir / "out/surface.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    double x, y, s, c, vt;
    ls >> x >> y >> s >> c >> vt;
    r.cp.push_back(c);
  }
  return r;
}

}  // namespace

TEST(FlowNaca, Naca0012AtFiveDegreesCaseMatchesPanelMethod) {
  namespace fs = std::filesystem;
  // The case file, cut down: 128 x 103 points, same far field and conditions.
  const CaseRun run = run_naca_case(128, 103, "test_flow_naca");
  ASSERT_EQ(run.rc, 0) << run.err;
  const double cl = run.summary["lift_coefficient"].get<double>(), cd = run.summary["drag_coefficient"].get<double>();
  // Panel value extrapolated to zero panel size (the method converges at first order here).
  const double panel = 2 * hess_smith_cl("0012", 5.0, 800) - hess_smith_cl("0012", 5.0, 400), thin = 2 * pi * 5.0 * pi / 180.0;
  std::printf("NACA 0012 5 deg (128 x 103): CL %.5f, CD %.2e, KJ %.5f; panel %.5f; thin airfoil %.5f\n", cl, cd,
              run.summary["kutta_joukowski_lift_coefficient"].get<double>(), panel, thin);
  EXPECT_NEAR(cl, panel, 0.0025 * panel);
  EXPECT_GT(cl, thin * 1.05);  // thickness raises the lift slope above 2 pi (about 10% for 12%)
  EXPECT_LT(cl, thin * 1.15);
  EXPECT_LT(std::abs(cd), 2e-3);
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_naca/out";
  EXPECT_TRUE(fs::exists(dir / "surface.csv"));
  EXPECT_TRUE(fs::exists(dir / "flow.vtm"));
  EXPECT_TRUE(fs::exists(dir / "flow_1.vts"));
}

TEST(FlowNaca, SurfacePressureConvergesToThePanelMethod) {
  // Panel method with 1024 panels on the same parametrisation: the case's body point k is
  // panel node (1024 / points) k, whose value is the mean of its two panels' midpoints.
  const PanelSolution ps = hess_smith("0012", 5.0, 1024);
  auto compare = [&](int points, int radial, double& max_diff, double& rms) {
    const CaseRun run = run_naca_case(points, radial, "test_flow_naca_" + std::to_string(points));
    ASSERT_EQ(run.rc, 0) << run.err;
    ASSERT_EQ(static_cast<int>(run.cp.size()), points + 1);
    const int stride = 1024 / points;
    max_diff = 0, rms = 0;
    int count = 0;
    for (int k = 3; k <= points - 3; ++k) {  // away from the trailing-edge stagnation point
      const double v = 0.5 * (ps.vt[stride * k - 1] + ps.vt[stride * k]);
      const double d = std::abs(run.cp[k] - (1 - v * v));
      max_diff = std::max(max_diff, d), rms += d * d, ++count;
    }
    rms = std::sqrt(rms / count);
  };
  double m1 = 0, r1 = 0, m2 = 0, r2 = 0;
  compare(128, 103, m1, r1);
  compare(256, 205, m2, r2);
  std::printf("NACA 0012 surface cp vs panel method (1024 panels): 128 points max %.4f rms %.5f; 256 points max %.4f "
              "rms %.5f\n", m1, r1, m2, r2);
  EXPECT_LT(m2, 0.5 * m1);
  EXPECT_LT(r2, 0.5 * r1);
  EXPECT_LT(m2, 0.03);
  EXPECT_LT(r2, 0.005);
}

TEST(FlowNaca, RunCommandHelpAndInputErrors) {
  namespace fs = std::filesystem;
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"run", "--help"}, out, err), 0);
  EXPECT_NE(out.str().find("summary.json"), std::string::npos);
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_naca_errors";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << "[body]\nsection = \"naca\"\npoints = 8\n[[boundary]]\nsegment = 1\n"
                                     "side = \"south\"\ncondition = \"slip\"\n";
  std::ostringstream out2, err2;
  EXPECT_EQ(app::run_segwave({"run", (dir / "bad.toml").string(), "--out", (dir / "out").string()}, out2, err2), 1);
  const std::string e = err2.str();
  EXPECT_NE(e.find("bad.toml:3: body.points = 8: must be in [16, 1048576]"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:7: boundary[1].condition = \"slip\": must be one of"), std::string::npos) << e;
  EXPECT_NE(e.find("no [[boundary]] for segment 1 side North"), std::string::npos) << e;
}

TEST(FlowRun, GeneralSegmentedGridCase) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_corner";
  std::ostringstream out, err;
  const int rc = app::run_segwave(
      {"run", (fs::path(SEGWAVE_SOURCE_DIR) / "cases/corner_flow_steady/input.toml").string(), "--out", dir.string()},
      out, err);
  ASSERT_EQ(rc, 0) << err.str();
  std::ifstream csv(dir / "surface.csv");
  std::string line;
  std::getline(csv, line);
  double err_vt = 0;
  int n = 0;
  while (std::getline(csv, line)) {
    double x, y, s, cp, vt;
    char c;
    std::istringstream ls(line);
    ls >> x >> c >> y >> c >> s >> c >> cp >> c >> vt;
    const double th = std::atan2(y, x);
    err_vt = std::max(err_vt, std::abs(vt - (1 - std::sin(th))));
    EXPECT_NEAR(cp, 1 - vt * vt, 1e-8);  // csv has 10 digits
    ++n;
  }
  std::printf("corner flow: %d surface points, max vt error %.3e\n", n, err_vt);
  EXPECT_EQ(n, 13);
  EXPECT_LT(err_vt, 3e-3);  // measured 2.1e-3 (13 points over 60 degrees, one-sided at the ends)
  EXPECT_TRUE(fs::exists(dir / "flow_2.vts"));
}

TEST(FlowRun, GeneralGridConditionsAreCheckedAgainstTheSides) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_corner_errors";
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << "[grid]\nfile = \"" << (fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml").string()
                                   << "\"\n[[boundary]]\nsegment = 1\nside = \"east\"\ncondition = \"wall\"\n";
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"run", (dir / "case.toml").string(), "--out", (dir / "out").string()}, out, err), 1);
  const std::string e = err.str();
  EXPECT_NE(e.find("case.toml:3: boundary: segment 1 side East is a matched side"), std::string::npos) << e;
  EXPECT_NE(e.find("no [[boundary]] for fixed segment 2 side East"), std::string::npos) << e;
}

TEST(FlowRun, PatchTestOnAnIrregularJunctionGrid) {
  // A pentagon of five segments (irregular junction: ghost corners, one pentagon cell) as
  // an INMESH deck; every fixed side a body in the stream: the exact perturbation potential
  // is phi = -U x (no flow at all), which the discretisation reproduces exactly, so vt = 0
  // and cp = 1 along the body side to round-off.
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_pentagon";
  fs::create_directories(dir);
  std::ofstream(dir / "pentagon.inp") << grid::format_deck(test::polygon_segments(5, 9));
  std::ostringstream cs;
  cs << "[grid]\nfile = \"pentagon.inp\"\n[body]\nsegment = 1\nside = \"north\"\n";
  for (int s = 1; s <= 5; ++s)
    for (const char* side : {"east", "north"})
      cs << "[[boundary]]\nsegment = " << s << "\nside = \"" << side << "\"\ncondition = \"body\"\n";
  std::ofstream(dir / "case.toml") << cs.str();
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", (dir / "case.toml").string(), "--out", (dir / "out").string()}, out, err), 0)
      << err.str();
  std::ifstream csv(dir / "out/surface.csv");
  std::string line;
  std::getline(csv, line);
  double max_vt = 0;
  int n = 0;
  while (std::getline(csv, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    double x, y, s, cp, vt;
    ls >> x >> y >> s >> cp >> vt;
    max_vt = std::max(max_vt, std::abs(vt));
    ++n;
  }
  EXPECT_EQ(n, 9);
  EXPECT_LT(max_vt, 1e-9);
  for (int s = 1; s <= 5; ++s) EXPECT_TRUE(fs::exists(dir / ("out/flow_" + std::to_string(s) + ".vts")));
}

TEST(FlowRun, LiftingBodyOverTwoSegmentsFromADeck) {
  // A Joukowski O-grid (64 points around, 14 rings to r = 3.6 a) as one self-matched
  // segment and as two (upper / lower half), written as INMESH decks and run through
  // `segwave run` with [body] continue and the cut on the trailing-edge connection. The
  // generator reaches the same grid for both topologies, so the lift agrees.
  namespace fs = std::filesystem;
  using cplx = std::complex<double>;
  const auto sec = grid::joukowski(0.1, 0.1);
  const int n = 64, m = 14;
  auto P = [&](int I, int J) {
    const double r = J == 0 ? sec.radius() : sec.radius() * std::exp(2 * pi * J / n);
    const cplx z = std::polar(1.0, -5 * pi / 180) *
                   sec.map(sec.centre + r * std::polar(1.0, sec.trailing_edge_theta() + 2 * pi * I / n));
    return grid::Point{z.real(), z.imag()};
  };
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_flow_two_segment_foil";
  fs::create_directories(dir);
  double cl[2] = {0, 0};
  for (int ns : {1, 2}) {
    grid::GridSpec spec;
    const int h = n / ns;
    for (int s = 0; s < ns; ++s) {
      grid::SegmentSpec seg;
      seg.number = s + 1;
      seg.il = h + 2;
      seg.jl = m;
      for (int i = 0; i < seg.il; ++i) {
        seg.side(grid::Side::South).points.push_back(P(s * h + i, 0));
        seg.side(grid::Side::North).points.push_back(P(s * h + i, m - 1));
      }
      seg.side(grid::Side::South).ntyp = seg.side(grid::Side::North).ntyp = 1;
      const int partner = ns == 2 ? 2 - s : 1;
      seg.side(grid::Side::East) = {0, partner, static_cast<int>(grid::Side::West), 0, 0, {}};
      seg.side(grid::Side::West) = {0, partner, static_cast<int>(grid::Side::East), 0, 0, {}};
      spec.segments.push_back(seg);
    }
    const std::string stem = "foil" + std::to_string(ns);
    std::ofstream(dir / (stem + ".inp")) << grid::format_deck(spec);
    std::ostringstream cs;
    cs << "[grid]\nfile = \"" << stem << ".inp\"\n[body]\nsegment = 1\nside = \"south\"\nchord = "
       << grid::conformal_chord(sec) << "\n";
    if (ns == 2) cs << "continue = [[2, \"south\"]]\n";
    for (int s = 1; s <= ns; ++s)
      cs << "[[boundary]]\nsegment = " << s << "\nside = \"south\"\ncondition = \"body\"\n[[boundary]]\nsegment = " << s
         << "\nside = \"north\"\ncondition = \"vortex\"\n";
    cs << "[wake]\nsegment = " << ns << "\nside = \"east\"\nkutta = true\nvortex_centre = [0.0, 0.0]\n";
    std::ofstream(dir / (stem + ".toml")) << cs.str();
    std::ostringstream out, err;
    ASSERT_EQ(app::run_segwave({"run", (dir / (stem + ".toml")).string(), "--out", (dir / stem).string()}, out, err), 0)
        << err.str();
    nlohmann::json j;
    std::ifstream(dir / stem / "summary.json") >> j;
    cl[ns - 1] = j["lift_coefficient"].get<double>();
  }
  std::printf("two-segment foil from decks: CL %.9f (1 segment), %.9f (2 segments)\n", cl[0], cl[1]);
  EXPECT_NEAR(cl[1], cl[0], 1e-6);
  EXPECT_GT(cl[0], 1.0);  // exact unbounded 1.218; the far field at 3.6 a confines the flow
}
