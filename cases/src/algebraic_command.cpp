// `segwave algebraic --input case.toml --out DIR [--no-png]`: the multi-surface transformation of
// the algebraic mesh generation report on surfaces described in a TOML file. Writes
// DIR/grid.csv (i j x y), DIR/grid.vts, DIR/surfaces.csv (the control surfaces),
// DIR/blending.txt (the Table 1 layout) and DIR/grid.png (postprocess/scripts/plot_algebraic.py).
// Input errors name the file and key.
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>

#include "algebraic_command.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/grid/algebraic.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/plot.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using grid::Point;

struct Options {
  std::string input;
  std::string out = "algebraic_out";
  bool no_png = false;
};

Point point_of(const toml::node_view<const toml::node>& node, const std::string& where) {
  const auto* arr = node.as_array();
  SEGWAVE_REQUIRE(arr != nullptr && arr->size() == 2 && arr->get(0)->value<double>() && arr->get(1)->value<double>(),
                  where << ": expected a point [x, y]");
  return {*arr->get(0)->value<double>(), *arr->get(1)->value<double>()};
}

double number_of(const toml::node_view<const toml::node>& node, const std::string& where) {
  const auto v = node.value<double>();
  SEGWAVE_REQUIRE(v.has_value(), where << ": expected a number");
  return *v;
}

int run(const Options& o, std::ostream& out, std::ostream& err) {
  SEGWAVE_REQUIRE(!o.input.empty(), "algebraic: --input FILE is required");
  toml::table doc;
  try {
    doc = toml::parse_file(o.input);
  } catch (const toml::parse_error& e) {
    SEGWAVE_REQUIRE(false, o.input << ":" << e.source().begin.line << ": " << e.description());
  }
  const toml::table& cdoc = doc;
  const auto ni = cdoc["mesh"]["ni"].value<int>();
  const auto nj = cdoc["mesh"]["nj"].value<int>();
  const std::string blending = cdoc["mesh"]["blending"].value_or(std::string("local-linear"));
  SEGWAVE_REQUIRE(ni && *ni >= 2, o.input << ": mesh.ni must be an integer >= 2");
  SEGWAVE_REQUIRE(nj && *nj >= 2, o.input << ": mesh.nj must be an integer >= 2");
  const auto* surfaces_node = cdoc["surface"].as_array();
  SEGWAVE_REQUIRE(surfaces_node != nullptr && surfaces_node->size() >= 3,
                  o.input << ": need an array [[surface]] of at least 3 surfaces");
  std::vector<std::vector<Point>> surfaces;
  int number = 0;
  for (const auto& item : *surfaces_node) {
    ++number;
    const std::string where = o.input + ": surface " + std::to_string(number);
    const auto* t = item.as_table();
    SEGWAVE_REQUIRE(t != nullptr, where << ": expected a table");
    const toml::node_view<const toml::node> s{t};
    const std::string kind = s["kind"].value_or(std::string());
    std::vector<Point> pts;
    if (kind == "line") {
      const grid::Curve c = grid::make_line(point_of(s["from"], where + ".from"), point_of(s["to"], where + ".to"));
      for (int i = 0; i < *ni; ++i) pts.push_back(c.point_at(static_cast<double>(i) / (*ni - 1)));
    } else if (kind == "arc") {
      constexpr double deg = std::numbers::pi / 180.0;
      const grid::Curve c = grid::make_arc(point_of(s["centre"], where + ".centre"), number_of(s["radius"], where + ".radius"),
                                           number_of(s["from_deg"], where + ".from_deg") * deg,
                                           number_of(s["to_deg"], where + ".to_deg") * deg);
      for (int i = 0; i < *ni; ++i) pts.push_back(c.point_at(static_cast<double>(i) / (*ni - 1)));
    } else {
      SEGWAVE_REQUIRE(false, where << ": kind '" << kind << "' (need line or arc)");
    }
    surfaces.push_back(std::move(pts));
  }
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
  } else {
    SEGWAVE_REQUIRE(false, o.input << ": mesh.blending = '" << blending << "' (need local-linear or polynomial)");
  }
  std::vector<double> r(static_cast<std::size_t>(*nj));
  for (int j = 0; j < *nj; ++j) r[static_cast<std::size_t>(j)] = r0 + (r1 - r0) * j / (*nj - 1);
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
  if (blending == "local-linear" && n_surfaces == 7 && *nj == 21) {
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
