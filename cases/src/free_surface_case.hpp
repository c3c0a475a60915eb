#pragma once
/// Time-dependent free-surface cases (TOML): the case file, its reader and the runner
/// behind `segwave run` for cases with a [free_surface] table. Keywords are documented in
/// docs/free_surface.md and in every case file.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>

#include "case_overrides.hpp"
#include "toml_input.hpp"
#include "segwave/coupling/flow_surface.hpp"
#include "segwave/coupling/free_surface.hpp"
#include "segwave/grid/body_grid.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::app {

struct FreeSurfaceCase {
  std::filesystem::path file;
  grid::GridSpec spec;
  /// The grid built from a [body_grid] table (null for a deck or TOML grid case): spec is
  /// its spec, flow's sides are its roles, and the run starts from its coordinates and
  /// keeps its control (the held near-body layers).
  std::shared_ptr<const grid::BodyGrid> body_grid;
  /// The sides the grid knows by role: the builder's for [body_grid], [grid.roles] of a
  /// deck or TOML grid case (empty without it). flow's surface, body and wake are the
  /// case's choice (by default these roles); the CGNS patches are named by both.
  SideRoles roles;
  coupling::FlowSurfaceOptions flow;
  coupling::FreeSurfaceParameters parameters;
  double speed = 0.0;  ///< U0 (m/s)
  double ramp = 0.0;   ///< s, 0: impulsive start
  // initial surface: eta = amplitude cos(wavenumber x), phi_s = 0
  double amplitude = 0.0;
  double wavenumber = 0.0;
  double end_time = 1.0;
  double dt = 0.0;  ///< 0: stable_time_step(courant)
  double courant = 0.5;
  int output_every = 10;
  int checkpoint_every = 100;
  /// Expected period of a standing wave (s), from the linear dispersion relation for
  /// [reference] kind = "standing_wave" (computed, not given); 0 otherwise.
  double linear_period = 0.0;
  /// [reference] kind = "cylinder": linear downstream amplitude 4 pi k0 a^2 exp(-k0 h),
  /// k0 = g / U0^2; the summary's downstream amplitude is a least-squares sinusoid over
  /// the window (postprocess::fit_sinusoid).
  double linear_amplitude = 0.0;
  double window_begin = 0.0, window_end = 0.0;
  double chord = 1.0;  ///< [body] chord: reference length of the force coefficients (m)
  /// [reference] kind = "duncan": the measured profile (x, eta in data_unit metres) the
  /// final computed profile inside the window (window_begin..window_end) is compared with.
  std::filesystem::path data_file;
  double data_unit = 0.01;
  /// [momentum_flux]: the drag from the momentum balance between the section x =
  /// flux_upstream and each of flux_sections (m; flow::section_fluxes and
  /// flow::momentum_flux_drag on the solver's fields), evaluated at the end of every step
  /// of the last quarter of the run (t >= 0.75 end_time of the run taking the sample; the
  /// summary averages those in the pressure drag's window, t >= 0.75 of the final time, and
  /// names the first one's time: a run resumed with a larger end_time has none before its
  /// resume) and at the final state; empty: not evaluated.
  double flux_upstream = 0.0;
  std::vector<double> flux_sections;
};

/// Reads a free-surface case with its --set overrides (case_overrides.hpp); the grid input
/// (deck or TOML grid case) is relative to the case file, or the grid is built from a
/// [body_grid] table (body_grid_input.hpp). Throws InputError listing every problem with
/// file and line.
FreeSurfaceCase read_free_surface_case(const CaseInput& case_input);

/// Names the inputs of a case that its states depend on (the grid, the surface, body and
/// wake sides, the generation options, every [free_surface], [[beach]] and [body] value but
/// end_time): "fnv1a64-" and the 64-bit FNV-1a hash of their exact text. A checkpoint
/// carries it; a run resumes only from a checkpoint of its own case (end_time may grow).
std::string case_id(const FreeSurfaceCase& c);

/// True if the TOML file has a [free_surface] table (false if it is not TOML).
bool is_free_surface_case(const std::filesystem::path& file);

/// Runs a case into out_dir (see docs/free_surface.md for the outputs). resume: a
/// checkpoint to continue from ("" for none). Returns the exit status: 0 done, 1 stopped
/// by a numerical failure (the last good state is written as checkpoint.txt). The progress
/// line goes to err at most every progress_every seconds (0: after every step) and at the end.
int run_free_surface_case(const FreeSurfaceCase& c, const std::filesystem::path& out_dir,
                          const std::string& resume, std::ostream& out, std::ostream& err,
                          double progress_every = 1.0);

}  // namespace segwave::app
