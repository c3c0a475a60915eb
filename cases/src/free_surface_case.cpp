#include "free_surface_case.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "body_grid_input.hpp"
#include "grid_input.hpp"
#include "segment_blocks.hpp"
#include "side_roles.hpp"
#include "toml_input.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/coupling/checkpoint.hpp"
#include "segwave/flow/derived.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/postprocess/cgns.hpp"
#include "segwave/postprocess/plot.hpp"
#include "segwave/postprocess/reference.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;

// The sides of a [grid] list that are not fixed sides of the grid (the surface, the body
// and the wake cut must be fixed sides of the spec).
void check_fixed(TomlTable& t, std::string_view key, const std::vector<grid::SideRef>& refs, const grid::GridSpec& spec) {
  for (const grid::SideRef& r : refs)
    if (r.segment >= 0 && r.segment < spec.n_segments() && !spec.segments[r.segment].side(r.side).fixed())
      t.problem(key, "segment " + std::to_string(r.segment + 1) + " side " + std::string(grid::side_name(r.side)) +
                         " of " + spec.source + " is a matched side (the list takes fixed sides)");
}

void read_grid_table(TomlTable& gt, const fs::path& file, TomlDocument& doc, FreeSurfaceCase& c) {
  std::string input;
  if (gt.require("input", input)) {
    const fs::path grid_file = file.parent_path() / input;
    try {
      c.spec = read_grid_input(grid_file);
    } catch (const InputError& e) {
      // A problem at a line of the grid input stays as it is; one about the file as a whole
      // (missing, not a file) is said at the case file's line.
      const std::string at = grid_file.string() + ":";
      for (const auto& p : e.problems()) {
        if (p.rfind(at, 0) == 0 && p.size() > at.size() && std::isdigit(static_cast<unsigned char>(p[at.size()])))
          doc.add_problem(p);
        else
          gt.problem("input", p);
      }
    } catch (const Error& e) {
      gt.problem("input", e.what());
    }
  }
  // Segments are checked against the grid when it could be read. The sides may be named by
  // the roles of [grid.roles]; surface, body and wake default to theirs.
  const int n = c.spec.n_segments();
  if (auto rt = gt.table("roles")) c.roles = read_side_roles(*rt, c.spec);
  const auto sides = [&](std::string_view key, std::string_view role, std::vector<grid::SideRef>& to) {
    if (gt.has(key)) return gt.read(key, to, n, c.roles);
    gt.allow(key);  // named in the list of allowed keys
    const auto it = c.roles.sides.find(role);
    if (it == c.roles.sides.end()) return false;
    to = it->second;
    return true;
  };
  if (!gt.has("surface") && !c.roles.sides.count("free_surface"))
    gt.require("surface", c.flow.surface, n);  // missing
  else if (sides("surface", "free_surface", c.flow.surface) && c.flow.surface.empty())
    gt.problem("surface", "lists no sides (the free surface needs at least one fixed side)");
  sides("body", "body", c.flow.body.sides);
  sides("wake", "wake", c.flow.body.cut);
  if (!c.flow.body.cut.empty() && c.flow.body.sides.empty())
    gt.problem("wake", "a wake cut needs the body sides (body = [[segment, \"side\"], ...])");
  c.flow.body.sharp_trailing_edge = !c.flow.body.cut.empty();
  gt.read("sharp_trailing_edge", c.flow.body.sharp_trailing_edge);
  if (n > 0) {
    check_fixed(gt, "surface", c.flow.surface, c.spec);
    check_fixed(gt, "body", c.flow.body.sides, c.spec);
  }
  c.flow.generation.tolerance = 1e-7;
  c.flow.generation.max_iterations = 100;
  gt.read("tolerance", c.flow.generation.tolerance, Bounds::left_open(0, 1));
  gt.read("max_iterations", c.flow.generation.max_iterations, IntBounds::closed(1, 100000));
}

void read_free_surface_table(TomlTable& ft, FreeSurfaceCase& c) {
  coupling::FreeSurfaceParameters& p = c.parameters;
  p.max_slope = 0.6;
  ft.read("gravity", p.gravity, Bounds::left_open(0, 1e3));
  ft.read("speed", c.speed, Bounds::closed(0, 1e3));
  ft.read("ramp", c.ramp, Bounds::closed(0, 1e6));
  ft.read("amplitude", c.amplitude, Bounds::closed(-1e3, 1e3));
  ft.read("wavenumber", c.wavenumber, Bounds::closed(-1e6, 1e6));
  ft.read("end_time", c.end_time, Bounds::left_open(0, 1e6));
  ft.read("dt", c.dt, Bounds::closed(0, 1e3));
  ft.read("courant", c.courant, Bounds::left_open(0, 1));
  ft.read("output_every", c.output_every, IntBounds::at_least(1));
  ft.read("checkpoint_every", c.checkpoint_every, IntBounds::at_least(1));
  ft.read("filter_every", p.filter_every, IntBounds::at_least(0));
  if (ft.read("filter_points", p.filter_points, IntBounds::closed(5, 7)) && p.filter_points == 6)
    ft.problem("filter_points", "the smoothing filter has 5 or 7 points");
  ft.read("max_slope", p.max_slope, Bounds::left_open(0, 100));
  std::string laplace = "kept_factor";
  ft.read("laplace_solver", laplace, {"kept_factor", "amg", "direct"});
  c.flow.laplace.method = laplace == "direct" ? flow::LaplaceMethod::Factorise
                          : laplace == "amg"  ? flow::LaplaceMethod::AmgCg
                                              : flow::LaplaceMethod::KeptFactorCg;
}

