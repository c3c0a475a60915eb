// Elliptic generation on segmented grids: exactness, convergence order, control,
// solver agreement, fixed sides, irregular junctions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "grid_fixtures.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/quality.hpp"

using namespace segwave;
using namespace segwave::grid;
using segwave::test::Box;

namespace {

Point sheared(int I, int J) { return {0.1 * I + 0.03 * J, 0.07 * J - 0.01 * I}; }

void perturb_free_points(const Linking& L, Coordinates& xy, double amount, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (int g = 0; g < L.n_points(); ++g)
    if (L.kind(g) != PointKind::Fixed) {
      xy.x[g] += u(rng);
      xy.y[g] += u(rng);
    }
}

double max_error_to_map(const test::Partition& P, const Linking& L, const Coordinates& xy) {
  double e = 0;
  for (int s = 0; s < L.n_segments(); ++s)
    for (int j = 0; j < L.jl(s); ++j)
      for (int i = 0; i < L.il(s); ++i) {
        const auto [I, J] = P.map[s][j * L.il(s) + i];
        const Point p = sheared(I, J);
        const int g = L.global(s, i, j);
        e = std::max(e, std::hypot(xy.x[g] - p.x, xy.y[g] - p.y));
      }
  return e;
}

GenerationOptions fast(double tol = 1e-12) {
  GenerationOptions o;
  o.tolerance = tol;
  o.max_iterations = 100;
  return o;
}

}  // namespace

struct SplitCase {
  const char* name;
  std::vector<Box> boxes;
};

class RectangleSplit : public ::testing::TestWithParam<SplitCase> {};

