// The Laplace operator on a linked segmented grid: assembly over the linking's cells and
// junction polygons, boundary conditions, wake-cut shifts and the CHOLMOD factorisation.
#include "segwave/flow/laplace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "kept_preconditioner.hpp"
#include "segwave/core/error.hpp"

namespace segwave::flow {

using grid::Coordinates;
using grid::Linking;
using grid::Side;

namespace {

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

constexpr double gauss_lo = 0.5 - 0.5 / 1.7320508075688772;  // 2-point Gauss on [0, 1]
constexpr double gauss_hi = 0.5 + 0.5 / 1.7320508075688772;

/// Q1 shape function derivatives at (xi, eta) in [0,1]^2, corners (0,0),(1,0),(1,1),(0,1).
void q1_derivatives(double xi, double eta, double dxi[4], double deta[4]) {
  dxi[0] = -(1 - eta), dxi[1] = (1 - eta), dxi[2] = eta, dxi[3] = -eta;
  deta[0] = -(1 - xi), deta[1] = -xi, deta[2] = xi, deta[3] = (1 - xi);
}

/// Stiffness (4x4, row-major) and optionally the load of f of a bilinear cell.
/// Returns false if the Jacobian determinant changes sign or vanishes at a Gauss point.
bool q1_cell(const double px[4], const double py[4], double K[16], const std::function<double(double, double)>* f,
             double b[4]) {
  const double g[2] = {gauss_lo, gauss_hi};
  std::fill(K, K + 16, 0.0);
  if (b) std::fill(b, b + 4, 0.0);
  int sign = 0;
  for (double xi : g)
    for (double eta : g) {
      double dxi[4], deta[4];
      q1_derivatives(xi, eta, dxi, deta);
      double xx = 0, xe = 0, yx = 0, ye = 0;
      for (int a = 0; a < 4; ++a) {
        xx += dxi[a] * px[a], xe += deta[a] * px[a];
        yx += dxi[a] * py[a], ye += deta[a] * py[a];
      }
      const double det = xx * ye - xe * yx;
      const int sg = det > 0 ? 1 : (det < 0 ? -1 : 0);
      if (sg == 0 || (sign != 0 && sg != sign)) return false;
      sign = sg;
      const double w = 0.25 * std::abs(det);
      double gx[4], gy[4];
      for (int a = 0; a < 4; ++a) {
        gx[a] = (ye * dxi[a] - yx * deta[a]) / det;
        gy[a] = (-xe * dxi[a] + xx * deta[a]) / det;
      }
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 4; ++c) K[4 * a + c] += w * (gx[a] * gx[c] + gy[a] * gy[c]);
      if (b && f && *f) {
        double x = 0, y = 0;
        const double N[4] = {(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta};
        for (int a = 0; a < 4; ++a) x += N[a] * px[a], y += N[a] * py[a];
        const double fv = (*f)(x, y);
        for (int a = 0; a < 4; ++a) b[a] += w * fv * N[a];
      }
    }
  return true;
}

/// Stiffness of a bilinear cell (4x4, row-major), as q1_cell without a load: the
/// Jacobian from the edge vectors, the gradients formed unscaled and the Gauss weight
/// folded into one factor per point, the symmetric half computed. Returns false as
/// q1_cell does.
bool q1_stiffness(const double px[4], const double py[4], double K[16]) {
  // x_xi = ex0 (1 - eta) + ex1 eta (bottom, top edges), x_eta = fx0 (1 - xi) + fx1 xi.
  const double ex0 = px[1] - px[0], ex1 = px[2] - px[3], fx0 = px[3] - px[0], fx1 = px[2] - px[1];
  const double ey0 = py[1] - py[0], ey1 = py[2] - py[3], fy0 = py[3] - py[0], fy1 = py[2] - py[1];
  static constexpr double g[2] = {gauss_lo, gauss_hi};
  double k00 = 0, k01 = 0, k02 = 0, k03 = 0, k11 = 0, k12 = 0, k13 = 0, k22 = 0, k23 = 0, k33 = 0;
  int sign = 0;
  for (double xi : g)
    for (double eta : g) {
      const double xx = ex0 + (ex1 - ex0) * eta, yx = ey0 + (ey1 - ey0) * eta;
      const double xe = fx0 + (fx1 - fx0) * xi, ye = fy0 + (fy1 - fy0) * xi;
      const double det = xx * ye - xe * yx;
      const int sg = det > 0 ? 1 : (det < 0 ? -1 : 0);
      if (sg == 0 || (sign != 0 && sg != sign)) return false;
      sign = sg;
      // dN/dxi = (-(1-eta), 1-eta, eta, -eta), dN/deta = (-(1-xi), -xi, xi, 1-xi);
      // grad N_a = (u_a, v_a) / det, weight |det| / 4: K_ac += (u_a u_c + v_a v_c) / (4 |det|).
      const double w = 0.25 / std::abs(det);
      const double e1 = 1 - eta, x1 = 1 - xi;
      const double u0 = -ye * e1 + yx * x1, v0 = xe * e1 - xx * x1;
      const double u1 = ye * e1 + yx * xi, v1 = -xe * e1 - xx * xi;
      const double u2 = ye * eta - yx * xi, v2 = -xe * eta + xx * xi;
      const double u3 = -ye * eta - yx * x1, v3 = xe * eta + xx * x1;
      k00 += w * (u0 * u0 + v0 * v0), k01 += w * (u0 * u1 + v0 * v1), k02 += w * (u0 * u2 + v0 * v2);
      k03 += w * (u0 * u3 + v0 * v3), k11 += w * (u1 * u1 + v1 * v1), k12 += w * (u1 * u2 + v1 * v2);
      k13 += w * (u1 * u3 + v1 * v3), k22 += w * (u2 * u2 + v2 * v2), k23 += w * (u2 * u3 + v2 * v3);
      k33 += w * (u3 * u3 + v3 * v3);
    }
  K[0] = k00, K[1] = K[4] = k01, K[2] = K[8] = k02, K[3] = K[12] = k03;
  K[5] = k11, K[6] = K[9] = k12, K[7] = K[13] = k13;
  K[10] = k22, K[11] = K[14] = k23, K[15] = k33;
  return true;
}

/// N-gon: linear triangles about the centroid, centroid eliminated. K is n x n row-major.
void polygon_element(int n, const double* px, const double* py, std::vector<double>& K,
                     const std::function<double(double, double)>* f, std::vector<double>* b) {
  const int m = n + 1;  // last = centroid
  std::vector<double> A(static_cast<std::size_t>(m * m), 0.0), load(static_cast<std::size_t>(m), 0.0);
  double cx = 0, cy = 0;
  for (int k = 0; k < n; ++k) cx += px[k], cy += py[k];
  cx /= n, cy /= n;
  for (int k = 0; k < n; ++k) {
    const int v[3] = {n, k, (k + 1) % n};
    const double X[3] = {cx, px[k], px[(k + 1) % n]}, Y[3] = {cy, py[k], py[(k + 1) % n]};
    const double area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    const double area = 0.5 * std::abs(area2);
    SEGWAVE_REQUIRE(area > 0, "junction polygon with a degenerate triangle");
    double bb[3], cc[3];
    for (int a = 0; a < 3; ++a) {
      bb[a] = Y[(a + 1) % 3] - Y[(a + 2) % 3];
      cc[a] = X[(a + 2) % 3] - X[(a + 1) % 3];
    }
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) A[v[a] * m + v[c]] += (bb[a] * bb[c] + cc[a] * cc[c]) / (4 * area);
    if (b && f && *f) {  // edge-midpoint rule, exact for quadratics
      for (int e = 0; e < 3; ++e) {
        const int p = e, q = (e + 1) % 3;
        const double fv = (*f)(0.5 * (X[p] + X[q]), 0.5 * (Y[p] + Y[q]));
        load[v[p]] += area / 3 * fv * 0.5;
        load[v[q]] += area / 3 * fv * 0.5;
      }
    }
  }
  K.assign(static_cast<std::size_t>(n * n), 0.0);
  const double kcc = A[n * m + n];
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) K[a * n + c] = A[a * m + c] - A[a * m + n] * A[n * m + c] / kcc;
  if (b) {
    b->assign(static_cast<std::size_t>(n), 0.0);
    for (int a = 0; a < n; ++a) (*b)[a] = load[a] - A[a * m + n] * load[n] / kcc;
  }
}

}  // namespace


