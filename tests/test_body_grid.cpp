// The body-under-a-free-surface builder (grid/body_grid.hpp): the envelope of depths,
// incidences, thicknesses and cylinder sizes on two levels, the systematic refinement
// (nested boundary distributions and layers, exact halving of the surface spacing), the
// fixed point of the generator with the returned control, the roles, the errors, and the
// `segwave body-grid` command.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/core/error.hpp"
#include "segwave/coupling/moving_grid.hpp"
#include "segwave/grid/body_grid.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/elliptic.hpp"

namespace {

using namespace segwave;
using grid::BodyGrid;
using grid::BodyGridParameters;
using grid::Side;
using grid::SideRef;
namespace fs = std::filesystem;

// Duncan's foil (NACA 0012, chord 0.203 m, 5 deg, mid-chord 0.21 m deep) in a domain 2 m
// upstream, 4 m downstream, 1.5 m deep; the test levels are coarser than the case's.
BodyGridParameters duncan(double surface_spacing, int body_points) {
  BodyGridParameters p;
  p.section.naca = "0012";
  p.surface_spacing = surface_spacing;
  p.body_points = body_points;
  return p;
}

// Points of a side of the built grid in normal order.
std::vector<grid::Point> side_points(const BodyGrid& g, SideRef s) {
  std::vector<grid::Point> out;
  for (int p : g.grid.linking.side_points(s.segment, s.side)) out.push_back({g.grid.xy.x[p], g.grid.xy.y[p]});
  return out;
}

// The points along a list of sides merged across their two-point overlaps.
std::vector<grid::Point> chain(const BodyGrid& g, const std::vector<SideRef>& sides) {
  std::vector<int> ids;
  for (const SideRef& s : sides)
    for (int p : g.grid.linking.side_points(s.segment, s.side))
      if (std::find(ids.begin(), ids.end(), p) == ids.end()) ids.push_back(p);
  std::vector<grid::Point> out;
  for (int p : ids) out.push_back({g.grid.xy.x[p], g.grid.xy.y[p]});
  return out;
}

double dist(grid::Point a, grid::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

// Every grid of the envelope generates, folds nowhere, and its near-body layers reach the
// trailing edge's geometric limit: the two cells at a sharp edge share its exterior angle,
// so their scaled Jacobian is at most sin(half the edge angle) (0.144 for NACA 0012, 0.048
// for NACA 0004; 1 for the circle); the layers are within 3 % of it, and every other cell has a scaled
// Jacobian above 0.03. Levels 0 and 1 of a family whose level 0 has a 0.05 m surface spacing
// and 64 body points (the table at the case's resolutions is in docs/grid.md).
TEST(BodyGridEnvelope, EveryDepthIncidenceThicknessAndCylinderGenerates) {
  struct Case {
    std::string name;
    BodyGridParameters p;
  };
  std::vector<Case> cases;
  for (double h : {0.5, 1.0, 2.0, 4.0}) {
    Case c{"depth/c " + std::to_string(h), duncan(0.05, 64)};
    c.p.depth = h * c.p.chord;
    cases.push_back(c);
  }
  for (double a : {-5.0, 0.0, 10.0}) {
    Case c{"incidence " + std::to_string(a), duncan(0.05, 64)};
    c.p.incidence_deg = a;
    cases.push_back(c);
  }
  for (const char* t : {"0004", "0006", "0018"}) {
    Case c{std::string("NACA ") + t, duncan(0.05, 64)};
    c.p.section.naca = t;
    cases.push_back(c);
  }
  for (double r : {0.05, 0.1, 0.2, 0.3}) {  // the cylinder case's centre depth and domain
    Case c{"cylinder a/h " + std::to_string(r), duncan(0.05, 64)};
    c.p.section.kind = grid::SectionShape::Kind::Circle;
    c.p.depth = 0.4, c.p.chord = 2 * r * 0.4, c.p.incidence_deg = 0;
    c.p.upstream = 2.5, c.p.bottom = 1.2;
    cases.push_back(c);
  }
  for (const Case& c : cases)
    for (int level : {0, 1}) {
      BodyGridParameters p = c.p;
      p.level = level;
      SCOPED_TRACE(c.name + ", level " + std::to_string(level));
      BodyGrid g;
      ASSERT_NO_THROW(g = grid::build_body_grid(p));
      const auto& q = g.quality;
      std::printf("%-22s level %d: %6d points, min scaled J %.4f (layers %.4f, trailing-edge limit %.4f), "
                  "max skew at the body %.1f deg\n",
                  c.name.c_str(), level, g.grid.linking.n_points(), q.grid.overall.min_scaled_jacobian,
                  q.layers.min_scaled_jacobian, q.trailing_edge_limit, q.body_cells.max_boundary_skew_deg);
      EXPECT_FALSE(q.grid.folded());
      EXPECT_EQ(q.layers.n_folded, 0);
      EXPECT_GE(q.layers.min_scaled_jacobian, 0.97 * q.trailing_edge_limit);
      EXPECT_GE(q.grid.overall.min_scaled_jacobian, 0.03);
    }
}

// The circle over the users' envelope, 0.4 m deep in the cylinder cases' domain (-2.5 .. 4 m,
// the bottom at -1.2 m): a/h 0.05 to 0.3 with body points 64 to 384 and surface spacings
// 0.04 to 0.01 m, each family on levels 0 and 1 (level 1 doubles the body points and halves
// the spacing), and the weak cylinder a = 0.025 m with 384 body points. Every grid
// generates and folds nowhere; the body points are uniform in angle (every chord between
// neighbours 2 a sin(pi / N)); the cells on the body are near rectangles (scaled Jacobian
// above 0.99: the first layer is twice the body spacing, the normals radial), and every cell
// has a scaled Jacobian above 0.05 (the smallest measured, at the ring's five-sided
// junctions, 0.09 at 384 body points: docs/grid.md).
TEST(BodyGridEnvelope, CircleOverBodyPointsAndSurfaceSpacingsGenerates) {
  struct Family {
    double a, surface_spacing;
    int body_points;
    std::vector<int> levels;
  };
  const std::vector<Family> families{
      {0.02, 0.04, 192, {0, 1}},  // a/h 0.05: 192 and 384 body points, 0.04 and 0.02 m
      {0.04, 0.02, 64, {0, 1}},   // a/h 0.1: 64 and 128, 0.02 and 0.01 m
      {0.05, 0.04, 96, {0, 1}},   // the submerged-cylinder case's body
      {0.08, 0.04, 128, {0, 1}},  // a/h 0.2: 128 and 256
      {0.12, 0.02, 96, {0, 1}},   // a/h 0.3: 96 and 192, 0.02 and 0.01 m
      {0.025, 0.04, 384, {0}},    // the weak cylinder
  };
  for (const Family& f : families)
    for (int level : f.levels) {
      BodyGridParameters p;
      p.section.kind = grid::SectionShape::Kind::Circle;
      p.chord = 2 * f.a, p.depth = 0.4, p.incidence_deg = 0, p.upstream = 2.5, p.downstream = 4.0, p.bottom = 1.2;
      p.surface_spacing = f.surface_spacing, p.body_points = f.body_points, p.level = level;
      SCOPED_TRACE("a " + std::to_string(f.a) + ", surface spacing " + std::to_string(f.surface_spacing) + ", " +
                   std::to_string(f.body_points) + " body points, level " + std::to_string(level));
      BodyGrid g;
      ASSERT_NO_THROW(g = grid::build_body_grid(p));
      const auto& q = g.quality;
      std::printf("circle a %.3f, a/h %.4f, level %d: %6d points, %3d body points, spacing %.4f m, ring %d %d %d %d %d; "
                  "min scaled J %.4f (%s), on the body %.4f; %d iterations\n",
                  f.a, f.a / 0.4, level, g.grid.linking.n_points(), g.layout.body_points, g.layout.surface_spacing,
                  g.layout.ring_intervals[0], g.layout.ring_intervals[1], g.layout.ring_intervals[2],
                  g.layout.ring_intervals[3], g.layout.ring_intervals[4], q.grid.overall.min_scaled_jacobian,
                  q.grid.overall.worst_scaled_cell.c_str(), q.body_cells.min_scaled_jacobian,
                  g.grid.generation.iterations);
      EXPECT_EQ(g.layout.body_points, f.body_points << level);
      EXPECT_FALSE(q.grid.folded());
      EXPECT_GE(q.body_cells.min_scaled_jacobian, 0.99);
      EXPECT_GE(q.grid.overall.min_scaled_jacobian, 0.05);
      const auto body = chain(g, g.roles.body);
      ASSERT_EQ(static_cast<int>(body.size()), g.layout.body_points);
      const double chord = 2 * f.a * std::sin(std::numbers::pi / g.layout.body_points);
      double worst = 0;
      for (std::size_t m = 0; m < body.size(); ++m)
        worst = std::max(worst, std::abs(dist(body[m], body[(m + 1) % body.size()]) / chord - 1));
      EXPECT_LT(worst, 1e-9);
    }
  // A circle coarser than the surface (24 body points on a = 0.12 m at 0.02 m: a body spacing
  // of 1.57 surface spacings) folds; the error names the fold and the ratio, and what to give.
  BodyGridParameters p;
  p.section.kind = grid::SectionShape::Kind::Circle;
  p.chord = 0.24, p.depth = 0.4, p.incidence_deg = 0, p.upstream = 2.5, p.downstream = 4.0, p.bottom = 1.2;
  p.surface_spacing = 0.02, p.body_points = 24;
  std::string message = "no error";
  try {
    grid::build_body_grid(p);
  } catch (const NumericalError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("body grid folds"), std::string::npos) << message;
  EXPECT_NE(message.find("times the surface spacing 0.02: give at least 38 body points"), std::string::npos) << message;
}

// Levels 0, 1 and 2: body points, surface stations and the layer rows double; the level-0
// body, surface, inflow, outflow and bottom points are every other level-1 point; the uniform
// surface and bottom spacings halve exactly, every stretched spacing halves to within the
// stretching over one interval, which itself halves: the departure from an exact halving
// falls (towards half) from level 1 to level 2; the layers nest (level-1 row 2j is level-0 row j).
TEST(BodyGridRefinement, CountsAndSpacingsHalveAndTheLevelsNest) {
  std::vector<BodyGrid> g;
  for (int level : {0, 1, 2}) {
    BodyGridParameters p = duncan(0.08, 48);
    p.level = level;
    g.push_back(grid::build_body_grid(p));
  }
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(g[k].layout.body_points, 2 * g[k - 1].layout.body_points);
    EXPECT_EQ(g[k].layout.surface_stations - 1, 2 * (g[k - 1].layout.surface_stations - 1));
    EXPECT_EQ(g[k].layout.layer_rows, 2 * g[k - 1].layout.layer_rows);
    EXPECT_DOUBLE_EQ(g[k].layout.surface_spacing, 0.5 * g[k - 1].layout.surface_spacing);
    for (std::size_t s = 0; s < g[0].layout.ring_intervals.size(); ++s)
      EXPECT_EQ(g[k].layout.ring_intervals[s], 2 * g[k - 1].layout.ring_intervals[s]);
  }
  const grid::BodyGridRoles& R = g[0].roles;
  for (const auto& [name, sides] : {std::pair{"body", R.body}, {"free surface", R.free_surface}, {"inflow", R.inflow},
                                    {"outflow", R.outflow}, {"bottom", R.bottom}}) {
    SCOPED_TRACE(name);
    const bool loop = std::string(name) == "body", uniform = std::string(name) == "free surface" ||
                                                              std::string(name) == "bottom";
    std::array<double, 2> departure{};
    for (int k = 1; k <= 2; ++k) {
      const auto a = chain(g[k - 1], sides), b = chain(g[k], sides);
      ASSERT_EQ(b.size() - (loop ? 0 : 1), 2 * (a.size() - (loop ? 0 : 1)));
      double worst = 0;
      for (std::size_t m = 0; m < a.size(); ++m) worst = std::max(worst, dist(a[m], b[2 * m]));
      EXPECT_LT(worst, 1e-12);
      const std::size_t n = loop ? a.size() : a.size() - 1;
      for (std::size_t m = 0; m < n; ++m) {
        const double h = dist(a[m], a[(m + 1) % a.size()]), h1 = dist(b[2 * m], b[2 * m + 1]);
        departure[k - 1] = std::max(departure[k - 1], std::abs(h1 / h - 0.5));
      }
    }
    std::printf("%-12s largest departure from halving: %.3g (level 0 to 1), %.3g (1 to 2)\n", name, departure[0],
                departure[1]);
    if (uniform) {
      EXPECT_LT(departure[0], 1e-12);
      EXPECT_LT(departure[1], 1e-12);
    } else {
      EXPECT_LT(departure[1], 0.7 * departure[0]);
    }
  }
  // Layers: along the ring's front segment (the leading edge) every level-0 layer point is a
  // level-1 layer point.
  double worst = 0;
  for (int j = 0; j <= g[0].layout.layer_rows; ++j)
    for (int i = 0; i + 1 < g[0].grid.linking.il(0); ++i) {
      const int a = g[0].grid.linking.global(0, i, j), b = g[1].grid.linking.global(0, 2 * i, 2 * j);
      worst = std::max(worst, std::hypot(g[0].grid.xy.x[a] - g[1].grid.xy.x[b], g[0].grid.xy.y[a] - g[1].grid.xy.y[b]));
    }
  EXPECT_LT(worst, 1e-12);
}

// The grid with its control is a fixed point of the generator (the layers are reproduced by
// their control), so a regeneration moves nothing; the roles are the sides they claim.
TEST(BodyGrid, IsAFixedPointOfTheGeneratorAndItsRolesAreTheBoundary) {
  const BodyGrid g = grid::build_body_grid(duncan(0.05, 64));
  grid::Coordinates xy = g.grid.xy;
  grid::EllipticGenerator gen(g.grid.linking);
  grid::GenerationOptions o;
  o.tolerance = 1e-9;
  const auto r = gen.generate(g.grid.control, xy, o);
  ASSERT_TRUE(r.converged);
  EXPECT_LT(r.history.front().max_change, 1e-8);

  const auto& R = g.roles;
  const auto surface = chain(g, R.free_surface);
  EXPECT_EQ(static_cast<int>(surface.size()), g.layout.surface_stations);
  EXPECT_DOUBLE_EQ(surface.front().x, -2.0);
  EXPECT_DOUBLE_EQ(surface.back().x, 4.0);
  for (std::size_t k = 0; k < surface.size(); ++k) EXPECT_EQ(surface[k].y, 0.0);
  for (std::size_t k = 1; k < surface.size(); ++k) EXPECT_GT(surface[k].x, surface[k - 1].x);
  for (const auto& s : chain(g, R.inflow)) EXPECT_EQ(s.x, -2.0);
  for (const auto& s : chain(g, R.outflow)) EXPECT_EQ(s.x, 4.0);
  for (const auto& s : chain(g, R.bottom)) EXPECT_EQ(s.y, -1.5);
  // The body loop starts at the trailing edge (the rightmost point) and runs clockwise.
  const auto body = chain(g, R.body);
  EXPECT_EQ(static_cast<int>(body.size()), g.layout.body_points);
  for (const auto& b : body) EXPECT_LE(b.x, body.front().x + 1e-15);
  double area = 0;
  for (std::size_t k = 0; k < body.size(); ++k) {
    const auto a = body[k], b = body[(k + 1) % body.size()];
    area += a.x * b.y - b.x * a.y;
  }
  EXPECT_NEAR(-0.5 * area, 0.0817 * 0.203 * 0.203, 2e-3 * 0.203 * 0.203);  // NACA 0012: 0.0817 c^2
  // The wake cut: matched sides, starting at the trailing edge, ending on the outflow.
  ASSERT_EQ(R.wake.size(), 2u);
  for (const SideRef& s : R.wake) EXPECT_FALSE(g.grid.spec.segments[s.segment].side(s.side).fixed());
  const auto cut0 = side_points(g, R.wake.front());
  const int te = g.grid.linking.global(R.wake.front().segment, g.grid.linking.il(R.wake.front().segment) - 2, 0);
  EXPECT_EQ(g.grid.xy.x[te], body.front().x);
  EXPECT_EQ(side_points(g, R.wake.back()).back().x, 4.0);
  EXPECT_EQ(g.quality.grid.overall.n_folded, 0);
}

// Four levels of Duncan's geometry (NACA 0012, 0.203 m, 5 deg, 0.21 m deep) in a family with
// 0.08 m surface spacing and 48 body points at level 0, so that levels 1 to 3 have the counts
// of levels 0 to 2 of the cases' family (0.04 m, 96 body points; its level 3, 439 000 points,
// takes minutes: docs/grid.md). Every level generates, no cell folds, the cells on the body
// reach the trailing edge's geometric limit (within 3 %) and the body points double.
TEST(BodyGridDuncanLevels, FourLevelsGenerateWithoutFoldingAtTheBody) {
  int previous_body = 0;
  for (int level = 0; level <= 3; ++level) {
    BodyGridParameters p = duncan(0.08, 48);
    p.level = level;
    SCOPED_TRACE("level " + std::to_string(level));
    const BodyGrid g = grid::build_body_grid(p);
    const auto& q = g.quality;
    std::printf("Duncan level %d: %7d points, %4d body points, %4d stations, %3d layers; min scaled J %.4f (%s), "
                "on the body %.4f (trailing-edge limit %.4f), max skew at the body %.2f deg, max aspect %.0f\n",
                level, g.grid.linking.n_points(), g.layout.body_points, g.layout.surface_stations,
                g.layout.layer_rows, q.grid.overall.min_scaled_jacobian, q.grid.overall.worst_scaled_cell.c_str(),
                q.body_cells.min_scaled_jacobian, q.trailing_edge_limit, q.body_cells.max_boundary_skew_deg,
                q.grid.overall.max_aspect_ratio);
    EXPECT_EQ(q.grid.overall.n_folded, 0);
    EXPECT_EQ(q.body_cells.n_folded, 0);
    EXPECT_GE(q.body_cells.min_scaled_jacobian, 0.97 * q.trailing_edge_limit);
    EXPECT_GE(q.grid.overall.min_scaled_jacobian, 0.03);
    EXPECT_EQ(g.layout.body_points, 48 << level);
    if (level > 0) {
      EXPECT_EQ(g.layout.body_points, 2 * previous_body);
    }
    previous_body = g.layout.body_points;
  }
}

TEST(BodyGrid, ParametersThatCannotBeGriddedAreNamed) {
  auto problems = [](const BodyGridParameters& p) {
    try {
      grid::build_body_grid(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BodyGridParameters p = duncan(0.04, 96);
  p.depth = 0.005;  // the nose (5 deg) reaches above the surface
  EXPECT_NE(problems(p).find("above the still surface"), std::string::npos) << problems(p);
  p = duncan(0.04, 96);
  p.bottom = 0.1, p.body_points = 10, p.level = 9;
  const std::string m = problems(p);
  EXPECT_NE(m.find("bottom = 0.1 is not below the body's depth 0.21"), std::string::npos) << m;
  EXPECT_NE(m.find("body_points = 10"), std::string::npos) << m;
  EXPECT_NE(m.find("level = 9"), std::string::npos) << m;
  p = duncan(0.04, 96);
  p.depth = 0.05;  // leaves less than a surface spacing above the layers
  EXPECT_NE(problems(p).find("deepen the body or refine surface_spacing"), std::string::npos) << problems(p);
  p = duncan(0.04, 96);
  p.upstream = 0.15;
  EXPECT_NE(problems(p).find("increase upstream"), std::string::npos) << problems(p);
  p = duncan(0.04, 20 + 6);
  p.surface_spacing = 0.005;  // the surface-tied middle takes more intervals than there are
  EXPECT_NE(problems(p).find("body_points = 26"), std::string::npos) << problems(p);
  p = duncan(0.04, 96);
  p.section.naca = "9x12";
  EXPECT_NE(problems(p).find("NACA 9x12"), std::string::npos) << problems(p);
}

TEST(BodyGridCommand, WritesTheDeckTheGridAndTheRoles) {
  const fs::path dir = case_harness::test_output_dir("body_grid_command");
  const fs::path toml = dir / "params.toml";
  std::ofstream(toml) << "[body_grid]\nsection = \"naca\"\ndigits = \"0012\"\nchord = 0.203\nincidence = 5\n"
                         "depth = 0.21\nsurface_spacing = 0.08\nbody_points = 48\n";
  std::ostringstream out, err;
  const int status = app::run_segwave({"body-grid", toml.string(), "--out", (dir / "run").string()}, out, err);
  ASSERT_EQ(status, 0) << err.str();
  for (const char* f : {"grid.inp", "grid.xyz", "grid.vtm", "restart.sgw", "quality.json"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  EXPECT_NE(out.str().find("surface = [[13, \"north\"], [12, \"north\"], [11, \"north\"]]"), std::string::npos);
  EXPECT_NE(out.str().find("body = [[4, \"south\"], [5, \"south\"], [1, \"south\"], [2, \"south\"], [3, \"south\"]]"),
            std::string::npos);
  EXPECT_NE(out.str().find("wake = [[3, \"east\"], [10, \"south\"]]"), std::string::npos);
  // The deck reads back into the same spec (a deck cannot carry the layers' control: it is
  // the topology, the fixed data and the spacing-control sides).
  const grid::BodyGrid g = grid::build_body_grid(duncan(0.08, 48));
  const grid::GridSpec back = grid::read_deck(dir / "run" / "grid.inp").spec;
  ASSERT_EQ(back.n_segments(), g.grid.spec.n_segments());
  for (int s = 0; s < back.n_segments(); ++s) {
    EXPECT_EQ(back.segments[s].il, g.grid.spec.segments[s].il);
    EXPECT_EQ(back.segments[s].jl, g.grid.spec.segments[s].jl);
    for (Side side : grid::all_sides) {
      const auto& a = back.segments[s].side(side);
      const auto& b = g.grid.spec.segments[s].side(side);
      EXPECT_EQ(a.mseg, b.mseg);
      EXPECT_EQ(a.msid, b.msid);
      EXPECT_EQ(a.kseg, b.kseg);
      EXPECT_EQ(a.ksid, b.ksid);
      ASSERT_EQ(a.points.size(), b.points.size());
      for (std::size_t k = 0; k < a.points.size(); ++k) EXPECT_NEAR(a.points[k].x, b.points[k].x, 1e-9);
    }
  }

  std::ofstream(dir / "bad.toml") << "[body_grid]\nsection = \"naca\"\nchord = -1\ndepht = 0.2\n";
  std::ostringstream out3, err3;
  EXPECT_EQ(app::run_segwave({"body-grid", (dir / "bad.toml").string(), "--out", (dir / "bad").string()}, out3, err3), 1);
  EXPECT_NE(err3.str().find("bad.toml:3: body_grid.chord = -1: must be > 0"), std::string::npos) << err3.str();
  EXPECT_NE(err3.str().find("bad.toml:4: body_grid.depht = 0.2: unknown key"), std::string::npos) << err3.str();
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// A free-surface case file with a [body_grid] table needs no deck: the sides' roles come
// from the builder; [grid] keeps only the regeneration's keys. Every problem is named with
// its file and line, the builder's with the table, and nothing is written.
TEST(BodyGridCase, FreeSurfaceCaseFileWithoutADeck) {
  const fs::path dir = case_harness::test_output_dir("body_grid_case");
  const std::string tail = "[free_surface]\nspeed = 0.8\nend_time = 0.05\n";
  std::ofstream(dir / "bad.toml") << "[grid]\ninput = \"x.inp\"\ntolerance = 1e-5\n\n[body_grid]\ndigits = \"0012\"\n"
                                     "depht = 0.2\n\n" << tail;
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"run", (dir / "bad.toml").string(), "--out", (dir / "bad").string()}, out, err), 1);
  EXPECT_NE(err.str().find("bad.toml:2: grid.input = \"x.inp\": not with [body_grid]"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("bad.toml:7: body_grid.depht = 0.2: unknown key"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(dir / "bad"));

  std::ofstream(dir / "shallow.toml") << "[body_grid]\ndepth = 0.005\nsurface_spacing = 0.08\nbody_points = 48\n\n"
                                      << tail;
  std::ostringstream out2, err2;
  EXPECT_EQ(app::run_segwave({"run", (dir / "shallow.toml").string(), "--out", (dir / "shallow").string()}, out2, err2),
            1);
  EXPECT_NE(err2.str().find("shallow.toml: [body_grid]: NACA 0012 reaches y = "), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("above the still surface"), std::string::npos) << err2.str();
  EXPECT_FALSE(fs::exists(dir / "shallow"));

  // A short run on the built grid: the deck is written beside the outputs and the summary
  // records the grid.
  std::ofstream(dir / "good.toml") << "[body_grid]\nsurface_spacing = 0.08\nbody_points = 48\n\n"
                                   << "[free_surface]\nspeed = 0.8\nramp = 0.5\nend_time = 0.1\n";
  std::ostringstream out3, err3;
  ASSERT_EQ(app::run_segwave({"run", (dir / "good.toml").string(), "--out", (dir / "good").string()}, out3, err3), 0)
      << err3.str();
  EXPECT_TRUE(fs::exists(dir / "good" / "grid.inp"));
  const auto j = case_harness::read_summary(dir / "good");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["body_grid"]["body_points"], 48);
}

// The moving grid of a built grid regenerates the part outside the held layers only: with
// the still surface a regeneration moves nothing, and with a wave of 1 cm on the surface the
// grid does not fold and no layer point moves (bit for bit).
TEST(BodyGridMoving, RegenerationKeepsTheLayers) {
  const BodyGrid g = grid::build_body_grid(duncan(0.05, 64));
  grid::GenerationOptions o;
  o.tolerance = 1e-9;
  coupling::MovingGrid mg(g.grid, g.outer, g.outer_point, g.roles.free_surface, o);
  const std::vector<double> still(mg.stations().size(), 0.0);
  mg.regenerate(still);
  double moved = 0;
  for (std::size_t k = 0; k < g.grid.xy.x.size(); ++k)
    moved = std::max(moved, std::hypot(mg.coordinates().x[k] - g.grid.xy.x[k], mg.coordinates().y[k] - g.grid.xy.y[k]));
  EXPECT_LT(moved, 1e-8);
  std::vector<double> eta;
  for (double x : mg.stations()) eta.push_back(0.01 * std::sin(2 * std::numbers::pi * x / 0.4));
  for (int k = 1; k <= 4; ++k) {  // the wave grows to 4 cm
    std::vector<double> e = eta;
    for (double& v : e) v *= k;
    ASSERT_NO_THROW(mg.regenerate(e)) << "amplitude " << k << " cm";
  }
  int layer_points = 0, layer_moved = 0;
  const grid::Linking& L = g.grid.linking;
  for (int s = 0; s < 5; ++s)
    for (int j = 0; j <= g.layout.layer_rows; ++j)
      for (int i = 0; i < L.il(s); ++i) {
        const int p = L.global(s, i, j);
        if (p < 0) continue;
        ++layer_points;
        layer_moved += mg.coordinates().x[p] != g.grid.xy.x[p] || mg.coordinates().y[p] != g.grid.xy.y[p];
      }
  EXPECT_GT(layer_points, 0);
  EXPECT_EQ(layer_moved, 0);
  double top = 0;  // the largest move anywhere, against the wave's 4 cm
  for (std::size_t k = 0; k < g.grid.xy.x.size(); ++k)
    top = std::max(top, std::hypot(mg.coordinates().x[k] - g.grid.xy.x[k], mg.coordinates().y[k] - g.grid.xy.y[k]));
  EXPECT_NEAR(top, 0.04, 1e-3);
}
