#include "segwave/grid/elliptic.hpp"

#include <umfpack.h>

#include <Eigen/Dense>

#include <algorithm>
#include <deque>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include "segwave/core/error.hpp"
#include "segwave/core/shared_library.hpp"
#include "segwave/grid/amg.hpp"
#include "fgmres.hpp"

namespace segwave::grid {
namespace {

constexpr int kSW = 0, kS = 1, kSE = 2, kW = 3, kP = 4, kE = 5, kNW = 6, kN = 7, kNE = 8;

// Coefficients c of sum_k c_k x_k = 0 (same c for y) at one interior point, from the
// current stencil values: the lagged (Picard) linearisation of the generation equations.
inline void winslow_coefficients(const double* X, const double* Y, double phi, double psi, double* c) {
  const double xxi = 0.5 * (X[kE] - X[kW]), yxi = 0.5 * (Y[kE] - Y[kW]);
  const double xeta = 0.5 * (X[kN] - X[kS]), yeta = 0.5 * (Y[kN] - Y[kS]);
  const double a = xeta * xeta + yeta * yeta;
  const double b = xxi * xeta + yxi * yeta;
  const double g = xxi * xxi + yxi * yxi;
  c[kP] = -2.0 * (a + g);
  c[kE] = a * (1.0 + 0.5 * phi);
  c[kW] = a * (1.0 - 0.5 * phi);
  c[kN] = g * (1.0 + 0.5 * psi);
  c[kS] = g * (1.0 - 0.5 * psi);
  c[kNE] = c[kSW] = -0.5 * b;
  c[kNW] = c[kSE] = 0.5 * b;
}

// Stencil values and coefficients of interior point g in its host segment; throws on a
// degenerate stencil (coincident points), naming the point.
inline void interior_equation(const Linking& L, const ControlSet& control, const Coordinates& xy, int g, double* X,
                              double* Y, double* c, double* control_at = nullptr) {
  const auto& st = L.stencil(g);
  for (int k = 0; k < 9; ++k) {
    X[k] = xy.x[st[k]];
    Y[k] = xy.y[st[k]];
  }
  const LocalPoint h = L.host(g);
  const std::size_t li = static_cast<std::size_t>(h.j * L.il(h.segment) + h.i);
  winslow_coefficients(X, Y, control[h.segment].phi[li], control[h.segment].psi[li], c);
  if (control_at) control_at[0] = control[h.segment].phi[li], control_at[1] = control[h.segment].psi[li];
  if (!(c[kP] < 0))
    throw NumericalError("grid generation: degenerate stencil at segment " + std::to_string(h.segment + 1) +
                         ", point (" + std::to_string(h.i + 1) + ", " + std::to_string(h.j + 1) +
                         ") (coincident points)");
}

// Spacing-control value along one controlling distribution of points.
std::vector<double> spacing_control(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  std::vector<double> s(n, 0.0), f(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double d1 = 0.5 * (s[k + 1] - s[k - 1]);
    f[k] = d1 > 0 ? -(s[k + 1] - 2.0 * s[k] + s[k - 1]) / d1 : 0.0;
  }
  if (n >= 3) {
    f[0] = f[1];
    f[n - 1] = f[n - 2];
  }
  return f;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void log_line(const GenerationOptions& o, const IterationRecord& r, bool last) {
  if (o.progress) o.progress(r);
  if (!o.log) return;
  if (r.iteration > 10 && r.iteration % std::max(o.log_every, 1) != 0 && !last) return;
  *o.log << std::setw(8) << r.iteration << std::scientific << std::setprecision(3) << std::setw(14) << r.max_change
         << std::setw(14) << r.max_relative_change << (r.refactorised ? "  factorised" : "") << std::defaultfloat
         << '\n';
}

}  // namespace

ControlSet laplace_control(const Linking& linking) {
  ControlSet c(static_cast<std::size_t>(linking.n_segments()));
  for (int s = 0; s < linking.n_segments(); ++s) {
    c[s].phi.assign(static_cast<std::size_t>(linking.il(s) * linking.jl(s)), 0.0);
    c[s].psi.assign(c[s].phi.size(), 0.0);
  }
  return c;
}

ControlSet control_functions(const GridSpec& spec, const Linking& linking, const Coordinates& xy) {
  ControlSet c = laplace_control(linking);
  for (int s = 0; s < linking.n_segments(); ++s) {
    const SegmentSpec& seg = spec.segments[s];
    const int il = seg.il, jl = seg.jl;
    auto side_control = [&](Side side) {
      const SideSpec& sd = seg.side(side);
      const int n = seg.n_side_points(side);
      if (sd.kseg == 0) return std::vector<double>(static_cast<std::size_t>(n), 0.0);
      const auto ids = linking.side_points(SideRef{sd.kseg - 1, static_cast<Side>(std::abs(sd.ksid))});
      std::vector<Point> p;
      for (int g : ids) p.push_back({xy.x[g], xy.y[g]});
      if (sd.ksid < 0) std::reverse(p.begin(), p.end());
      return spacing_control(p);
    };
    const auto psi_w = side_control(Side::West), psi_e = side_control(Side::East);
    const auto phi_s = side_control(Side::South), phi_n = side_control(Side::North);
    for (int j = 0; j < jl; ++j)
      for (int i = 0; i < il; ++i) {
        const double ti = static_cast<double>(i) / (il - 1), tj = static_cast<double>(j) / (jl - 1);
        c[s].psi[j * il + i] = (1 - ti) * psi_w[j] + ti * psi_e[j];
        c[s].phi[j * il + i] = (1 - tj) * phi_s[i] + tj * phi_n[i];
      }
  }
  return c;
}

// UMFPACK's functions, from the library loaded when the first LU factorisation is made
// (SharedLibrary): a grid that Newton-Krylov generates never loads UMFPACK and its BLAS.
namespace {
struct Umfpack {
  decltype(&umfpack_di_defaults) defaults;
  decltype(&umfpack_di_symbolic) symbolic;
  decltype(&umfpack_di_numeric) numeric;
  decltype(&umfpack_di_solve) solve;
  decltype(&umfpack_di_free_symbolic) free_symbolic;
  decltype(&umfpack_di_free_numeric) free_numeric;
};

const Umfpack& umfpack() {
  static const Umfpack api = [] {
    const SharedLibrary lib(SEGWAVE_UMFPACK_LIBRARY, "grid generation with the LU solver (UMFPACK)");
    return Umfpack{SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_defaults),
                   SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_symbolic),
                   SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_numeric),
                   SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_solve),
                   SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_free_symbolic),
                   SEGWAVE_LIBRARY_FUNCTION(lib, umfpack_di_free_numeric)};
  }();
  return api;
}
}  // namespace

