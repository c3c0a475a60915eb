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

/// Every problem of a spec's topology and data: segment numbering, sizes, side types,
/// matches (existing, symmetric, same point count, orientation-consistent), data counts,
/// control sides. Each message names the segment and side (and input line when known).
/// Empty when the spec is valid.
std::vector<std::string> validate(const GridSpec& spec);

/// Throws InputError with every problem of validate() if there are any.
void require_valid(const GridSpec& spec);

}  // namespace segwave::grid
