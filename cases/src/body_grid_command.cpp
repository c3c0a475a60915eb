// `segwave body-grid params.toml --out DIR`: the grid of a body under a free surface from
// parameters (grid/body_grid.hpp). Writes the deck (grid.inp), the grid (grid.xyz, grid.vtm,
// restart.sgw: `segwave plot DIR` draws it) and quality.json, and prints the sides' roles in
// the case files' notation.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "body_grid_input.hpp"
#include "commands.hpp"
#include "segment_blocks.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/body_grid.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/restart.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using grid::BodyGridParameters;

struct BodyGridOptions {
  std::string input;
  std::string out;
  int level = -1;  // -1: the file's
};

// The [body_grid] table of a parameter file or of a free-surface case file (its other
// tables belong to the case and are not read here).
BodyGridParameters read_parameters(const fs::path& file) {
  TomlDocument doc = TomlDocument::parse_file(file);
  TomlTable root = doc.root();
  for (const std::string& key : root.keys())
    if (key != "body_grid") root.allow(key);
  BodyGridParameters p;
  if (const auto t = root.table("body_grid", true)) p = read_body_grid_parameters(*t, file.parent_path());
  doc.finish();
  return p;
}

std::string role_list(const std::vector<grid::SideRef>& sides) {
  std::ostringstream o;
  o << '[';
  for (std::size_t k = 0; k < sides.size(); ++k) {
    std::string name(grid::side_name(sides[k].side));
    for (char& ch : name) ch = static_cast<char>(std::tolower(ch));
    o << (k ? ", " : "") << '[' << sides[k].segment + 1 << ", \"" << name << "\"]";
  }
  o << ']';
  return o.str();
}

nlohmann::json figures(const grid::QualityFigures& q) {
  return {{"cells", q.n_cells},
          {"folded_cells", q.n_folded},
          {"min_jacobian", q.min_jacobian},
          {"min_jacobian_cell", q.worst_cell},
          {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"min_scaled_jacobian_cell", q.worst_scaled_cell},
          {"max_skew_deg", q.max_skew_deg},
          {"max_aspect_ratio", q.max_aspect_ratio},
          {"max_skew_at_fixed_sides_deg", q.max_boundary_skew_deg}};
}

int run_body_grid(const BodyGridOptions& opt, std::ostream& out) {
  BodyGridParameters p = read_parameters(opt.input);
  if (opt.level >= 0) p.level = opt.level;
  const grid::BodyGrid bg = grid::build_body_grid(p);
  const grid::GeneratedGrid& G = bg.grid;
  const grid::BodyGridLayout& lay = bg.layout;
  const grid::BodyGridQuality& q = bg.quality;
  out << grid::section_label(p.section) << ", level " << p.level << ": " << G.linking.n_points() << " points, "
      << lay.body_points << " body points, " << lay.surface_stations << " surface stations (spacing "
      << lay.surface_spacing << "), " << lay.layer_rows << " near-body layers (" << lay.layer_thickness
      << " thick, first " << lay.first_layer << "); generated in " << G.generation.iterations << " iterations\n";
  out << "quality: " << grid::quality_summary(q.grid.overall) << "\n";
  out << "near-body layers: min scaled J " << q.layers.min_scaled_jacobian << ", max skew " << q.layers.max_skew_deg
      << " deg; on the body: min scaled J " << q.body_cells.min_scaled_jacobian << " (trailing-edge limit "
      << q.trailing_edge_limit << "), skew at the body " << q.body_cells.max_boundary_skew_deg << " deg\n";
  const grid::BodyGridRoles& r = bg.roles;
  out << "roles (case-file notation, segments from 1):\n"
      << "  surface = " << role_list(r.free_surface) << "\n"
      << "  body = " << role_list(r.body) << "   # the loop from the trailing edge\n";
  if (!r.wake.empty()) out << "  wake = " << role_list(r.wake) << "   # trailing edge to the outflow; B side above\n";
  out << "  inflow = " << role_list(r.inflow) << "\n  outflow = " << role_list(r.outflow) << "\n  bottom = "
      << role_list(r.bottom) << "\n";

  const fs::path dir(opt.out);
  fs::create_directories(dir);
  write_file_atomically(dir / "grid.inp", [&bg](std::ostream& deck) { deck << grid::body_grid_deck(bg); });
  grid::write_plot3d(dir / "grid.xyz", grid::grid_blocks(G.linking, G.xy));
  postprocess::write_vtm(dir, "grid", segment_blocks(G.linking, G.xy, "point_kind", [&G](int g) {
                           return g < 0 ? -1.0 : static_cast<double>(static_cast<int>(G.linking.kind(g)));
                         }));
  grid::write_restart(dir / "restart.sgw", G.spec, G.linking, G.xy);
  nlohmann::json j;
  j["input"] = opt.input;
  j["section"] = grid::section_label(p.section);
  j["level"] = p.level;
  j["points"] = G.linking.n_points();
  j["cells"] = q.grid.overall.n_cells;
  j["body_points"] = lay.body_points;
  j["surface_stations"] = lay.surface_stations;
  j["surface_spacing"] = lay.surface_spacing;
  j["layer_rows"] = lay.layer_rows;
  j["layer_thickness"] = lay.layer_thickness;
  j["first_layer"] = lay.first_layer;
  j["end_spacing"] = lay.end_spacing;
  j["middle_spacing"] = lay.middle_spacing;
  j["ring_intervals"] = lay.ring_intervals;
  j["iterations"] = G.generation.iterations;
  j["overall"] = figures(q.grid.overall);
  j["layers"] = figures(q.layers);
  j["body_cells"] = figures(q.body_cells);
  j["trailing_edge_limit"] = q.trailing_edge_limit;
  for (int seg = 0; seg < G.linking.n_segments(); ++seg) {
    auto f = figures(q.grid.segments[seg]);
    f["segment"] = seg + 1;
    f["role"] = grid::body_grid_segment_role(seg);
    f["max_growth_ratio"] = q.grid.segments[seg].max_growth_ratio;
    j["segments"].push_back(f);
  }
  for (const auto& [name, sides] : {std::pair{"surface", &r.free_surface}, {"body", &r.body}, {"wake", &r.wake},
                                    {"inflow", &r.inflow}, {"outflow", &r.outflow}, {"bottom", &r.bottom}})
    for (const grid::SideRef& s : *sides) j["roles"][name].push_back({s.segment + 1, grid::side_name(s.side)});
  write_file_atomically(dir / "quality.json", [&j](std::ostream& f) { f << j.dump(2) << "\n"; });
  out << "wrote " << (dir / "grid.inp").string() << ", grid.xyz, grid.vtm, restart.sgw, quality.json\n";
  return 0;
}

}  // namespace

Subcommand add_body_grid_command(CLI::App& parent) {
  auto opt = std::make_shared<BodyGridOptions>();
  CLI::App* sub = parent.add_subcommand(
      "body-grid",
      "Grid of a body under a free surface from parameters ([body_grid] table, docs/grid.md).\n"
      "  segwave body-grid params.toml --out dir [--level K]\n"
      "Writes grid.inp (deck), grid.xyz, grid.vtm, restart.sgw, quality.json; prints the sides' roles.");
  sub->add_option("input", opt->input, "TOML file with a [body_grid] table")->required();
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_option("--level", opt->level, "refinement level (overrides the file's)")->check(CLI::Range(0, 6));
  return {sub, [opt](std::ostream& out, std::ostream&) { return run_body_grid(*opt, out); }};
}

}  // namespace segwave::app
