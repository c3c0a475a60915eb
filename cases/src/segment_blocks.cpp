#include "segment_blocks.hpp"

#include "segwave/grid/plot3d.hpp"

namespace segwave::app {

std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy,
                                                         const std::string& field,
                                                         const std::function<double(int g)>& value) {
  std::vector<postprocess::StructuredBlock> out;
  const auto blocks = grid::grid_blocks(linking, xy);
  for (int s = 0; s < linking.n_segments(); ++s) {
    postprocess::StructuredBlock b;
    b.name = "segment " + std::to_string(s + 1);
    b.ni = blocks[s].ni;
    b.nj = blocks[s].nj;
    b.x = blocks[s].x;
    b.y = blocks[s].y;
    const auto pts = linking.segment_points(s);
    std::vector<double> f(b.x.size());
    for (std::size_t k = 0; k < f.size(); ++k) f[k] = value(pts[k]);
    b.point_scalars[field] = std::move(f);
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace segwave::app