LaplaceSolver::~LaplaceSolver() = default;
LaplaceSolver::LaplaceSolver(LaplaceSolver&&) noexcept = default;
LaplaceSolver& LaplaceSolver::operator=(LaplaceSolver&&) noexcept = default;

LaplaceSolver::LaplaceSolver(const Linking& linking, BoundaryConditions conditions, std::vector<grid::SideRef> cuts)
    : linking_(&linking), conditions_(std::move(conditions)), cuts_(std::move(cuts)) {
  const Linking& L = linking;
  const int np = L.n_points();
  SEGWAVE_REQUIRE(conditions_.n_segments() == L.n_segments(), "flow: side conditions for " << conditions_.n_segments()
                                                                 << " segments, the grid has " << L.n_segments());

  // Fixed sides: which side each boundary edge lies on; Dirichlet points.
  std::unordered_map<std::uint64_t, grid::SideRef> side_of_edge;
  std::vector<char> dirichlet(static_cast<std::size_t>(np), 0);
  bool any_dirichlet = false;
  for (int s = 0; s < L.n_segments(); ++s)
    for (Side side : grid::all_sides) {
      const grid::SideRef ref{s, side};
      if (!L.is_fixed(ref)) continue;
      const auto pts = L.side_points(ref, 0);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) side_of_edge.emplace(edge_key(pts[k], pts[k + 1]), ref);
      if (conditions_[ref].dirichlet()) {
        for (int g : pts) dirichlet[g] = 1;
        any_dirichlet = true;
      }
    }
  if (!any_dirichlet) {
    pinned_ = 0;
    dirichlet[0] = 1;
  }
  unknown_.assign(static_cast<std::size_t>(np), -1);
  for (int g = 0; g < np; ++g)
    if (!dirichlet[g]) unknown_[g] = n_unknowns_++;
  SEGWAVE_REQUIRE(n_unknowns_ > 0, "flow: no unknowns (every point is a Dirichlet point)");

  // Elements.
  for (const grid::Cell& c : L.cells()) {
    elements_.push_back({4, static_cast<int>(nodes_.size())});
    nodes_.insert(nodes_.end(), c.points.begin(), c.points.end());
  }
  for (const auto& poly : L.junction_polygons()) {
    elements_.push_back({static_cast<int>(poly.size()), static_cast<int>(nodes_.size())});
    nodes_.insert(nodes_.end(), poly.begin(), poly.end());
  }
  const int ne = static_cast<int>(elements_.size());

  // Boundary edges: edges of exactly one element.
  {
    std::unordered_map<std::uint64_t, std::pair<int, int>> count;  // key -> (count, element)
    count.reserve(nodes_.size() * 2);
    for (int e = 0; e < ne; ++e) {
      const Element& el = elements_[e];
      for (int k = 0; k < el.n; ++k) {
        const int a = nodes_[el.first + k], b = nodes_[el.first + (k + 1) % el.n];
        auto& c = count[edge_key(a, b)];
        ++c.first;
        c.second = e;
      }
    }
    for (int e = 0; e < ne; ++e) {
      const Element& el = elements_[e];
      for (int k = 0; k < el.n; ++k) {
        const int a = nodes_[el.first + k], b = nodes_[el.first + (k + 1) % el.n];
        if (count[edge_key(a, b)].first != 1) continue;
        const auto it = side_of_edge.find(edge_key(a, b));
        SEGWAVE_REQUIRE(it != side_of_edge.end(),
                        "flow: boundary edge between points " << a << " and " << b << " lies on no fixed side");
        BoundaryEdge edge;
        edge.a = a, edge.b = b, edge.side = it->second;
        edge.condition = conditions_[edge.side];
        edges_.push_back(edge);
        edge_element_.push_back(e);
      }
    }
  }

  // Cuts: B-side elements and their shifted nodes.
  std::vector<std::unordered_map<int, int>> cut_k(cuts_.size());
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    const grid::SideRef& cut = cuts_[c];
    SEGWAVE_REQUIRE(cut.segment >= 0 && cut.segment < L.n_segments(), "flow: wake cut on segment " << cut.segment + 1
                                                                      << " of " << L.n_segments());
    cut_points_.push_back(L.side_points(cut, 1));
    for (std::size_t k = 0; k < cut_points_[c].size(); ++k) cut_k[c][cut_points_[c][k]] = static_cast<int>(k);
    const auto d0 = L.side_points(cut, 0), d2 = L.side_points(cut, 2);
    const std::unordered_set<int> s0(d0.begin(), d0.end()), s2(d2.begin(), d2.end());
    for (int e = 0; e < static_cast<int>(L.cells().size()); ++e) {
      const Element& el = elements_[e];
      bool has_cut = false, has0 = false, has2 = false;
      for (int k = 0; k < el.n; ++k) {
        const int g = nodes_[el.first + k];
        has_cut |= cut_k[c].count(g) > 0;
        has0 |= s0.count(g) > 0 && cut_k[c].count(g) == 0;
        has2 |= s2.count(g) > 0 && cut_k[c].count(g) == 0;
      }
      if (!has_cut || !has2 || has0) continue;
      auto it = std::find_if(shifted_.begin(), shifted_.end(), [e](const Shifted& sh) { return sh.element == e; });
      if (it == shifted_.end()) {
        shifted_.push_back({e, std::vector<std::array<int, 2>>(static_cast<std::size_t>(el.n), {-1, 0}), {}});
        it = shifted_.end() - 1;
      }
      for (int k = 0; k < el.n; ++k) {
        const auto f = cut_k[c].find(nodes_[el.first + k]);
        if (f != cut_k[c].end()) it->shift[k] = {static_cast<int>(c), f->second};
      }
    }
  }

  // Pattern: lower triangle CSC of the unknowns, couplings to Dirichlet points.
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(n_unknowns_));
  for (int e = 0; e < ne; ++e) {
    const Element& el = elements_[e];
    for (int a = 0; a < el.n; ++a)
      for (int b = 0; b < el.n; ++b) {
        const int ua = unknown_[nodes_[el.first + a]], ub = unknown_[nodes_[el.first + b]];
        if (ua >= 0 && ub >= 0 && ua >= ub) rows[ub].push_back(ua);
      }
  }
  long nnz = 0;
  for (auto& r : rows) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    nnz += static_cast<long>(r.size());
  }
  std::vector<int> col_ptr(static_cast<std::size_t>(n_unknowns_) + 1, 0), row_index;
  row_index.reserve(static_cast<std::size_t>(nnz));
  for (int c = 0; c < n_unknowns_; ++c) {
    row_index.insert(row_index.end(), rows[c].begin(), rows[c].end());
    col_ptr[c + 1] = col_ptr[c] + static_cast<int>(rows[c].size());
  }
  const int* Ap = col_ptr.data();
  const int* Ai = row_index.data();
  std::unordered_map<std::uint64_t, int> coupling_index;
  node_pos_.reserve(static_cast<std::size_t>(ne) * 16);
  for (int e = 0; e < ne; ++e) {
    const Element& el = elements_[e];
    element_offset_.push_back(node_pos_.size());
    for (int a = 0; a < el.n; ++a)
      for (int b = 0; b < el.n; ++b) {
        const int ga = nodes_[el.first + a], gb = nodes_[el.first + b];
        const int ua = unknown_[ga], ub = unknown_[gb];
        int pos = -1;
        if (ua >= 0 && ub >= 0 && ua >= ub) {
          const int* begin = Ai + Ap[ub];
          const int* end = Ai + Ap[ub + 1];
          pos = static_cast<int>(std::lower_bound(begin, end, ua) - Ai);
        } else if (ua >= 0 && ub < 0) {
          const std::uint64_t key = (static_cast<std::uint64_t>(ua) << 32) | static_cast<std::uint64_t>(gb);
          auto [it, inserted] = coupling_index.emplace(key, static_cast<int>(coupling_row_.size()));
          if (inserted) coupling_row_.push_back(ua), coupling_col_.push_back(gb);
          pos = -2 - it->second;
        }
        node_pos_.push_back(pos);
      }
  }
  coupling_val_.assign(coupling_row_.size(), 0.0);
  // Symbolic analysis (fill-reducing ordering) once per topology.
  spd_ = std::make_unique<detail::KeptPreconditioner>(n_unknowns_, col_ptr, row_index);
}