// UMFPACK LU of the linearised system: symbolic analysis once per pattern, numeric
// factorisations on demand, solves with the transposed CSR (= CSC of the transpose).
struct EllipticGenerator::Factor {
  void* symbolic = nullptr;
  void* numeric = nullptr;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  std::vector<double> values;  ///< the matrix values of the current numeric factorisation
  Factor() {
    umfpack().defaults(control);
    control[UMFPACK_IRSTEP] = 0;  // the outer iteration corrects; refinement would cost a solve
  }
  ~Factor() {
    if (numeric) umfpack().free_numeric(&numeric);
    if (symbolic) umfpack().free_symbolic(&symbolic);
  }
  void analyse(int n, const std::vector<int>& row_ptr, const std::vector<int>& col, const std::vector<double>& a) {
    if (symbolic) return;
    const int status = umfpack().symbolic(n, n, row_ptr.data(), col.data(), a.data(), &symbolic, control, info);
    SEGWAVE_REQUIRE(status == UMFPACK_OK, "UMFPACK symbolic analysis failed (status " << status << ")");
  }
  void factorise(const std::vector<int>& row_ptr, const std::vector<int>& col, const std::vector<double>& a) {
    if (numeric) umfpack().free_numeric(&numeric);
    const int status = umfpack().numeric(row_ptr.data(), col.data(), a.data(), symbolic, &numeric, control, info);
    if (status != UMFPACK_OK) {
      if (numeric) umfpack().free_numeric(&numeric);
      throw NumericalError("grid generation: the linearised system is singular (UMFPACK status " +
                           std::to_string(status) + "); the grid is degenerate (coincident points?)");
    }
    values = a;
    factor_cost = kFactorisationWeight * info[UMFPACK_FLOPS];
  }
  void solve(const std::vector<int>& row_ptr, const std::vector<int>& col, const std::vector<double>& b,
             std::vector<double>& x) {
    umfpack().solve(UMFPACK_At, row_ptr.data(), col.data(), values.data(), x.data(), b.data(), numeric, control,
                     info);
    solve_cost = info[UMFPACK_SOLVE_FLOPS];
  }

  // The cost of a factorisation, in flops of a back-substitution (UMFPACK's counts:
  // deterministic, so that the renewals, and with them the grids, repeat bit for bit).
  // A factorisation flop costs kFactorisationWeight of a solve flop (dense blocks against
  // memory-bound triangular solves: 1.7 against 4.0 ns on the Duncan study's level-2 grid,
  // docs/benchmarks.md).
  static constexpr double kFactorisationWeight = 0.43;
  double factor_cost = 0.0;   ///< weighted flops of the last numeric factorisation
  double solve_cost = 0.0;    ///< flops of the last solve (one right-hand side)
  /// After a chord step that contracted the change only by `ratio` (from `change`, to
  /// `tolerance`): renew when the steps still needed at that ratio cost more than a
  /// factorisation (a step: two solves).
  bool renew_stalled(double ratio, double change, double tolerance) const {
    if (!(ratio < 1.0)) return true;
    const double steps = std::ceil(std::log(tolerance / change) / std::log(ratio));
    return steps * 2.0 * solve_cost > factor_cost;
  }
};

