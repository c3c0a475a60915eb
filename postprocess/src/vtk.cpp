#include "segwave/postprocess/vtk.hpp"

#include <iomanip>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"

namespace segwave::postprocess {
namespace {

// Every VTK file is written atomically: complete, or the previous one (a killed run
// leaves no half-written field).
std::ostream& begin(AtomicFile& file) {
  std::ostream& out = file.stream();
  out << std::setprecision(16);
  return out;
}

void write_vts(const std::filesystem::path& file, const StructuredBlock& b) {
  const std::size_t n = static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj);
  SEGWAVE_REQUIRE(b.x.size() == n && b.y.size() == n && (b.z.empty() || b.z.size() == n),
                  "block " << b.name << ": coordinate arrays do not have " << n << " points");
  AtomicFile f(file);
  std::ostream& out = begin(f);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"StructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <StructuredGrid WholeExtent=\"0 " << b.ni - 1 << " 0 " << b.nj - 1 << " 0 0\">\n"
      << "    <Piece Extent=\"0 " << b.ni - 1 << " 0 " << b.nj - 1 << " 0 0\">\n"
      << "      <PointData>\n";
  for (const auto& [name, values] : b.point_scalars) {
    SEGWAVE_REQUIRE(values.size() == n, "block " << b.name << ": field " << name << " has " << values.size()
                                                 << " values for " << n << " points");
    out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (double v : values) out << v << '\n';
    out << "        </DataArray>\n";
  }
  for (const auto& [name, v] : b.point_vectors) {
    SEGWAVE_REQUIRE(v[0].size() == n && v[1].size() == n, "block " << b.name << ": vector " << name << " has "
                                                                     << v[0].size() << " values for " << n << " points");
    out << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) out << v[0][k] << ' ' << v[1][k] << " 0\n";
    out << "        </DataArray>\n";
  }
  out << "      </PointData>\n      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) out << b.x[k] << ' ' << b.y[k] << ' ' << (b.z.empty() ? 0.0 : b.z[k]) << '\n';
  out << "        </DataArray>\n      </Points>\n    </Piece>\n  </StructuredGrid>\n</VTKFile>\n";
  f.commit();
}

}  // namespace

void write_vtm(const std::filesystem::path& dir, const std::string& stem,
               const std::vector<StructuredBlock>& blocks) {
  std::filesystem::create_directories(dir);
  AtomicFile f(dir / (stem + ".vtm"));
  std::ostream& out = begin(f);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <vtkMultiBlockDataSet>\n";
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::string name = stem + "_" + std::to_string(k + 1) + ".vts";
    write_vts(dir / name, blocks[k]);
    out << "    <DataSet index=\"" << k << "\" name=\"" << blocks[k].name << "\" file=\"" << name << "\"/>\n";
  }
  out << "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  f.commit();
}

void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  AtomicFile f(file);
  std::ostream& out = begin(f);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& e : entries)
    out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  f.commit();
}

}  // namespace segwave::postprocess
