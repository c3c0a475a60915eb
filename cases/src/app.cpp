#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>

#include "algebraic_command.hpp"
#include "commands.hpp"
#include "linear_command.hpp"
#include "plot_command.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "segwave/core/error.hpp"
#include "segwave_version.hpp"

namespace segwave::app {

void echo_options(const CLI::App& sub, std::ostream& out) {
  out << "segwave " << sub.get_name();
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->get_name() == "--help" || opt->count() == 0) continue;
    if (!opt->get_lnames().empty()) out << " --" << opt->get_lnames().front();
    for (const auto& r : opt->results()) out << ' ' << r;
  }
  out << '\n';
}

namespace {

// The --out directory of a command when the command creates it (it does not exist yet):
// a command that fails with an exception leaves no partial output there (unless it holds a
// checkpoint to resume from).
std::optional<std::filesystem::path> created_out_dir(const CLI::App& sub) {
  const CLI::Option* opt = sub.get_option_no_throw("--out");
  if (!opt || opt->count() == 0 || opt->results().front().empty()) return std::nullopt;
  const std::filesystem::path dir(opt->results().front());
  // libstdc++ sets ec for a path that does not exist too (ENOENT), so the type decides.
  std::error_code ec;
  if (std::filesystem::symlink_status(dir, ec).type() != std::filesystem::file_type::not_found) return std::nullopt;
  return dir;
}

// The message of an exception that is not a segwave::Error (a failure of the system or the
// library, not of the input as read).
std::string describe(const std::exception& e) {
  // "filesystem error: cannot create directories: Not a directory [out]": the operation,
  // the system's reason and the paths.
  if (dynamic_cast<const std::filesystem::filesystem_error*>(&e)) return e.what();
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory (the case needs more memory than this machine or ulimit -v allows)";
  if (dynamic_cast<const std::length_error*>(&e))
    return std::string("a size is too large to allocate (") + e.what() + ")";
  return std::string("internal error: ") + e.what();
}

}  // namespace

int run_segwave(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"segwave: segmented boundary-fitted grids and free-surface potential flow", "segwave"};
  app.set_version_flag("--version", version_string(), "Print the version (and the git commit it was built from)");
  app.require_subcommand(1, 1);
  std::vector<Subcommand> subs;
  subs.push_back(add_grid_command(app));
  subs.push_back(add_body_grid_command(app));
  subs.push_back(add_distribute_command(app));
  subs.push_back(add_algebraic_command(app));
  subs.push_back(add_run_command(app));
  subs.push_back(add_plot_command(app));
  subs.push_back(add_linear_command(app));
  subs.push_back(add_sweep_command(app));
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, on the program or on a subcommand (help() goes to the subcommand)
      out << app.help();
      return 0;
    }
    err << "segwave: " << e.what() << "\n";
    if (app.get_subcommands().empty()) err << "Run 'segwave --help' for the subcommands.\n";
    return 2;
  }
  for (const Subcommand& sub : subs) {
    if (!sub.app->parsed()) continue;
    echo_options(*sub.app, out);
    const std::optional<std::filesystem::path> created = created_out_dir(*sub.app);
    auto fail = [&](const std::string& message) {
      err << "segwave " << sub.app->get_name() << ": error: " << message << "\n";
      std::error_code ec;
      // A directory with a checkpoint is kept: it is the last good state of a run.
      if (created && !std::filesystem::exists(*created / "checkpoint.txt", ec)) std::filesystem::remove_all(*created, ec);
      return 1;
    };
    try {
      return sub.run(out, err);
    } catch (const segwave::Error& e) {
      return fail(e.what());
    } catch (const std::exception& e) {
      return fail(describe(e));
    } catch (...) {
      return fail("internal error: an unknown exception");
    }
  }
  return 2;
}

}  // namespace segwave::app
