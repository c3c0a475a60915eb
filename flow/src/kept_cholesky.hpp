#pragma once
// A symmetric positive definite system whose matrix is reassembled on a slowly moving
// grid (every free-surface stage): CHOLMOD's symbolic analysis once, a numeric Cholesky
// factorisation kept across reassemblies as the preconditioner of conjugate gradients on
// the current matrix, renewed when the iterations cost more than a new factorisation
// would save. Internal to segwave::flow (LaplaceSolver's linear algebra).
#include <cholmod.h>

#include <vector>

namespace segwave::flow::detail {

struct KeptCholeskyCounts {
  long factorisations = 0;
  long solves = 0;               ///< calls of solve()
  long iterations = 0;           ///< conjugate-gradient iterations, summed over right-hand sides
  long back_substitutions = 0;   ///< applications of the factorisation, per right-hand side
  double factorise_seconds = 0.0;
  double solve_seconds = 0.0;
};

struct KeptCholeskyOptions {
  double tolerance = 1e-12;   ///< on max |correction| / max |x| per column
  int max_iterations = 30;
  int projection_depth = 8;   ///< earlier solutions per column spanning the initial guess
};

class KeptCholesky {
 public:
  /// Lower triangle CSC pattern of an n x n matrix (row indices sorted in each column,
  /// the diagonal first); symbolic analysis (fill-reducing ordering) here.
  KeptCholesky(int n, const std::vector<int>& col_ptr, const std::vector<int>& row_index);
  ~KeptCholesky();
  KeptCholesky(const KeptCholesky&) = delete;
  KeptCholesky& operator=(const KeptCholesky&) = delete;

  int n() const { return n_; }
  long n_nonzeros() const { return nnz_; }
  /// The matrix values (lower CSC, n_nonzeros()); after writing them call
  /// matrix_changed().
  double* values() { return static_cast<double*>(a_->x); }

  /// The values were reassembled. With keep = false (or no factorisation yet) the matrix
  /// is factorised now; else the kept factorisation is renewed only when the last
  /// solve's cost exceeded the mean cost per solve since the last factorisation, that
  /// factorisation's flops included (the mean would start to grow).
  void matrix_changed(bool keep);
  /// Numeric factorisation of the current values.
  void factorise();

  /// Solves A X = B for nrhs columns (column-major, n rows each) into x. With the
  /// factorisation current, one back-substitution per column. Else preconditioned
  /// conjugate gradients, started from the energy-norm best combination of the last
  /// projection_depth solutions of the same column (Fischer's projection for successive
  /// right-hand sides), until the preconditioned correction is below tolerance * max |x|
  /// in every column, then that correction added; after max_iterations the matrix is
  /// factorised and solved directly. Throws NumericalError on a failed factorisation.
  void solve(int nrhs, const double* b, double* x, const KeptCholeskyOptions& options);
  /// Starts over as a new object would: the next matrix_changed() factorises and the
  /// solutions kept for initial guesses are forgotten (a run continued after a checkpoint
  /// then equals one resumed from it).
  void forget();

  const KeptCholeskyCounts& counts() const { return counts_; }

 private:
  void back_substitute(int ncols, const double* r, double* z);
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
  bool current_ = false;          ///< the factorisation is of the current values
  bool forgotten_ = false;        ///< forget() was called: factorise at the next matrix_changed()
  double factor_cost_ = 0.0;      ///< flops of a factorisation (CHOLMOD's count)
  double spent_ = 0.0;            ///< flops of the solves since the last factorisation
  long solves_since_ = 0;
  double last_cost_ = 0.0;        ///< flops of the last solve
  std::vector<double> r_, z_, p_, q_;
  struct Solved {
    std::vector<double> x, b;  ///< a solution and its right-hand side
    /// The projection's Gram entries (x_i . b_j + x_j . b_i) / 2 of this solve with itself
    /// and with the solves older than it, gram[m] with the one m + 1 places older (made
    /// once, when the solve is remembered).
    double self = 0.0;
    std::vector<double> gram;
  };
  std::vector<std::vector<Solved>> history_;  ///< per column, the last solves (newest first)
  KeptCholeskyCounts counts_;
};

}  // namespace segwave::flow::detail
