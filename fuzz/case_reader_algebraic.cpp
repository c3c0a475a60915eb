// algebraic_command.cpp compiled into the fuzz target, for its case reader (case_readers.hpp).
#define add_algebraic_command fuzz_algebraic_add_algebraic_command
#include "algebraic_command.cpp"
#undef add_algebraic_command

#include "case_readers.hpp"

void fuzz::read_algebraic_case(const std::filesystem::path& file) { segwave::app::read_case(file.string()); }
