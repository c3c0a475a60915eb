#pragma once
/// The grid of a body under a free surface, built from parameters.
///
/// Layout (segments numbered 1..14 as in its deck; SideRef segments are 0-based):
///   ring about the body (i clockwise, j outward): 1 front (around the leading edge),
///     2 upper, 3 rear above the wake cut, 4 rear below it, 5 lower;
///   blocks (i along +x, j up): 6 lower-left, 7 bottom, 8 lower-right, 9 right below the cut,
///     10 right above the cut, 11 upper-right, 12 top, 13 upper-left, 14 left.
/// The domain is [-upstream, downstream] x [-bottom, 0] with the mid-chord at (0, -depth); its
/// top (North of 13, 12, 11) is the still free surface y = 0. Five-sided junction cells sit at
/// the ring's four outer corners. The wake cut runs from the trailing edge along the connection
/// between segments 3 and 4, then between 10 and 9, to the outflow.
///
/// Resolution. Only the ring's upper segment sends its grid lines to the free surface, so only
/// its body points are tied to the surface spacing: its intervals are the surface stations of
/// the top block above it, which widens upwards by up to its height (about 27 degrees a side,
/// at most 4 times); its half-width about mid-chord is the largest, up to a quarter chord,
/// whose body spacing is at most 3 times the body's mean spacing. Each surface has a
/// leading-edge zone, that middle and a trailing-edge zone; the end zones are Vinokur
/// distributions from a common end spacing (set by body_points) to the middle's spacing, with
/// counts in proportion to length / sqrt(middle spacing). The ring's front segment takes the
/// upper leading-edge zone and 40 % of the lower one (its lines run to the inflow), the rear
/// segment above the cut the upper trailing-edge zone, the one below the cut 15 % of the lower
/// (their lines run to the outflow); the lower segment takes the rest of the lower surface
/// (its lines run to the bottom).
///
/// The circle has no edges to resolve: its body points are uniform in angle (spacing
/// L / body_points) all round. The upper segment, centred at the top, takes the most surface
/// stations for which the top block widens from the segment's arc at the layers' top (radius
/// a + layer thickness) to the surface by at most its height (about 27 degrees a side): at least
/// 2, at most a quarter of the body points. The lower segment, centred at the bottom, takes the
/// most intervals for which the bottom block widens likewise to its share of the bottom's
/// uniform stations, also at most a quarter. The front segment takes the arc between them round
/// x = -a, the rear segments the arc round x = a, split there by the cut (the row through the
/// point at arc length 0). Its end spacing (for the layers below) is that uniform spacing.
///
/// Near the body. The ring is marched near-body layers (layers.hpp; 0.2 chord thick, at least
/// 1.5 surface spacings, at most a quarter of the gaps to the surface and the bottom; first
/// height twice the end spacing, growth 1.35 at level 0), held, then 4 free rows (at level 0)
/// and the two-line overlap with the blocks. The rest is generated elliptically with the
/// layers' top row as a fixed side, the blocks' rows following the inflow, outflow and bottom
/// distributions (spacing control, as the deck's KSEG/KSID); the ControlSet returned
/// reproduces the layers, so the whole grid is a fixed point of the generator with it. Each
/// level's elliptic part starts from the previous level's, interpolated.
///
/// Refinement. Level k multiplies every count of intervals by 2^k: each boundary distribution
/// (surface stations, body, inflow, outflow, bottom) and the layer heights are the level-0
/// stretching functions sampled 2^k times finer, so the level-k points are every 2^(k-j)-th
/// point of level j; the layers, being a function of (body position, height), nest too. The
/// surface spacing halves exactly, every other spacing halves to within its stretching over
/// one interval. (The interior lines at the segments' two-line overlaps cannot all nest: each
/// overlap is one cell at every level.)
#include <string>
#include <vector>

