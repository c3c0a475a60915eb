#pragma once
// The case readers of `segwave run` (steady), `segwave linear` and `segwave algebraic`,
// which live in unnamed namespaces of their commands' sources: fuzz/case_reader_*.cpp
// compile each source once more into the fuzz target (its add_*_command renamed) and
// expose the reader here. Each throws segwave::Error (InputError) for a bad case.
#include <filesystem>

namespace fuzz {

/// The steady case reader (run_command.cpp's read_case), and for a case with a
/// [grid] file its grid and check_against_grid, as `segwave run` does before generating.
void read_steady_case(const std::filesystem::path& file);

/// The linear case reader (linear_command.cpp's read_case, the body's geometry included).
void read_linear_case(const std::filesystem::path& file);

/// The algebraic case reader (algebraic_command.cpp's read_case, the surfaces' points included).
void read_algebraic_case(const std::filesystem::path& file);

}  // namespace fuzz
