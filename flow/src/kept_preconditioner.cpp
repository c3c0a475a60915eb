#include "kept_preconditioner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "segwave/core/error.hpp"
#include "segwave/core/shared_library.hpp"

namespace segwave::flow::detail {
namespace {
constexpr double kFactorisationWeight = 2.5;
// A multigrid setup's time in units of one V-cycle's (docs/benchmarks.md).
constexpr double kSetupCycles = 20.0;
// Strength of connection of the flow's multigrid: on the Duncan grids 0.7 needs the
// fewest iterations and the least work per cycle (operator complexity 2.2 against 2.9-3.2
// at the usual 0.25; docs/benchmarks.md).
constexpr double kFlowStrength = 0.7;

// CHOLMOD's functions, from the library loaded when the first flow system is set up
// (SharedLibrary): a process that solves no flow (segwave grid) never loads CHOLMOD and its
// BLAS and LAPACK.
struct Cholmod {
  decltype(&cholmod_start) start;
  decltype(&cholmod_finish) finish;
  decltype(&cholmod_allocate_sparse) allocate_sparse;
  decltype(&cholmod_free_sparse) free_sparse;
  decltype(&cholmod_allocate_dense) allocate_dense;
  decltype(&cholmod_free_dense) free_dense;
  decltype(&cholmod_analyze) analyze;
  decltype(&cholmod_factorize) factorize;
  decltype(&cholmod_free_factor) free_factor;
  decltype(&cholmod_solve2) solve2;
};

const Cholmod& cholmod() {
  static const Cholmod api = [] {
    const SharedLibrary lib(SEGWAVE_CHOLMOD_LIBRARY, "the flow solver's Cholesky factorisation (CHOLMOD)");
    return Cholmod{SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_start),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_finish),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_allocate_sparse),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_free_sparse),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_allocate_dense),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_free_dense),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_analyze),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_factorize),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_free_factor),
                   SEGWAVE_LIBRARY_FUNCTION(lib, cholmod_solve2)};
  }();
  return api;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double max_abs(const double* v, int n) {
  double m = 0.0;
  for (int k = 0; k < n; ++k) m = std::max(m, std::abs(v[k]));
  return m;
}
double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}
}  // namespace

KeptPreconditioner::KeptPreconditioner(int n, const std::vector<int>& col_ptr, const std::vector<int>& row_index)
    : n_(n), nnz_(col_ptr.back()) {
  cholmod().start(&common_);
  a_ = cholmod().allocate_sparse(static_cast<std::size_t>(n), static_cast<std::size_t>(n), static_cast<std::size_t>(nnz_),
                               1, 1, -1, CHOLMOD_REAL, &common_);
  SEGWAVE_REQUIRE(a_, "flow: CHOLMOD could not allocate the matrix (" << nnz_ << " nonzeros)");
  std::copy(col_ptr.begin(), col_ptr.end(), static_cast<int*>(a_->p));
  std::copy(row_index.begin(), row_index.end(), static_cast<int*>(a_->i));
  double* ax = values();
  std::fill(ax, ax + nnz_, 0.0);
  for (int c = 0; c < n; ++c) ax[col_ptr[c]] = 1.0;  // diagonal first in column
  // Simplicial factorisation below 5e4 unknowns, supernodal above: the supernodal
  // path's dense blocks pay for themselves only on large systems.
  if (n < 50000) common_.supernodal = CHOLMOD_SIMPLICIAL;
  l_ = cholmod().analyze(a_, &common_);
  SEGWAVE_REQUIRE(l_ && common_.status == CHOLMOD_OK, "flow: CHOLMOD symbolic analysis failed");
  // CHOLMOD's count of the factorisation's flops, weighted by its time per flop relative
  // to the back-substitution's (kFactorisationWeight, docs/benchmarks.md).
  factor_cost_ = kFactorisationWeight * common_.fl;
  b_ = cholmod().allocate_dense(static_cast<std::size_t>(n), 2, static_cast<std::size_t>(n), CHOLMOD_REAL, &common_);
  SEGWAVE_REQUIRE(b_, "flow: CHOLMOD could not allocate the right-hand sides");
  // Both triangles in compressed rows for the multigrid: (r, c) of the lower triangle is
  // in row r and, off the diagonal, (c, r) in row c.
  csr_.n = n;
  csr_.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c)
    for (int k = col_ptr[c]; k < col_ptr[c + 1]; ++k) {
      ++csr_.row_ptr[row_index[k] + 1];
      if (row_index[k] != c) ++csr_.row_ptr[c + 1];
    }
  for (int i = 0; i < n; ++i) csr_.row_ptr[i + 1] += csr_.row_ptr[i];
  csr_.col.resize(static_cast<std::size_t>(csr_.row_ptr.back()));
  csr_.value.assign(csr_.col.size(), 0.0);
  csr_source_.resize(csr_.col.size());
  std::vector<int> next(csr_.row_ptr.begin(), csr_.row_ptr.end() - 1);
  for (int c = 0; c < n; ++c)
    for (int k = col_ptr[c]; k < col_ptr[c + 1]; ++k) {
      const int r = row_index[k];
      csr_.col[next[r]] = c, csr_source_[next[r]++] = k;
      if (r != c) csr_.col[next[c]] = r, csr_source_[next[c]++] = k;
    }
}