long LaplaceSolver::n_nonzeros() const { return spd_->n_nonzeros(); }

void LaplaceSolver::element_matrix(int e, const Coordinates& xy, double* K) const {
  const Element& el = elements_[e];
  if (el.n == 4 && e < static_cast<int>(linking_->cells().size())) {
    double px[4], py[4];
    for (int k = 0; k < 4; ++k) px[k] = xy.x[nodes_[el.first + k]], py[k] = xy.y[nodes_[el.first + k]];
    if (!q1_stiffness(px, py, K)) {
      const auto& o = linking_->cells()[e].origin;
      throw NumericalError("flow: folded cell at segment " + std::to_string(o.segment + 1) + " (i, j) = (" +
                           std::to_string(o.i + 1) + ", " + std::to_string(o.j + 1) + ")");
    }
  } else {
    std::vector<double> px(static_cast<std::size_t>(el.n)), py(static_cast<std::size_t>(el.n)), Kp;
    for (int k = 0; k < el.n; ++k) px[k] = xy.x[nodes_[el.first + k]], py[k] = xy.y[nodes_[el.first + k]];
    polygon_element(el.n, px.data(), py.data(), Kp, nullptr, nullptr);
    std::copy(Kp.begin(), Kp.end(), K);
  }
}

void LaplaceSolver::assemble_matrix(const Coordinates& xy) {
  const int np = linking_->n_points();
  SEGWAVE_REQUIRE(static_cast<int>(xy.x.size()) == np && static_cast<int>(xy.y.size()) == np,
                  "flow: coordinates for " << xy.x.size() << " points, the grid has " << np);
  xy_ = xy;
  double* Ax = spd_->values();
  std::fill(Ax, Ax + n_nonzeros(), 0.0);
  std::fill(coupling_val_.begin(), coupling_val_.end(), 0.0);
  element_values_.resize(node_pos_.size());
  std::size_t pos = 0;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    const int n = elements_[e].n;
    double* K = element_values_.data() + pos;
    element_matrix(e, xy, K);
    for (int k = 0; k < n * n; ++k, ++pos) {
      const int p = node_pos_[pos];
      if (p >= 0)
        Ax[p] += K[k];
      else if (p <= -2)
        coupling_val_[static_cast<std::size_t>(-2 - p)] += K[k];
    }
  }
  for (Shifted& sh : shifted_) {
    const double* K = element_values_.data() + element_offset(sh.element);
    sh.K.assign(K, K + elements_[sh.element].n * elements_[sh.element].n);
  }
  // Boundary edge normals (out of the fluid: away from the element's centroid).
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    BoundaryEdge& ed = edges_[k];
    const Element& el = elements_[edge_element_[k]];
    double cx = 0, cy = 0;
    for (int m = 0; m < el.n; ++m) cx += xy.x[nodes_[el.first + m]], cy += xy.y[nodes_[el.first + m]];
    cx /= el.n, cy /= el.n;
    const double dx = xy.x[ed.b] - xy.x[ed.a], dy = xy.y[ed.b] - xy.y[ed.a];
    ed.length = std::hypot(dx, dy);
    ed.nx = dy / ed.length, ed.ny = -dx / ed.length;
    const double mx = 0.5 * (xy.x[ed.a] + xy.x[ed.b]) - cx, my = 0.5 * (xy.y[ed.a] + xy.y[ed.b]) - cy;
    if (ed.nx * mx + ed.ny * my < 0) ed.nx = -ed.nx, ed.ny = -ed.ny;
  }
}

