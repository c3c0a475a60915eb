// segwave run: steady potential flow past a body on an O-grid or any segmented grid (docs/flow.md).
#include "run_command.hpp"

#include "free_surface_case.hpp"

#include <chrono>
#include <cmath>
#include <array>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "grid_input.hpp"
#include "segment_blocks.hpp"
#include "segwave/flow/steady.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/section.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using grid::Point;
using grid::Side;
constexpr double pi = std::numbers::pi;

struct RunOptions {
  std::string input;
  std::string out;
  bool no_vtk = false;
  std::string resume;  ///< free-surface cases: checkpoint to continue from
};

// A [[boundary]] table: the condition of one fixed side.
struct BoundaryEntry {
  grid::SideRef side{0, Side::South};
  flow::SideCondition bc;
  int line = 0;
};

struct FlowCase {
  double U = 1.0;
  // O-grid mode (no [grid] file): the body section and the O-grid.
  std::string section = "naca";
  std::string digits = "0012";
  bool sharp = true;
  double chord = 1.0;
  double alpha_deg = 0.0;
  double eps = 0.1, delta = 0.0, tau_deg = 0.0, radius = 0.5;
  int points = 192;
  double far_radius = 50.0;  // chords
  int radial_points = 155;
  double generated_ratio = 2.5;
  // General mode: a segmented grid from a grid input (TOML case or INMESH deck).
  std::string grid_file;  // resolved against the case file's folder
  bool has_body = true;
  grid::SideRef body{0, Side::South};
  Point vortex_centre{0.0, 0.0};
  bool vortex_centre_given = false;
  std::vector<BoundaryEntry> boundaries;
  std::vector<grid::SideRef> body_more;  // further body sides
  std::vector<grid::SideRef> cut_more;   // cut continuations
  bool has_cut = false;
  grid::SideRef cut{0, Side::East};
  bool kutta = true;
  double circulation = 0.0;
};

struct Reader {
  std::string source;
  std::vector<std::string> problems;
  void add(const toml::node* n, const std::string& msg) {
    std::ostringstream m;
    m << source;
    if (n && n->source().begin.line > 0) m << ":" << n->source().begin.line;
    m << ": " << msg;
    problems.push_back(m.str());
  }
  template <class T>
  void get(const toml::table& t, const char* key, T& value, const std::string& where) {
    const toml::node* n = t.get(key);
    if (!n) return;
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = n->value<double>()) value = *v;
      else add(n, where + "." + key + ": expected a number");
    } else if constexpr (std::is_same_v<T, int>) {
      if (auto v = n->value<int64_t>()) value = static_cast<int>(*v);
      else add(n, where + "." + key + ": expected an integer");
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto v = n->value<bool>()) value = *v;
      else add(n, where + "." + key + ": expected true or false");
    } else {
      if (auto v = n->value<std::string>()) value = *v;
      else add(n, where + "." + key + ": expected a string");
    }
  }
  void unknown_keys(const toml::table& t, const std::vector<std::string>& known, const std::string& where) {
    for (const auto& [k, v] : t)
      if (std::find(known.begin(), known.end(), std::string(k.str())) == known.end())
        add(&v, where + ": unknown keyword '" + std::string(k.str()) + "'");
  }
};

std::optional<Side> side_named(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(c));
  for (Side side : grid::all_sides) {
    std::string n(grid::side_name(side));
    for (char& c : n) c = static_cast<char>(std::tolower(c));
    if (n == s) return side;
  }
  return std::nullopt;
}

// [[segment, "side"], ...], segments numbered from 1 in the file.
std::vector<grid::SideRef> side_list(const toml::node* n, const std::string& where, Reader& r) {
  std::vector<grid::SideRef> out;
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a) {
    if (n) r.add(n, where + ": expected a list of [segment, \"side\"] pairs");
    return out;
  }
  for (const auto& e : *a) {
    const toml::array* pair = e.as_array();
    std::optional<Side> side;
    if (pair && pair->size() == 2 && (*pair)[0].value<int64_t>() && (*pair)[1].value<std::string>())
      side = side_named(*(*pair)[1].value<std::string>());
    if (!side) {
      r.add(&e, where + ": expected [segment, \"side\"]");
      continue;
    }
    out.push_back({static_cast<int>(*(*pair)[0].value<int64_t>()) - 1, *side});
  }
  return out;
}

