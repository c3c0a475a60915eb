#pragma once
/// Classical (Ruge-Stueben) algebraic multigrid for the sparse systems of the grid and
/// flow equations: M-matrix-like operators (positive diagonal, mostly non-positive
/// off-diagonals), symmetric or not, with the strong anisotropy of stretched grids.
///
/// Setup: strength of connection (j strongly influences i when -a_ij >= theta max_k
/// (-a_ik)), the Ruge-Stueben C/F splitting (first pass by the number of points a point
/// influences, second pass giving strongly connected F points a common C point), direct
/// interpolation with strong F neighbours distributed over the common C points, weak and
/// positive couplings lumped into the diagonal, truncated; restriction R = P^T and the
/// Galerkin coarse operators R A P, down to a dense LU on the coarsest level. Cycle: V(1,1)
/// with forward Gauss-Seidel before and backward Gauss-Seidel after the coarse correction.
#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace segwave::grid {

/// A square sparse matrix in compressed rows, 0-based (the columns of a row in any order).
struct SparseMatrix {
  int n = 0;
  std::vector<int> row_ptr{0};
  std::vector<int> col;
  std::vector<double> value;

  long n_nonzeros() const { return static_cast<long>(col.size()); }
  /// y = A x (y and x of size n, distinct).
  void multiply(const double* x, double* y) const;
};

struct AmgOptions {
  double strength = 0.25;     ///< theta of the strength of connection
  double truncation = 0.2;    ///< interpolation weights below this fraction of a row's largest are dropped
  int coarsest = 80;          ///< a level with at most this many unknowns is solved by dense LU
  int max_levels = 25;
};

class AmgHierarchy {
 public:
  AmgHierarchy();
  ~AmgHierarchy();
  AmgHierarchy(AmgHierarchy&&) noexcept;
  AmgHierarchy& operator=(AmgHierarchy&&) noexcept;
  AmgHierarchy(const AmgHierarchy&) = delete;
  AmgHierarchy& operator=(const AmgHierarchy&) = delete;

  /// Builds the hierarchy of a (n >= 1, every diagonal entry positive). Throws
  /// NumericalError if a diagonal entry is not positive or the coarsest system is
  /// singular.
  void setup(const SparseMatrix& a, const AmgOptions& options = {});
  /// New values of the fine matrix on the pattern given to setup(): the Galerkin coarse
  /// operators recomputed with the kept interpolation, the coarsest LU renewed.
  void update_values(const std::vector<double>& values);
  /// One V-cycle for A x = b from the given x (updated in place).
  void vcycle(const double* b, double* x);
  /// One V-cycle for each of two right-hand sides at once (one pass over the operators).
  void vcycle(const double* b0, const double* b1, double* x0, double* x1);

  bool empty() const { return levels_.empty(); }
  int n_levels() const { return static_cast<int>(levels_.size()); }
  /// Sum of the nonzeros of all levels' operators over the fine operator's.
  double operator_complexity() const;
  const SparseMatrix& matrix() const { return levels_.front().a; }

  struct Workspace;  ///< setup temporaries (kept, so that a renewal reuses their memory)

 private:
  struct Level {
    SparseMatrix a;                  ///< the operator of this level
    SparseMatrix p, r;               ///< interpolation from the next coarser level, r = p^T
    SparseMatrix ap;                 ///< a p (its pattern kept for new values)
    std::vector<double> x, b, res;   ///< work vectors (levels below the finest)
    std::vector<double> inv_diag;    ///< 1 / diagonal
  };
  template <int K>
  void cycle(int level, const double* b, double* x);  // K right-hand sides interleaved
  void galerkin(int level);
  void factor_coarsest();

  std::vector<Level> levels_;
  Eigen::PartialPivLU<Eigen::MatrixXd> coarsest_;
  std::vector<double> dense_rhs_;
  std::vector<int> slot_;
  std::vector<double> pair_b_, pair_x_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace segwave::grid
