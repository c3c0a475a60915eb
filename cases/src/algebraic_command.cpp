// `segwave algebraic --input case.toml --out DIR [--no-png]`: the multi-surface transformation of
// the algebraic mesh generation report on surfaces described in a TOML file. Writes
// DIR/grid.csv (i j x y), DIR/grid.vts, DIR/surfaces.csv (the control surfaces),
// DIR/blending.txt (the Table 1 layout) and DIR/grid.png (postprocess/scripts/plot_algebraic.py).
// Input errors name the file and key.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "algebraic_command.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/grid/algebraic.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/plot.hpp"
#include "segwave/postprocess/vtk.hpp"
#include "toml_input.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using grid::Point;

struct Options {
  std::string input;
  std::string out = "algebraic_out";
  bool no_png = false;
};

// The case, read through the strict reader: every problem with file:line, key and value.
struct AlgebraicCase {
  int ni = 0, nj = 0;
  std::string blending = "local-linear";
  std::vector<std::vector<Point>> surfaces;
};

AlgebraicCase read_case(const std::string& file) {
  TomlDocument doc = TomlDocument::parse_file(file);
  TomlTable root = doc.root();
  AlgebraicCase c;
  constexpr int max_points = 1 << 20;  // per direction; the grid is at most 2^26 points
  if (auto mesh = root.table("mesh", true)) {
    mesh->require("ni", c.ni, IntBounds::closed(2, max_points));
    mesh->require("nj", c.nj, IntBounds::closed(2, max_points));
    mesh->read("blending", c.blending, {"local-linear", "polynomial"});
    if (static_cast<long long>(c.ni) * c.nj > grid::max_grid_points)
      mesh->problem("nj", "mesh.ni x mesh.nj = " + std::to_string(static_cast<long long>(c.ni) * c.nj) +
                              " points, more than the " + std::to_string(grid::max_grid_points) + " a grid may have");
  }
  const std::vector<TomlTable> tables = root.tables("surface");
  if (tables.size() < 3 && (!root.has("surface") || !tables.empty()))
    root.problem("need at least 3 [[surface]] tables (found " + std::to_string(tables.size()) + ")");
  constexpr double deg = std::numbers::pi / 180.0;
  const Bounds coordinate = Bounds::closed(-1e6, 1e6);
  for (TomlTable t : tables) {
    std::string kind;
    t.require("kind", kind, {"line", "arc"});
    std::optional<grid::Curve> curve;
    if (kind == "line") {
      Point from, to;
      if (all_passed({t.require("from", from, coordinate), t.require("to", to, coordinate)})) {
        if (from.x == to.x && from.y == to.y) t.problem("to", "the line's ends coincide");
        else curve = grid::make_line(from, to);
      }
    } else if (kind == "arc") {
      Point centre;
      double radius = 0.0, from_deg = 0.0, to_deg = 0.0;
      if (all_passed({t.require("centre", centre, coordinate), t.require("radius", radius, Bounds::left_open(0, 1e6)),
                      t.require("from_deg", from_deg, Bounds::closed(-3600, 3600)),
                      t.require("to_deg", to_deg, Bounds::closed(-3600, 3600))})) {
        if (from_deg == to_deg) t.problem("to_deg", "the arc has no opening (to_deg = from_deg)");
        else curve = grid::make_arc(centre, radius, from_deg * deg, to_deg * deg);
      }
    } else {
      t.skip({"from", "to", "centre", "radius", "from_deg", "to_deg"});  // unchecked without a valid kind
    }
    std::vector<Point> pts;
    if (curve && c.ni >= 2 && doc.problems().empty())
      for (int i = 0; i < c.ni; ++i) pts.push_back(curve->point_at(static_cast<double>(i) / (c.ni - 1)));
    c.surfaces.push_back(std::move(pts));
  }
  doc.finish();
  return c;
}

