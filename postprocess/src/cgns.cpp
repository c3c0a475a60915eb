#include "segwave/postprocess/cgns.hpp"

#include <cgnslib.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"

namespace segwave::postprocess {
namespace {

namespace fs = std::filesystem;
using grid::Side;
using grid::SideRef;

constexpr std::size_t max_name = 32;  // CGNS node names

struct KnownRole {
  const char* name;
  BcType type;
};
constexpr std::array<KnownRole, 6> known_roles{{{"free_surface", BcType::UserDefined},
                                                {"body", BcType::Wall},
                                                {"wake", BcType::UserDefined},
                                                {"inflow", BcType::Inflow},
                                                {"outflow", BcType::Outflow},
                                                {"bottom", BcType::Wall}}};

const KnownRole* known_role(const std::string& name) {
  for (const KnownRole& r : known_roles)
    if (name == r.name) return &r;
  return nullptr;
}

// Letters, digits, '_', '-', '.', at most 32: a CGNS node name as every tool accepts it.
bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > max_name) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

// `base`, or base_2, base_3, ... when taken in the zone (cut to fit 32 characters).
std::string unique_name(const std::string& base, std::set<std::string>& used) {
  std::string name = base.substr(0, max_name);
  for (int n = 2; used.count(name) != 0; ++n) {
    std::string suffix(1, '_');
    suffix += std::to_string(n);
    name = base.substr(0, max_name - suffix.size()) + suffix;
  }
  used.insert(name);
  return name;
}

std::string side_short(SideRef s) { return "seg" + std::to_string(s.segment + 1) + "_" + std::string(grid::side_name(s.side)); }

// +1 when the depth index grows with the CGNS index across the side (West, South).
int inward_sign(Side side) { return (side == Side::West || side == Side::South) ? 1 : -1; }
// CGNS index axis along the side (0 = i, 1 = j); the other one is across it.
int along_axis(Side side) { return (side == Side::East || side == Side::West) ? 1 : 0; }

std::array<int, 2> cgns_index(const grid::LocalPoint& p) { return {p.i + 1, p.j + 1}; }

IndexRange side_range(int segment, int il, int jl, Side side, int k0, int k1, int depth) {
  return {cgns_index(grid::side_local(segment, il, jl, side, k0, depth)),
          cgns_index(grid::side_local(segment, il, jl, side, k1, depth))};
}

Interface make_interface(const grid::GridSpec& spec, const grid::Linking& L, SideRef a) {
  const grid::SideSpec& sd = spec.segments[static_cast<std::size_t>(a.segment)].side(a.side);
  const SideRef b{sd.mseg - 1, grid::side_from_number(std::abs(sd.msid))};
  const bool reversed = sd.msid < 0;
  const int n = spec.segments[static_cast<std::size_t>(a.segment)].n_side_points(a.side);
  // The coincident line pairs: a's side with b's line at depth 1 and a's line at depth 1
  // with b's side (ghost ends excluded).
  auto partner_k = [&](int k) { return reversed ? n - 1 - k : k; };
  auto same = [&](int k, int depth_a) {
    const auto pa = grid::side_local(a.segment, L.il(a.segment), L.jl(a.segment), a.side, k, depth_a);
    const auto pb = grid::side_local(b.segment, L.il(b.segment), L.jl(b.segment), b.side, partner_k(k), 1 - depth_a);
    const int ga = L.global(a.segment, pa.i, pa.j);
    return ga >= 0 && ga == L.global(b.segment, pb.i, pb.j);
  };
  std::vector<bool> coincident(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) coincident[k] = same(k, 0) && same(k, 1);
  const auto first = std::find(coincident.begin(), coincident.end(), true);
  const auto last = std::find(coincident.rbegin(), coincident.rend(), true);
  SEGWAVE_REQUIRE(first != coincident.end(), "CGNS interface of " << grid::side_label(a) << ": no point of it is "
                                                                  << "the first interior line of its partner "
                                                                  << grid::side_label(b));
  const int k0 = static_cast<int>(first - coincident.begin());
  const int k1 = n - 1 - static_cast<int>(last - coincident.rbegin());
  SEGWAVE_REQUIRE(std::all_of(coincident.begin() + k0, coincident.begin() + k1 + 1, [](bool c) { return c; }),
                  "CGNS interface of " << grid::side_label(a) << ": its points coincide with "
                                       << grid::side_label(b) << "'s first interior line only in pieces");
  Interface f;
  f.side = a;
  f.donor = b.segment;
  f.range = side_range(a.segment, L.il(a.segment), L.jl(a.segment), a.side, k0, k1, 0);
  f.donor_range = side_range(b.segment, L.il(b.segment), L.jl(b.segment), b.side, partner_k(k0), partner_k(k1), 1);
  const int at = along_axis(a.side), an = 1 - at, bt = along_axis(b.side), bn = 1 - bt;
  f.transform[static_cast<std::size_t>(at)] = (reversed ? -1 : 1) * (bt + 1);
  // a's inward step is b's outward step (a's depth-1 line is b's side).
  f.transform[static_cast<std::size_t>(an)] = -inward_sign(a.side) * inward_sign(b.side) * (bn + 1);
  return f;
}

void check_field(const PointField& f, const grid::Linking& L, std::vector<std::string>& problems) {
  if (!valid_name(f.name)) {
    problems.push_back("field '" + f.name + "': a CGNS name is 1 to 32 letters, digits, '_', '-' or '.'");
    return;
  }
  if (static_cast<int>(f.segments.size()) != L.n_segments()) {
    problems.push_back("field " + f.name + ": values for " + std::to_string(f.segments.size()) +
                       " segments, the grid has " + std::to_string(L.n_segments()));
    return;
  }
  for (int s = 0; s < L.n_segments(); ++s) {
    const auto& v = f.segments[static_cast<std::size_t>(s)];
    const std::size_t expected = static_cast<std::size_t>(L.il(s)) * static_cast<std::size_t>(L.jl(s));
    if (v.size() != expected) {
      problems.push_back("field " + f.name + ", segment " + std::to_string(s + 1) + ": " + std::to_string(v.size()) +
                         " values for " + std::to_string(expected) + " points");
      continue;
    }
    for (std::size_t p = 0; p < v.size(); ++p)
      if (!std::isfinite(v[p])) {
        std::ostringstream m;
        m << "field " << f.name << ", segment " << s + 1 << ", point (" << p % static_cast<std::size_t>(L.il(s)) + 1
          << ", " << p / static_cast<std::size_t>(L.il(s)) + 1 << "): value " << v[p] << " is not finite";
        problems.push_back(m.str());
        break;
      }
  }
}

CGNS_ENUMT(BCType_t) cgns_bc_type(BcType t) {
  switch (t) {
    case BcType::Wall: return CGNS_ENUMV(BCWall);
    case BcType::Inflow: return CGNS_ENUMV(BCInflow);
    case BcType::Outflow: return CGNS_ENUMV(BCOutflow);
    case BcType::UserDefined: break;
  }
  return CGNS_ENUMV(BCTypeUserDefined);
}

// An open CGNS file, closed on destruction (an exception on the way out).
class CgnsWriter {
 public:
  CgnsWriter(const fs::path& temporary, const fs::path& target) : target_(target) {
    check(cg_set_file_type(CG_FILE_HDF5), "cg_set_file_type");
    check(cg_open(temporary.c_str(), CG_MODE_WRITE, &fn_), "cg_open");
  }
  ~CgnsWriter() {
    if (fn_ >= 0) cg_close(fn_);
  }
  CgnsWriter(const CgnsWriter&) = delete;
  CgnsWriter& operator=(const CgnsWriter&) = delete;