void read_beach(TomlTable& b, FreeSurfaceCase& c) {
  coupling::DampingZone zone;
  std::string to = "mean";
  const bool ok = all_passed({b.require("start", zone.start, Bounds::closed(-1e6, 1e6)),
                          b.require("end", zone.end, Bounds::closed(-1e6, 1e6)),
                          b.require("strength", zone.strength, Bounds::closed(0, 1e6)),
                          b.read("potential", to, {"mean", "zero"}) || !b.has("potential")});
  if (ok && zone.start == zone.end) b.problem("end", "equals start (a beach has a length)");
  if (!ok || zone.start == zone.end) return;
  zone.potential_to_mean = to == "mean";
  c.parameters.beaches.push_back(zone);
}

void read_reference(TomlTable& ref, const fs::path& file, FreeSurfaceCase& c) {
  std::string kind;
  if (!ref.require("kind", kind, {"standing_wave", "cylinder", "duncan", "train"})) {
    ref.skip({"depth", "radius", "window", "data", "data_unit"});
    return;
  }
  std::vector<double> window;
  const bool has_window = kind != "standing_wave" && ref.require("window", window, Bounds::closed(-1e6, 1e6));
  if (has_window) {
    if (window.size() != 2 || !(window[0] < window[1]))
      ref.problem("window", "expected [x0, x1] with x0 < x1 (m)");
    else
      c.window_begin = window[0], c.window_end = window[1];
  }
  double depth = 0;
  if (kind == "standing_wave") {
    if (ref.require("depth", depth, Bounds::left_open(0, 1e6))) {
      if (c.wavenumber > 0)
        c.linear_period = postprocess::standing_wave_period(c.parameters.gravity, c.wavenumber, depth);
      else
        ref.problem("kind", "a standing wave needs free_surface.wavenumber > 0");
    }
  } else if (kind == "cylinder") {
    double radius = 0;
    const bool ok = all_passed({ref.require("depth", depth, Bounds::left_open(0, 1e6)),
                            ref.require("radius", radius, Bounds::left_open(0, 1e6))});
    if (!(c.speed > 0)) ref.problem("kind", "the cylinder's linear train needs free_surface.speed > 0");
    if (ok && c.speed > 0 && has_window)
      c.linear_amplitude = postprocess::cylinder_wave_amplitude(c.parameters.gravity, c.speed, radius, depth);
  } else if (kind == "duncan") {
    std::string data;
    if (ref.require("data", data)) {
      c.data_file = file.parent_path() / data;
      if (!fs::is_regular_file(c.data_file))
        ref.problem("data", "the data file " + c.data_file.string() + " does not exist or is not a file");
    }
    ref.read("data_unit", c.data_unit, Bounds::left_open(0, 1e3));
  }
}

void read_momentum_flux(TomlTable& t, FreeSurfaceCase& c) {
  const bool ok = all_passed({t.require("upstream", c.flux_upstream, Bounds::closed(-1e6, 1e6)),
                              t.require("sections", c.flux_sections, Bounds::closed(-1e6, 1e6))});
  if (!ok) return;
  if (c.flux_sections.empty()) t.problem("sections", "lists no sections (x of at least one downstream section, m)");
  for (double x : c.flux_sections)
    if (!(x > c.flux_upstream)) {
      t.problem("sections", "a section at x = " + std::to_string(x) + " m is not downstream of upstream = " +
                                std::to_string(c.flux_upstream) + " m");
      break;
    }
}

