#pragma once
/// The Laplace operator for the perturbation potential on a linked segmented grid.
///
/// Discretisation (docs/flow.md): conservative (Galerkin flux) form, assembled element by
/// element over the segment linking's unique physical cells (Linking::cells(), each overlap
/// strip cell once) and its junction polygons (Linking::junction_polygons()):
///  - quadrilateral cell: bilinear (Q1) isoparametric fluxes, 2 x 2 Gauss points; on a
///    Cartesian grid this is the 9-point finite-difference stencil;
///  - N-sided junction polygon: N linear triangles about its centroid, the centroid value
///    eliminated (static condensation), so the polygon couples only its N grid points.
/// The matrix is symmetric positive (semi-)definite: CHOLMOD, symbolic analysis once per
/// topology (constructor), numeric factorisation per geometry (assemble()), any number of
/// right-hand sides per factorisation (solve()); or conjugate gradients preconditioned by
/// an earlier factorisation or by algebraic multigrid (LaplaceMethod).
///
/// Boundary conditions by fixed side (flow::BoundaryConditions, the fixed sides as the
/// linking knows them): Neumann (outward normal derivative g, integrated along the side's
/// edges with 2-point Gauss) or Dirichlet (values eliminated symmetrically).
/// Without any Dirichlet point the constant is fixed by phi = 0 at the pinned point 0.
///
/// Wake cuts: a cut lies on an M connection (a grid::SideRef: segment s, side sigma), along the line at
/// depth 1 of that side (= the partner's matched side). The B side of the cut is the
/// interior of s (cells between depth 1 and 2 of sigma), the A side the partner's interior.
/// The potential stored at a cut point is the A-side value; phi_B = phi_A + jump[k], k the
/// position along the side in normal order. The matrix never sees the cut: cells of the
/// B side take their cut corners shifted by the jump, which moves to the right-hand side,
/// so phi is linear in the jump (phi = phi_0 + J phi_1 from one factorisation) and any
/// distribution jump(k) (the unsteady wake) is just another right-hand side.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "segwave/flow/conditions.hpp"
#include "segwave/flow/potential.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::flow {

namespace detail {
class KeptPreconditioner;
}

/// A boundary edge: an edge of exactly one element, on a fixed side.
struct BoundaryEdge {
  int a = 0, b = 0;     ///< global points
  grid::SideRef side;   ///< the fixed side it lies on
  double nx = 0.0, ny = 0.0;            ///< unit normal out of the fluid domain (current geometry)
  double length = 0.0;
  SideCondition condition;              ///< of its side
};

/// Data of one right-hand side.
struct LaplaceData {
  /// -Laplacian(phi) = source (empty: 0).
  std::function<double(double x, double y)> source;
  /// Outward normal derivative on Neumann edges at a point of the edge (empty: 0).
  std::function<double(const BoundaryEdge& edge, double x, double y)> flux;
  /// Values per global point, read at Dirichlet points (empty: 0).
  std::vector<double> dirichlet;
  /// Per cut, the jump per cut point (empty: 0; an inner vector may be empty too).
  std::vector<std::vector<double>> jumps;
};

/// How LaplaceSolver solves the matrix of a reassembly (assemble() on a moved grid).
enum class LaplaceMethod {
  /// Every assembled matrix is factorised (CHOLMOD); a solve is one back-substitution.
  /// The reference.
  Factorise,
  /// Conjugate gradients on the assembled matrix, preconditioned by the Cholesky
  /// factorisation of an earlier one, started from the best combination of the earlier
  /// solutions of the same right-hand side (its position in the data); renewed when the
  /// last solve cost more flops than the mean per solve since it was made, its own
  /// flops included. A solve right after a factorisation is one back-substitution.
  KeptFactorCg,
  /// Conjugate gradients on the assembled matrix, preconditioned by one V-cycle of a
  /// Ruge-Stueben algebraic multigrid hierarchy (grid::AmgHierarchy: forward Gauss-Seidel
  /// before, backward after the coarse correction, so a symmetric preconditioner) set up
  /// on an earlier matrix; each assembly recomputes its coarse operators (Galerkin, on the
  /// kept interpolation), and a new setup is made by KeptFactorCg's rule (the setup's
  /// cost in place of the factorisation's). The same initial guesses, convergence test
  /// and direct fallback as KeptFactorCg.
  AmgCg,
};

struct LaplaceSolveOptions {
  LaplaceMethod method = LaplaceMethod::KeptFactorCg;
  /// KeptFactorCg, AmgCg: converged when the preconditioned correction (an estimate of the
  /// error of the unknowns) is below tolerance * max |phi| in every right-hand side; the
  /// correction is then added.
  double tolerance = 1e-12;
  /// KeptFactorCg, AmgCg: beyond this, the matrix is factorised and solved directly.
  int max_iterations = 30;
  /// KeptFactorCg, AmgCg: the initial guess of a right-hand side is the energy-norm best
  /// combination of its last projection_depth solutions (0: from zero).
  int projection_depth = 8;
};

/// Work done by a LaplaceSolver since construction.
struct LaplaceSolveCounts {
  long factorisations = 0;
  long solves = 0;              ///< calls of solve() (any number of right-hand sides)
  long iterations = 0;          ///< conjugate-gradient iterations, summed over right-hand sides
  long back_substitutions = 0;  ///< per right-hand side
  long multigrid_setups = 0;    ///< AmgCg: hierarchies set up
  long cycles = 0;              ///< AmgCg: V-cycles, per right-hand side
  double factorise_seconds = 0.0;
  double multigrid_seconds = 0.0;  ///< AmgCg: setups and coarse-operator updates inside assemble() (wall)
  double solve_seconds = 0.0;   ///< the linear solves inside solve() (wall)
};

