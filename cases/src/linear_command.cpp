// segwave linear: the linear free-surface reference for a submerged body
// (docs/linear_reference.md): three panel levels, observed orders and error bars.
#include "linear_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/linear/panel_solver.hpp"
#include "segwave/postprocess/richardson.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using linear::LinearSolution;
using linear::PanelMethod;
using linear::SurfaceModel;
constexpr double pi = std::numbers::pi;

struct LinearOptions {
  std::string input;
  std::string out;
};

struct LinearCase {
  std::string section = "naca";  // naca | circle
  std::string digits;
  double chord = 0.0, radius = 0.0, alpha_deg = 0.0, depth = 0.0;
  double speed = 0.0, gravity = 9.81;
  SurfaceModel surface = SurfaceModel::Kelvin;
  PanelMethod method = PanelMethod::LinearVortex;
  int panels = 256;  // the finest level; the coarser are panels / 2 and panels / 4
  std::optional<double> x_from, x_to;
  std::optional<int> points;
};

const std::vector<std::pair<std::string, SurfaceModel>> surface_names{{"kelvin", SurfaceModel::Kelvin},
                                                                       {"unbounded", SurfaceModel::Unbounded},
                                                                       {"rigid_lid", SurfaceModel::RigidLid},
                                                                       {"zero_potential", SurfaceModel::ZeroPotential}};
const std::vector<std::pair<std::string, PanelMethod>> method_names{{"linear_vortex", PanelMethod::LinearVortex},
                                                                     {"source_vortex", PanelMethod::SourceVortex}};

template <class E>
std::string name_of(const std::vector<std::pair<std::string, E>>& names, E value) {
  for (const auto& [n, v] : names)
    if (v == value) return n;
  return "?";
}

std::string number(double v);

// Strict reading: every problem (file:line: table.key: what) collected before failing.
class CaseReader {
 public:
  explicit CaseReader(fs::path file) : file_(std::move(file)) {}

  void problem(const toml::node* n, const std::string& msg) {
    std::string s = file_.string();
    if (n && n->source().begin.line > 0) s += ":" + std::to_string(n->source().begin.line);
    problems_.push_back(s + ": " + msg);
  }
  const std::vector<std::string>& problems() const { return problems_; }

  // The table `name` of the root (nullptr if absent: an error if required); its unknown keys
  // are errors.
  const toml::table* table(const toml::table& root, const std::string& name, bool required,
                           const std::vector<std::string>& known) {
    const toml::node* n = root.get(name);
    if (!n) {
      if (required) problem(nullptr, "missing table [" + name + "]");
      return nullptr;
    }
    const toml::table* t = n->as_table();
    if (!t) {
      problem(n, name + ": expected a table [" + name + "]");
      return nullptr;
    }
    for (const auto& [k, v] : *t)
      if (std::find(known.begin(), known.end(), std::string(k.str())) == known.end())
        problem(&v, name + "." + std::string(k.str()) + ": unknown key (known: " + join(known) + ")");
    return t;
  }

  template <class T>
  std::optional<T> value(const toml::table* t, const std::string& table_name, const std::string& key, bool required) {
    if (!t) return std::nullopt;
    const toml::node* n = t->get(key);
    if (!n) {
      if (required) problem(t, "[" + table_name + "]: missing key '" + key + "'");
      return std::nullopt;
    }
    if constexpr (std::is_same_v<T, double>) {
      const std::optional<double> v = n->is_integer() || n->is_floating_point() ? n->value<double>() : std::nullopt;
      if (v && std::isfinite(*v)) return v;
      problem(n, table_name + "." + key + (v ? ": " + number(*v) + " (need a finite number)" : ": expected a number"));
    } else if constexpr (std::is_same_v<T, int>) {
      const std::int64_t v = n->is_integer() ? *n->value<std::int64_t>() : 0;
      if (n->is_integer() && v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max())
        return static_cast<int>(v);
      problem(n, table_name + "." + key +
                     (n->is_integer() ? ": " + std::to_string(v) + " (does not fit an int)" : ": expected an integer"));
    } else {
      if (n->is_string()) return *n->value<std::string>();
      problem(n, table_name + "." + key + ": expected a string");
    }
    return std::nullopt;
  }