// What Newton's method keeps across iterations and calls: the multigrid hierarchy of its
// preconditioner, the matrix that hierarchy was built from, and the Krylov workspace.
struct EllipticGenerator::NewtonState {
  AmgHierarchy amg;
  std::vector<double> built_from;  ///< (Jxx + Jyy) / 2 at the last multigrid setup or refresh
  int krylov_after_setup = -1;     ///< Krylov steps of the first solve after the last setup (-1: none yet)
  int krylov_last = 0;             ///< Krylov steps of the last solve
  std::vector<double> rhs, step, tx, ty;
  detail::FgmresWorkspace krylov;
};

EllipticGenerator::EllipticGenerator(const Linking& linking) : linking_(&linking) { build_pattern(); }
EllipticGenerator::~EllipticGenerator() = default;

void EllipticGenerator::drop_factorisation() {
  if (factor_ && factor_->numeric) umfpack().free_numeric(&factor_->numeric);
}
EllipticGenerator::EllipticGenerator(EllipticGenerator&&) noexcept = default;
EllipticGenerator& EllipticGenerator::operator=(EllipticGenerator&&) noexcept = default;

void EllipticGenerator::build_pattern() {
  const Linking& L = *linking_;
  const int n = L.n_free();
  free_.assign(static_cast<std::size_t>(n), -1);
  for (int g = 0; g < L.n_points(); ++g)
    if (L.unknown(g) >= 0) free_[L.unknown(g)] = g;
  // Entries per row as (column, slot id); slot ids index pos_ (interior) or nb_pos_ (irregular).
  row_ptr_.assign(static_cast<std::size_t>(n) + 1, 0);
  pos_.assign(static_cast<std::size_t>(n) * 9, -1);
  diag_pos_.assign(static_cast<std::size_t>(n), -1);
  nb_pos_.clear();
  col_.clear();
  std::vector<std::pair<int, int>> entries;
  for (int u = 0; u < n; ++u) {
    const int g = free_[u];
    entries.clear();
    if (L.kind(g) == PointKind::Interior) {
      const auto& st = L.stencil(g);
      for (int k = 0; k < 9; ++k)
        if (L.unknown(st[k]) >= 0) entries.push_back({L.unknown(st[k]), k});
    } else {
      entries.push_back({u, kP});
      const auto nb = L.irregular_neighbours(g);
      const int base = static_cast<int>(nb_pos_.size());
      nb_pos_.resize(nb_pos_.size() + nb.size(), -1);
      for (std::size_t m = 0; m < nb.size(); ++m)
        if (L.unknown(nb[m]) >= 0) entries.push_back({L.unknown(nb[m]), 9 + base + static_cast<int>(m)});
    }
    std::sort(entries.begin(), entries.end());
    int last_col = -1;
    for (const auto& [col, slot] : entries) {
      if (col != last_col) col_.push_back(col);
      last_col = col;
      const int p = static_cast<int>(col_.size()) - 1;
      if (slot < 9) pos_[static_cast<std::size_t>(u) * 9 + slot] = p;
      else nb_pos_[slot - 9] = p;
      if (col == u) diag_pos_[u] = p;
    }
    row_ptr_[u + 1] = static_cast<int>(col_.size());
  }
}

GenerationResult EllipticGenerator::generate(const ControlSet& control, Coordinates& xy,
                                             const GenerationOptions& options) {
  SEGWAVE_REQUIRE(static_cast<int>(xy.x.size()) == linking_->n_points() && xy.y.size() == xy.x.size(),
                  "coordinates have " << xy.x.size() << " points, the linking has " << linking_->n_points());
  SEGWAVE_REQUIRE(static_cast<int>(control.size()) == linking_->n_segments(),
                  "control set has " << control.size() << " segments, the linking has " << linking_->n_segments());
  const double t0 = now_seconds();
  GenerationResult r;
  switch (options.solver) {
    case SolverKind::Sor: r = generate_sor(control, xy, options); break;
    case SolverKind::PicardLu: r = generate_picard_lu(control, xy, options); break;
    case SolverKind::NewtonKrylov: r = generate_newton(control, xy, options); break;
    case SolverKind::Automatic: r = generate_automatic(control, xy, options); break;
  }
  r.seconds = now_seconds() - t0;
  return r;
}

