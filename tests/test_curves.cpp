#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "gauss_legendre.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/core/error.hpp"

using namespace segwave::grid;
constexpr double pi = std::numbers::pi;

namespace {

// Independent 16-point Gauss-Legendre composite rule (nodes computed by Newton on P_16).
double integrate(const std::function<double(double)>& f, double a, double b, int panels) {
  static const auto rule = test_quadrature::gauss_legendre(16);
  double sum = 0;
  const double h = (b - a) / panels;
  for (int k = 0; k < panels; ++k) {
    const double m = a + (k + 0.5) * h;
    for (const auto& [x, w] : rule) sum += w * f(m + 0.5 * h * x) * 0.5 * h;
  }
  return sum;
}

}  // namespace

TEST(Curves, CircleLengthIsTwoPiR) {
  const Curve c = make_circle({1.0, -2.0}, 0.75);
  EXPECT_NEAR(c.length(), 2 * pi * 0.75, 1e-13);
  EXPECT_TRUE(c.closed());
  // Arc-length parametrisation: the point at t = 0.25 is a quarter turn away.
  const Point p = c.point_at(0.25);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, -2.0 + 0.75, 1e-12);
  const Curve arc = make_arc({0, 0}, 2.0, 0.0, pi / 3);
  EXPECT_NEAR(arc.length(), 2.0 * pi / 3, 1e-13);
}

TEST(Curves, Naca0012LengthAgainstIndependentIntegration) {
  // Analytic derivative of the symmetric section in beta: x = (1 + cos b)/2, y = +-y_t(x).
  const double t = 0.12;
  const auto speed = [t](double b) {
    const double x = 0.5 * (1 + std::cos(b)), dx = -0.5 * std::sin(b);
    // d y_t / d beta with sqrt(x) = |cos(b/2)|, d sqrt(x)/d beta = -sign(cos(b/2)) sin(b/2)/2
    const double dsx = -0.5 * std::sin(0.5 * b) * (std::cos(0.5 * b) >= 0 ? 1.0 : -1.0);
    const double dyt = 5 * t * (0.2969 * dsx + (-0.1260 - 2 * 0.3516 * x + 3 * 0.2843 * x * x - 4 * 0.1036 * x * x * x) * dx);
    return std::hypot(dx, dyt);  // the sign of y does not change |P'|
  };
  const double reference = integrate(speed, 0.0, pi, 64) + integrate(speed, pi, 2 * pi, 64);
  const Curve c = make_naca("0012", TrailingEdge::Sharp);
  EXPECT_NEAR(c.length(), reference, 1e-11 * reference);
  EXPECT_GT(reference, 2.03);  // sanity: a 12 % section is about 2 % longer than twice its chord
  EXPECT_LT(reference, 2.05);
  // Chord and placement: 2 chords, 10 degrees; the length scales, the TE rotates down.
  const Curve d = make_naca("0012", TrailingEdge::Sharp, {2.0, 10.0, {0.5, 0.0}});
  EXPECT_NEAR(d.length(), 2 * reference, 2e-11 * reference);
  const Point te = d.point_at(0.0);
  EXPECT_NEAR(te.x, 0.5 + 2 * std::cos(10 * pi / 180), 1e-12);
  EXPECT_NEAR(te.y, -2 * std::sin(10 * pi / 180), 1e-12);
  std::printf("NACA 0012 perimeter: Curve %.15f, independent %.15f\n", c.length(), reference);
}

TEST(Curves, NacaSectionsStandardValues) {
  // NACA 0012 half thickness at x = 0.3: 0.06002 (Abbott & von Doenhoff tabulate 6.002 % chord).
  EXPECT_NEAR(naca_surface_point("0012", TrailingEdge::Blunt, 0.3, FoilSurface::Upper).y, 0.060025, 2e-5);
  // Blunt TE thickness 2 * 5 * 0.12 * (0.2969-0.126-0.3516+0.2843-0.1015) = 0.00252.
  EXPECT_NEAR(naca_surface_point("0012", TrailingEdge::Blunt, 1.0, FoilSurface::Upper).y, 0.00126, 1e-6);
  EXPECT_NEAR(naca_surface_point("0012", TrailingEdge::Sharp, 1.0, FoilSurface::Upper).y, 0.0, 1e-15);
  // NACA 2412: max camber 2 % at 40 %: mean of upper/lower at x = 0.4 is 0.02 (thickness is
  // perpendicular to the camber line, whose slope is zero there).
  const Point u = naca_surface_point("2412", TrailingEdge::Sharp, 0.4, FoilSurface::Upper);
  const Point l = naca_surface_point("2412", TrailingEdge::Sharp, 0.4, FoilSurface::Lower);
  EXPECT_NEAR(0.5 * (u.y + l.y), 0.02, 1e-12);
  // NACA 23012: camber at the junction x = m = 0.2025 is k1 m^3 (1 - m) / 6 (the thickness
  // offsets cancel to O(slope^2)); the maximum camber, 1.84 %, is at x = m (1 - sqrt(m/3)) = 0.15.
  const Point u5 = naca_surface_point("23012", TrailingEdge::Sharp, 0.2025, FoilSurface::Upper);
  const Point l5 = naca_surface_point("23012", TrailingEdge::Sharp, 0.2025, FoilSurface::Lower);
  EXPECT_NEAR(0.5 * (u5.y + l5.y), 15.957 * std::pow(0.2025, 3) * (1 - 0.2025) / 6, 1e-5);
  const Point u6 = naca_surface_point("23012", TrailingEdge::Sharp, 0.15, FoilSurface::Upper);
  const Point l6 = naca_surface_point("23012", TrailingEdge::Sharp, 0.15, FoilSurface::Lower);
  EXPECT_NEAR(0.5 * (u6.y + l6.y), 0.01839, 2e-5);
  const Curve blunt = make_naca("23012", TrailingEdge::Blunt);
  EXPECT_FALSE(blunt.closed());
  EXPECT_GT(blunt.point_at(0.0).y - blunt.point_at(1.0).y, 0.002);
  EXPECT_THROW(make_naca("23112", TrailingEdge::Sharp), segwave::Error);
  try {
    (void)make_naca("00x2", TrailingEdge::Sharp);
    FAIL();
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("00x2"), std::string::npos);
  }
}