  template <class E>
  std::optional<E> choice(const toml::table* t, const std::string& table_name, const std::string& key,
                          const std::vector<std::pair<std::string, E>>& names) {
    const auto s = value<std::string>(t, table_name, key, false);
    if (!s) return std::nullopt;
    for (const auto& [n, v] : names)
      if (n == *s) return v;
    std::vector<std::string> all;
    for (const auto& [n, v] : names) all.push_back(n);
    problem(t->get(key), table_name + "." + key + ": '" + *s + "' (use " + join(all) + ")");
    return std::nullopt;
  }

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& k : v) s += (s.empty() ? "" : ", ") + k;
    return s;
  }
  fs::path file_;
  std::vector<std::string> problems_;
};

// A value as written in the case file (shortest round-trip form, not std::to_string's 6 decimals).
std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(15) << v;
  return s.str();
}

// The body at a panel count (the section placed at its depth).
linear::Body make_body(const LinearCase& c, int panels) {
  if (c.section == "circle") return linear::circle_body(c.radius, c.depth, panels);
  return linear::naca_body(c.digits, c.chord, c.alpha_deg, c.depth, panels);
}

LinearCase read_case(const fs::path& file) {
  CaseReader r(file);
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(file.string(), {file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                                     std::string(e.description())});
  }
  const std::vector<std::string> tables{"body", "stream", "panels", "elevation"};
  for (const auto& [k, v] : root)
    if (std::find(tables.begin(), tables.end(), std::string(k.str())) == tables.end())
      r.problem(&v, "unknown table or key '" + std::string(k.str()) + "' (known: body, stream, panels, elevation)");
  LinearCase c;
  const toml::table* body = r.table(root, "body", true, {"section", "digits", "chord", "alpha_deg", "radius", "depth"});
  const toml::table* stream = r.table(root, "stream", true, {"speed", "gravity", "surface"});
  const toml::table* panels = r.table(root, "panels", false, {"count", "method"});
  const toml::table* window = r.table(root, "elevation", false, {"x_from", "x_to", "points"});
  if (body) {
    if (auto v = r.value<std::string>(body, "body", "section", true)) {
      c.section = *v;
      if (c.section != "naca" && c.section != "circle") {
        r.problem(body->get("section"), "body.section: '" + c.section + "' (use naca or circle)");
        c.section.clear();
      }
    } else {
      c.section.clear();
    }
    const bool naca = c.section == "naca", circle = c.section == "circle";
    for (const char* key : {"digits", "chord", "alpha_deg"})
      if (circle && body->contains(key))
        r.problem(body->get(key), std::string("body.") + key + ": only for section = \"naca\"");
    if (naca && body->contains("radius")) r.problem(body->get("radius"), "body.radius: only for section = \"circle\"");
    if (auto v = r.value<std::string>(body, "body", "digits", naca)) c.digits = *v;
    if (auto v = r.value<double>(body, "body", "chord", naca)) {
      c.chord = *v;
      if (!(c.chord > 0.0)) r.problem(body->get("chord"), "body.chord: " + number(c.chord) + " (need > 0)");
    }
    if (auto v = r.value<double>(body, "body", "alpha_deg", false)) {
      c.alpha_deg = *v;
      if (!(std::abs(c.alpha_deg) < 45.0))
        r.problem(body->get("alpha_deg"), "body.alpha_deg: " + number(c.alpha_deg) + " (need |alpha| < 45)");
    }
    if (auto v = r.value<double>(body, "body", "radius", circle)) {
      c.radius = *v;
      if (!(c.radius > 0.0)) r.problem(body->get("radius"), "body.radius: " + number(c.radius) + " (need > 0)");
    }
    if (auto v = r.value<double>(body, "body", "depth", true)) c.depth = *v;
  }
  if (stream) {
    if (auto v = r.value<double>(stream, "stream", "speed", true)) {
      c.speed = *v;
      if (!(c.speed > 0.0)) r.problem(stream->get("speed"), "stream.speed: " + number(c.speed) + " (need > 0)");
    }
    if (auto v = r.value<double>(stream, "stream", "gravity", false)) {
      c.gravity = *v;
      if (!(c.gravity > 0.0)) r.problem(stream->get("gravity"), "stream.gravity: " + number(c.gravity) + " (need > 0)");
    }
    if (auto v = r.choice(stream, "stream", "surface", surface_names)) c.surface = *v;
  }
  if (panels) {
    if (auto v = r.value<int>(panels, "panels", "count", false)) {
      c.panels = *v;
      if (c.panels < 32 || c.panels % 8 != 0 || c.panels > 4096)
        r.problem(panels->get("count"), "panels.count: " + std::to_string(c.panels) +
                                            " (need a multiple of 8 from 32 to 4096: the levels are count/4, count/2, count)");
    }
    if (auto v = r.choice(panels, "panels", "method", method_names)) c.method = *v;
  }
  if (window) {
    c.x_from = r.value<double>(window, "elevation", "x_from", false);
    c.x_to = r.value<double>(window, "elevation", "x_to", false);
    c.points = r.value<int>(window, "elevation", "points", false);
    if (c.x_from && c.x_to && !(*c.x_to > *c.x_from))
      r.problem(window->get("x_to"), "elevation.x_to: " + number(*c.x_to) + " (need > x_from = " + number(*c.x_from) +
                                         ")");
    if (c.points && (*c.points < 2 || *c.points > 100000))
      r.problem(window->get("points"), "elevation.points: " + std::to_string(*c.points) + " (need 2 to 100000)");
    if (c.surface == SurfaceModel::Unbounded)
      r.problem(window, "[elevation]: an unbounded stream (stream.surface = \"unbounded\") has no surface");
  }
  // The geometry itself: a valid section, entirely below the still surface.
  if (r.problems().empty()) {
    try {
      const linear::Body b = make_body(c, c.panels);
      double top = -1e300;
      for (const auto& p : b.nodes) top = std::max(top, p.y);
      if (c.surface != SurfaceModel::Unbounded && !(top < 0.0))
        r.problem(body->get("depth"), "body.depth: " + number(c.depth) + " puts the body's top at y = " + number(top) +
                                          " (it must be below the still surface y = 0)");
    } catch (const Error& e) {
      r.problem(body->get(c.section == "naca" ? "digits" : "radius"), std::string("body: ") + e.what());
    }
  }
  if (!r.problems().empty()) throw InputError(file.string(), r.problems());
  return c;
}

