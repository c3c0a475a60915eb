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
/// (MPI_Gatherv) and writes the table; without a launcher the sweep runs alone.
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace segwave::app {

struct SweepPlan {
  std::filesystem::path file;               ///< the sweep file
  std::filesystem::path base;               ///< the base case (absolute)
  std::vector<std::string> fixed;           ///< overrides of every point
  std::vector<std::string> keys;            ///< the swept case keys, in order
  std::vector<std::vector<std::string>> points;  ///< per point, one TOML value per key
  std::vector<std::string> figures;         ///< summary keys (dotted into objects); empty: every number but timings
};

/// Reads and checks a sweep file (every problem with file:line and key, InputError).
SweepPlan read_sweep(const std::filesystem::path& file);

Subcommand add_sweep_command(CLI::App& parent);

}  // namespace segwave::app
