// CGNS output read back through the CGNS library: zone sizes and coordinates, the 1-to-1
// records (every range point and the line inside it land, through the Transform, on the
// donor points with the same coordinates), boundary patches (names, types, ranges,
// families), fields; bad roles and fields rejected with nothing written.
#include <gtest/gtest.h>

#include <cgnslib.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLUtilities.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "grid_fixtures.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/postprocess/cgns.hpp"

using namespace segwave;
using namespace segwave::grid;
namespace fs = std::filesystem;
namespace pp = segwave::postprocess;

namespace {

const double pi = 3.14159265358979323846;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A smooth, non-affine map of the index grid, so no two points coincide by accident.
Point curved(int I, int J) { return {I + 0.02 * J * J, J + 0.03 * I + 0.001 * I * I}; }

// The partition's coordinates: every local point at curved(I, J) of its global (I, J).
Coordinates partition_coordinates(const test::Partition& P, const Linking& L) {
  Coordinates xy;
  xy.x.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  xy.y = xy.x;
  for (int s = 0; s < L.n_segments(); ++s) {
    const auto pts = L.segment_points(s);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto [I, J] = P.map[static_cast<std::size_t>(s)][k];
      xy.x[pts[k]] = curved(I, J).x;
      xy.y[pts[k]] = curved(I, J).y;
    }
  }
  return xy;
}

struct Record1to1 {
  std::string name, donor;
  std::array<cgsize_t, 4> range{}, donor_range{};
  std::array<int, 2> transform{};
};
struct Bc {
  std::string name, family;
  CGNS_ENUMT(BCType_t) type{};  // the family's FamilyBC type (the patch's own is FamilySpecified)
  std::array<cgsize_t, 4> range{};
};
struct Zone {
  std::string name;
  int il = 0, jl = 0;
  std::vector<double> x, y;
  std::vector<Record1to1> interfaces;
  std::vector<Bc> bcs;
  std::map<std::string, std::vector<double>> fields;
  double at(const std::vector<double>& v, int i, int j) const { return v[static_cast<std::size_t>((j - 1) * il + i - 1)]; }
};

