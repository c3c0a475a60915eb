#pragma once
/// INMESH restart files: the full state of a grid run (SOR parameters, topology,
/// control definition, fixed data and the mesh), read back as the initial guess of a
/// restart run (INT = 1) whose cards (5) may redefine controlling sides.
///
/// Format (text): the line `segwave-restart 1`, an initial-run deck of the spec
/// (format_deck), the line `mesh`, then the mesh as formatted Plot3D blocks.
#include <filesystem>
#include <string>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

struct RestartState {
  GridSpec spec;
  std::vector<Plot3dBlock> blocks;  ///< one per segment, as in grid.xyz
};

void write_restart(const std::filesystem::path& file, const GridSpec& spec, const Linking& linking,
                   const Coordinates& xy);
/// Throws InputError naming the file and what is wrong with it.
RestartState read_restart(const std::filesystem::path& file);

/// Applies cards (5) to spec: each sets KSEG, KSID of segment NSEG, side NSID. Every
/// card is checked (segment and sides exist) and all problems reported at once, naming
/// the line of the card; the spec is then validated as a whole.
void apply_control_modifications(GridSpec& spec, const std::vector<ControlModification>& cards,
                                 const std::string& source);

}  // namespace segwave::grid
