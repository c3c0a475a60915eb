#include "segwave/grid/amg.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

constexpr signed char kUndecided = 0, kCoarse = 1, kFine = 2;

// Transpose t of an a.n x n_cols matrix a (rows visited in order: t's columns sorted).
void transpose(const SparseMatrix& a, int n_cols, SparseMatrix& t, std::vector<int>& next) {
  t.n = n_cols;
  t.row_ptr.assign(static_cast<std::size_t>(n_cols) + 1, 0);
  for (int c : a.col) ++t.row_ptr[c + 1];
  for (int c = 0; c < n_cols; ++c) t.row_ptr[c + 1] += t.row_ptr[c];
  t.col.resize(a.col.size());
  t.value.resize(a.col.size());
  next.assign(t.row_ptr.begin(), t.row_ptr.end() - 1);
  for (int i = 0; i < a.n; ++i)
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const int p = next[a.col[k]]++;
      t.col[p] = i;
      t.value[p] = a.value[k];
    }
}

// Pattern of C = A B (A: a.n x m, B: m x q); the columns of a row in order of appearance.
// `marker` is workspace.
void product_pattern(const SparseMatrix& a, const SparseMatrix& b, int q, SparseMatrix& c, std::vector<int>& marker) {
  c.n = a.n;
  c.row_ptr.assign(static_cast<std::size_t>(a.n) + 1, 0);
  c.col.clear();
  marker.assign(static_cast<std::size_t>(q), -1);
  for (int i = 0; i < a.n; ++i) {
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const int m = a.col[k];
      for (int l = b.row_ptr[m]; l < b.row_ptr[m + 1]; ++l) {
        const int j = b.col[l];
        if (marker[j] != i) {
          marker[j] = i;
          c.col.push_back(j);
        }
      }
    }
    c.row_ptr[i + 1] = static_cast<int>(c.col.size());
  }
  c.value.resize(c.col.size());
}

// Values of C = A B on the pattern of product_pattern(a, b); `slot` is workspace of
// size q (the columns of B), -1 on entry and exit.
void product_values(const SparseMatrix& a, const SparseMatrix& b, SparseMatrix& c, std::vector<int>& slot) {
  for (int i = 0; i < a.n; ++i) {
    const int begin = c.row_ptr[i], end = c.row_ptr[i + 1];
    for (int p = begin; p < end; ++p) {
      slot[c.col[p]] = p;
      c.value[p] = 0.0;
    }
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const int m = a.col[k];
      const double v = a.value[k];
      for (int l = b.row_ptr[m]; l < b.row_ptr[m + 1]; ++l) c.value[slot[b.col[l]]] += v * b.value[l];
    }
    for (int p = begin; p < end; ++p) slot[c.col[p]] = -1;
  }
}

void inverse_diagonal(const SparseMatrix& a, std::vector<double>& d) {
  d.assign(static_cast<std::size_t>(a.n), 0.0);
  for (int i = 0; i < a.n; ++i) {
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k)
      if (a.col[k] == i) d[i] = a.value[k];
    if (!(d[i] > 0))
      throw NumericalError("algebraic multigrid: row " + std::to_string(i) + " of a level with " +
                           std::to_string(a.n) + " unknowns has no positive diagonal entry");
    d[i] = 1.0 / d[i];
  }
}

// Strong connections of each row (j with -a_ij >= theta max_k -a_ik, j != i).
void strength(const SparseMatrix& a, double theta, std::vector<int>& ptr, std::vector<int>& col) {
  ptr.assign(static_cast<std::size_t>(a.n) + 1, 0);
  col.clear();
  for (int i = 0; i < a.n; ++i) {
    double m = 0.0;
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k)
      if (a.col[k] != i) m = std::max(m, -a.value[k]);
    if (m > 0)
      for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k)
        if (a.col[k] != i && -a.value[k] >= theta * m) col.push_back(a.col[k]);
    ptr[i + 1] = static_cast<int>(col.size());
  }
}

