#include "segwave/grid/quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace segwave::grid {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Acc {
  QualityFigures q;
  Acc() {
    q.min_jacobian = q.min_scaled_jacobian = 1e300;
    q.max_aspect_ratio = q.max_growth_ratio = 1.0;
  }
};

// Adds one quadrilateral (corners counter-clockwise in computational space) to acc.
void add_cell(const double* x, const double* y, int orientation, const std::string& where, Acc& acc) {
  bool folded = false;
  for (int c = 0; c < 4; ++c) {
    const int n = (c + 1) % 4, p = (c + 3) % 4;
    const double ax = x[n] - x[c], ay = y[n] - y[c], bx = x[p] - x[c], by = y[p] - y[c];
    const double jac = orientation * (ax * by - ay * bx);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    const double sine = (la > 0 && lb > 0) ? jac / (la * lb) : 0.0;
    const double cosine = (la > 0 && lb > 0) ? (ax * bx + ay * by) / (la * lb) : 1.0;
    if (jac < acc.q.min_jacobian) {
      acc.q.min_jacobian = jac;
      acc.q.worst_cell = where;
    }
    if (sine < acc.q.min_scaled_jacobian) {
      acc.q.min_scaled_jacobian = sine;
      acc.q.worst_scaled_cell = where;
    }
    acc.q.max_skew_deg = std::max(acc.q.max_skew_deg, std::abs(90.0 - std::acos(std::clamp(cosine, -1.0, 1.0)) * kDeg));
    if (!(jac > 0)) folded = true;
  }
  const double e0 = std::hypot(x[1] - x[0], y[1] - y[0]) + std::hypot(x[2] - x[3], y[2] - y[3]);
  const double e1 = std::hypot(x[3] - x[0], y[3] - y[0]) + std::hypot(x[2] - x[1], y[2] - y[1]);
  if (e0 > 0 && e1 > 0) acc.q.max_aspect_ratio = std::max(acc.q.max_aspect_ratio, std::max(e0 / e1, e1 / e0));
  ++acc.q.n_cells;
  if (folded) ++acc.q.n_folded;
}

double cell_area(const double* x, const double* y) {
  return 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (y[2] - y[0]) * (x[3] - x[1]));
}

void finish(Acc& acc) {
  if (acc.q.n_cells == 0) acc.q.min_jacobian = acc.q.min_scaled_jacobian = 0.0;
}

}  // namespace

GridQuality grid_quality(const GridSpec& spec, const Linking& linking, const Coordinates& xy) {
  GridQuality gq;
  double total = 0.0;
  for (const Cell& c : linking.cells()) {
    double x[4], y[4];
    for (int k = 0; k < 4; ++k) {
      x[k] = xy.x[c.points[k]];
      y[k] = xy.y[c.points[k]];
    }
    total += cell_area(x, y);
  }
  gq.orientation = total < 0 ? -1 : 1;

  Acc all;
  for (const Cell& c : linking.cells()) {
    double x[4], y[4];
    for (int k = 0; k < 4; ++k) {
      x[k] = xy.x[c.points[k]];
      y[k] = xy.y[c.points[k]];
    }
    add_cell(x, y, gq.orientation, "segment " + std::to_string(c.origin.segment + 1) + ", cell (" +
                                       std::to_string(c.origin.i + 1) + ", " + std::to_string(c.origin.j + 1) + ")",
             all);
  }
  // Junction polygons: the walk fixes no orientation, so a polygon is valid when it is
  // convex-or-star-free of turns of both signs (all edge turns one way).
  for (const auto& poly : linking.junction_polygons()) {
    const std::size_t m = poly.size();
    int pos = 0, neg = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const int a = poly[k], b = poly[(k + 1) % m], c = poly[(k + 2) % m];
      const double cr = (xy.x[b] - xy.x[a]) * (xy.y[c] - xy.y[b]) - (xy.y[b] - xy.y[a]) * (xy.x[c] - xy.x[b]);
      (cr > 0 ? pos : neg) += 1;
    }
    if (pos > 0 && neg > 0) ++all.q.n_folded;
  }

  std::vector<double> sx, sy;
  for (int s = 0; s < linking.n_segments(); ++s) {
    segment_coordinates(linking, xy, s, sx, sy);
    const int il = linking.il(s), jl = linking.jl(s);
    Acc acc;
    std::vector<double> area(static_cast<std::size_t>((il - 1) * (jl - 1)), 0.0);
    std::vector<char> real(area.size(), 0);
    for (int j = 0; j + 1 < jl; ++j)
      for (int i = 0; i + 1 < il; ++i) {
        if (linking.global(s, i, j) < 0 || linking.global(s, i + 1, j) < 0 || linking.global(s, i + 1, j + 1) < 0 ||
            linking.global(s, i, j + 1) < 0)
          continue;
        const int id[4] = {j * il + i, j * il + i + 1, (j + 1) * il + i + 1, (j + 1) * il + i};
        double x[4], y[4];
        for (int k = 0; k < 4; ++k) {
          x[k] = sx[id[k]];
          y[k] = sy[id[k]];
        }
        add_cell(x, y, gq.orientation,
                 "segment " + std::to_string(s + 1) + ", cell (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")",
                 acc);
        area[j * (il - 1) + i] = std::abs(cell_area(x, y));
        real[j * (il - 1) + i] = 1;
      }
    for (int j = 0; j + 1 < jl; ++j)
      for (int i = 0; i + 1 < il; ++i) {
        const std::size_t k = static_cast<std::size_t>(j * (il - 1) + i);
        if (!real[k] || area[k] <= 0) continue;
        if (i + 2 < il && real[k + 1] && area[k + 1] > 0)
          acc.q.max_growth_ratio = std::max(acc.q.max_growth_ratio, std::max(area[k] / area[k + 1], area[k + 1] / area[k]));
        const std::size_t up = k + static_cast<std::size_t>(il - 1);
        if (j + 2 < jl && real[up] && area[up] > 0)
          acc.q.max_growth_ratio = std::max(acc.q.max_growth_ratio, std::max(area[k] / area[up], area[up] / area[k]));
      }
    // Orthogonality at fixed sides: the line leaving the side against the side's tangent.
    const SegmentSpec& seg = spec.segments[s];
    for (Side side : all_sides) {
      if (!seg.side(side).fixed()) continue;
      const int n = seg.n_side_points(side);
      for (int k = 1; k + 1 < n; ++k) {
        const LocalPoint a = side_local(s, il, jl, side, k - 1, 0), b = side_local(s, il, jl, side, k + 1, 0);
        const LocalPoint p0 = side_local(s, il, jl, side, k, 0), p1 = side_local(s, il, jl, side, k, 1);
        const double tx = sx[b.j * il + b.i] - sx[a.j * il + a.i], ty = sy[b.j * il + b.i] - sy[a.j * il + a.i];
        const double nx = sx[p1.j * il + p1.i] - sx[p0.j * il + p0.i], ny = sy[p1.j * il + p1.i] - sy[p0.j * il + p0.i];
        const double lt = std::hypot(tx, ty), ln = std::hypot(nx, ny);
        if (lt <= 0 || ln <= 0) continue;
        const double ang = std::acos(std::clamp((tx * nx + ty * ny) / (lt * ln), -1.0, 1.0)) * kDeg;
        acc.q.max_boundary_skew_deg = std::max(acc.q.max_boundary_skew_deg, std::abs(90.0 - ang));
      }
    }
    finish(acc);
    all.q.max_growth_ratio = std::max(all.q.max_growth_ratio, acc.q.max_growth_ratio);
    all.q.max_boundary_skew_deg = std::max(all.q.max_boundary_skew_deg, acc.q.max_boundary_skew_deg);
    gq.segments.push_back(acc.q);
  }
  finish(all);
  gq.overall = all.q;
  return gq;
}