FlowCase read_case(const fs::path& file) {
  Reader r{file.string(), {}};
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(file.string(), {file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                                     std::string(e.description())});
  }
  FlowCase c;
  r.unknown_keys(root, {"stream", "body", "grid", "boundary", "wake"}, "case");
  if (auto* t = root["stream"].as_table()) {
    r.unknown_keys(*t, {"speed"}, "[stream]");
    r.get(*t, "speed", c.U, "stream");
    if (c.U == 0.0) r.add(t->get("speed"), "stream.speed: must not be 0");
  }
  const toml::table* grid_t = root["grid"].as_table();
  const bool general = grid_t && grid_t->contains("file");
  if (grid_t) {
    if (general) {
      r.unknown_keys(*grid_t, {"file"}, "[grid] (with file)");
      r.get(*grid_t, "file", c.grid_file, "grid");
      c.grid_file = (file.parent_path() / c.grid_file).string();
    } else {
      r.unknown_keys(*grid_t, {"far_radius", "radial_points", "generated_ratio"}, "[grid]");
      r.get(*grid_t, "far_radius", c.far_radius, "grid");
      r.get(*grid_t, "radial_points", c.radial_points, "grid");
      r.get(*grid_t, "generated_ratio", c.generated_ratio, "grid");
      if (c.radial_points < 5) r.add(grid_t->get("radial_points"), "grid.radial_points: need >= 5");
      if (!(c.far_radius > 1.0)) r.add(grid_t->get("far_radius"), "grid.far_radius: need > 1 (chords)");
    }
  }
  if (auto* t = root["body"].as_table()) {
    if (general) {
      r.unknown_keys(*t, {"segment", "side", "chord", "sharp_trailing_edge", "continue"}, "[body] (general grid)");
      c.body_more = side_list(t->get("continue"), "body.continue", r);
      std::string side_s = "south";
      int segment = 1;
      r.get(*t, "segment", segment, "body");
      c.body.segment = segment - 1;
      r.get(*t, "side", side_s, "body");
      r.get(*t, "chord", c.chord, "body");
      r.get(*t, "sharp_trailing_edge", c.sharp, "body");
      if (auto side = side_named(side_s)) c.body.side = *side;
      else r.add(t->get("side"), "body.side: '" + side_s + "' (east, north, west or south)");
    } else {
      r.unknown_keys(*t, {"section", "digits", "sharp_trailing_edge", "chord", "alpha_deg", "eps", "delta", "tau_deg",
                          "radius", "points"},
                     "[body]");
      r.get(*t, "section", c.section, "body");
      r.get(*t, "digits", c.digits, "body");
      r.get(*t, "sharp_trailing_edge", c.sharp, "body");
      r.get(*t, "chord", c.chord, "body");
      r.get(*t, "alpha_deg", c.alpha_deg, "body");
      r.get(*t, "eps", c.eps, "body");
      r.get(*t, "delta", c.delta, "body");
      r.get(*t, "tau_deg", c.tau_deg, "body");
      r.get(*t, "radius", c.radius, "body");
      r.get(*t, "points", c.points, "body");
      if (c.section != "naca" && c.section != "joukowski" && c.section != "karman_trefftz" && c.section != "circle")
        r.add(t->get("section"), "body.section: '" + c.section + "' (use naca, joukowski, karman_trefftz or circle)");
      if (c.points < 16) r.add(t->get("points"), "body.points: " + std::to_string(c.points) + " (need >= 16)");
      if (c.section == "naca" && !c.sharp)
        r.add(t->get("sharp_trailing_edge"), "body.sharp_trailing_edge: an O-grid with a Kutta condition needs a "
                                             "closed (sharp) section");
    }
    if (!(c.chord > 0)) r.add(t->get("chord"), "body.chord: need > 0");
  } else if (general) {
    c.has_body = false;
  } else {
    r.add(nullptr, "missing [body]");
  }
  if (auto* arr = root["boundary"].as_array()) {
    for (auto& node : *arr) {
      auto* t = node.as_table();
      if (!t) {
        r.add(&node, "[[boundary]]: expected a table");
        continue;
      }
      r.unknown_keys(*t, {"segment", "side", "condition", "value"}, "[[boundary]]");
      BoundaryEntry e;
      e.line = static_cast<int>(t->source().begin.line);
      std::string side_s, cond;
      int segment = 1;
      r.get(*t, "segment", segment, "boundary");
      e.side.segment = segment - 1;
      r.get(*t, "side", side_s, "boundary");
      r.get(*t, "condition", cond, "boundary");
      r.get(*t, "value", e.bc.value, "boundary");
      const auto side = side_named(side_s);
      if (!general && segment != 1) r.add(t->get("segment"), "boundary.segment: the O-grid has one segment (1)");
      if (!side || (!general && *side != Side::South && *side != Side::North)) {
        r.add(t->get("side"), "boundary.side: '" + side_s +
                                  (general ? "' (east, north, west or south)"
                                           : "' (the O-grid's fixed sides are south and north)"));
        continue;
      }
      e.side.side = *side;
      if (cond == "body") e.bc.kind = flow::SideCondition::Kind::Body;
      else if (cond == "wall") e.bc.kind = flow::SideCondition::Kind::Wall;
      else if (cond == "flux") e.bc.kind = flow::SideCondition::Kind::Flux;
      else if (cond == "potential") e.bc.kind = flow::SideCondition::Kind::Potential;
      else if (cond == "vortex") e.bc.kind = flow::SideCondition::Kind::Vortex;
      else {
        r.add(t->get("condition"), "boundary.condition: '" + cond + "' (use body, wall, flux, potential or vortex)");
        continue;
      }
      for (const auto& o : c.boundaries)
        if (o.side == e.side)
          r.add(t, "boundary: segment " + std::to_string(segment) + " side " + std::string(grid::side_name(e.side.side)) +
                       " is given twice (also line " + std::to_string(o.line) + ")");
      c.boundaries.push_back(e);
    }
  }
  if (!general)
    for (Side s : {Side::South, Side::North}) {
      bool given = false;
      for (const auto& e : c.boundaries) given |= e.side.side == s;
      if (!given)
        r.add(nullptr, "no [[boundary]] for segment 1 side " + std::string(grid::side_name(s)) +
                           " (every fixed side needs an explicit condition)");
    }
  if (auto* t = root["wake"].as_table()) {
    r.unknown_keys(*t, {"segment", "side", "kutta", "circulation", "vortex_centre", "continue"}, "[wake]");
    c.cut_more = side_list(t->get("continue"), "wake.continue", r);
    if (!general && !c.cut_more.empty()) r.add(t->get("continue"), "wake.continue: only with a [grid] file");
    std::string side_s = "east";
    int segment = 1;
    r.get(*t, "segment", segment, "wake");
    c.cut.segment = segment - 1;
    r.get(*t, "side", side_s, "wake");
    r.get(*t, "kutta", c.kutta, "wake");
    r.get(*t, "circulation", c.circulation, "wake");
    if (const toml::array* v = (*t)["vortex_centre"].as_array()) {
      if (v->size() == 2 && (*v)[0].value<double>() && (*v)[1].value<double>()) {
        c.vortex_centre = {*(*v)[0].value<double>(), *(*v)[1].value<double>()};
        c.vortex_centre_given = true;
      } else {
        r.add(t->get("vortex_centre"), "wake.vortex_centre: expected [x, y]");
      }
    }
    const auto side = side_named(side_s);
    if (!side)
      r.add(t->get("side"), "wake.side: '" + side_s + "' (east, north, west or south)");
    else if (!general && (segment != 1 || (*side != Side::East && *side != Side::West)))
      r.add(t, "wake: the cut of the O-grid is the matched connection segment 1, side east (or west)");
    else
      c.has_cut = true, c.cut.side = *side;
    if (c.kutta && !c.has_body) r.add(t->get("kutta"), "wake.kutta: the Kutta condition needs a [body]");
  } else {
    c.kutta = false;
  }
  if (!r.problems.empty()) throw InputError(file.string(), r.problems);
  return c;
}

