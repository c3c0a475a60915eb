#pragma once
/// Grid quality per segment and overall.
///
/// Measured on cells (quadrilaterals of four neighbouring points). At each cell corner
/// the Jacobian is the cross product of the two edges leaving it, in the segment's
/// counter-clockwise (i, j) order, times the grid's orientation sign (+1 when the
/// total signed area is positive), so a valid grid has every corner Jacobian > 0 and a
/// fold is any corner <= 0. The junction polygons (N != 4) are checked for orientation too.
#include <span>
#include <string>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

struct QualityFigures {
  double min_jacobian = 0.0;            ///< min corner cross product (length^2 per unit computational cell)
  double min_scaled_jacobian = 0.0;     ///< min sine of a corner angle (1 for rectangles)
  double max_skew_deg = 0.0;            ///< max |90 deg - corner angle|
  double max_aspect_ratio = 0.0;        ///< max over cells of the ratio of mean opposite-edge lengths (>= 1)
  double max_growth_ratio = 0.0;        ///< max area ratio of neighbouring cells along i or j (>= 1)
  double max_boundary_skew_deg = 0.0;   ///< max |90 deg - angle| between a fixed side and the lines leaving it
  int n_cells = 0;
  int n_folded = 0;                     ///< cells with a corner Jacobian <= 0
  std::string worst_cell;               ///< "segment s, cell (i, j)" of the minimum Jacobian
  std::string worst_scaled_cell;        ///< "segment s, cell (i, j)" of the minimum scaled Jacobian
};

struct GridQuality {
  std::vector<QualityFigures> segments;  ///< per segment, over its own cells (overlap strips included)
  QualityFigures overall;                ///< over the unique physical cells and junction polygons
  int orientation = 1;                   ///< +1 counter-clockwise (i, j), -1 clockwise
  bool folded() const { return overall.n_folded > 0; }
};

GridQuality grid_quality(const GridSpec& spec, const Linking& linking, const Coordinates& xy);

/// Figures over a band of rows: the cells (i, j) with j_begin <= j < j_end (a cell spans rows
/// j and j + 1) of each segment in `segments` (0-based), cells with a ghost corner skipped.
/// max_boundary_skew_deg is taken at the segments' South sides when j_begin == 0 (else 0);
/// max_growth_ratio is not evaluated (1). orientation: GridQuality::orientation of the grid.
QualityFigures row_band_quality(const Linking& linking, const Coordinates& xy, std::span<const int> segments,
                                int j_begin, int j_end, int orientation);

/// Fast fold test for every regeneration of a time step: true if some unique cell has a
/// corner Jacobian of the sign opposite to `orientation` (or zero). No allocation.
bool has_folded_cell(const Linking& linking, const Coordinates& xy, int orientation);

/// "min J 1.2e-03 (segment 2, cell (3, 4)), min scaled J 0.71, max skew 12.3 deg, ..."
std::string quality_summary(const QualityFigures& q);

}  // namespace segwave::grid
