#pragma once
/// Subcommands of the `segwave` program. Each add_*_command adds one subcommand,
/// with its options and --help, to the parent app and returns the function that
/// runs it after parsing. A runner returns the process exit status (0 success,
/// 1 bad input or numerical failure) and writes to the given streams; tests call
/// run_segwave in-process.
#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace segwave::app {

struct Subcommand {
  CLI::App* app = nullptr;                                     ///< owned by the parent app
  std::function<int(std::ostream& out, std::ostream& err)> run;  ///< called once after parsing
};

Subcommand add_grid_command(CLI::App& parent);
Subcommand add_distribute_command(CLI::App& parent);
Subcommand add_body_grid_command(CLI::App& parent);

/// Runs `segwave <args...>` (argv[0] excluded), writing to out/err; returns the exit status.
int run_segwave(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Print the subcommand and every option it was given, so that a run can be reproduced.
void echo_options(const CLI::App& sub, std::ostream& out);

}  // namespace segwave::app
