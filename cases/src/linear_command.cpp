// segwave linear: the linear free-surface reference for a submerged body
// (docs/linear_reference.md): three panel levels, observed orders and error bars.
#include "linear_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/linear/panel_solver.hpp"
#include "segwave/postprocess/richardson.hpp"
#include "segwave/postprocess/wave_metrics.hpp"
#include "toml_input.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using linear::LinearSolution;
using linear::PanelMethod;
using linear::SurfaceModel;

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

// The value of a name that the reader has checked against the choices.
template <class E>
E value_of(const std::vector<std::pair<std::string, E>>& names, const std::string& name) {
  for (const auto& [n, v] : names)
    if (n == name) return v;
  throw Error("segwave linear: unknown name '" + name + "'");
}

// Every problem of the case (file:line: table.key = value: what) through the strict reader.
LinearCase read_case(const fs::path& file) {
  TomlDocument doc = TomlDocument::parse_file(file);
  TomlTable root = doc.root();
  LinearCase c;
  c.section.clear();
  auto body = root.table("body", true);
  if (body) {
    // Every key of [body] is allowed (listed in this order); those of the other section are
    // problems below.
    body->skip({"section", "digits", "chord", "alpha_deg", "radius", "depth"});
    body->require("section", c.section, {"naca", "circle"});
    const bool naca = c.section == "naca", circle = c.section == "circle";
    if (circle) {
      for (const char* key : {"digits", "chord", "alpha_deg"})
        if (body->has(key)) body->problem(key, "only for section = \"naca\"");
      body->require("radius", c.radius, Bounds::left_open(0, 1e6));
    } else if (naca) {
      if (body->has("radius")) body->problem("radius", "only for section = \"circle\"");
      body->require("digits", c.digits);
      body->require("chord", c.chord, Bounds::left_open(0, 1e6));
      body->read("alpha_deg", c.alpha_deg, Bounds::open(-45, 45));
    }
    body->require("depth", c.depth, Bounds::left_open(0, 1e6));
  }
  if (auto stream = root.table("stream", true)) {
    stream->require("speed", c.speed, Bounds::left_open(0, 1e3));
    stream->read("gravity", c.gravity, Bounds::left_open(0, 1e3));
    if (std::string surface; stream->read("surface", surface, {"kelvin", "unbounded", "rigid_lid", "zero_potential"}))
      c.surface = value_of(surface_names, surface);
  }
  if (auto panels = root.table("panels")) {
    if (panels->read("count", c.panels, IntBounds::closed(32, 4096)) && c.panels % 8 != 0)
      panels->problem("count", "must be a multiple of 8 (the levels are count/4, count/2, count)");
    if (std::string method; panels->read("method", method, {"linear_vortex", "source_vortex"}))
      c.method = value_of(method_names, method);
  }
  if (auto window = root.table("elevation")) {
    double x_from = 0.0, x_to = 0.0;
    int points = 0;
    if (window->read("x_from", x_from, Bounds::closed(-1e6, 1e6))) c.x_from = x_from;
    if (window->read("x_to", x_to, Bounds::closed(-1e6, 1e6))) c.x_to = x_to;
    if (window->read("points", points, IntBounds::closed(2, 100000))) c.points = points;
    if (c.x_from && c.x_to && !(*c.x_to > *c.x_from))
      window->problem("x_to", "must be greater than elevation.x_from = " + number(*c.x_from));
    if (c.surface == SurfaceModel::Unbounded)
      window->problem("an unbounded stream (stream.surface = \"unbounded\") has no surface");
  }
  // The geometry itself: a valid section, entirely below the still surface.
  if (doc.problems().empty() && body) {
    try {
      const linear::Body b = make_body(c, c.panels);
      double top = -1e300;
      for (const auto& p : b.nodes) top = std::max(top, p.y);
      if (c.surface != SurfaceModel::Unbounded && !(top < 0.0))
        body->problem("depth", "puts the body's top at y = " + number(top) +
                                   " (it must be below the still surface y = 0)");
    } catch (const Error& e) {
      body->problem(c.section == "naca" ? "digits" : "radius", e.what());
    }
  }
  doc.finish();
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

void check_linear_case(const fs::path& file) { read_case(file); }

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
