#pragma once
/// A segmented grid whose free-surface sides move: the points of the named fixed sides
/// keep their x (the free-surface stations) and take y = eta(x); the rest of the grid is
/// regenerated with the elliptic generator, its pattern, symbolic analysis and last
/// factorisation kept across calls (every stage of every time step). The generator starts
/// from a prediction of the new grid made from the last converged grids (set_prediction),
/// or from the last grid; it iterates to the same convergence test either way.
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/generated_grid.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::coupling {

class MovingGrid {
 public:
  /// The surface sides must be fixed sides whose points (merged across the overlaps)
  /// have strictly increasing x; throws InputError naming the side otherwise. The grid is
  /// generated once here (from the spec's initialisation) with `options`.
  MovingGrid(grid::GridSpec spec, const std::vector<grid::SideRef>& surface, grid::GenerationOptions options);
  /// A grid with held points built elsewhere (grid/body_grid.hpp: BodyGrid::outer and
  /// outer_point): `grid` is the whole grid, `outer` the part that regenerates, with its own
  /// spec whose surface sides are `surface` too; outer_point maps every point of grid to its
  /// point in outer, or -1 for a held point, which never moves. The control of outer follows
  /// its spacing-control sides as for a spec. The grid is taken as generated.
  MovingGrid(grid::GeneratedGrid grid, grid::GeneratedGrid outer, std::vector<int> outer_point,
             const std::vector<grid::SideRef>& surface, grid::GenerationOptions options);
  ~MovingGrid();
  MovingGrid(const MovingGrid&) = delete;
  MovingGrid& operator=(const MovingGrid&) = delete;

  /// x of the free-surface points, strictly increasing (m).
  const std::vector<double>& stations() const { return x_; }
  /// Global point index of each station.
  const std::vector<int>& station_points() const { return ids_; }
  /// Still-water y of the surface points as given in the spec.
  const std::vector<double>& still_level() const { return y0_; }

  /// Moves the surface to y = eta and regenerates. Throws NumericalError if the grid does
  /// not converge or folds; the grid then stays at the last good state.
  grid::GenerationResult regenerate(const std::vector<double>& eta);

  /// The start of each regeneration: with depth >= 2, the free points of the last
  /// converged grid X_0 moved by the combination sum c_i (X_i - X_0) of the differences to
  /// the depth - 1 converged grids before it whose surface differences eta_i - eta_0 best
  /// fit the new eta - eta_0 (least squares over the stations): a linear extrapolation of
  /// the grid in its surface, exact where the grid depends linearly on eta; with fewer
  /// grids kept, or depth < 2, the last grid itself. A start from which the generator
  /// fails is retried from the last grid. Default 4.
  void set_prediction(int depth);
  int prediction() const { return prediction_depth_; }

  /// Continues from a recorded grid (a checkpoint's): its surface points must be the
  /// stations, its points finite and its cells not folded; throws InputError naming
  /// `source` otherwise. The factorisation is dropped (see drop_factorisation). With held
  /// points the regenerated part takes the recorded grid's points too.
  void restore(const grid::Coordinates& xy, const std::string& source);
  /// The next regeneration starts without a factorisation and without earlier grids to
  /// predict from, as a restored grid does: called where a checkpoint is written, so that
  /// the run after it equals a resumed one.
  void drop_factorisation();

  const grid::GridSpec& spec() const { return spec_; }
  const grid::Linking& linking() const { return linking_; }
  const grid::Coordinates& coordinates() const { return xy_; }

 private:
  // The checks of the surface sides, the stations, the first generation with control_ (not
  // for a grid with held points, which comes generated) and its quality.
  void start(const std::vector<grid::SideRef>& surface);
  // The predicted start of the regenerated part for eta into part; false without one.
  bool predict(const std::vector<double>& eta, grid::Coordinates& part) const;
  // Sets the surface of the regenerated part to eta and generates from part.
  grid::GenerationResult generate_part(grid::Coordinates& part, const std::vector<double>& eta);
  // The whole grid with the regenerated part `part` and the surface at eta.
  grid::Coordinates whole_grid(const grid::Coordinates& part, const std::vector<double>& eta) const;
  grid::GridSpec spec_;
  grid::Linking linking_;
  grid::EllipticGenerator generator_;
  grid::GenerationOptions options_;
  grid::Coordinates xy_;
  std::vector<int> ids_;
  std::vector<double> x_, y0_;
  int orientation_ = 1;        ///< of the first grid; a regenerated grid must keep it
  bool controlled_ = false;    ///< some side has KSEG != 0: recompute the control per call
  grid::ControlSet control_;   ///< the control functions when they do not depend on the surface
  struct Outer;                 ///< the regenerated part of a grid with held points
  std::unique_ptr<Outer> outer_;
  /// A converged grid of the regenerated part (the outer part with held points) and its surface.
  struct Converged {
    std::vector<double> eta;
    grid::Coordinates xy;
  };
  int prediction_depth_ = 4;
  std::deque<Converged> converged_;  ///< the last prediction_depth_ converged grids, newest first
};

}  // namespace segwave::coupling