// Everything the writer puts in a file, through the mid-level library in read mode.
std::vector<Zone> read_cgns(const fs::path& file) {
  std::vector<Zone> zones;
  int fn = 0, nbases = 0, nzones = 0, cell = 0, phys = 0;
  char name[33];
  EXPECT_EQ(cg_open(file.c_str(), CG_MODE_READ, &fn), CG_OK) << cg_get_error();
  EXPECT_EQ(cg_nbases(fn, &nbases), CG_OK);
  EXPECT_EQ(nbases, 1);
  EXPECT_EQ(cg_base_read(fn, 1, name, &cell, &phys), CG_OK);
  EXPECT_EQ(cell, 2);
  EXPECT_EQ(phys, 2);
  // Families and their BC types.
  std::map<std::string, CGNS_ENUMT(BCType_t)> family_type;
  int nfamilies = 0;
  EXPECT_EQ(cg_nfamilies(fn, 1, &nfamilies), CG_OK);
  for (int F = 1; F <= nfamilies; ++F) {
    int nboco = 0, ngeos = 0;
    char fambc[33];
    CGNS_ENUMT(BCType_t) type{};
    EXPECT_EQ(cg_family_read(fn, 1, F, name, &nboco, &ngeos), CG_OK);
    EXPECT_EQ(nboco, 1) << name;
    EXPECT_EQ(cg_fambc_read(fn, 1, F, 1, fambc, &type), CG_OK);
    family_type[name] = type;
  }
  EXPECT_EQ(cg_nzones(fn, 1, &nzones), CG_OK);
  for (int Z = 1; Z <= nzones; ++Z) {
    Zone z;
    cgsize_t size[6];
    CGNS_ENUMT(ZoneType_t) type{};
    EXPECT_EQ(cg_zone_read(fn, 1, Z, name, size), CG_OK);
    EXPECT_EQ(cg_zone_type(fn, 1, Z, &type), CG_OK);
    EXPECT_EQ(type, CGNS_ENUMV(Structured));
    z.name = name;
    z.il = static_cast<int>(size[0]);
    z.jl = static_cast<int>(size[1]);
    EXPECT_EQ(size[2], size[0] - 1);
    EXPECT_EQ(size[3], size[1] - 1);
    EXPECT_EQ(size[4], 0);
    EXPECT_EQ(size[5], 0);
    const cgsize_t lo[2] = {1, 1}, hi[2] = {size[0], size[1]};
    z.x.resize(static_cast<std::size_t>(size[0] * size[1]));
    z.y = z.x;
    EXPECT_EQ(cg_coord_read(fn, 1, Z, "CoordinateX", CGNS_ENUMV(RealDouble), lo, hi, z.x.data()), CG_OK);
    EXPECT_EQ(cg_coord_read(fn, 1, Z, "CoordinateY", CGNS_ENUMV(RealDouble), lo, hi, z.y.data()), CG_OK);
    int n1to1 = 0, nbocos = 0, nsols = 0;
    EXPECT_EQ(cg_n1to1(fn, 1, Z, &n1to1), CG_OK);
    for (int I = 1; I <= n1to1; ++I) {
      Record1to1 r;
      char donor[33];
      EXPECT_EQ(cg_1to1_read(fn, 1, Z, I, name, donor, r.range.data(), r.donor_range.data(), r.transform.data()),
                CG_OK);
      r.name = name;
      r.donor = donor;
      z.interfaces.push_back(r);
    }
    EXPECT_EQ(cg_nbocos(fn, 1, Z, &nbocos), CG_OK);
    for (int BC = 1; BC <= nbocos; ++BC) {
      Bc b;
      CGNS_ENUMT(PointSetType_t) ptset{};
      cgsize_t npnts = 0, normal_size = 0;
      int normal_index[2], ndataset = 0;
      CGNS_ENUMT(DataType_t) normal_type{};
      CGNS_ENUMT(BCType_t) written{};
      EXPECT_EQ(cg_boco_info(fn, 1, Z, BC, name, &written, &ptset, &npnts, normal_index, &normal_size, &normal_type,
                             &ndataset),
                CG_OK);
      EXPECT_EQ(written, CGNS_ENUMV(FamilySpecified)) << name;
      EXPECT_EQ(ptset, CGNS_ENUMV(PointRange));
      EXPECT_EQ(npnts, 2);
      b.name = name;
      EXPECT_EQ(cg_boco_read(fn, 1, Z, BC, b.range.data(), nullptr), CG_OK);
      char family[33] = "";
      EXPECT_EQ(cg_goto(fn, 1, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"), CG_OK);
      EXPECT_EQ(cg_famname_read(family), CG_OK) << b.name;
      b.family = family;
      EXPECT_EQ(family_type.count(b.family), 1u) << b.family;
      b.type = family_type[b.family];
      z.bcs.push_back(b);
    }
    EXPECT_EQ(cg_nsols(fn, 1, Z, &nsols), CG_OK);
    if (nsols > 0) {
      EXPECT_EQ(nsols, 1);
      CGNS_ENUMT(GridLocation_t) loc{};
      EXPECT_EQ(cg_sol_info(fn, 1, Z, 1, name, &loc), CG_OK);
      EXPECT_EQ(std::string(name), "FlowSolution");
      EXPECT_EQ(loc, CGNS_ENUMV(Vertex));
      int nfields = 0;
      EXPECT_EQ(cg_nfields(fn, 1, Z, 1, &nfields), CG_OK);
      for (int F = 1; F <= nfields; ++F) {
        CGNS_ENUMT(DataType_t) dt{};
        EXPECT_EQ(cg_field_info(fn, 1, Z, 1, F, &dt, name), CG_OK);
        EXPECT_EQ(dt, CGNS_ENUMV(RealDouble));
        std::vector<double> v(z.x.size());
        EXPECT_EQ(cg_field_read(fn, 1, Z, 1, name, CGNS_ENUMV(RealDouble), lo, hi, v.data()), CG_OK);
        z.fields[name] = std::move(v);
      }
    }
    zones.push_back(std::move(z));
  }
  EXPECT_EQ(cg_close(fn), CG_OK);
  return zones;
}

const Zone& zone_named(const std::vector<Zone>& zones, const std::string& name) {
  for (const Zone& z : zones)
    if (z.name == name) return z;
  throw std::runtime_error("no zone " + name);
}

// The SIDS Transform: donor index of a zone index.
std::array<cgsize_t, 2> donor_index(const Record1to1& r, std::array<cgsize_t, 2> p) {
  std::array<cgsize_t, 2> q{r.donor_range[0], r.donor_range[1]};
  for (int a = 0; a < 2; ++a) {
    const int t = r.transform[static_cast<std::size_t>(a)];
    const int b = std::abs(t) - 1;
    q[static_cast<std::size_t>(b)] += (t > 0 ? 1 : -1) * (p[static_cast<std::size_t>(a)] - r.range[static_cast<std::size_t>(a)]);
  }
  return q;
}

bool on_boundary(const Zone& z, std::array<cgsize_t, 2> p) {
  return p[0] == 1 || p[0] == z.il || p[1] == 1 || p[1] == z.jl;
}

// Every 1-to-1 record relates coincident points, the range on a face of its zone, and the
// line one step inside the zone lands on the donor's face (the two-line overlap). Returns
// the number of range points checked.
int check_interfaces(const std::vector<Zone>& zones) {
  int checked = 0;
  for (const Zone& z : zones)
    for (const Record1to1& r : z.interfaces) {
      const Zone& d = zone_named(zones, r.donor);
      const int axis = r.range[0] == r.range[2] ? 0 : 1;  // constant index of the face
      EXPECT_EQ(r.range[axis], r.range[axis + 2]) << z.name << " " << r.name;
      EXPECT_TRUE(r.range[axis] == 1 || r.range[axis] == (axis == 0 ? z.il : z.jl)) << z.name << " " << r.name;
      const cgsize_t inward = r.range[axis] == 1 ? 1 : -1;
      const int along = 1 - axis;
      const cgsize_t step = r.range[along + 2] >= r.range[along] ? 1 : -1;
      // The range's end maps to the donor range's end.
      const auto end = donor_index(r, {r.range[2], r.range[3]});
      EXPECT_EQ(end[0], r.donor_range[2]) << z.name << " " << r.name;
      EXPECT_EQ(end[1], r.donor_range[3]) << z.name << " " << r.name;
      for (cgsize_t k = r.range[along]; k != r.range[along + 2] + step; k += step) {
        std::array<cgsize_t, 2> p{};
        p[static_cast<std::size_t>(axis)] = r.range[axis];
        p[static_cast<std::size_t>(along)] = k;
        const auto q = donor_index(r, p);
        if (!(q[0] >= 1 && q[0] <= d.il && q[1] >= 1 && q[1] <= d.jl)) {
          ADD_FAILURE() << z.name << " " << r.name << ": donor point outside the donor zone";
          return checked;
        }
        EXPECT_EQ(z.at(z.x, static_cast<int>(p[0]), static_cast<int>(p[1])),
                  d.at(d.x, static_cast<int>(q[0]), static_cast<int>(q[1])))
            << z.name << " " << r.name << " point " << k;
        EXPECT_EQ(z.at(z.y, static_cast<int>(p[0]), static_cast<int>(p[1])),
                  d.at(d.y, static_cast<int>(q[0]), static_cast<int>(q[1])));
        std::array<cgsize_t, 2> p1 = p;
        p1[static_cast<std::size_t>(axis)] += inward;
        const auto q1 = donor_index(r, p1);
        if (!(q1[0] >= 1 && q1[0] <= d.il && q1[1] >= 1 && q1[1] <= d.jl)) {
          ADD_FAILURE() << z.name << " " << r.name << ": donor of the first interior line outside the donor zone";
          return checked;
        }
        EXPECT_TRUE(on_boundary(d, q1)) << z.name << " " << r.name << ": the first interior line is not the donor's face";
        EXPECT_EQ(z.at(z.x, static_cast<int>(p1[0]), static_cast<int>(p1[1])),
                  d.at(d.x, static_cast<int>(q1[0]), static_cast<int>(q1[1])));
        EXPECT_EQ(z.at(z.y, static_cast<int>(p1[0]), static_cast<int>(p1[1])),
                  d.at(d.y, static_cast<int>(q1[0]), static_cast<int>(q1[1])));
        ++checked;
      }
    }
  return checked;
}

int n_matched(const GridSpec& spec) {
  int n = 0;
  for (const auto& s : spec.segments)
    for (Side side : all_sides) n += s.side(side).fixed() ? 0 : 1;
  return n;
}

int matched_points(const GridSpec& spec) {
  int n = 0;
  for (const auto& s : spec.segments)
    for (Side side : all_sides) n += s.side(side).fixed() ? 0 : s.n_side_points(side);
  return n;
}

// The fixed sides of a partition on one edge of the index rectangle.
std::vector<SideRef> sides_where(const test::Partition& P, const std::function<bool(int I, int J)>& on) {
  std::vector<SideRef> out;
  for (int s = 0; s < P.spec.n_segments(); ++s) {
    const auto& seg = P.spec.segments[static_cast<std::size_t>(s)];
    for (Side side : all_sides) {
      if (!seg.side(side).fixed()) continue;
      bool all = true;
      for (int k = 0; k < seg.n_side_points(side); ++k) {
        const auto p = side_local(s, seg.il, seg.jl, side, k, 0);
        const auto [I, J] = P.map[static_cast<std::size_t>(s)][static_cast<std::size_t>(p.j * seg.il + p.i)];
        all = all && on(I, J);
      }
      if (all) out.push_back({s, side});
    }
  }
  return out;
}

}  // namespace

TEST(Cgns, TwoSegmentsGiveTheOverlapAsCoincidentLinePairs) {
  const auto P = test::partition(13, 9, curved, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 0}});
  const Linking L = Linking::build(P.spec);
  const Coordinates xy = partition_coordinates(P, L);
  const fs::path file = fresh_dir("cgns_two") / "grid.cgns";
  pp::write_cgns(file, P.spec, L, xy);
  const auto zones = read_cgns(file);
  ASSERT_EQ(zones.size(), 2u);
  EXPECT_EQ(zones[0].name, "segment1");
  EXPECT_EQ(zones[0].il, 7);
  EXPECT_EQ(zones[0].jl, 9);
  EXPECT_EQ(zones[1].il, 8);
  // The points are the segments' points, i fastest.
  EXPECT_EQ(zones[1].at(zones[1].x, 3, 4), curved(5 + 2, 3).x);
  EXPECT_EQ(zones[1].at(zones[1].y, 3, 4), curved(5 + 2, 3).y);
  // Segment 1's East side (i = 7) is segment 2's line i = 2, and back.
  ASSERT_EQ(zones[0].interfaces.size(), 1u);
  const Record1to1& a = zones[0].interfaces[0];
  EXPECT_EQ(a.name, "seg1_East-seg2_West");
  EXPECT_EQ(a.donor, "segment2");
  EXPECT_EQ(a.range, (std::array<cgsize_t, 4>{7, 1, 7, 9}));
  EXPECT_EQ(a.donor_range, (std::array<cgsize_t, 4>{2, 1, 2, 9}));
  EXPECT_EQ(a.transform, (std::array<int, 2>{1, 2}));
  ASSERT_EQ(zones[1].interfaces.size(), 1u);
  const Record1to1& b = zones[1].interfaces[0];
  EXPECT_EQ(b.name, "seg2_West-seg1_East");
  EXPECT_EQ(b.range, (std::array<cgsize_t, 4>{1, 1, 1, 9}));
  EXPECT_EQ(b.donor_range, (std::array<cgsize_t, 4>{6, 1, 6, 9}));
  EXPECT_EQ(b.transform, (std::array<int, 2>{1, 2}));
  EXPECT_EQ(check_interfaces(zones), 18);
  // Without roles every fixed side is a generic user-defined patch over the whole side.
  ASSERT_EQ(zones[0].bcs.size(), 3u);
  EXPECT_EQ(zones[0].bcs[0].name, "seg1_North");
  EXPECT_EQ(zones[0].bcs[0].type, CGNS_ENUMV(BCTypeUserDefined));
  EXPECT_EQ(zones[0].bcs[0].range, (std::array<cgsize_t, 4>{1, 9, 7, 9}));
  EXPECT_EQ(zones[0].bcs[0].family, "seg1_North");
  EXPECT_EQ(zones[0].bcs[1].name, "seg1_West");
  EXPECT_EQ(zones[0].bcs[1].range, (std::array<cgsize_t, 4>{1, 1, 1, 9}));
  EXPECT_EQ(zones[0].bcs[2].name, "seg1_South");
  EXPECT_TRUE(zones[0].fields.empty());
}