// Points kept in buckets by their measure (doubly linked lists), for the Ruge-Stueben
// first pass: take a point of the largest measure, change measures by one.
class MeasureBuckets {
 public:
  void reset(int n, int max_measure) {
    head_.assign(static_cast<std::size_t>(max_measure) + 1, -1);
    next_.assign(static_cast<std::size_t>(n), -1);
    prev_.assign(static_cast<std::size_t>(n), -1);
    bucket_.assign(static_cast<std::size_t>(n), -1);
    top_ = -1;
  }
  void insert(int i, int m) {
    if (m >= static_cast<int>(head_.size())) head_.resize(static_cast<std::size_t>(m) + 1, -1);
    bucket_[i] = m;
    prev_[i] = -1;
    next_[i] = head_[m];
    if (head_[m] >= 0) prev_[head_[m]] = i;
    head_[m] = i;
    top_ = std::max(top_, m);
  }
  void remove(int i) {
    const int m = bucket_[i];
    if (m < 0) return;
    if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
    else head_[m] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
    bucket_[i] = -1;
  }
  void move(int i, int m) {
    remove(i);
    insert(i, m);
  }
  /// A point of the largest measure, -1 when empty.
  int top() {
    while (top_ >= 0 && head_[top_] < 0) --top_;
    return top_ >= 0 ? head_[top_] : -1;
  }

 private:
  std::vector<int> head_, next_, prev_, bucket_;
  int top_ = -1;
};

}  // namespace

// Setup temporaries, kept so that a renewed hierarchy reuses their memory.
struct AmgHierarchy::Workspace {
  std::vector<int> s_ptr, s_col, t_ptr, t_col, lambda, mark, next, coarse, c_slot, strong_mark, ci;
  std::vector<signed char> state;
  std::vector<double> w;
  MeasureBuckets buckets;
};

AmgHierarchy::AmgHierarchy() = default;
AmgHierarchy::~AmgHierarchy() = default;
AmgHierarchy::AmgHierarchy(AmgHierarchy&&) noexcept = default;
AmgHierarchy& AmgHierarchy::operator=(AmgHierarchy&&) noexcept = default;

namespace {

// Ruge-Stueben C/F splitting of the points of the strength graph in ws (both passes).
void split(int n, AmgHierarchy::Workspace& ws) {
  const std::vector<int>& s_ptr = ws.s_ptr;
  const std::vector<int>& s_col = ws.s_col;
  // Transpose of S: the points each point strongly influences.
  std::vector<int>& t_ptr = ws.t_ptr;
  std::vector<int>& t_col = ws.t_col;
  t_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  t_col.resize(s_col.size());
  for (int j : s_col) ++t_ptr[j + 1];
  for (int i = 0; i < n; ++i) t_ptr[i + 1] += t_ptr[i];
  ws.next.assign(t_ptr.begin(), t_ptr.end() - 1);
  for (int i = 0; i < n; ++i)
    for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k) t_col[ws.next[s_col[k]]++] = i;
  std::vector<signed char>& state = ws.state;
  std::vector<int>& lambda = ws.lambda;
  state.assign(static_cast<std::size_t>(n), kUndecided);
  lambda.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) lambda[i] = t_ptr[i + 1] - t_ptr[i];
  for (int i = 0; i < n; ++i)
    if (lambda[i] == 0) state[i] = kFine;  // influences nobody: no use as a C point
  for (int i = 0; i < n; ++i)
    if (state[i] == kFine)
      for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k) ++lambda[s_col[k]];
  int max_lambda = 0;
  for (int i = 0; i < n; ++i) max_lambda = std::max(max_lambda, lambda[i]);
  MeasureBuckets& buckets = ws.buckets;
  buckets.reset(n, 2 * max_lambda + 2);
  for (int i = n - 1; i >= 0; --i)
    if (state[i] == kUndecided) buckets.insert(i, lambda[i]);
  for (int i = buckets.top(); i >= 0; i = buckets.top()) {
    buckets.remove(i);
    if (lambda[i] == 0) {
      state[i] = kFine;
      continue;
    }
    state[i] = kCoarse;
    for (int k = t_ptr[i]; k < t_ptr[i + 1]; ++k) {
      const int j = t_col[k];
      if (state[j] != kUndecided) continue;
      state[j] = kFine;
      buckets.remove(j);
      for (int m = s_ptr[j]; m < s_ptr[j + 1]; ++m) {
        const int q = s_col[m];
        if (state[q] == kUndecided) buckets.move(q, ++lambda[q]);
      }
    }
    for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k) {
      const int j = s_col[k];
      if (state[j] == kUndecided && lambda[j] > 0) buckets.move(j, --lambda[j]);
    }
  }
  // Second pass: every strong F neighbour j of an F point i depends strongly on a C point
  // of i (else j becomes C), so that the interpolation can distribute a_ij.
  std::vector<int>& mark = ws.mark;
  mark.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (state[i] != kFine) continue;
    for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k)
      if (state[s_col[k]] == kCoarse) mark[s_col[k]] = i;
    for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k) {
      const int j = s_col[k];
      if (state[j] != kFine) continue;
      bool shared = false;
      for (int m = s_ptr[j]; m < s_ptr[j + 1] && !shared; ++m) shared = mark[s_col[m]] == i;
      if (!shared) {
        state[j] = kCoarse;
        mark[j] = i;
      }
    }
  }
}

