#pragma once
/// The segmented-grid input model (INMESH semantics, docs/design.md).
///
/// A GridSpec is exactly what an INMESH card deck carries (cards 1-4), so a deck
/// reads into it without loss; the TOML case file produces the same structure.
/// Indices: segments are numbered 1..n in INMESH; in this API `segments[s]` is
/// segment s+1. Points along a side are stored in *normal order* (south to north
/// for East/West sides, west to east for North/South sides), whatever order the
/// input gave (NTYP < 0 data is reversed on input).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace segwave::grid {

/// A physical point (same length unit as the input).
struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// INMESH side numbers: 1 East (i = IL), 2 North (j = JL), 3 West (i = 1), 4 South (j = 1).
enum class Side : int { East = 1, North = 2, West = 3, South = 4 };

inline constexpr std::array<Side, 4> all_sides{Side::East, Side::North, Side::West, Side::South};

/// "East", "North", ...
std::string_view side_name(Side side);
/// 0-based slot of a side in SegmentSpec::sides.
constexpr int side_index(Side side) { return static_cast<int>(side) - 1; }
/// Side from its INMESH number 1..4; throws segwave::Error otherwise.
Side side_from_number(int number);
/// "segment 3, side 2 (North)"
std::string side_label(int segment_number, Side side);

/// One side of one segment: the single side reference of every library (free-surface,
/// body and wake sides, boundary edges, control and fixed-data sources). The segment is
/// 0-based (segments[segment] is INMESH segment segment + 1); decks and case files number
/// segments from 1 and are converted where they are read.
struct SideRef {
  int segment = 0;
  Side side = Side::East;
  friend bool operator==(const SideRef&, const SideRef&) = default;
};
/// "segment 3, side 2 (North)" (1-based segment number, as the user wrote it).
std::string side_label(SideRef ref);

/// Card (1): SOR parameters of INMESH.
struct SorParameters {
  double e1 = 1e-3;          ///< minimum |x|, |y| included in the relative-change test
  double e2 = 1e-3;          ///< maximum relative change allowed for convergence
  int max_iterations = 100;  ///< MAX
  double relaxation = 1.5;   ///< RF
};

/// Card (3) plus its card (4) data.
struct SideSpec {
  int ntyp = 0;  ///< 0 matched; +-1 fixed, initialisation side; +-2 fixed; < 0: data was given reversed
  int mseg = 0;  ///< matching segment number (NTYP = 0)
  int msid = 0;  ///< matching side number; negative: points matched in reverse order
  int kseg = 0;  ///< controlling segment (0: uniform control)
  int ksid = 0;  ///< controlling side; negative: the controlling points are used reversed
  std::vector<Point> points;  ///< fixed-side data in normal order (empty for matched sides)
  int line = 0;               ///< input line of the card (3), 0 if not from a file

  bool fixed() const { return ntyp != 0; }
  bool initialisation() const { return ntyp == 1 || ntyp == -1; }
};

/// Card (2) and its four sides.
struct SegmentSpec {
  int number = 0;  ///< NSEG (1-based)
  int il = 0;      ///< points along xi (i = 1..IL)
  int jl = 0;      ///< points along eta (j = 1..JL)
  std::array<SideSpec, 4> sides{};  ///< indexed by side_index()
  int line = 0;                     ///< input line of the card (2)

  SideSpec& side(Side s) { return sides[side_index(s)]; }
  const SideSpec& side(Side s) const { return sides[side_index(s)]; }
  /// Number of points along a side: JL for East/West, IL for North/South.
  int n_side_points(Side s) const { return (s == Side::East || s == Side::West) ? jl : il; }
};

/// A complete segmented-grid problem.
struct GridSpec {
  SorParameters sor;
  std::vector<SegmentSpec> segments;  ///< segments[s].number == s + 1 after validation
  std::string source;                 ///< file name, for messages

  int n_segments() const { return static_cast<int>(segments.size()); }
  /// Segment by its 1-based number (no check).
  const SegmentSpec& segment(int number) const { return segments[static_cast<std::size_t>(number - 1)]; }
  SegmentSpec& segment(int number) { return segments[static_cast<std::size_t>(number - 1)]; }
};

/// The most points a segment (IL x JL) and a whole grid may have: 2^26. It keeps every
/// point index, cell index and sparse-matrix entry count of the linking and the generators
/// in an int with a margin (the fast generator's matrix has about ten entries per point).
inline constexpr std::int64_t max_grid_points = std::int64_t{1} << 26;

/// Bytes that generating a grid of `points` points with the fast solver needs: an upper
/// estimate of the peak memory (the sparse LU factors grow like n log n). Measured peaks
/// are 1.7-2.0 kB per point from 1e4 to 1e6 points; the estimate is 16 MiB + 128 n log2 n
/// bytes, 20-45 % above them (docs/reliability.md).
std::int64_t grid_memory_estimate(std::int64_t points);

/// What is wrong with a segment of il x jl points, "" if nothing: fewer than 3 points
/// along a side, more than max_grid_points points, or more memory than `memory_bytes`
/// (the limit's `memory_source` is named in the message). 64-bit arguments, so that no
/// product overflows before the check.
std::string segment_size_problem(std::int64_t il, std::int64_t jl, std::int64_t memory_bytes,
                                 const std::string& memory_source);

/// Every problem of a spec's topology and data: segment numbering, sizes (points per segment
/// and in total against max_grid_points, the memory estimate against segwave::memory_limit()),
/// side types, matches (existing, symmetric, same point count, orientation-consistent), data
/// counts, control sides. Each message names the segment and side (and input line when
/// known). Empty when the spec is valid. Sizes are checked first: nothing is allocated for a
/// spec with a size problem.
std::vector<std::string> validate(const GridSpec& spec);
/// The same against a given memory limit (bytes) instead of the machine's.
std::vector<std::string> validate(const GridSpec& spec, std::int64_t memory_bytes, const std::string& memory_source);

/// Throws InputError with every problem of validate() if there are any.
void require_valid(const GridSpec& spec);

}  // namespace segwave::grid
