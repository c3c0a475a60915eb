#pragma once
// A symmetric positive definite system whose matrix is reassembled on a slowly moving
// grid (every free-surface stage): CHOLMOD's symbolic analysis once, and as the
// preconditioner of conjugate gradients on the current matrix either a numeric Cholesky
// factorisation of an earlier matrix or an algebraic multigrid hierarchy set up on an
// earlier matrix whose coarse operators follow the current one; either is renewed when
// the iterations cost more than a renewal would save. Internal to segwave::flow
// (LaplaceSolver's linear algebra).
#include <cholmod.h>

#include <vector>

#include "segwave/flow/laplace.hpp"
#include "segwave/grid/amg.hpp"

namespace segwave::flow::detail {

struct KeptPreconditionerCounts {
  long factorisations = 0;
  long solves = 0;               ///< calls of solve()
  long iterations = 0;           ///< conjugate-gradient iterations, summed over right-hand sides
  long back_substitutions = 0;   ///< applications of the factorisation, per right-hand side
  long multigrid_setups = 0;
  long cycles = 0;               ///< V-cycles, per right-hand side
  double factorise_seconds = 0.0;
  double multigrid_seconds = 0.0;  ///< setups and coarse-operator updates
  double solve_seconds = 0.0;
};

struct KeptPreconditionerOptions {
  double tolerance = 1e-12;   ///< on max |correction| / max |x| per column
  int max_iterations = 30;
  int projection_depth = 8;   ///< earlier solutions per column spanning the initial guess
};

class KeptPreconditioner {
 public:
  /// Lower triangle CSC pattern of an n x n matrix (row indices sorted in each column,
  /// the diagonal first); symbolic analysis (fill-reducing ordering) here.
  KeptPreconditioner(int n, const std::vector<int>& col_ptr, const std::vector<int>& row_index);
  ~KeptPreconditioner();
  KeptPreconditioner(const KeptPreconditioner&) = delete;
  KeptPreconditioner& operator=(const KeptPreconditioner&) = delete;

  int n() const { return n_; }
  long n_nonzeros() const { return nnz_; }
  /// The matrix values (lower CSC, n_nonzeros()); after writing them call
  /// matrix_changed().
  double* values() { return static_cast<double*>(a_->x); }

  /// The values were reassembled. Factorise (or no factorisation yet under
  /// KeptFactorCg): the matrix is factorised now. KeptFactorCg: the kept factorisation is
  /// renewed only when the last solve's cost exceeded the mean cost per solve since the
  /// last factorisation, that factorisation's flops included (the mean would start to
  /// grow). AmgCg: the hierarchy's coarse operators are recomputed from the new values on
  /// the kept splitting and interpolation, and a new hierarchy is set up by the same rule
  /// (the setup's cost in place of the factorisation's), at the first call, after
  /// forget() and after a solve that did not converge. A change of method renews too.
  void matrix_changed(LaplaceMethod method);
  /// Numeric factorisation of the current values.
  void factorise();

  /// Solves A X = B for nrhs columns (column-major, n rows each) into x. With the
  /// factorisation current, one back-substitution per column. Else preconditioned
  /// conjugate gradients (the preconditioner: a back-substitution of the kept factor, or
  /// under AmgCg one V-cycle from zero, symmetric: forward Gauss-Seidel before and
  /// backward after the coarse correction, R = P^T, Galerkin coarse operators), started
  /// from the energy-norm best combination of the last projection_depth solutions of the
  /// same column (Fischer's projection for successive right-hand sides), until the
  /// preconditioned correction is below tolerance * max |x| in every column, then that
  /// correction added; after max_iterations the matrix is factorised and solved
  /// directly. Throws NumericalError on a failed factorisation.
  void solve(int nrhs, const double* b, double* x, const KeptPreconditionerOptions& options);
  /// Starts over as a new object would: the next matrix_changed() factorises and the
  /// solutions kept for initial guesses are forgotten (a run continued after a checkpoint
  /// then equals one resumed from it).
  void forget();

  const KeptPreconditionerCounts& counts() const { return counts_; }

 private:
  void back_substitute(int ncols, const double* r, double* z);
  // z = M^-1 r for ncols columns: a back-substitution, or a V-cycle under AmgCg.
  void precondition(int ncols, const double* r, double* z);
  void setup_multigrid();
  void multiply(int ncols, const double* x, double* y) const;
  void direct(int nrhs, const double* b, double* x);
  // Initial guess of one column from its history, and its residual.
  void project(int column, const double* b, double* x, double* r);
  void remember(int nrhs, const double* b, const double* x, int depth);

  int n_ = 0;
  long nnz_ = 0;
  cholmod_common common_{};
  cholmod_sparse* a_ = nullptr;
  cholmod_factor* l_ = nullptr;
  cholmod_dense *b_ = nullptr, *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;  // cholmod_solve2 workspaces
  LaplaceMethod method_ = LaplaceMethod::Factorise;  ///< of the last matrix_changed()
  bool current_ = false;          ///< the factorisation is of the current values
  bool forgotten_ = false;        ///< forget() was called: factorise at the next matrix_changed()
  double factor_cost_ = 0.0;      ///< flops of a factorisation (CHOLMOD's count)
  double spent_ = 0.0;            ///< flops of the solves since the last factorisation or setup
  long solves_since_ = 0;
  double last_cost_ = 0.0;        ///< flops of the last solve
  std::vector<double> r_, z_, p_, q_;
  // AmgCg: the full matrix in compressed rows (row i's entries: source[k] in a_'s values).
  grid::SparseMatrix csr_;
  std::vector<int> csr_source_;
  grid::AmgHierarchy amg_;
  bool renew_multigrid_ = false;  ///< a solve did not converge with the hierarchy
  double setup_cost_ = 0.0;       ///< flops-equivalent of a setup
  double cycle_cost_ = 0.0;       ///< flops of a V-cycle
  struct Solved {
    std::vector<double> x, b;  ///< a solution and its right-hand side
    /// The projection's Gram entries (x_i . b_j + x_j . b_i) / 2 of this solve with itself
    /// and with the solves older than it, gram[m] with the one m + 1 places older (made
    /// once, when the solve is remembered).
    double self = 0.0;
    std::vector<double> gram;
  };
  std::vector<std::vector<Solved>> history_;  ///< per column, the last solves (newest first)
  KeptPreconditionerCounts counts_;
};

}  // namespace segwave::flow::detail