// Checks a general grid's conditions against its sides: every fixed side has exactly one,
// none is on a matched side; the wake and the body sides exist and are matched / fixed.
void check_against_grid(const FlowCase& c, const grid::GridSpec& spec, const std::string& source) {
  std::vector<std::string> problems;
  const int n = spec.n_segments();
  auto label = [](const grid::SideRef& r) {
    return "segment " + std::to_string(r.segment + 1) + " side " + std::string(grid::side_name(r.side));
  };
  auto exists = [n](const grid::SideRef& r) { return r.segment >= 0 && r.segment < n; };
  auto fixed = [&](const grid::SideRef& r) { return spec.segments[r.segment].side(r.side).fixed(); };
  for (const auto& e : c.boundaries) {
    if (!exists(e.side)) {
      problems.push_back(source + ":" + std::to_string(e.line) + ": boundary: segment " +
                         std::to_string(e.side.segment + 1) + " (the grid has " + std::to_string(n) + ")");
      continue;
    }
    if (!fixed(e.side))
      problems.push_back(source + ":" + std::to_string(e.line) + ": boundary: " + label(e.side) +
                         " is a matched side (conditions go on fixed sides)");
  }
  for (int s = 0; s < n; ++s)
    for (Side side : grid::all_sides) {
      const grid::SideRef ref{s, side};
      if (!fixed(ref)) continue;
      bool given = false;
      for (const auto& e : c.boundaries) given |= e.side == ref;
      if (!given) problems.push_back(source + ": no [[boundary]] for fixed " + label(ref));
    }
  if (c.has_cut && (!exists(c.cut) || fixed(c.cut)))
    problems.push_back(source + ": wake: " + label(c.cut) + " is not a matched side of the grid");
  if (c.has_body && (!exists(c.body) || !fixed(c.body)))
    problems.push_back(source + ": body: " + label(c.body) + " is not a fixed side of the grid");
  for (const auto& ref : c.cut_more)
    if (!exists(ref) || fixed(ref))
      problems.push_back(source + ": wake.continue: " + label(ref) + " is not a matched side of the grid");
  for (const auto& ref : c.body_more)
    if (!exists(ref) || !fixed(ref))
      problems.push_back(source + ": body.continue: " + label(ref) + " is not a fixed side of the grid");
  if (!problems.empty()) throw InputError(source, problems);
}