// The grid from a [body_grid] table: the sides' roles come with it; [grid] may still set
// the regeneration's tolerance and max_iterations. The grid is built only when the table
// reads without a problem.
void read_built_grid(TomlTable* gt, TomlTable bt, const fs::path& file, TomlDocument& doc, FreeSurfaceCase& c) {
  c.flow.generation.tolerance = 1e-7;
  c.flow.generation.max_iterations = 100;
  if (gt) {
    for (const std::string& key : gt->keys())
      if (key != "tolerance" && key != "max_iterations")
        gt->problem(key, "not with [body_grid] (the builder gives the grid and its sides; [grid] takes tolerance "
                         "and max_iterations only)");
    gt->read("tolerance", c.flow.generation.tolerance, Bounds::left_open(0, 1));
    gt->read("max_iterations", c.flow.generation.max_iterations, IntBounds::closed(1, 100000));
  }
  const std::size_t before = doc.problems().size();
  const grid::BodyGridParameters p = read_body_grid_parameters(bt, file.parent_path());
  if (doc.problems().size() != before) return;
  try {
    auto bg = std::make_shared<grid::BodyGrid>(grid::build_body_grid(p));
    c.spec = bg->grid.spec;
    c.spec.source = file.string() + " [body_grid]";
    c.flow.surface = bg->roles.free_surface;
    c.flow.body.sides = bg->roles.body;
    c.flow.body.cut = bg->roles.wake;
    c.flow.body.sharp_trailing_edge = !bg->roles.wake.empty();
    c.roles = side_roles(bg->roles);
    c.chord = p.chord;
    c.body_grid = std::move(bg);
  } catch (const InputError& e) {
    for (const auto& m : e.problems()) doc.add_problem(file.string() + ": [body_grid]: " + m);
  } catch (const Error& e) {
    doc.add_problem(file.string() + ": [body_grid]: " + e.what());
  }
}

}  // namespace

std::string case_id(const FreeSurfaceCase& c) {
  std::ostringstream t;
  t << std::hexfloat << grid::format_deck(c.spec);
  const auto sides = [&t](const char* name, const std::vector<grid::SideRef>& refs) {
    t << name;
    for (const grid::SideRef& r : refs) t << ' ' << r.segment << ':' << static_cast<int>(r.side);
    t << '\n';
  };
  sides("surface", c.flow.surface);
  sides("body", c.flow.body.sides);
  sides("wake", c.flow.body.cut);
  t << "sharp " << c.flow.body.sharp_trailing_edge << " tolerance " << c.flow.generation.tolerance
    << " max_iterations " << c.flow.generation.max_iterations << " laplace "
    << static_cast<int>(c.flow.laplace.method) << '\n';
  const coupling::FreeSurfaceParameters& p = c.parameters;
  t << "gravity " << p.gravity << " filter " << p.filter_every << ' ' << p.filter_points << " max_slope "
    << p.max_slope << " hold_ends " << p.hold_ends_with_stream << '\n';
  for (const coupling::DampingZone& b : p.beaches)
    t << "beach " << b.start << ' ' << b.end << ' ' << b.strength << ' ' << b.potential_to_mean << '\n';
  t << "speed " << c.speed << " ramp " << c.ramp << " amplitude " << c.amplitude << " wavenumber " << c.wavenumber
    << " dt " << c.dt << " courant " << c.courant << " output_every " << c.output_every << " checkpoint_every "
    << c.checkpoint_every << " chord " << c.chord << '\n';
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const unsigned char ch : t.str()) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  std::ostringstream id;
  id << "fnv1a64-" << std::hex << std::setw(16) << std::setfill('0') << h;
  return id.str();
}

bool is_free_surface_case(const fs::path& file) {
  if (file.extension() != ".toml") return false;
  try {
    TomlDocument doc = TomlDocument::parse_file(file);
    return doc.root().has("free_surface");
  } catch (const InputError&) {
    return false;  // not TOML: the steady reader reports it
  }
}

FreeSurfaceCase read_free_surface_case(const CaseInput& case_input) {
  const fs::path& file = case_input.file;
  TomlDocument doc = case_document(case_input);
  TomlTable root = doc.root();
  FreeSurfaceCase c;
  c.file = file;
  const bool built = root.has("body_grid");
  if (built) {
    auto gt = root.table("grid");
    read_built_grid(gt ? &*gt : nullptr, *root.table("body_grid", true), file, doc, c);
  } else if (auto gt = root.table("grid", true)) {
    read_grid_table(*gt, file, doc, c);
  }
  if (auto ft = root.table("free_surface", true)) read_free_surface_table(*ft, c);
  for (TomlTable b : root.tables("beach")) read_beach(b, c);
  if (auto body = root.table("body")) body->read("chord", c.chord, Bounds::left_open(0, 1e6));
  if (auto ref = root.table("reference")) read_reference(*ref, file, c);
  if (auto mf = root.table("momentum_flux")) {
    read_momentum_flux(*mf, c);
    if (c.flow.body.sides.empty()) mf->problem("sections", "the momentum-flux drag needs a body (grid.body)");
  }
  doc.finish();
  c.parameters.speed = coupling::speed_history(c.speed, c.ramp);
  return c;
}

namespace {

std::unique_ptr<coupling::MovingGrid> moving_grid(const FreeSurfaceCase& c) {
  if (c.body_grid)
    return std::make_unique<coupling::MovingGrid>(c.body_grid->grid, c.body_grid->outer, c.body_grid->outer_point,
                                                  c.flow.surface, c.flow.generation);
  return std::make_unique<coupling::MovingGrid>(c.spec, c.flow.surface, c.flow.generation);
}

// `segwave run` on a free-surface case, in the shape of deal.II's step programs: setup
// (solver, initial or resumed state, time step, output files), the steps with their
// history and force lines, the outputs, and the summary.
class FreeSurfaceRun {
 public:
  FreeSurfaceRun(const FreeSurfaceCase& c, fs::path dir, std::string resume, double progress_every, std::ostream& out,
                 std::ostream& err)
      : c_(c),
        progress_every_(progress_every),
        dir_(std::move(dir)),
        resume_(std::move(resume)),
        out_(out),
        err_(err),
        solver_(moving_grid(c), c.flow),  // throws on bad topology before any output
        rk_(solver_, c.parameters),
        // Coefficients on U0 (the ramp starts from rest) and the chord: F / (rho U0^2 c / 2).
        q_ref_(0.5 * std::max(c.speed * c.speed, 1e-300) * c.chord) {}

