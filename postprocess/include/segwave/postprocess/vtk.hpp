#pragma once
/// VTK XML writers for ParaView (ASCII, no VTK library needed): one StructuredGrid
/// (.vts) per segment, gathered in a MultiBlock (.vtm), with scalar and 2D vector point
/// fields; a .pvd collection for time series.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace segwave::postprocess {

/// One structured block: ni x nj points, i fastest; fields are point data of size ni*nj.
struct StructuredBlock {
  std::string name;
  int ni = 0;
  int nj = 0;
  std::vector<double> x, y, z;  ///< z may be empty (2D grids)
  std::map<std::string, std::vector<double>> point_scalars;
  /// 2D vectors (x and y components), written with three components (z = 0).
  std::map<std::string, std::array<std::vector<double>, 2>> point_vectors;
};

/// Writes `<dir>/<stem>_<k>.vts` for every block and `<dir>/<stem>.vtm` pointing at them.
/// Throws segwave::Error if a file cannot be written or a field has the wrong size.
void write_vtm(const std::filesystem::path& dir, const std::string& stem,
               const std::vector<StructuredBlock>& blocks);

/// One time level of a .pvd collection.
struct PvdEntry {
  double time = 0.0;
  std::string file;  ///< relative to the .pvd
};
void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace segwave::postprocess