// One quantity on the three levels: the finest value, the levels, observed order, the
// Richardson-extrapolated value and the fine-level GCI.
nlohmann::json converged(const std::vector<double>& levels, double formal_order) {
  const auto r = postprocess::richardson(levels[0], levels[1], levels[2], 2.0, formal_order);
  nlohmann::json j;
  j["value"] = levels[2];
  j["levels"] = levels;
  j["converging"] = r.converging;
  j["observed_order"] = r.order;
  j["extrapolated"] = r.extrapolated;
  j["error_bar"] = r.error_bar;
  return j;
}

std::vector<double> levels_of(const std::vector<LinearSolution>& s, double (*get)(const LinearSolution&)) {
  std::vector<double> v;
  for (const auto& x : s) v.push_back(get(x));
  return v;
}

int run_linear(const LinearOptions& opt, std::ostream& out) {
  const LinearCase c = read_case(opt.input);
  const linear::Stream stream{c.speed, c.gravity, c.surface};
  const bool kelvin = c.surface == SurfaceModel::Kelvin;
  const bool lifting = c.section == "naca";
  const double length = lifting ? c.chord : 2.0 * c.radius;
  const std::vector<int> counts{c.panels / 4, c.panels / 2, c.panels};
  std::vector<LinearSolution> levels, zero_incidence;
  for (const int n : counts) levels.push_back(linear::solve_linear(make_body(c, n), stream, c.method));
  const bool lift_part = kelvin && lifting && c.alpha_deg != 0.0;
  if (lift_part) {
    LinearCase c0 = c;
    c0.alpha_deg = 0.0;
    for (const int n : counts) zero_incidence.push_back(linear::solve_linear(make_body(c0, n), stream, c.method));
  }
  const LinearSolution& fine = levels.back();
  const double formal = c.method == PanelMethod::LinearVortex ? 2.0 : 1.0;

  nlohmann::json j;
  j["input"] = opt.input;
  j["body"] = {{"section", c.section}, {"depth", c.depth}, {"reference_length", length}};
  if (lifting) j["body"].update({{"digits", c.digits}, {"chord", c.chord}, {"alpha_deg", c.alpha_deg}});
  else j["body"]["radius"] = c.radius;
  j["stream"] = {{"speed", c.speed}, {"gravity", c.gravity}, {"surface", name_of(surface_names, c.surface)},
                 {"froude_length", c.speed / std::sqrt(c.gravity * length)},
                 {"froude_depth", c.speed / std::sqrt(c.gravity * c.depth)}};
  if (kelvin) j["stream"].update({{"k0", stream.k0()}, {"k0_depth", stream.k0() * c.depth}, {"wavelength", fine.wavelength}});
  j["panels"] = {{"method", name_of(method_names, c.method)}, {"levels", counts}, {"formal_order", formal}};
  nlohmann::json& res = j["results"];
  const double q = 0.5 * c.speed * c.speed * length;
  res["lift_coefficient"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.lift_coefficient; }), formal);
  res["circulation_lift_coefficient"] =
      converged(levels_of(levels, [](const LinearSolution& s) { return s.circulation_lift_coefficient; }), formal);
  res["circulation"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.circulation; }), formal);
  res["force_x"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.force_x; }), formal);
  res["force_y"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.force_y; }), formal);
  res["drag_coefficient"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.drag_coefficient; }), formal);
  if (kelvin) {
    res["amplitude"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.amplitude; }), formal);
    res["wave_resistance"] = converged(levels_of(levels, [](const LinearSolution& s) { return s.wave_resistance; }), formal);
    std::vector<double> cw;
    for (const auto& s : levels) cw.push_back(s.wave_resistance / q);
    res["wave_resistance_coefficient"] = converged(cw, formal);
    res["train_phase"] = std::arg(fine.kochin);
    if (lift_part) {
      std::vector<double> a0, al, per_degree;
      for (std::size_t k = 0; k < levels.size(); ++k) {
        a0.push_back(zero_incidence[k].amplitude);
        al.push_back(2.0 * std::abs(levels[k].kochin - zero_incidence[k].kochin) / c.speed);
        per_degree.push_back(al.back() / std::abs(c.alpha_deg));
      }
      res["zero_incidence_amplitude"] = converged(a0, formal);
      res["lift_part_amplitude"] = converged(al, formal);
      res["lift_part_amplitude_per_degree"] = converged(per_degree, formal);
    }
  }
  j["units"] = "SI; force_x, force_y, wave_resistance per unit span and density (m^3/s^2); circulation counter-clockwise "
               "(m^2/s); coefficients on U^2 L / 2 with L the reference length; amplitude of the train far downstream, "
               "eta -> amplitude cos(k0 x - train_phase); error_bar: the fine level's grid convergence index (Roache)";

  // eta(x) on the finest level, and the train figures downstream of the body.
  std::vector<double> xs, eta;
  if (c.surface != SurfaceModel::Unbounded) {
    const double lambda = kelvin ? fine.wavelength : 0.0;
    const double x_from = c.x_from.value_or(kelvin ? -(2.0 * lambda + length) : -10.0 * length);
    const double x_to = c.x_to.value_or(kelvin ? 6.0 * lambda + length : 10.0 * length);
    const int points = c.points.value_or(
        kelvin ? std::min(20001, static_cast<int>(std::lround((x_to - x_from) / (lambda / 40.0))) + 1) : 801);
    for (int k = 0; k < points; ++k) xs.push_back(x_from + (x_to - x_from) * k / std::max(1, points - 1));
    eta = linear::surface_elevation(fine, xs);
    if (kelvin) {
      try {
        // From the body's middle (x = 0) downstream, as the time-domain cases measure.
        const auto m = postprocess::wave_metrics(xs, eta, 0.0, 1e-6 * fine.amplitude);
        j["profile"] = {{"from_x", 0.0}, {"wavelength_zero_crossings", m.wavelength},
                        {"first_trough_x", m.first_trough_x}, {"first_trough", m.first_trough},
                        {"first_crest_x", m.first_crest_x}, {"first_crest", m.first_crest}};
      } catch (const Error& e) {
        j["profile"] = {{"error", std::string("no train figures in the window: ") + e.what()}};
      }
    }
  }
  for (const double v : eta)
    if (!std::isfinite(v)) throw NumericalError("segwave linear: non-finite elevation");

  const fs::path dir(opt.out);
  fs::create_directories(dir);
  {
    AtomicFile file(dir / "summary.json");
    std::ostream& f = file.stream();
    f << j.dump(2) << "\n";
    file.commit();
  }
  {
    AtomicFile file(dir / "body.csv");
    std::ostream& f = file.stream();
    f << "x,y,s,vt,cp\n" << std::setprecision(12);
    const auto& sf = fine.surface;
    for (std::size_t k = 0; k < sf.midpoints.size(); ++k)
      f << sf.midpoints[k].x << ',' << sf.midpoints[k].y << ',' << sf.arclength[k] << ',' << sf.tangential_velocity[k]
        << ',' << sf.cp[k] << '\n';
    file.commit();
  }
  if (!xs.empty()) {
    AtomicFile file(dir / "eta.csv");
    std::ostream& f = file.stream();
    f << "x,eta,eta_train\n" << std::setprecision(12);
    for (std::size_t k = 0; k < xs.size(); ++k) f << xs[k] << ',' << eta[k] << ',' << linear::train_elevation(fine, xs[k]) << '\n';
    file.commit();
  }
  out << std::setprecision(6) << "panels " << counts[0] << ", " << counts[1] << ", " << counts[2] << " ("
      << name_of(method_names, c.method) << "): lift coefficient " << fine.lift_coefficient << " (Kutta-Joukowski "
      << fine.circulation_lift_coefficient << "), circulation " << fine.circulation << "\n";
  if (kelvin)
    out << "train amplitude " << fine.amplitude << " m, wavelength " << fine.wavelength << " m, wave resistance R/rho "
        << fine.wave_resistance << " m^3/s^2 (pressure " << fine.force_x << ")\n";
  out << "wrote " << (dir / "summary.json").string() << ", " << (dir / "body.csv").string()
      << (xs.empty() ? "" : ", " + (dir / "eta.csv").string()) << "\n";
  return 0;
}

}  // namespace

Subcommand add_linear_command(CLI::App& parent) {
  auto opt = std::make_shared<LinearOptions>();
  CLI::App* sub = parent.add_subcommand(
      "linear",
      "Linear free-surface reference: steady flow past a submerged NACA section or circle under the\n"
      "linearised free surface (panels with the Kelvin Green function, Kutta condition;\n"
      "docs/linear_reference.md).\n"
      "  segwave linear cases/linear_reference/duncan_naca0012.toml --out dir\n"
      "Solves on count/4, count/2 and count panels and writes summary.json (lift, circulation, train\n"
      "amplitude, wave resistance with observed orders and error bars), eta.csv and body.csv.");
  sub->add_option("case", opt->input, "TOML case file")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory")->required();
  return {sub, [opt](std::ostream& out, std::ostream&) { return run_linear(*opt, out); }};
}

}  // namespace segwave::app