KeptPreconditioner::~KeptPreconditioner() {
  cholmod().free_dense(&b_, &common_);
  cholmod().free_dense(&x_, &common_);
  cholmod().free_dense(&y_, &common_);
  cholmod().free_dense(&e_, &common_);
  cholmod().free_factor(&l_, &common_);
  cholmod().free_sparse(&a_, &common_);
  cholmod().finish(&common_);
}

void KeptPreconditioner::factorise() {
  const double t0 = now_seconds();
  cholmod().factorize(a_, l_, &common_);
  if (common_.status != CHOLMOD_OK || l_->minor < l_->n) {
    current_ = false;
    throw NumericalError("flow: CHOLMOD factorisation failed (status " + std::to_string(common_.status) + ", minor " +
                         std::to_string(l_->minor) + " of " + std::to_string(l_->n) + ")");
  }
  current_ = true;
  forgotten_ = false;
  spent_ = 0.0;
  solves_since_ = 0;
  ++counts_.factorisations;
  counts_.factorise_seconds += now_seconds() - t0;
}

void KeptPreconditioner::forget() {
  history_.clear();
  last_cost_ = 0.0;
  forgotten_ = true;
}

void KeptPreconditioner::matrix_changed(LaplaceMethod method) {
  current_ = false;
  const bool changed = (method == LaplaceMethod::AmgCg) != (method_ == LaplaceMethod::AmgCg);
  method_ = method;
  // Renew when the last solve cost more than the mean since the factorisation or setup
  // (its own cost included): from there on, keeping it makes the mean cost per solve grow.
  const bool grown = solves_since_ > 0 && last_cost_ * static_cast<double>(solves_since_) >
                                              (method == LaplaceMethod::AmgCg ? setup_cost_ : factor_cost_) + spent_;
  if (method == LaplaceMethod::AmgCg) {
    const double t0 = now_seconds();
    const double* ax = values();
    for (std::size_t k = 0; k < csr_source_.size(); ++k) csr_.value[k] = ax[csr_source_[k]];
    if (changed || amg_.empty() || forgotten_ || renew_multigrid_ || grown) {
      setup_multigrid();
    } else {
      amg_.update_values(csr_.value);
    }
    counts_.multigrid_seconds += now_seconds() - t0;
    return;
  }
  if (method == LaplaceMethod::Factorise || changed || counts_.factorisations == 0 || forgotten_ || grown) factorise();
}

void KeptPreconditioner::setup_multigrid() {
  grid::AmgOptions ao;
  ao.strength = kFlowStrength;
  amg_.setup(csr_, ao);
  // One V-cycle: per level (A_l's nonzeros summed by the operator complexity) a
  // Gauss-Seidel sweep before and after and a residual, two flops per nonzero each, and
  // the restriction and interpolation, about as much again.
  cycle_cost_ = 8.0 * amg_.operator_complexity() * static_cast<double>(csr_.n_nonzeros());
  setup_cost_ = kSetupCycles * cycle_cost_;
  renew_multigrid_ = false;
  forgotten_ = false;
  spent_ = 0.0;
  solves_since_ = 0;
  ++counts_.multigrid_setups;
}

void KeptPreconditioner::precondition(int ncols, const double* r, double* z) {
  if (method_ != LaplaceMethod::AmgCg || current_) {
    back_substitute(ncols, r, z);
    return;
  }
  const std::size_t n = static_cast<std::size_t>(n_);
  std::fill(z, z + n * static_cast<std::size_t>(ncols), 0.0);
  int c = 0;
  for (; c + 1 < ncols; c += 2) amg_.vcycle(r + c * n, r + (c + 1) * n, z + c * n, z + (c + 1) * n);
  if (c < ncols) amg_.vcycle(r + c * n, z + c * n);
  counts_.cycles += ncols;
}

