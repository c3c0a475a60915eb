#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <algorithm>
#include <functional>

#include "segwave/grid/curve.hpp"
#include "segwave/grid/distribution.hpp"
#include "segwave/core/error.hpp"

using namespace segwave::grid;

namespace {

void expect_distribution(const std::vector<double>& t, int np, const char* what) {
  ASSERT_EQ(static_cast<int>(t.size()), np) << what;
  EXPECT_EQ(t.front(), 0.0) << what;
  EXPECT_EQ(t.back(), 1.0) << what;
  for (std::size_t k = 1; k < t.size(); ++k) ASSERT_GT(t[k], t[k - 1]) << what << " at " << k;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const segwave::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Distribution, EvenAndEvalf) {
  const auto t = even_distribution(11);
  expect_distribution(t, 11, "even");
  EXPECT_DOUBLE_EQ(t[3], 0.3);
  const auto v = parse_distribution("0, 0.1 0.35,1");
  expect_distribution(v, 4, "inline");
  EXPECT_EQ(v[2], 0.35);
  const std::string m = error_of([] { (void)parse_distribution("0 0.4 0.3 1"); });
  EXPECT_NE(m.find("0.3"), std::string::npos) << m;
  EXPECT_NE(m.find("value 2"), std::string::npos) << m;
  EXPECT_NE(error_of([] { (void)parse_distribution("0 0.5 1.2"); }).find("1.2"), std::string::npos);
  EXPECT_NE(error_of([] { (void)even_distribution(1); }).find("np = 1"), std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_dist";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "d.txt");
    f << "# distribution\n0\n0.05 0.2\n0.6, 1\n";
  }
  expect_distribution(read_distribution_file(dir / "d.txt"), 5, "file");
  {
    std::ofstream f(dir / "bad.txt");
    f << "0\n0.5\nhalf\n1\n";
  }
  EXPECT_NE(error_of([&] { (void)read_distribution_file(dir / "bad.txt"); }).find("bad.txt:3"), std::string::npos);
}

TEST(Distribution, GeometricHitsFirstSpacingAndCount) {
  for (const double first : {1e-4, 0.01, 0.05, 0.2}) {
    const auto t = geometric_by_first(41, first);
    expect_distribution(t, 41, "geometric");
    EXPECT_NEAR(t[1] - t[0], first, 1e-13 * std::max(1.0, 1.0 / first) * first + 1e-15);
    const double r = geometric_ratio_for_first(41, first);
    EXPECT_NEAR((t[2] - t[1]) / (t[1] - t[0]), r, 1e-9);
  }
  const auto g = geometric_by_ratio(6, 2.0);  // 1 2 4 8 16 / 31
  EXPECT_NEAR(g[1], 1.0 / 31, 1e-15);
  EXPECT_NEAR(g[5] - g[4], 16.0 / 31, 1e-15);
  EXPECT_NE(error_of([] { (void)geometric_by_first(11, 1.5); }).find("1.5"), std::string::npos);
  EXPECT_NE(error_of([] { (void)geometric_by_first(11, -0.1); }).find("-0.1"), std::string::npos);
}

TEST(Distribution, ExponentialContractionEquation50) {
  const auto t = exponential_contraction(21, 3.0);
  expect_distribution(t, 21, "exponential");
  EXPECT_NEAR(t[10], std::expm1(1.5) / std::expm1(3.0), 1e-15);
  const double k = exponential_k_for_first(21, 0.002);
  const auto u = exponential_contraction(21, k);
  EXPECT_NEAR(u[1], 0.002, 1e-14);
  // k < 0 clusters at the far end.
  const auto w = exponential_contraction(21, -3.0);
  EXPECT_LT(w[20] - w[19], w[1] - w[0]);
}

TEST(Distribution, VinokurHitsBothEndSpacingsExactly) {
  struct Case {
    int np;
    double first, last;
  };
  for (const Case c : {Case{41, 1e-3, 1e-2}, Case{41, 0.01, 0.001}, Case{21, 0.04, 0.07}, Case{101, 1e-5, 0.05},
                       Case{11, 0.15, 0.12} /* tan branch: both larger than 1/(np-1) */}) {
    const auto t = vinokur_two_sided(c.np, c.first, c.last);
    expect_distribution(t, c.np, "vinokur");
    EXPECT_NEAR((t[1] - t[0]) / c.first, 1.0, 1e-12) << c.np << " " << c.first;
    EXPECT_NEAR((t.back() - t[t.size() - 2]) / c.last, 1.0, 1e-12) << c.np << " " << c.last;
  }
  for (const double first : {1e-4, 0.01, 0.2}) {
    const auto t = vinokur_one_sided(31, first);
    expect_distribution(t, 31, "vinokur one-sided");
    EXPECT_NEAR((t[1] - t[0]) / first, 1.0, 1e-12);
  }
  const std::string m = error_of([] { (void)vinokur_two_sided(21, 0.6, 0.5); });
  EXPECT_NE(m.find("0.6"), std::string::npos) << m;
  EXPECT_NE(error_of([] { (void)vinokur_two_sided(21, 0.0, 0.1); }).find("first spacing = 0"), std::string::npos);
}

TEST(Distribution, ZonesTileAndFollowTheirKinds) {
  const std::vector<Zone> zones{{0.0, 0.2, Zone::Kind::Expanding, 1.2, 0},
                                {0.2, 0.7, Zone::Kind::Constant, 1.0, 0},
                                {0.7, 1.0, Zone::Kind::Contracting, 1.1, 0}};
  const auto t = zones_distribution(zones, 51);
  expect_distribution(t, 51, "zones");
  // 50 intervals shared 10 / 25 / 15; zone boundaries are points.
  EXPECT_NEAR(t[10], 0.2, 1e-15);
  EXPECT_NEAR(t[35], 0.7, 1e-15);
  const auto ds = spacings(t);
  EXPECT_NEAR(ds[1] / ds[0], 1.2, 1e-12);
  EXPECT_NEAR(ds[20], 0.02, 1e-15);
  EXPECT_NEAR(ds[49] / ds[48], 1 / 1.1, 1e-12);
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_dist_zones";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "zones.txt");
    f << "# start end kind ratio\n0 0.5 expand 1.05\n0.5 1 contract 1.05\n";
  }
  const auto z = read_zones_file(dir / "zones.txt");
  ASSERT_EQ(z.size(), 2u);
  expect_distribution(zones_distribution(z, 41), 41, "zones file");
  {
    std::ofstream f(dir / "gap.txt");
    f << "0 0.4 constant\n0.5 1 constant\n";
  }
  const std::string m = error_of([&] { (void)zones_distribution(read_zones_file(dir / "gap.txt"), 11); });
  EXPECT_NE(m.find("line 2"), std::string::npos) << m;
  EXPECT_NE(m.find("0.4"), std::string::npos) << m;
}

