#include "segment_blocks.hpp"

#include "segwave/grid/plot3d.hpp"

namespace segwave::app {

std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy) {
  std::vector<postprocess::StructuredBlock> out;
  const auto blocks = grid::grid_blocks(linking, xy);
  for (int s = 0; s < linking.n_segments(); ++s) {
    postprocess::StructuredBlock b;
    b.name = "segment " + std::to_string(s + 1);
    b.ni = blocks[s].ni;
    b.nj = blocks[s].nj;
    b.x = blocks[s].x;
    b.y = blocks[s].y;
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<postprocess::StructuredBlock> segment_blocks(const grid::Linking& linking, const grid::Coordinates& xy,
                                                         const std::string& field,
                                                         const std::function<double(int g)>& value) {
  std::vector<postprocess::StructuredBlock> out = segment_blocks(linking, xy);
  add_point_scalar(out, linking, field,
                   [&](const grid::LocalPoint& p) { return value(linking.global(p.segment, p.i, p.j)); });
  return out;
}

void add_point_scalar(std::vector<postprocess::StructuredBlock>& blocks, const grid::Linking& linking,
                      const std::string& field, const std::function<double(const grid::LocalPoint& p)>& value) {
  for (int s = 0; s < linking.n_segments(); ++s) {
    auto& f = blocks[s].point_scalars[field];
    f.clear();
    for (int j = 0; j < linking.jl(s); ++j)
      for (int i = 0; i < linking.il(s); ++i) f.push_back(value({s, i, j}));
  }
}

void add_point_vector(std::vector<postprocess::StructuredBlock>& blocks, const grid::Linking& linking,
                      const std::string& field,
                      const std::function<std::array<double, 2>(const grid::LocalPoint& p)>& value) {
  for (int s = 0; s < linking.n_segments(); ++s) {
    auto& f = blocks[s].point_vectors[field];
    f[0].clear();
    f[1].clear();
    for (int j = 0; j < linking.jl(s); ++j)
      for (int i = 0; i < linking.il(s); ++i) {
        const std::array<double, 2> v = value({s, i, j});
        f[0].push_back(v[0]);
        f[1].push_back(v[1]);
      }
  }
}

}  // namespace segwave::app
