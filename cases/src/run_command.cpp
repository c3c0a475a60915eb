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

#include "grid_input.hpp"
#include "case_overrides.hpp"
#include "segment_blocks.hpp"
#include "side_roles.hpp"
#include "toml_input.hpp"
#include "segwave/core/atomic_file.hpp"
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
  std::vector<std::string> overrides;  ///< --set key=value, in order
  double progress_every = 1.0;         ///< free-surface cases: seconds between progress lines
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
  /// The sides by role: [grid.roles] of a general grid (checked against it once read), the
  /// O-grid's body (segment 1 south) and wake cut (segment 1 east).
  SideRoles roles;
};

// `role = "name"` (or a list of role names and [segment, "side"] pairs) in place of
// segment and side: the sides it names, or empty when absent or wrong (reported).
std::vector<grid::SideRef> role_sides(TomlTable& t, const FlowCase& c, std::initializer_list<std::string_view> instead) {
  std::vector<grid::SideRef> sides;
  if (!t.has("role")) return sides;
  for (std::string_view k : instead)
    if (t.has(k)) t.problem(k, "not with role (the role names the sides)");
  if (t.read("role", sides, 0, c.roles) && sides.empty()) t.problem("role", "names no sides");
  return sides;
}

// [body] of a general grid: the first body side and its continuations.
void read_general_body(TomlTable& t, FlowCase& c) {
  int segment = 1;
  t.read("segment", segment, IntBounds::at_least(1));
  c.body = {segment - 1, Side::South};
  t.read("side", c.body.side);
  t.read("continue", c.body_more);
  if (const auto sides = role_sides(t, c, {"segment", "side", "continue"}); !sides.empty()) {
    c.body = sides.front();
    c.body_more.assign(sides.begin() + 1, sides.end());
  }
  t.read("chord", c.chord, Bounds::left_open(0, 1e6));
  t.read("sharp_trailing_edge", c.sharp);
}

// [body] of the O-grid: the section and its points.
void read_section(TomlTable& t, FlowCase& c) {
  t.read("section", c.section, {"naca", "joukowski", "karman_trefftz", "circle"});
  t.read("digits", c.digits);
  if (t.read("sharp_trailing_edge", c.sharp) && c.section == "naca" && !c.sharp)
    t.problem("sharp_trailing_edge", "an O-grid with a Kutta condition needs a closed (sharp) section");
  t.read("chord", c.chord, Bounds::left_open(0, 1e6));
  t.read("alpha_deg", c.alpha_deg, Bounds::open(-90, 90));
  t.read("eps", c.eps, Bounds::closed(-1e3, 1e3));
  t.read("delta", c.delta, Bounds::closed(-1e3, 1e3));
  t.read("tau_deg", c.tau_deg, Bounds::right_open(0, 180));
  t.read("radius", c.radius, Bounds::left_open(0, 1e6));
  t.read("points", c.points, IntBounds::closed(16, 1 << 20));
}

// A [[boundary]] table: the condition of one side (segment, side) or of every side of a
// role (role).
void read_boundary(TomlTable& t, bool general, FlowCase& c) {
  BoundaryEntry e;
  e.line = t.line();
  int segment = 1;
  std::string condition;
  const bool by_role = t.has("role");
  const std::vector<grid::SideRef> sides = role_sides(t, c, {"segment", "side"});
  if (!by_role) t.read("segment", segment, IntBounds::at_least(1));
  const bool has_side = !by_role && t.require("side", e.side.side);
  t.require("condition", condition, {"body", "wall", "flux", "potential", "vortex"});
  t.read("value", e.bc.value, Bounds::any());
  e.side.segment = segment - 1;
  if (!general && segment != 1) t.problem("segment", "the O-grid has one segment (1)");
  if (!general && has_side && e.side.side != Side::South && e.side.side != Side::North)
    t.problem("side", "the O-grid's fixed sides are south and north");
  if (!has_side && sides.empty()) return;
  // A side that was read counts as given, also when its condition is wrong (reported).
  using Kind = flow::SideCondition::Kind;
  e.bc.kind = condition == "body" ? Kind::Body
              : condition == "wall" ? Kind::Wall
              : condition == "flux" ? Kind::Flux
              : condition == "potential" ? Kind::Potential
                                         : Kind::Vortex;
  for (const grid::SideRef& side : by_role ? sides : std::vector<grid::SideRef>{e.side}) {
    e.side = side;
    for (const auto& o : c.boundaries)
      if (o.side == e.side)
        t.problem(by_role ? "role" : "side", "segment " + std::to_string(side.segment + 1) + " side " +
                                                 std::string(grid::side_name(side.side)) + " is given twice (also line " +
                                                 std::to_string(o.line) + ")");
    c.boundaries.push_back(e);
  }
}

