#include <cmath>
#include <cstdlib>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/core/memory.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {
namespace {

// Handedness of a side's (outward normal, tangent in normal order) frame in (i, j).
int side_handedness(Side s) { return (s == Side::East || s == Side::South) ? 1 : -1; }

std::string where(const GridSpec& spec, const SegmentSpec& seg, Side side) {
  std::ostringstream out;
  const int line = seg.side(side).line;
  if (!spec.source.empty() && line > 0) out << spec.source << ":" << line << ": ";
  else if (line > 0) out << "line " << line << ": ";
  out << side_label(seg.number, side);
  return out.str();
}

// "file:line: " of a segment's card (2), as far as known.
std::string segment_where(const GridSpec& spec, const SegmentSpec& seg) {
  if (seg.line <= 0) return "";
  return (spec.source.empty() ? "line " : spec.source + ":") + std::to_string(seg.line) + ": ";
}

std::string memory_problem(std::int64_t points, std::int64_t memory_bytes, const std::string& memory_source) {
  const std::int64_t need = grid_memory_estimate(points);
  if (need <= memory_bytes) return "";
  return "generating it needs about " + bytes_text(need) + " (estimate for " + std::to_string(points) +
         " points), more than the " + bytes_text(memory_bytes) + " available (" + memory_source + ")";
}

}  // namespace

std::int64_t grid_memory_estimate(std::int64_t points) {
  const double n = static_cast<double>(std::max<std::int64_t>(points, 2));
  const double bytes = 16.0 * 1024 * 1024 + 128.0 * n * std::log2(n);
  return bytes >= 0x1p62 ? std::int64_t{1} << 62 : static_cast<std::int64_t>(bytes);
}

std::string segment_size_problem(std::int64_t il, std::int64_t jl, std::int64_t memory_bytes,
                                 const std::string& memory_source) {
  const std::string sizes = "IL = " + std::to_string(il) + ", JL = " + std::to_string(jl);
  if (il < 3 || jl < 3) return sizes + ": each must be 3 or more";
  // il, jl < 2^31 (ints or checked 64-bit values), so il * jl cannot overflow 64 bits.
  if (il > max_grid_points || jl > max_grid_points || il * jl > max_grid_points)
    return sizes + ": " + std::to_string(il * jl) + " points, more than the " + std::to_string(max_grid_points) +
           " a segment may have";
  if (std::string m = memory_problem(il * jl, memory_bytes, memory_source); !m.empty()) return sizes + ": " + m;
  return "";
}

std::vector<std::string> validate(const GridSpec& spec) {
  const MemoryLimit limit = memory_limit();
  return validate(spec, limit.bytes, limit.source);
}

