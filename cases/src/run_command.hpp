#pragma once
/// `segwave run <case.toml> --out DIR`: a steady potential-flow case (no free surface):
/// an O-grid about a body, boundary conditions per side, wake cut and Kutta condition.
/// Keywords in docs/flow.md; cases/naca0012_steady/input.toml is an example.
#include "commands.hpp"

namespace segwave::app {

Subcommand add_run_command(CLI::App& parent);

}  // namespace segwave::app