// Four segments turned by 0..3 quarter turns around a regular junction: every orientation
// of a match, so every Transform sign and axis swap.
TEST(Cgns, RotatedSegmentsRolesFieldsAndFamiliesReadBack) {
  const auto P = test::partition(13, 9, curved,
                                 {{0, 6, 0, 4, 0}, {5, 12, 0, 4, 1}, {0, 6, 3, 8, 2}, {5, 12, 3, 8, 3}});
  const Linking L = Linking::build(P.spec);
  const Coordinates xy = partition_coordinates(P, L);
  pp::CgnsContent content;
  for (const SideRef& s : sides_where(P, [](int, int J) { return J == 8; })) content.roles.push_back({"free_surface", s});
  for (const SideRef& s : sides_where(P, [](int, int J) { return J == 0; })) content.roles.push_back({"bottom", s});
  for (const SideRef& s : sides_where(P, [](int I, int) { return I == 0; })) content.roles.push_back({"inflow", s});
  const auto east = sides_where(P, [](int I, int) { return I == 12; });
  ASSERT_EQ(east.size(), 2u);
  content.walls.push_back(east[0]);  // no role: typed by its flow condition
  pp::PointField phi{"Potential", {}};
  for (int s = 0; s < L.n_segments(); ++s) {
    std::vector<double> v;
    for (const auto& [I, J] : P.map[static_cast<std::size_t>(s)]) v.push_back(0.5 * I - 0.25 * J + 0.125 * I * J);
    phi.segments.push_back(v);
  }
  content.fields = {phi, pp::point_kind_field(L)};
  const fs::path file = fresh_dir("cgns_rotated") / "grid.cgns";
  pp::write_cgns(file, P.spec, L, xy, content);

  const auto zones = read_cgns(file);
  ASSERT_EQ(zones.size(), 4u);
  int records = 0;
  std::map<std::string, int> transforms;
  for (std::size_t s = 0; s < zones.size(); ++s) {
    const Zone& z = zones[s];
    EXPECT_EQ(z.name, "segment" + std::to_string(s + 1));
    EXPECT_EQ(z.il, P.spec.segments[s].il);
    EXPECT_EQ(z.jl, P.spec.segments[s].jl);
    for (std::size_t k = 0; k < z.x.size(); ++k) {
      const auto [I, J] = P.map[s][k];
      ASSERT_EQ(z.x[k], curved(I, J).x);
      ASSERT_EQ(z.y[k], curved(I, J).y);
      EXPECT_EQ(z.fields.at("Potential")[k], 0.5 * I - 0.25 * J + 0.125 * I * J);
    }
    const auto pts = L.segment_points(static_cast<int>(s));
    for (std::size_t k = 0; k < pts.size(); ++k)
      EXPECT_EQ(z.fields.at("PointKind")[k], static_cast<double>(static_cast<int>(L.kind(pts[k]))));
    records += static_cast<int>(z.interfaces.size());
    for (const auto& r : z.interfaces) ++transforms[std::to_string(r.transform[0]) + "," + std::to_string(r.transform[1])];
  }
  EXPECT_EQ(records, n_matched(P.spec));
  EXPECT_EQ(records, 8);
  EXPECT_GE(transforms.size(), 3u);  // rotated partners: more than the identity
  EXPECT_EQ(check_interfaces(zones), matched_points(P.spec));  // a regular junction: whole sides
  // Patches: one per fixed side, named and typed by role, grouped in families.
  std::map<std::string, int> by_name;
  int patches = 0;
  for (const Zone& z : zones)
    for (const Bc& b : z.bcs) {
      ++patches;
      ++by_name[b.name];
      const std::map<std::string, CGNS_ENUMT(BCType_t)> role_types{
          {"free_surface", CGNS_ENUMV(BCTypeUserDefined)}, {"bottom", CGNS_ENUMV(BCWall)}, {"inflow", CGNS_ENUMV(BCInflow)}};
      if (const auto it = role_types.find(b.name); it != role_types.end()) {
        EXPECT_EQ(b.type, it->second) << b.name;
      }
      EXPECT_EQ(b.family, b.name);  // one patch per role and zone here
      // A whole side: one index constant at a face, the other over all points.
      const bool i_face = b.range[0] == b.range[2];
      EXPECT_TRUE(i_face ? (b.range[0] == 1 || b.range[0] == z.il) : (b.range[1] == 1 || b.range[1] == z.jl));
      EXPECT_EQ(std::abs(i_face ? b.range[3] - b.range[1] : b.range[2] - b.range[0]) + 1, i_face ? z.jl : z.il);
    }
  EXPECT_EQ(patches, 4 * 4 - n_matched(P.spec));
  EXPECT_EQ(by_name["free_surface"], 2);
  EXPECT_EQ(by_name["bottom"], 2);
  EXPECT_EQ(by_name["inflow"], 2);
  const std::string wall_name = "seg" + std::to_string(east[0].segment + 1) + "_" + std::string(side_name(east[0].side));
  const std::string other_name = "seg" + std::to_string(east[1].segment + 1) + "_" + std::string(side_name(east[1].side));
  EXPECT_EQ(by_name[wall_name], 1);
  EXPECT_EQ(by_name[other_name], 1);
  for (const Zone& z : zones)
    for (const Bc& b : z.bcs) {
      if (b.name == wall_name) {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCWall));
      }
      if (b.name == other_name) {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCTypeUserDefined));
      }
    }
}

