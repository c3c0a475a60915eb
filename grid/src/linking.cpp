#include "segwave/grid/linking.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "segwave/core/error.hpp"

namespace segwave::grid {

LocalPoint side_local(int segment, int il, int jl, Side side, int k, int depth) {
  switch (side) {
    case Side::East: return {segment, il - 1 - depth, k};
    case Side::West: return {segment, depth, k};
    case Side::North: return {segment, k, jl - 1 - depth};
    case Side::South: return {segment, k, depth};
  }
  return {};
}

SidePosition side_position(int il, int jl, Side side, int i, int j) {
  switch (side) {
    case Side::East: return {j, il - 1 - i};
    case Side::West: return {j, i};
    case Side::North: return {i, jl - 1 - j};
    case Side::South: return {i, j};
  }
  return {};
}

namespace {

// Segment corners and the (side, end) pairs that meet there; end 0 is k = 0, end 1 is k = n-1.
enum Corner { SW = 0, SE = 1, NE = 2, NW = 3 };
struct SideEnd {
  Side side;
  int end;
};
constexpr std::array<std::array<SideEnd, 2>, 4> corner_sides{{
    {{{Side::West, 0}, {Side::South, 0}}},
    {{{Side::South, 1}, {Side::East, 0}}},
    {{{Side::East, 1}, {Side::North, 1}}},
    {{{Side::North, 0}, {Side::West, 1}}},
}};

int corner_of(Side side, int end) {
  for (int c = 0; c < 4; ++c)
    for (const SideEnd& se : corner_sides[c])
      if (se.side == side && se.end == end) return c;
  return -1;
}

const char* corner_name(int c) {
  static const char* names[] = {"south-west", "south-east", "north-east", "north-west"};
  return names[c];
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct ArrayHash {
  std::size_t operator()(const std::array<int, 4>& a) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : a) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

std::vector<int> Linking::side_points(SideRef ref, int depth) const {
  const int s = ref.segment;
  const int n = (ref.side == Side::East || ref.side == Side::West) ? jl_[s] : il_[s];
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const LocalPoint p = side_local(s, il_[s], jl_[s], ref.side, k, depth);
    out[k] = global(s, p.i, p.j);
  }
  return out;
}

std::span<const int> Linking::irregular_neighbours(int g) const {
  return {nb_.data() + nb_offset_[g], static_cast<std::size_t>(nb_offset_[g + 1] - nb_offset_[g])};
}

std::span<const LocalPoint> Linking::copies(int g) const {
  return {copy_.data() + copy_offset_[g], static_cast<std::size_t>(copy_offset_[g + 1] - copy_offset_[g])};
}

Linking Linking::build(const GridSpec& spec) {
  require_valid(spec);
  Linking L;
  const int n_seg = spec.n_segments();
  L.offset_.assign(static_cast<std::size_t>(n_seg) + 1, 0);
  for (int s = 0; s < n_seg; ++s) {
    L.il_.push_back(spec.segments[s].il);
    L.jl_.push_back(spec.segments[s].jl);
    std::array<bool, 4> fixed{};
    for (Side side : all_sides) fixed[side_index(side)] = spec.segments[s].side(side).fixed();
    L.fixed_.push_back(fixed);
    L.offset_[s + 1] = L.offset_[s] + L.il_[s] * L.jl_[s];
  }
  const int n_local = L.offset_[n_seg];
  auto local_id = [&](const LocalPoint& p) { return L.offset_[p.segment] + p.j * L.il_[p.segment] + p.i; };
  auto at_side = [&](int s, Side side, int k, int depth) {
    return side_local(s, L.il_[s], L.jl_[s], side, k, depth);
  };
  std::vector<std::string> problems;

  // 1. Junction cycles: corners whose two sides are both matched, walked across matches.
  std::vector<std::array<std::array<bool, 2>, 4>> skip_end(static_cast<std::size_t>(n_seg));
  for (auto& a : skip_end) a = {{{false, false}, {false, false}, {false, false}, {false, false}}};
  std::vector<std::array<bool, 4>> visited(static_cast<std::size_t>(n_seg), {false, false, false, false});
  std::vector<std::vector<LocalPoint>> polygon_locals;
  for (int s = 0; s < n_seg; ++s) {
    for (int c = 0; c < 4; ++c) {
      const SegmentSpec& seg = spec.segments[s];
      if (visited[s][c] || seg.side(corner_sides[c][0].side).fixed() || seg.side(corner_sides[c][1].side).fixed())
        continue;
      std::vector<std::pair<int, int>> members{{s, c}};
      SideEnd leave = corner_sides[c][0];
      int cur = s;
      bool closed = false;
      while (true) {
        const SideSpec& sd = spec.segments[cur].side(leave.side);
        if (sd.fixed()) break;  // an open chain ending at a boundary: regular
        const int ps = sd.mseg - 1;
        const Side pside = static_cast<Side>(std::abs(sd.msid));
        const int pend = sd.msid < 0 ? 1 - leave.end : leave.end;
        const int pc = corner_of(pside, pend);
        if (ps == s && pc == c) {
          closed = true;
          break;
        }
        if (members.size() > 64) break;
        members.push_back({ps, pc});
        leave = corner_sides[pc][0].side == pside ? corner_sides[pc][1] : corner_sides[pc][0];
        cur = ps;
      }
      for (auto [ms, mc] : members) visited[ms][mc] = true;
      if (!closed) {
        if (members.size() > 64) {
          std::ostringstream m;
          m << "segment " << s + 1 << ", " << corner_name(c) << " corner: the matches around it never close";
          problems.push_back(m.str());
        }
        continue;
      }
      if (members.size() == 4) continue;  // regular junction
      std::vector<LocalPoint> poly;
      for (auto [ms, mc] : members) {
        for (const SideEnd& se : corner_sides[mc]) skip_end[ms][static_cast<int>(se.side) - 1][se.end] = true;
        const int il = L.il_[ms], jl = L.jl_[ms];
        const int ci = (mc == SW || mc == NW) ? 0 : il - 1;
        const int cj = (mc == SW || mc == SE) ? 0 : jl - 1;
        const int di = ci == 0 ? 1 : -1, dj = cj == 0 ? 1 : -1;
        L.ghosts_.push_back({ms, ci, cj});
        poly.push_back({ms, ci + di, cj + dj});
      }
      polygon_locals.push_back(std::move(poly));
    }
  }

  // 2. Overlap identifications of every matched side (applied from both sides: harmless).
  UnionFind uf(n_local);
  for (int s = 0; s < n_seg; ++s) {
    const SegmentSpec& seg = spec.segments[s];
    for (Side side : all_sides) {
      const SideSpec& sd = seg.side(side);
      if (sd.fixed()) continue;
      const int ps = sd.mseg - 1;
      const Side pside = static_cast<Side>(std::abs(sd.msid));
      const int n = seg.n_side_points(side);
      for (int k = 0; k < n; ++k) {
        const int end = k == 0 ? 0 : (k == n - 1 ? 1 : -1);
        if (end >= 0 && skip_end[s][static_cast<int>(side) - 1][end]) continue;
        const int kp = sd.msid < 0 ? n - 1 - k : k;
        uf.unite(local_id(at_side(s, side, k, 0)), local_id(at_side(ps, pside, kp, 1)));
        uf.unite(local_id(at_side(s, side, k, 1)), local_id(at_side(ps, pside, kp, 0)));
      }
    }
  }

  // 3. Global numbering in order of first appearance; ghosts get none.
  std::vector<char> is_ghost(static_cast<std::size_t>(n_local), 0);
  for (const LocalPoint& g : L.ghosts_) is_ghost[local_id(g)] = 1;
  std::vector<int> root_to_global(static_cast<std::size_t>(n_local), -1);
  L.local_to_global_.assign(static_cast<std::size_t>(n_local), -1);
  int n_global = 0;
  for (int id = 0; id < n_local; ++id) {
    if (is_ghost[id]) continue;
    const int r = uf.find(id);
    if (is_ghost[r]) {
      problems.push_back("internal: a ghost corner point was identified through matches");
      continue;
    }
    if (root_to_global[r] < 0) root_to_global[r] = n_global++;
    L.local_to_global_[id] = root_to_global[r];
  }
  L.kind_.assign(static_cast<std::size_t>(n_global), PointKind::Interior);

  // Copies of each global point.
  L.copy_offset_.assign(static_cast<std::size_t>(n_global) + 1, 0);
  for (int id = 0; id < n_local; ++id)
    if (L.local_to_global_[id] >= 0) ++L.copy_offset_[L.local_to_global_[id] + 1];
  std::partial_sum(L.copy_offset_.begin(), L.copy_offset_.end(), L.copy_offset_.begin());
  L.copy_.resize(static_cast<std::size_t>(L.copy_offset_[n_global]));
  {
    std::vector<int> fill(L.copy_offset_.begin(), L.copy_offset_.end() - 1);
    for (int s = 0; s < n_seg; ++s)
      for (int j = 0; j < L.jl_[s]; ++j)
        for (int i = 0; i < L.il_[s]; ++i) {
          const int g = L.global(s, i, j);
          if (g >= 0) L.copy_[fill[g]++] = {s, i, j};
        }
  }

  // 4. Cells; a cell whose corners coincide means the matches collapse the segment.
  std::unordered_map<std::array<int, 4>, int, ArrayHash> seen;
  for (int s = 0; s < n_seg; ++s)
    for (int j = 0; j + 1 < L.jl_[s]; ++j)
      for (int i = 0; i + 1 < L.il_[s]; ++i) {
        const std::array<int, 4> c{L.global(s, i, j), L.global(s, i + 1, j), L.global(s, i + 1, j + 1),
                                   L.global(s, i, j + 1)};
        if (std::find(c.begin(), c.end(), -1) != c.end()) continue;
        std::array<int, 4> key = c;
        std::sort(key.begin(), key.end());
        if (std::adjacent_find(key.begin(), key.end()) != key.end()) {
          std::ostringstream m;
          m << "segment " << s + 1 << ": the cell at (i, j) = (" << i + 1 << ", " << j + 1
            << ") collapses: two of its corners are the same point through the matches (segment too small for its "
               "matches, or an inconsistent match)";
          problems.push_back(m.str());
          continue;
        }
        if (seen.emplace(key, static_cast<int>(L.cells_.size())).second) L.cells_.push_back({c, {s, i, j}});
      }

  // 5. Fixed points and agreement of fixed data that meet at one point.
  double scale = 0.0;
  for (const SegmentSpec& seg : spec.segments)
    for (const SideSpec& sd : seg.sides)
      for (const Point& p : sd.points) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  const double tol = 1e-9 * std::max(scale, 1.0);
  L.fixed_source_.assign(static_cast<std::size_t>(n_global), SidePoint{{-1, Side::East}, -1});
  for (int s = 0; s < n_seg; ++s) {
    const SegmentSpec& seg = spec.segments[s];
    for (Side side : all_sides) {
      const SideSpec& sd = seg.side(side);
      if (!sd.fixed()) continue;
      for (int k = 0; k < seg.n_side_points(side); ++k) {
        const LocalPoint p = at_side(s, side, k, 0);
        const int g = L.global(s, p.i, p.j);
        if (g < 0) continue;
        SidePoint& src = L.fixed_source_[g];
        if (src.side.segment < 0) {
          src = {{s, side}, k};
          L.kind_[g] = PointKind::Fixed;
          continue;
        }
        const Point a = spec.segments[src.side.segment].side(src.side.side).points[src.k];
        const Point b = sd.points[k];
        if (std::hypot(a.x - b.x, a.y - b.y) > tol) {
          std::ostringstream m;
          m.precision(10);
          m << side_label(SideRef{s, side}) << ", point " << k + 1 << " (" << b.x << ", " << b.y << ") and "
            << side_label(src.side) << ", point " << src.k + 1 << " (" << a.x << ", " << a.y
            << ") are the same grid point but their fixed data differ";
          problems.push_back(m.str());
        }
      }
    }
  }
  if (!problems.empty()) throw InputError(spec.source, std::move(problems));

  // 6. Hosts and stencils of free points; irregular points and their neighbours.
  L.host_.assign(static_cast<std::size_t>(n_global), {-1, -1, -1});
  L.stencil_.assign(static_cast<std::size_t>(n_global), {});
  L.unknown_.assign(static_cast<std::size_t>(n_global), -1);
  L.nb_offset_.assign(static_cast<std::size_t>(n_global) + 1, 0);
  for (int g = 0; g < n_global; ++g) {
    std::vector<int> nb;
    if (L.kind_[g] != PointKind::Fixed) {
      L.unknown_[g] = L.n_free_++;
      bool hosted = false;
      for (const LocalPoint& p : L.copies(g)) {
        if (p.i < 1 || p.j < 1 || p.i > L.il_[p.segment] - 2 || p.j > L.jl_[p.segment] - 2) continue;
        std::array<int, 9> st{};
        bool ok = true;
        for (int dj = -1; dj <= 1 && ok; ++dj)
          for (int di = -1; di <= 1; ++di) {
            st[stencil_slot(di, dj)] = L.global(p.segment, p.i + di, p.j + dj);
            if (st[stencil_slot(di, dj)] < 0) ok = false;
          }
        if (!ok) continue;
        L.host_[g] = p;
        L.stencil_[g] = st;
        hosted = true;
        break;
      }
      if (!hosted) {
        L.kind_[g] = PointKind::Irregular;
        for (const LocalPoint& p : L.copies(g)) {
          const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
          for (int e = 0; e < 4; ++e) {
            const int i = p.i + di[e], j = p.j + dj[e];
            if (i < 0 || j < 0 || i >= L.il_[p.segment] || j >= L.jl_[p.segment]) continue;
            const int q = L.global(p.segment, i, j);
            if (q >= 0 && q != g && std::find(nb.begin(), nb.end(), q) == nb.end()) nb.push_back(q);
          }
        }
        if (nb.size() < 2) {
          const LocalPoint p = L.copies(g).front();
          std::ostringstream m;
          m << "segment " << p.segment + 1 << ", point (i, j) = (" << p.i + 1 << ", " << p.j + 1
            << ") is free but interior to no segment and has " << nb.size() << " neighbours";
          problems.push_back(m.str());
        }
      }
    }
    L.nb_offset_[g + 1] = L.nb_offset_[g] + static_cast<int>(nb.size());
    L.nb_.insert(L.nb_.end(), nb.begin(), nb.end());
  }
  for (const auto& poly : polygon_locals) {
    std::vector<int> g;
    for (const LocalPoint& p : poly) g.push_back(L.global(p.segment, p.i, p.j));
    L.polygons_.push_back(std::move(g));
  }
  if (!problems.empty()) throw InputError(spec.source, std::move(problems));
  return L;
}

}  // namespace segwave::grid
