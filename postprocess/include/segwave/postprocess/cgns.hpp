#pragma once
/// CGNS output of a segmented grid and its point fields (docs/interop.md).
///
/// One base "segwave" (cell and physical dimension 2, DataClass
/// NormalizedByUnknownDimensional: lengths in the input's unit) with one structured zone per
/// segment, named "segment<N>" (N = 1, 2, ...), IL x JL vertices, i fastest; CoordinateX,
/// CoordinateY (dimensional exponents: a length).
///
/// Matched (M) sides. The segment linking overlaps partners by two lines: the matched side
/// of segment A is the first interior line (depth 1) of its partner B, and A's first
/// interior line is B's matched side. CGNS 1-to-1 interfaces relate coincident points, so
/// each M side is written as one GridConnectivity1to1 record in its own zone: PointRange
/// is the side itself (a face of the zone), PointRangeDonor the partner's depth-1 line,
/// whose points are the same physical points. The Transform maps the along-side index to
/// the partner's along-side index (sign by the match's orientation) and the inward normal
/// index of A to the outward normal index of B (A's depth-1 line is B's side), so the
/// transform of SIDS, donor = T (index - begin) + donor_begin, holds for both coincident
/// line pairs of the overlap. Each match gives two records, one from each side. Where a side
/// ends at an irregular junction its end point is a ghost (no physical point, linking.hpp):
/// the range stops one point short there. A self-matched side (the O-grid's cut) has its
/// own zone as donor.
///
/// Fixed (F) sides are BC_t patches (PointRange, vertices) named by their role, each in the
/// Family_t of its role, whose FamilyBC carries the BC type:
///   free_surface -> BCTypeUserDefined, body -> BCWall, wake -> BCTypeUserDefined,
///   inflow -> BCInflow, outflow -> BCOutflow, bottom -> BCWall;
/// a side without a role is named "seg<N>_<Side>" ("seg3_North"), in a family of that name,
/// typed BCWall when it is listed in CgnsContent::walls (its flow condition is a wall),
/// BCTypeUserDefined otherwise; a role of another name keeps its name and is typed the same
/// way (all its sides walls, or none). The patches' own BCType is FamilySpecified (the
/// type is the family's): the form ParaView's CGNS reader loads as boundary patches, and
/// tools group the patches by family. A role on an M side names that side's 1-to-1 record
/// (e.g. "wake": the wake cut, across which the potential jumps). A name repeated in one
/// zone gets a numbered suffix (_2, _3, ...).
///
/// Point fields are one FlowSolution_t "FlowSolution" at Vertex per zone, RealDouble,
/// values per local point of the segment (the two sides of a wake cut keep their own
/// potential). SIDS names where they exist: Potential, VelocityX, VelocityY, CoefPressure;
/// PointKind (point_kind_field) is the project's own. These carry their dimensional
/// exponents (Potential L^2/T, velocities L/T) or the data class NondimensionalParameter
/// (CoefPressure, PointKind); fields of other names inherit the base's data class.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::postprocess {

/// The role of one side (0-based segment): "free_surface", "body", "wake", "inflow",
/// "outflow", "bottom", or a name of the caller's.
struct SideRole {
  std::string role;
  grid::SideRef side;
};

/// A point field: per segment IL*JL finite values, i fastest (local points).
struct PointField {
  std::string name;
  std::vector<std::vector<double>> segments;
};

/// What is written beside the grid.
struct CgnsContent {
  std::vector<SideRole> roles;       ///< at most one role per side
  std::vector<grid::SideRef> walls;  ///< fixed sides whose flow condition is a wall (the type of
                                     ///< sides without a known role)
  std::vector<PointField> fields;    ///< empty: the grid only
};

/// The CGNS BC types this writer uses.
enum class BcType { UserDefined, Wall, Inflow, Outflow };
/// "BCTypeUserDefined", "BCWall", "BCInflow", "BCOutflow" (the CGNS names).
const char* bc_type_name(BcType type);

/// A 1-based CGNS index range of a zone: begin and end (i, j), both included.
struct IndexRange {
  std::array<int, 2> begin{};
  std::array<int, 2> end{};
};

/// One GridConnectivity1to1 record.
struct Interface {
  std::string name;
  grid::SideRef side;           ///< the M side (its zone is side.segment)
  int donor = 0;                ///< donor zone (0-based segment)
  IndexRange range;             ///< on the side
  IndexRange donor_range;       ///< on the donor's depth-1 line, begin and end as range's
  std::array<int, 2> transform{};  ///< SIDS Transform: +-1 (i), +-2 (j) per index of this zone
};

/// One BC_t patch.
struct BoundaryPatch {
  std::string name;
  std::string family;  ///< the role, or "seg<N>_<Side>" for a side without one
  grid::SideRef side;
  BcType type = BcType::UserDefined;  ///< its family's FamilyBC type
  IndexRange range;
};

struct ZoneLayout {
  std::string name;  ///< "segment<N>"
  int il = 0;
  int jl = 0;
  std::vector<Interface> interfaces;  ///< in side order East, North, West, South
  std::vector<BoundaryPatch> patches;
};

/// The zones, interfaces and patches of a linked grid. Throws InputError listing every
/// problem of the roles and walls (segment out of range, a name CGNS cannot hold, two roles
/// on one side, a wall that is a matched side, a role typed two ways), each naming the
/// segment and side.
std::vector<ZoneLayout> cgns_layout(const grid::GridSpec& spec, const grid::Linking& linking,
                                    const std::vector<SideRole>& roles, const std::vector<grid::SideRef>& walls);

/// The point kinds as a field "PointKind": 0 fixed, 1 interior, 2 irregular, -1 ghost.
PointField point_kind_field(const grid::Linking& linking);

/// Writes the grid (coordinates of xy, ghost corners completed as in Plot3D output), its
/// interfaces, patches and fields to `file` (HDF5 CGNS). The file is written under a
/// temporary name in its directory and renamed when complete (segwave/core/atomic_file.hpp):
/// an existing file is replaced whole or left as it was. Throws InputError for bad roles or
/// fields (wrong size, non-finite value, naming field, segment and point), segwave::Error
/// with the CGNS library's message when a call fails.
void write_cgns(const std::filesystem::path& file, const grid::GridSpec& spec, const grid::Linking& linking,
                const grid::Coordinates& xy, const CgnsContent& content = {});

}  // namespace segwave::postprocess
