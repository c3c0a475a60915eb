#include "free_surface_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "grid_input.hpp"
#include "segment_blocks.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/plot.hpp"
#include "segwave/postprocess/vtk.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;

std::string where(const fs::path& file, const toml::node* n) {
  std::string s = file.string();
  if (n && n->source().begin.line > 0) s += ":" + std::to_string(n->source().begin.line);
  return s;
}

std::optional<grid::Side> side_named(const std::string& name) {
  for (grid::Side s : grid::all_sides) {
    std::string n(grid::side_name(s));
    for (char& ch : n) ch = static_cast<char>(std::tolower(ch));
    if (n == name) return s;
  }
  return std::nullopt;
}

// [[segment, "side"], ...], segments numbered from 1 in the file.
std::vector<grid::SideRef> sides_from(const toml::node* node, const std::string& key, const fs::path& file,
                                      std::vector<std::string>& problems) {
  std::vector<grid::SideRef> out;
  if (!node) return out;
  const toml::array* a = node->as_array();
  if (!a) {
    problems.push_back(where(file, node) + ": " + key + " must be a list of [segment, \"side\"] pairs");
    return out;
  }
  for (const toml::node& e : *a) {
    const toml::array* p = e.as_array();
    std::optional<int64_t> seg = p && p->size() == 2 ? (*p)[0].value<int64_t>() : std::nullopt;
    std::optional<std::string> side = p && p->size() == 2 ? (*p)[1].value<std::string>() : std::nullopt;
    std::optional<grid::Side> sd = side ? side_named(*side) : std::nullopt;
    if (!seg || !sd) {
      problems.push_back(where(file, &e) + ": " + key + ": each entry is [segment, \"east\"|\"north\"|\"west\"|\"south\"]");
      continue;
    }
    out.push_back({static_cast<int>(*seg) - 1, *sd});
  }
  return out;
}

void write_csv_header(std::ofstream& f, const char* header) {
  f << header << '\n' << std::setprecision(12);
}

std::vector<postprocess::StructuredBlock> field_blocks(const coupling::FlowSurfaceSolver& solver) {
  const std::vector<double>& phi = solver.potential().phi;
  return segment_blocks(solver.grid().linking(), solver.grid().coordinates(), "phi",
                        [&phi](int g) { return g >= 0 && !phi.empty() ? phi[g] : 0.0; });
}

// The final profile against the measured one (Duncan 1983): wave figures of both, the
// shift that aligns the first troughs, the differences; and the comparison PNG.
nlohmann::json duncan_comparison(const FreeSurfaceCase& c, const coupling::FreeSurfaceState& s, const fs::path& dir) {
  std::vector<double> xm, em;
  std::ifstream in(c.data_file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double a = 0, b = 0;
    if (ls >> a >> b) xm.push_back(a * c.data_unit), em.push_back(b * c.data_unit);
  }
  nlohmann::json j;
  j["data"] = c.data_file.filename().string();
  try {
    const auto m = postprocess::wave_metrics(xm, em);
    // The computed train inside the window: behind the bow of the foil, ahead of the beach
    // (the damping zone changes the waves' length and height).
    std::vector<double> xs, es;
    for (std::size_t a = 0; a < s.x.size(); ++a)
      if (s.x[a] >= c.window_begin && s.x[a] <= c.window_end) xs.push_back(s.x[a]), es.push_back(s.eta[a]);
    const auto k = postprocess::wave_metrics(xs, es);
    const auto cmp = postprocess::compare_profiles(xs, es, xm, em);
    j["measured"] = {{"wavelength", m.wavelength}, {"first_trough", m.first_trough}, {"first_crest", m.first_crest},
                     {"first_trough_x", m.first_trough_x}};
    j["computed"] = {{"wavelength", k.wavelength}, {"first_trough", k.first_trough}, {"first_crest", k.first_crest},
                     {"first_trough_x", k.first_trough_x}, {"first_crest_x", k.first_crest_x}};
    j["relative_difference"] = {{"wavelength", k.wavelength / m.wavelength - 1},
                                {"first_trough", k.first_trough / m.first_trough - 1},
                                {"first_crest", k.first_crest / m.first_crest - 1}};
    j["phase_alignment"] = "measured x = computed x + shift (first troughs coincide)";
    j["shift"] = cmp.shift;
    j["rms_difference"] = cmp.rms_difference;
    j["max_difference"] = cmp.max_difference;
    j["compared_points"] = cmp.n_points;
    std::ofstream f(dir / "duncan_profile.csv");
    f << "x_shifted,eta\n" << std::setprecision(10);
    for (std::size_t a = 0; a < s.x.size(); ++a) f << s.x[a] + cmp.shift << ',' << s.eta[a] << '\n';
  } catch (const Error& e) {
    j["error"] = std::string("no comparison: ") + e.what();
  }
  return j;
}

}  // namespace

