#pragma once
/// Elliptic grid generation on a linked segmented grid (equations 2-4 of the INMESH report).
///
/// Discrete equations at every interior point (central differences, unit spacing in
/// computational space, stencil in the host segment):
///   alpha (x_xixi + phi x_xi) - 2 beta x_xieta + gamma (x_etaeta + psi x_eta) = 0, same for y,
/// alpha = x_eta^2 + y_eta^2, beta = x_xi x_eta + y_xi y_eta, gamma = x_xi^2 + y_xi^2.
/// This is the INMESH report's equation (3) with J^2 P = alpha phi and J^2 Q = gamma psi: the
/// Thomas-Middlecoff scaling of the control functions, under which a line keeps exactly
/// the relative spacing of its controlling boundary (phi, psi = 0 is Laplace, P = Q = 0).
/// Irregular junction points (linking.hpp) satisfy x = mean of their edge neighbours.
/// Fixed points are never written. Both solvers solve the same discrete equations, so
/// they reach the same grid.
#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Control functions of one segment at its IL x JL local points (i fastest):
/// phi controls the xi lines (from the North/South controlling sides), psi the eta
/// lines (from East/West), each interpolated linearly across the segment.
struct SegmentControl {
  std::vector<double> phi;
  std::vector<double> psi;
};
using ControlSet = std::vector<SegmentControl>;

/// INMESH boundary-spacing control: on each side with KSEG, KSID != 0 the controlling
/// fixed side's point distribution s_k (cumulative chord length) gives
/// -(s_k+1 - 2 s_k + s_k-1) / ((s_k+1 - s_k-1) / 2); KSEG = KSID = 0 gives 0 (uniform).
/// Reads the controlling points from xy (their fixed values), so a moving fixed side
/// is followed when this is called again.
ControlSet control_functions(const GridSpec& spec, const Linking& linking, const Coordinates& xy);
/// phi = psi = 0 everywhere (Laplace generation).
ControlSet laplace_control(const Linking& linking);

/// The two solvers of the same discrete equations:
///  - Sor: INMESH point SOR (relaxation factor RF, card (1));
///  - PicardLu: lagged-coefficient (Picard) linearisation, its system factorised by
///    UMFPACK (LU) and the factorisation kept while it contracts the change (chord
///    iteration, also across calls), accelerated by Anderson mixing.
///  - NewtonKrylov: Newton's method with the exact Jacobian of the coupled (x, y) system,
///    each step by flexible GMRES as accurate as the residual falls (Eisenstat-Walker),
///    preconditioned block-diagonally by V-cycles of classical algebraic multigrid
///    (amg.hpp) of the mean of the Jacobian's x-x and y-y blocks; the hierarchy is kept
///    (also across calls), its coarse operators recomputed where that operator moved by
///    multigrid_renewal, set up anew where the Krylov steps grow; a backtracking
///    line search on the residual keeps every accepted grid unfolded.
///  - Automatic: NewtonKrylov while it converges; where it stalls (no tenfold fall of the
///    max point change within newton_stall_window iterations, a failed line search, a
///    multigrid breakdown, the iteration limit) PicardLu from the starting grid. Newton's
///    method converges quadratically from the transfinite start of smooth grids (the bump
///    channel: 7 iterations) and stalls on grids with strong spacing control (the C-grid
///    foil near a max change of 1e-4), which PicardLu converges.
enum class SolverKind { Sor, PicardLu, NewtonKrylov, Automatic };

/// One line of the convergence record.
struct IterationRecord {
  int iteration = 0;
  double max_change = 0.0;           ///< max over free points of |change of (x, y)| (length)
  double max_relative_change = 0.0;  ///< INMESH test: max |dx/x|, |dy/y| over |x|, |y| > E1
  bool refactorised = false;         ///< PicardLu: a new numeric factorisation was made
};

struct GenerationOptions {
  SolverKind solver = SolverKind::PicardLu;
  /// PicardLu, and SOR when sor_absolute_test: converged when max_change < tolerance.
  double tolerance = 1e-9;
  int max_iterations = 200;  ///< PicardLu (SOR uses sor.max_iterations)
  /// SOR: E1, E2, MAX, RF. Converged when max_relative_change < E2 (INMESH test), or
  /// max_change < tolerance when sor_absolute_test.
  SorParameters sor;
  bool sor_absolute_test = false;
  /// PicardLu: the chord iteration keeps its LU factorisation (also across calls) and
  /// renews it where the last step contracted the change by less than this factor and the
  /// steps still needed at that contraction would cost more than a new factorisation
  /// (UMFPACK's flop counts).
  double refactor_ratio = 0.7;
  /// NewtonKrylov: largest relative residual of a Newton step's linear solve.
  double newton_forcing = 0.1;
  /// NewtonKrylov: Krylov steps per Newton step at most.
  int krylov_iterations = 40;
  /// NewtonKrylov: V-cycles per preconditioner application.
  int multigrid_cycles = 1;
  /// NewtonKrylov: the multigrid's coarse operators are recomputed (kept splitting and
  /// interpolation) when an entry of its operator (rows scaled to a unit diagonal) has
  /// moved by more than this since the last renewal.
  double multigrid_renewal = 0.05;
  /// NewtonKrylov: a new multigrid setup is made when a solve took more than this many
  /// Krylov steps above the first solve after the last setup.
  int multigrid_growth = 2;
  /// Automatic: Newton-Krylov has stalled when its smallest max point change of the last
  /// this many iterations is above a tenth of the smallest before them.
  int newton_stall_window = 5;
  /// PicardLu: depth of the Anderson acceleration of the fixed-point iteration (0: off).
  int anderson_depth = 4;
  /// PicardLu: the Anderson history runs across new factorisations (else it restarts at
  /// each). Where the chord stalls every step is refactorised, and a restarted history
  /// leaves those Picard steps unaccelerated: the body-grid builder's rings with many body
  /// points contract by 0.95 per iteration that way, and converge in tens of iterations with
  /// the history kept. Off by default: on the benchmark channel (bench_grid) it takes 6
  /// factorisations instead of 3, on the Mesh1Mesh2 example 24 iterations instead of 23.
  bool anderson_across_factorisations = false;
  std::ostream* log = nullptr;  ///< convergence record, one line per logged iteration
  int log_every = 1;            ///< log iterations 1..10 and every log_every-th after
  /// Called after every iteration with its record (progress displays, callbacks of the
  /// Python module). An exception it throws ends the generation and propagates; xy then
  /// holds that iteration's grid.
  std::function<void(const IterationRecord&)> progress;
};

