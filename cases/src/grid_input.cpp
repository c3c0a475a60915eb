#include "grid_input.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "segwave/core/error.hpp"
#include "segwave/core/memory.hpp"
#include "segwave/grid/deck.hpp"
#include "toml_input.hpp"

namespace segwave::app {
namespace {

using grid::Point;
using grid::Side;

std::string side_key(Side side) {
  std::string key(grid::side_name(side));
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

// Points of a fixed side from exactly one of `points`, `line` and `arc`, in normal order;
// np = 0 (a segment whose size is wrong) reads and checks the keys without making points.
std::vector<Point> side_points(TomlTable& t, int np) {
  const int given = int{t.has("points")} + int{t.has("line")} + int{t.has("arc")};
  if (given != 1) t.problem("a fixed side needs exactly one of points, line, arc (found " + std::to_string(given) + ")");
  std::vector<Point> out;
  t.read("points", out);
  if (auto line = t.table("line")) {
    Point a, b;
    double ratio = 1.0;
    const bool ok = all_passed({line->require("from", a), line->require("to", b),
                         line->read("ratio", ratio, Bounds::positive()) || !line->has("ratio")});
    if (ok && np > 0 && given == 1) {
      std::vector<double> s(static_cast<std::size_t>(np), 0.0);
      double d = 1.0;
      for (int k = 1; k < np; ++k) {
        s[k] = s[k - 1] + d;
        d *= ratio;
      }
      if (!std::isfinite(s[np - 1]))
        line->problem("ratio", "a geometric progression of " + std::to_string(np - 1) + " steps overflows");
      else
        for (int k = 0; k < np; ++k) {
          const double u = s[k] / s[np - 1];
          out.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
        }
    }
  }
  if (auto arc = t.table("arc")) {
    Point c;
    double r = 0, a0 = 0, a1 = 0;
    const bool ok = all_passed({arc->require("center", c), arc->require("radius", r, Bounds::positive()),
                         arc->require("start", a0), arc->require("end", a1)});  // degrees
    if (ok && given == 1)
      for (int k = 0; k < np; ++k) {
        const double ang = (a0 + (a1 - a0) * k / (np - 1)) * std::numbers::pi / 180.0;
        out.push_back({c.x + r * std::cos(ang), c.y + r * std::sin(ang)});
      }
  }
  return out;
}

// segment = N, side = "west", reversed = false: an INMESH segment number and a side
// number, negative when reversed (MSEG, MSID of a match; KSEG, KSID of a control).
void read_side_number(TomlTable& t, int& segment, int& side_number) {
  Side side = Side::East;
  bool reversed = false;
  t.require("segment", segment, IntBounds::at_least(1));
  t.require("side", side);
  t.read("reversed", reversed);
  side_number = static_cast<int>(side) * (reversed ? -1 : 1);
}

grid::GridSpec read_spec(TomlDocument& doc) {
  grid::GridSpec spec;
  spec.source = doc.source();
  TomlTable root = doc.root();
  if (auto sor = root.table("sor")) {
    sor->read("e1", spec.sor.e1, Bounds::non_negative());
    sor->read("e2", spec.sor.e2, Bounds::positive());
    sor->read("max_iterations", spec.sor.max_iterations, IntBounds::at_least(1));
    sor->read("relaxation", spec.sor.relaxation, Bounds::open(0, 2));
  }
  if (!root.has("segment")) root.problem("segment", "missing: a grid needs [[segment]] tables");
  const MemoryLimit memory = memory_limit();
  std::vector<TomlTable> segments = root.tables("segment");
  for (std::size_t s = 0; s < segments.size(); ++s) {
    TomlTable& st = segments[s];
    grid::SegmentSpec seg;
    seg.number = static_cast<int>(s) + 1;
    seg.line = st.line();
    // The size first: IL and JL are the lengths of the side data made below.
    bool sized = all_passed({st.require("il", seg.il, IntBounds::at_least(3)), st.require("jl", seg.jl, IntBounds::at_least(3))});
    if (sized)
      if (const std::string m = grid::segment_size_problem(seg.il, seg.jl, memory.bytes, memory.source); !m.empty()) {
        st.problem("il", m);
        sized = false;
      }
    for (Side side : grid::all_sides) {
      auto t = st.table(side_key(side), true);
      if (!t) continue;
      grid::SideSpec& sd = seg.side(side);
      sd.line = t->line();
      std::string type;
      t->require("type", type, {"fixed", "match"});
      if (type == "fixed") {
        bool init = false, reverse = false;
        t->read("init", init);
        t->read("reverse", reverse);
        sd.ntyp = (init ? 1 : 2) * (reverse ? -1 : 1);
        sd.points = side_points(*t, sized ? seg.n_side_points(side) : 0);
        if (reverse) std::reverse(sd.points.begin(), sd.points.end());
      } else if (type == "match") {
        read_side_number(*t, sd.mseg, sd.msid);
      } else {
        // The type is wrong or missing: the other keys cannot be checked.
        t->skip({"init", "reverse", "points", "line", "arc", "segment", "side", "reversed"});
      }
      if (auto control = t->table("control")) read_side_number(*control, sd.kseg, sd.ksid);
    }
    spec.segments.push_back(std::move(seg));
  }
  return spec;
}

}  // namespace

grid::GridSpec parse_grid_toml(std::string_view text, const std::string& source) {
  TomlDocument doc = TomlDocument::parse(text, source);
  grid::GridSpec spec = read_spec(doc);
  doc.finish();
  return spec;
}

grid::GridSpec read_grid_toml(const std::filesystem::path& file) {
  TomlDocument doc = TomlDocument::parse_file(file);
  grid::GridSpec spec = read_spec(doc);
  doc.finish();
  return spec;
}

grid::GridSpec read_grid_input(const std::filesystem::path& file) {
  if (file.extension() == ".toml") return read_grid_toml(file);
  grid::Deck deck = grid::read_deck(file);
  SEGWAVE_REQUIRE(!deck.restart, file.string() << ": INT = 1 (restart run): give it with --restart <restart file>");
  return std::move(deck.spec);
}

}  // namespace segwave::app