// A uniform (affine) grid solves the discrete equations exactly, whatever the split.
TEST_P(RectangleSplit, GivesTheUniformGridInEveryOrientation) {
  const auto P = test::partition(17, 11, sheared, GetParam().boxes, 2);
  const Linking L = Linking::build(P.spec);
  for (SolverKind solver : {SolverKind::PicardLu, SolverKind::NewtonKrylov, SolverKind::Sor}) {
    Coordinates xy = initial_coordinates(P.spec, L);
    perturb_free_points(L, xy, 0.02);
    EllipticGenerator gen(L);
    GenerationOptions o = fast();
    o.solver = solver;
    o.sor_absolute_test = true;
    o.sor.max_iterations = 20000;
    const auto r = gen.generate(laplace_control(L), xy, o);
    EXPECT_TRUE(r.converged) << GetParam().name;
    EXPECT_LT(max_error_to_map(P, L, xy), 1e-10) << GetParam().name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Splits, RectangleSplit,
    ::testing::Values(
        SplitCase{"two side by side, second rotated 180 (reversed match)", {{0, 9, 0, 10, 0}, {8, 16, 0, 10, 2}}},
        SplitCase{"three in a row, rotated 0/1/3", {{0, 6, 0, 10, 0}, {5, 11, 0, 10, 1}, {10, 16, 0, 10, 3}}},
        SplitCase{"2 x 2 with a regular 4-junction, all rotations",
                  {{0, 8, 0, 5, 0}, {7, 16, 0, 5, 1}, {0, 8, 4, 10, 3}, {7, 16, 4, 10, 2}}}),
    [](const auto& param_info) { return "case" + std::to_string(param_info.index); });

TEST(Elliptic, FixedSidesAreUnchangedToTheLastBitAndMatchedSidesCoincide) {
  auto curved = [](int I, int J) {
    const double x = 0.1 * I, t = 0.1 * J;
    return Point{x + 0.05 * std::sin(3 * t), t + 0.1 * std::sin(2 * x)};
  };
  const auto P = test::partition(21, 13, curved, {{0, 8, 0, 12, 0}, {7, 14, 0, 12, 2}, {13, 20, 0, 12, 1}});
  const Linking L = Linking::build(P.spec);
  Coordinates xy = initial_coordinates(P.spec, L);
  EllipticGenerator gen(L);
  const auto r = gen.generate(laplace_control(L), xy, fast());
  ASSERT_TRUE(r.converged);
  const auto blocks = grid_blocks(L, xy);
  for (int s = 0; s < L.n_segments(); ++s) {
    const SegmentSpec& seg = P.spec.segments[s];
    for (Side side : all_sides) {
      const SideSpec& sd = seg.side(side);
      for (int k = 0; k < seg.n_side_points(side); ++k) {
        const LocalPoint p = side_local(s, seg.il, seg.jl, side, k, 0);
        const double x = blocks[s].x[p.j * seg.il + p.i], y = blocks[s].y[p.j * seg.il + p.i];
        if (sd.fixed()) {
          EXPECT_EQ(x, sd.points[k].x);  // bit-for-bit
          EXPECT_EQ(y, sd.points[k].y);
        } else {  // the matched side is the partner's first interior line
          const int t = sd.mseg - 1;
          const int kp = sd.msid < 0 ? seg.n_side_points(side) - 1 - k : k;
          const LocalPoint q = side_local(t, L.il(t), L.jl(t), static_cast<Side>(std::abs(sd.msid)), kp, 1);
          EXPECT_EQ(x, blocks[t].x[q.j * L.il(t) + q.i]);
          EXPECT_EQ(y, blocks[t].y[q.j * L.il(t) + q.i]);
        }
      }
    }
  }
}

namespace {
// Self-matched O-grid annulus 1 < r < e, Laplace generation; exact map r = e^eta.
double annulus_error(int m) {
  const int nt = 16 * m, nr = 4 * m + 1;
  const double R = std::exp(1.0), pi = std::numbers::pi;
  GridSpec spec;
  SegmentSpec seg;
  seg.number = 1;
  seg.il = nt + 2;  // two-line overlap of the East-West self-match
  seg.jl = nr;
  auto ring = [&](double r) {
    std::vector<Point> p;
    for (int i = 0; i < seg.il; ++i) p.push_back({r * std::cos(2 * pi * i / nt), r * std::sin(2 * pi * i / nt)});
    return p;
  };
  seg.side(Side::South) = {1, 0, 0, 0, 0, ring(1.0)};
  seg.side(Side::North) = {1, 0, 0, 0, 0, ring(R)};
  seg.side(Side::East) = {0, 1, static_cast<int>(Side::West), 0, 0, {}};
  seg.side(Side::West) = {0, 1, static_cast<int>(Side::East), 0, 0, {}};
  spec.segments.push_back(seg);
  const Linking L = Linking::build(spec);
  Coordinates xy = initial_coordinates(spec, L);
  EllipticGenerator gen(L);
  const auto r = gen.generate(laplace_control(L), xy, fast(1e-13));
  EXPECT_TRUE(r.converged);
  double e = 0;
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nt; ++i) {
      const double rr = std::exp(static_cast<double>(j) / (nr - 1)), th = 2 * pi * i / nt;
      const int g = L.global(0, i, j);
      e = std::max(e, std::hypot(xy.x[g] - rr * std::cos(th), xy.y[g] - rr * std::sin(th)));
    }
  return e;
}
}  // namespace

TEST(Elliptic, AnnulusApproachesTheLogPolarMapAtSecondOrder) {
  const double e1 = annulus_error(1), e2 = annulus_error(2), e4 = annulus_error(4);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e4);
  RecordProperty("errors", std::to_string(e1) + " " + std::to_string(e2) + " " + std::to_string(e4));
  EXPECT_LT(e4, e2);
  EXPECT_NEAR(p1, 2.0, 0.25) << e1 << " " << e2;
  EXPECT_NEAR(p2, 2.0, 0.15) << e2 << " " << e4;
}

