#include "commands.hpp"

namespace segwave::app {

Subcommand add_grid_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand("grid", "Generate a segmented boundary-fitted grid");
  return {sub, [](std::ostream&, std::ostream& err) {
            err << "segwave grid: not available yet\n";
            return 1;
          }};
}

}  // namespace segwave::app