void LaplaceSolver::factorise() { spd_->factorise(); }

void LaplaceSolver::forget_kept_factorisation() { spd_->forget(); }

void LaplaceSolver::assemble(const Coordinates& xy) {
  assemble_matrix(xy);
  spd_->matrix_changed(solve_options_.method);
}

void LaplaceSolver::set_solve_options(const LaplaceSolveOptions& options) {
  SEGWAVE_REQUIRE(options.tolerance > 0 && options.tolerance < 1 && options.max_iterations >= 1,
                  "flow: solve tolerance " << options.tolerance << " (need 0 < tolerance < 1), max iterations "
                                           << options.max_iterations << " (need >= 1)");
  solve_options_ = options;
}

LaplaceSolveCounts LaplaceSolver::solve_counts() const {
  const detail::KeptPreconditionerCounts& c = spd_->counts();
  LaplaceSolveCounts out;
  out.factorisations = c.factorisations;
  out.solves = c.solves;
  out.iterations = c.iterations;
  out.back_substitutions = c.back_substitutions;
  out.multigrid_setups = c.multigrid_setups;
  out.cycles = c.cycles;
  out.factorise_seconds = c.factorise_seconds;
  out.multigrid_seconds = c.multigrid_seconds;
  out.solve_seconds = c.solve_seconds;
  return out;
}

