// segwave grid: generate a segmented grid from a deck, a TOML case or a restart file.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "grid_generation.hpp"
#include "grid_input.hpp"
#include "progress_line.hpp"
#include "segment_blocks.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/quality.hpp"
#include "segwave/grid/restart.hpp"
#include "segwave/postprocess/cgns.hpp"
#include "segwave/postprocess/vtk.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using namespace segwave::grid;

struct GridOptions {
  std::string input;
  std::string restart;
  std::string out;
  std::string solver = "auto";
  double tolerance = 1e-9;
  int max_iterations = 200;
  bool no_control = false;
  int log_every = 0;
};

nlohmann::json figures_json(const QualityFigures& q) {
  return {{"cells", q.n_cells},
          {"folded_cells", q.n_folded},
          {"min_jacobian", q.min_jacobian},
          {"min_jacobian_cell", q.worst_cell},
          {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"max_skew_deg", q.max_skew_deg},
          {"max_aspect_ratio", q.max_aspect_ratio},
          {"max_growth_ratio", q.max_growth_ratio},
          {"max_skew_at_fixed_sides_deg", q.max_boundary_skew_deg}};
}

// "iteration 37/200  max change 4.2e-06 (to 1e-09)  [#######.............]  12 s": the bar is
// the share of the way from the first change down to the tolerance, on a log scale.
std::string generation_progress(int iteration, int limit, double change, double first, double target,
                                double seconds) {
  const double span = std::log(first / target), done = std::log(first / change);
  const double fraction = span > 0 && std::isfinite(done) ? std::clamp(done / span, 0.0, 1.0) : 0.0;
  const int width = 20, filled = static_cast<int>(std::lround(fraction * width));
  std::ostringstream t;
  t << "iteration " << iteration << "/" << limit << "  max change " << std::scientific << std::setprecision(1)
    << change << " (to " << std::setprecision(0) << target << ")  [" << std::string(filled, '#')
    << std::string(width - filled, '.') << "]  " << std::fixed << std::setprecision(0) << seconds << " s";
  return t.str();
}

std::vector<postprocess::StructuredBlock> vtk_blocks(const Linking& L, const Coordinates& xy) {
  std::vector<postprocess::StructuredBlock> blocks = segment_blocks(L, xy);
  add_point_kinds(blocks, L);
  return blocks;
}

int run_grid(const GridOptions& opt, std::ostream& out, std::ostream& err) {
  // 1. Input: everything is read and checked before anything is written.
  GridSpec spec;
  std::vector<Plot3dBlock> warm;
  if (!opt.restart.empty()) {
    RestartState st = read_restart(opt.restart);
    spec = std::move(st.spec);
    warm = std::move(st.blocks);
    if (!opt.input.empty()) {
      Deck mods = read_deck(opt.input);
      SEGWAVE_REQUIRE(mods.restart, opt.input << ": a restart run needs INT = 1 on card (1)");
      spec.sor = mods.spec.sor;
      apply_control_modifications(spec, mods.modifications, opt.input);
      out << "restart from " << opt.restart << " with " << mods.modifications.size()
          << " control modification card(s) from " << opt.input << "\n";
    }
  } else {
    SEGWAVE_REQUIRE(!opt.input.empty(), "give an input file (deck or .toml) or --restart <file>");
    spec = read_grid_input(opt.input);
  }
  GeneratedGrid g = prepare_grid(std::move(spec), warm);
  const Linking& linking = g.linking;
  const Coordinates& xy = g.xy;
  out << "segments " << linking.n_segments() << ", points " << linking.n_points() << " (free " << linking.n_free()
      << "), cells " << linking.cells().size() << ", irregular junctions " << linking.junction_polygons().size()
      << "\n";

  // 2. Generation.
  GenerationOptions go;
  SEGWAVE_REQUIRE(opt.solver == "auto" || opt.solver == "fast" || opt.solver == "newton" || opt.solver == "sor",
                  "--solver " << opt.solver << ": use 'auto', 'fast', 'newton' or 'sor'");
  go.solver = opt.solver == "sor"      ? SolverKind::Sor
              : opt.solver == "newton" ? SolverKind::NewtonKrylov
              : opt.solver == "auto"   ? SolverKind::Automatic
                                       : SolverKind::PicardLu;
  go.tolerance = opt.tolerance;
  go.max_iterations = opt.max_iterations;
  go.sor = g.spec.sor;
  go.log_every = opt.log_every > 0 ? opt.log_every : (go.solver == SolverKind::Sor ? 10 : 1);
  out << "convergence record (" << opt.solver << "): iteration, max change, max relative change\n";
  // Progress on stderr for generations longer than a second; the record goes to out around it.
  ProgressLine bar(err);
  go.log = &bar.log(out);
  const bool relative_test = go.solver == SolverKind::Sor && !go.sor_absolute_test;
  const int limit = go.solver == SolverKind::Sor ? go.sor.max_iterations : go.max_iterations;
  const double target = relative_test ? go.sor.e2 : go.tolerance;
  const auto started = std::chrono::steady_clock::now();
  double first_change = -1.0;
  std::string last_text;
  go.progress = [&](const IterationRecord& r) {
    const double change = relative_test ? r.max_relative_change : r.max_change;
    if (first_change < 0) first_change = change;
    last_text = generation_progress(r.iteration, limit, change, first_change, target,
                                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    bar.update(last_text);
  };
  const GenerationResult& res = generate_grid(g, go, opt.no_control);
  bar.update(last_text, true);
  bar.finish();
  out << (res.converged ? "converged" : "NOT converged") << " after " << res.iterations << " iterations in "
      << std::setprecision(3) << res.seconds << " s\n";
  if (!res.converged)
    err << "segwave grid: warning: not converged within the iteration limit; the grid is written as it stands "
           "(restart from it to continue)\n";

  // 3. Quality; a folded grid is a failure, written aside for inspection only.
  const GridQuality q = grid_quality(g.spec, linking, xy);
  fs::create_directories(opt.out);
  if (q.folded()) {
    write_plot3d(fs::path(opt.out) / "folded.xyz", grid_blocks(linking, xy));
    postprocess::write_vtm(opt.out, "folded", vtk_blocks(linking, xy));
    throw NumericalError("the grid folds: " + std::to_string(q.overall.n_folded) +
                         " cells with a non-positive Jacobian, the worst at " + q.overall.worst_cell +
                         " (min J " + std::to_string(q.overall.min_jacobian) + "); written to " +
                         (fs::path(opt.out) / "folded.vtm").string() + " for inspection");
  }
  for (int s = 0; s < linking.n_segments(); ++s)
    out << "segment " << s + 1 << ": " << quality_summary(q.segments[s]) << "\n";
  out << "overall: " << quality_summary(q.overall) << "\n";

  // 4. Outputs.
  const fs::path dir(opt.out);
  write_plot3d(dir / "grid.xyz", grid_blocks(linking, xy));
  postprocess::write_vtm(dir, "grid", vtk_blocks(linking, xy));
  postprocess::write_cgns(dir / "grid.cgns", g.spec, linking, xy, {{}, {}, {postprocess::point_kind_field(linking)}});
  write_restart(dir / "restart.sgw", g.spec, linking, xy);
  nlohmann::json j;
  j["input"] = opt.restart.empty() ? opt.input : opt.restart;
  j["solver"] = opt.solver;
  j["solver_used"] = res.used == SolverKind::Sor            ? "sor"
                     : res.used == SolverKind::NewtonKrylov ? "newton"
                                                            : "fast";
  j["discarded_newton_iterations"] = res.discarded_newton_iterations;
  j["converged"] = res.converged;
  j["iterations"] = res.iterations;
  j["factorisations"] = res.n_factorisations;
  j["seconds"] = res.seconds;
  j["final_max_change"] = res.history.empty() ? 0.0 : res.history.back().max_change;
  j["points"] = linking.n_points();
  j["free_points"] = linking.n_free();
  j["irregular_junctions"] = linking.junction_polygons().size();
  j["overall"] = figures_json(q.overall);
  for (int s = 0; s < linking.n_segments(); ++s) {
    auto f = figures_json(q.segments[s]);
    f["segment"] = s + 1;
    j["segments"].push_back(f);
  }
  write_file_atomically(dir / "quality.json", [&](std::ostream& f) { f << j.dump(2) << "\n"; });
  write_file_atomically(dir / "convergence.csv", [&](std::ostream& conv) {
    conv << "iteration,max_change,max_relative_change,factorised\n" << std::setprecision(6);
    for (const auto& r : res.history)
      conv << r.iteration << ',' << r.max_change << ',' << r.max_relative_change << ',' << r.refactorised << '\n';
  });
  out << "wrote " << (dir / "grid.xyz").string() << ", " << (dir / "grid.vtm").string() << ", "
      << (dir / "grid.cgns").string() << ", "
      << (dir / "quality.json").string() << ", " << (dir / "restart.sgw").string() << "\n";
  return 0;
}

}  // namespace

