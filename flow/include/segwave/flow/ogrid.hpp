#pragma once
/// O-grids about a closed body for the flow solver: one segment, the body on South
/// (i = 1 at the trailing edge), a far-field circle on North, East matched to West
/// (the self-matched cut line i = 1 from the trailing edge to the far field), generated
/// by the grid library's elliptic generator (Laplace: nearly conformal, so the radial
/// spacing grows geometrically by itself).
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::flow {

struct OGrid {
  grid::GridSpec spec;
  grid::Linking linking;
  grid::Coordinates xy;
  grid::GenerationResult generation;
  int generated_rings = 0;  ///< j = 1..generated_rings came from the elliptic generator
};

/// body: the n distinct points of the closed body loop from its trailing edge (any sense);
/// far field: circle of `radius` about `centre`, point k at the angle of point 0 plus
/// 2 pi k / n in the body's sense; n_radial points from body to far field. The initial
/// grid joins body and far-field points by geometrically stretched straight lines; with
/// `generate` the elliptic generator (Laplace) then relaxes it (warm start).
/// The generator is used up to the circle r_in = generated_ratio * r_body (r_body =
/// perimeter / 2 pi; the generator's fast solver stops converging near radius ratios of
/// 20-30, see docs/flow.md); outside it the grid continues as log-polar rings (the
/// conformal map of an annulus) with the same geometric growth, radial points split in
/// proportion to log(radius). Throws if the generator does not converge.
OGrid make_o_grid(const std::vector<grid::Point>& body, grid::Point centre, double radius, int n_radial,
                  bool generate = true, double generated_ratio = 2.5);

/// Chord of a conformal (Joukowski / Karman-Trefftz) section: the largest distance from the
/// trailing edge z(c) to a point of the section (dense sampling, golden-section refinement).
double conformal_chord(const grid::ConformalSection& section);

}  // namespace segwave::flow