std::vector<std::string> validate(const GridSpec& spec, std::int64_t memory_bytes, const std::string& memory_source) {
  std::vector<std::string> problems;
  auto problem = [&](const std::string& text) { problems.push_back(text); };
  const int n = spec.n_segments();
  if (n == 0) problem("no segments defined");
  std::int64_t total = 0;
  for (int s = 0; s < n; ++s) {
    const SegmentSpec& seg = spec.segments[static_cast<std::size_t>(s)];
    if (seg.number != s + 1) {
      std::ostringstream m;
      m << segment_where(spec, seg) << "segment number " << seg.number << " found where segment " << s + 1
        << " was expected (segments are numbered 1.." << n << " in order)";
      problem(m.str());
    }
    if (std::string m = segment_size_problem(seg.il, seg.jl, memory_bytes, memory_source); !m.empty()) {
      problem(segment_where(spec, seg) + "segment " + std::to_string(seg.number) + ": " + m);
      continue;
    }
    total += std::int64_t{seg.il} * seg.jl;
  }
  if (problems.empty() && total > max_grid_points)
    problem((spec.source.empty() ? "" : spec.source + ": ") + "the grid has " + std::to_string(total) +
            " points in its " + std::to_string(n) + " segments, more than the " + std::to_string(max_grid_points) +
            " a grid may have");
  else if (problems.empty())
    if (std::string m = memory_problem(total, memory_bytes, memory_source); !m.empty())
      problem((spec.source.empty() ? "" : spec.source + ": ") + "the grid has " + std::to_string(total) +
              " points in " + std::to_string(n) + " segments; " + m);
  if (!problems.empty()) return problems;  // numbering/sizes broken: side checks would mislead

  for (const SegmentSpec& seg : spec.segments) {
    for (Side side : all_sides) {
      const SideSpec& sd = seg.side(side);
      const int np = seg.n_side_points(side);
      const std::string here = where(spec, seg, side);
      if (sd.ntyp < -2 || sd.ntyp > 2) {
        problem(here + ": NTYP = " + std::to_string(sd.ntyp) + " is not one of 0, +-1, +-2");
        continue;
      }
      if (sd.fixed()) {
        if (sd.mseg != 0 || sd.msid != 0)
          problem(here + ": fixed side (NTYP = " + std::to_string(sd.ntyp) + ") has MSEG = " +
                  std::to_string(sd.mseg) + ", MSID = " + std::to_string(sd.msid) + "; a fixed side needs 0 0");
        if (static_cast<int>(sd.points.size()) != np)
          problem(here + ": fixed side has " + std::to_string(sd.points.size()) + " data points, but the side has " +
                  std::to_string(np) + (side == Side::East || side == Side::West ? " (JL)" : " (IL)"));
      } else {
        if (sd.mseg < 1 || sd.mseg > n) {
          problem(here + ": matched to segment " + std::to_string(sd.mseg) + ", which does not exist (1.." +
                  std::to_string(n) + ")");
        } else if (std::abs(sd.msid) < 1 || std::abs(sd.msid) > 4) {
          problem(here + ": MSID = " + std::to_string(sd.msid) + " is not a side (+-1..+-4)");
        } else {
          const SegmentSpec& partner = spec.segment(sd.mseg);
          const Side pside = static_cast<Side>(std::abs(sd.msid));
          const SideSpec& pd = partner.side(pside);
          const int pnp = partner.n_side_points(pside);
          const bool reversed = sd.msid < 0;
          const std::string there = side_label(partner.number, pside);
          if (partner.number == seg.number && pside == side) {
            problem(here + ": matched to itself");
          } else {
            if (pnp != np)
              problem(here + ": " + std::to_string(np) + " points, but its match " + there + " has " +
                      std::to_string(pnp));
            if (pd.fixed())
              problem(here + ": matched to " + there + ", which is a fixed side (NTYP = " +
                      std::to_string(pd.ntyp) + ")");
            else if (pd.mseg != seg.number || std::abs(pd.msid) != static_cast<int>(side) ||
                     (pd.msid < 0) != reversed)
              problem(here + ": matched to " + there + (reversed ? " (reversed)" : "") + ", but " + there +
                      " is matched to segment " + std::to_string(pd.mseg) + ", side " + std::to_string(pd.msid) +
                      " (matches must be symmetric)");
            // Orientation: the map between the two segments' (i, j) must keep its handedness.
            const bool needs_reverse = side_handedness(side) * side_handedness(pside) > 0;
            if (needs_reverse != reversed)
              problem(here + ": matched to " + there + (reversed ? " in reverse" : " in normal") +
                      " order, which would mirror one segment against the other (Jacobians of opposite sign); "
                      "use MSID = " + std::to_string(needs_reverse ? -static_cast<int>(pside) : static_cast<int>(pside)));
          }
        }
      }
      if (sd.kseg != 0 || sd.ksid != 0) {
        if (sd.kseg < 1 || sd.kseg > n || std::abs(sd.ksid) < 1 || std::abs(sd.ksid) > 4) {
          problem(here + ": control side KSEG = " + std::to_string(sd.kseg) + ", KSID = " + std::to_string(sd.ksid) +
                  " does not exist (use 0 0 for uniform control)");
        } else {
          const SegmentSpec& ctl = spec.segment(sd.kseg);
          const Side cside = static_cast<Side>(std::abs(sd.ksid));
          const std::string there = side_label(ctl.number, cside);
          if (!ctl.side(cside).fixed())
            problem(here + ": control side " + there + " is not a fixed side");
          if (ctl.n_side_points(cside) != np)
            problem(here + ": " + std::to_string(np) + " points, but its control side " + there + " has " +
                    std::to_string(ctl.n_side_points(cside)));
        }
      }
    }
  }
  return problems;
}

void require_valid(const GridSpec& spec) {
  auto problems = validate(spec);
  if (!problems.empty()) throw InputError(spec.source, std::move(problems));
}

}  // namespace segwave::grid