class LaplaceSolver {
 public:
  /// Topology: pattern, Dirichlet points, cut bookkeeping and the symbolic factorisation.
  /// Each cut is the M connection (segment s, side sigma) whose segment s is the cut's B side.
  LaplaceSolver(const grid::Linking& linking, BoundaryConditions conditions, std::vector<grid::SideRef> cuts = {});
  ~LaplaceSolver();
  LaplaceSolver(LaplaceSolver&&) noexcept;
  LaplaceSolver& operator=(LaplaceSolver&&) noexcept;
  LaplaceSolver(const LaplaceSolver&) = delete;
  LaplaceSolver& operator=(const LaplaceSolver&) = delete;

  /// Assembles the matrix for a geometry (element fluxes, boundary edges) and factorises it
  /// numerically (the symbolic analysis is reused) -- under KeptFactorCg only when the
  /// kept factorisation of an earlier matrix no longer pays, under AmgCg not at all (the
  /// multigrid follows the matrix instead; LaplaceMethod). Throws
  /// NumericalError on a folded cell or a failed factorisation.
  void assemble(const grid::Coordinates& xy);
  /// Only the assembly (for benchmarks); factorise() then completes assemble().
  void assemble_matrix(const grid::Coordinates& xy);
  /// Numeric factorisation of the assembled matrix.
  void factorise();
  void set_solve_options(const LaplaceSolveOptions& options);
  /// KeptFactorCg: the next assemble() factorises (AmgCg: sets up a new hierarchy) and the
  /// earlier solutions kept for initial guesses are forgotten, as in a new solver (called
  /// where a checkpoint is written).
  void forget_kept_factorisation();
  const LaplaceSolveOptions& solve_options() const { return solve_options_; }
  LaplaceSolveCounts solve_counts() const;

  /// phi at every global point (A-side values at cut points) for each data set, all with
  /// one factorisation (KeptFactorCg, AmgCg: the unknowns to its tolerance; the guesses it keeps
  /// change the result only within that tolerance).
  std::vector<std::vector<double>> solve(const std::vector<LaplaceData>& data) const;
  std::vector<double> solve(const LaplaceData& data) const { return solve(std::vector<LaplaceData>{data})[0]; }

  /// The assembled operator applied to phi, at every global point, on the geometry of the
  /// last assembly: R_i = sum over elements of (K_e phi_e)_i. For a discrete solution with
  /// no source, R_i at a Dirichlet point is the variationally consistent outward flux
  /// int N_i d(phi)/dn ds (zero at interior points up to round-off). Dividing by the
  /// lumped boundary length gives d(phi)/dn; this discrete Dirichlet-to-Neumann map is
  /// symmetric, which is what conserves the wave energy. With cuts, the potential's jumps
  /// shift the cut corners of the B-side elements as the assembly does, so R is again
  /// zero at every free point of a solution.
  std::vector<double> reaction(const Potential& potential) const;

  const grid::Linking& linking() const { return *linking_; }
  const BoundaryConditions& conditions() const { return conditions_; }
  int n_unknowns() const { return n_unknowns_; }
  /// Number of nonzeros of the stored (lower) triangle of the matrix.
  long n_nonzeros() const;
  bool is_dirichlet(int g) const { return unknown_[g] < 0; }
  const std::vector<BoundaryEdge>& boundary_edges() const { return edges_; }
  const std::vector<grid::SideRef>& cuts() const { return cuts_; }
  /// Global points of cut c in normal order along its side (the jump's index k).
  const std::vector<int>& cut_points(int c) const { return cut_points_[c]; }
  /// Point pinned to 0 when there is no Dirichlet side (-1 otherwise).
  int pinned_point() const { return pinned_; }

 private:
  struct Element {
    int n = 0;          ///< 4 (cell) or N (polygon)
    int first = 0;      ///< offset into nodes_ / positions (n*n entries)
  };
  /// Element matrix (n x n, row-major) of element e at xy into K.
  void element_matrix(int e, const grid::Coordinates& xy, double* K) const;
  /// Offset of element e's matrix in element_values_ (and node_pos_).
  std::size_t element_offset(int e) const { return element_offset_[e]; }

  const grid::Linking* linking_;
  BoundaryConditions conditions_;
  std::vector<grid::SideRef> cuts_;
  std::vector<std::vector<int>> cut_points_;
  std::vector<int> unknown_;  ///< per global point: unknown index or -1 (Dirichlet)
  int n_unknowns_ = 0;
  int pinned_ = -1;
  std::vector<Element> elements_;
  std::vector<int> nodes_;       ///< element nodes, concatenated
  std::vector<int> node_pos_;   ///< per element node pair (row-major n*n): >= 0 matrix value, <= -2 coupling, -1 none
  std::vector<std::size_t> element_offset_;  ///< per element, its first entry in node_pos_
  std::vector<double> element_values_;       ///< per element node pair: the element matrices of the last assembly
  std::vector<int> coupling_row_, coupling_col_;  ///< unknown row, Dirichlet global point
  std::vector<double> coupling_val_;
  /// B-side elements of cuts: element, and per node the (cut, k) shift or -1.
  struct Shifted {
    int element = 0;
    std::vector<std::array<int, 2>> shift;  ///< per node {cut, k}, cut = -1: none
    std::vector<double> K;                  ///< element matrix (current geometry)
  };
  std::vector<Shifted> shifted_;
  std::vector<BoundaryEdge> edges_;
  std::vector<int> edge_element_;
  grid::Coordinates xy_;  ///< geometry of the last assembly (for loads)
  LaplaceSolveOptions solve_options_;
  std::unique_ptr<detail::KeptPreconditioner> spd_;
};

}  // namespace segwave::flow