// `segwave run` on a steady case, in the shape of deal.II's step programs: setup (the case,
// the grid, the flow problem), solve, output (summary, body surface, fields).
class SteadyRun {
 public:
  SteadyRun(const RunOptions& opt, std::ostream& out) : opt_(opt), out_(out), c_(read_case(opt.input)) {}

  int run() {
    setup();
    solve();
    output();
    return 0;
  }

 private:
  using clock = std::chrono::steady_clock;

  void setup() {
    const auto t0 = clock::now();
    chord_ = c_.chord;
    centre_ = c_.vortex_centre;
    if (general()) general_grid();
    else o_grid();
    grid_seconds_ = std::chrono::duration<double>(clock::now() - t0).count();
    flow::SteadyCase& sc = problem_;
    sc.U = c_.U;
    sc.conditions = flow::BoundaryConditions(og_.linking.n_segments());
    for (const auto& e : c_.boundaries) sc.conditions[e.side] = e.bc;
    if (c_.has_body) {
      sc.body.sides = {c_.body};
      sc.body.sides.insert(sc.body.sides.end(), c_.body_more.begin(), c_.body_more.end());
    }
    if (c_.has_cut) {
      sc.body.cut = {c_.cut};
      sc.body.cut.insert(sc.body.cut.end(), c_.cut_more.begin(), c_.cut_more.end());
    }
    sc.body.kutta = c_.kutta && c_.has_cut;
    sc.body.sharp_trailing_edge = general() ? c_.sharp : c_.section != "circle";
    sc.circulation = c_.circulation;
    sc.vortex_centre = centre_;
    sc.chord = chord_;
  }

  bool general() const { return !c_.grid_file.empty(); }

  // A segmented grid from a grid input (TOML case or INMESH deck), generated.
  void general_grid() {
    og_.spec = read_grid_input(c_.grid_file);
    check_against_grid(c_, og_.spec, opt_.input);
    og_.linking = grid::Linking::build(og_.spec);
    og_.xy = grid::initial_coordinates(og_.spec, og_.linking);
    grid::EllipticGenerator gen(og_.linking);
    grid::GenerationOptions go;
    og_.generation = gen.generate(grid::control_functions(og_.spec, og_.linking, og_.xy), og_.xy, go);
    SEGWAVE_REQUIRE(og_.generation.converged, c_.grid_file << ": grid generation did not converge in "
                                                            << og_.generation.iterations << " iterations");
    out_ << "grid " << c_.grid_file << ": " << og_.linking.n_segments() << " segments, " << og_.linking.n_points()
         << " points, generated in " << og_.generation.iterations << " iterations\n";
  }

