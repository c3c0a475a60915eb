// run_command.cpp compiled into the fuzz target, for its steady case reader (case_readers.hpp).
#define add_run_command fuzz_steady_add_run_command
#include "run_command.cpp"
#undef add_run_command

#include "case_readers.hpp"

void fuzz::read_steady_case(const std::filesystem::path& file) {
  const segwave::app::FlowCase c = segwave::app::read_case({file, {}});
  if (!c.grid_file.empty())
    segwave::app::check_against_grid(c, segwave::app::read_grid_input(c.grid_file), file.string());
}
