// The VTK files, written with the VTK library: each block through vtkXMLStructuredGridWriter
// (binary appended data, zlib compressed), the .vtm and .pvd indexes as vtkXMLDataElement
// trees (the readers are vtkXMLMultiBlockDataReader and ParaView's PVD reader).
#include "segwave/postprocess/vtk.hpp"

#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <sstream>

#include <vtkDoubleArray.h>
#include <vtkIndent.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLStructuredGridWriter.h>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/vtk3d.hpp"

namespace segwave::postprocess {
namespace {

using ScalarFields = std::map<std::string, std::vector<double>>;
using VectorFields = std::map<std::string, std::array<std::vector<double>, 2>>;

// A field of n values (components interleaved) as a VTK array of that name.
vtkNew<vtkDoubleArray> make_array(const std::string& name, int components, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

// One structured grid of ni x nj x nk points (i fastest) written to `file`. The sizes were
// checked by the caller; z empty means the plane z = 0.
void write_structured(const std::filesystem::path& file, const std::array<int, 3>& dims,
                      const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                      const ScalarFields& scalars, const VectorFields& vectors) {
  const auto n = static_cast<vtkIdType>(x.size());
  vtkNew<vtkStructuredGrid> grid;
  grid->SetDimensions(dims[0], dims[1], dims[2]);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType q = 0; q < n; ++q) {
    const auto k = static_cast<std::size_t>(q);
    points->SetPoint(q, x[k], y[k], z.empty() ? 0.0 : z[k]);
  }
  grid->SetPoints(points);
  for (const auto& [name, values] : scalars) {
    auto a = make_array(name, 1, n);
    for (vtkIdType q = 0; q < n; ++q) a->SetValue(q, values[static_cast<std::size_t>(q)]);
    grid->GetPointData()->AddArray(a);
  }
  for (const auto& [name, v] : vectors) {  // 2D vectors as three components, z = 0 (ParaView's glyphs)
    auto a = make_array(name, 3, n);
    for (vtkIdType q = 0; q < n; ++q) {
      const auto k = static_cast<std::size_t>(q);
      a->SetTuple3(q, v[0][k], v[1][k], 0.0);
    }
    grid->GetPointData()->AddArray(a);
  }
  // Written to a string, then through AtomicFile: a killed run leaves the previous file or
  // the complete new one, never a half-written field.
  vtkNew<vtkXMLStructuredGridWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);  // the fastest: these files are written often and read once
  writer->SetHeaderTypeToUInt64();
  SEGWAVE_REQUIRE(writer->Write() == 1, "cannot write " << file.string() << " (VTK error code "
                                                        << writer->GetErrorCode() << ")");
  const std::string content = writer->GetOutputString();
  write_file_atomically(file, [&](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

void require_sizes(const std::string& what, std::size_t n, const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z, const ScalarFields& scalars, const VectorFields& vectors) {
  SEGWAVE_REQUIRE(x.size() == n && y.size() == n && (z.empty() || z.size() == n),
                  what << ": coordinate arrays have " << x.size() << ", " << y.size() << ", " << z.size()
                       << " values for " << n << " points");
  for (const auto& [name, values] : scalars)
    SEGWAVE_REQUIRE(values.size() == n,
                    what << ": field " << name << " has " << values.size() << " values for " << n << " points");
  for (const auto& [name, v] : vectors)
    SEGWAVE_REQUIRE(v[0].size() == n && v[1].size() == n, what << ": vector " << name << " has " << v[0].size()
                                                                << " and " << v[1].size() << " values for " << n
                                                                << " points");
}

// Doubles in index files with all their digits (vtkXMLDataElement's own conversion keeps six).
std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
  return s.str();
}

// An index file: <?xml?> and a VTKFile element of `type` holding `body`.
void write_index(const std::filesystem::path& file, const std::string& type, vtkXMLDataElement* body) {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", type.c_str());
  root->SetAttribute("version", "1.0");
  root->SetAttribute("byte_order", "LittleEndian");
  root->SetAttribute("header_type", "UInt64");
  root->AddNestedElement(body);
  write_file_atomically(file, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n";
    root->PrintXML(out, vtkIndent());
  });
}

}  // namespace

void write_vtm(const std::filesystem::path& dir, const std::string& stem,
               const std::vector<StructuredBlock>& blocks) {
  for (const auto& b : blocks)
    require_sizes("block " + b.name, static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj), b.x, b.y, b.z,
                  b.point_scalars, b.point_vectors);
  std::filesystem::create_directories(dir);
  vtkNew<vtkXMLDataElement> multiblock;
  multiblock->SetName("vtkMultiBlockDataSet");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const StructuredBlock& b = blocks[k];
    const std::string name = stem + "_" + std::to_string(k + 1) + ".vts";
    write_structured(dir / name, {b.ni, b.nj, 1}, b.x, b.y, b.z, b.point_scalars, b.point_vectors);
    vtkNew<vtkXMLDataElement> entry;
    entry->SetName("DataSet");
    entry->SetIntAttribute("index", static_cast<int>(k));
    entry->SetAttribute("name", b.name.c_str());
    entry->SetAttribute("file", name.c_str());
    multiblock->AddNestedElement(entry);
  }
  write_index(dir / (stem + ".vtm"), "vtkMultiBlockDataSet", multiblock);
}

void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const auto& e : entries) {
    SEGWAVE_REQUIRE(std::isfinite(e.time), "pvd " << file.string() << ": time " << e.time << " of " << e.file);
    vtkNew<vtkXMLDataElement> entry;
    entry->SetName("DataSet");
    entry->SetAttribute("timestep", exact(e.time).c_str());
    entry->SetAttribute("group", "");
    entry->SetAttribute("part", "0");
    entry->SetAttribute("file", e.file.c_str());
    collection->AddNestedElement(entry);
  }
  write_index(file, "Collection", collection);
}

void write_vts_3d(const std::filesystem::path& file, const grid::StructuredPoints3D& b,
                  const std::map<std::string, std::vector<double>>& point_scalars) {
  SEGWAVE_REQUIRE(b.ni >= 1 && b.nj >= 1 && b.nk >= 1,
                  "vts 3D " << file.string() << ": block " << b.ni << " x " << b.nj << " x " << b.nk);
  require_sizes("vts 3D " + file.string(),
                static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj) * static_cast<std::size_t>(b.nk), b.x,
                b.y, b.z, point_scalars, {});
  SEGWAVE_REQUIRE(!b.z.empty(), "vts 3D " << file.string() << ": no z coordinates");
  write_structured(file, {b.ni, b.nj, b.nk}, b.x, b.y, b.z, point_scalars, {});
}

}  // namespace segwave::postprocess
