#pragma once
/// Physical coordinates of a linked segmented grid and their initialisation.
#include <string>
#include <vector>

#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Coordinates of every global point (size Linking::n_points()), structure of arrays.
struct Coordinates {
  std::vector<double> x;
  std::vector<double> y;
};

/// Copies the fixed-side data of the spec into the fixed points of xy (resized if needed).
void set_fixed_points(const GridSpec& spec, const Linking& linking, Coordinates& xy);

/// INMESH initialisation: fixed points from the data; then per segment transfinite
/// interpolation where all four sides are fixed, else linear interpolation between two
/// opposite initialisation sides (NTYP = +-1; East-West first, then North-South). A
/// point takes the value of its host segment when that segment was initialised.
/// Segments with neither are filled by transfinite interpolation of their four boundary
/// lines once those are known (from neighbours), and any point still unknown by
/// averaging known neighbours. Throws segwave::Error if some point stays unknown.
Coordinates initial_coordinates(const GridSpec& spec, const Linking& linking);

/// Coordinates of segment s as an IL x JL block (i fastest). Ghost corners (irregular
/// junctions) are completed as parallelograms from their three neighbours.
void segment_coordinates(const Linking& linking, const Coordinates& xy, int s, std::vector<double>& x,
                         std::vector<double>& y);

/// Coordinate of the largest magnitude, for relative tolerances.
double coordinate_scale(const Coordinates& xy);

}  // namespace segwave::grid

namespace segwave::grid {
/// Jacobian-sign consistency of the initial grid: every segment initialised from its own
/// data (four fixed sides, or two opposite initialisation sides) must have a total signed
/// area of the sign of all those segments together. One message per segment that is the
/// other way round (its boundary data run clockwise where the rest run counter-clockwise,
/// or the reverse); empty when consistent. Segments filled from their neighbours are not
/// judged: their initial grid says nothing about their data.
std::vector<std::string> orientation_problems(const GridSpec& spec, const Linking& linking, const Coordinates& xy);
}  // namespace segwave::grid
