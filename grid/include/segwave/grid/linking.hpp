#pragma once
/// The segment linking: one component shared by grid generation and the flow solver.
///
/// Every segment s is an IL x JL array of *local* points (i = 0..IL-1, j = 0..JL-1,
/// 0-based here; INMESH's i = 1..IL). An M connection overlaps by two grid lines:
/// the matched side of one segment is the first interior line of its partner and
/// vice versa. Linking turns that into
///  - a global numbering of physical points: local points that coincide through
///    matches share one global index;
///  - for every free point, where its finite-difference stencil lives: a *host*
///    segment in which it is interior, with the global indices of its 3 x 3 stencil;
///  - the unique physical cells (each overlap-strip cell appears in two segments but
///    is listed once) and the polygonal cells at irregular junctions.
///
/// Junction rule (documented in docs/grid.md): where N segment corners whose two
/// sides are both matched meet in a cycle, N = 4 is a regular junction and all
/// overlap identifications apply. For N != 4 (3, 5, ...), the identifications at
/// the side ends touching the junction are not applied: each segment's corner point
/// there becomes a *ghost* (no physical point), and the N inner corner points
/// (local (1,1) seen from each corner) form an N-sided polygonal cell -- INMESH's
/// "irregular five-sided cells" for N = 5. Those N points are interior to no
/// segment (their stencils would need the ghost); they are *irregular* points,
/// free, and placed by the generator at the mean of their edge neighbours
/// (Laplacian smoothing), which keeps them free and the grid smooth.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// How a global point is determined.
enum class PointKind : unsigned char {
  Fixed,     ///< on an F side: given, never moved by generation
  Interior,  ///< free, with a host segment where it is interior
  Irregular  ///< free, at an irregular junction: interior to no segment
};

/// A local point: 0-based segment index and 0-based (i, j).
struct LocalPoint {
  int segment = 0;
  int i = 0;
  int j = 0;
};

/// A unique physical quadrilateral cell, corners counter-clockwise in (i, j):
/// (i,j), (i+1,j), (i+1,j+1), (i,j+1) of the segment that lists it first.
struct Cell {
  std::array<int, 4> points{};  ///< global indices
  LocalPoint origin;            ///< (segment, i, j) of its first corner
};

/// Point k (normal order, 0-based) of a side.
struct SidePoint {
  SideRef side;
  int k = 0;
};

/// Stencil slots of an interior point: slot = (di + 1) + 3 (dj + 1), di, dj in {-1, 0, 1}.
inline constexpr int stencil_slot(int di, int dj) { return (di + 1) + 3 * (dj + 1); }

class Linking {
 public:
  /// Builds the linking of a spec's topology. Throws InputError listing every problem
  /// (validate() problems first, then collapsed cells at junctions or conflicting
  /// fixed data, each naming segment and point).
  static Linking build(const GridSpec& spec);

  int n_segments() const { return static_cast<int>(il_.size()); }
  int n_points() const { return static_cast<int>(kind_.size()); }
  int n_free() const { return n_free_; }
  int il(int s) const { return il_[s]; }
  int jl(int s) const { return jl_[s]; }

  /// Global index of local point (s, i, j); -1 for a ghost.
  int global(int s, int i, int j) const { return local_to_global_[offset_[s] + j * il_[s] + i]; }
  /// Global indices of segment s, i fastest (size IL*JL, -1 for ghosts).
  std::span<const int> segment_points(int s) const {
    return {local_to_global_.data() + offset_[s], static_cast<std::size_t>(il_[s] * jl_[s])};
  }
  /// Global indices along a side, in normal order (size: its number of points); depth 0 is
  /// the side itself, depth d the d-th line inside the segment parallel to it.
  std::vector<int> side_points(SideRef side, int depth = 0) const;
  std::vector<int> side_points(int s, Side side, int depth = 0) const { return side_points(SideRef{s, side}, depth); }

  /// True if the side is a fixed (F) side of the spec the linking was built from.
  bool is_fixed(SideRef side) const { return fixed_[side.segment][side_index(side.side)]; }

  PointKind kind(int g) const { return kind_[g]; }
  /// Host (segment, i, j) of an interior point.
  LocalPoint host(int g) const { return host_[g]; }
  /// 3 x 3 stencil of an interior point in its host, by stencil_slot().
  const std::array<int, 9>& stencil(int g) const { return stencil_[g]; }
  /// Distinct edge neighbours of an irregular point (over all its local copies).
  std::span<const int> irregular_neighbours(int g) const;
  /// Every local copy of a global point.
  std::span<const LocalPoint> copies(int g) const;
  /// Index among the free points (0..n_free-1), -1 for fixed points.
  int unknown(int g) const { return unknown_[g]; }

  const std::vector<Cell>& cells() const { return cells_; }
  /// N-sided cells of irregular junctions (N != 4), points in walk order.
  const std::vector<std::vector<int>>& junction_polygons() const { return polygons_; }
  /// Local ghost points (segment corners at irregular junctions).
  const std::vector<LocalPoint>& ghosts() const { return ghosts_; }
  /// Where each fixed point's coordinates come from: point k of a fixed side's data (per
  /// global point; side.segment = -1 for points that are not fixed).
  const std::vector<SidePoint>& fixed_sources() const { return fixed_source_; }

 private:
  std::vector<int> il_, jl_, offset_;
  std::vector<std::array<bool, 4>> fixed_;  ///< per segment, by side_index()
  std::vector<int> local_to_global_;
  std::vector<PointKind> kind_;
  std::vector<LocalPoint> host_;
  std::vector<std::array<int, 9>> stencil_;
  std::vector<int> nb_offset_, nb_;
  std::vector<int> copy_offset_;
  std::vector<LocalPoint> copy_;
  std::vector<int> unknown_;
  int n_free_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::vector<int>> polygons_;
  std::vector<LocalPoint> ghosts_;
  std::vector<SidePoint> fixed_source_;  ///< per global point (meaningful for Fixed)
};

/// Local (i, j) of point k along a side at a depth (0 = on the side, 1 = first interior line).
LocalPoint side_local(int segment, int il, int jl, Side side, int k, int depth);

/// The inverse of side_local: where local point (i, j) of an il x jl segment lies seen from
/// a side, k along it (normal order) and its depth (0 on the side).
struct SidePosition {
  int k = 0;
  int depth = 0;
};
SidePosition side_position(int il, int jl, Side side, int i, int j);

}  // namespace segwave::grid