GenerationResult EllipticGenerator::generate_sor(const ControlSet& control, Coordinates& xy,
                                                 const GenerationOptions& o) {
  const Linking& L = *linking_;
  const SorParameters& p = o.sor;
  SEGWAVE_REQUIRE(p.relaxation > 0 && p.relaxation < 2, "SOR relaxation factor RF = " << p.relaxation
                                                                                      << " must lie in (0, 2)");
  GenerationResult res;
  res.used = SolverKind::Sor;
  double X[9], Y[9], c[9];
  for (int it = 1; it <= p.max_iterations; ++it) {
    IterationRecord rec{it, 0.0, 0.0, false};
    for (int g : free_) {
      double xn, yn;
      if (L.kind(g) == PointKind::Interior) {
        interior_equation(L, control, xy, g, X, Y, c);
        double sx = 0, sy = 0;
        for (int k = 0; k < 9; ++k)
          if (k != kP) {
            sx += c[k] * X[k];
            sy += c[k] * Y[k];
          }
        xn = -sx / c[kP];
        yn = -sy / c[kP];
      } else {
        const auto nb = L.irregular_neighbours(g);
        double sx = 0, sy = 0;
        for (int q : nb) {
          sx += xy.x[q];
          sy += xy.y[q];
        }
        xn = sx / static_cast<double>(nb.size());
        yn = sy / static_cast<double>(nb.size());
      }
      const double dx = p.relaxation * (xn - xy.x[g]), dy = p.relaxation * (yn - xy.y[g]);
      if (!std::isfinite(dx) || !std::isfinite(dy))
        throw NumericalError("SOR diverged at iteration " + std::to_string(it) + " (non-finite update)");
      rec.max_change = std::max(rec.max_change, std::hypot(dx, dy));
      if (std::abs(xy.x[g]) > p.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dx / xy.x[g]));
      if (std::abs(xy.y[g]) > p.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dy / xy.y[g]));
      xy.x[g] += dx;
      xy.y[g] += dy;
    }
    res.history.push_back(rec);
    res.iterations = it;
    res.converged = o.sor_absolute_test ? rec.max_change < o.tolerance : rec.max_relative_change < p.e2;
    log_line(o, rec, res.converged || it == p.max_iterations);
    if (res.converged) break;
  }
  return res;
}

void EllipticGenerator::assemble_linearised(const ControlSet& control, const Coordinates& xy,
                                            std::vector<double>& values, std::vector<double>& rx,
                                            std::vector<double>& ry) const {
  const Linking& L = *linking_;
  const int n = static_cast<int>(free_.size());
  std::fill(values.begin(), values.end(), 0.0);
  double X[9], Y[9], c[9];
  for (int u = 0; u < n; ++u) {
    const int g = free_[u];
    if (L.kind(g) == PointKind::Interior) {
      interior_equation(L, control, xy, g, X, Y, c);
      // Rows normalised to a unit diagonal, so that a factorisation kept from an earlier
      // iterate (chord steps) still scales the correction right where alpha, gamma changed.
      const double inv = 1.0 / c[kP];
      for (double& ck : c) ck *= inv;
      double sx = 0, sy = 0;
      const int* pos = &pos_[static_cast<std::size_t>(u) * 9];
      for (int k = 0; k < 9; ++k) {
        sx += c[k] * X[k];
        sy += c[k] * Y[k];
        if (pos[k] >= 0) values[pos[k]] += c[k];
      }
      rx[u] = -sx;
      ry[u] = -sy;
    } else {
      const auto nb = L.irregular_neighbours(g);
      const double w = 1.0 / static_cast<double>(nb.size());
      double sx = xy.x[g], sy = xy.y[g];
      values[diag_pos_[u]] += 1.0;
      for (std::size_t m = 0; m < nb.size(); ++m) {
        sx -= w * xy.x[nb[m]];
        sy -= w * xy.y[nb[m]];
      }
      rx[u] = -sx;
      ry[u] = -sy;
    }
  }
  // Irregular rows' off-diagonal values (their positions were stored in row order).
  std::size_t m = 0;
  for (int u = 0; u < n; ++u) {
    const int g = free_[u];
    if (L.kind(g) != PointKind::Irregular) continue;
    const auto nb = L.irregular_neighbours(g);
    const double w = 1.0 / static_cast<double>(nb.size());
    for (std::size_t k = 0; k < nb.size(); ++k, ++m)
      if (nb_pos_[m] >= 0) values[nb_pos_[m]] -= w;
  }
}

