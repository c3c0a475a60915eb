#include "segwave/postprocess/vtk_fields.hpp"

#include <fstream>
#include <iomanip>

#include "segwave/core/error.hpp"

namespace segwave::postprocess {

void write_field_vtm(const std::filesystem::path& dir, const std::string& stem, const std::vector<FieldBlock>& blocks) {
  std::filesystem::create_directories(dir);
  std::ofstream vtm(dir / (stem + ".vtm"));
  SEGWAVE_REQUIRE(vtm, "cannot open " << (dir / (stem + ".vtm")).string() << " for writing");
  vtm << "<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <vtkMultiBlockDataSet>\n";
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const FieldBlock& b = blocks[k];
    const std::string name = stem + "_" + std::to_string(k + 1) + ".vts";
    const std::size_t n = static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj);
    SEGWAVE_REQUIRE(b.x.size() == n && b.y.size() == n, "block " << b.name << ": coordinates for " << b.x.size()
                                                                 << " points, expected " << n);
    std::ofstream out(dir / name);
    SEGWAVE_REQUIRE(out, "cannot open " << (dir / name).string() << " for writing");
    out << std::setprecision(12);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <StructuredGrid WholeExtent=\"0 " << b.ni - 1 << " 0 " << b.nj - 1 << " 0 0\">\n"
        << "    <Piece Extent=\"0 " << b.ni - 1 << " 0 " << b.nj - 1 << " 0 0\">\n      <PointData>\n";
    for (const auto& [field, v] : b.scalars) {
      SEGWAVE_REQUIRE(v.size() == n, "block " << b.name << ": field " << field << " has " << v.size() << " values");
      out << "        <DataArray type=\"Float64\" Name=\"" << field << "\" format=\"ascii\">\n";
      for (double s : v) out << s << '\n';
      out << "        </DataArray>\n";
    }
    for (const auto& [field, v] : b.vectors) {
      SEGWAVE_REQUIRE(v[0].size() == n && v[1].size() == n, "block " << b.name << ": vector " << field
                                                                      << " has the wrong size");
      out << "        <DataArray type=\"Float64\" Name=\"" << field
          << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t p = 0; p < n; ++p) out << v[0][p] << ' ' << v[1][p] << " 0\n";
      out << "        </DataArray>\n";
    }
    out << "      </PointData>\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (std::size_t p = 0; p < n; ++p) out << b.x[p] << ' ' << b.y[p] << " 0\n";
    out << "        </DataArray>\n      </Points>\n    </Piece>\n  </StructuredGrid>\n</VTKFile>\n";
    SEGWAVE_REQUIRE(out.good(), "error writing " << (dir / name).string());
    vtm << "    <DataSet index=\"" << k << "\" name=\"" << b.name << "\" file=\"" << name << "\"/>\n";
  }
  vtm << "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  SEGWAVE_REQUIRE(vtm.good(), "error writing " << (dir / (stem + ".vtm")).string());
}

}  // namespace segwave::postprocess