void KeptPreconditioner::back_substitute(int ncols, const double* r, double* z) {
  if (b_->nzmax < static_cast<std::size_t>(n_) * static_cast<std::size_t>(ncols)) {
    cholmod().free_dense(&b_, &common_);
    b_ = cholmod().allocate_dense(static_cast<std::size_t>(n_), static_cast<std::size_t>(ncols),
                                static_cast<std::size_t>(n_), CHOLMOD_REAL, &common_);
    SEGWAVE_REQUIRE(b_, "flow: CHOLMOD could not allocate the right-hand sides");
  }
  b_->ncol = static_cast<std::size_t>(ncols);
  std::copy(r, r + static_cast<std::size_t>(n_) * ncols, static_cast<double*>(b_->x));
  const int ok = cholmod().solve2(CHOLMOD_A, l_, b_, nullptr, &x_, nullptr, &y_, &e_, &common_);
  SEGWAVE_REQUIRE(ok && x_, "flow: CHOLMOD solve failed");
  const double* xs = static_cast<const double*>(x_->x);
  std::copy(xs, xs + static_cast<std::size_t>(n_) * ncols, z);
  counts_.back_substitutions += ncols;
}

void KeptPreconditioner::multiply(int ncols, const double* x, double* y) const {
  const int* p = static_cast<const int*>(a_->p);
  const int* ri = static_cast<const int*>(a_->i);
  const double* ax = static_cast<const double*>(a_->x);
  const std::size_t n = static_cast<std::size_t>(n_);
  for (int col = 0; col < ncols; ++col) {
    const double* xc = x + col * n;
    double* yc = y + col * n;
    std::fill(yc, yc + n, 0.0);
    for (int c = 0; c < n_; ++c) {
      // The diagonal is first in its column (the pattern's invariant).
      const double xj = xc[c];
      double yj = yc[c] + ax[p[c]] * xj;
      for (int k = p[c] + 1; k < p[c + 1]; ++k) {
        const int r = ri[k];
        yc[r] += ax[k] * xj;
        yj += ax[k] * xc[r];
      }
      yc[c] = yj;
    }
  }
}

void KeptPreconditioner::direct(int nrhs, const double* b, double* x) {
  back_substitute(nrhs, b, x);
  last_cost_ = 4.0 * common_.lnz * nrhs;
}

void KeptPreconditioner::project(int column, const double* b, double* x, double* r) {
  const std::size_t n = static_cast<std::size_t>(n_);
  const auto& h = history_[column];
  const int k = static_cast<int>(h.size());
  std::fill(x, x + n, 0.0);
  if (k > 0) {
    // The earlier pairs (x_i, b_i) with A_i x_i = b_i stand for A on their span:
    // G_ij = x_i . b_j (symmetrised) ~ x_i^T A x_j, and G c = V^T b gives the energy-norm
    // best combination where A moved little; dependent directions are dropped.
    Eigen::MatrixXd g(k, k);
    Eigen::VectorXd vb(k);
    for (int i = 0; i < k; ++i) {
      vb[i] = dot(h[i].x.data(), b, n_);
      g(i, i) = h[i].self;
      for (int j = 0; j < i; ++j) g(i, j) = g(j, i) = h[j].gram[static_cast<std::size_t>(i - j - 1)];
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g);
    const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
    Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
    for (int i = 0; i < k; ++i)
      if (eig.eigenvalues()[i] > 1e-12 * top)
        c += (eig.eigenvectors().col(i).dot(vb) / eig.eigenvalues()[i]) * eig.eigenvectors().col(i);
    for (int m = 0; m < k; ++m)
      for (std::size_t q = 0; q < n; ++q) x[q] += c[m] * h[m].x[q];
  }
  multiply(1, x, r);
  for (std::size_t q = 0; q < n; ++q) r[q] = b[q] - r[q];
}

void KeptPreconditioner::remember(int nrhs, const double* b, const double* x, int depth) {
  const std::size_t n = static_cast<std::size_t>(n_);
  if (static_cast<int>(history_.size()) < nrhs) history_.resize(static_cast<std::size_t>(nrhs));
  for (int c = 0; c < nrhs; ++c) {
    auto& h = history_[c];
    if (depth <= 0) {
      h.clear();
      continue;
    }
    if (static_cast<int>(h.size()) < depth) h.emplace_back();
    std::rotate(h.rbegin(), h.rbegin() + 1, h.rend());  // the oldest (or the new slot) first
    h.front().x.assign(x + c * n, x + (c + 1) * n);
    h.front().b.assign(b + c * n, b + (c + 1) * n);
    if (static_cast<int>(h.size()) > depth) h.resize(static_cast<std::size_t>(depth));
    // The new solve's Gram entries with itself and the older ones (project()'s G).
    Solved& s = h.front();
    s.self = dot(s.x.data(), s.b.data(), n_);
    s.gram.resize(h.size() - 1);
    for (std::size_t m = 1; m < h.size(); ++m)
      s.gram[m - 1] = 0.5 * (dot(h[m].x.data(), s.b.data(), n_) + dot(s.x.data(), h[m].b.data(), n_));
  }
}

