#pragma once
// Builders of GridSpecs for tests: a structured index grid F(I, J) cut into segments,
// each a box of global indices (neighbouring boxes share two index lines: the INMESH
// two-line overlap) placed with a rotation. Sides on the global boundary become fixed
// sides with F's points; the others are matched to the side of the segment whose first
// interior line they are, found by their global indices, so every orientation arises.
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::test {

using grid::GridSpec;
using grid::Point;
using grid::Side;

struct Box {
  int i0, i1, j0, j1;  // inclusive global index ranges
  int rotation = 0;    // quarter turns of the segment's (i, j) frame, counter-clockwise
};

struct Partition {
  GridSpec spec;
  // global (I, J) of each local point, per segment, i fastest
  std::vector<std::vector<std::pair<int, int>>> map;
};

inline std::pair<int, int> box_to_global(const Box& b, int i, int j) {
  switch (b.rotation & 3) {
    case 0: return {b.i0 + i, b.j0 + j};
    case 1: return {b.i1 - j, b.j0 + i};
    case 2: return {b.i1 - i, b.j1 - j};
    default: return {b.i0 + j, b.j1 - i};
  }
}

inline Partition partition(int ni, int nj, const std::function<Point(int, int)>& f, const std::vector<Box>& boxes,
                           int fixed_ntyp = 1) {
  Partition P;
  const int n = static_cast<int>(boxes.size());
  for (int s = 0; s < n; ++s) {
    const Box& b = boxes[s];
    grid::SegmentSpec seg;
    seg.number = s + 1;
    const int w = b.i1 - b.i0 + 1, h = b.j1 - b.j0 + 1;
    seg.il = (b.rotation & 1) ? h : w;
    seg.jl = (b.rotation & 1) ? w : h;
    std::vector<std::pair<int, int>> m(static_cast<std::size_t>(seg.il * seg.jl));
    for (int j = 0; j < seg.jl; ++j)
      for (int i = 0; i < seg.il; ++i) m[j * seg.il + i] = box_to_global(b, i, j);
    P.map.push_back(m);
    P.spec.segments.push_back(seg);
  }
  auto line = [&](int s, Side side, int depth) {
    const auto& seg = P.spec.segments[s];
    std::vector<std::pair<int, int>> out;
    for (int k = 0; k < seg.n_side_points(side); ++k) {
      const auto p = grid::side_local(s, seg.il, seg.jl, side, k, depth);
      out.push_back(P.map[s][p.j * seg.il + p.i]);
    }
    return out;
  };
  for (int s = 0; s < n; ++s) {
    for (Side side : grid::all_sides) {
      auto pts = line(s, side, 0);
      bool on_boundary = true;
      bool all_i0 = true, all_i1 = true, all_j0 = true, all_j1 = true;
      for (auto [I, J] : pts) {
        all_i0 &= I == 0;
        all_i1 &= I == ni - 1;
        all_j0 &= J == 0;
        all_j1 &= J == nj - 1;
      }
      on_boundary = all_i0 || all_i1 || all_j0 || all_j1;
      auto& sd = P.spec.segments[s].side(side);
      if (on_boundary) {
        sd.ntyp = fixed_ntyp;
        for (auto [I, J] : pts) sd.points.push_back(f(I, J));
        continue;
      }
      bool found = false;
      for (int t = 0; t < n && !found; ++t)
        for (Side ts : grid::all_sides) {
          auto inner = line(t, ts, 1);
          if (inner.size() != pts.size()) continue;
          if (inner == pts) {
            sd.mseg = t + 1, sd.msid = static_cast<int>(ts), found = true;
            break;
          }
          std::vector<std::pair<int, int>> rev(inner.rbegin(), inner.rend());
          if (rev == pts) {
            sd.mseg = t + 1, sd.msid = -static_cast<int>(ts), found = true;
            break;
          }
        }
      if (!found) throw std::runtime_error("partition: no partner for a side");
    }
  }
  return P;
}

}  // namespace segwave::test

namespace segwave::test {

// A regular N-gon (vertices on the unit circle) cut into N segments of n x n points
// meeting at its centre: an irregular junction for N != 4. Segment k's South side is
// matched to segment k-1's West, its East and North sides are fixed on the polygon's
// edges (see the junction rule in linking.hpp).
inline GridSpec polygon_segments(int N, int n) {
  GridSpec spec;
  const double pi = 3.14159265358979323846;
  auto vertex = [&](int k) {
    const int m = ((k % N) + N) % N;
    return Point{std::cos(2 * pi * m / N), std::sin(2 * pi * m / N)};
  };
  const int nt = 2 * n - 3;  // intervals per polygon edge
  auto edge = [&](int k, int t) {
    const Point a = vertex(k), b = vertex(k + 1);
    const double u = static_cast<double>(t) / nt;
    return Point{(1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y};
  };
  for (int k = 0; k < N; ++k) {
    grid::SegmentSpec seg;
    seg.number = k + 1;
    seg.il = seg.jl = n;
    auto& south = seg.side(Side::South);
    south.mseg = (k + N - 1) % N + 1;
    south.msid = static_cast<int>(Side::West);
    auto& west = seg.side(Side::West);
    west.mseg = (k + 1) % N + 1;
    west.msid = static_cast<int>(Side::South);
    auto& east = seg.side(Side::East);
    east.ntyp = 2;
    for (int j = 0; j < n; ++j) east.points.push_back(edge(k - 1, j + n - 2));
    auto& north = seg.side(Side::North);
    north.ntyp = 2;
    for (int i = 0; i < n; ++i) north.points.push_back(edge(k, n - 1 - i));
    spec.segments.push_back(seg);
  }
  return spec;
}

}  // namespace segwave::test
