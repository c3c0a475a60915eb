#include "segwave/grid/plot3d.hpp"

#include <fstream>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"
#include "segwave/grid/number_text.hpp"

namespace segwave::grid {

std::vector<Plot3dBlock> grid_blocks(const Linking& linking, const Coordinates& xy) {
  std::vector<Plot3dBlock> blocks(static_cast<std::size_t>(linking.n_segments()));
  for (int s = 0; s < linking.n_segments(); ++s) {
    blocks[s].ni = linking.il(s);
    blocks[s].nj = linking.jl(s);
    segment_coordinates(linking, xy, s, blocks[s].x, blocks[s].y);
  }
  return blocks;
}

void write_plot3d(const std::filesystem::path& file, const std::vector<Plot3dBlock>& blocks) {
  std::string text;
  std::size_t values = 0;
  for (const auto& b : blocks) values += b.x.size() + b.y.size();
  text.reserve(24 * values + 16 * blocks.size() + 16);
  append_number(text, static_cast<long>(blocks.size()));
  text += '\n';
  for (const auto& b : blocks) {
    append_number(text, static_cast<long>(b.ni));
    text += ' ';
    append_number(text, static_cast<long>(b.nj));
    text += '\n';
  }
  for (const auto& b : blocks) {
    int col = 0;
    for (const auto* v : {&b.x, &b.y})
      for (double d : *v) {
        append_number(text, d);
        text += ++col % 4 == 0 ? '\n' : ' ';
      }
    if (col % 4 != 0) text += '\n';
  }
  AtomicFile f(file);
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  f.commit();
}

std::vector<Plot3dBlock> read_plot3d(const std::filesystem::path& file) {
  std::ifstream in = open_input_file(file, "Plot3D file");
  long nb = 0;
  SEGWAVE_REQUIRE(in >> nb && nb > 0 && nb < 100000,
                  file.string() << ": first value must be the number of blocks (got " << nb << ")");
  std::vector<Plot3dBlock> blocks(static_cast<std::size_t>(nb));
  std::int64_t total = 0;
  for (long b = 0; b < nb; ++b) {
    auto& bl = blocks[static_cast<std::size_t>(b)];
    SEGWAVE_REQUIRE(in >> bl.ni >> bl.nj && bl.ni > 0 && bl.nj > 0,
                    file.string() << ": block " << b + 1 << ": cannot read its dimensions ni nj");
    total += std::int64_t{bl.ni} * bl.nj;
    SEGWAVE_REQUIRE(total <= max_grid_points, file.string() << ": block " << b + 1 << " is " << bl.ni << " x "
                                                            << bl.nj << "; the blocks have more than the "
                                                            << max_grid_points << " points a grid may have");
  }
  for (long b = 0; b < nb; ++b) {
    auto& bl = blocks[static_cast<std::size_t>(b)];
    const std::size_t n = static_cast<std::size_t>(bl.ni) * static_cast<std::size_t>(bl.nj);
    for (auto* v : {&bl.x, &bl.y})
      for (std::size_t k = 0; k < n; ++k) {
        double d = 0;
        SEGWAVE_REQUIRE(in >> d, file.string() << ": block " << b + 1 << ": value " << k + 1 << " of "
                                               << (v == &bl.x ? "x" : "y") << " is missing or not a number");
        v->push_back(d);
      }
  }
  return blocks;
}

void coordinates_from_blocks(const Linking& linking, const std::vector<Plot3dBlock>& blocks, Coordinates& xy) {
  SEGWAVE_REQUIRE(static_cast<int>(blocks.size()) == linking.n_segments(),
                  "grid has " << blocks.size() << " blocks, the topology has " << linking.n_segments() << " segments");
  for (int s = 0; s < linking.n_segments(); ++s)
    SEGWAVE_REQUIRE(blocks[s].ni == linking.il(s) && blocks[s].nj == linking.jl(s),
                    "block " << s + 1 << " is " << blocks[s].ni << " x " << blocks[s].nj << ", segment " << s + 1
                             << " is " << linking.il(s) << " x " << linking.jl(s));
  xy.x.resize(static_cast<std::size_t>(linking.n_points()));
  xy.y.resize(xy.x.size());
  for (int s = 0; s < linking.n_segments(); ++s)
    for (int j = 0; j < linking.jl(s); ++j)
      for (int i = 0; i < linking.il(s); ++i) {
        const int g = linking.global(s, i, j);
        if (g < 0 || linking.kind(g) == PointKind::Fixed) continue;
        xy.x[g] = blocks[s].x[j * linking.il(s) + i];
        xy.y[g] = blocks[s].y[j * linking.il(s) + i];
      }
}

}  // namespace segwave::grid
