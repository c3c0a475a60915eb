// The VTK files read back through VTK's own readers: block names, sizes, coordinates and
// point fields bit for bit (binary appended data), the time values of a .pvd series, the
// format (appended, zlib), and the files the grid command writes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLUtilities.h>

#include "commands.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace fs = std::filesystem;
using segwave::postprocess::StructuredBlock;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "vtk" / name;
  fs::remove_all(dir);
  return dir;
}

// A block of ni x nj points on a sheared, curved patch with fields of distinct irrational values.
StructuredBlock test_block(const std::string& name, int ni, int nj, double shift) {
  StructuredBlock b;
  b.name = name;
  b.ni = ni;
  b.nj = nj;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const double x = shift + i / 3.0 + 0.1 * std::sin(j * 0.7), y = j / 7.0 + 0.05 * i * i;
      b.x.push_back(x);
      b.y.push_back(y);
      b.point_scalars["phi"].push_back(std::exp(-x) * std::cos(y));
      b.point_scalars["cp"].push_back(1.0 - x * x / std::sqrt(2.0));
      b.point_vectors["velocity"][0].push_back(-std::exp(-x) * std::cos(y));
      b.point_vectors["velocity"][1].push_back(-std::exp(-x) * std::sin(y) / 3.0);
    }
  return b;
}

vtkSmartPointer<vtkMultiBlockDataSet> read_vtm(const fs::path& file) {
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  return vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
}

std::string block_name(vtkMultiBlockDataSet* mb, unsigned k) {
  vtkInformation* info = mb->GetMetaData(k);
  return info && info->Has(vtkCompositeDataSet::NAME()) ? info->Get(vtkCompositeDataSet::NAME()) : "";
}

// The XML header of a VTK file (everything before its appended binary data).
std::string header_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  return text.substr(0, text.find("<AppendedData"));
}

void expect_block_equal(vtkStructuredGrid* g, const StructuredBlock& b) {
  ASSERT_NE(g, nullptr);
  int dims[3];
  g->GetDimensions(dims);
  EXPECT_EQ(dims[0], b.ni);
  EXPECT_EQ(dims[1], b.nj);
  EXPECT_EQ(dims[2], 1);
  ASSERT_EQ(g->GetNumberOfPoints(), static_cast<vtkIdType>(b.x.size()));
  vtkDataArray* phi = g->GetPointData()->GetArray("phi");
  vtkDataArray* cp = g->GetPointData()->GetArray("cp");
  vtkDataArray* vel = g->GetPointData()->GetArray("velocity");
  ASSERT_TRUE(phi && cp && vel);
  ASSERT_EQ(vel->GetNumberOfComponents(), 3);
  for (vtkIdType q = 0; q < g->GetNumberOfPoints(); ++q) {
    const auto k = static_cast<std::size_t>(q);
    double p[3];
    g->GetPoint(q, p);
    EXPECT_EQ(p[0], b.x[k]);  // binary Float64: the very same doubles
    EXPECT_EQ(p[1], b.y[k]);
    EXPECT_EQ(p[2], 0.0);
    EXPECT_EQ(phi->GetTuple1(q), b.point_scalars.at("phi")[k]);
    EXPECT_EQ(cp->GetTuple1(q), b.point_scalars.at("cp")[k]);
    EXPECT_EQ(vel->GetComponent(q, 0), b.point_vectors.at("velocity")[0][k]);
    EXPECT_EQ(vel->GetComponent(q, 1), b.point_vectors.at("velocity")[1][k]);
    EXPECT_EQ(vel->GetComponent(q, 2), 0.0);
  }
}

}  // namespace