std::vector<std::vector<double>> LaplaceSolver::solve(const std::vector<LaplaceData>& data) const {
  const int np = linking_->n_points();
  const std::size_t nrhs = data.size();
  const std::size_t nu = static_cast<std::size_t>(n_unknowns_);
  std::vector<double> rhs(nu * nrhs, 0.0);
  double* bx = rhs.data();
  for (std::size_t r = 0; r < nrhs; ++r) {
    const LaplaceData& d = data[r];
    double* b = bx + r * static_cast<std::size_t>(n_unknowns_);
    auto dir = [&](int g) {
      if (g == pinned_) return 0.0;
      return d.dirichlet.empty() ? 0.0 : d.dirichlet[g];
    };
    if (!d.dirichlet.empty())
      SEGWAVE_REQUIRE(static_cast<int>(d.dirichlet.size()) == np, "flow: Dirichlet data for " << d.dirichlet.size()
                                                                   << " points, the grid has " << np);
    // Source.
    if (d.source) {
      std::vector<double> px, py, K, bl;
      for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
        const Element& el = elements_[e];
        px.resize(static_cast<std::size_t>(el.n)), py.resize(static_cast<std::size_t>(el.n));
        for (int k = 0; k < el.n; ++k) px[k] = xy_.x[nodes_[el.first + k]], py[k] = xy_.y[nodes_[el.first + k]];
        if (e < static_cast<int>(linking_->cells().size())) {
          double Kq[16], bq[4];
          q1_cell(px.data(), py.data(), Kq, &d.source, bq);
          bl.assign(bq, bq + 4);
        } else {
          polygon_element(el.n, px.data(), py.data(), K, &d.source, &bl);
        }
        for (int k = 0; k < el.n; ++k) {
          const int u = unknown_[nodes_[el.first + k]];
          if (u >= 0) b[u] += bl[k];
        }
      }
    }
    // Neumann fluxes.
    if (d.flux)
      for (const BoundaryEdge& ed : edges_) {
        if (ed.condition.dirichlet()) continue;
        const int ua = unknown_[ed.a], ub = unknown_[ed.b];
        for (double t : {gauss_lo, gauss_hi}) {
          const double x = (1 - t) * xy_.x[ed.a] + t * xy_.x[ed.b], y = (1 - t) * xy_.y[ed.a] + t * xy_.y[ed.b];
          const double w = 0.5 * ed.length * d.flux(ed, x, y);
          if (ua >= 0) b[ua] += w * (1 - t);
          if (ub >= 0) b[ub] += w * t;
        }
      }
    // Dirichlet values.
    for (std::size_t k = 0; k < coupling_row_.size(); ++k) b[coupling_row_[k]] -= coupling_val_[k] * dir(coupling_col_[k]);
    // Jumps across cuts: B-side elements see their cut corners shifted.
    if (!d.jumps.empty()) {
      SEGWAVE_REQUIRE(d.jumps.size() == cuts_.size(), "flow: jumps for " << d.jumps.size() << " cuts, the solver has "
                                                                          << cuts_.size());
      for (std::size_t c = 0; c < cuts_.size(); ++c)
        SEGWAVE_REQUIRE(d.jumps[c].empty() || d.jumps[c].size() == cut_points_[c].size(),
                        "flow: cut " << c + 1 << ": jump for " << d.jumps[c].size() << " points, the cut has "
                                     << cut_points_[c].size());
      for (const Shifted& sh : shifted_) {
        const Element& el = elements_[sh.element];
        std::vector<double> s(static_cast<std::size_t>(el.n), 0.0);
        bool any = false;
        for (int k = 0; k < el.n; ++k) {
          const auto [c, kk] = sh.shift[k];
          if (c >= 0 && !d.jumps[c].empty()) s[k] = d.jumps[c][kk], any = true;
        }
        if (!any) continue;
        for (int a = 0; a < el.n; ++a) {
          const int u = unknown_[nodes_[el.first + a]];
          if (u < 0) continue;
          double v = 0;
          for (int m = 0; m < el.n; ++m) v += sh.K[a * el.n + m] * s[m];
          b[u] -= v;
        }
      }
    }
  }
  std::vector<double> xx(nu * nrhs, 0.0);
  const detail::KeptPreconditionerOptions ko{solve_options_.tolerance, solve_options_.max_iterations, solve_options_.projection_depth};
  spd_->solve(static_cast<int>(nrhs), rhs.data(), xx.data(), ko);
  for (double x : xx)
    if (!std::isfinite(x)) throw NumericalError("flow: non-finite potential");
  std::vector<std::vector<double>> out(nrhs, std::vector<double>(static_cast<std::size_t>(np)));
  for (std::size_t r = 0; r < nrhs; ++r)
    for (int g = 0; g < np; ++g) {
      const int u = unknown_[g];
      out[r][g] = u >= 0 ? xx[r * nu + static_cast<std::size_t>(u)]
                         : (g == pinned_ || data[r].dirichlet.empty() ? 0.0 : data[r].dirichlet[g]);
    }
  return out;
}

}  // namespace segwave::flow
