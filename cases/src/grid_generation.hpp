#pragma once
/// The grid generation of `segwave grid`, shared with the Python module so that both give
/// the same grid from the same input: prepare (linking, initial grid, optional warm start,
/// orientation check), then generate (control functions of the spec or Laplace, the
/// elliptic generator).
#include <vector>

#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::app {

/// The spec's linking and initial grid, the free points taken from `warm` when it is given
/// (blocks laid out like the segments: a restart). Throws InputError for a bad topology or
/// boundary data running the wrong way round (naming the segments).
grid::GeneratedGrid prepare_grid(grid::GridSpec spec, const std::vector<grid::Plot3dBlock>& warm = {});

/// Sets the control functions (the spec's KSEG/KSID boundary-spacing control, or Laplace)
/// and iterates the elliptic generator from the current grid; the result is kept in
/// g.generation and returned.
const grid::GenerationResult& generate_grid(grid::GeneratedGrid& g, const grid::GenerationOptions& options,
                                            bool laplace = false);

}  // namespace segwave::app