TEST(Vtk, MultiBlockReadsBackWithNamesSizesAndExactValues) {
  const fs::path dir = fresh_dir("multiblock");
  const std::vector<StructuredBlock> blocks{test_block("segment 1", 7, 5, 0.0), test_block("segment 2", 4, 9, 2.0)};
  segwave::postprocess::write_vtm(dir, "flow", blocks);
  for (const char* f : {"flow.vtm", "flow_1.vts", "flow_2.vts"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto mb = read_vtm(dir / "flow.vtm");
  ASSERT_NE(mb, nullptr);
  ASSERT_EQ(mb->GetNumberOfBlocks(), 2u);
  for (unsigned k = 0; k < 2; ++k) {
    EXPECT_EQ(block_name(mb, k), blocks[k].name);
    expect_block_equal(vtkStructuredGrid::SafeDownCast(mb->GetBlock(k)), blocks[k]);
  }
  // binary appended data, zlib compressed, in every piece
  for (const char* f : {"flow_1.vts", "flow_2.vts"}) {
    const std::string h = header_of(dir / f);
    EXPECT_NE(h.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos) << f << ":\n" << h;
    EXPECT_NE(h.find("format=\"appended\""), std::string::npos) << f;
    EXPECT_EQ(h.find("format=\"ascii\""), std::string::npos) << f;
    EXPECT_EQ(h.find("format=\"binary\""), std::string::npos) << f;
  }
}

TEST(Vtk, TimeSeriesKeepsEveryTimeValueExactly) {
  const fs::path dir = fresh_dir("series");
  std::vector<segwave::postprocess::PvdEntry> entries;
  for (int step = 0; step < 3; ++step) {
    const double time = step / 3.0 + 1e-9 * std::sqrt(2.0);  // needs all 17 digits
    StructuredBlock b = test_block("segment 1", 3, 3, time);
    b.point_scalars["time"] = std::vector<double>(9, time);
    const std::string stem = "grid_" + std::to_string(step);
    segwave::postprocess::write_vtm(dir / "fields", stem, {b});
    entries.push_back({time, "fields/" + stem + ".vtm"});
  }
  segwave::postprocess::write_pvd(dir / "grid.pvd", entries);

  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / "grid.pvd").string().c_str()));
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
  for (int k = 0; k < 3; ++k) {
    vtkXMLDataElement* e = collection->GetNestedElement(k);
    double time = -1.0;
    ASSERT_TRUE(e->GetScalarAttribute("timestep", time));
    EXPECT_EQ(time, entries[static_cast<std::size_t>(k)].time);
    const auto mb = read_vtm(dir / e->GetAttribute("file"));
    ASSERT_NE(mb, nullptr);
    ASSERT_EQ(mb->GetNumberOfBlocks(), 1u);
    auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(0));
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->GetPointData()->GetArray("time")->GetTuple1(4), time);
  }
}

TEST(Vtk, AFieldOfTheWrongSizeIsAnErrorAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  std::vector<StructuredBlock> blocks{test_block("segment 1", 4, 4, 0.0), test_block("segment 2", 4, 4, 1.0)};
  blocks[1].point_scalars["cp"].pop_back();
  try {
    segwave::postprocess::write_vtm(dir, "flow", blocks);
    FAIL() << "no error";
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("block segment 2: field cp has 15 values for 16 points"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "flow.vtm"));
  EXPECT_FALSE(fs::exists(dir / "flow_1.vts"));
}

TEST(Vtk, GridCommandBlocksAreThePlot3dGridWithPointKinds) {
  const fs::path dir = fresh_dir("grid_command");
  const std::string input = std::string(SEGWAVE_SOURCE_DIR) + "/cases/quarter_annulus/quarter_annulus.toml";
  std::ostringstream out, err;
  ASSERT_EQ(segwave::app::run_segwave({"grid", input, "--out", dir.string()}, out, err), 0) << err.str();
  const auto plot3d = segwave::grid::read_plot3d(dir / "grid.xyz");
  const auto mb = read_vtm(dir / "grid.vtm");
  ASSERT_NE(mb, nullptr);
  ASSERT_EQ(mb->GetNumberOfBlocks(), static_cast<unsigned>(plot3d.size()));
  for (unsigned k = 0; k < mb->GetNumberOfBlocks(); ++k) {
    EXPECT_EQ(block_name(mb, k), "segment " + std::to_string(k + 1));
    auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(k));
    ASSERT_NE(g, nullptr);
    const auto& b = plot3d[k];
    int dims[3];
    g->GetDimensions(dims);
    ASSERT_EQ(dims[0], b.ni);
    ASSERT_EQ(dims[1], b.nj);
    vtkDataArray* kind = g->GetPointData()->GetArray("point_kind");
    ASSERT_NE(kind, nullptr);
    for (int j = 0; j < b.nj; ++j)
      for (int i = 0; i < b.ni; ++i) {
        const vtkIdType q = i + static_cast<vtkIdType>(b.ni) * j;
        double p[3];
        g->GetPoint(q, p);
        const auto m = static_cast<std::size_t>(q);
        EXPECT_NEAR(p[0], b.x[m], 1e-12 * (1.0 + std::abs(b.x[m])));  // Plot3D is formatted text
        EXPECT_NEAR(p[1], b.y[m], 1e-12 * (1.0 + std::abs(b.y[m])));
        // free (1) inside and along the matched side (segment 1's east, segment 2's west, the
        // overlap's points are interior to the partner), fixed (0) on the fixed sides and corners
        const bool on_matched = j > 0 && j < b.nj - 1 && i == (k == 0 ? b.ni - 1 : 0);
        const bool inside = i > 0 && j > 0 && i < b.ni - 1 && j < b.nj - 1;
        EXPECT_EQ(kind->GetTuple1(q), inside || on_matched ? 1.0 : 0.0)
            << "segment " << k + 1 << " (" << i << ", " << j << ")";
      }
  }
}