void read_wake(TomlTable& t, bool general, FlowCase& c) {
  int segment = 1;
  t.read("segment", segment, IntBounds::at_least(1));
  c.cut = {segment - 1, Side::East};
  const bool side_ok = t.read("side", c.cut.side) || !t.has("side");
  const std::vector<grid::SideRef> sides = role_sides(t, c, {"segment", "side", "continue"});
  if (!sides.empty()) {
    c.cut = sides.front();
    c.cut_more.assign(sides.begin() + 1, sides.end());
    segment = c.cut.segment + 1;
  }
  t.read("kutta", c.kutta);
  t.read("circulation", c.circulation, Bounds::closed(-1e6, 1e6));
  c.vortex_centre_given = t.read("vortex_centre", c.vortex_centre, Bounds::closed(-1e6, 1e6));
  if ((t.read("continue", c.cut_more) || !sides.empty()) && !general && !c.cut_more.empty())
    t.problem("continue", "only with a [grid] file");
  if (!side_ok) return;
  if (!general && (segment != 1 || (c.cut.side != Side::East && c.cut.side != Side::West)))
    t.problem("the cut of the O-grid is the matched connection segment 1, side east (or west)");
  else
    c.has_cut = true;
  if (c.kutta && !c.has_body) t.problem("kutta", "the Kutta condition needs a [body]");
}

FlowCase read_case(const CaseInput& input) {
  const fs::path& file = input.file;
  TomlDocument doc = case_document(input);
  TomlTable root = doc.root();
  FlowCase c;
  c.roles.origin = "the O-grid";
  c.roles.sides["body"] = {{0, Side::South}};
  c.roles.sides["wake"] = {{0, Side::East}};
  if (auto t = root.table("stream"))
    if (t->read("speed", c.U, Bounds::closed(-1e3, 1e3)) && c.U == 0.0) t->problem("speed", "must not be 0");
  auto grid_t = root.table("grid");
  const bool general = grid_t && grid_t->has("file");
  if (grid_t && general) {
    std::string grid_file;
    if (grid_t->read("file", grid_file)) c.grid_file = (file.parent_path() / grid_file).string();
    auto rt = grid_t->table("roles");
    c.roles = rt ? read_side_roles(*rt, grid::GridSpec{}) : SideRoles{};
  } else if (grid_t) {
    grid_t->read("far_radius", c.far_radius, Bounds::left_open(1, 1e6));
    grid_t->read("radial_points", c.radial_points, IntBounds::closed(5, 1 << 20));
    grid_t->read("generated_ratio", c.generated_ratio, Bounds::left_open(0, 1e3));
  }
  if (auto t = root.table("body", !general)) {
    if (general) read_general_body(*t, c);
    else read_section(*t, c);
  } else if (general) {
    c.has_body = false;
  }
  for (TomlTable t : root.tables("boundary")) read_boundary(t, general, c);
  if (!general)
    for (Side s : {Side::South, Side::North}) {
      bool given = false;
      for (const auto& e : c.boundaries) given |= e.side.side == s;
      if (!given)
        root.problem("no [[boundary]] for segment 1 side " + std::string(grid::side_name(s)) +
                     " (every fixed side needs an explicit condition)");
    }
  if (auto t = root.table("wake")) read_wake(*t, general, c);
  else c.kutta = false;
  doc.finish();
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
  for (const auto& [role, sides] : c.roles.sides)
    for (const auto& ref : sides)
      if (!exists(ref) || fixed(ref) != (role != "wake"))
        problems.push_back(source + ": grid.roles." + role + ": " + label(ref) + " is not a " +
                           (role == "wake" ? "matched" : "fixed") + " side of the grid");
  if (!problems.empty()) throw InputError(source, problems);
}