  int run() {
    setup();
    while (state_.step < n_steps_ && step()) {
      if (!c_.flux_sections.empty() && state_.time >= 0.75 * c_.end_time - 1e-12) sample_momentum_flux();
      if (state_.step % c_.output_every == 0 || state_.step == n_steps_) output(state_);
      if (state_.step % c_.checkpoint_every == 0) {
        save_checkpoint();
        // The run continues as a run resumed from this checkpoint would.
        solver_.drop_factorisation();
      }
      progress();
    }
    err_ << "\n";
    // The checkpoint holds the records of the states before the current one: a run that
    // continues from it records the current state with its first step.
    if (checkpoint_step_ != state_.step) save_checkpoint();
    if (failure_.empty()) {
      record(state_, rk_.flow_at(state_));
      if (!c_.flux_sections.empty()) final_flux_ = momentum_flux_drags(state_.time).drag;
    }
    return finish();
  }

 private:
  struct ForceSample {
    double time, circulation, lift, drag;
  };

  void setup() {
    if (!resume_.empty()) {
      resumed_ = coupling::read_checkpoint(resume_);
      state_ = resumed_.state;
      const std::string id = case_id(c_);
      if (resumed_.case_id != id)
        throw InputError(resume_, {resume_ + ":2: case " + (resumed_.case_id.empty() ? "-" : resumed_.case_id) +
                                   ": the checkpoint belongs to another case (" + c_.file.string() + " with these "
                                   "inputs is " + id + "); resume with the case file and --set values it was written by"});
      if (state_.x != solver_.stations())
        throw InputError(resume_, {resume_ + ": the checkpoint's " + std::to_string(state_.x.size()) +
                                   " stations differ from this case's " + std::to_string(solver_.stations().size())});
    } else {
      state_.x = solver_.stations();
      for (double x : state_.x) {
        state_.eta.push_back(c_.amplitude * std::cos(c_.wavenumber * x));
        state_.phi_s.push_back(0.0);
      }
    }
    dt_ = c_.dt > 0 ? c_.dt : coupling::stable_time_step(state_.x, c_.parameters.gravity, c_.speed, c_.courant);
    const double steps = std::ceil((c_.end_time - 1e-12) / dt_);
    if (!(dt_ > 0 && std::isfinite(dt_) && steps <= max_steps)) {
      std::ostringstream m;
      m << c_.file.string() << ": free_surface.end_time = " << c_.end_time << " s with dt = " << dt_ << " s is "
        << steps << " steps (at most " << max_steps << "; a larger dt or courant, or a shorter end_time)";
      throw InputError(c_.file.string(), {m.str()});
    }
    n_steps_ = static_cast<long>(steps);
    check_flux_sections();
    if (!resume_.empty()) restore();
    first_step_ = state_.step;
    out_ << "stations " << state_.x.size() << ", grid points " << solver_.grid().linking().n_points() << ", dt "
         << dt_ << " s, " << n_steps_ << " steps to t = " << c_.end_time << " s\n";

    fs::create_directories(dir_);
    const bool append = !resume_.empty() && fs::exists(dir_ / "history.csv");
    if (c_.body_grid && !append)  // the built grid's deck, for `segwave grid` and other tools
      write_file_atomically(dir_ / "grid.inp", [&](std::ostream& out) { out << grid::body_grid_deck(*c_.body_grid); });
    if (append) continue_files();
    if (!resume_.empty() && !append) {  // an empty directory: its fields start at the resume
      pvd_.clear();
      output_step_.clear();
    }
    const auto mode = append ? std::ios::app : std::ios::trunc;
    for (std::size_t k = 0; k < csv_names.size(); ++k) csv_[k].open(dir_ / csv_names[k], mode);
    for (std::size_t k = 0; k < csv_names.size(); ++k)
      if (!csv_[k]) throw Error("cannot write " + (dir_ / csv_names[k]).string() + ": " + std::strerror(errno));
    if (!append) {
      csv_[0] << "time,x,eta,phi_s\n";
      csv_[1] << "time,step,U,wave_height,energy,probe_eta\n";
      csv_[2] << "time,step,U,circulation,lift,drag,lift_coefficient,drag_coefficient\n";
    }
    for (std::ofstream& f : csv_) f << std::setprecision(12);
    if (resume_.empty()) output(state_);
  }

