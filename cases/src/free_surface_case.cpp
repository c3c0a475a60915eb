#include "free_surface_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "grid_input.hpp"
#include "segment_blocks.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/plot.hpp"
#include "segwave/postprocess/reference.hpp"
#include "segwave/postprocess/vtk.hpp"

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
        c.linear_amplitude = postprocess::cylinder_wave_amplitude(c.parameters.gravity, c.speed, *radius, *depth);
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
        c.linear_period = postprocess::standing_wave_period(c.parameters.gravity, c.wavenumber, *depth);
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

namespace {

// `segwave run` on a free-surface case, in the shape of deal.II's step programs: setup
// (solver, initial or resumed state, time step, output files), the steps with their
// history and force lines, the outputs, and the summary.
class FreeSurfaceRun {
 public:
  FreeSurfaceRun(const FreeSurfaceCase& c, fs::path dir, std::string resume, std::ostream& out, std::ostream& err)
      : c_(c),
        dir_(std::move(dir)),
        resume_(std::move(resume)),
        out_(out),
        err_(err),
        solver_(c.spec, c.flow),  // throws on bad topology before any output
        rk_(solver_, c.parameters),
        // Coefficients on U0 (the ramp starts from rest) and the chord: F / (rho U0^2 c / 2).
        q_ref_(0.5 * std::max(c.speed * c.speed, 1e-300) * c.chord) {}

  int run() {
    setup();
    while (state_.step < n_steps_ && step()) {
      if (state_.step % c_.output_every == 0 || state_.step == n_steps_) output(state_);
      if (state_.step % c_.checkpoint_every == 0) coupling::write_checkpoint(dir_ / "checkpoint.txt", state_);
      progress();
    }
    err_ << "\n";
    if (failure_.empty()) record(state_, rk_.flow_at(state_));
    return finish();
  }

 private:
  struct ForceSample {
    double time, circulation, lift, drag;
  };

  void setup() {
    if (!resume_.empty()) {
      state_ = coupling::read_checkpoint(resume_);
      SEGWAVE_REQUIRE(state_.x == solver_.stations(),
                      resume_ << ": the checkpoint's stations differ from this case's grid");
      out_ << "resumed from " << resume_ << " at t = " << state_.time << " s, step " << state_.step << "\n";
    } else {
      state_.x = solver_.stations();
      for (double x : state_.x) {
        state_.eta.push_back(c_.amplitude * std::cos(c_.wavenumber * x));
        state_.phi_s.push_back(0.0);
      }
    }
    dt_ = c_.dt > 0 ? c_.dt : coupling::stable_time_step(state_.x, c_.parameters.gravity, c_.speed, c_.courant);
    n_steps_ = static_cast<long>(std::ceil((c_.end_time - 1e-12) / dt_));
    first_step_ = state_.step;
    out_ << "stations " << state_.x.size() << ", grid points " << solver_.grid().linking().n_points() << ", dt "
         << dt_ << " s, " << n_steps_ << " steps to t = " << c_.end_time << " s\n";

    fs::create_directories(dir_);
    const bool append = !resume_.empty();
    const auto mode = append ? std::ios::app : std::ios::trunc;
    surface_.open(dir_ / "free_surface.csv", mode);
    history_.open(dir_ / "history.csv", mode);
    forces_.open(dir_ / "forces.csv", mode);
    if (!append) {
      surface_ << "time,x,eta,phi_s\n";
      history_ << "time,step,U,wave_height,energy,probe_eta\n";
      forces_ << "time,step,U,circulation,lift,drag,lift_coefficient,drag_coefficient\n";
    }
    for (std::ofstream* f : {&surface_, &history_, &forces_}) *f << std::setprecision(12);
    if (!append) output(state_);
  }

  // One time step and the history line of the state it started from (its first stage
  // solves there). False on a numerical failure: the state stays the last good one.
  bool step() {
    try {
      const coupling::FreeSurfaceState before = state_;
      const coupling::StepFlows flows = rk_.step(state_, dt_);
      record(before, flows.start);
      return true;
    } catch (const NumericalError& e) {
      failure_ = e.what();
      return false;
    }
  }