bool is_free_surface_case(const fs::path& file) {
  if (file.extension() != ".toml") return false;
  try {
    const toml::table t = toml::parse_file(file.string());
    return t.contains("free_surface");
  } catch (const toml::parse_error&) {
    return false;
  }
}

FreeSurfaceCase read_free_surface_case(const fs::path& file) {
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(file.string(), {file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                                     std::string(e.description())});
  }
  std::vector<std::string> problems;
  FreeSurfaceCase c;
  c.file = file;
  const toml::table* fsurf = t["free_surface"].as_table();
  const toml::table* gt = t["grid"].as_table();
  if (!gt) problems.push_back(file.string() + ": missing [grid] table (input, surface, body)");
  if (!fsurf) problems.push_back(file.string() + ": missing [free_surface] table");
  if (gt) {
    const auto input = (*gt)["input"].value<std::string>();
    if (!input) {
      problems.push_back(where(file, gt) + ": [grid] needs input = \"<deck or grid .toml>\"");
    } else {
      try {
        c.spec = read_grid_input(file.parent_path() / *input);
      } catch (const InputError& e) {
        for (const auto& p : e.problems()) problems.push_back(p);
      } catch (const Error& e) {
        problems.push_back(where(file, gt) + ": " + e.what());
      }
    }
    c.flow.surface = sides_from(gt->get("surface"), "surface", file, problems);
    c.flow.body.sides = sides_from(gt->get("body"), "body", file, problems);
    c.flow.body.cut = sides_from(gt->get("wake"), "wake", file, problems);
    c.flow.body.sharp_trailing_edge = (*gt)["sharp_trailing_edge"].value_or(!c.flow.body.cut.empty());
    if (c.flow.surface.empty()) problems.push_back(where(file, gt) + ": [grid] surface lists no sides");
    c.flow.generation.tolerance = (*gt)["tolerance"].value_or(1e-7);
    c.flow.generation.max_iterations = static_cast<int>((*gt)["max_iterations"].value_or(int64_t{100}));
  }
  if (fsurf) {
    c.parameters.gravity = (*fsurf)["gravity"].value_or(9.81);
    c.speed = (*fsurf)["speed"].value_or(0.0);
    c.ramp = (*fsurf)["ramp"].value_or(0.0);
    c.amplitude = (*fsurf)["amplitude"].value_or(0.0);
    c.wavenumber = (*fsurf)["wavenumber"].value_or(0.0);
    c.end_time = (*fsurf)["end_time"].value_or(1.0);
    c.dt = (*fsurf)["dt"].value_or(0.0);
    c.courant = (*fsurf)["courant"].value_or(0.5);
    c.output_every = static_cast<int>((*fsurf)["output_every"].value_or(int64_t{10}));
    c.checkpoint_every = static_cast<int>((*fsurf)["checkpoint_every"].value_or(int64_t{100}));
    c.parameters.filter_every = static_cast<int>((*fsurf)["filter_every"].value_or(int64_t{0}));
    c.parameters.filter_points = static_cast<int>((*fsurf)["filter_points"].value_or(int64_t{5}));
    if (c.parameters.filter_points != 5 && c.parameters.filter_points != 7)
      problems.push_back(where(file, fsurf) + ": filter_points = " + std::to_string(c.parameters.filter_points) +
                         ": the smoothing filter has 5 or 7 points");
    c.parameters.max_slope = (*fsurf)["max_slope"].value_or(0.6);
    if (const toml::table* body = t["body"].as_table()) {
      c.chord = (*body)["chord"].value_or(1.0);
      if (!(c.chord > 0)) problems.push_back(where(file, body) + ": [body] chord must be positive");
    }
    if (!(c.parameters.gravity > 0)) problems.push_back(where(file, fsurf) + ": gravity must be positive");
    if (!(c.end_time > 0)) problems.push_back(where(file, fsurf) + ": end_time must be positive");
    if (c.dt < 0) problems.push_back(where(file, fsurf) + ": dt = " + std::to_string(c.dt) + " must be >= 0");
    if (c.output_every < 1 || c.checkpoint_every < 1)
      problems.push_back(where(file, fsurf) + ": output_every and checkpoint_every must be >= 1");
    if (const toml::array* beaches = t["beach"].as_array())
      for (const toml::node& n : *beaches) {
        const toml::table* b = n.as_table();
        const auto s = b ? (*b)["start"].value<double>() : std::nullopt;
        const auto e = b ? (*b)["end"].value<double>() : std::nullopt;
        const auto k = b ? (*b)["strength"].value<double>() : std::nullopt;
        if (!s || !e || !k || *s == *e || *k < 0) {
          problems.push_back(where(file, &n) + ": [[beach]] needs start != end and strength >= 0 (1/s)");
          continue;
        }
        const std::string to = (*b)["potential"].value_or(std::string("mean"));
        if (to != "mean" && to != "zero") {
          problems.push_back(where(file, &n) + ": [[beach]] potential = \"" + to + "\": use \"mean\" or \"zero\"");
          continue;
        }
        c.parameters.beaches.push_back({*s, *e, *k, to == "mean"});
      }
    if (const toml::table* ref = t["reference"].as_table()) {
      const std::string kind = (*ref)["kind"].value_or(std::string());
      const auto depth = (*ref)["depth"].value<double>();
      const toml::array* win = (*ref)["window"].as_array();
      const auto radius = (*ref)["radius"].value<double>();
      if (kind == "cylinder" && depth && radius && win && win->size() == 2 && c.speed > 0) {
        const double k0 = c.parameters.gravity / (c.speed * c.speed);
        c.linear_amplitude = 4 * std::numbers::pi * k0 * *radius * *radius * std::exp(-k0 * *depth);
        c.window_begin = (*win)[0].value_or(0.0);
        c.window_end = (*win)[1].value_or(0.0);
      } else if (kind == "duncan" && (*ref)["data"].value<std::string>()) {
        c.data_file = file.parent_path() / *(*ref)["data"].value<std::string>();
        c.data_unit = (*ref)["data_unit"].value_or(0.01);
        const toml::array* w = (*ref)["window"].as_array();
        if (!w || w->size() != 2 || !(*w)[0].value<double>() || !(*w)[1].value<double>() ||
            !(*(*w)[0].value<double>() < *(*w)[1].value<double>()))
          problems.push_back(where(file, ref) + ": [reference] kind = \"duncan\" needs window = [x0, x1] (m, x0 < x1)");
        else
          c.window_begin = *(*w)[0].value<double>(), c.window_end = *(*w)[1].value<double>();
        if (!fs::exists(c.data_file))
          problems.push_back(where(file, ref) + ": [reference] data file " + c.data_file.string() + " does not exist");
      } else if (kind == "standing_wave" && depth && c.wavenumber > 0) {
        const double k = c.wavenumber;
        c.linear_period = 2 * std::numbers::pi / std::sqrt(c.parameters.gravity * k * std::tanh(k * *depth));
      } else {
        problems.push_back(where(file, ref) + ": [reference] needs kind = \"standing_wave\" (depth, and a wavenumber) or "
                                              "\"cylinder\" (radius, depth, window = [x0, x1], and a speed) or \"duncan\" (data = \"<file>\", "
                                              "data_unit, window = [x0, x1])");
      }
    }
  }
  if (!problems.empty()) throw InputError(file.string(), std::move(problems));
  c.parameters.speed = coupling::speed_history(c.speed, c.ramp);
  return c;
}

