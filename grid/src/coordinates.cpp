#include "segwave/grid/coordinates.hpp"

#include <algorithm>
#include <cmath>

#include "segwave/grid/algebraic.hpp"
#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

// Transfinite (Coons) interpolation of one segment from its four boundary lines,
// given as an accessor of local (i, j) on the boundary.
template <class Boundary>
void coons(int il, int jl, const Boundary& b, std::vector<double>& x, std::vector<double>& y) {
  std::vector<Point> south, north, west, east;
  for (int i = 0; i < il; ++i) {
    south.push_back(b(i, 0));
    north.push_back(b(i, jl - 1));
  }
  for (int j = 0; j < jl; ++j) {
    west.push_back(b(0, j));
    east.push_back(b(il - 1, j));
  }
  StructuredPoints p = transfinite_interpolation(south, north, west, east);
  x = std::move(p.x);
  y = std::move(p.y);
}

// Calls f(q) for every grid neighbour q != g along a grid line of any local copy of g
// (a neighbour seen from several copies is visited once per copy).
template <class F>
void for_each_edge_neighbour(const Linking& linking, int g, F&& f) {
  static constexpr int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (const LocalPoint& p : linking.copies(g))
    for (int e = 0; e < 4; ++e) {
      const int i = p.i + di[e], j = p.j + dj[e];
      if (i < 0 || j < 0 || i >= linking.il(p.segment) || j >= linking.jl(p.segment)) continue;
      const int q = linking.global(p.segment, i, j);
      if (q >= 0 && q != g) f(q);
    }
}

}  // namespace

void set_fixed_points(const GridSpec& spec, const Linking& linking, Coordinates& xy) {
  xy.x.resize(static_cast<std::size_t>(linking.n_points()), 0.0);
  xy.y.resize(xy.x.size(), 0.0);
  const auto& src = linking.fixed_sources();
  for (int g = 0; g < linking.n_points(); ++g) {
    if (linking.kind(g) != PointKind::Fixed) continue;
    const Point p = spec.segments[src[g].side.segment].side(src[g].side.side).points[src[g].k];
    xy.x[g] = p.x;
    xy.y[g] = p.y;
  }
}

Coordinates initial_coordinates(const GridSpec& spec, const Linking& linking) {
  Coordinates xy;
  set_fixed_points(spec, linking, xy);
  const int n = linking.n_points();
  // 0 unknown, 1 from a non-host segment, 2 from the host segment or fixed.
  std::vector<int> known(static_cast<std::size_t>(n), 0);
  for (int g = 0; g < n; ++g)
    if (linking.kind(g) == PointKind::Fixed) known[g] = 2;

  auto assign_block = [&](int s, const std::vector<double>& bx, const std::vector<double>& by) {
    const int il = linking.il(s);
    for (int j = 0; j < linking.jl(s); ++j)
      for (int i = 0; i < il; ++i) {
        const int g = linking.global(s, i, j);
        if (g < 0 || known[g] == 2) continue;
        const bool hosted_here = linking.kind(g) == PointKind::Interior && linking.host(g).segment == s;
        if (known[g] == 1 && !hosted_here) continue;
        xy.x[g] = bx[j * il + i];
        xy.y[g] = by[j * il + i];
        known[g] = hosted_here ? 2 : 1;
      }
  };

  std::vector<char> done(static_cast<std::size_t>(linking.n_segments()), 0);
  std::vector<double> bx, by;
  // INMESH's linear interpolation between two opposite initialisation sides a and b
  // (across i from West to East, across j from South to North).
  auto linear = [&](const SegmentSpec& seg, Side a, Side b) {
    const bool across_i = a == Side::West;
    const int il = seg.il, jl = seg.jl;
    bx.assign(static_cast<std::size_t>(il * jl), 0.0);
    by.assign(bx.size(), 0.0);
    for (int j = 0; j < jl; ++j)
      for (int i = 0; i < il; ++i) {
        const double t = across_i ? static_cast<double>(i) / (il - 1) : static_cast<double>(j) / (jl - 1);
        const int k = across_i ? j : i;
        const Point pa = seg.side(a).points[k], pb = seg.side(b).points[k];
        bx[j * il + i] = (1 - t) * pa.x + t * pb.x;
        by[j * il + i] = (1 - t) * pa.y + t * pb.y;
      }
  };
  for (int s = 0; s < linking.n_segments(); ++s) {
    const SegmentSpec& seg = spec.segments[s];
    const int il = seg.il, jl = seg.jl;
    auto data = [&](Side side, int k) { return seg.side(side).points[k]; };
    bool all_fixed = true;
    for (const SideSpec& sd : seg.sides) all_fixed = all_fixed && sd.fixed();
    if (all_fixed) {
      coons(il, jl, [&](int i, int j) {
        if (j == 0) return data(Side::South, i);
        if (j == jl - 1) return data(Side::North, i);
        if (i == 0) return data(Side::West, j);
        return data(Side::East, j);
      }, bx, by);
    } else if (seg.side(Side::East).initialisation() && seg.side(Side::West).initialisation()) {
      linear(seg, Side::West, Side::East);
    } else if (seg.side(Side::North).initialisation() && seg.side(Side::South).initialisation()) {
      linear(seg, Side::South, Side::North);
    } else {
      continue;
    }
    assign_block(s, bx, by);
    done[s] = 1;
  }

  // Segments without initialisation sides: Coons from their boundary lines once known.
  auto boundary_known = [&](int s) {
    const int il = linking.il(s), jl = linking.jl(s);
    for (int i = 0; i < il; ++i)
      for (int j : {0, jl - 1}) {
        const int g = linking.global(s, i, j);
        if (g >= 0 && !known[g]) return false;
      }
    for (int j = 0; j < jl; ++j)
      for (int i : {0, il - 1}) {
        const int g = linking.global(s, i, j);
        if (g >= 0 && !known[g]) return false;
      }
    return true;
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (int s = 0; s < linking.n_segments(); ++s) {
      if (done[s] || !boundary_known(s)) continue;
      std::vector<double> gx, gy;
      segment_coordinates(linking, xy, s, gx, gy);
      const int il = linking.il(s), jl = linking.jl(s);
      coons(il, jl, [&](int i, int j) { return Point{gx[j * il + i], gy[j * il + i]}; }, bx, by);
      assign_block(s, bx, by);
      done[s] = 1;
      progress = true;
    }
  }

  // Anything left: average of known edge neighbours, repeated until all are known; then
  // Gauss-Seidel smoothing of those points (mean of all edge neighbours), because the
  // front-by-front fill copies values along chains and can leave coincident points.
  std::vector<int> filled;
  // Point g to the mean of its edge neighbours q with use(q); false if there are none.
  auto move_to_neighbour_mean = [&](int g, auto&& use) {
    double sx = 0, sy = 0;
    int count = 0;
    for_each_edge_neighbour(linking, g, [&](int q) {
      if (!use(q)) return;
      sx += xy.x[q];
      sy += xy.y[q];
      ++count;
    });
    if (count == 0) return false;
    xy.x[g] = sx / count;
    xy.y[g] = sy / count;
    return true;
  };
  for (int pass = 0; pass < 10 * n; ++pass) {
    bool any_unknown = false, progress = false;
    for (int g = 0; g < n; ++g) {
      if (known[g]) continue;
      any_unknown = true;
      if (move_to_neighbour_mean(g, [&](int q) { return known[q] != 0; })) {
        known[g] = 1;
        filled.push_back(g);
        progress = true;
      }
    }
    if (!any_unknown) break;
    if (!progress) {
      const LocalPoint p = linking.copies(static_cast<int>(std::find(known.begin(), known.end(), 0) - known.begin())).front();
      SEGWAVE_REQUIRE(false, "segment " << p.segment + 1 << ": point (" << p.i + 1 << ", " << p.j + 1
                                         << ") cannot be initialised (no fixed side reaches it)");
    }
  }
  for (int sweep = 0; sweep < 200 && !filled.empty(); ++sweep)
    for (int g : filled) move_to_neighbour_mean(g, [](int) { return true; });
  return xy;
}