  int fn() const { return fn_; }
  void check(int status, const char* call) const {
    if (status != CG_OK) throw Error("cannot write " + target_.string() + ": " + call + ": " + cg_get_error());
  }
  void close() {
    const int fn = fn_;
    fn_ = -1;
    check(cg_close(fn), "cg_close");
  }

 private:
  fs::path target_;
  int fn_ = -1;
};

// Dimensional exponents (mass, length, time, temperature, angle) of the fields whose SIDS
// names say what they are; nondimensional ones get that data class; others inherit the
// base's.
struct FieldDimension {
  const char* name;
  std::array<double, 5> exponents;
  bool nondimensional;
};
constexpr std::array<FieldDimension, 6> field_dimensions{{{"Potential", {0, 2, -1, 0, 0}, false},
                                                          {"VelocityX", {0, 1, -1, 0, 0}, false},
                                                          {"VelocityY", {0, 1, -1, 0, 0}, false},
                                                          {"VelocityMagnitude", {0, 1, -1, 0, 0}, false},
                                                          {"CoefPressure", {}, true},
                                                          {"PointKind", {}, true}}};
constexpr std::array<double, 5> length_exponents{0, 1, 0, 0, 0};

std::array<cgsize_t, 4> range_array(const IndexRange& r) { return {r.begin[0], r.begin[1], r.end[0], r.end[1]}; }

}  // namespace

const char* bc_type_name(BcType type) { return BCTypeName[cgns_bc_type(type)]; }