  // The O-grid about the case's section: body points from the trailing edge,
  // counter-clockwise at zero incidence; its chord and centre.
  void o_grid() {
    std::vector<Point> body;
    const double alpha = c_.alpha_deg * pi / 180.0;
    if (c_.section == "naca") {
      const grid::Curve curve =
          grid::make_naca(c_.digits, grid::TrailingEdge::Sharp, {c_.chord, c_.alpha_deg, {0.0, 0.0}});
      for (int k = 0; k < c_.points; ++k)
        body.push_back(curve.point_at_parameter(static_cast<double>(k) / c_.points));
      centre_ = {0.5 * c_.chord * std::cos(alpha), -0.5 * c_.chord * std::sin(alpha)};
    } else if (c_.section == "circle") {
      for (int k = 0; k < c_.points; ++k)
        body.push_back({c_.radius * std::cos(2 * pi * k / c_.points), c_.radius * std::sin(2 * pi * k / c_.points)});
      chord_ = 2 * c_.radius;
      centre_ = {0.0, 0.0};
    } else {
      const grid::ConformalSection sec{{-c_.eps, c_.delta}, 1.0,
                                       c_.section == "joukowski" ? 0.0 : c_.tau_deg * pi / 180.0};
      const double native = grid::conformal_chord(sec), scale = c_.chord / native;
      const std::complex<double> rot = std::polar(scale, -alpha);
      for (int k = 0; k < c_.points; ++k) {
        const std::complex<double> z = rot * sec.map(sec.circle_point(static_cast<double>(k) / c_.points));
        body.push_back({z.real(), z.imag()});
      }
      const std::complex<double> mid = rot * 0.5 * (sec.map(sec.circle_point(0.0)) + sec.map(sec.circle_point(0.5)));
      centre_ = {mid.real(), mid.imag()};
    }
    if (c_.vortex_centre_given) centre_ = c_.vortex_centre;
    const grid::OGrid o = grid::make_o_grid(body, centre_, c_.far_radius * chord_, c_.radial_points, true, c_.generated_ratio);
    og_ = o.grid;
    generated_rings_ = o.generated_rings;
    out_ << "O-grid: " << og_.linking.n_points() << " points (" << c_.points << " x " << c_.radial_points << "), "
         << generated_rings_ << " rings from the elliptic generator (" << og_.generation.iterations
         << " iterations)\n";
  }

  void solve() {
    const auto t0 = clock::now();
    solver_ = std::make_unique<flow::SteadySolver>(og_.linking, problem_);  // topology and symbolic analysis
    symbolic_seconds_ = std::chrono::duration<double>(clock::now() - t0).count();
    result_ = solver_->solve(og_.xy);
    const flow::SteadyResult& r = result_;
    out_ << std::setprecision(6) << "lift coefficient " << r.lift_coefficient << " (Kutta-Joukowski "
         << r.kutta_joukowski_lift << "), drag coefficient " << r.drag_coefficient << ", circulation "
         << r.circulation << "\nunknowns " << r.unknowns << ", assembly+factorisation " << r.assemble_seconds
         << " s, solve " << r.solve_seconds << " s\n";
  }

  nlohmann::json summary() const {
    const flow::SteadyResult& r = result_;
    nlohmann::json j;
    j["input"] = opt_.input;
    j["lift_coefficient"] = r.lift_coefficient;
    j["drag_coefficient"] = r.drag_coefficient;
    j["kutta_joukowski_lift_coefficient"] = r.kutta_joukowski_lift;
    j["circulation"] = r.circulation;
    j["surface_circulation"] = r.surface_circulation;
    j["wake_jump"] = r.jump;
    j["unknowns"] = r.unknowns;
    j["points"] = og_.linking.n_points();
    j["segments"] = og_.linking.n_segments();
    if (!general()) {
      j["body_points"] = c_.points;
      j["radial_points"] = c_.radial_points;
      j["generated_rings"] = generated_rings_;
      j["far_radius_chords"] = c_.far_radius;
    }
    j["chord"] = chord_;
    if (!general()) j["alpha_deg"] = c_.alpha_deg;
    j["speed"] = c_.U;
    j["grid_seconds"] = grid_seconds_;
    j["symbolic_seconds"] = symbolic_seconds_;
    j["assemble_seconds"] = r.assemble_seconds;
    j["solve_seconds"] = r.solve_seconds;
    return j;
  }