  // A resumed run: the state is read; the checkpoint's grid, pressure history and records
  // continue, after the checks that it is a possible state of this case.
  void restore() {
    const coupling::Checkpoint& cp = resumed_;
    const long step = cp.state.step;
    if (step > n_steps_) impossible("beyond this case's " + std::to_string(n_steps_) + " steps (end_time)");
    if (std::abs(cp.state.time - static_cast<double>(step) * dt_) > 1e-9 * std::max(1.0, cp.state.time))
      impossible("not step x dt = " + std::to_string(static_cast<double>(step) * dt_) + " s of this case");
    auto series = [&](const char* name) -> const std::vector<double>& {  // throws if absent
      const auto it = cp.series.find(name);
      if (it == cp.series.end()) impossible(std::string("the checkpoint has no series '") + name + "'");
      return it->second;
    };
    energy_ = series("energy");
    probe_t_ = series("probe_time");
    probe_eta_ = series("probe_eta");
    const auto& ft = series("force_time");
    const auto& fg = series("force_circulation");
    const auto& fl = series("force_lift");
    const auto& fd = series("force_drag");
    const auto& pt = series("output_time");
    const auto& ps = series("output_step");
    csv_bytes_ = series("csv_bytes");
    const auto n = static_cast<std::size_t>(step);
    if (energy_.size() != n || probe_t_.size() != n || probe_eta_.size() != n || fg.size() != ft.size() ||
        fl.size() != ft.size() || fd.size() != ft.size() || ft.size() > n || ps.size() != pt.size() ||
        csv_bytes_.size() != csv_names.size())
      impossible("its records do not match its step (one history sample per step)");
    for (std::size_t k = 0; k < ft.size(); ++k) force_history_.push_back({ft[k], fg[k], fl[k], fd[k]});
    for (std::size_t k = 0; k < pt.size(); ++k) {
      if (!(ps[k] >= 0 && ps[k] <= static_cast<double>(step) && ps[k] == std::floor(ps[k])))
        impossible("an output step " + std::to_string(ps[k]) + " after the checkpoint's");
      output_step_.push_back(static_cast<long>(ps[k]));
      pvd_.push_back({pt[k], "fields/grid_" + std::to_string(output_step_.back()) + ".vtm"});
    }
    for (double b : csv_bytes_)
      if (!(b >= 0 && b == std::floor(b) && b < 9e15)) impossible("a CSV size " + std::to_string(b));
    if (cp.series.count("flux_time")) {
      flux_time_ = series("flux_time");
      flux_drag_ = series("flux_drag");
      flux_mass_ = series("flux_mass");
      const std::size_t m = c_.flux_sections.size();
      if (series("flux_sections") != c_.flux_sections || flux_drag_.size() != flux_time_.size() * m ||
          flux_mass_.size() != flux_drag_.size())
        impossible("its momentum-flux records are of other sections than [momentum_flux] sections");
    }
    solver_.restore_grid(cp.grid, resume_);
    pressure_.restore(cp.pressure);
    out_ << "resumed from " << resume_ << " at t = " << state_.time << " s, step " << state_.step << "\n";
  }

  [[noreturn]] void impossible(const std::string& what) const {
    throw InputError(resume_, {resume_ + ": step " + std::to_string(resumed_.state.step) + ", time " +
                               std::to_string(resumed_.state.time) + " s: " + what});
  }

  // Resuming in the run's own directory: the CSV files are cut back to their sizes at the
  // checkpoint (rows written after it, and a half-written line, go), and the temporaries
  // of a killed write are removed.
  void continue_files() {
    for (std::size_t k = 0; k < csv_names.size(); ++k) {
      const fs::path f = dir_ / csv_names[k];
      const auto bytes = static_cast<std::uintmax_t>(csv_bytes_[k]);
      std::error_code ec;
      const std::uintmax_t size = fs::file_size(f, ec);
      if (ec || size < bytes)
        throw InputError(resume_, {resume_ + ": " + f.string() + " has " + (ec ? ec.message() : std::to_string(size) + " bytes") +
                                   ", the checkpoint's run had written " + std::to_string(bytes) +
                                   " (resume into the run's own directory or into an empty one)"});
      if (size > bytes) fs::resize_file(f, bytes);
    }
    remove_temporaries(dir_);
    if (fs::is_directory(dir_ / "fields")) remove_temporaries(dir_ / "fields");
  }

