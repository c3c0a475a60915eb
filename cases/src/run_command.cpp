// segwave run: steady potential flow past a body on an O-grid (docs/flow.md).
#include "run_command.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "segwave/flow/ogrid.hpp"
#include "segwave/flow/steady.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/grid/error.hpp"
#include "segwave/postprocess/vtk_fields.hpp"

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
};

struct FlowCase {
  double U = 1.0;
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
  std::vector<std::array<flow::SideBc, 4>> sides{std::array<flow::SideBc, 4>{}};
  std::array<bool, 4> side_given{};
  bool has_cut = false;
  flow::WakeCut cut;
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
  }
  if (auto* t = root["body"].as_table()) {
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
      r.add(t->get("sharp_trailing_edge"), "body.sharp_trailing_edge: an O-grid with a Kutta condition needs a closed "
                                           "(sharp) section");
  } else {
    r.add(nullptr, "missing [body]");
  }
  if (auto* t = root["grid"].as_table()) {
    r.unknown_keys(*t, {"far_radius", "radial_points", "generated_ratio"}, "[grid]");
    r.get(*t, "far_radius", c.far_radius, "grid");
    r.get(*t, "radial_points", c.radial_points, "grid");
    r.get(*t, "generated_ratio", c.generated_ratio, "grid");
    if (c.radial_points < 5) r.add(t->get("radial_points"), "grid.radial_points: need >= 5");
    if (!(c.far_radius > 1.0)) r.add(t->get("far_radius"), "grid.far_radius: need > 1 (chords)");
  }
  if (auto* arr = root["boundary"].as_array()) {
    for (auto& node : *arr) {
      auto* t = node.as_table();
      if (!t) {
        r.add(&node, "[[boundary]]: expected a table");
        continue;
      }
      r.unknown_keys(*t, {"segment", "side", "condition", "value"}, "[[boundary]]");
      int seg = 1;
      std::string side_s, cond;
      double value = 0.0;
      r.get(*t, "segment", seg, "boundary");
      r.get(*t, "side", side_s, "boundary");
      r.get(*t, "condition", cond, "boundary");
      r.get(*t, "value", value, "boundary");
      const auto side = side_named(side_s);
      if (seg != 1) r.add(t->get("segment"), "boundary.segment: the O-grid has one segment (1)");
      if (!side || (*side != Side::South && *side != Side::North)) {
        r.add(t->get("side"), "boundary.side: '" + side_s + "' (the O-grid's fixed sides are south and north)");
        continue;
      }
      flow::SideBc bc;
      if (cond == "body") bc.kind = flow::SideBc::Kind::Body;
      else if (cond == "wall") bc.kind = flow::SideBc::Kind::Wall;
      else if (cond == "flux") bc.kind = flow::SideBc::Kind::Flux;
      else if (cond == "potential") bc.kind = flow::SideBc::Kind::Potential;
      else if (cond == "vortex") bc.kind = flow::SideBc::Kind::Vortex;
      else {
        r.add(t->get("condition"), "boundary.condition: '" + cond + "' (use body, wall, flux, potential or vortex)");
        continue;
      }
      bc.value = value;
      c.sides[0][grid::side_index(*side)] = bc;
      c.side_given[grid::side_index(*side)] = true;
    }
  }
  for (Side s : {Side::South, Side::North})
    if (!c.side_given[grid::side_index(s)])
      r.add(nullptr, "no [[boundary]] for segment 1 side " + std::string(grid::side_name(s)) +
                         " (every fixed side needs an explicit condition)");
  if (auto* t = root["wake"].as_table()) {
    r.unknown_keys(*t, {"segment", "side", "kutta", "circulation"}, "[wake]");
    int seg = 1;
    std::string side_s = "east";
    r.get(*t, "segment", seg, "wake");
    r.get(*t, "side", side_s, "wake");
    r.get(*t, "kutta", c.kutta, "wake");
    r.get(*t, "circulation", c.circulation, "wake");
    const auto side = side_named(side_s);
    if (seg != 1 || !side || (*side != Side::East && *side != Side::West))
      r.add(t, "wake: the cut of the O-grid is the matched connection segment 1, side east (or west)");
    else
      c.has_cut = true, c.cut = {0, *side};
  } else {
    c.kutta = false;
  }
  if (!r.problems.empty()) throw InputError(file.string(), r.problems);
  return c;
}