namespace {
// Unit square, 21 x 21; East and West sides carry a geometric distribution (ratio 1.15).
GridSpec stretched_square(bool control) {
  const int n = 21;
  std::vector<double> t(n, 0.0);
  double d = 1.0;
  for (int k = 1; k < n; ++k) t[k] = t[k - 1] + (d *= 1.15);
  for (double& v : t) v /= t[n - 1];
  GridSpec spec;
  SegmentSpec seg;
  seg.number = 1;
  seg.il = seg.jl = n;
  for (int k = 0; k < n; ++k) {
    seg.side(Side::West).points.push_back({0.0, t[k]});
    seg.side(Side::East).points.push_back({1.0, t[k]});
    seg.side(Side::South).points.push_back({static_cast<double>(k) / (n - 1), 0.0});
    seg.side(Side::North).points.push_back({static_cast<double>(k) / (n - 1), 1.0});
  }
  seg.side(Side::West).ntyp = seg.side(Side::East).ntyp = 1;
  seg.side(Side::South).ntyp = seg.side(Side::North).ntyp = 2;
  if (control) {
    seg.side(Side::West).kseg = 1, seg.side(Side::West).ksid = 3;
    seg.side(Side::East).kseg = 1, seg.side(Side::East).ksid = 1;
  }
  spec.segments.push_back(seg);
  return spec;
}

double eta_line_deviation(bool control) {
  const GridSpec spec = stretched_square(control);
  const Linking L = Linking::build(spec);
  Coordinates xy = initial_coordinates(spec, L);
  perturb_free_points(L, xy, 0.01);
  EllipticGenerator gen(L);
  const auto r = gen.generate(control_functions(spec, L, xy), xy, fast());
  EXPECT_TRUE(r.converged);
  double dev = 0;
  const auto& west = spec.segments[0].side(Side::West).points;
  for (int j = 0; j < 21; ++j)
    for (int i = 0; i < 21; ++i) dev = std::max(dev, std::abs(xy.y[L.global(0, i, j)] - west[j].y));
  return dev;
}
}  // namespace

TEST(Elliptic, ControlKeepsTheBoundarySpacingOnInteriorLines) {
  // The INMESH report's Figures 1/2: with control, every interior eta line keeps the East/West
  // distribution; without control (Laplace) the lines drift towards uniform spacing.
  EXPECT_LT(eta_line_deviation(true), 1e-10);
  EXPECT_GT(eta_line_deviation(false), 0.05);
}

TEST(Elliptic, SorFastAndNewtonSolversReachTheSameGrid) {
  auto bump = [](int I, int J) {
    const double x = 3.0 * I / 30.0;
    const double floor = (x > 1 && x < 2) ? 0.1 * std::pow(std::sin(std::numbers::pi * (x - 1)), 2) : 0.0;
    const double t = std::pow(static_cast<double>(J) / 12.0, 1.3);
    return Point{x, floor + t * (1 - floor)};
  };
  const auto P = test::partition(31, 13, bump, {{0, 16, 0, 12, 0}, {15, 30, 0, 12, 1}});
  auto spec = P.spec;
  for (auto& seg : spec.segments)  // control from each segment's own fixed sides where they exist
    for (Side side : all_sides)
      if (seg.side(side).fixed()) seg.side(side).kseg = seg.number, seg.side(side).ksid = static_cast<int>(side);
  const Linking L = Linking::build(spec);
  Coordinates a = initial_coordinates(spec, L), b = a, c = a, d = a;
  const ControlSet ctl = control_functions(spec, L, a);
  EllipticGenerator gen(L);
  GenerationOptions o = fast(1e-13);
  ASSERT_TRUE(gen.generate(ctl, a, o).converged);
  o.solver = SolverKind::NewtonKrylov;
  ASSERT_TRUE(gen.generate(ctl, c, o).converged);
  // The default of `segwave grid`: Newton converges here, so it produces the grid.
  o.solver = SolverKind::Automatic;
  const GenerationResult automatic = gen.generate(ctl, d, o);
  ASSERT_TRUE(automatic.converged);
  EXPECT_EQ(automatic.used, SolverKind::NewtonKrylov);
  EXPECT_EQ(automatic.discarded_newton_iterations, 0);
  o.solver = SolverKind::Sor;
  o.sor_absolute_test = true;
  o.sor.max_iterations = 50000;
  o.sor.relaxation = 1.7;
  ASSERT_TRUE(gen.generate(ctl, b, o).converged);
  double ds = 0, dn = 0, da = 0;
  for (int g = 0; g < L.n_points(); ++g) {
    ds = std::max(ds, std::hypot(a.x[g] - b.x[g], a.y[g] - b.y[g]));
    dn = std::max(dn, std::hypot(a.x[g] - c.x[g], a.y[g] - c.y[g]));
    da = std::max(da, std::hypot(a.x[g] - d.x[g], a.y[g] - d.y[g]));
  }
  EXPECT_LT(ds, 1e-9);
  EXPECT_LT(dn, 1e-11);  // both to a max point change of 1e-13
  EXPECT_LT(da, 1e-11);
}

