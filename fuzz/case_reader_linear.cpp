// linear_command.cpp compiled into the fuzz target, for its case reader (case_readers.hpp).
#define add_linear_command fuzz_linear_add_linear_command
#include "linear_command.cpp"
#undef add_linear_command

#include "case_readers.hpp"

void fuzz::read_linear_case(const std::filesystem::path& file) { segwave::app::read_case(file); }
