#pragma once
/// The segments of a linked grid as VTK structured blocks ("segment N", i fastest; ghost
/// corners completed as in grid::segment_coordinates), and their point fields. Shared by
/// `segwave grid` (point kinds) and `segwave run` (the potential, cp, the velocity).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {

/// The blocks with their coordinates and no fields.
std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy);

/// The blocks with one point field: value(g) for the global point g of each local point,
/// g = -1 at ghost corners.
std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy,
                                                         const std::string& field,
                                                         const std::function<double(int g)>& value);

/// Adds a point field to blocks made by segment_blocks: value(p) at every local point p
/// (ghost corners included: the caller decides what they show).
void add_point_scalar(std::vector<postprocess::StructuredBlock>& blocks, const grid::Linking& linking,
                      const std::string& field, const std::function<double(const grid::LocalPoint& p)>& value);
/// The same for a 2D vector field (x and y components).
void add_point_vector(std::vector<postprocess::StructuredBlock>& blocks, const grid::Linking& linking,
                      const std::string& field,
                      const std::function<std::array<double, 2>(const grid::LocalPoint& p)>& value);

}  // namespace segwave::app
