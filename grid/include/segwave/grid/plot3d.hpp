#pragma once
/// Plot3D 2D multi-block, formatted (ASCII): the number of blocks; `ni nj` per block;
/// then per block all x (i fastest, then j) followed by all y. One block per segment.
#include <filesystem>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"

namespace segwave::grid {

struct Plot3dBlock {
  int ni = 0;
  int nj = 0;
  std::vector<double> x, y;  ///< ni*nj, i fastest
};

/// Blocks of a linked grid (ghost corners completed as in segment_coordinates()).
std::vector<Plot3dBlock> grid_blocks(const Linking& linking, const Coordinates& xy);

void write_plot3d(const std::filesystem::path& file, const std::vector<Plot3dBlock>& blocks);
/// Reads a formatted 2D multi-block file; throws segwave::Error naming the file and the
/// offending block or value.
std::vector<Plot3dBlock> read_plot3d(const std::filesystem::path& file);

/// Sets the free points of xy from blocks laid out like the linking's segments (warm
/// start from an earlier grid). Throws if the block sizes differ from the segments'.
void coordinates_from_blocks(const Linking& linking, const std::vector<Plot3dBlock>& blocks, Coordinates& xy);

}  // namespace segwave::grid
