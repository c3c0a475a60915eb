#pragma once
/// Algebraic grid generation (seed 2, "algebraic mesh generation"):
/// transfinite interpolation (Gordon-Hall / Coons) and the multi-surface transformation.
///
/// Conventions: a StructuredPoints holds ni x nj points, index k = i + ni * j (i fastest),
/// i = 0..ni-1 along xi (west to east), j = 0..nj-1 along eta (south to north).
/// Boundary arrays are given in INMESH *normal order*: south and north west -> east (ni points),
/// west and east south -> north (nj points). Corners must agree (shared points).
#include <functional>
#include <span>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// ni x nj points, i fastest (k = i + ni * j).
struct StructuredPoints {
  int ni = 0;
  int nj = 0;
  std::vector<double> x;  ///< size ni*nj
  std::vector<double> y;  ///< size ni*nj

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * static_cast<std::size_t>(j); }
  Point at(int i, int j) const { return {x[index(i, j)], y[index(i, j)]}; }
};

/// Transfinite interpolation (Gordon-Hall, bilinear blending; the Coons patch) of four boundary
/// point arrays in normal order. The interior parameter of each point is the normalised
/// arc length along the boundaries (averaged linearly between opposite sides), so that
/// boundary point spacing is carried into the interior; with `arclength_blending = false`
/// the uniform index parameters i/(ni-1), j/(nj-1) are used (exact for bilinear maps).
/// Requires south.size() == north.size() >= 2, west.size() == east.size() >= 2 and matching
/// corners (within 1e-9 of the boundary size); throws segwave::Error naming the corner otherwise.
/// The result reproduces the boundaries exactly.
StructuredPoints transfinite_interpolation(std::span<const Point> south, std::span<const Point> north,
                                           std::span<const Point> west, std::span<const Point> east,
                                           bool arclength_blending = false);

}  // namespace segwave::grid
