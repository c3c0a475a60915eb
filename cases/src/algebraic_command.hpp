#pragma once
/// `segwave algebraic`: runs a multi-surface (algebraic) grid case from a TOML input
/// (cases/algebraic_transition/input.toml is the report's worked example). Declared here rather
/// than in commands.hpp so that it can be wired into run_segwave with one line there:
///   subs.push_back(add_algebraic_command(app));
#include <filesystem>

#include "commands.hpp"

namespace segwave::app {

Subcommand add_algebraic_command(CLI::App& parent);

/// Reads and checks an algebraic case file as `segwave algebraic` does before building (the
/// surfaces' points included); throws InputError naming the file, line, key and value.
void check_algebraic_case(const std::filesystem::path& file);

}  // namespace segwave::app