TEST(Elliptic, WarmStartFromTheConvergedGridTakesOneStep) {
  const GridSpec spec = stretched_square(true);
  const Linking L = Linking::build(spec);
  Coordinates xy = initial_coordinates(spec, L);
  EllipticGenerator gen(L);
  const ControlSet ctl = control_functions(spec, L, xy);
  ASSERT_TRUE(gen.generate(ctl, xy, fast()).converged);
  const auto again = gen.generate(ctl, xy, fast());
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 1);
  EXPECT_EQ(again.n_factorisations, 0);  // the factorisation of the previous call is reused
}

class IrregularJunction : public ::testing::TestWithParam<int> {};

// N segments meeting at the centre of a regular N-gon. For N != 4 the junction is a
// polygonal N-sided cell of irregular points, which stay free: by the rotational
// symmetry of the input the converged polygon is regular and centred.
TEST_P(IrregularJunction, StaysFreeAndSymmetricWithoutFolds) {
  const int N = GetParam(), n = 9;
  const GridSpec spec = test::polygon_segments(N, n);
  const Linking L = Linking::build(spec);
  EXPECT_EQ(L.junction_polygons().size(), N == 4 ? 0u : 1u);
  Coordinates xy = initial_coordinates(spec, L);
  EllipticGenerator gen(L);
  const auto r = gen.generate(laplace_control(L), xy, fast());
  ASSERT_TRUE(r.converged);
  const GridQuality q = grid_quality(spec, L, xy);
  EXPECT_EQ(q.overall.n_folded, 0);
  EXPECT_GT(q.overall.min_jacobian, 0.0);
  if (N != 4) {
    const auto& poly = L.junction_polygons()[0];
    ASSERT_EQ(static_cast<int>(poly.size()), N);
    double cx = 0, cy = 0, r0 = -1;
    for (int g : poly) {
      EXPECT_EQ(L.kind(g), PointKind::Irregular);
      cx += xy.x[g] / N;
      cy += xy.y[g] / N;
    }
    EXPECT_NEAR(cx, 0.0, 1e-10);
    EXPECT_NEAR(cy, 0.0, 1e-10);
    for (int g : poly) {
      const double rr = std::hypot(xy.x[g], xy.y[g]);
      if (r0 < 0) r0 = rr;
      EXPECT_NEAR(rr, r0, 1e-10);
    }
    EXPECT_GT(r0, 0.01);  // a real cell, not collapsed
    EXPECT_LT(r0, 0.5);
  }
  // SOR reaches the same junction.
  Coordinates s = initial_coordinates(spec, L);
  GenerationOptions o = fast();
  o.solver = SolverKind::Sor;
  o.sor_absolute_test = true;
  o.sor.max_iterations = 20000;
  ASSERT_TRUE(gen.generate(laplace_control(L), s, o).converged);
  double d = 0;
  for (int g = 0; g < L.n_points(); ++g) d = std::max(d, std::hypot(s.x[g] - xy.x[g], s.y[g] - xy.y[g]));
  EXPECT_LT(d, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Valences, IrregularJunction, ::testing::Values(3, 4, 5, 6));