#include "segwave/grid/generated_grid.hpp"
#include "segwave/grid/quality.hpp"
#include "segwave/grid/section.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Parameters of a body-under-a-free-surface grid (lengths in m, or any one unit).
struct BodyGridParameters {
  SectionShape section;
  double chord = 0.203;            ///< chord; the circle's diameter
  double incidence_deg = 5.0;      ///< nose up (the trailing edge goes down)
  double depth = 0.21;             ///< of the mid-chord (the circle's centre) below the still surface
  double upstream = 2.0;           ///< inflow at x = -upstream (mid-chord at x = 0)
  double downstream = 4.0;         ///< outflow at x = +downstream
  double bottom = 1.5;             ///< bottom at y = -bottom
  double surface_spacing = 0.04;   ///< free-surface station spacing at level 0
  int body_points = 96;            ///< distinct body points at level 0 (times 2^level)
  int level = 0;                   ///< refinement level: every spacing / 2^level
  double layer_thickness = 0.0;    ///< held near-body layers' height; 0: 0.2 chord but at least 1.5 surface spacings, at most a quarter of the gaps to the surface and the bottom
};

/// Sides by role, each list in order along the boundary.
struct BodyGridRoles {
  std::vector<SideRef> free_surface;  ///< upstream to downstream
  std::vector<SideRef> body;          ///< the body loop from the trailing edge (clockwise: lower surface first)
  std::vector<SideRef> wake;          ///< the cut from the trailing edge downstream (B sides, above the cut); empty for the circle
  std::vector<SideRef> inflow;        ///< bottom to top
  std::vector<SideRef> outflow;       ///< bottom to top
  std::vector<SideRef> bottom;        ///< upstream to downstream
};

/// Counts and resolved sizes of a built grid.
struct BodyGridLayout {
  int body_points = 0;        ///< distinct points around the body
  int surface_stations = 0;   ///< free-surface points
  int layer_rows = 0;         ///< held layers above the body (rows 1..layer_rows of the ring)
  double surface_spacing = 0; ///< actual station spacing
  double layer_thickness = 0;
  double first_layer = 0;     ///< height of the first layer
  double end_spacing = 0;     ///< body spacing at the leading and trailing edges
  double middle_spacing = 0;  ///< body spacing in the middle of the upper surface
  std::vector<int> ring_intervals;  ///< body intervals of ring segments 1..5
};

/// Quality of a built grid.
struct BodyGridQuality {
  GridQuality grid;           ///< every cell (grid_quality)
  QualityFigures layers;      ///< the ring's cells in the held layers
  QualityFigures body_cells;  ///< the ring's cells on the body (first row); max_boundary_skew_deg: at the body
  double trailing_edge_limit = 1.0;  ///< sine of half the exterior angle at the trailing edge: the
                                     ///< largest scaled Jacobian the two cells there can have
};

struct BodyGrid {
  BodyGridParameters parameters;
  GeneratedGrid grid;
  /// The part outside the held layers: the ring from the layers' top row (its fixed South
  /// side here) outwards and every block, with its own spec (same segment numbers and sides),
  /// linking, coordinates and control. A regeneration with a moved free surface generates
  /// this part only, so the layers stay as built (coupling::MovingGrid).
  GeneratedGrid outer;
  /// Per point of grid: its point in outer, or -1 for a held layer point below the top row.
  std::vector<int> outer_point;
  BodyGridRoles roles;
  BodyGridLayout layout;
  BodyGridQuality quality;
};

/// Builds the grid. Throws InputError listing every parameter that cannot be gridded and
/// why (the value, and what it conflicts with), NumericalError if the generator does not
/// converge or a cell folds (naming the segment, its role and the cell).
BodyGrid build_body_grid(const BodyGridParameters& parameters);

/// Role of a segment (0-based) of the layout: "ring front", "top block", ...
std::string body_grid_segment_role(int segment);

/// The deck of a built grid (format_deck of its spec): topology, fixed data, spacing-control
/// sides. A deck cannot carry the layers' control, so generating the deck alone gives an
/// elliptic ring in place of the held layers.
std::string body_grid_deck(const BodyGrid& grid);

}  // namespace segwave::grid