  // The checkpoint of the current state: the CSV files flushed and synced first (the
  // checkpoint records their sizes), then the checkpoint itself, atomically.
  void save_checkpoint() {
    coupling::Checkpoint cp;
    cp.case_id = case_id(c_);
    cp.state = state_;
    cp.grid = solver_.grid().coordinates();
    cp.pressure = pressure_.history();
    std::vector<double> bytes;
    for (std::size_t k = 0; k < csv_names.size(); ++k) {
      const fs::path f = dir_ / csv_names[k];
      errno = 0;
      csv_[k].flush();
      if (!csv_[k].good())
        throw Error("cannot write " + f.string() + ": " + (errno != 0 ? std::strerror(errno) : "write error"));
      sync_file(f);
      bytes.push_back(static_cast<double>(fs::file_size(f)));
    }
    cp.series["csv_bytes"] = bytes;
    cp.series["energy"] = energy_;
    cp.series["probe_time"] = probe_t_;
    cp.series["probe_eta"] = probe_eta_;
    const std::array<std::pair<const char*, double ForceSample::*>, 4> members{
        {{"force_time", &ForceSample::time},
         {"force_circulation", &ForceSample::circulation},
         {"force_lift", &ForceSample::lift},
         {"force_drag", &ForceSample::drag}}};
    for (const auto& [name, member] : members) {
      std::vector<double>& v = cp.series[name];
      for (const ForceSample& f : force_history_) v.push_back(f.*member);
    }
    std::vector<double>& times = cp.series["output_time"];
    for (const auto& e : pvd_) times.push_back(e.time);
    std::vector<double>& steps = cp.series["output_step"];
    for (long k : output_step_) steps.push_back(static_cast<double>(k));
    if (!c_.flux_sections.empty()) {
      cp.series["flux_sections"] = c_.flux_sections;
      cp.series["flux_time"] = flux_time_;
      cp.series["flux_drag"] = flux_drag_;
      cp.series["flux_mass"] = flux_mass_;
    }
    coupling::write_checkpoint(dir_ / "checkpoint.txt", cp);
    checkpoint_step_ = state_.step;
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
    csv_[1] << st.time << ',' << st.step << ',' << U << ',' << (*hi - *lo) << ',' << energy_.back() << ','
             << st.eta.front() << '\n';
    probe_t_.push_back(st.time);
    probe_eta_.push_back(st.eta.front());
    if (const auto F = pressure_.evaluate(st.time, f)) {
      csv_[2] << st.time << ',' << st.step << ',' << U << ',' << f.circulation << ',' << F->lift << ',' << F->drag
              << ',' << F->lift / q_ref_ << ',' << F->drag / q_ref_ << '\n';
      force_history_.push_back({st.time, f.circulation, F->lift, F->drag});
    }
  }

  // The profile and the fields of an output step: the grid and phi of the last solve, the
  // velocity (U + phi_x, phi_y) in the body's frame, U the stream at the step's time, and
  // cp = 1 - |v|^2 / U0^2 (the case's speed U0; its steady part: phi_t is left out; not
  // written when U0 = 0). A ghost corner shows its inner corner's values; before the first
  // solve phi is 0.
  void output(const coupling::FreeSurfaceState& st) {
    for (std::size_t j = 0; j < st.x.size(); ++j)
      csv_[0] << st.time << ',' << st.x[j] << ',' << st.eta[j] << ',' << st.phi_s[j] << '\n';
    const std::string stem = "grid_" + std::to_string(st.step);
    const grid::Linking& L = solver_.grid().linking();
    const std::vector<double>& phi = solver_.potential().phi;
    std::vector<postprocess::StructuredBlock> blocks =
        segment_blocks(L, solver_.grid().coordinates(), "phi",
                       [&phi](int g) { return g >= 0 && !phi.empty() ? phi[g] : 0.0; });
    const double U = c_.parameters.speed(st.time);
    flow::PointField v;
    if (!phi.empty()) v = flow::point_gradient(solver_.laplace(), solver_.grid().coordinates(), solver_.potential());
    v.x.resize(static_cast<std::size_t>(L.n_points()), 0.0);
    v.y.resize(static_cast<std::size_t>(L.n_points()), 0.0);
    const auto global = [&L](const grid::LocalPoint& p) {
      const int g = L.global(p.segment, p.i, p.j);
      return static_cast<std::size_t>(g >= 0 ? g : L.global(p.segment, p.i == 0 ? 1 : p.i - 1, p.j == 0 ? 1 : p.j - 1));
    };
    add_point_vector(blocks, L, "velocity", [&](const grid::LocalPoint& p) {
      const std::size_t g = global(p);
      return std::array<double, 2>{U + v.x[g], v.y[g]};
    });
    if (c_.speed > 0)
      add_point_scalar(blocks, L, "cp", [&](const grid::LocalPoint& p) {
        const std::size_t g = global(p);
        const double vx = U + v.x[g], vy = v.y[g];
        return 1.0 - (vx * vx + vy * vy) / (c_.speed * c_.speed);
      });
    add_point_kinds(blocks, L);
    postprocess::write_vtm(dir_ / "fields", stem, blocks);
    pvd_.push_back({st.time, "fields/" + stem + ".vtm"});
    output_step_.push_back(st.step);
    write_grid_cgns();
  }

