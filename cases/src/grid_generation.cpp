#include "grid_generation.hpp"

#include "segwave/core/error.hpp"
#include "segwave/grid/coordinates.hpp"

namespace segwave::app {

grid::GeneratedGrid prepare_grid(grid::GridSpec spec, const std::vector<grid::Plot3dBlock>& warm) {
  grid::GeneratedGrid g;
  g.spec = std::move(spec);
  g.linking = grid::Linking::build(g.spec);
  g.xy = grid::initial_coordinates(g.spec, g.linking);
  if (!warm.empty()) grid::coordinates_from_blocks(g.linking, warm, g.xy);
  if (auto problems = grid::orientation_problems(g.spec, g.linking, g.xy); !problems.empty())
    throw InputError(g.spec.source, std::move(problems));
  return g;
}

const grid::GenerationResult& generate_grid(grid::GeneratedGrid& g, const grid::GenerationOptions& options,
                                            bool laplace) {
  g.control = laplace ? grid::laplace_control(g.linking) : grid::control_functions(g.spec, g.linking, g.xy);
  grid::EllipticGenerator generator(g.linking);
  g.generation = generator.generate(g.control, g.xy, options);
  return g.generation;
}

}  // namespace segwave::app
