#include "segwave/coupling/moving_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/Dense>

#include "segwave/core/error.hpp"
#include "segwave/grid/quality.hpp"

namespace segwave::coupling {
namespace {
// Relative singular value below which a direction of the grid prediction is dropped.
constexpr double kPredictionCut = 1e-2;
}  // namespace

MovingGrid::MovingGrid(grid::GridSpec spec, const std::vector<grid::SideRef>& surface, grid::GenerationOptions options)
    : spec_(std::move(spec)),
      linking_(grid::Linking::build(spec_)),
      generator_(linking_),
      options_(options) {
  xy_ = grid::initial_coordinates(spec_, linking_);
  for (const grid::SegmentSpec& seg : spec_.segments)
    for (const grid::SideSpec& sd : seg.sides) controlled_ = controlled_ || sd.kseg != 0;
  control_ = grid::control_functions(spec_, linking_, xy_);
  start(surface);
}

struct MovingGrid::Outer {
  Outer(grid::GeneratedGrid g, std::vector<int> map)
      : spec(std::move(g.spec)), linking(std::move(g.linking)), generator(linking), xy(std::move(g.xy)),
        point(std::move(map)) {
    for (const grid::SegmentSpec& seg : spec.segments)
      for (const grid::SideSpec& sd : seg.sides) controlled = controlled || sd.kseg != 0;
    control = grid::control_functions(spec, linking, xy);
  }
  grid::GridSpec spec;
  grid::Linking linking;
  grid::EllipticGenerator generator;
  grid::Coordinates xy;
  std::vector<int> point;     // per point of the whole grid: its point here, -1 held
  std::vector<int> stations;  // the stations' points here
  bool controlled = false;
  grid::ControlSet control;
};

MovingGrid::MovingGrid(grid::GeneratedGrid grid, grid::GeneratedGrid outer, std::vector<int> outer_point,
                       const std::vector<grid::SideRef>& surface, grid::GenerationOptions options)
    : spec_(std::move(grid.spec)),
      linking_(std::move(grid.linking)),
      generator_(linking_),
      options_(options),
      xy_(std::move(grid.xy)),
      control_(std::move(grid.control)),
      outer_(std::make_unique<Outer>(std::move(outer), std::move(outer_point))) {
  SEGWAVE_REQUIRE(outer_->point.size() == static_cast<std::size_t>(linking_.n_points()),
                  "free-surface grid: " << outer_->point.size() << " outer-point entries for "
                                        << linking_.n_points() << " points");
  start(surface);
  for (int g : ids_) {
    SEGWAVE_REQUIRE(outer_->point[g] >= 0, "free-surface grid: a surface point is held");
    outer_->stations.push_back(outer_->point[g]);
  }
}

MovingGrid::~MovingGrid() = default;

void MovingGrid::start(const std::vector<grid::SideRef>& surface) {
  std::vector<std::string> problems;
  for (const grid::SideRef& s : surface) {
    if (s.segment < 0 || s.segment >= spec_.n_segments()) {
      problems.push_back("free surface: segment " + std::to_string(s.segment + 1) + " does not exist");
      continue;
    }
    if (!spec_.segments[s.segment].side(s.side).fixed())
      problems.push_back("free surface: " + grid::side_label(s) + " is not a fixed side");
  }
  if (surface.empty()) problems.push_back("free surface: no sides given");
  if (!problems.empty()) throw InputError(spec_.source, std::move(problems));

  for (const grid::SideRef& s : surface)
    for (int g : linking_.side_points(s))
      if (std::find(ids_.begin(), ids_.end(), g) == ids_.end()) ids_.push_back(g);
  std::sort(ids_.begin(), ids_.end(), [&](int a, int b) { return xy_.x[a] < xy_.x[b]; });
  for (int g : ids_) {
    x_.push_back(xy_.x[g]);
    y0_.push_back(xy_.y[g]);
  }
  for (std::size_t k = 1; k < x_.size(); ++k)
    if (!(x_[k] > x_[k - 1])) {
      std::ostringstream m;
      m << "free surface: two surface points have the same x = " << x_[k]
        << " (the free surface must be single-valued in x)";
      throw InputError(spec_.source, {m.str()});
    }
  if (!outer_) {  // a built grid with held points comes generated
    const auto r = generator_.generate(control_, xy_, options_);
    SEGWAVE_REQUIRE(r.converged, "free-surface grid: the initial grid did not converge in " << r.iterations
                                                                                          << " iterations");
  }
  const grid::GridQuality q = grid::grid_quality(spec_, linking_, xy_);
  SEGWAVE_REQUIRE(!q.folded(), "free-surface grid: the initial grid folds at " << q.overall.worst_cell);
  orientation_ = q.orientation;
}

void MovingGrid::set_prediction(int depth) {
  prediction_depth_ = depth;
  while (static_cast<int>(converged_.size()) > std::max(depth, 0)) converged_.pop_back();
}

bool MovingGrid::predict(const std::vector<double>& eta, grid::Coordinates& part) const {
  const std::size_t m = converged_.size();
  if (prediction_depth_ < 2 || m < 2) return false;
  const Converged& c0 = converged_.front();
  const Eigen::Index ns = static_cast<Eigen::Index>(eta.size()), nc = static_cast<Eigen::Index>(m - 1);
  Eigen::MatrixXd d(ns, nc);
  Eigen::VectorXd e(ns);
  for (Eigen::Index k = 0; k < ns; ++k) {
    e[k] = eta[k] - c0.eta[k];
    for (Eigen::Index i = 0; i < nc; ++i) d(k, i) = converged_[i + 1].eta[k] - c0.eta[k];
  }
  // Least squares by the SVD; directions with a singular value below kPredictionCut of the
  // largest are dropped (they would amplify the grids' own convergence error).
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(d, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(kPredictionCut);
  const Eigen::VectorXd c = svd.solve(e);
  if (!c.allFinite()) return false;
  for (std::size_t g = 0; g < part.x.size(); ++g) {
    double x = c0.xy.x[g], y = c0.xy.y[g];
    for (Eigen::Index i = 0; i < nc; ++i) {
      x += c[i] * (converged_[i + 1].xy.x[g] - c0.xy.x[g]);
      y += c[i] * (converged_[i + 1].xy.y[g] - c0.xy.y[g]);
    }
    part.x[g] = x;
    part.y[g] = y;
  }
  return true;
}

grid::GenerationResult MovingGrid::generate_part(grid::Coordinates& part, const std::vector<double>& eta) {
  if (outer_) {
    Outer& o = *outer_;
    for (std::size_t k = 0; k < ids_.size(); ++k) part.y[o.stations[k]] = eta[k];
    if (o.controlled) o.control = grid::control_functions(o.spec, o.linking, part);
    return o.generator.generate(o.control, part, options_);
  }
  for (std::size_t k = 0; k < ids_.size(); ++k) part.y[ids_[k]] = eta[k];
  // The control follows the surface only if it is defined from moving sides.
  if (controlled_) control_ = grid::control_functions(spec_, linking_, part);
  return generator_.generate(control_, part, options_);
}

grid::Coordinates MovingGrid::whole_grid(const grid::Coordinates& part, const std::vector<double>& eta) const {
  if (!outer_) return part;
  // Held points: the outer part placed in the whole grid.
  grid::Coordinates whole = xy_;
  for (std::size_t k = 0; k < ids_.size(); ++k) whole.y[ids_[k]] = eta[k];
  for (std::size_t g = 0; g < outer_->point.size(); ++g)
    if (const int o = outer_->point[g]; o >= 0) whole.x[g] = part.x[o], whole.y[g] = part.y[o];
  return whole;
}

grid::GenerationResult MovingGrid::regenerate(const std::vector<double>& eta) {
  SEGWAVE_REQUIRE(eta.size() == ids_.size(),
                  "free surface: " << eta.size() << " elevations for " << ids_.size() << " stations");
  const grid::Coordinates& last = outer_ ? outer_->xy : xy_;  // the regenerated part's last grid
  grid::Coordinates part = last, trial;
  grid::GenerationResult r;
  int failed_iterations = 0;  // of a predicted start the generator failed from
  bool done = false;
  if (predict(eta, part)) {
    try {
      r = generate_part(part, eta);
      if (r.converged) {
        trial = whole_grid(part, eta);
        done = !grid::has_folded_cell(linking_, trial, orientation_);
      }
    } catch (const NumericalError&) {
    }
    if (!done) {
      failed_iterations = r.iterations;
      part = last;
    }
  }
  if (!done) {
    r = generate_part(part, eta);
    r.iterations += failed_iterations;
    if (!r.converged)
      throw NumericalError("free-surface grid: regeneration did not converge in " + std::to_string(r.iterations) +
                           " iterations (last change " + std::to_string(r.history.back().max_change) + ")");
    trial = whole_grid(part, eta);
    if (grid::has_folded_cell(linking_, trial, orientation_)) {
      const grid::GridQuality q = grid::grid_quality(spec_, linking_, trial);
      throw NumericalError("free-surface grid folds: " + std::to_string(q.overall.n_folded) + " cells, the worst at " +
                           q.overall.worst_cell);
    }
  }
  xy_ = std::move(trial);
  if (outer_) outer_->xy = part;
  if (prediction_depth_ >= 2) {
    if (static_cast<int>(converged_.size()) >= prediction_depth_) converged_.pop_back();
    converged_.push_front({eta, std::move(part)});
  }
  return r;
}

void MovingGrid::restore(const grid::Coordinates& xy, const std::string& source) {
  const std::size_t n = xy_.x.size();
  if (xy.x.size() != n || xy.y.size() != n)
    throw InputError(source, {source + ": the recorded grid has " + std::to_string(xy.x.size()) + " points, this case's " +
                              std::to_string(n)});
  for (std::size_t g = 0; g < n; ++g)
    if (!std::isfinite(xy.x[g]) || !std::isfinite(xy.y[g]))
      throw InputError(source, {source + ": the recorded grid has a non-finite point (" + std::to_string(g) + ")"});
  for (std::size_t k = 0; k < ids_.size(); ++k)
    if (xy.x[ids_[k]] != x_[k])
      throw InputError(source, {source + ": the recorded grid's surface points are not this case's stations"});
  if (grid::has_folded_cell(linking_, xy, orientation_))
    throw InputError(source, {source + ": the recorded grid folds"});
  xy_ = xy;
  if (outer_)
    for (std::size_t g = 0; g < n; ++g)
      if (const int o = outer_->point[g]; o >= 0) outer_->xy.x[o] = xy.x[g], outer_->xy.y[o] = xy.y[g];
  drop_factorisation();
}

void MovingGrid::drop_factorisation() {
  converged_.clear();
  generator_.drop_factorisation();
  if (outer_) outer_->generator.drop_factorisation();
}

}  // namespace segwave::coupling