// Direct interpolation p (a.n x nc, returned nc) with strong F neighbours distributed
// over the common C points, weak and positive couplings lumped into the diagonal.
int interpolation(const SparseMatrix& a, AmgHierarchy::Workspace& ws, double truncation, SparseMatrix& p) {
  const int n = a.n;
  const std::vector<int>& s_ptr = ws.s_ptr;
  const std::vector<int>& s_col = ws.s_col;
  const std::vector<signed char>& state = ws.state;
  std::vector<int>& coarse = ws.coarse;
  coarse.assign(static_cast<std::size_t>(n), -1);
  int nc = 0;
  for (int i = 0; i < n; ++i)
    if (state[i] == kCoarse) coarse[i] = nc++;
  p.n = n;
  p.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  p.col.clear();
  p.value.clear();
  std::vector<int>& strong_mark = ws.strong_mark;
  std::vector<int>& c_slot = ws.c_slot;
  std::vector<int>& ci = ws.ci;
  std::vector<double>& w = ws.w;
  strong_mark.assign(static_cast<std::size_t>(n), -1);
  c_slot.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (state[i] == kCoarse) {
      p.col.push_back(coarse[i]);
      p.value.push_back(1.0);
      p.row_ptr[i + 1] = static_cast<int>(p.col.size());
      continue;
    }
    ci.clear();
    w.clear();
    for (int k = s_ptr[i]; k < s_ptr[i + 1]; ++k) {
      const int j = s_col[k];
      strong_mark[j] = i;
      if (state[j] == kCoarse) {
        c_slot[j] = static_cast<int>(ci.size());
        ci.push_back(j);
        w.push_back(0.0);
      }
    }
    double diag = 0.0;
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const int j = a.col[k];
      const double aij = a.value[k];
      if (j == i) {
        diag += aij;
      } else if (strong_mark[j] != i) {
        diag += aij;  // weak or positive: lumped
      } else if (state[j] == kCoarse) {
        w[c_slot[j]] += aij;
      } else {  // strong F neighbour: over the C points of i it couples to
        double denom = 0.0;
        for (int m = a.row_ptr[j]; m < a.row_ptr[j + 1]; ++m) {
          const int q = a.col[m];
          if (q != j && strong_mark[q] == i && state[q] == kCoarse && a.value[m] < 0) denom += a.value[m];
        }
        if (denom < 0) {
          const double f = aij / denom;
          for (int m = a.row_ptr[j]; m < a.row_ptr[j + 1]; ++m) {
            const int q = a.col[m];
            if (q != j && strong_mark[q] == i && state[q] == kCoarse && a.value[m] < 0) w[c_slot[q]] += f * a.value[m];
          }
        } else {
          diag += aij;
        }
      }
    }
    if (!ci.empty() && std::abs(diag) > 0) {
      double wmax = 0.0, sum = 0.0;
      for (double& v : w) {
        v = -v / diag;
        wmax = std::max(wmax, std::abs(v));
        sum += v;
      }
      double kept = 0.0;
      for (double v : w)
        if (std::abs(v) >= truncation * wmax) kept += v;
      const double scale = kept != 0.0 ? sum / kept : 1.0;  // truncated rows keep their sum
      for (std::size_t m = 0; m < ci.size(); ++m)
        if (std::abs(w[m]) >= truncation * wmax) {
          p.col.push_back(coarse[ci[m]]);
          p.value.push_back(w[m] * scale);
        }
    }
    p.row_ptr[i + 1] = static_cast<int>(p.col.size());
  }
  return nc;
}

