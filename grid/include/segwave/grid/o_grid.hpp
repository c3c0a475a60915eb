#pragma once
/// The steady O-grid builder.
///
/// The O-grid about a closed body is one segment: the body on South (i = 1 at the trailing
/// edge), a far-field circle on North, East matched to West (the self-matched cut line i = 1
/// from the trailing edge to the far field). From the body out it has three parts:
///  - near-body layers (layers.hpp), marched along smoothed normals and held: rows j = 1 ..
///    layer_rings - 1, heights growing geometrically from the body's local spacing (at most the
///    log-polar spacing of the far field) to the layer thickness;
///  - an elliptic annulus (Laplace) from the layers' top row, held as its inner boundary, out
///    to the circle r_in = generated_ratio * r_body (r_body = perimeter / 2 pi): rows up to
///    generated_rings - 1;
///  - log-polar rings (the conformal map of an annulus) to the far field, the same geometric
///    growth, radial points split in proportion to log(radius).
#include <vector>

#include "segwave/grid/generated_grid.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

struct OGrid {
  GeneratedGrid grid;
  int layer_rings = 0;      ///< j = 0 .. layer_rings - 1: the body and the held near-body layers
  int generated_rings = 0;  ///< j = 0 .. generated_rings - 1 came from the layers and the elliptic generator
};

/// body: the n >= 8 distinct points of the closed body loop from its trailing edge (either
/// sense); far field: circle of `radius` about `centre`, point k at the angle of point 0 plus
/// 2 pi k / n in the body's sense; n_radial >= 5 points from the body to the far field.
/// generate = false gives the marched layers and the barycentric fill of the annulus without
/// the elliptic generator. Throws InputError if the far field or the circle r_in does not
/// clear the body (naming the radius needed), NumericalError if the generator does not
/// converge.
OGrid make_o_grid(const std::vector<Point>& body, Point centre, double radius, int n_radial, bool generate = true,
                  double generated_ratio = 2.5);

}  // namespace segwave::grid