// Five segments at an irregular junction: each matched side ends at a ghost corner, so its
// record stops one point short of it.
TEST(Cgns, IrregularJunctionRangesStopShortOfTheGhostCorner) {
  const int N = 5, n = 9;
  const GridSpec spec = test::polygon_segments(N, n);
  const Linking L = Linking::build(spec);
  const Coordinates xy = initial_coordinates(spec, L);
  const fs::path file = fresh_dir("cgns_pentagon") / "grid.cgns";
  pp::write_cgns(file, spec, L, xy, {{}, {}, {pp::point_kind_field(L)}});
  const auto zones = read_cgns(file);
  ASSERT_EQ(zones.size(), 5u);
  int records = 0;
  for (const Zone& z : zones) {
    ASSERT_EQ(z.interfaces.size(), 2u);
    for (const Record1to1& r : z.interfaces) {
      ++records;
      EXPECT_EQ(std::abs(r.range[2] - r.range[0]) + std::abs(r.range[3] - r.range[1]) + 1, n - 1) << r.name;
      // The corner left out is the ghost (i, j) = (1, 1).
      EXPECT_FALSE(r.range[0] == 1 && r.range[1] == 1) << r.name;
      EXPECT_FALSE(r.range[2] == 1 && r.range[3] == 1) << r.name;
    }
    EXPECT_EQ(z.at(z.fields.at("PointKind"), 1, 1), -1.0);
  }
  EXPECT_EQ(records, 2 * N);
  EXPECT_EQ(check_interfaces(zones), 2 * N * (n - 1));
}

