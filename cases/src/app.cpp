#include <iostream>

#include "algebraic_command.hpp"
#include "commands.hpp"
#include "linear_command.hpp"
#include "plot_command.hpp"
#include "run_command.hpp"
#include "segwave/core/error.hpp"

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

int run_segwave(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"segwave: segmented boundary-fitted grids and free-surface potential flow"};
  app.require_subcommand(1, 1);
  std::vector<Subcommand> subs;
  subs.push_back(add_grid_command(app));
  subs.push_back(add_distribute_command(app));
  subs.push_back(add_algebraic_command(app));
  subs.push_back(add_run_command(app));
  subs.push_back(add_plot_command(app));
  subs.push_back(add_linear_command(app));
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, on the program or on a subcommand
      const auto parsed = app.get_subcommands();
      out << (parsed.empty() ? app.help() : parsed.front()->help());
      return 0;
    }
    err << "segwave: " << e.what() << "\n";
    if (app.get_subcommands().empty()) err << "Run 'segwave --help' for the subcommands.\n";
    return 2;
  }
  for (const Subcommand& sub : subs) {
    if (!sub.app->parsed()) continue;
    echo_options(*sub.app, out);
    try {
      return sub.run(out, err);
    } catch (const segwave::Error& e) {
      err << "segwave " << sub.app->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}

}  // namespace segwave::app