// Right-hand sides interleaved: value q of point i at [i * K + q].
template <int K>
void gauss_seidel(const SparseMatrix& a, const std::vector<double>& inv_diag, const double* b, double* x,
                  bool forward) {
  const int n = a.n;
  const int* ptr = a.row_ptr.data();
  const int* col = a.col.data();
  const double* val = a.value.data();
  auto relax = [&](int i) {
    double r[K];
    for (int q = 0; q < K; ++q) r[q] = b[i * K + q];
    for (int k = ptr[i]; k < ptr[i + 1]; ++k) {
      const double v = val[k];
      const double* xc = x + col[k] * K;
      for (int q = 0; q < K; ++q) r[q] -= v * xc[q];
    }
    for (int q = 0; q < K; ++q) x[i * K + q] += r[q] * inv_diag[i];
  };
  if (forward)
    for (int i = 0; i < n; ++i) relax(i);
  else
    for (int i = n - 1; i >= 0; --i) relax(i);
}

// y = b - A x, or with b null y = A x (K interleaved columns).
template <int K>
void residual(const SparseMatrix& a, const double* b, const double* x, double* y) {
  for (int i = 0; i < a.n; ++i) {
    double s[K];
    for (int q = 0; q < K; ++q) s[q] = b ? b[i * K + q] : 0.0;
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) {
      const double v = a.value[k];
      const double* xc = x + a.col[k] * K;
      for (int q = 0; q < K; ++q) s[q] -= v * xc[q];
    }
    for (int q = 0; q < K; ++q) y[i * K + q] = b ? s[q] : -s[q];
  }
}

}  // namespace

void SparseMatrix::multiply(const double* x, double* y) const {
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = row_ptr[i]; k < row_ptr[i + 1]; ++k) s += value[k] * x[col[k]];
    y[i] = s;
  }
}

void AmgHierarchy::setup(const SparseMatrix& a, const AmgOptions& options) {
  SEGWAVE_REQUIRE(a.n >= 1 && static_cast<int>(a.row_ptr.size()) == a.n + 1 && a.col.size() == a.value.size(),
                  "algebraic multigrid: malformed matrix (" << a.n << " rows)");
  if (!ws_) ws_ = std::make_unique<Workspace>();
  Workspace& ws = *ws_;
  // Level objects (and their memory) of an earlier hierarchy are reused.
  std::size_t used = 1;
  if (levels_.empty()) levels_.emplace_back();
  levels_[0].a = a;
  inverse_diagonal(levels_[0].a, levels_[0].inv_diag);
  while (static_cast<int>(used) < options.max_levels && levels_[used - 1].a.n > options.coarsest) {
    Level& fine = levels_[used - 1];
    strength(fine.a, options.strength, ws.s_ptr, ws.s_col);
    split(fine.a.n, ws);
    const int nc = interpolation(fine.a, ws, options.truncation, fine.p);
    if (nc == 0 || nc >= fine.a.n) break;  // no coarsening possible
    transpose(fine.p, nc, fine.r, ws.next);
    fine.res.resize(2 * static_cast<std::size_t>(fine.a.n));
    product_pattern(fine.a, fine.p, nc, fine.ap, ws.mark);
    if (levels_.size() <= used) levels_.emplace_back();
    Level& coarse = levels_[used];  // (fine may have moved)
    Level& f = levels_[used - 1];
    product_pattern(f.r, f.ap, nc, coarse.a, ws.mark);
    coarse.x.resize(2 * static_cast<std::size_t>(nc));
    coarse.b.resize(2 * static_cast<std::size_t>(nc));
    ++used;
    galerkin(static_cast<int>(used) - 2);
  }
  levels_.resize(used);
  levels_.back().p = {};
  levels_.back().r = {};
  levels_.back().ap = {};
  levels_.back().res.resize(2 * static_cast<std::size_t>(levels_.back().a.n));
  factor_coarsest();
}

void AmgHierarchy::galerkin(int level) {
  Level& fine = levels_[level];
  Level& coarse = levels_[level + 1];
  slot_.assign(static_cast<std::size_t>(coarse.a.n), -1);
  product_values(fine.a, fine.p, fine.ap, slot_);
  product_values(fine.r, fine.ap, coarse.a, slot_);
  inverse_diagonal(coarse.a, coarse.inv_diag);
}