void EllipticGenerator::assemble_jacobian(const ControlSet& control, const Coordinates& xy, Jacobian& j) const {
  const Linking& L = *linking_;
  const int n = static_cast<int>(free_.size());
  const std::size_t nnz = col_.size();
  for (auto* v : {&j.xx, &j.xy, &j.yx, &j.yy, &j.preconditioner}) v->assign(nnz, 0.0);
  j.rx.resize(free_.size());
  j.ry.resize(free_.size());
  double X[9], Y[9], c[9], pq[2];
  std::size_t m = 0;  // irregular neighbour entries, in row order
  for (int u = 0; u < n; ++u) {
    const int g = free_[u];
    if (L.kind(g) != PointKind::Interior) {
      // x = mean of the edge neighbours: linear, the same in x and y.
      const auto nb = L.irregular_neighbours(g);
      const double w = 1.0 / static_cast<double>(nb.size());
      double sx = xy.x[g], sy = xy.y[g];
      j.xx[diag_pos_[u]] += 1.0;
      j.yy[diag_pos_[u]] += 1.0;
      j.preconditioner[diag_pos_[u]] += 1.0;
      for (std::size_t k = 0; k < nb.size(); ++k, ++m) {
        sx -= w * xy.x[nb[k]];
        sy -= w * xy.y[nb[k]];
        if (nb_pos_[m] >= 0) j.xx[nb_pos_[m]] -= w, j.yy[nb_pos_[m]] -= w, j.preconditioner[nb_pos_[m]] -= w;
      }
      j.rx[u] = -sx;
      j.ry[u] = -sy;
      continue;
    }
    interior_equation(L, control, xy, g, X, Y, c, pq);
    const double inv = 1.0 / c[kP];  // rows scaled to a unit diagonal, as in assemble_linearised
    const int* pos = &pos_[static_cast<std::size_t>(u) * 9];
    double fx = 0, fy = 0;
    for (int k = 0; k < 9; ++k) {
      fx += c[k] * X[k];
      fy += c[k] * Y[k];
      if (pos[k] >= 0) j.xx[pos[k]] += inv * c[k], j.yy[pos[k]] += inv * c[k], j.preconditioner[pos[k]] += inv * c[k];
    }
    j.rx[u] = -inv * fx;
    j.ry[u] = -inv * fy;
    // F = alpha A + gamma B - 2 beta C for each coordinate (the file comment of
    // elliptic.hpp); the coefficients' derivatives couple the four edge neighbours.
    const double xxi = 0.5 * (X[kE] - X[kW]), yxi = 0.5 * (Y[kE] - Y[kW]);
    const double xeta = 0.5 * (X[kN] - X[kS]), yeta = 0.5 * (Y[kN] - Y[kS]);
    const double ax = X[kE] - 2 * X[kP] + X[kW] + pq[0] * xxi, ay = Y[kE] - 2 * Y[kP] + Y[kW] + pq[0] * yxi;
    const double bx = X[kN] - 2 * X[kP] + X[kS] + pq[1] * xeta, by = Y[kN] - 2 * Y[kP] + Y[kS] + pq[1] * yeta;
    const double cx = 0.25 * (X[kNE] - X[kNW] - X[kSE] + X[kSW]);
    const double cy = 0.25 * (Y[kNE] - Y[kNW] - Y[kSE] + Y[kSW]);
    // d(alpha, gamma, beta) / d(x_k, y_k) at the edge neighbours.
    struct Derivative {
      int slot;
      double alpha_x, alpha_y, gamma_x, gamma_y, beta_x, beta_y;
    };
    const Derivative d[4] = {{kE, 0, 0, xxi, yxi, 0.5 * xeta, 0.5 * yeta},
                             {kW, 0, 0, -xxi, -yxi, -0.5 * xeta, -0.5 * yeta},
                             {kN, xeta, yeta, 0, 0, 0.5 * xxi, 0.5 * yxi},
                             {kS, -xeta, -yeta, 0, 0, -0.5 * xxi, -0.5 * yxi}};
    // The row scale 1 / c_P = -1 / (2 (alpha + gamma)) moves with the neighbours too:
    // d(F / c_P) = dF / c_P + 2 (F / c_P) d(alpha + gamma) / c_P, F / c_P = -r.
    const double sx = -2 * inv * j.rx[u], sy = -2 * inv * j.ry[u];
    for (const Derivative& e : d) {
      const int p = pos[e.slot];
      if (p < 0) continue;
      const double dxx = inv * (ax * e.alpha_x + bx * e.gamma_x - 2 * cx * e.beta_x);
      const double dyy = inv * (ay * e.alpha_y + by * e.gamma_y - 2 * cy * e.beta_y);
      j.xx[p] += dxx + sx * (e.alpha_x + e.gamma_x);
      j.xy[p] += inv * (ax * e.alpha_y + bx * e.gamma_y - 2 * cx * e.beta_y) + sx * (e.alpha_y + e.gamma_y);
      j.yx[p] += inv * (ay * e.alpha_x + by * e.gamma_x - 2 * cy * e.beta_x) + sy * (e.alpha_x + e.gamma_x);
      j.yy[p] += dyy + sy * (e.alpha_y + e.gamma_y);
      j.preconditioner[p] += 0.5 * (dxx + dyy);
    }
  }
}

