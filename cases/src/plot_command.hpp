#pragma once
/// `segwave plot RUN_DIR [--out DIR] [--prefix NAME] [--title TEXT] [--zoom X0 X1 Y0 Y1]
/// [--columns N] [--layout "s:col:row ..."]`: draws a `segwave grid` run (grid.xyz and
/// restart.sgw) as two PNGs, NAME_physical.png and NAME_computational.png, with
/// postprocess/scripts/plot_grid.py run by a Python that imports matplotlib
/// (segwave/postprocess/plot.hpp). Exit 1, with a message, if the run directory lacks a file,
/// if no such Python is found, or if the script fails. Declared here rather than in
/// commands.hpp so that it is wired into run_segwave with one line there:
///   subs.push_back(add_plot_command(app));
#include "commands.hpp"

namespace segwave::app {

Subcommand add_plot_command(CLI::App& parent);

}  // namespace segwave::app
