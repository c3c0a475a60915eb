#include "segwave/postprocess/vtk3d.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "segwave/core/error.hpp"

namespace segwave::postprocess {

void write_vts_3d(const std::filesystem::path& file, const grid::StructuredPoints3D& b,
                  const std::map<std::string, std::vector<double>>& point_scalars) {
  const std::size_t n = static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj) * static_cast<std::size_t>(b.nk);
  SEGWAVE_REQUIRE(b.ni >= 1 && b.nj >= 1 && b.nk >= 1 && b.x.size() == n && b.y.size() == n && b.z.size() == n,
                  "vts 3D: block " << b.ni << " x " << b.nj << " x " << b.nk << " has " << b.x.size() << " points");
  std::ofstream out(file);
  SEGWAVE_REQUIRE(out, "cannot open " << file.string() << " for writing");
  out << std::setprecision(16);
  const auto extent = [&] {
    std::ostringstream e;
    e << "0 " << b.ni - 1 << " 0 " << b.nj - 1 << " 0 " << b.nk - 1;
    return e.str();
  }();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <StructuredGrid WholeExtent=\"" << extent << "\">\n"
      << "    <Piece Extent=\"" << extent << "\">\n      <PointData>\n";
  for (const auto& [name, values] : point_scalars) {
    SEGWAVE_REQUIRE(values.size() == n, "vts 3D: field " << name << " has " << values.size() << " values for " << n << " points");
    out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (double v : values) out << v << '\n';
    out << "        </DataArray>\n";
  }
  out << "      </PointData>\n      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t q = 0; q < n; ++q) out << b.x[q] << ' ' << b.y[q] << ' ' << b.z[q] << '\n';
  out << "        </DataArray>\n      </Points>\n    </Piece>\n  </StructuredGrid>\n</VTKFile>\n";
  SEGWAVE_REQUIRE(out.good(), "error writing " << file.string());
}

}  // namespace segwave::postprocess
