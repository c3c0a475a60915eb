#pragma once
/// segwave sweep: one case run over lists of parameter values (docs/interop.md).
///
/// A sweep file names a base case (relative to the sweep file), overrides for every point
/// (`set`), parameters as [[parameter]] key (a dotted case key) and values, combined as a
/// product (every combination, the last parameter fastest) or zipped (lists of one length),
/// and the summary figures to tabulate. Each point runs `segwave run BASE --set ...` as its
/// own process in DIR/point_<k> (its output, log.txt and status.json: exit status and the
/// point's overrides), N at a time; a point whose status.json records exit 0 with the same
/// overrides is finished and skipped when the sweep runs again. The table of every point's
/// parameters, status and figures goes to DIR/sweep.csv and DIR/sweep.json (atomically).
///
/// Under MPI (`mpirun -n K segwave sweep ...`, detected from the launcher's environment),
/// rank r runs the points k with k mod K = r, N at a time, and rank 0 gathers the rows
/// (MPI_Gatherv) and writes the table; without a launcher the sweep runs alone. The MPI calls
/// are in a module loaded only under a launcher (sweep_ranks.hpp).
///
/// [[plot]] tables make pictures of the table once it is written (postprocess/scripts/
/// plot_sweep.py through postprocess::run_plot_script; skipped with a message without
/// matplotlib): file (a PNG name in DIR), x (a swept key), y (figures, one panel each), and
/// optionally x_scale (x is multiplied by it), x_label, title, reference (a CSV relative to
/// the sweep file with columns named as x and the figures, drawn as a line: e.g. linear
/// theory), reference_label and log_y (figures drawn on a logarithmic axis).
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace segwave::app {

struct SweepPlot {
  std::string file;                    ///< PNG name in the sweep's output directory
  std::string x;                       ///< a swept key
  std::vector<std::string> y;          ///< figures, one panel each
  double x_scale = 1.0;
  std::string x_label, title;
  std::filesystem::path reference;     ///< absolute; empty: none
  std::string reference_label = "reference";
  std::vector<std::string> log_y;      ///< figures on a logarithmic axis
};

struct SweepPlan {
  std::filesystem::path file;               ///< the sweep file
  std::filesystem::path base;               ///< the base case (absolute)
  std::vector<std::string> fixed;           ///< overrides of every point
  std::vector<std::string> keys;            ///< the swept case keys, in order
  std::vector<std::vector<std::string>> points;  ///< per point, one TOML value per key
  std::vector<std::string> figures;         ///< summary keys (dotted into objects); empty: every number but timings
  std::vector<SweepPlot> plots;             ///< [[plot]] tables
};

/// Reads and checks a sweep file (every problem with file:line and key, InputError).
SweepPlan read_sweep(const std::filesystem::path& file);

Subcommand add_sweep_command(CLI::App& parent);

}  // namespace segwave::app