// A free-surface run of a uniform stream (the tank's grid, U = 0.5 m/s from an impulsive
// start, a flat still surface, no body): the flow is the stream itself, so every time level
// of grid.pvd after the start has phi = 0, velocity = (U, 0, 0) and cp = 0 at every point; the
// level t = 0 is the fluid at rest (U(0) = 0): velocity 0 and cp = 1.
TEST(Vtk, FreeSurfaceLevelsCarryVelocityAndCpOfTheSolution) {
  const fs::path dir = fresh_dir("free_surface_stream");
  const std::string tank = std::string(SEGWAVE_SOURCE_DIR) + "/cases/standing_wave_tank/standing_wave_tank.toml";
  std::ostringstream out, err;
  ASSERT_EQ(segwave::app::run_segwave({"run", tank, "--out", dir.string(), "--set", "free_surface.speed=0.5", "--set",
                                       "free_surface.amplitude=0.0", "--set", "free_surface.end_time=0.0565", "--set",
                                       "free_surface.output_every=2"},
                                      out, err),
            0)
      << err.str();
  vtkSmartPointer<vtkXMLDataElement> pvd;
  pvd.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / "grid.pvd").string().c_str()));
  ASSERT_NE(pvd, nullptr);
  vtkXMLDataElement* collection = pvd->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_GE(collection->GetNumberOfNestedElements(), 3);  // t = 0 and two output steps
  for (int level = 0; level < collection->GetNumberOfNestedElements(); ++level) {
    const auto mb = read_vtm(dir / collection->GetNestedElement(level)->GetAttribute("file"));
    ASSERT_NE(mb, nullptr);
    ASSERT_EQ(mb->GetNumberOfBlocks(), 2u);
    for (unsigned k = 0; k < mb->GetNumberOfBlocks(); ++k) {
      auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(k));
      ASSERT_NE(g, nullptr);
      vtkDataArray* phi = g->GetPointData()->GetArray("phi");
      vtkDataArray* velocity = g->GetPointData()->GetArray("velocity");
      vtkDataArray* cp = g->GetPointData()->GetArray("cp");
      ASSERT_TRUE(phi && velocity && cp) << "level " << level;
      ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
      const double U = level == 0 ? 0.0 : 0.5;
      for (vtkIdType q = 0; q < g->GetNumberOfPoints(); ++q) {
        const double* v = velocity->GetTuple3(q);
        ASSERT_NEAR(v[0], U, 1e-12) << "level " << level << " segment " << k + 1 << " point " << q;
        ASSERT_NEAR(v[1], 0.0, 1e-12);
        ASSERT_EQ(v[2], 0.0);
        ASSERT_NEAR(cp->GetTuple1(q), level == 0 ? 1.0 : 0.0, 1e-12);
        ASSERT_NEAR(phi->GetTuple1(q), 0.0, 1e-12);
      }
    }
  }
  // Without a stream (U0 = 0) cp is not defined and not written; the velocity is.
  const fs::path still = fresh_dir("free_surface_still");
  ASSERT_EQ(segwave::app::run_segwave({"run", tank, "--out", still.string(), "--set", "free_surface.end_time=0.0113"},
                                      out, err),
            0)
      << err.str();
  const auto mb = read_vtm(still / "fields" / "grid_0.vtm");
  ASSERT_NE(mb, nullptr);
  auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(0));
  ASSERT_NE(g, nullptr);
  EXPECT_NE(g->GetPointData()->GetArray("velocity"), nullptr);
  EXPECT_EQ(g->GetPointData()->GetArray("cp"), nullptr);
}
