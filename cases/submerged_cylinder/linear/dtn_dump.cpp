// segwave_dtn_dump CASE.toml OUT.txt -- the discrete linear operators of a free-surface
// case on its still-water grid (eta = 0), for the linear steady analysis of
// cases/submerged_cylinder/linear/linear_steady.py:
//   line 1: n (stations); line 2: the stations' x;
//   line 3: w_b, W at the stations for phi_s = 0 and U = 1 (the body condition alone);
//   then n lines, line j: W for phi_s = e_j and U = 0 (column j of the Dirichlet-to-
//   Neumann matrix S).
// The grid is the case's: a deck's generated grid, or a [body_grid] table's built grid with
// its held layers. W is computed as FlowSurfaceSolver::solve does at eta = 0: the variationally
// consistent flux R = K phi at the surface points over the lumped arc length. One
// factorisation, right-hand sides in batches.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "free_surface_case.hpp"
#include "segwave/coupling/moving_grid.hpp"
#include "segwave/flow/laplace.hpp"

using namespace segwave;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: segwave_dtn_dump CASE.toml OUT.txt\n";
    return 2;
  }
  try {
    const app::FreeSurfaceCase c = app::read_free_surface_case({argv[1], {}});
    // A [body_grid] case keeps its held near-body layers (as segwave run does); a deck case
    // is generated from its spec.
    const std::unique_ptr<coupling::MovingGrid> moving =
        c.body_grid ? std::make_unique<coupling::MovingGrid>(c.body_grid->grid, c.body_grid->outer,
                                                             c.body_grid->outer_point, c.flow.surface, c.flow.generation)
                    : std::make_unique<coupling::MovingGrid>(c.spec, c.flow.surface, c.flow.generation);
    const coupling::MovingGrid& grid = *moving;
    const grid::Linking& L = grid.linking();
    flow::BoundaryConditions bc(L.n_segments());
    bc.set(c.flow.body.sides, {flow::SideCondition::Kind::Body});
    bc.set(c.flow.surface, {flow::SideCondition::Kind::Potential});
    flow::LaplaceSolver laplace(L, bc);
    const grid::Coordinates& xy = grid.coordinates();
    laplace.assemble(xy);
    const std::vector<int>& ids = grid.station_points();
    const std::size_t n = ids.size();
    const std::vector<double> m = coupling::lumped_lengths(xy, ids);
    std::ofstream out(argv[2]);
    out << std::setprecision(17) << n << "\n";
    for (double x : grid.stations()) out << x << " ";
    out << "\n";
    auto write_w = [&](const std::vector<double>& phi) {
      const std::vector<double> R = laplace.reaction({phi, {}});
      for (std::size_t k = 0; k < n; ++k) out << R[ids[k]] / m[k] << " ";
      out << "\n";
    };
    flow::LaplaceData forced;
    forced.dirichlet.assign(xy.x.size(), 0.0);
    forced.flux = [](const flow::BoundaryEdge& e, double, double) { return e.condition.normal_derivative(1.0, e.nx); };
    write_w(laplace.solve(forced));
    constexpr std::size_t batch_size = 64;
    for (std::size_t j0 = 0; j0 < n; j0 += batch_size) {
      std::vector<flow::LaplaceData> batch;
      for (std::size_t j = j0; j < std::min(n, j0 + batch_size); ++j) {
        flow::LaplaceData d;
        d.dirichlet.assign(xy.x.size(), 0.0);
        d.dirichlet[ids[j]] = 1.0;
        batch.push_back(std::move(d));
      }
      for (const auto& phi : laplace.solve(batch)) write_w(phi);
    }
    if (!out.good()) {
      std::cerr << "segwave_dtn_dump: error writing " << argv[2] << "\n";
      return 1;
    }
    std::cerr << n << " stations, " << L.n_points() << " grid points\n";
  } catch (const std::exception& e) {
    std::cerr << "segwave_dtn_dump: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