void KeptPreconditioner::solve(int nrhs, const double* b, double* x, const KeptPreconditionerOptions& o) {
  const double t0 = now_seconds();
  ++counts_.solves;
  const std::size_t n = static_cast<std::size_t>(n_);
  if (current_) {
    direct(nrhs, b, x);
  } else {
    const double back_cost = method_ == LaplaceMethod::AmgCg ? cycle_cost_ : 4.0 * common_.lnz;
    const double multiply_cost = 4.0 * static_cast<double>(nnz_);
    double cost = 0.0;
    r_.resize(n * nrhs), z_.resize(n * nrhs), p_.resize(n * nrhs), q_.resize(n * nrhs);
    for (int c = 0; c < nrhs; ++c) {
      const int k = c < static_cast<int>(history_.size()) ? static_cast<int>(history_[c].size()) : 0;
      if (c >= static_cast<int>(history_.size())) history_.resize(static_cast<std::size_t>(c) + 1);
      project(c, b + c * n, x + c * n, r_.data() + c * n);
      cost += multiply_cost + 3.0 * k * static_cast<double>(n);
    }
    precondition(nrhs, r_.data(), z_.data());
    cost += nrhs * back_cost;
    // Active columns are packed at the front of r_, z_, p_, q_; column[a] is the
    // right-hand side of packed column a.
    std::vector<int> column(static_cast<std::size_t>(nrhs));
    std::vector<double> rz(static_cast<std::size_t>(nrhs));
    for (int c = 0; c < nrhs; ++c) column[c] = c;
    int active = nrhs;
    // Drops converged columns (adding their last correction) and packs the rest.
    auto retire_converged = [&]() {
      int kept = 0;
      for (int a = 0; a < active; ++a) {
        double* xc = x + column[a] * n;
        const double* zc = z_.data() + a * n;
        const double scale = std::max(max_abs(xc, n_), max_abs(zc, n_));
        if (max_abs(zc, n_) <= o.tolerance * scale) {
          for (std::size_t k = 0; k < n; ++k) xc[k] += zc[k];
          continue;
        }
        if (kept != a) {
          std::copy_n(r_.data() + a * n, n, r_.data() + kept * n);
          std::copy_n(z_.data() + a * n, n, z_.data() + kept * n);
          std::copy_n(p_.data() + a * n, n, p_.data() + kept * n);
          column[kept] = column[a];
          rz[kept] = rz[a];
        }
        ++kept;
      }
      active = kept;
    };
    retire_converged();
    for (int a = 0; a < active; ++a) {
      std::copy_n(z_.data() + a * n, n, p_.data() + a * n);
      rz[a] = dot(r_.data() + a * n, z_.data() + a * n, n_);
    }
    for (int it = 0; it < o.max_iterations && active > 0; ++it) {
      multiply(active, p_.data(), q_.data());
      for (int a = 0; a < active; ++a) {
        double* xc = x + column[a] * n;
        double* rc = r_.data() + a * n;
        const double* pc = p_.data() + a * n;
        const double* qc = q_.data() + a * n;
        const double alpha = rz[a] / dot(pc, qc, n_);
        for (std::size_t k = 0; k < n; ++k) {
          xc[k] += alpha * pc[k];
          rc[k] -= alpha * qc[k];
        }
      }
      precondition(active, r_.data(), z_.data());
      counts_.iterations += active;
      cost += active * (back_cost + multiply_cost);
      for (int a = 0; a < active; ++a) {
        const double rz_new = dot(r_.data() + a * n, z_.data() + a * n, n_);
        const double beta = rz_new / rz[a];
        rz[a] = rz_new;
        double* pc = p_.data() + a * n;
        const double* zc = z_.data() + a * n;
        for (std::size_t k = 0; k < n; ++k) pc[k] = zc[k] + beta * pc[k];
      }
      retire_converged();
    }
    if (active > 0) {  // the preconditioner no longer serves: renew it, solve directly
      renew_multigrid_ = method_ == LaplaceMethod::AmgCg;
      factorise();
      for (int a = 0; a < active; ++a) direct(1, b + column[a] * n, x + column[a] * n);
      cost = last_cost_ * active;
    }
    last_cost_ = cost;
  }
  remember(nrhs, b, x, o.projection_depth);
  spent_ += last_cost_;
  ++solves_since_;
  counts_.solve_seconds += now_seconds() - t0;
}

}  // namespace segwave::flow::detail
