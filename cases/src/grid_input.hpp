#pragma once
/// Grid inputs of the `segwave grid` command: INMESH card decks and TOML case files.
/// Both produce the same GridSpec; the TOML keywords are documented in docs/grid.md.
#include <filesystem>
#include <string_view>

#include "segwave/grid/spec.hpp"

namespace segwave::app {

/// Reads a TOML grid case (keywords in docs/grid.md). Throws InputError naming file,
/// line and key for every problem found.
grid::GridSpec read_grid_toml(const std::filesystem::path& file);
grid::GridSpec parse_grid_toml(std::string_view text, const std::string& source);

/// By extension: .toml is a case file, anything else an INMESH deck (initial run).
grid::GridSpec read_grid_input(const std::filesystem::path& file);

}  // namespace segwave::app
