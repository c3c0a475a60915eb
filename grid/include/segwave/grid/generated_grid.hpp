#pragma once
/// A grid a solver runs on: what the builders (o_grid.hpp, body_grid.hpp) return, and what a
/// deck or case file generates into.
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// A generated segmented grid. The linking refers to nothing outside (it is a value); the
/// control has one entry per segment of the spec.
struct GeneratedGrid {
  GridSpec spec;
  Linking linking;
  Coordinates xy;
  ControlSet control;           ///< xy is a fixed point of EllipticGenerator::generate with it
  GenerationResult generation;  ///< the generator's last call
};

}  // namespace segwave::grid