void segment_coordinates(const Linking& linking, const Coordinates& xy, int s, std::vector<double>& x,
                         std::vector<double>& y) {
  const int il = linking.il(s), jl = linking.jl(s);
  x.assign(static_cast<std::size_t>(il * jl), 0.0);
  y.assign(x.size(), 0.0);
  for (int j = 0; j < jl; ++j)
    for (int i = 0; i < il; ++i) {
      const int g = linking.global(s, i, j);
      if (g < 0) continue;
      x[j * il + i] = xy.x[g];
      y[j * il + i] = xy.y[g];
    }
  for (const LocalPoint& p : linking.ghosts()) {
    if (p.segment != s) continue;
    const int di = p.i == 0 ? 1 : -1, dj = p.j == 0 ? 1 : -1;
    auto at = [&](int i, int j) { return static_cast<std::size_t>(j * il + i); };
    const auto a = at(p.i + di, p.j), b = at(p.i, p.j + dj), c = at(p.i + di, p.j + dj);
    x[at(p.i, p.j)] = x[a] + x[b] - x[c];
    y[at(p.i, p.j)] = y[a] + y[b] - y[c];
  }
}

double coordinate_scale(const Coordinates& xy) {
  double m = 0.0;
  for (double v : xy.x) m = std::max(m, std::abs(v));
  for (double v : xy.y) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace segwave::grid

namespace segwave::grid {

std::vector<std::string> orientation_problems(const GridSpec& spec, const Linking& linking, const Coordinates& xy) {
  std::vector<double> area(static_cast<std::size_t>(linking.n_segments()), 0.0);
  std::vector<char> own(area.size(), 0);
  for (int s = 0; s < linking.n_segments(); ++s) {
    const SegmentSpec& seg = spec.segments[s];
    bool all_fixed = true;
    for (const SideSpec& sd : seg.sides) all_fixed = all_fixed && sd.fixed();
    own[s] = all_fixed || (seg.side(Side::East).initialisation() && seg.side(Side::West).initialisation()) ||
             (seg.side(Side::North).initialisation() && seg.side(Side::South).initialisation());
  }
  double total = 0.0;
  for (const Cell& c : linking.cells()) {
    if (!own[c.origin.segment]) continue;
    const auto& p = c.points;
    const double a = 0.5 * ((xy.x[p[2]] - xy.x[p[0]]) * (xy.y[p[3]] - xy.y[p[1]]) -
                            (xy.y[p[2]] - xy.y[p[0]]) * (xy.x[p[3]] - xy.x[p[1]]));
    area[c.origin.segment] += a;
    total += a;
  }
  std::vector<std::string> problems;
  for (int s = 0; s < linking.n_segments(); ++s)
    if (own[s] && area[s] * total < 0)
      problems.push_back("segment " + std::to_string(s + 1) + ": its boundary data make it " +
                         (area[s] < 0 ? "clockwise" : "counter-clockwise") + " in (i, j) while the grid is " +
                         (total < 0 ? "clockwise" : "counter-clockwise") +
                         " (Jacobians of opposite sign): check the order of its fixed-side data (NTYP sign)");
  return problems;
}

}  // namespace segwave::grid