// `segwave run` on a steady case, in the shape of deal.II's step programs: setup (the case,
// the grid, the flow problem), solve, output (summary, body surface, fields).
class SteadyRun {
 public:
  SteadyRun(const RunOptions& opt, std::ostream& out) : opt_(opt), out_(out), c_(read_case({opt.input, opt.overrides})) {}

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
    const grid::OGrid o = grid::make_o_grid(body, centre_, c_.far_radius * chord_, c_.radial_points,
                                              grid::OGridAnnulus::Generated, c_.generated_ratio);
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
    write_file_atomically(dir / "summary.json", [&](std::ostream& f) { f << summary().dump(2) << "\n"; });
    const flow::SteadyResult& r = result_;
    if (c_.has_body) {
      AtomicFile file(dir / "surface.csv");
      std::ostream& csv = file.stream();
      csv << "x,y,s,cp,vt\n" << std::setprecision(10);
      for (std::size_t k = 0; k < r.surface.points.size(); ++k)
        csv << r.surface.x[k] << ',' << r.surface.y[k] << ',' << r.surface.s[k] << ',' << r.surface.cp[k] << ','
            << r.surface.vt[k] << '\n';
      file.commit();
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
    add_point_kinds(blocks, L);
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

void check_steady_case(const fs::path& file) {
  const FlowCase c = read_case({file, {}});
  if (!c.grid_file.empty()) check_against_grid(c, read_grid_input(c.grid_file), file.string());
}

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
  sub->add_option("--progress-every", opt->progress_every,
                  "free-surface cases: seconds between progress lines on standard error (default 1; 0: every step)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--set", opt->overrides,
                  "override a case key, checked as in the file: --set free_surface.speed=0.9 (repeatable;\n"
                  "strings in TOML quotes: --set 'grid.input=\"fine.toml\"'); the effective case goes to DIR/case.toml")
      ->take_all()
      ->allow_extra_args(false);
  return {sub, [opt](std::ostream& out, std::ostream& err) {
            const CaseInput input{opt->input, opt->overrides};
            const fs::path dir(opt->out);
            // The effective case goes beside the outputs; a run that stops before it has a
            // checkpoint (a refused checkpoint, too many steps, a failed steady solve) leaves
            // nothing of its own.
            const bool had_case = fs::exists(dir / "case.toml");
            const auto recorded = [&](auto&& body) {
              record_effective_case(input, dir, out);
              try {
                return body();
              } catch (...) {
                if (!had_case && !fs::exists(dir / "checkpoint.txt")) fs::remove(dir / "case.toml");
                throw;
              }
            };
            // Cases with a [free_surface] table are time-dependent (docs/free_surface.md).
            if (is_free_surface_case(opt->input)) {
              FreeSurfaceCase c = read_free_surface_case(input);
              return recorded([&] { return run_free_surface_case(std::move(c), opt->out, opt->resume, out, err, opt->progress_every); });
            }
            if (!opt->resume.empty())
              throw InputError(opt->input, {opt->input + ": --resume " + opt->resume +
                                            ": a steady case (no [free_surface] table) has no checkpoint to continue from"});
            SteadyRun run(*opt, out);
            return recorded([&] { return run.run(); });
          }};
}

}  // namespace segwave::app
