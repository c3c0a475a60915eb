#pragma once
/// The segments of a linked grid as VTK structured blocks ("segment N", i fastest) with one
/// point field: value(g) for the global point g of each local point, g = -1 at ghost
/// corners. Shared by `segwave grid` (point kinds) and `segwave run` (the potential).
#include <functional>
#include <string>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {

std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy,
                                                         const std::string& field,
                                                         const std::function<double(int g)>& value);

}  // namespace segwave::app