namespace {

// Chord iteration: a factorisation (also one kept from an earlier call: warm start) is
// kept while it contracts the change by at least `ratio` per step; renewed when it stalls.
bool chord_stalled(const std::vector<IterationRecord>& history, double ratio) {
  const std::size_t nh = history.size();
  return nh >= 2 && history[nh - 1].max_change > ratio * history[nh - 2].max_change;
}

// Anderson acceleration (type II, least squares over the last `depth` differences) of a
// fixed-point map x -> x + f(x), here the chord/Picard step on the stacked (x, y) of the
// free points. A new factorisation changes the map but not its fixed point (the solution of
// the generation equations): reset() restarts the history there, unless the options keep it
// (GenerationOptions::anderson_across_factorisations).
class AndersonMixing {
 public:
  explicit AndersonMixing(int depth) : depth_(depth) {}
  void reset() {
    dx_.clear();
    df_.clear();
    has_previous_ = false;
  }
  /// The accelerated step from iterate x with the plain step f.
  Eigen::VectorXd step(const Eigen::VectorXd& x, const Eigen::VectorXd& f) {
    if (has_previous_) {
      dx_.push_back(x - x_prev_);
      df_.push_back(f - f_prev_);
      if (static_cast<int>(dx_.size()) > depth_) {
        dx_.pop_front();
        df_.pop_front();
      }
    }
    x_prev_ = x;
    f_prev_ = f;
    has_previous_ = true;
    if (df_.empty()) return f;
    const Eigen::Index rows = f.size(), m = static_cast<Eigen::Index>(df_.size());
    Eigen::MatrixXd DF(rows, m), DX(rows, m);
    for (Eigen::Index col = 0; col < m; ++col) {
      DF.col(col) = df_[static_cast<std::size_t>(col)];
      DX.col(col) = dx_[static_cast<std::size_t>(col)];
    }
    const Eigen::VectorXd gamma = DF.colPivHouseholderQr().solve(f);
    if (!gamma.allFinite()) return f;
    return f - (DX + DF) * gamma;
  }

 private:
  int depth_;
  std::deque<Eigen::VectorXd> dx_, df_;
  Eigen::VectorXd x_prev_, f_prev_;
  bool has_previous_ = false;
};

}  // namespace

GenerationResult EllipticGenerator::generate_picard_lu(const ControlSet& control, Coordinates& xy,
                                                      const GenerationOptions& o) {
  const int n = static_cast<int>(free_.size());
  GenerationResult res;
  res.used = SolverKind::PicardLu;
  if (n == 0) {
    res.converged = true;
    return res;
  }
  if (!factor_) factor_ = std::make_unique<Factor>();
  Factor& F = *factor_;
  std::vector<double> values(col_.size()), rx(static_cast<std::size_t>(n)), ry(rx.size()), dx(rx.size()),
      dy(rx.size());
  AndersonMixing anderson(o.anderson_depth);
  for (int it = 1; it <= o.max_iterations; ++it) {
    assemble_linearised(control, xy, values, rx, ry);
    IterationRecord rec{it, 0.0, 0.0, false};
    F.analyse(n, row_ptr_, col_, values);
    // A kept factorisation is renewed where the chord stalls and the steps it still needs
    // at that rate would cost more than a new one. (Not by the mean cost per call, as the
    // flow's: where a call needs a second step, a new factorisation seldom saves it.)
    bool renew = F.numeric == nullptr;
    if (!renew && chord_stalled(res.history, o.refactor_ratio)) {
      const std::size_t nh = res.history.size();
      renew = F.renew_stalled(res.history[nh - 1].max_change / res.history[nh - 2].max_change,
                              res.history[nh - 1].max_change, o.tolerance);
    }
    if (renew) {
      F.factorise(row_ptr_, col_, values);
      rec.refactorised = true;
      ++res.n_factorisations;
    }
    F.solve(row_ptr_, col_, rx, dx);
    F.solve(row_ptr_, col_, ry, dy);
    for (int u = 0; u < n; ++u) {
      if (!std::isfinite(dx[u]) || !std::isfinite(dy[u]))
        throw NumericalError("grid generation diverged at iteration " + std::to_string(it) + " (non-finite update)");
      rec.max_change = std::max(rec.max_change, std::hypot(dx[u], dy[u]));
    }
    for (int u = 0; u < n; ++u) {
      const int g = free_[u];
      if (std::abs(xy.x[g]) > o.sor.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dx[u] / xy.x[g]));
      if (std::abs(xy.y[g]) > o.sor.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dy[u] / xy.y[g]));
    }
    if (o.anderson_depth > 0) {
      Eigen::VectorXd xv(2 * n), fv(2 * n);
      for (int u = 0; u < n; ++u) {
        xv[u] = xy.x[free_[u]];
        xv[n + u] = xy.y[free_[u]];
        fv[u] = dx[u];
        fv[n + u] = dy[u];
      }
      if (rec.refactorised && !o.anderson_across_factorisations) anderson.reset();
      const Eigen::VectorXd step = anderson.step(xv, fv);
      for (int u = 0; u < n; ++u) {
        xy.x[free_[u]] += step[u];
        xy.y[free_[u]] += step[n + u];
      }
    } else {
      for (int u = 0; u < n; ++u) {
        xy.x[free_[u]] += dx[u];
        xy.y[free_[u]] += dy[u];
      }
    }
    res.history.push_back(rec);
    res.iterations = it;
    res.converged = rec.max_change < o.tolerance;
    log_line(o, rec, res.converged || it == o.max_iterations);
    if (res.converged) break;
  }
  return res;
}

