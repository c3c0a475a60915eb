#include "commands.hpp"

namespace segwave::app {

// Placeholder until the DPAC tools land: says so instead of pretending.
Subcommand add_distribute_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand("distribute", "Distribute points on a curve (DPAC)");
  return {sub, [](std::ostream&, std::ostream& err) {
            err << "segwave distribute: not available in this build\n";
            return 1;
          }};
}

}  // namespace segwave::app