TEST(Curves, JoukowskiCircleMapsToClosedSectionWithCusp) {
  const ConformalSection j = joukowski(0.1, 0.05);
  const Curve c = make_conformal_section(j);
  EXPECT_TRUE(c.closed());
  const Point te0 = c.point_at(0.0), te1 = c.point_at(1.0);
  EXPECT_NEAR(te0.x, 2.0, 1e-14);  // z = 2c at zeta = c
  EXPECT_NEAR(te0.y, 0.0, 1e-14);
  EXPECT_NEAR(std::hypot(te1.x - te0.x, te1.y - te0.y), 0.0, 1e-12);
  EXPECT_EQ(std::abs(j.derivative({1.0, 0.0})), 0.0);
  // Cusp: the tangents of upper and lower surface just off the TE are (anti)parallel.
  const double dt = 1e-4;
  const Point tu = c.tangent_at(dt), tl = c.tangent_at(1 - dt);
  const double angle = std::acos(std::clamp(-(tu.x * tl.x + tu.y * tl.y), -1.0, 1.0));
  EXPECT_LT(angle, 0.02);
  // Derivative matches a finite difference of the map off the circle.
  const std::complex<double> z0{0.3, 1.7}, h{1e-6, 0.0};
  const std::complex<double> fd = (j.map(z0 + h) - j.map(z0 - h)) / (2.0 * h);
  EXPECT_LT(std::abs(fd - j.derivative(z0)), 1e-8);
  // Joukowski from the general Karman-Trefftz formula equals zeta + 1/zeta.
  EXPECT_LT(std::abs(j.map(z0) - (z0 + 1.0 / z0)), 1e-13);
  std::printf("Joukowski: length %.6f, cusp angle at dt=1e-4: %.3e rad\n", c.length(), angle);
}

TEST(Curves, KarmanTrefftzTrailingEdgeAngle) {
  const double tau = 20 * pi / 180;
  const ConformalSection kt{{-0.08, 0.06}, 1.0, tau};
  const Curve c = make_conformal_section(kt);
  EXPECT_NEAR(c.point_at(0.0).x, kt.exponent(), 1e-14);  // z = n c at the TE
  const double dt = 1e-6;
  const Point tu = c.tangent_at(dt), tl = c.tangent_at(1 - dt);
  const double angle = std::acos(std::clamp(-(tu.x * tl.x + tu.y * tl.y), -1.0, 1.0));
  EXPECT_NEAR(angle, tau, 2e-3);
  std::printf("Karman-Trefftz: TE angle %.5f rad, expected %.5f\n", angle, tau);
}

TEST(Curves, PolylineFileErrorsNameFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_curves";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "good.txt");
    f << "# square\n0 0\n1 0  # comment\n\n1 1\n0 1\n";
  }
  const Curve sq = make_polyline_from_file(dir / "good.txt", Closure::Closed);
  EXPECT_NEAR(sq.length(), 4.0, 1e-15);
  const Point p = sq.point_at(0.625);  // 2.5 along: on the third edge
  EXPECT_NEAR(p.x, 0.5, 1e-15);
  EXPECT_NEAR(p.y, 1.0, 1e-15);
  EXPECT_NEAR(make_polyline_from_file(dir / "good.txt", Closure::Open).length(), 3.0, 1e-15);
  {
    std::ofstream f(dir / "repeat.txt");
    f << "0 0\n1 0\n1 0\n";
  }
  try {
    (void)make_polyline_from_file(dir / "repeat.txt", Closure::Open);
    FAIL();
  } catch (const segwave::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("repeat.txt:3"), std::string::npos) << m;
    EXPECT_NE(m.find("point 2"), std::string::npos) << m;
  }
  {
    std::ofstream f(dir / "bad.txt");
    f << "0 0\n1 zero\n";
  }
  try {
    (void)read_point_file(dir / "bad.txt");
    FAIL();
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Curve::polyline("p", {{0, 0}, {0, 0}}, Closure::Open), segwave::Error);
}