std::vector<ZoneLayout> cgns_layout(const grid::GridSpec& spec, const grid::Linking& linking,
                                    const std::vector<SideRole>& roles, const std::vector<SideRef>& walls) {
  const int n = linking.n_segments();
  SEGWAVE_REQUIRE(spec.n_segments() == n, "cgns_layout: the spec has " << spec.n_segments()
                                                                        << " segments, the linking " << n);
  std::vector<std::string> problems;
  auto in_range = [n](SideRef s) { return s.segment >= 0 && s.segment < n; };
  std::vector<std::array<const SideRole*, 4>> role_of(static_cast<std::size_t>(n), {nullptr, nullptr, nullptr, nullptr});
  std::vector<std::array<bool, 4>> wall(static_cast<std::size_t>(n), {false, false, false, false});
  for (const SideRole& r : roles) {
    if (!in_range(r.side)) {
      problems.push_back("role " + r.role + ": segment " + std::to_string(r.side.segment + 1) + " does not exist (" +
                         std::to_string(n) + " segments)");
      continue;
    }
    if (!valid_name(r.role)) {
      problems.push_back(grid::side_label(r.side) + ": role '" + r.role +
                         "': a CGNS name is 1 to 32 letters, digits, '_', '-' or '.'");
      continue;
    }
    const SideRole*& slot = role_of[static_cast<std::size_t>(r.side.segment)][grid::side_index(r.side.side)];
    if (slot != nullptr && slot->role != r.role)
      problems.push_back(grid::side_label(r.side) + ": two roles, " + slot->role + " and " + r.role);
    slot = &r;
  }
  for (const SideRef& w : walls) {
    if (!in_range(w)) {
      problems.push_back("wall: segment " + std::to_string(w.segment + 1) + " does not exist (" + std::to_string(n) +
                         " segments)");
      continue;
    }
    if (!linking.is_fixed(w)) problems.push_back(grid::side_label(w) + ": listed as a wall, but it is a matched side");
    wall[static_cast<std::size_t>(w.segment)][grid::side_index(w.side)] = true;
  }
  // Type of each fixed side; a role names one family, so it must have one type.
  std::vector<std::pair<std::string, BcType>> family_types;
  std::vector<ZoneLayout> zones(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    ZoneLayout& z = zones[static_cast<std::size_t>(s)];
    z.name = "segment" + std::to_string(s + 1);
    z.il = linking.il(s);
    z.jl = linking.jl(s);
    std::set<std::string> used;
    for (Side side : grid::all_sides) {
      const SideRef ref{s, side};
      const SideRole* role = role_of[static_cast<std::size_t>(s)][grid::side_index(side)];
      if (!linking.is_fixed(ref)) {
        Interface f = make_interface(spec, linking, ref);
        const SideRef donor_side{f.donor, grid::side_from_number(std::abs(spec.segments[s].side(side).msid))};
        f.name = unique_name(role ? role->role : side_short(ref) + "-" + side_short(donor_side), used);
        z.interfaces.push_back(std::move(f));
        continue;
      }
      BoundaryPatch p;
      p.side = ref;
      const KnownRole* known = role ? known_role(role->role) : nullptr;
      const bool is_wall = wall[static_cast<std::size_t>(s)][grid::side_index(side)];
      p.type = known ? known->type : (is_wall ? BcType::Wall : BcType::UserDefined);
      p.family = role ? role->role : side_short(ref);
      const auto it = std::find_if(family_types.begin(), family_types.end(),
                                   [&](const auto& ft) { return ft.first == p.family; });
      if (it == family_types.end())
        family_types.emplace_back(p.family, p.type);
      else if (it->second != p.type)
        problems.push_back(grid::side_label(ref) + ": family " + p.family + " is " + bc_type_name(p.type) +
                           " here and " + bc_type_name(it->second) + " on another side (walls must agree)");
      p.name = unique_name(p.family, used);
      const int np = spec.segments[static_cast<std::size_t>(s)].n_side_points(side);
      p.range = side_range(s, z.il, z.jl, side, 0, np - 1, 0);
      z.patches.push_back(std::move(p));
    }
  }
  if (!problems.empty()) throw InputError(spec.source.empty() ? "CGNS output" : spec.source, std::move(problems));
  return zones;
}

PointField point_kind_field(const grid::Linking& linking) {
  PointField f{"PointKind", {}};
  for (int s = 0; s < linking.n_segments(); ++s) {
    const auto pts = linking.segment_points(s);
    std::vector<double> v(pts.size());
    for (std::size_t k = 0; k < v.size(); ++k)
      v[k] = pts[k] < 0 ? -1.0 : static_cast<double>(static_cast<int>(linking.kind(pts[k])));
    f.segments.push_back(std::move(v));
  }
  return f;
}