QualityFigures row_band_quality(const Linking& linking, const Coordinates& xy, std::span<const int> segments,
                                int j_begin, int j_end, int orientation) {
  Acc acc;
  std::vector<double> sx, sy;
  for (int s : segments) {
    segment_coordinates(linking, xy, s, sx, sy);
    const int il = linking.il(s), jl = linking.jl(s);
    auto at = [&](int i, int j) { return static_cast<std::size_t>(j * il + i); };
    for (int j = std::max(j_begin, 0); j < std::min(j_end, jl - 1); ++j)
      for (int i = 0; i + 1 < il; ++i) {
        if (linking.global(s, i, j) < 0 || linking.global(s, i + 1, j) < 0 || linking.global(s, i + 1, j + 1) < 0 ||
            linking.global(s, i, j + 1) < 0)
          continue;
        const std::size_t id[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        double x[4], y[4];
        for (int k = 0; k < 4; ++k) x[k] = sx[id[k]], y[k] = sy[id[k]];
        add_cell(x, y, orientation,
                 "segment " + std::to_string(s + 1) + ", cell (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")",
                 acc);
      }
    if (j_begin != 0) continue;
    for (int i = 1; i + 1 < il; ++i) {  // the lines leaving the South side against its tangent
      const double tx = sx[at(i + 1, 0)] - sx[at(i - 1, 0)], ty = sy[at(i + 1, 0)] - sy[at(i - 1, 0)];
      const double nx = sx[at(i, 1)] - sx[at(i, 0)], ny = sy[at(i, 1)] - sy[at(i, 0)];
      const double lt = std::hypot(tx, ty), ln = std::hypot(nx, ny);
      if (lt <= 0 || ln <= 0) continue;
      const double ang = std::acos(std::clamp((tx * nx + ty * ny) / (lt * ln), -1.0, 1.0)) * kDeg;
      acc.q.max_boundary_skew_deg = std::max(acc.q.max_boundary_skew_deg, std::abs(90.0 - ang));
    }
  }
  finish(acc);
  return acc.q;
}

bool has_folded_cell(const Linking& linking, const Coordinates& xy, int orientation) {
  for (const Cell& c : linking.cells()) {
    for (int k = 0; k < 4; ++k) {
      const int a = c.points[k], n = c.points[(k + 1) % 4], p = c.points[(k + 3) % 4];
      const double jac = (xy.x[n] - xy.x[a]) * (xy.y[p] - xy.y[a]) - (xy.y[n] - xy.y[a]) * (xy.x[p] - xy.x[a]);
      if (!(orientation * jac > 0)) return true;
    }
  }
  return false;
}

std::string quality_summary(const QualityFigures& q) {
  std::ostringstream out;
  out.precision(4);
  out << "cells " << q.n_cells << ", folded " << q.n_folded << ", min J " << q.min_jacobian << " (" << q.worst_cell
      << "), min scaled J " << q.min_scaled_jacobian << ", max skew " << q.max_skew_deg << " deg, max aspect "
      << q.max_aspect_ratio << ", max growth " << q.max_growth_ratio << ", max skew at fixed sides "
      << q.max_boundary_skew_deg << " deg";
  return out.str();
}

}  // namespace segwave::grid