GenerationResult EllipticGenerator::generate_automatic(const ControlSet& control, Coordinates& xy,
                                                      const GenerationOptions& o) {
  SEGWAVE_REQUIRE(o.newton_stall_window >= 1, "automatic generation: stall window " << o.newton_stall_window
                                                                                     << " (need >= 1)");
  const Coordinates start = xy;
  NewtonAttempt attempt;
  std::string why;
  try {
    GenerationResult r = generate_newton(control, xy, o, &attempt);
    if (r.converged) return r;
    why = attempt.stalled ? "stalled" : "reached the iteration limit";
  } catch (const NumericalError& e) {
    // A Newton step that cannot be taken (line search, multigrid breakdown, a non-finite
    // value) ends the attempt; the reason is kept for the record.
    why = std::string("failed (") + e.what() + ")";
  }
  if (o.log)
    *o.log << "Newton-Krylov " << why << " after " << attempt.iterations
           << " iterations; Picard-LU from the starting grid\n";
  xy = start;
  GenerationResult r = generate_picard_lu(control, xy, o);
  r.discarded_newton_iterations = attempt.iterations;
  return r;
}

GenerationResult EllipticGenerator::generate_newton(const ControlSet& control, Coordinates& xy,
                                                   const GenerationOptions& o, NewtonAttempt* guard) {
  const int n = static_cast<int>(free_.size());
  GenerationResult res;
  res.used = SolverKind::NewtonKrylov;
  if (n == 0) {
    res.converged = true;
    return res;
  }
  SEGWAVE_REQUIRE(o.newton_forcing > 0 && o.newton_forcing < 1 && o.krylov_iterations >= 1 &&
                      o.multigrid_renewal > 0 && o.multigrid_cycles >= 1 && o.multigrid_growth >= 0,
                  "Newton-Krylov generation: forcing " << o.newton_forcing << " (need 0 < forcing < 1), Krylov steps "
                                                       << o.krylov_iterations << ", multigrid renewal "
                                                       << o.multigrid_renewal << ", cycles " << o.multigrid_cycles);
  if (!newton_) newton_ = std::make_unique<NewtonState>();
  NewtonState& S = *newton_;
  const std::size_t un = static_cast<std::size_t>(n);
  Jacobian& J = jacobian_;
  S.rhs.resize(2 * un), S.step.resize(2 * un), S.tx.resize(un), S.ty.resize(un);
  auto csr_multiply = [&](const std::vector<double>& a, const double* v, double* w, bool add) {
    for (int u = 0; u < n; ++u) {
      double sum = add ? w[u] : 0.0;
      for (int k = row_ptr_[u]; k < row_ptr_[u + 1]; ++k) sum += a[k] * v[col_[k]];
      w[u] = sum;
    }
  };
  auto apply = [&](std::span<const double> v, std::span<double> w) {
    csr_multiply(J.xx, v.data(), w.data(), false);
    csr_multiply(J.xy, v.data() + un, w.data(), true);
    csr_multiply(J.yx, v.data(), w.data() + un, false);
    csr_multiply(J.yy, v.data() + un, w.data() + un, true);
  };
  // Block-diagonal preconditioner: V-cycles of the multigrid of (Jxx + Jyy) / 2 for the
  // x and the y rows together (the coupling blocks Jxy, Jyx are left to the Krylov method).
  auto precondition = [&](std::span<const double> v, std::span<double> z) {
    std::fill(z.begin(), z.end(), 0.0);
    for (int c = 0; c < o.multigrid_cycles; ++c) S.amg.vcycle(v.data(), v.data() + un, z.data(), z.data() + un);
  };
  auto norm = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s2 = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) s2 += a[k] * a[k] + b[k] * b[k];
    return std::sqrt(s2);
  };
  assemble_jacobian(control, xy, J);
  double rnorm = norm(J.rx, J.ry), previous_norm = 0.0, eta = o.newton_forcing;
  for (int it = 1; it <= o.max_iterations; ++it) {
    if (guard) guard->iterations = it;  // attempted, also when this step throws
    IterationRecord rec{it, 0.0, 0.0, false};
    // The multigrid follows the operator (entries of rows scaled to a unit diagonal): where
    // it moved by more than multigrid_renewal since the last renewal, the coarse operators
    // are recomputed with the kept splitting and interpolation (a Galerkin product, a fifth
    // of a setup); a new setup is made at the start and where the Krylov steps of a solve
    // grew by more than multigrid_growth over those of the first solve after the last setup.
    double moved = S.amg.empty() ? 1.0 : 0.0;
    for (std::size_t k = 0; k < col_.size() && moved <= o.multigrid_renewal; ++k)
      moved = std::max(moved, std::abs(J.preconditioner[k] - S.built_from[k]));
    const bool grown = S.krylov_after_setup >= 0 && S.krylov_last > S.krylov_after_setup + o.multigrid_growth;
    if (S.amg.empty() || grown) {
      SparseMatrix m;
      m.n = n;
      m.row_ptr = row_ptr_;
      m.col = col_;
      m.value = J.preconditioner;
      S.amg.setup(m);
      S.built_from = J.preconditioner;
      S.krylov_after_setup = -1;
      rec.refactorised = true;
      ++res.n_factorisations;
    } else if (moved > o.multigrid_renewal) {
      S.amg.update_values(J.preconditioner);
      S.built_from = J.preconditioner;
    }
    // Forcing term (Eisenstat and Walker's second choice): the linear solve only as accurate
    // as the residual falls; at least 1e-2 (the last steps converge linearly at that rate).
    if (previous_norm > 0) eta = std::clamp(0.9 * (rnorm / previous_norm) * (rnorm / previous_norm), 1e-2, o.newton_forcing);
    previous_norm = rnorm;
    std::copy(J.rx.begin(), J.rx.end(), S.rhs.begin());
    std::copy(J.ry.begin(), J.ry.end(), S.rhs.begin() + n);
    S.krylov_last = detail::fgmres(S.krylov, S.rhs, S.step, eta, o.krylov_iterations, 20, apply, precondition).iterations;
    if (S.krylov_after_setup < 0) S.krylov_after_setup = S.krylov_last;
    double step_max = 0.0;
    for (double v : S.step) {
      if (!std::isfinite(v))
        throw NumericalError("grid generation diverged at iteration " + std::to_string(it) + " (non-finite update)");
      step_max = std::max(step_max, std::abs(v));
    }
    for (int u = 0; u < n; ++u) S.tx[u] = xy.x[free_[u]], S.ty[u] = xy.y[free_[u]];
    // Backtracking on the residual norm (a trial grid with a degenerate stencil is too far);
    // the accepted trial's Jacobian serves the next iteration.
    double lambda = 1.0;
    for (;;) {
      for (int u = 0; u < n; ++u) {
        xy.x[free_[u]] = S.tx[u] + lambda * S.step[u];
        xy.y[free_[u]] = S.ty[u] + lambda * S.step[un + u];
      }
      double trial = std::numeric_limits<double>::infinity();
      try {
        assemble_jacobian(control, xy, J);
        trial = norm(J.rx, J.ry);
      } catch (const NumericalError&) {
      }
      if (trial <= (1.0 - 1e-4 * lambda) * rnorm || lambda * step_max < 0.1 * o.tolerance) {
        rnorm = trial;
        break;
      }
      lambda *= 0.5;
      if (lambda < 1e-6)
        throw NumericalError("grid generation: Newton's step does not reduce the residual at iteration " +
                             std::to_string(it) + " (residual " + std::to_string(rnorm) + ")");
    }
    for (int u = 0; u < n; ++u) {
      const double dx = lambda * S.step[u], dy = lambda * S.step[un + u];
      rec.max_change = std::max(rec.max_change, std::hypot(dx, dy));
      if (std::abs(S.tx[u]) > o.sor.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dx / S.tx[u]));
      if (std::abs(S.ty[u]) > o.sor.e1) rec.max_relative_change = std::max(rec.max_relative_change, std::abs(dy / S.ty[u]));
    }
    res.history.push_back(rec);
    res.iterations = it;
    res.converged = rec.max_change < o.tolerance;
    const int w = o.newton_stall_window;
    bool stop = false;
    if (guard && !res.converged && it > w) {
      // Smallest change in the window against the smallest before it.
      double before = std::numeric_limits<double>::infinity(), recent = before;
      for (int k = 0; k < it; ++k) {
        double& m = k < it - w ? before : recent;
        m = std::min(m, res.history[k].max_change);
      }
      stop = recent > 0.1 * before;
      guard->stalled = stop;
    }
    log_line(o, rec, res.converged || stop || it == o.max_iterations);
    if (res.converged || stop) break;
  }
  return res;
}

void print_convergence(const GenerationResult& result, std::ostream& out) {
  out << "iteration    max change  max rel change\n";
  for (const auto& r : result.history)
    out << std::setw(9) << r.iteration << std::scientific << std::setprecision(3) << std::setw(14) << r.max_change
        << std::setw(16) << r.max_relative_change << (r.refactorised ? "  factorised" : "") << std::defaultfloat
        << '\n';
}

}  // namespace segwave::grid
