#pragma once
/// `segwave run <case.toml> --out DIR`: a steady potential-flow case (no free surface):
/// an O-grid about a body, boundary conditions per side, wake cut and Kutta condition.
/// Keywords in docs/flow.md; cases/naca0012_steady/input.toml is an example.
#include <filesystem>

#include "commands.hpp"

namespace segwave::app {

Subcommand add_run_command(CLI::App& parent);

/// Reads and checks a steady case file as `segwave run` does before generating: the case, and
/// for a case whose [grid] names a grid file, that grid's input and its agreement with the
/// case's sides; throws InputError naming the file, line, key and value of every problem.
void check_steady_case(const std::filesystem::path& file);

}  // namespace segwave::app