// The O-grid's cut: one zone matched to itself; a role on a matched side names its record.
TEST(Cgns, SelfMatchedOGridCutAndRoles) {
  std::vector<Point> body;
  for (int k = 0; k < 32; ++k) body.push_back({std::cos(2 * pi * k / 32), std::sin(2 * pi * k / 32)});
  const OGrid og = make_o_grid(body, {0, 0}, 4.0, 9, OGridAnnulus::BarycentricFill);
  const GeneratedGrid& g = og.grid;
  const fs::path file = fresh_dir("cgns_ogrid") / "grid.cgns";
  pp::CgnsContent content;
  content.roles = {{"body", {0, Side::South}}, {"wake", {0, Side::East}}, {"outflow", {0, Side::North}}};
  pp::write_cgns(file, g.spec, g.linking, g.xy, content);
  const auto zones = read_cgns(file);
  ASSERT_EQ(zones.size(), 1u);
  const Zone& z = zones[0];
  EXPECT_EQ(z.il, g.linking.il(0));
  ASSERT_EQ(z.interfaces.size(), 2u);
  EXPECT_EQ(z.interfaces[0].name, "wake");
  EXPECT_EQ(z.interfaces[0].donor, "segment1");
  EXPECT_EQ(z.interfaces[0].range, (std::array<cgsize_t, 4>{z.il, 1, z.il, z.jl}));
  EXPECT_EQ(z.interfaces[0].donor_range, (std::array<cgsize_t, 4>{2, 1, 2, z.jl}));
  EXPECT_EQ(z.interfaces[0].transform, (std::array<int, 2>{1, 2}));
  EXPECT_EQ(z.interfaces[1].name, "seg1_West-seg1_East");
  EXPECT_EQ(z.interfaces[1].donor_range, (std::array<cgsize_t, 4>{z.il - 1, 1, z.il - 1, z.jl}));
  EXPECT_EQ(check_interfaces(zones), 2 * z.jl);
  ASSERT_EQ(z.bcs.size(), 2u);
  EXPECT_EQ(z.bcs[0].name, "outflow");
  EXPECT_EQ(z.bcs[0].type, CGNS_ENUMV(BCOutflow));
  EXPECT_EQ(z.bcs[1].name, "body");
  EXPECT_EQ(z.bcs[1].type, CGNS_ENUMV(BCWall));
  EXPECT_EQ(z.bcs[1].family, "body");
  // The body patch holds the body's points.
  for (int i = 1; i <= z.il; ++i) EXPECT_NEAR(std::hypot(z.at(z.x, i, 1), z.at(z.y, i, 1)), 1.0, 1e-12);
}

