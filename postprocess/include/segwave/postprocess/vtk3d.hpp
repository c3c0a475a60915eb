#pragma once
/// VTK XML StructuredGrid (.vts) for 3D blocks (extent 0..ni-1, 0..nj-1, 0..nk-1), written
/// by the same VTK-library writer as vtk.hpp (whose StructuredBlock is 2D in extent).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "segwave/grid/algebraic3d.hpp"

namespace segwave::postprocess {

/// Writes one 3D block; point_scalars must have ni*nj*nk values each (i fastest).
/// Throws segwave::Error if a size is wrong or the file cannot be written.
void write_vts_3d(const std::filesystem::path& file, const grid::StructuredPoints3D& block,
                  const std::map<std::string, std::vector<double>>& point_scalars = {});

}  // namespace segwave::postprocess