void AmgHierarchy::update_values(const std::vector<double>& values) {
  SEGWAVE_REQUIRE(!levels_.empty() && values.size() == levels_[0].a.value.size(),
                  "algebraic multigrid: " << values.size() << " values for a pattern of "
                                          << (levels_.empty() ? 0 : levels_[0].a.value.size()));
  levels_[0].a.value = values;
  inverse_diagonal(levels_[0].a, levels_[0].inv_diag);
  for (int l = 0; l + 1 < n_levels(); ++l) galerkin(l);
  factor_coarsest();
}

void AmgHierarchy::factor_coarsest() {
  const SparseMatrix& c = levels_.back().a;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(c.n, c.n);
  for (int i = 0; i < c.n; ++i)
    for (int k = c.row_ptr[i]; k < c.row_ptr[i + 1]; ++k) dense(i, c.col[k]) = c.value[k];
  coarsest_.compute(dense);
  const double pivot = coarsest_.matrixLU().diagonal().cwiseAbs().minCoeff();
  if (!(pivot > 1e-300 * std::max(1.0, dense.cwiseAbs().maxCoeff())))
    throw NumericalError("algebraic multigrid: the coarsest system (" + std::to_string(c.n) +
                         " unknowns) is singular");
  dense_rhs_.assign(static_cast<std::size_t>(c.n), 0.0);
}

double AmgHierarchy::operator_complexity() const {
  double s = 0.0;
  for (const Level& l : levels_) s += static_cast<double>(l.a.n_nonzeros());
  return levels_.empty() ? 0.0 : s / static_cast<double>(levels_[0].a.n_nonzeros());
}

template <int K>
void AmgHierarchy::cycle(int level, const double* b, double* x) {
  Level& L = levels_[level];
  const int n = L.a.n;
  if (level + 1 == n_levels()) {
    for (int q = 0; q < K; ++q) {
      for (int i = 0; i < n; ++i) dense_rhs_[i] = b[i * K + q];
      const Eigen::VectorXd sol = coarsest_.solve(Eigen::Map<const Eigen::VectorXd>(dense_rhs_.data(), n));
      for (int i = 0; i < n; ++i) x[i * K + q] = sol[i];
    }
    return;
  }
  gauss_seidel<K>(L.a, L.inv_diag, b, x, true);
  residual<K>(L.a, b, x, L.res.data());
  Level& C = levels_[level + 1];
  residual<K>(L.r, nullptr, L.res.data(), C.b.data());  // C.b = R res
  std::fill(C.x.begin(), C.x.begin() + static_cast<std::ptrdiff_t>(C.a.n) * K, 0.0);
  cycle<K>(level + 1, C.b.data(), C.x.data());
  for (int i = 0; i < n; ++i)
    for (int k = L.p.row_ptr[i]; k < L.p.row_ptr[i + 1]; ++k) {
      const double v = L.p.value[k];
      const double* xc = C.x.data() + L.p.col[k] * K;
      for (int q = 0; q < K; ++q) x[i * K + q] += v * xc[q];
    }
  gauss_seidel<K>(L.a, L.inv_diag, b, x, false);
}

void AmgHierarchy::vcycle(const double* b, double* x) {
  SEGWAVE_ASSERT(!levels_.empty());
  cycle<1>(0, b, x);
}

void AmgHierarchy::vcycle(const double* b0, const double* b1, double* x0, double* x1) {
  SEGWAVE_ASSERT(!levels_.empty());
  const int n = levels_[0].a.n;
  pair_b_.resize(2 * static_cast<std::size_t>(n));
  pair_x_.resize(pair_b_.size());
  for (int i = 0; i < n; ++i) {
    pair_b_[2 * i] = b0[i], pair_b_[2 * i + 1] = b1[i];
    pair_x_[2 * i] = x0[i], pair_x_[2 * i + 1] = x1[i];
  }
  cycle<2>(0, pair_b_.data(), pair_x_.data());
  for (int i = 0; i < n; ++i) x0[i] = pair_x_[2 * i], x1[i] = pair_x_[2 * i + 1];
}

}  // namespace segwave::grid
