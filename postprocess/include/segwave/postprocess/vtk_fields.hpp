#pragma once
/// VTK XML structured blocks with scalar and 2D vector point fields (ASCII .vts per block
/// in a .vtm), for flow fields: vectors are written with three components (z = 0).
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace segwave::postprocess {

struct FieldBlock {
  std::string name;
  int ni = 0;
  int nj = 0;
  std::vector<double> x, y;  ///< ni*nj points, i fastest
  std::map<std::string, std::vector<double>> scalars;
  std::map<std::string, std::array<std::vector<double>, 2>> vectors;  ///< (x, y) components
};

/// Writes `<dir>/<stem>_<k>.vts` per block and `<dir>/<stem>.vtm`. Throws segwave::Error
/// on a write failure or a field of the wrong size.
void write_field_vtm(const std::filesystem::path& dir, const std::string& stem, const std::vector<FieldBlock>& blocks);

}  // namespace segwave::postprocess