struct GenerationResult {
  bool converged = false;
  int iterations = 0;
  int n_factorisations = 0;  ///< numeric LU factorisations (PicardLu) or multigrid setups (NewtonKrylov)
  double seconds = 0.0;
  std::vector<IterationRecord> history;  ///< of the solver that produced the grid
  /// Automatic: the Newton-Krylov iterations spent before it stalled and PicardLu took
  /// over from the starting grid (0: Newton-Krylov produced the grid).
  int discarded_newton_iterations = 0;
  SolverKind used = SolverKind::PicardLu;  ///< the solver that produced the grid
};

/// Reusable generator for one topology: the sparsity pattern and the symbolic
/// factorisation are built once (first PicardLu solve) and reused by every later call,
/// e.g. every stage of every time step. Holds a reference to the Linking, which must
/// outlive it. Not copyable; movable.
class EllipticGenerator {
 public:
  explicit EllipticGenerator(const Linking& linking);
  ~EllipticGenerator();
  EllipticGenerator(EllipticGenerator&&) noexcept;
  EllipticGenerator& operator=(EllipticGenerator&&) noexcept;
  EllipticGenerator(const EllipticGenerator&) = delete;
  EllipticGenerator& operator=(const EllipticGenerator&) = delete;

  /// Iterates from the current free points of xy (warm start) to convergence; fixed
  /// points of xy are left bit-for-bit unchanged. Throws NumericalError on a non-finite
  /// value (xy then holds the last finite iterate). Not converging within the iteration
  /// limit is reported in the result, not thrown.
  GenerationResult generate(const ControlSet& control, Coordinates& xy, const GenerationOptions& options);

  const Linking& linking() const { return *linking_; }

  /// Frees the numeric factorisation (the symbolic analysis stays): the next PicardLu call
  /// factorises at its first iteration, so that its result depends only on its inputs, not
  /// on the calls before it (a run resumed from a checkpoint repeats it bit for bit).
  void drop_factorisation();

 private:
  struct Factor;
  GenerationResult generate_sor(const ControlSet& control, Coordinates& xy, const GenerationOptions& options);
  struct NewtonState;
  GenerationResult generate_picard_lu(const ControlSet& control, Coordinates& xy, const GenerationOptions& options);
  /// An Automatic attempt: iterations made (also when a step throws), stopped as stalled.
  struct NewtonAttempt {
    int iterations = 0;
    bool stalled = false;
  };
  /// With guard: stops (converged = false, guard->stalled) where the Automatic test says so.
  GenerationResult generate_newton(const ControlSet& control, Coordinates& xy, const GenerationOptions& options,
                                   NewtonAttempt* guard = nullptr);
  GenerationResult generate_automatic(const ControlSet& control, Coordinates& xy, const GenerationOptions& options);
  /// Newton system at xy, rows scaled as in assemble_linearised: the Jacobian's four
  /// blocks on the lagged-coefficient pattern, the right-hand sides, and the matrix of the
  /// preconditioner: the mean of the x-x and y-y blocks without the derivative of the row
  /// scale (which is proportional to the residual and may make them indefinite).
  struct Jacobian {
    std::vector<double> xx, xy, yx, yy, preconditioner, rx, ry;
  };
  void assemble_jacobian(const ControlSet& control, const Coordinates& xy, Jacobian& j) const;
  /// The lagged-coefficient system at xy: CSR values (rows scaled to a unit diagonal) and
  /// the right-hand sides -F(x), -F(y) per unknown.
  void assemble_linearised(const ControlSet& control, const Coordinates& xy, std::vector<double>& values,
                           std::vector<double>& rx, std::vector<double>& ry) const;
  void build_pattern();

  const Linking* linking_;
  std::vector<int> free_;      ///< global index of unknown u
  std::vector<int> row_ptr_;   ///< CSR of the unknowns' rows
  std::vector<int> col_;
  std::vector<int> pos_;       ///< per unknown, 9 stencil slots (Interior) -> value position, -1 fixed
  std::vector<int> nb_pos_;    ///< per irregular neighbour entry -> value position, -1 fixed
  std::vector<int> diag_pos_;  ///< per unknown -> value position of the diagonal
  std::unique_ptr<Factor> factor_;
  std::unique_ptr<NewtonState> newton_;
  Jacobian jacobian_;
};

/// Writes the convergence record of a result as a table.
void print_convergence(const GenerationResult& result, std::ostream& out);

}  // namespace segwave::grid