void write_cgns(const fs::path& file, const grid::GridSpec& spec, const grid::Linking& linking,
                const grid::Coordinates& xy, const CgnsContent& content) {
  const std::vector<ZoneLayout> zones = cgns_layout(spec, linking, content.roles, content.walls);
  {
    std::vector<std::string> problems;
    std::set<std::string> names;
    for (const PointField& f : content.fields) {
      check_field(f, linking, problems);
      if (!names.insert(f.name).second) problems.push_back("field " + f.name + " is given twice");
    }
    if (!problems.empty()) throw InputError(file.string(), std::move(problems));
  }

  AtomicFile out(file);
  CgnsWriter w(out.temporary(), file);
  const int fn = w.fn();
  int B = 0;
  w.check(cg_base_write(fn, "segwave", 2, 2, &B), "cg_base_write");
  w.check(cg_goto(fn, B, "end"), "cg_goto");
  w.check(cg_descriptor_write("Information",
                              "segwave segmented grid: one structured zone per segment. A matched side overlaps its "
                              "partner by two lines; its 1-to-1 record relates the side to the partner's first "
                              "interior line, which holds the same points."),
          "cg_descriptor_write");
  // Lengths are in the unit of the input, which the file does not know.
  w.check(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), "cg_dataclass_write");
  // One family per role (or per side without one), carrying the BC type of its patches.
  std::vector<std::string> families;
  for (const ZoneLayout& z : zones)
    for (const BoundaryPatch& p : z.patches)
      if (std::find(families.begin(), families.end(), p.family) == families.end()) {
        int F = 0, FB = 0;
        w.check(cg_family_write(fn, B, p.family.c_str(), &F), "cg_family_write");
        w.check(cg_fambc_write(fn, B, F, "FamBC", cgns_bc_type(p.type), &FB), "cg_fambc_write");
        families.push_back(p.family);
      }

  std::vector<double> x, y;
  for (std::size_t s = 0; s < zones.size(); ++s) {
    const ZoneLayout& zl = zones[s];
    const cgsize_t size[6] = {zl.il, zl.jl, zl.il - 1, zl.jl - 1, 0, 0};
    int Z = 0, C = 0;
    w.check(cg_zone_write(fn, B, zl.name.c_str(), size, CGNS_ENUMV(Structured), &Z), "cg_zone_write");
    grid::segment_coordinates(linking, xy, static_cast<int>(s), x, y);
    for (const auto& [coordinate, values] : {std::pair{"CoordinateX", &x}, std::pair{"CoordinateY", &y}}) {
      w.check(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), coordinate, values->data(), &C), "cg_coord_write");
      w.check(cg_goto(fn, B, "Zone_t", Z, "GridCoordinates_t", 1, "DataArray_t", C, "end"), "cg_goto");
      w.check(cg_exponents_write(CGNS_ENUMV(RealDouble), length_exponents.data()), "cg_exponents_write");
    }
    for (const Interface& f : zl.interfaces) {
      const auto r = range_array(f.range), d = range_array(f.donor_range);
      int I = 0;
      w.check(cg_1to1_write(fn, B, Z, f.name.c_str(), zones[static_cast<std::size_t>(f.donor)].name.c_str(), r.data(),
                            d.data(), f.transform.data(), &I),
              "cg_1to1_write");
    }
    for (const BoundaryPatch& p : zl.patches) {
      const auto r = range_array(p.range);
      int BC = 0;
      w.check(cg_boco_write(fn, B, Z, p.name.c_str(), CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointRange), 2,
                            r.data(), &BC),
              "cg_boco_write");
      w.check(cg_goto(fn, B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"), "cg_goto");
      w.check(cg_famname_write(p.family.c_str()), "cg_famname_write");
    }
    if (!content.fields.empty()) {
      int S = 0;
      w.check(cg_sol_write(fn, B, Z, "FlowSolution", CGNS_ENUMV(Vertex), &S), "cg_sol_write");
      for (const PointField& f : content.fields) {
        int F = 0;
        w.check(cg_field_write(fn, B, Z, S, CGNS_ENUMV(RealDouble), f.name.c_str(), f.segments[s].data(), &F),
                "cg_field_write");
        const auto dim = std::find_if(field_dimensions.begin(), field_dimensions.end(),
                                      [&f](const FieldDimension& d) { return f.name == d.name; });
        if (dim == field_dimensions.end()) continue;
        w.check(cg_goto(fn, B, "Zone_t", Z, "FlowSolution_t", S, "DataArray_t", F, "end"), "cg_goto");
        if (dim->nondimensional)
          w.check(cg_dataclass_write(CGNS_ENUMV(NondimensionalParameter)), "cg_dataclass_write");
        else
          w.check(cg_exponents_write(CGNS_ENUMV(RealDouble), dim->exponents.data()), "cg_exponents_write");
      }
    }
  }
  w.close();
  out.commit();
}

}  // namespace segwave::postprocess