TEST(Distribution, OnCurve) {
  const Curve c = make_line({0, 0}, {4, 0});
  const auto p = distribute_on_curve(c, geometric_by_first(9, 0.01));
  ASSERT_EQ(p.size(), 9u);
  EXPECT_NEAR(p[1].x, 0.04, 1e-14);
  EXPECT_EQ(p.back().x, 4.0);
  const Curve circle = make_circle({0, 0}, 1.0);
  const auto q = distribute_on_curve(circle, even_distribution(5));
  EXPECT_NEAR(q[2].x, -1.0, 1e-12);
}

// ------------------------------------------------------------------ segwave distribute

#include <sstream>

#include "commands.hpp"

namespace {

int run(const std::vector<std::string>& args, std::string& out, std::string& err) {
  std::ostringstream o, e;
  const int status = segwave::app::run_segwave(args, o, e);
  out = o.str();
  err = e.str();
  return status;
}

std::vector<std::vector<double>> read_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'i') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    std::vector<double> r;
    double v;
    while (f >> v) r.push_back(v);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST(DistributeCommand, StretchOnNacaWritesPointsWithExactSpacings) {
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_distribute";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string out, err;
  const auto file = (dir / "naca.csv").string();
  ASSERT_EQ(run({"distribute", "stretch", "--kind", "vinokur", "--np", "61", "--first", "0.001", "--last", "0.02",
                 "--curve", "naca:0012", "--chord", "2", "--out", file, "--no-png"},
                out, err),
            0)
      << err;
  const auto rows = read_rows(file);
  ASSERT_EQ(rows.size(), 61u);
  const double ds0 = rows[1][2] - rows[0][2], ds1 = rows[60][2] - rows[59][2];
  EXPECT_NEAR(ds0, 0.001, 1e-12);
  EXPECT_NEAR(ds1, 0.02, 1e-12);
  // Points lie on the curve at the printed arc length: the TE of a 2-chord section is (2, 0).
  EXPECT_NEAR(rows[0][3], 2.0, 1e-12);
  EXPECT_NE(out.find("length 4.079"), std::string::npos) << out;
}