  // The momentum-flux drag at the sections, per unit span / rho, from the fields of the
  // solver's last solve (the step's last stage, or the final state's own solve at the end),
  // with each section's mass-flux difference from the upstream section relative to its flux.
  struct FluxDrags {
    std::vector<double> drag, mass;
  };
  FluxDrags momentum_flux_drags(double time) const {
    const double U = c_.parameters.speed(time);
    const grid::Coordinates& xy = solver_.grid().coordinates();
    const flow::PointField v = flow::point_gradient(solver_.laplace(), xy, solver_.potential());
    std::vector<double> x{c_.flux_upstream};
    x.insert(x.end(), c_.flux_sections.begin(), c_.flux_sections.end());
    const auto f = flow::section_fluxes(solver_.grid().linking(), xy, v, x, U, c_.parameters.gravity);
    FluxDrags d;
    for (std::size_t k = 1; k < f.size(); ++k) {
      d.drag.push_back(flow::momentum_flux_drag(f[0], f[k], U));
      d.mass.push_back((f[k].mass - f[0].mass) / f[0].mass);
    }
    return d;
  }

  void sample_momentum_flux() {
    const FluxDrags d = momentum_flux_drags(state_.time);
    flux_time_.push_back(state_.time);
    flux_drag_.insert(flux_drag_.end(), d.drag.begin(), d.drag.end());
    flux_mass_.insert(flux_mass_.end(), d.mass.begin(), d.mass.end());
  }

  // Every [momentum_flux] section crosses the grid from its bottom to its surface without a
  // gap (before anything is written).
  void check_flux_sections() const {
    if (c_.flux_sections.empty()) return;
    const grid::Linking& L = solver_.grid().linking();
    const flow::PointField zero{std::vector<double>(static_cast<std::size_t>(L.n_points()), 0.0),
                                std::vector<double>(static_cast<std::size_t>(L.n_points()), 0.0)};
    std::vector<double> x{c_.flux_upstream};
    x.insert(x.end(), c_.flux_sections.begin(), c_.flux_sections.end());
    try {
      flow::section_fluxes(L, solver_.grid().coordinates(), zero, x, 0.0, c_.parameters.gravity);
    } catch (const Error& e) {
      throw InputError(c_.file.string(), {c_.file.string() + ": [momentum_flux]: " + e.what()});
    }
  }

  nlohmann::json momentum_flux_summary(double pressure_drag) const {
    nlohmann::json m;
    const std::size_t ns = c_.flux_sections.size();
    m["upstream"] = c_.flux_upstream;
    m["sections"] = c_.flux_sections;
    m["measure"] = "drag = flow_force(upstream) - flow_force(x) - U (mass(upstream) - mass(x)), flow_force = "
                   "int (p / rho + u^2) dy, p / rho = U^2 / 2 - |v|^2 / 2 - g y, on vertical sections of the "
                   "solver's fields (flow::section_fluxes); coefficients on rho U0^2 chord / 2";
    if (!final_flux_.empty()) {
      std::vector<double> cd;
      for (double d : final_flux_) cd.push_back(d / q_ref_);
      m["final_drag_coefficient"] = cd;
    }
    // The samples in the pressure drag's window, the last quarter of the whole run (a run
    // resumed with a larger end_time may carry earlier ones).
    const double from = 0.75 * state_.time;
    std::size_t first = 0;
    while (first < flux_time_.size() && flux_time_[first] < from) ++first;
    const std::size_t n = flux_time_.size() - first;
    if (n == 0 || ns == 0) return m;
    std::vector<double> mean(ns, 0.0);
    double mass = 0.0;
    for (std::size_t t = first; t < flux_time_.size(); ++t)
      for (std::size_t k = 0; k < ns; ++k) {
        mean[k] += flux_drag_[t * ns + k] / q_ref_ / static_cast<double>(n);
        mass = std::max(mass, std::abs(flux_mass_[t * ns + k]));
      }
    const auto [lo, hi] = std::minmax_element(mean.begin(), mean.end());
    double all = 0.0;
    for (double v : mean) all += v / static_cast<double>(ns);
    m["last_quarter_mean"] = {{"drag_coefficient", mean},
                              {"samples", n},
                              {"from_time", flux_time_[first]},
                              {"mean_over_sections", all},
                              {"spread_over_sections", *hi - *lo},
                              {"max_relative_mass_flux_difference", mass}};
    m["pressure_drag_coefficient"] = pressure_drag;
    m["relative_difference"] = all / pressure_drag - 1.0;
    return m;
  }