Subcommand add_grid_command(CLI::App& parent) {
  auto opt = std::make_shared<GridOptions>();
  CLI::App* sub = parent.add_subcommand(
      "grid",
      "Generate a segmented boundary-fitted grid.\n"
      "  segwave grid deck.inp --out dir            INMESH card deck, initial run (INT = 0)\n"
      "  segwave grid case.toml --out dir           TOML case file (docs/grid.md)\n"
      "  segwave grid --restart dir/restart.sgw [mods.inp] --out dir2   restart run, cards (1) and (5)\n"
      "Writes grid.xyz (Plot3D), grid.vtm (ParaView), grid.cgns (CGNS, docs/interop.md), quality.json,\n"
      "convergence.csv, restart.sgw.");
  sub->add_option("input", opt->input, "deck or .toml case (with --restart: the INT = 1 deck of cards (5))");
  sub->add_option("--restart", opt->restart, "restart file of an earlier run (its mesh is the initial guess)");
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_option("--solver", opt->solver,
                  "auto (default: newton, and fast from the starting grid where newton stalls), fast (Picard with "
                  "a kept sparse LU), newton (Newton-Krylov with algebraic multigrid; not robust on strongly "
                  "controlled grids) or sor (INMESH point SOR)")
      ->check(CLI::IsMember({"auto", "fast", "newton", "sor"}));
  // Ranges said as the program reads them (CLI11's own range text is for doubles).
  const CLI::Validator tolerance(
      [](std::string& v) {
        double x = 0;
        return CLI::detail::lexical_cast(v, x) && std::isfinite(x) && x > 0 && x <= 1
                   ? std::string()
                   : "'" + v + "': the tolerance must be a number in (0, 1]";
      },
      "(0, 1]");
  sub->add_option("--tolerance", opt->tolerance, "auto, fast and newton solvers: converged when the max point change < this")
      ->check(tolerance);
  sub->add_option("--max-iterations", opt->max_iterations, "fast solver iteration limit (SOR uses MAX of card (1))")
      ->check(CLI::Range(1, 1000000));
  sub->add_flag("--no-control", opt->no_control, "ignore KSEG/KSID: Laplace generation (P = Q = 0)");
  sub->add_option("--log-every", opt->log_every, "print the record every N iterations after the first 10")
      ->check(CLI::Range(1, 1000000));
  return {sub, [opt](std::ostream& out, std::ostream& err) { return run_grid(*opt, out, err); }};
}

}  // namespace segwave::app