TEST(DistributeCommand, EvenOnCircleWithPicture) {
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_distribute_circle";
  std::filesystem::create_directories(dir);
  std::string out, err;
  const auto file = (dir / "circle.txt").string();
  std::filesystem::remove(dir / "circle.png");
  ASSERT_EQ(run({"distribute", "even", "--np", "9", "--curve", "circle:0,0,2", "--out", file}, out, err), 0) << err;
  const auto rows = read_rows(file);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_NEAR(rows[4][3], -2.0, 1e-12);  // half way round
  EXPECT_NEAR(rows[4][4], 0.0, 1e-12);
  // The picture is made, or skipped with a clear message when no matplotlib is available.
  const bool png = std::filesystem::exists(dir / "circle.png");
  EXPECT_TRUE(png || err.find("picture skipped") != std::string::npos) << err;
  if (png) {
    EXPECT_GT(std::filesystem::file_size(dir / "circle.png"), 10000u);
  }
}

TEST(DistributeCommand, InvalidInputWritesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_distribute_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string out, err;
  const auto file = (dir / "p.txt").string();
  EXPECT_EQ(run({"distribute", "stretch", "--kind", "geometric", "--np", "21", "--first", "5", "--curve",
                 "line:0,0,4,0", "--out", file},
                out, err),
            1);
  EXPECT_NE(err.find("--first 5"), std::string::npos) << err;
  EXPECT_NE(err.find("curve length 4"), std::string::npos) << err;
  EXPECT_EQ(run({"distribute", "evalf", "--values", "0,0.5,0.4,1", "--out", file}, out, err), 1);
  EXPECT_NE(err.find("0.4"), std::string::npos) << err;
  EXPECT_EQ(run({"distribute", "even", "--np", "1", "--out", file}, out, err), 1);
  EXPECT_NE(err.find("np = 1"), std::string::npos) << err;
  {
    std::ofstream f(dir / "rep.txt");
    f << "0 0\n1 1\n1 1\n2 0\n";
  }
  EXPECT_EQ(run({"distribute", "even", "--np", "5", "--curve", "file:" + (dir / "rep.txt").string(), "--out", file}, out, err), 1);
  EXPECT_NE(err.find("rep.txt:3"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(dir / "p.png"));
}

TEST(DistributeCommand, HelpOnEachVerb) {
  for (const std::string verb : {"even", "evalf", "zones", "stretch"}) {
    std::string out, err;
    EXPECT_EQ(run({"distribute", verb, "--help"}, out, err), 0) << verb;
    EXPECT_NE(out.find("--curve"), std::string::npos) << verb << out;
    if (verb == "stretch") {
      EXPECT_NE(out.find("vinokur"), std::string::npos);
    }
    if (verb == "zones") {
      EXPECT_NE(out.find("expand"), std::string::npos);
    }
  }
}

#include "segwave/postprocess/plot.hpp"

TEST(PlotHelper, MissingScriptIsSkippedWithAMessage) {
  EXPECT_FALSE(segwave::postprocess::find_script("no_such_script.py").has_value());
  EXPECT_TRUE(segwave::postprocess::find_script("plot_distribution.py").has_value());
  const auto r = segwave::postprocess::run_plot_script("no_such_script.py", {"a"});
  EXPECT_FALSE(r.made);
  EXPECT_NE(r.message.find("picture skipped"), std::string::npos) << r.message;
}