  // The history line of a state and, with a body, its forces line.
  void record(const coupling::FreeSurfaceState& st, const coupling::SurfaceFlow& f) {
    const auto [lo, hi] = std::minmax_element(st.eta.begin(), st.eta.end());
    const double U = c_.parameters.speed(st.time);
    energy_.push_back(coupling::wave_energy(st, f.w, c_.parameters.gravity));
    history_ << st.time << ',' << st.step << ',' << U << ',' << (*hi - *lo) << ',' << energy_.back() << ','
             << st.eta.front() << '\n';
    probe_t_.push_back(st.time);
    probe_eta_.push_back(st.eta.front());
    if (const auto F = pressure_.evaluate(st.time, f)) {
      forces_ << st.time << ',' << st.step << ',' << U << ',' << f.circulation << ',' << F->lift << ',' << F->drag
              << ',' << F->lift / q_ref_ << ',' << F->drag / q_ref_ << '\n';
      force_history_.push_back({st.time, f.circulation, F->lift, F->drag});
    }
  }

  // The profile and the fields (grid and phi of the last solve) of an output step.
  void output(const coupling::FreeSurfaceState& st) {
    for (std::size_t j = 0; j < st.x.size(); ++j)
      surface_ << st.time << ',' << st.x[j] << ',' << st.eta[j] << ',' << st.phi_s[j] << '\n';
    const std::string stem = "grid_" + std::to_string(st.step);
    const std::vector<double>& phi = solver_.potential().phi;
    postprocess::write_vtm(dir_ / "fields", stem,
                           segment_blocks(solver_.grid().linking(), solver_.grid().coordinates(), "phi",
                                          [&phi](int g) { return g >= 0 && !phi.empty() ? phi[g] : 0.0; }));
    pvd_.push_back({st.time, "fields/" + stem + ".vtm"});
  }

  // The progress line on standard error, at most once a second and at the end.
  void progress() {
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() <= 1.0 && state_.step != n_steps_) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = static_cast<double>(state_.step - first_step_) / std::max(elapsed, 1e-9);
    const auto [lo, hi] = std::minmax_element(state_.eta.begin(), state_.eta.end());
    err_ << "\rt = " << std::fixed << std::setprecision(3) << state_.time << " s  step " << state_.step << "/"
         << n_steps_;
    if (!force_history_.empty())
      err_ << "  Gamma " << std::setprecision(5) << force_history_.back().circulation << "  CL "
           << std::setprecision(4) << force_history_.back().lift / q_ref_;
    err_ << "  wave height " << std::setprecision(5) << (*hi - *lo) << " m  " << std::setprecision(1) << rate
         << " steps/s  left " << static_cast<double>(n_steps_ - state_.step) / std::max(rate, 1e-9) << " s   "
         << std::defaultfloat << std::flush;
    last_progress_ = now;
  }

  nlohmann::json summary(double runtime) const {
    const coupling::FreeSurfaceState& s = state_;
    nlohmann::json j;
    j["case"] = c_.file.string();
    j["status"] = failure_.empty() ? "completed" : "stopped";
    if (!failure_.empty()) j["failure"] = failure_;
    j["time"] = s.time;
    j["steps"] = s.step;
    j["dt"] = dt_;
    j["stations"] = s.x.size();
    j["grid_points"] = solver_.grid().linking().n_points();
    j["unknowns"] = solver_.n_unknowns();
    j["wake_points"] = solver_.n_wake_points();
    j["runtime_seconds"] = runtime;
    const auto& tm = solver_.timing();
    j["timing"] = {{"stages", tm.stages},
                   {"grid_iterations", tm.grid_iterations},
                   {"regenerate_seconds", tm.regenerate_seconds},
                   {"assemble_factorise_seconds", tm.assemble_seconds},
                   {"solve_seconds", tm.solve_seconds}};
    if (energy_.size() >= 2 && energy_.front() > 0) {
      double dev = 0.0;
      for (double e : energy_) dev = std::max(dev, std::abs(e / energy_.front() - 1.0));
      j["energy_relative_change"] = energy_.back() / energy_.front() - 1.0;
      j["energy_max_relative_deviation"] = dev;
    }
    j.update(postprocess::standing_wave_summary(probe_t_, probe_eta_, c_.linear_period));
    const postprocess::Profile profile{s.x, s.eta};
    const postprocess::Profile in_window = postprocess::window(profile, c_.window_begin, c_.window_end);
    const double g = c_.parameters.gravity;
    if (c_.linear_amplitude > 0) j.update(postprocess::cylinder_summary(in_window, g, c_.speed, c_.linear_amplitude));
    if (!force_history_.empty()) {
      // Final values and the means over the last quarter of the run (a steady state
      // oscillates about them).
      const auto& last = force_history_.back();
      j["circulation"] = last.circulation;
      j["lift_coefficient"] = last.lift / q_ref_;
      j["drag_coefficient"] = last.drag / q_ref_;
      double sl = 0.0, sd = 0.0, sg = 0.0;
      int n = 0;
      for (const auto& fh : force_history_)
        if (fh.time >= 0.75 * s.time) sl += fh.lift, sd += fh.drag, sg += fh.circulation, ++n;
      if (n > 0) {
        j["last_quarter_mean"] = {{"circulation", sg / n}, {"lift_coefficient", sl / n / q_ref_},
                                  {"drag_coefficient", sd / n / q_ref_}, {"drag_per_rho", sd / n}};
        if (c_.linear_amplitude > 0)  // linear theory: R / rho = g A^2 / 4 (energy flux of the train)
          j["linear_wave_resistance_per_rho"] = g * c_.linear_amplitude * c_.linear_amplitude / 4;
      }
      if (c_.window_end > c_.window_begin) {
        const nlohmann::json train = postprocess::train_summary(in_window, g, c_.speed, q_ref_);
        if (!train.is_null()) j["train"] = train;
      }
      j["chord"] = c_.chord;
    }
    if (!c_.data_file.empty())
      j["duncan"] = postprocess::duncan_summary(profile, in_window, c_.data_file, c_.data_unit, dir_);
    return j;
  }