int run_flow(const RunOptions& opt, std::ostream& out, std::ostream&) {
  using clock = std::chrono::steady_clock;
  const FlowCase c = read_case(opt.input);
  const auto t0 = clock::now();
  // Body points from the trailing edge, counter-clockwise at zero incidence; chord, centre.
  std::vector<Point> body;
  double chord = c.chord;
  Point centre{0, 0};
  const double alpha = c.alpha_deg * pi / 180.0;
  if (c.section == "naca") {
    const grid::Curve curve = grid::make_naca(c.digits, true, {c.chord, c.alpha_deg, {0.0, 0.0}});
    for (int k = 0; k < c.points; ++k) body.push_back(curve.point_at_parameter(static_cast<double>(k) / c.points));
    centre = {0.5 * c.chord * std::cos(alpha), -0.5 * c.chord * std::sin(alpha)};
  } else if (c.section == "circle") {
    for (int k = 0; k < c.points; ++k)
      body.push_back({c.radius * std::cos(2 * pi * k / c.points), c.radius * std::sin(2 * pi * k / c.points)});
    chord = 2 * c.radius;
  } else {
    const grid::ConformalSection sec{{-c.eps, c.delta}, 1.0, c.section == "joukowski" ? 0.0 : c.tau_deg * pi / 180.0};
    const double native = flow::conformal_chord(sec), scale = c.chord / native;
    const std::complex<double> rot = std::polar(scale, -alpha);
    for (int k = 0; k < c.points; ++k) {
      const std::complex<double> z = rot * sec.map(sec.circle_point(static_cast<double>(k) / c.points));
      body.push_back({z.real(), z.imag()});
    }
    const std::complex<double> mid = rot * 0.5 * (sec.map(sec.circle_point(0.0)) + sec.map(sec.circle_point(0.5)));
    centre = {mid.real(), mid.imag()};
  }
  const flow::OGrid og = flow::make_o_grid(body, centre, c.far_radius * chord, c.radial_points, true, c.generated_ratio);
  const auto t1 = clock::now();
  out << "O-grid: " << og.linking.n_points() << " points (" << c.points << " x " << c.radial_points << "), "
      << og.generated_rings << " rings from the elliptic generator (" << og.generation.iterations << " iterations)\n";
  flow::SteadyCase sc;
  sc.U = c.U;
  sc.sides = c.sides;
  if (c.has_cut) sc.cut = c.cut;
  sc.kutta = c.kutta && c.has_cut;
  sc.circulation = c.circulation;
  sc.vortex_centre = centre;
  sc.chord = chord;
  sc.sharp_trailing_edge = c.section != "circle";
  const auto t2 = clock::now();
  flow::SteadySolver solver(og.linking, sc);  // topology and symbolic analysis
  const auto t3 = clock::now();
  const flow::SteadyResult r = solver.solve(og.xy);
  out << std::setprecision(6) << "lift coefficient " << r.lift_coefficient << " (Kutta-Joukowski "
      << r.kutta_joukowski_lift << "), drag coefficient " << r.drag_coefficient << ", circulation " << r.circulation
      << "\nunknowns " << r.unknowns << ", assembly+factorisation " << r.assemble_seconds << " s, solve "
      << r.solve_seconds << " s\n";

  const fs::path dir(opt.out);
  fs::create_directories(dir);
  nlohmann::json j;
  j["input"] = opt.input;
  j["lift_coefficient"] = r.lift_coefficient;
  j["drag_coefficient"] = r.drag_coefficient;
  j["kutta_joukowski_lift_coefficient"] = r.kutta_joukowski_lift;
  j["circulation"] = r.circulation;
  j["surface_circulation"] = r.surface_circulation;
  j["wake_jump"] = r.jump;
  j["unknowns"] = r.unknowns;
  j["points"] = og.linking.n_points();
  j["body_points"] = c.points;
  j["radial_points"] = c.radial_points;
  j["generated_rings"] = og.generated_rings;
  j["chord"] = chord;
  j["alpha_deg"] = c.alpha_deg;
  j["speed"] = c.U;
  j["far_radius_chords"] = c.far_radius;
  j["grid_seconds"] = std::chrono::duration<double>(t1 - t0).count();
  j["symbolic_seconds"] = std::chrono::duration<double>(t3 - t2).count();
  j["assemble_seconds"] = r.assemble_seconds;
  j["solve_seconds"] = r.solve_seconds;
  std::ofstream(dir / "summary.json") << j.dump(2) << "\n";
  {
    std::ofstream csv(dir / "surface.csv");
    csv << "x,y,s,cp,vt\n" << std::setprecision(10);
    for (std::size_t k = 0; k < r.surface.points.size(); ++k)
      csv << r.surface.x[k] << ',' << r.surface.y[k] << ',' << r.surface.s[k] << ',' << r.surface.cp[k] << ','
          << r.surface.vt[k] << '\n';
    SEGWAVE_REQUIRE(csv.good(), "error writing " << (dir / "surface.csv").string());
  }
  if (!opt.no_vtk) {
    const grid::Linking& L = og.linking;
    std::vector<postprocess::FieldBlock> blocks;
    for (int s = 0; s < L.n_segments(); ++s) {
      postprocess::FieldBlock b;
      b.name = "segment " + std::to_string(s + 1);
      b.ni = L.il(s), b.nj = L.jl(s);
      auto& phi = b.scalars["phi"];
      auto& cp = b.scalars["cp"];
      auto& vel = b.vectors["velocity"];
      std::vector<std::vector<double>> jumps;
      if (c.has_cut) jumps = {std::vector<double>(solver.laplace().cut_points(0).size(), r.jump)};
      for (int jj = 0; jj < b.nj; ++jj)
        for (int ii = 0; ii < b.ni; ++ii) {
          const int g = L.global(s, ii, jj);
          b.x.push_back(og.xy.x[g]), b.y.push_back(og.xy.y[g]);
          phi.push_back(flow::local_value(solver.laplace(), r.phi, jumps, s, ii, jj));
          cp.push_back(r.cp[g]);
          vel[0].push_back(r.velocity.x[g]), vel[1].push_back(r.velocity.y[g]);
        }
      blocks.push_back(std::move(b));
    }
    postprocess::write_field_vtm(dir, "flow", blocks);
  }
  out << "wrote " << (dir / "summary.json").string() << ", " << (dir / "surface.csv").string()
      << (opt.no_vtk ? "" : ", " + (dir / "flow.vtm").string()) << "\n";
  return 0;
}

}  // namespace

Subcommand add_run_command(CLI::App& parent) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = parent.add_subcommand(
      "run",
      "Run a steady potential-flow case (no free surface): O-grid about a body, side conditions,\n"
      "wake cut and Kutta condition (keywords in docs/flow.md).\n"
      "  segwave run cases/naca0012_steady/input.toml --out dir\n"
      "Writes summary.json (lift_coefficient, drag_coefficient, circulation, unknowns, solve_seconds, ...),\n"
      "surface.csv (x, y, s, cp, vt on the body) and flow.vtm (phi, cp, velocity).");
  sub->add_option("case", opt->input, "TOML case file")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_flag("--no-vtk", opt->no_vtk, "skip the VTK field output");
  return {sub, [opt](std::ostream& out, std::ostream& err) { return run_flow(*opt, out, err); }};
}

}  // namespace segwave::app