int run_free_surface_case(const FreeSurfaceCase& c, const fs::path& dir, const std::string& resume,
                          std::ostream& out, std::ostream& err) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  coupling::FlowSurfaceSolver solver(c.spec, c.flow);  // throws on bad topology before any output
  coupling::FreeSurfaceState s;
  if (!resume.empty()) {
    s = coupling::read_checkpoint(resume);
    SEGWAVE_REQUIRE(s.x == solver.stations(), resume << ": the checkpoint's stations differ from this case's grid");
    out << "resumed from " << resume << " at t = " << s.time << " s, step " << s.step << "\n";
  } else {
    s.x = solver.stations();
    for (double x : s.x) {
      s.eta.push_back(c.amplitude * std::cos(c.wavenumber * x));
      s.phi_s.push_back(0.0);
    }
  }
  const double dt = c.dt > 0 ? c.dt : coupling::stable_time_step(s.x, c.parameters.gravity, c.speed, c.courant);
  const long n_steps = static_cast<long>(std::ceil((c.end_time - 1e-12) / dt));
  out << "stations " << s.x.size() << ", grid points " << solver.grid().linking().n_points() << ", dt " << dt
      << " s, " << n_steps << " steps to t = " << c.end_time << " s\n";

  fs::create_directories(dir);
  const bool append = !resume.empty();
  std::ofstream surf(dir / "free_surface.csv", append ? std::ios::app : std::ios::trunc);
  std::ofstream hist(dir / "history.csv", append ? std::ios::app : std::ios::trunc);
  std::ofstream forces(dir / "forces.csv", append ? std::ios::app : std::ios::trunc);
  if (!append) {
    write_csv_header(surf, "time,x,eta,phi_s");
    write_csv_header(hist, "time,step,U,wave_height,energy,probe_eta");
    write_csv_header(forces, "time,step,U,circulation,lift,drag,lift_coefficient,drag_coefficient");
  }
  surf << std::setprecision(12);
  hist << std::setprecision(12);
  forces << std::setprecision(12);
  // Coefficients on U0 (the ramp starts from rest) and the chord: F / (rho U0^2 c / 2).
  const double q_ref = 0.5 * std::max(c.speed * c.speed, 1e-300) * c.chord;
  struct ForceSample {
    double time, circulation, lift, drag;
  };
  std::vector<ForceSample> force_history;
  std::vector<postprocess::PvdEntry> pvd;
  auto output = [&](const coupling::FreeSurfaceState& st) {
    for (std::size_t j = 0; j < st.x.size(); ++j)
      surf << st.time << ',' << st.x[j] << ',' << st.eta[j] << ',' << st.phi_s[j] << '\n';
    const std::string stem = "grid_" + std::to_string(st.step);
    postprocess::write_vtm(dir / "fields", stem, field_blocks(solver));
    pvd.push_back({st.time, "fields/" + stem + ".vtm"});
  };
  coupling::FreeSurfaceIntegrator rk(solver, c.parameters);
  std::vector<double> probe_t, probe_eta, energy;
  coupling::PressureForces pressure;
  auto history = [&](const coupling::FreeSurfaceState& st, const coupling::SurfaceFlow& f) {
    const auto [lo, hi] = std::minmax_element(st.eta.begin(), st.eta.end());
    energy.push_back(coupling::wave_energy(st, f.w, c.parameters.gravity));
    hist << st.time << ',' << st.step << ',' << c.parameters.speed(st.time) << ',' << (*hi - *lo) << ','
         << energy.back() << ',' << st.eta.front() << '\n';
    probe_t.push_back(st.time);
    probe_eta.push_back(st.eta.front());
    if (const auto F = pressure.evaluate(st.time, f)) {
      forces << st.time << ',' << st.step << ',' << c.parameters.speed(st.time) << ',' << f.circulation << ','
             << F->lift << ',' << F->drag << ',' << F->lift / q_ref << ',' << F->drag / q_ref << '\n';
      force_history.push_back({st.time, f.circulation, F->lift, F->drag});
    }
  };
  if (!append) output(s);
  std::string failure;
  auto last_progress = clock::now();
  const long first = s.step;
  while (s.step < n_steps) {
    try {
      // The step's first stage solves at the state before the step: its history line.
      const coupling::FreeSurfaceState before = s;
      const coupling::StepFlows flows = rk.step(s, dt);
      history(before, flows.start);
    } catch (const NumericalError& e) {
      failure = e.what();
      break;
    }
    if (s.step % c.output_every == 0 || s.step == n_steps) output(s);
    if (s.step % c.checkpoint_every == 0) coupling::write_checkpoint(dir / "checkpoint.txt", s);
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - last_progress).count() > 1.0 || s.step == n_steps) {
      const double el = std::chrono::duration<double>(now - t_start).count();
      const double rate = static_cast<double>(s.step - first) / std::max(el, 1e-9);
      const auto [lo, hi] = std::minmax_element(s.eta.begin(), s.eta.end());
      err << "\rt = " << std::fixed << std::setprecision(3) << s.time << " s  step " << s.step << "/" << n_steps;
      if (!force_history.empty())
        err << "  Gamma " << std::setprecision(5) << force_history.back().circulation << "  CL "
            << std::setprecision(4) << force_history.back().lift / q_ref;
      err << "  wave height " << std::setprecision(5) << (*hi - *lo) << " m  " << std::setprecision(1) << rate
          << " steps/s  left " << static_cast<double>(n_steps - s.step) / std::max(rate, 1e-9) << " s   "
          << std::defaultfloat << std::flush;
      last_progress = now;
    }
  }
  err << "\n";
  if (failure.empty()) history(s, rk.flow_at(s));
  coupling::write_checkpoint(dir / "checkpoint.txt", s);
  postprocess::write_pvd(dir / "grid.pvd", pvd);
  surf.close();  // complete before the plot script reads them
  hist.close();
  forces.close();
  SEGWAVE_REQUIRE(surf.good() && hist.good() && forces.good(),
                  "error writing " << (dir / "free_surface.csv").string() << ", history.csv or forces.csv");
  const double runtime = std::chrono::duration<double>(clock::now() - t_start).count();

  nlohmann::json j;
  j["case"] = c.file.string();
  j["status"] = failure.empty() ? "completed" : "stopped";
  if (!failure.empty()) j["failure"] = failure;
  j["time"] = s.time;
  j["steps"] = s.step;
  j["dt"] = dt;
  j["stations"] = s.x.size();
  j["grid_points"] = solver.grid().linking().n_points();
  j["unknowns"] = solver.n_unknowns();
  j["wake_points"] = solver.n_wake_points();
  j["runtime_seconds"] = runtime;
  const auto& tm = solver.timing();
  j["timing"] = {{"stages", tm.stages},
                 {"grid_iterations", tm.grid_iterations},
                 {"regenerate_seconds", tm.regenerate_seconds},
                 {"assemble_factorise_seconds", tm.assemble_seconds},
                 {"solve_seconds", tm.solve_seconds}};
  if (energy.size() >= 2 && energy.front() > 0) {
    double dev = 0.0;
    for (double e : energy) dev = std::max(dev, std::abs(e / energy.front() - 1.0));
    j["energy_relative_change"] = energy.back() / energy.front() - 1.0;
    j["energy_max_relative_deviation"] = dev;
  }
  // Period of the probe (first station) from its downward zero crossings.
  std::vector<double> crossings;
  for (std::size_t k = 1; k < probe_t.size(); ++k)
    if (probe_eta[k - 1] > 0 && probe_eta[k] <= 0)
      crossings.push_back(probe_t[k - 1] + (probe_t[k] - probe_t[k - 1]) * probe_eta[k - 1] /
                                               (probe_eta[k - 1] - probe_eta[k]));
  if (crossings.size() >= 2) {
    const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    j["probe_period"] = period;
    if (c.linear_period > 0) {
      j["linear_period"] = c.linear_period;
      j["period_relative_error"] = period / c.linear_period - 1.0;
    }
  }
  if (c.linear_amplitude > 0) {
    // Downstream amplitude and wavelength: a least-squares sinusoid (with a mean level and
    // a slope) over the window, its wavenumber the best within 0.7 to 1.3 k0
    // (postprocess::fit_sinusoid; half the largest crest-to-trough height is biased high
    // by any noise or modulation of the train).
    const double k0 = c.parameters.gravity / (c.speed * c.speed);
    j["linear_amplitude"] = c.linear_amplitude;
    j["linear_wavelength"] = 2 * std::numbers::pi / k0;
    std::vector<double> xs, es;
    for (std::size_t a = 0; a < s.x.size(); ++a)
      if (s.x[a] >= c.window_begin && s.x[a] <= c.window_end) xs.push_back(s.x[a]), es.push_back(s.eta[a]);
    try {
      const auto f = postprocess::fit_sinusoid(xs, es, 0.7 * k0, 1.3 * k0);
      j["downstream_amplitude"] = f.amplitude;
      j["amplitude_relative_difference"] = f.amplitude / c.linear_amplitude - 1.0;
      j["wavelength"] = 2 * std::numbers::pi / f.wavenumber;
      j["fit_rms_residual"] = f.rms_residual;
    } catch (const Error&) {
      // fewer than 8 stations in the window: no measurement
    }
  }
  if (!force_history.empty()) {
    // Final values and the means over the last quarter of the run (a steady state
    // oscillates about them).
    const auto& last = force_history.back();
    j["circulation"] = last.circulation;
    j["lift_coefficient"] = last.lift / q_ref;
    j["drag_coefficient"] = last.drag / q_ref;
    double sl = 0.0, sd = 0.0, sg = 0.0;
    int n = 0;
    for (const auto& fh : force_history)
      if (fh.time >= 0.75 * s.time) sl += fh.lift, sd += fh.drag, sg += fh.circulation, ++n;
    if (n > 0) {
      j["last_quarter_mean"] = {{"circulation", sg / n}, {"lift_coefficient", sl / n / q_ref},
                                {"drag_coefficient", sd / n / q_ref}, {"drag_per_rho", sd / n}};
      if (c.linear_amplitude > 0)  // linear theory: R / rho = g A^2 / 4 (energy flux of the train)
        j["linear_wave_resistance_per_rho"] = c.parameters.gravity * c.linear_amplitude * c.linear_amplitude / 4;
    }
    if (c.window_end > c.window_begin) {
      // The wave resistance from the train's energy flux, R / rho = g A^2 / 4 (deep water,
      // A = H / 2, H the mean crest-to-trough height in the window): a check of the
      // pressure drag independent of the body's surface resolution.
      std::vector<double> xs, es;
      for (std::size_t a = 0; a < s.x.size(); ++a)
        if (s.x[a] >= c.window_begin && s.x[a] <= c.window_end) xs.push_back(s.x[a]), es.push_back(s.eta[a]);
      try {
        const double lambda0 = 2 * std::numbers::pi * c.speed * c.speed / c.parameters.gravity;
        const auto h = postprocess::train_height(xs, es, 0.2 * lambda0);
        const double r = c.parameters.gravity * h.mean * h.mean / 16;
        j["train"] = {{"mean_height", h.mean}, {"heights", h.n_heights}, {"wave_resistance_per_rho", r},
                      {"wave_resistance_coefficient", r / q_ref}};
      } catch (const Error&) {
        // no train in the window yet
      }
    }
    j["chord"] = c.chord;
  }
  if (!c.data_file.empty()) j["duncan"] = duncan_comparison(c, s, dir);
  std::ofstream(dir / "summary.json") << j.dump(2) << "\n";
  const auto plot = postprocess::run_plot_script(
      "plot_free_surface.py", {(dir / "free_surface.csv").string(), (dir / "free_surface.png").string(), "--title",
                               c.file.stem().string() + ": free-surface profiles"});
  out << plot.message << "\n";
  if (!force_history.empty())
    out << postprocess::run_plot_script("plot_forces.py",
                                        {(dir / "forces.csv").string(), (dir / "forces.png").string()})
               .message
        << "\n";
  if (fs::exists(dir / "duncan_profile.csv"))
    out << postprocess::run_plot_script("plot_duncan.py", {(dir / "duncan_profile.csv").string(), c.data_file.string(),
                                                           (dir / "duncan_comparison.png").string(),
                                                           std::to_string(c.data_unit)})
               .message
        << "\n";
  out << "wrote " << (dir / "summary.json").string()
      << ", free_surface.csv, history.csv, forces.csv, grid.pvd, checkpoint.txt\n";
  if (!failure.empty()) {
    err << "segwave run: stopped: " << failure << "\nthe last good state is in " << (dir / "checkpoint.txt").string()
        << "\n";
    return 1;
  }
  return 0;
}

}  // namespace segwave::app