TEST(Cgns, BadRolesAndFieldsAreListedAndNothingIsWritten) {
  const auto P = test::partition(13, 9, curved, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 0}});
  const Linking L = Linking::build(P.spec);
  const Coordinates xy = partition_coordinates(P, L);
  const fs::path dir = fresh_dir("cgns_bad");
  pp::CgnsContent bad;
  bad.roles = {{"body", {6, Side::South}},          // no segment 7
               {"free surface", {0, Side::North}},  // not a CGNS name
               {"inflow", {0, Side::West}},
               {"outflow", {0, Side::West}}};  // two roles on one side
  bad.walls = {{0, Side::East}};               // a matched side
  try {
    pp::write_cgns(dir / "grid.cgns", P.spec, L, xy, bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 4u) << e.what();
    EXPECT_NE(e.problems()[0].find("segment 7 does not exist"), std::string::npos) << e.what();
    EXPECT_NE(e.problems()[1].find("segment 1, side 2 (North): role 'free surface'"), std::string::npos) << e.what();
    EXPECT_NE(e.problems()[2].find("segment 1, side 3 (West): two roles, inflow and outflow"), std::string::npos);
    EXPECT_NE(e.problems()[3].find("segment 1, side 1 (East): listed as a wall, but it is a matched side"),
              std::string::npos);
  }
  EXPECT_TRUE(fs::is_empty(dir));

  // A good file, then a failed write over it: the good file stays, no temporary is left.
  pp::write_cgns(dir / "grid.cgns", P.spec, L, xy);
  const auto size = fs::file_size(dir / "grid.cgns");
  pp::PointField nan_field = pp::point_kind_field(L);
  nan_field.name = "CoefPressure";
  nan_field.segments[1][10] = std::nan("");
  pp::PointField short_field = pp::point_kind_field(L);
  short_field.segments[0].pop_back();
  try {
    pp::write_cgns(dir / "grid.cgns", P.spec, L, xy, {{}, {}, {nan_field, short_field}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(e.problems()[0].find("field CoefPressure, segment 2, point (3, 2): value nan is not finite"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.problems()[1].find("field PointKind, segment 1: 62 values for 63 points"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::file_size(dir / "grid.cgns"), size);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  EXPECT_EQ(read_cgns(dir / "grid.cgns").size(), 2u);
  // A missing directory: an error, nothing written.
  EXPECT_THROW(pp::write_cgns(dir / "missing" / "grid.cgns", P.spec, L, xy), Error);
}

// `segwave grid` writes grid.cgns beside grid.xyz, with the same points.
TEST(Cgns, GridCommandWritesTheSamePointsAsPlot3d) {
  const auto P = test::partition(13, 9, curved, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 1}});
  const fs::path dir = fresh_dir("cgns_command");
  std::ofstream(dir / "two.inp") << format_deck(P.spec);
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"grid", (dir / "two.inp").string(), "--out", (dir / "run").string()}, out, err), 0)
      << err.str();
  EXPECT_NE(out.str().find("grid.cgns"), std::string::npos);
  const auto blocks = read_plot3d(dir / "run" / "grid.xyz");
  const auto zones = read_cgns(dir / "run" / "grid.cgns");
  ASSERT_EQ(zones.size(), blocks.size());
  for (std::size_t s = 0; s < zones.size(); ++s) {
    EXPECT_EQ(zones[s].il, blocks[s].ni);
    EXPECT_EQ(zones[s].jl, blocks[s].nj);
    EXPECT_EQ(zones[s].x, blocks[s].x);
    EXPECT_EQ(zones[s].y, blocks[s].y);
    EXPECT_EQ(zones[s].fields.count("PointKind"), 1u);
  }
  EXPECT_EQ(check_interfaces(zones), 2 * 9);
}