  void output() {
    const fs::path dir(opt_.out);
    fs::create_directories(dir);
    std::ofstream(dir / "summary.json") << summary().dump(2) << "\n";
    const flow::SteadyResult& r = result_;
    if (c_.has_body) {
      std::ofstream csv(dir / "surface.csv");
      csv << "x,y,s,cp,vt\n" << std::setprecision(10);
      for (std::size_t k = 0; k < r.surface.points.size(); ++k)
        csv << r.surface.x[k] << ',' << r.surface.y[k] << ',' << r.surface.s[k] << ',' << r.surface.cp[k] << ','
            << r.surface.vt[k] << '\n';
      SEGWAVE_REQUIRE(csv.good(), "error writing " << (dir / "surface.csv").string());
    }
    if (!opt_.no_vtk) postprocess::write_vtm(dir, "flow", field_blocks());
    out_ << "wrote " << (dir / "summary.json").string() << (c_.has_body ? ", " + (dir / "surface.csv").string() : "")
         << (opt_.no_vtk ? "" : ", " + (dir / "flow.vtm").string()) << "\n";
  }

  // The segments with phi (as each segment sees it across the cut), cp and the velocity; a
  // ghost corner (irregular junction) shows its inner corner's values.
  std::vector<postprocess::StructuredBlock> field_blocks() const {
    const grid::Linking& L = og_.linking;
    const flow::SteadyResult& r = result_;
    auto seen = [&L](grid::LocalPoint p) {
      if (L.global(p.segment, p.i, p.j) < 0) {
        p.i = p.i == 0 ? 1 : p.i - 1;
        p.j = p.j == 0 ? 1 : p.j - 1;
      }
      return p;
    };
    auto global = [&](const grid::LocalPoint& p) {
      const grid::LocalPoint q = seen(p);
      return L.global(q.segment, q.i, q.j);
    };
    std::vector<postprocess::StructuredBlock> blocks = segment_blocks(L, og_.xy);
    add_point_scalar(blocks, L, "phi",
                     [&](const grid::LocalPoint& p) { return flow::local_value(solver_->laplace(), r.potential, seen(p)); });
    add_point_scalar(blocks, L, "cp", [&](const grid::LocalPoint& p) { return r.cp[global(p)]; });
    add_point_vector(blocks, L, "velocity", [&](const grid::LocalPoint& p) {
      const int g = global(p);
      return std::array<double, 2>{r.velocity.x[g], r.velocity.y[g]};
    });
    return blocks;
  }

  const RunOptions& opt_;
  std::ostream& out_;
  const FlowCase c_;
  grid::GeneratedGrid og_;  // the grid (an O-grid, or any segmented grid in general mode)
  int generated_rings_ = 0;
  double chord_ = 1.0;
  Point centre_{0.0, 0.0};
  flow::SteadyCase problem_;
  std::unique_ptr<flow::SteadySolver> solver_;
  flow::SteadyResult result_;
  double grid_seconds_ = 0.0, symbolic_seconds_ = 0.0;
};

}  // namespace

Subcommand add_run_command(CLI::App& parent) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = parent.add_subcommand(
      "run",
      "Run a steady potential-flow case (no free surface): O-grid about a body, side conditions,\n"
      "wake cut and Kutta condition (keywords in docs/flow.md).\n"
      "  segwave run cases/naca0012_steady/input.toml --out dir\n"
      "Writes summary.json (lift_coefficient, drag_coefficient, circulation, unknowns, solve_seconds, ...),\n"
      "surface.csv (x, y, s, cp, vt on the body) and flow.vtm (phi, cp, velocity).\n"
      "A case with a [free_surface] table is time-dependent: see docs/free_surface.md.");
  sub->add_option("case", opt->input, "TOML case file")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_flag("--no-vtk", opt->no_vtk, "skip the VTK field output");
  sub->add_option("--resume", opt->resume, "free-surface cases: continue from this checkpoint.txt");
  return {sub, [opt](std::ostream& out, std::ostream& err) {
            // Cases with a [free_surface] table are time-dependent (docs/free_surface.md).
            if (is_free_surface_case(opt->input))
              return run_free_surface_case(read_free_surface_case(opt->input), opt->out, opt->resume, out, err);
            (void)err;
            return SteadyRun(*opt, out).run();
          }};
}

}  // namespace segwave::app