  // The progress line on standard error, at most once every progress_every_ seconds (after
  // every step for 0) and at the end.
  void progress() {
    const auto now = clock::now();
    if (progress_every_ > 0 && std::chrono::duration<double>(now - last_progress_).count() <= progress_every_ &&
        state_.step != n_steps_)
      return;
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
    {
      const auto [lo, hi] = std::minmax_element(s.eta.begin(), s.eta.end());
      j["wave_height"] = *hi - *lo;  // of the final surface, crest to trough (m)
    }
    j["grid_points"] = solver_.grid().linking().n_points();
    if (c_.body_grid) {
      const grid::BodyGrid& bg = *c_.body_grid;
      j["body_grid"] = {{"level", bg.parameters.level},
                        {"body_points", bg.layout.body_points},
                        {"surface_stations", bg.layout.surface_stations},
                        {"layer_rows", bg.layout.layer_rows},
                        {"min_scaled_jacobian", bg.quality.grid.overall.min_scaled_jacobian},
                        {"min_scaled_jacobian_at_body", bg.quality.body_cells.min_scaled_jacobian}};
    }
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
        if (!c_.flux_sections.empty()) j["momentum_flux"] = momentum_flux_summary(sd / n / q_ref_);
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
    postprocess::write_pvd(dir_ / "grid.pvd", pvd_);
    for (std::size_t k = 0; k < csv_names.size(); ++k) {
      errno = 0;
      csv_[k].close();  // complete before the plot script reads them
      if (!csv_[k].good())
        throw Error("cannot write " + (dir_ / csv_names[k]).string() + ": " +
                    (errno != 0 ? std::strerror(errno) : "write error"));
    }
    const double runtime = std::chrono::duration<double>(clock::now() - start_).count();
    write_file_atomically(dir_ / "summary.json", [&](std::ostream& f) { f << summary(runtime).dump(2) << "\n"; });
    plots();
    out_ << "wrote " << (dir_ / "summary.json").string()
         << ", free_surface.csv, history.csv, forces.csv, grid.pvd, grid.cgns, checkpoint.txt\n";
    if (!failure_.empty()) {
      err_ << "segwave run: stopped: " << failure_ << "\nthe last good state is in "
           << (dir_ / "checkpoint.txt").string() << "\n";
      return 1;
    }
    return 0;
  }

  // The grid of the output step in CGNS (replaced at every output step, so it is the last
  // time level of grid.pvd), its sides named by their roles in the case, with the potential
  // (one value per grid point: both sides of the wake cut show the A side's; a ghost corner
  // its inner corner's) and the point kinds.
  void write_grid_cgns() const {
    const grid::Linking& L = solver_.grid().linking();
    postprocess::CgnsContent content;
    for (const grid::SideRef& s : c_.flow.surface) content.roles.push_back({"free_surface", s});
    for (const grid::SideRef& s : c_.flow.body.sides) content.roles.push_back({"body", s});
    for (const grid::SideRef& s : c_.flow.body.cut) content.roles.push_back({"wake", s});
    content.roles = cgns_side_roles(content.roles, c_.roles);  // inflow, outflow, bottom
    const std::vector<double>& phi = solver_.potential().phi;
    if (!phi.empty()) {
      postprocess::PointField potential{"Potential", {}};
      for (int s = 0; s < L.n_segments(); ++s) {
        std::vector<double> v;
        for (int j = 0; j < L.jl(s); ++j)
          for (int i = 0; i < L.il(s); ++i) {
            int g = L.global(s, i, j);
            if (g < 0) g = L.global(s, i == 0 ? 1 : i - 1, j == 0 ? 1 : j - 1);
            v.push_back(phi[static_cast<std::size_t>(g)]);
          }
        potential.segments.push_back(std::move(v));
      }
      content.fields.push_back(std::move(potential));
    }
    content.fields.push_back(postprocess::point_kind_field(L));
    postprocess::write_cgns(dir_ / "grid.cgns", c_.spec, L, solver_.grid().coordinates(), content);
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
  const double progress_every_;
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
  static constexpr double max_steps = 1e9;
  static constexpr std::array<const char*, 3> csv_names{"free_surface.csv", "history.csv", "forces.csv"};
  double dt_ = 0.0;
  long n_steps_ = 0, first_step_ = 0;
  long checkpoint_step_ = -1;  ///< step of the last checkpoint written
  const double q_ref_;
  std::array<std::ofstream, 3> csv_;  ///< free_surface.csv, history.csv, forces.csv
  std::vector<double> csv_bytes_;    ///< their sizes at the checkpoint resumed from
  coupling::Checkpoint resumed_;
  std::vector<postprocess::PvdEntry> pvd_;
  std::vector<long> output_step_;  ///< the step of each pvd_ entry
  std::vector<ForceSample> force_history_;
  std::vector<double> probe_t_, probe_eta_, energy_;
  /// [momentum_flux] samples: times, and per sample the drag (per rho) and the relative
  /// mass-flux difference at each section (sample-major)
  std::vector<double> flux_time_, flux_drag_, flux_mass_;
  std::vector<double> final_flux_;  ///< drag per rho at each section, of the final state
  std::string failure_;
};

}  // namespace

int run_free_surface_case(const FreeSurfaceCase& c, const fs::path& dir, const std::string& resume,
                          std::ostream& out, std::ostream& err, double progress_every) {
  std::unique_ptr<FreeSurfaceRun> run;
  try {
    run = std::make_unique<FreeSurfaceRun>(c, dir, resume, progress_every, out, err);
  } catch (const InputError& e) {
    // The surface, body and wake sides are the case file's: its name leads.
    std::vector<std::string> problems;
    for (const std::string& p : e.problems()) problems.push_back(c.file.string() + ": [grid]: " + p);
    throw InputError(c.file.string(), std::move(problems));
  }
  return run->run();
}

}  // namespace segwave::app
