#include "grid_input.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <toml++/toml.h>

#include "segwave/grid/deck.hpp"
#include "segwave/core/error.hpp"

namespace segwave::app {
namespace {

using grid::Point;
using grid::Side;

struct Context {
  std::string source;
  std::vector<std::string> problems;
  void add(const toml::node* node, const std::string& message) {
    std::ostringstream m;
    m << source;
    if (node && node->source().begin.line > 0) m << ":" << node->source().begin.line;
    m << ": " << message;
    problems.push_back(m.str());
  }
};

std::optional<Side> side_from_toml(const toml::node& n) {
  if (auto v = n.value<int64_t>(); v && *v >= 1 && *v <= 4) return static_cast<Side>(*v);
  if (auto s = n.value<std::string>()) {
    for (Side side : grid::all_sides) {
      std::string name(grid::side_name(side));
      for (char& c : name) c = static_cast<char>(std::tolower(c));
      std::string given = *s;
      for (char& c : given) c = static_cast<char>(std::tolower(c));
      if (given == name) return side;
    }
  }
  return std::nullopt;
}

std::optional<Point> point_from(const toml::node* n) {
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->size() != 2) return std::nullopt;
  auto x = (*a)[0].value<double>(), y = (*a)[1].value<double>();
  if (!x || !y) return std::nullopt;
  return Point{*x, *y};
}

// Points of a fixed side: explicit `points`, a `line` or an `arc`, all in normal order.
std::vector<Point> side_points(const toml::table& t, int np, const std::string& here, Context& ctx) {
  std::vector<Point> out;
  int given = 0;
  if (const toml::array* pts = t["points"].as_array()) {
    ++given;
    for (std::size_t k = 0; k < pts->size(); ++k) {
      auto p = point_from(pts->get(k));
      if (!p) {
        ctx.add(pts->get(k), here + ": points[" + std::to_string(k) + "] is not a pair of numbers [x, y]");
        return {};
      }
      out.push_back(*p);
    }
  }
  if (const toml::table* line = t["line"].as_table()) {
    ++given;
    auto a = point_from(line->get("from")), b = point_from(line->get("to"));
    const double ratio = (*line)["ratio"].value_or(1.0);
    if (!a || !b) {
      ctx.add(line, here + ": line needs from = [x, y] and to = [x, y]");
      return {};
    }
    if (!(ratio > 0)) {
      ctx.add(line, here + ": line ratio = " + std::to_string(ratio) + " must be positive");
      return {};
    }
    std::vector<double> s(static_cast<std::size_t>(np), 0.0);
    double d = 1.0;
    for (int k = 1; k < np; ++k) {
      s[k] = s[k - 1] + d;
      d *= ratio;
    }
    for (int k = 0; k < np; ++k) {
      const double u = s[k] / s[np - 1];
      out.push_back({a->x + u * (b->x - a->x), a->y + u * (b->y - a->y)});
    }
  }
  if (const toml::table* arc = t["arc"].as_table()) {
    ++given;
    auto c = point_from(arc->get("center"));
    auto r = (*arc)["radius"].value<double>();
    auto a0 = (*arc)["start"].value<double>(), a1 = (*arc)["end"].value<double>();
    if (!c || !r || !a0 || !a1 || !(*r > 0)) {
      ctx.add(arc, here + ": arc needs center = [x, y], radius > 0, start and end (degrees)");
      return {};
    }
    for (int k = 0; k < np; ++k) {
      const double ang = (*a0 + (*a1 - *a0) * k / (np - 1)) * std::numbers::pi / 180.0;
      out.push_back({c->x + *r * std::cos(ang), c->y + *r * std::sin(ang)});
    }
  }
  if (given != 1) {
    ctx.add(&t, here + ": a fixed side needs exactly one of points, line, arc (found " + std::to_string(given) + ")");
    return {};
  }
  if (t["reverse"].value_or(false)) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

grid::GridSpec parse_grid_toml(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(source, {m.str()});
  }
  Context ctx{source, {}};
  grid::GridSpec spec;
  spec.source = source;
  if (const toml::table* sor = root["sor"].as_table()) {
    spec.sor.e1 = (*sor)["e1"].value_or(spec.sor.e1);
    spec.sor.e2 = (*sor)["e2"].value_or(spec.sor.e2);
    spec.sor.max_iterations = static_cast<int>((*sor)["max_iterations"].value_or(int64_t{spec.sor.max_iterations}));
    spec.sor.relaxation = (*sor)["relaxation"].value_or(spec.sor.relaxation);
  }
  const toml::array* segs = root["segment"].as_array();
  if (!segs || segs->empty()) ctx.add(&root, "no [[segment]] tables");
  for (std::size_t s = 0; segs && s < segs->size(); ++s) {
    const toml::table* st = segs->get(s)->as_table();
    grid::SegmentSpec seg;
    seg.number = static_cast<int>(s) + 1;
    seg.line = static_cast<int>(st->source().begin.line);
    auto il = (*st)["il"].value<int64_t>(), jl = (*st)["jl"].value<int64_t>();
    if (!il || !jl || *il < 3 || *jl < 3) {
      ctx.add(st, "segment " + std::to_string(seg.number) + ": il and jl must be whole numbers of at least 3");
      continue;
    }
    seg.il = static_cast<int>(*il);
    seg.jl = static_cast<int>(*jl);
    for (Side side : grid::all_sides) {
      std::string key(grid::side_name(side));
      for (char& c : key) c = static_cast<char>(std::tolower(c));
      const std::string here = grid::side_label(seg.number, side);
      const toml::table* t = (*st)[key].as_table();
      if (!t) {
        ctx.add(st, here + ": missing [segment." + key + "] table");
        continue;
      }
      grid::SideSpec& sd = seg.side(side);
      sd.line = static_cast<int>(t->source().begin.line);
      const std::string type = (*t)["type"].value_or(std::string());
      if (type == "fixed") {
        sd.ntyp = (*t)["init"].value_or(false) ? 1 : 2;
        if ((*t)["reverse"].value_or(false)) sd.ntyp = -sd.ntyp;
        sd.points = side_points(*t, seg.n_side_points(side), here, ctx);
      } else if (type == "match") {
        auto m = (*t)["segment"].value<int64_t>();
        const toml::node* ms = t->get("side");
        auto mside = ms ? side_from_toml(*ms) : std::nullopt;
        if (!m || !mside) {
          ctx.add(t, here + ": a matched side needs segment = N and side = \"east\"|\"north\"|\"west\"|\"south\"");
          continue;
        }
        sd.mseg = static_cast<int>(*m);
        sd.msid = static_cast<int>(*mside) * ((*t)["reversed"].value_or(false) ? -1 : 1);
      } else {
        ctx.add(t, here + ": type = \"" + type + "\" must be \"fixed\" or \"match\"");
        continue;
      }
      if (const toml::table* c = (*t)["control"].as_table()) {
        auto k = (*c)["segment"].value<int64_t>();
        const toml::node* ks = c->get("side");
        auto kside = ks ? side_from_toml(*ks) : std::nullopt;
        if (!k || !kside) {
          ctx.add(c, here + ": control needs segment = N and side = \"east\"|...");
          continue;
        }
        sd.kseg = static_cast<int>(*k);
        sd.ksid = static_cast<int>(*kside) * ((*c)["reversed"].value_or(false) ? -1 : 1);
      }
    }
    spec.segments.push_back(std::move(seg));
  }
  if (!ctx.problems.empty()) throw InputError(source, std::move(ctx.problems));
  return spec;
}

grid::GridSpec read_grid_toml(const std::filesystem::path& file) {
  std::ifstream in(file);
  SEGWAVE_REQUIRE(in, "cannot open case file " << file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_grid_toml(ss.str(), file.string());
}

grid::GridSpec read_grid_input(const std::filesystem::path& file) {
  if (file.extension() == ".toml") return read_grid_toml(file);
  grid::Deck deck = grid::read_deck(file);
  SEGWAVE_REQUIRE(!deck.restart, file.string() << ": INT = 1 (restart run): give it with --restart <restart file>");
  return std::move(deck.spec);
}

}  // namespace segwave::app