  // Completes the outputs, writes the summary and the pictures; the exit status.
  int finish() {
    coupling::write_checkpoint(dir_ / "checkpoint.txt", state_);
    postprocess::write_pvd(dir_ / "grid.pvd", pvd_);
    surface_.close();  // complete before the plot script reads them
    history_.close();
    forces_.close();
    SEGWAVE_REQUIRE(surface_.good() && history_.good() && forces_.good(),
                    "error writing " << (dir_ / "free_surface.csv").string() << ", history.csv or forces.csv");
    const double runtime = std::chrono::duration<double>(clock::now() - start_).count();
    std::ofstream(dir_ / "summary.json") << summary(runtime).dump(2) << "\n";
    plots();
    out_ << "wrote " << (dir_ / "summary.json").string()
         << ", free_surface.csv, history.csv, forces.csv, grid.pvd, checkpoint.txt\n";
    if (!failure_.empty()) {
      err_ << "segwave run: stopped: " << failure_ << "\nthe last good state is in "
           << (dir_ / "checkpoint.txt").string() << "\n";
      return 1;
    }
    return 0;
  }

  void plots() {
    const auto plot = postprocess::run_plot_script(
        "plot_free_surface.py", {(dir_ / "free_surface.csv").string(), (dir_ / "free_surface.png").string(),
                                 "--title", c_.file.stem().string() + ": free-surface profiles"});
    out_ << plot.message << "\n";
    if (!force_history_.empty())
      out_ << postprocess::run_plot_script("plot_forces.py",
                                           {(dir_ / "forces.csv").string(), (dir_ / "forces.png").string()})
                  .message
           << "\n";
    if (fs::exists(dir_ / "duncan_profile.csv"))
      out_ << postprocess::run_plot_script("plot_duncan.py",
                                           {(dir_ / "duncan_profile.csv").string(), c_.data_file.string(),
                                            (dir_ / "duncan_comparison.png").string(), std::to_string(c_.data_unit)})
                  .message
           << "\n";
  }

  using clock = std::chrono::steady_clock;
  const FreeSurfaceCase& c_;
  const fs::path dir_;
  const std::string resume_;
  std::ostream& out_;
  std::ostream& err_;
  const clock::time_point start_ = clock::now();
  clock::time_point last_progress_ = start_;
  coupling::FlowSurfaceSolver solver_;
  coupling::FreeSurfaceIntegrator rk_;
  coupling::PressureForces pressure_;
  coupling::FreeSurfaceState state_;
  double dt_ = 0.0;
  long n_steps_ = 0, first_step_ = 0;
  const double q_ref_;
  std::ofstream surface_, history_, forces_;
  std::vector<postprocess::PvdEntry> pvd_;
  std::vector<ForceSample> force_history_;
  std::vector<double> probe_t_, probe_eta_, energy_;
  std::string failure_;
};

}  // namespace

int run_free_surface_case(const FreeSurfaceCase& c, const fs::path& dir, const std::string& resume,
                          std::ostream& out, std::ostream& err) {
  return FreeSurfaceRun(c, dir, resume, out, err).run();
}

}  // namespace segwave::app
