#pragma once
/// Sides named by role in case files (docs/free_surface.md, docs/flow.md): the roles a
/// grid knows, from the body-grid builder or from a case's [grid.roles] table for a deck or
/// TOML grid, and the CGNS patch names they give.
///
///   [grid.roles]                      # in a case whose grid is a deck or a TOML grid case
///   free_surface = [[13, "north"], [12, "north"], [11, "north"]]
///   inflow = [[14, "west"]]
///   bottom = [[6, "south"], [7, "south"], [8, "south"]]
///
/// A side list of the case (free-surface [grid] surface/body/wake, steady [[boundary]],
/// [body] and [wake] `role`) may then name them: surface = "free_surface", or a list mixing
/// role names and [segment, "side"] pairs (TomlTable::read with SideRoles).
#include <vector>

#include "segwave/grid/body_grid.hpp"
#include "segwave/grid/spec.hpp"
#include "segwave/postprocess/cgns.hpp"
#include "toml_input.hpp"

namespace segwave::app {

/// The builder's roles (origin "[body_grid]").
SideRoles side_roles(const grid::BodyGridRoles& roles);

/// Reads a [grid.roles] table (origin "[grid.roles]"): each key one of side_role_names (any
/// other is reported as unknown by TomlDocument::finish), a list of [segment, "side"] pairs.
/// With the grid's spec (n_segments() > 0) the sides are checked against it: the wake's
/// are matched sides (the cut), every other role's fixed sides; a side in two roles, or
/// twice in one, is a problem. Problems go to the table's document.
SideRoles read_side_roles(TomlTable table, const grid::GridSpec& spec);

/// The CGNS side roles of a case: `named` first (free_surface, body and wake as the case
/// uses them), then every side of `roles` that has no role yet (inflow, outflow, bottom and
/// any role the case does not use).
std::vector<postprocess::SideRole> cgns_side_roles(const std::vector<postprocess::SideRole>& named,
                                                   const SideRoles& roles);

}  // namespace segwave::app