// A free-surface run (the translating hydrofoil on the coarse Duncan grid, a few steps)
// writes the grid of its last output step as grid.cgns: the sides named by their roles in the case (free
// surface, body, wake cut), the potential equal to the last VTK time level's phi, the time
// series' time values increasing to the end time.
TEST(Cgns, FreeSurfaceRunNamesItsSidesAndMatchesTheLastVtkLevel) {
  const fs::path dir = fresh_dir("cgns_free_surface");
  const fs::path cases = fs::path(SEGWAVE_SOURCE_DIR) / "cases";
  const std::string deck = (cases / "duncan1983" / "resolution" / "coarse.inp").string();
  // The case on the coarse make_deck.py deck instead of its [body_grid] (the deck's sides).
  std::ifstream in(cases / "translating_hydrofoil" / "translating_hydrofoil.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::size_t from = toml.find("[grid]"), to = toml.find("[body]");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to);
  // Its sides named in [grid.roles] (the deck's layout is the body grid's, grid/body_grid.hpp),
  // the surface and the body by role name, the wake by default.
  toml.replace(from, to - from,
               "[grid]\ninput = \"" + deck +
                   "\"\nsurface = \"free_surface\"\nbody = [\"body\"]\ntolerance = 1e-5\n\n[grid.roles]\n"
                   "free_surface = [[13, \"north\"], [12, \"north\"], [11, \"north\"]]\n"
                   "body = [[4, \"south\"], [5, \"south\"], [1, \"south\"], [2, \"south\"], [3, \"south\"]]\n"
                   "wake = [[3, \"east\"], [10, \"south\"]]\ninflow = [[6, \"west\"], [14, \"west\"], [13, \"west\"]]\n"
                   "outflow = [[8, \"east\"], [9, \"east\"], [10, \"east\"], [11, \"east\"]]\n"
                   "bottom = [[6, \"south\"], [7, \"south\"], [8, \"south\"]]\n\n");
  std::ofstream(dir / "translating_deck.toml") << toml;
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", (dir / "translating_deck.toml").string(), "--out", (dir / "run").string(),
                              "--set", "free_surface.end_time=0.05", "--set", "free_surface.output_every=2"},
                             out, err),
            0)
      << err.str();
  const auto zones = read_cgns(dir / "run" / "grid.cgns");
  std::map<std::string, int> bc_names, family_types;
  std::map<std::string, int> interface_names;
  for (const Zone& z : zones) {
    for (const Bc& b : z.bcs) {
      ++bc_names[b.name];
      EXPECT_EQ(b.family, b.name.substr(0, b.family.size())) << b.name;
      if (b.family == "body") {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCWall));
      }
      if (b.family == "free_surface") {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCTypeUserDefined));
      }
      if (b.family == "inflow") {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCInflow));
      }
      if (b.family == "outflow") {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCOutflow));
      }
      if (b.family == "bottom") {
        EXPECT_EQ(b.type, CGNS_ENUMV(BCWall));
      }
      EXPECT_EQ(b.name.rfind("seg", 0), std::string::npos) << b.name << ": every fixed side has a role";
    }
    for (const Record1to1& r : z.interfaces) ++interface_names[r.name];
    ASSERT_EQ(z.fields.count("Potential"), 1u) << z.name;
    ASSERT_EQ(z.fields.count("PointKind"), 1u) << z.name;
    for (double v : z.fields.at("Potential")) ASSERT_TRUE(std::isfinite(v)) << z.name;
  }
  EXPECT_EQ(bc_names["free_surface"], 3);  // one side in each of three segments
  EXPECT_EQ(bc_names["body"], 5);
  EXPECT_EQ(bc_names["inflow"], 3);
  EXPECT_EQ(bc_names["outflow"], 4);
  EXPECT_EQ(bc_names["bottom"], 3);
  EXPECT_EQ(interface_names["wake"], 2);   // the cut's two pieces, each named on its own side
  EXPECT_GT(check_interfaces(zones), 0);

  // The time series: increasing times; its last level is the grid and potential of grid.cgns.
  vtkSmartPointer<vtkXMLDataElement> pvd;
  pvd.TakeReference(vtkXMLUtilities::ReadElementFromFile((dir / "run" / "grid.pvd").string().c_str()));
  ASSERT_NE(pvd, nullptr);
  vtkXMLDataElement* collection = pvd->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  const int levels = collection->GetNumberOfNestedElements();
  ASSERT_GE(levels, 2);
  double previous = -1.0, time = 0.0;
  for (int k = 0; k < levels; ++k) {
    ASSERT_TRUE(collection->GetNestedElement(k)->GetScalarAttribute("timestep", time));
    EXPECT_GT(time, previous);
    previous = time;
  }
  EXPECT_EQ(collection->GetNestedElement(0)->GetScalarAttribute("timestep", time), 1);
  EXPECT_EQ(time, 0.0);
  EXPECT_GE(previous, 0.05 - 1e-12);
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName((dir / "run" / collection->GetNestedElement(levels - 1)->GetAttribute("file")).string().c_str());
  reader->Update();
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(mb, nullptr);
  ASSERT_EQ(mb->GetNumberOfBlocks(), static_cast<unsigned>(zones.size()));
  int inflow_points = 0;
  for (unsigned s = 0; s < mb->GetNumberOfBlocks(); ++s) {
    auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(s));
    ASSERT_NE(g, nullptr);
    const Zone& z = zone_named(zones, "segment" + std::to_string(s + 1));  // the library lists zones by name
    ASSERT_EQ(g->GetNumberOfPoints(), static_cast<vtkIdType>(z.x.size()));
    vtkDataArray* phi = g->GetPointData()->GetArray("phi");
    vtkDataArray* kind = g->GetPointData()->GetArray("point_kind");
    ASSERT_TRUE(phi && kind);
    // The velocity in the body's frame and cp = 1 - |v|^2 / U^2 (U = 0.8 m/s from the
    // impulsive start); at the inflow (x = -2 m, ten chords upstream) the stream itself.
    vtkDataArray* velocity = g->GetPointData()->GetArray("velocity");
    vtkDataArray* cp = g->GetPointData()->GetArray("cp");
    ASSERT_TRUE(velocity && cp);
    ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
    const double U = 0.8;
    for (vtkIdType q = 0; q < g->GetNumberOfPoints(); ++q) {
      const auto m = static_cast<std::size_t>(q);
      double p[3];
      g->GetPoint(q, p);
      const double* v = velocity->GetTuple3(q);
      ASSERT_TRUE(std::isfinite(v[0]) && std::isfinite(v[1])) << z.name << " " << q;
      EXPECT_EQ(v[2], 0.0);
      EXPECT_NEAR(cp->GetTuple1(q), 1.0 - (v[0] * v[0] + v[1] * v[1]) / (U * U), 1e-12) << z.name << " " << q;
      if (p[0] == -2.0) {
        ++inflow_points;
        EXPECT_NEAR(v[0], U, 0.01 * U) << z.name << " y = " << p[1];
        EXPECT_NEAR(v[1], 0.0, 0.01 * U) << z.name << " y = " << p[1];
      }
      EXPECT_EQ(p[0], z.x[m]);
      EXPECT_EQ(p[1], z.y[m]);
      EXPECT_EQ(kind->GetTuple1(q), z.fields.at("PointKind")[m]);
      if (kind->GetTuple1(q) >= 0) {
        EXPECT_EQ(phi->GetTuple1(q), z.fields.at("Potential")[m]) << z.name << " " << q;
      }
    }
  }
  EXPECT_GT(inflow_points, 0);
}
