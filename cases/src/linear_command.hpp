#pragma once
/// `segwave linear <case.toml> --out DIR`: the linear free-surface reference (segwave::linear)
/// for a submerged section or circle: lift, circulation, the downstream train and the wave
/// resistance on three panel levels with observed orders and error bars, eta(x) and the body
/// pressure. Keywords in docs/linear_reference.md; cases/linear_reference/ has examples.
/// Declared here so that it is wired into run_segwave with one line:
///   subs.push_back(add_linear_command(app));
#include <filesystem>

#include "commands.hpp"

namespace segwave::app {

Subcommand add_linear_command(CLI::App& parent);

/// Reads and checks a linear case file as `segwave linear` does before solving (the body's
/// geometry included); throws InputError naming the file, line, key and value of every problem.
void check_linear_case(const std::filesystem::path& file);

}  // namespace segwave::app