int run(const Options& o, std::ostream& out, std::ostream& err) {
  SEGWAVE_REQUIRE(!o.input.empty(), "algebraic: --input FILE is required");
  const AlgebraicCase c = read_case(o.input);
  const std::vector<std::vector<Point>>& surfaces = c.surfaces;
  const std::string& blending = c.blending;
  const auto n_surfaces = static_cast<int>(surfaces.size());
  std::function<std::vector<double>(double)> blend;
  double r0 = 0.0, r1 = 1.0;
  if (blending == "local-linear") {
    blend = [n_surfaces](double r) { return grid::local_linear_blending(n_surfaces, r); };
    r0 = 1.0, r1 = n_surfaces - 1.0;
  } else if (blending == "polynomial") {
    std::vector<double> partition;
    for (int k = 0; k < n_surfaces - 1; ++k) partition.push_back(n_surfaces == 2 ? 0.0 : static_cast<double>(k) / (n_surfaces - 2));
    blend = [partition](double r) { return grid::polynomial_blending(partition, r); };
  }
  std::vector<double> r(static_cast<std::size_t>(c.nj));
  for (int j = 0; j < c.nj; ++j) r[static_cast<std::size_t>(j)] = r0 + (r1 - r0) * j / (c.nj - 1);
  const grid::StructuredPoints g = grid::multi_surface_grid(surfaces, r, blend);

  const fs::path dir(o.out);
  fs::create_directories(dir);
  {
    AtomicFile file(dir / "grid.csv");
    std::ostream& f = file.stream();
    f << std::setprecision(15) << "i,j,r,x,y\n";
    for (int j = 0; j < g.nj; ++j)
      for (int i = 0; i < g.ni; ++i)
        f << i << ',' << j << ',' << r[static_cast<std::size_t>(j)] << ',' << g.at(i, j).x << ',' << g.at(i, j).y << '\n';
    file.commit();
  }
  {
    AtomicFile file(dir / "surfaces.csv");
    std::ostream& f = file.stream();
    f << std::setprecision(15) << "surface,i,x,y\n";
    for (std::size_t k = 0; k < surfaces.size(); ++k)
      for (std::size_t i = 0; i < surfaces[k].size(); ++i)
        f << k + 1 << ',' << i << ',' << surfaces[k][i].x << ',' << surfaces[k][i].y << '\n';
    file.commit();
  }
  {
    AtomicFile file(dir / "blending.txt");
    std::ostream& f = file.stream();
    f << "# mesh index, r, interval k, G_k(r), G_k+1(r)   (the algebraic mesh generation report's Table 1 layout)\n"
      << std::fixed;
    for (int j = 0; j < g.nj; ++j) {
      const double rr = r[static_cast<std::size_t>(j)];
      const auto b = blend(rr);
      const int k = blending == "local-linear" ? std::min(static_cast<int>(std::floor(rr)), n_surfaces - 2) : 1;
      // Two decimals rounded half up, as the report's table (0.125 -> .13).
      const auto two = [](double v) { return std::floor(v * 100.0 + 0.5 + 1e-9) / 100.0; };
      f << std::setw(3) << j + 1 << std::setw(7) << std::setprecision(2) << rr << std::setw(3) << k << std::setw(6)
        << two(b[static_cast<std::size_t>(k - 1)]) << std::setw(6) << two(b[static_cast<std::size_t>(k)]) << '\n';
    }
    file.commit();
  }
  postprocess::StructuredBlock block{"multi-surface", g.ni, g.nj, g.x, g.y, {}, {}, {}};
  postprocess::write_vtm(dir, "grid", {block});
  out << "grid " << g.ni << " x " << g.nj << " from " << n_surfaces << " surfaces (" << blending << ")\n"
      << "wrote " << (dir / "grid.csv").string() << ", surfaces.csv, blending.txt, grid.vtm\n";
  if (blending == "local-linear" && n_surfaces == 7 && c.nj == 21) {
    const int j = 14;  // r = 4.5, mesh index 15
    out << std::setprecision(4) << std::fixed << "P(r = 4.5, t = 0) = (" << g.at(0, j).x << ", " << g.at(0, j).y << ")\n";
  }
  if (o.no_png) return 0;
  const auto png = dir / "grid.png";
  const auto result = postprocess::run_plot_script(
      "plot_algebraic.py", {(dir / "grid.csv").string(), (dir / "surfaces.csv").string(), png.string()});
  if (result.made) out << "wrote " << png.string() << "\n";
  else err << "segwave algebraic: " << result.message << "\n";
  return 0;
}

}  // namespace

void check_algebraic_case(const fs::path& file) { read_case(file.string()); }

Subcommand add_algebraic_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand(
      "algebraic", "Multi-surface algebraic grid from a TOML case (the algebraic mesh generation report)");
  auto o = std::make_shared<Options>();
  sub->add_option("--input", o->input, "case file (TOML): [mesh] ni, nj, blending; [[surface]] kind = line | arc")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out, "output directory (grid.csv, surfaces.csv, blending.txt, grid.vtm, grid.png)");
  sub->add_flag("--no-png", o->no_png, "do not make the picture");
  return {sub, [o](std::ostream& out, std::ostream& err) { return run(*o, out, err); }};
}

}  // namespace segwave::app
