#pragma once
/// The [body_grid] table of a TOML file: the parameters of grid::build_body_grid, read with
/// the strict reader (toml_input.hpp). Used by `segwave body-grid` and by free-surface case
/// files, which then need no deck. Keys (docs/grid.md):
///
///   section = "naca" | "joukowski" | "karman_trefftz" | "circle" | "points"
///   digits = "0012"              (naca: 4- or 5-digit designation)
///   eps, delta, tau_deg          (joukowski, karman_trefftz)
///   file = "foil.dat"            (points: relative to the TOML file)
///   chord | radius (circle)      (m)
///   incidence (deg), depth, upstream, downstream, bottom, surface_spacing (m)
///   body_points, level, layer_thickness
#include <filesystem>

#include "segwave/grid/body_grid.hpp"
#include "toml_input.hpp"

namespace segwave::app {

/// Reads the parameters from `table` (the defaults of BodyGridParameters for absent keys);
/// a point file is taken relative to `base_dir`. Problems are recorded in the table's
/// document (TomlDocument::finish throws them).
grid::BodyGridParameters read_body_grid_parameters(TomlTable table, const std::filesystem::path& base_dir);

}  // namespace segwave::app
