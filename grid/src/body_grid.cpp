// The grid of a body under a free surface (14 segments), built from parameters.
#include "segwave/grid/body_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/distribution.hpp"
#include "segwave/grid/layers.hpp"

namespace segwave::grid {
namespace {

// Segment indices (0-based) of the layout.
constexpr int kFront = 0, kUpper = 1, kRearAbove = 2, kRearBelow = 3, kLower = 4;
constexpr int kLowerLeft = 5, kBottom = 6, kLowerRight = 7, kRightBelow = 8, kRightAbove = 9, kUpperRight = 10,
              kTop = 11, kUpperLeft = 12, kLeft = 13;
constexpr int kSegments = 14, kRing = 5;

// Design constants of the layout.
constexpr double kMiddleHalfWidth = 0.25;             // chord fraction: the surfaces' middles at most 0.25 .. 0.75
constexpr double kMiddleSpacing = 3.0;                // the middles. body spacing: at most 3 times the mean
constexpr double kLayerGrowth = 1.35;                 // layer height ratio at level 0
constexpr int kBufferRows = 4;                        // free ring rows above the layers at level 0
constexpr double kFrontLowerShare = 0.4;              // of the lower leading-edge zone in the ring's front
constexpr double kRearLowerShare = 0.15;              // of the lower trailing-edge zone below the cut
constexpr double kNormalSmoothing = 1.0;              // half-width of the normals' smoothing per unit height
constexpr int kNormalSamples = 8192;                  // polyline of the section for the marching directions
constexpr int kMaxIterations = 1000;                  // elliptic iterations per level at most
constexpr std::size_t kStallWindow = 100;             // a tenfold contraction over this many iterations, or a stall

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

// Intervals of a geometric progression from spacing a to spacing b over a length A (real).
double growth_count(double A, double a, double b) {
  if (b <= a * (1.0 + 1e-9)) return A / a;
  if (A <= b) return 1.0;
  const double r = (A - a) / (A - b);
  return 1.0 + std::log(b / a) / std::log(r);
}

// A piece of a boundary distribution: n intervals (level 0) from v0 to v1, end spacings (in the
// zone's unit of length, > 0) or uniform.
struct Piece {
  double v0 = 0, v1 = 1;
  int n = 1;
  double first = 0, last = 0;
  bool uniform = true;
};

// The piece's points at a level: the level-0 stretching sampled 2^level times finer.
std::vector<double> sample(const Piece& z, int level) {
  const double A = z.v1 - z.v0;
  std::vector<double> t;
  if (z.uniform || z.n < 3) {
    t = even_distribution(z.n * (1 << level) + 1);
  } else {
    // Vinokur's two-sided stretching needs first + last < 1; keep a margin, as fractions.
    double f = std::abs(z.first / A), l = std::abs(z.last / A);
    const double sum = f + l;
    if (sum > 0.9) f *= 0.9 / sum, l *= 0.9 / sum;
    t = vinokur_two_sided_refined(z.n + 1, f, l, level);
  }
  for (double& v : t) v = z.v0 + A * v;
  return t;
}

// Concatenates zones (each starts where the previous ends): the shared points once.
std::vector<double> concatenate(const std::vector<Piece>& zones, int level) {
  std::vector<double> out;
  for (const Piece& z : zones) {
    const auto t = sample(z, level);
    out.insert(out.end(), out.empty() ? t.begin() : t.begin() + 1, t.end());
  }
  return out;
}

SideSpec fixed_side(std::vector<Point> points, int kseg = 0, int ksid = 0) {
  SideSpec s;
  s.ntyp = 1;
  s.kseg = kseg;
  s.ksid = ksid;
  s.points = std::move(points);
  return s;
}

SideSpec matched_side(int mseg, int msid, int kseg = 0, int ksid = 0) {
  SideSpec s;
  s.mseg = mseg;
  s.msid = msid;
  s.kseg = kseg;
  s.ksid = ksid;
  return s;
}

std::vector<Point> column(double x, const std::vector<double>& ys, std::size_t from, std::size_t count) {
  std::vector<Point> p;
  for (std::size_t k = 0; k < count; ++k) p.push_back({x, ys[from + k]});
  return p;
}

std::vector<Point> row(double y, const std::vector<double>& xs, std::size_t from, std::size_t count) {
  std::vector<Point> p;
  for (std::size_t k = 0; k < count; ++k) p.push_back({xs[from + k], y});
  return p;
}

// The counts and distributions of level 0, and the geometry they were derived from.
struct Design {
  // body zones, clockwise from the trailing edge: lower TE, lower middle, lower LE, upper LE,
  // upper middle, upper TE (arc lengths)
  std::array<Piece, 6> body;
  int front_lower = 2, rear_lower = 2;  // lower-surface intervals of the front and rear-below segments
  std::array<int, kRing> ring{};        // body intervals per ring segment
  double end_spacing = 0;
  int layers = 3;
  double layer_ratio = 1.0, thickness = 0, first_layer = 0;
  int surface = 0, left = 0, right = 0;  // surface intervals: all, upper-left block, upper-right block
  int top_rows = 0, bottom_rows = 0;     // intervals: top blocks (Q - 1), bottom blocks below the band (P - 2)
  std::array<Piece, 3> inflow, outflow;  // bottom rows, the band, top rows
};

}  // namespace

std::string body_grid_segment_role(int segment) {
  static const char* names[kSegments] = {"ring front",        "ring upper",        "ring rear above the cut",
                                         "ring rear below the cut", "ring lower", "lower-left block",
                                         "bottom block",      "lower-right block", "right block below the cut",
                                         "right block above the cut", "upper-right block", "top block",
                                         "upper-left block",  "left block"};
  return segment >= 0 && segment < kSegments ? names[segment] : "segment " + std::to_string(segment + 1);
}

std::string body_grid_deck(const BodyGrid& grid) { return format_deck(grid.grid.spec); }

BodyGrid build_body_grid(const BodyGridParameters& prm) {
  const std::string source = "body grid";
  std::vector<std::string> problems;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) problems.push_back(what);
  };
  need(prm.chord > 0 && std::isfinite(prm.chord), "chord = " + fmt(prm.chord) + " (need > 0)");
  need(prm.depth > 0 && std::isfinite(prm.depth), "depth = " + fmt(prm.depth) + " (need > 0: below the surface)");
  need(prm.upstream > 0, "upstream = " + fmt(prm.upstream) + " (need > 0)");
  need(prm.downstream > 0, "downstream = " + fmt(prm.downstream) + " (need > 0)");
  need(prm.bottom > prm.depth, "bottom = " + fmt(prm.bottom) + " is not below the body's depth " + fmt(prm.depth));
  need(prm.surface_spacing > 0, "surface_spacing = " + fmt(prm.surface_spacing) + " (need > 0)");
  need(prm.body_points >= 24, "body_points = " + std::to_string(prm.body_points) + " (need >= 24)");
  need(prm.level >= 0 && prm.level <= 6, "level = " + std::to_string(prm.level) + " (need 0..6)");
  need(prm.layer_thickness >= 0, "layer_thickness = " + fmt(prm.layer_thickness) + " (need >= 0; 0: automatic)");
  if (!problems.empty()) throw InputError(source, std::move(problems));

  const PlacedSection sec(prm.section, prm.chord, prm.incidence_deg, {0.0, -prm.depth});
  const double L = sec.length(), c = prm.chord;
  double y_top = -1e300, y_low = 1e300, x_min = 1e300, x_max = -1e300;
  for (int k = 0; k < 2048; ++k) {
    const Point p = sec.at(L * k / 2048);
    y_top = std::max(y_top, p.y), y_low = std::min(y_low, p.y);
    x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
  }
  const double x0 = -prm.upstream, x1 = prm.downstream, y0 = -prm.bottom;
  const double gap_top = -y_top, gap_bottom = y_low - y0;
  need(gap_top > 0, sec.label() + " reaches y = " + fmt(y_top) + ", above the still surface (depth " + fmt(prm.depth) +
                        " for chord " + fmt(c) + " at " + fmt(prm.incidence_deg) + " deg)");
  need(x_min > x0 && x_max < x1, sec.label() + " spans x = " + fmt(x_min) + " .. " + fmt(x_max) +
                                     ", not inside the domain " + fmt(x0) + " .. " + fmt(x1));
  if (!problems.empty()) throw InputError(source, std::move(problems));

  Design d;
  d.surface = std::max(8, static_cast<int>(std::lround((x1 - x0) / prm.surface_spacing)));
  const double dx = (x1 - x0) / d.surface;
  // The layers are a fifth of the chord, and at least 1.5 surface spacings thick so that a
  // small body's ring reaches the size of the cells around it.
  const double T = prm.layer_thickness > 0 ? prm.layer_thickness
                                           : std::min({std::max(0.2 * c, 1.5 * dx), 0.25 * gap_top, 0.25 * gap_bottom});
  d.thickness = T;
  const double top_height = gap_top - T, bottom_height = gap_bottom - T;
  need(T < 0.5 * gap_top && T < 0.5 * gap_bottom,
       "layer_thickness = " + fmt(T) + " leaves less than half the gap to the surface (" + fmt(gap_top) +
           ") or to the bottom (" + fmt(gap_bottom) + ")");
  need(top_height > dx, "the body's top is " + fmt(gap_top) + " below the surface: with near-body layers of " + fmt(T) +
                           " the top block would be " + fmt(top_height) + " high, less than the surface spacing " +
                           fmt(dx) + ": deepen the body or refine surface_spacing");
  need(bottom_height > dx, "the body's lowest point is " + fmt(gap_bottom) + " above the bottom: with layers of " +
                               fmt(T) + " less than one surface spacing (" + fmt(dx) + ") is left");

  // ---- body zones (level 0)
  // The ring's upper segment sends its grid lines up the top block to the surface, so its
  // intervals are the surface stations above it.
  const double s_le = sec.leading_edge();
  const bool circle = prm.section.kind == SectionShape::Kind::Circle;
  const double mean_spacing = L / prm.body_points;
  int n_mid = 0;          // intervals of the ring's upper segment
  double x_centre = 0;    // of the top block
  double s_u = 0, e = 0;  // body spacing in the upper segment; the smallest body spacing
  double half = kMiddleHalfWidth;
  double s_uf = 0, s_ut = 0, s_lf = 0, s_lt = 0;
  // The circle's width at the layers' top (radius a + T) of an arc of n uniform intervals.
  const double radius = 0.5 * c, layer_radius = radius + T;
  auto arc_width = [&](int n) {
    return 2.0 * layer_radius * std::sin(std::min(0.5 * n * mean_spacing / radius, 0.5 * std::numbers::pi));
  };
  if (circle) {
    // The circle: uniform spacing L / body_points all round. The top block widens from the
    // upper segment's arc at the layers' top to the surface by up to its height (about 27
    // degrees a side); its intervals are the most surface stations that allows, at least 2
    // and at most a quarter of the circle.
    n_mid = 2;
    while (n_mid + 1 <= prm.body_points / 4 && (n_mid + 1) * dx <= arc_width(n_mid + 1) + top_height) ++n_mid;
    x_centre = sec.at(0.75 * L).x;
    s_u = e = mean_spacing;
  } else {
    // The foil: the surfaces' middles, centred at mid-chord; the top block widens upwards by
    // up to its height (about 27 degrees a side) and at most 4 times. Its half-width is the
    // largest (up to a quarter chord) whose body spacing stays within 3 times the body's mean
    // spacing.
    struct Middle {
      double s_from, s_to;
      int n;
      double width, centre;
    };
    auto middle = [&](double h) {
      Middle m{sec.sigma_at_chord_fraction(0.5 - h, FoilSurface::Upper),
               sec.sigma_at_chord_fraction(0.5 + h, FoilSurface::Upper), 0, 0, 0};
      const Point a0 = sec.at(m.s_from), a1 = sec.at(m.s_to);
      m.width = std::abs(a1.x - a0.x);
      m.centre = 0.5 * (a0.x + a1.x);
      const double surface_width = std::min(m.width + std::max(top_height, 0.0), 4.0 * m.width);
      m.n = std::max(2, static_cast<int>(std::lround(surface_width / dx)));
      return m;
    };
    Middle um = middle(half);
    while (half > 0.02 && (um.s_to - um.s_from) / um.n > kMiddleSpacing * mean_spacing) um = middle(half *= 0.95);
    s_uf = um.s_from, s_ut = um.s_to;
    s_lf = sec.sigma_at_chord_fraction(0.5 - half, FoilSurface::Lower);
    s_lt = sec.sigma_at_chord_fraction(0.5 + half, FoilSurface::Lower);
    n_mid = um.n;
    x_centre = um.centre;
  }
  d.left = static_cast<int>(std::lround((x_centre - x0) / dx - 0.5 * n_mid));
  d.right = d.surface - d.left - n_mid;
  need(d.left >= 3, "the inflow at x = " + fmt(x0) + " is " + std::to_string(d.left) +
                        " surface spacings upstream of the top block (need >= 3): increase upstream");
  need(d.right >= 3, "the outflow at x = " + fmt(x1) + " is " + std::to_string(d.right) +
                         " surface spacings downstream of the top block (need >= 3): increase downstream");
  if (!problems.empty()) throw InputError(source, std::move(problems));

  if (circle) {
    // The lower segment, centred at the bottom of the circle, sends its lines down the bottom
    // block, whose south side takes the bottom's uniform stations: the block widens by up to
    // its height, as the top block. The front segment takes the arc between the lower and
    // upper segments round the leading edge (x = -a), the rear segments the arc from the upper
    // segment round to the trailing edge (x = a, the cut) and on to the lower segment.
    const int N = prm.body_points;
    auto bottom_width = [&](int n) { return n * (x1 - x0) / (d.left + n + d.right); };
    int n_low = 2;
    while (n_low + 1 <= N / 4 && bottom_width(n_low + 1) <= arc_width(n_low + 1) + bottom_height) ++n_low;
    const int i_low = static_cast<int>(std::lround(0.25 * N - 0.5 * n_low));
    const int i_up = static_cast<int>(std::lround(0.75 * N - 0.5 * n_mid));
    const int i_le = N / 2;
    d.rear_lower = i_low;
    d.front_lower = i_le - i_low - n_low;
    d.ring[kRearBelow] = i_low;
    d.ring[kLower] = n_low;
    d.ring[kFront] = i_up - i_low - n_low;
    d.ring[kUpper] = n_mid;
    d.ring[kRearAbove] = N - i_up - n_mid;
    const std::array<int, 7> at{0, i_low, i_low + n_low, i_le, i_up, i_up + n_mid, N};
    for (int z = 0; z < 6; ++z)
      d.body[z] = Piece{at[z] * mean_spacing, at[z + 1] * mean_spacing, at[z + 1] - at[z], 0, 0, true};
    d.end_spacing = e;
  } else {
    const double A_lte = s_lt, A_lmid = s_lf - s_lt, A_lle = s_le - s_lf;
    const double A_ule = s_uf - s_le, A_umid = s_ut - s_uf, A_ute = L - s_ut;
    // End zones: n intervals over a length A ending at the middle's spacing s; with the end
    // spacing e = A^2 / (n^2 s) Vinokur's stretching is the rational one (B = 1): the spacing
    // grows monotonically from e to s. Counts in proportion to A / sqrt(s) give every end zone
    // the same end spacing.
    s_u = A_umid / n_mid;
    const double s_l = A_lmid / n_mid;
    const std::array<double, 4> zone_length{A_lte, A_lle, A_ule, A_ute}, zone_mid{s_l, s_l, s_u, s_u};
    const int n_ends = prm.body_points - 2 * n_mid;
    need(n_ends >= 12, "body_points = " + std::to_string(prm.body_points) + " leaves " + std::to_string(n_ends) +
                           " intervals for the leading- and trailing-edge zones after the surfaces' middles (" +
                           std::to_string(n_mid) + " each, set by surface spacing " + fmt(dx) +
                           "): need >= 12; give more body points or a coarser surface_spacing");
    if (!problems.empty()) throw InputError(source, std::move(problems));
    std::array<int, 4> ends{};
    {
      std::array<double, 4> want{};
      double sum = 0;
      for (int z = 0; z < 4; ++z) sum += want[z] = zone_length[z] / std::sqrt(zone_mid[z]);
      int used = 0;
      for (int z = 0; z < 4; ++z) used += ends[z] = std::max(3, static_cast<int>(std::floor(n_ends * want[z] / sum)));
      while (used < n_ends) {  // largest remainders
        int best = 0;
        double gap = -1e300;
        for (int z = 0; z < 4; ++z)
          if (n_ends * want[z] / sum - ends[z] > gap) gap = n_ends * want[z] / sum - ends[z], best = z;
        ++ends[best], ++used;
      }
      while (used > n_ends) {
        int best = 0;
        for (int z = 1; z < 4; ++z)
          if (ends[z] > ends[best]) best = z;
        --ends[best], --used;
      }
    }
    auto end_spacing = [&](int z) {
      return zone_length[z] * zone_length[z] / (static_cast<double>(ends[z]) * ends[z] * zone_mid[z]);
    };
    e = std::min({end_spacing(0), end_spacing(1), end_spacing(2), end_spacing(3)});
    const int n_lmid = n_mid;
    d.end_spacing = e;
    d.body = {Piece{0.0, s_lt, ends[0], end_spacing(0), s_l, false},  Piece{s_lt, s_lf, n_lmid, 0, 0, true},
              Piece{s_lf, s_le, ends[1], s_l, end_spacing(1), false}, Piece{s_le, s_uf, ends[2], end_spacing(2), s_u, false},
              Piece{s_uf, s_ut, n_mid, 0, 0, true},                    Piece{s_ut, L, ends[3], s_u, end_spacing(3), false}};
    // The ring's lower corners: the front segment takes the leading-edge end of the lower
    // surface's zone too, so that its corner sits below the nose; the rear segment below the
    // cut takes few points (its lines run to the outflow).
    d.front_lower = std::max(2, static_cast<int>(std::lround(kFrontLowerShare * ends[1])));
    d.rear_lower = std::max(2, static_cast<int>(std::lround(kRearLowerShare * ends[0])));
    d.ring[kRearBelow] = d.rear_lower;
    d.ring[kLower] = ends[0] - d.rear_lower + n_lmid + ends[1] - d.front_lower;
    d.ring[kFront] = d.front_lower + ends[2];
    d.ring[kUpper] = n_mid;
    d.ring[kRearAbove] = ends[3];
  }

  // ---- near-body layers (level 0)
  d.first_layer = std::min(2.0 * e, T / 8.0);
  d.layers = std::max(3, static_cast<int>(std::ceil(std::log(1.0 + T * (kLayerGrowth - 1.0) / d.first_layer) /
                                                    std::log(kLayerGrowth))));
  d.layer_ratio = geometric_ratio_for_first(d.layers + 1, d.first_layer / T);
  const double outer_layer = d.first_layer * std::pow(d.layer_ratio, d.layers - 1);

  // ---- rows (level 0)
  d.top_rows = std::max(3, static_cast<int>(std::lround(top_height / (0.75 * dx))));
  d.bottom_rows = std::max(3, static_cast<int>(std::lround(growth_count(bottom_height, 1.5 * dx, 12.0 * dx))));
  // Inflow and outflow: the band of rows from the ring's front (rear) segments evenly spaced
  // about the leading-edge (trailing-edge) depth, n_below of them below it; coarse rows down
  // to the bottom, the top rows up to half a surface spacing at the surface.
  auto vertical = [&](double knot, int n_below, int n_above, std::array<Piece, 3>& v) {
    const double dv = std::min({0.5 * dx, 0.6 * -knot / std::max(n_above, 1), 0.6 * (knot - y0) / std::max(n_below, 1)});
    const double yb = knot - n_below * dv, ya = knot + n_above * dv;
    // The rows next to the band start at the layers' outer spacing (at least the band's), the
    // top rows at half their mean spacing: the blocks above and below the ring, which take
    // these distributions as their spacing control, then meet the ring with cells of its size.
    const double mean_bottom = (yb - y0) / d.bottom_rows, mean_top = -ya / d.top_rows;
    v[0] = {y0, yb, d.bottom_rows, std::max(std::min(12.0 * dx, 0.5 * (yb - y0)), mean_bottom),
            std::min(std::max(dv, outer_layer), 0.5 * mean_bottom), false};
    v[1] = {yb, ya, n_below + n_above, 0, 0, true};
    v[2] = {ya, 0.0, d.top_rows, std::max(dv, 0.5 * mean_top), std::min(0.5 * dx, mean_top), false};
  };
  const double y_le = sec.leading_edge_point().y, y_te = sec.trailing_edge_point().y;
  vertical(y_le, d.front_lower, d.ring[kFront] - d.front_lower, d.inflow);
  vertical(y_te, d.ring[kRearBelow], d.ring[kRearAbove], d.outflow);
  if (!problems.empty()) throw InputError(source, std::move(problems));

  // ---- one level: the body points, the layers, the boundary distributions and the specs
  // (the full grid, and its elliptic part: the ring reduced to its free rows above the layers'
  // top row, which is its fixed inner side)
  const NormalField field(sec.polyline(kNormalSamples));
  struct Level {
    int N = 0, nh = 0, nb = 0;
    std::array<int, kRing> start{};
    std::vector<Point> body;
    std::vector<std::vector<Point>> rows;
    std::vector<double> heights;
    GridSpec spec, aux;
  };
  auto make_level = [&](int level) {
    const int S = 1 << level;
    Level lv;
    std::array<int, kRing> nr{};
    for (int p = 0; p < kRing; ++p) nr[p] = d.ring[p] * S;
    const int N = (nr[0] + nr[1] + nr[2] + nr[3] + nr[4]);
    const int nh = d.layers * S, nb = kBufferRows * S, Q = d.top_rows * S + 1, P = d.bottom_rows * S + 2;
    const int left = d.left * S, right = d.right * S, mid = n_mid * S;
    const int A = left + 2, C = right + 1;
    std::vector<double> sigma = concatenate({d.body.begin(), d.body.end()}, level);
    sigma.pop_back();  // sigma = L is the trailing edge again
    SEGWAVE_ASSERT(static_cast<int>(sigma.size()) == N);
    std::array<int, kRing> start{};
    start[kRearBelow] = 0;
    start[kLower] = nr[kRearBelow];
    start[kFront] = start[kLower] + nr[kLower];
    start[kUpper] = start[kFront] + nr[kFront];
    start[kRearAbove] = start[kUpper] + nr[kUpper];

    std::vector<Point> body(static_cast<std::size_t>(N));
    for (int m = 0; m < N; ++m) body[m] = sec.at(sigma[m]);
    std::vector<double> sigma_poly(sigma.size());
    for (std::size_t m = 0; m < sigma.size(); ++m) sigma_poly[m] = sigma[m] * field.length() / L;
    const std::vector<double> t_layers = geometric_by_ratio_refined(d.layers + 1, d.layer_ratio, level);
    std::vector<std::vector<double>> heights;
    for (double t : t_layers) heights.push_back({T * t});
    const auto rows = march_layers(field, body, sigma_poly, heights, kNormalSmoothing);
    // The layers themselves must not fold (a concave section with a thick layer would).
    for (int j = 0; j < nh; ++j)
      for (int m = 0; m < N; ++m) {
        const Point a = rows[j][m], b = rows[j][(m + 1) % N], q = rows[j + 1][m];
        const double cr = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
        if (!(cr > 0))  // clockwise loop, rows outward: on the left of the loop
          throw NumericalError("near-body layers fold above body point " + std::to_string(m) + " (x = " +
                               fmt(body[m].x) + ", y = " + fmt(body[m].y) + "), layer " + std::to_string(j + 1) +
                               ": the section is too concave there for layers " + fmt(T) +
                               " thick; give a smaller layer_thickness");
      }

    // ---- boundary distributions
    const std::vector<double> xs = concatenate({Piece{x0, x1, d.surface, 0, 0, true}}, level);
    const std::vector<double> xb = concatenate({Piece{x0, x1, d.left + d.ring[kLower] + d.right, 0, 0, true}}, level);
    const std::vector<double> yin = concatenate({d.inflow.begin(), d.inflow.end()}, level);
    const std::vector<double> yout = concatenate({d.outflow.begin(), d.outflow.end()}, level);
    SEGWAVE_ASSERT(static_cast<int>(yin.size()) == P + nr[kFront] + Q - 2);
    SEGWAVE_ASSERT(static_cast<int>(yout.size()) == P + nr[kRearBelow] + nr[kRearAbove] + Q - 2);

    // ---- spec
    auto ring_south = [&](int p, int row_index) {
      std::vector<Point> pts;
      for (int i = 0; i < nr[p] + 2; ++i) pts.push_back(rows[row_index][(start[p] + i) % N]);
      return pts;
    };
    auto make_spec = [&](int ring_rows, int ring_row_index) {
      GridSpec spec;
      spec.source = source;
      spec.segments.resize(kSegments);
      for (int s = 0; s < kSegments; ++s) spec.segments[s].number = s + 1;
      // INMESH side numbers: East 1, North 2, West 3, South 4.
      constexpr int E = 1, Nn = 2, W = 3, Sd = 4;
      const std::array<std::array<int, 2>, kRing> ring_north{{{14, E}, {12, Sd}, {10, -W}, {9, -W}, {7, -Nn}}};
      for (int p = 0; p < kRing; ++p) {
        SegmentSpec& g = spec.segments[p];
        g.il = nr[p] + 2;
        g.jl = ring_rows;
        g.side(Side::East) = matched_side((p + 1) % kRing + 1, W);
        g.side(Side::West) = matched_side((p + kRing - 1) % kRing + 1, E);
        g.side(Side::South) = fixed_side(ring_south(p, ring_row_index));
        g.side(Side::North) = matched_side(ring_north[p][0], ring_north[p][1]);
      }
      auto seg = [&](int s, int il, int jl) -> SegmentSpec& {
        spec.segments[s].il = il;
        spec.segments[s].jl = jl;
        return spec.segments[s];
      };
      const int K6 = kLowerLeft + 1, K8 = kLowerRight + 1, K11 = kUpperRight + 1, K13 = kUpperLeft + 1;
      const std::size_t o_front = static_cast<std::size_t>(P - 2), o_up = o_front + static_cast<std::size_t>(nr[kFront]);
      const std::size_t o_below = static_cast<std::size_t>(P - 2), o_above = o_below + static_cast<std::size_t>(nr[kRearBelow]);
      const std::size_t o_q = o_above + static_cast<std::size_t>(nr[kRearAbove]);
      const std::size_t s_mid = static_cast<std::size_t>(left), s_right = s_mid + static_cast<std::size_t>(mid);
      const std::size_t b_right = s_mid + static_cast<std::size_t>(nr[kLower]);
      {
        SegmentSpec& g = seg(kLowerLeft, A, P);
        g.side(Side::West) = fixed_side(column(x0, yin, 0, P), K6, W);
        g.side(Side::South) = fixed_side(row(y0, xb, 0, A));
        g.side(Side::East) = matched_side(kBottom + 1, W, K8, E);
        g.side(Side::North) = matched_side(kLeft + 1, Sd);
      }
      {
        SegmentSpec& g = seg(kBottom, nr[kLower] + 2, P);
        g.side(Side::South) = fixed_side(row(y0, xb, s_mid, nr[kLower] + 2));
        g.side(Side::West) = matched_side(kLowerLeft + 1, E, K6, W);
        g.side(Side::East) = matched_side(kLowerRight + 1, W, K8, E);
        g.side(Side::North) = matched_side(kLower + 1, -Nn);
      }
      {
        SegmentSpec& g = seg(kLowerRight, C, P);
        g.side(Side::South) = fixed_side(row(y0, xb, b_right, C));
        g.side(Side::East) = fixed_side(column(x1, yout, 0, P), K8, E);
        g.side(Side::West) = matched_side(kBottom + 1, E, K6, W);
        g.side(Side::North) = matched_side(kRightBelow + 1, Sd);
      }
      {
        SegmentSpec& g = seg(kRightBelow, C, nr[kRearBelow] + 2);
        g.side(Side::East) = fixed_side(column(x1, yout, o_below, nr[kRearBelow] + 2), kRightBelow + 1, E);
        g.side(Side::South) = matched_side(kLowerRight + 1, Nn);
        g.side(Side::North) = matched_side(kRightAbove + 1, Sd);
        g.side(Side::West) = matched_side(kRearBelow + 1, -Nn, kRightBelow + 1, E);
      }
      {
        SegmentSpec& g = seg(kRightAbove, C, nr[kRearAbove] + 2);
        g.side(Side::East) = fixed_side(column(x1, yout, o_above, nr[kRearAbove] + 2), kRightAbove + 1, E);
        g.side(Side::South) = matched_side(kRightBelow + 1, Nn);
        g.side(Side::North) = matched_side(kUpperRight + 1, Sd);
        g.side(Side::West) = matched_side(kRearAbove + 1, -Nn, kRightAbove + 1, E);
      }
      {
        SegmentSpec& g = seg(kUpperRight, C, Q);
        g.side(Side::East) = fixed_side(column(x1, yout, o_q, Q), K11, E);
        g.side(Side::North) = fixed_side(row(0.0, xs, s_right, C));
        g.side(Side::South) = matched_side(kRightAbove + 1, Nn);
        g.side(Side::West) = matched_side(kTop + 1, E, K13, W);
      }
      {
        SegmentSpec& g = seg(kTop, mid + 2, Q);
        g.side(Side::North) = fixed_side(row(0.0, xs, s_mid, mid + 2));
        g.side(Side::East) = matched_side(kUpperRight + 1, W, K11, E);
        g.side(Side::West) = matched_side(kUpperLeft + 1, E, K13, W);
        g.side(Side::South) = matched_side(kUpper + 1, Nn);
      }
      {
        SegmentSpec& g = seg(kUpperLeft, A, Q);
        g.side(Side::North) = fixed_side(row(0.0, xs, 0, A));
        g.side(Side::West) = fixed_side(column(x0, yin, o_up, Q), K13, W);
        g.side(Side::East) = matched_side(kTop + 1, W, K11, E);
        g.side(Side::South) = matched_side(kLeft + 1, Nn);
      }
      {
        SegmentSpec& g = seg(kLeft, A, nr[kFront] + 2);
        g.side(Side::West) = fixed_side(column(x0, yin, o_front, nr[kFront] + 2));
        g.side(Side::North) = matched_side(kUpperLeft + 1, Sd);
        g.side(Side::South) = matched_side(kLowerLeft + 1, Nn);
        g.side(Side::East) = matched_side(kFront + 1, Nn);
      }
      require_valid(spec);
      return spec;
    };


    lv.N = N, lv.nh = nh, lv.nb = nb, lv.start = start, lv.body = body, lv.rows = rows, lv.heights = t_layers;
    lv.spec = make_spec(nh + nb + 3, 0);
    lv.aux = make_spec(nb + 3, nh);
    return lv;
  };

  BodyGrid out;
  out.parameters = prm;
  GeneratedGrid& G = out.grid;
  const Level lv = make_level(prm.level);
  const int N = lv.N, nh = lv.nh;
  const auto& rows = lv.rows;
  const auto& start = lv.start;
  G.spec = lv.spec;
  G.linking = Linking::build(G.spec);
  const Linking& Lk = G.linking;

  // The elliptic part, level by level: each level starts from the previous one's grid,
  // interpolated in every segment's (i, j) (the levels' index lines nearly coincide: every
  // segment's first line is a level-0 line).
  GenerationOptions go;
  go.tolerance = 1e-9 * (x1 - x0);
  go.max_iterations = kMaxIterations;
  go.anderson_across_factorisations = true;
  Linking aux;
  Coordinates axy;
  for (int level = 0; level <= prm.level; ++level) {
    const GridSpec aux_spec = level == prm.level ? lv.aux : make_level(level).aux;
    Linking next = Linking::build(aux_spec);
    Coordinates nxy;
    set_fixed_points(aux_spec, next, nxy);
    std::vector<char> known(static_cast<std::size_t>(next.n_points()), 0);
    for (int g = 0; g < next.n_points(); ++g) known[g] = next.kind(g) == PointKind::Fixed;
    if (level > 0) {
      std::vector<std::vector<double>> bx(kSegments), by(kSegments);
      for (int sgm = 0; sgm < kSegments; ++sgm) segment_coordinates(aux, axy, sgm, bx[sgm], by[sgm]);
      for (int g = 0; g < next.n_points(); ++g) {
        if (known[g]) continue;
        const LocalPoint q = next.copies(g).front();
        const int il = aux.il(q.segment), jl = aux.jl(q.segment);
        const double fi = std::min(0.5 * q.i, il - 1.0), fj = std::min(0.5 * q.j, jl - 1.0);
        const int i0 = std::min(static_cast<int>(fi), il - 2), j0 = std::min(static_cast<int>(fj), jl - 2);
        const double u = fi - i0, v = fj - j0;
        auto at = [&](const std::vector<double>& f, int i, int j) { return f[static_cast<std::size_t>(j * il + i)]; };
        auto blend = [&](const std::vector<double>& f) {
          return (1 - u) * (1 - v) * at(f, i0, j0) + u * (1 - v) * at(f, i0 + 1, j0) + u * v * at(f, i0 + 1, j0 + 1) +
                 (1 - u) * v * at(f, i0, j0 + 1);
        };
        nxy.x[g] = blend(bx[q.segment]), nxy.y[g] = blend(by[q.segment]);
        known[g] = 1;
      }
    } else {
      barycentric_fill(next, known, nxy);
    }
    EllipticGenerator gen(next);
    // A level may contract slowly and take hundreds of iterations; one that does not
    // contract tenfold over kStallWindow iterations is stopped there, naming the stall.
    std::vector<double> changes;
    GenerationOptions level_options = go;
    level_options.progress = [&changes, level](const IterationRecord& r) {
      changes.push_back(r.max_change);
      const std::size_t n = changes.size();
      if (n > kStallWindow && !(changes[n - 1] < 0.1 * changes[n - 1 - kStallWindow])) {
        std::ostringstream m;
        m << "body grid: the elliptic generator stalls at level " << level << ": the largest point change is "
          << changes[n - 1] << " after " << n << " iterations, " << changes[n - 1 - kStallWindow] << " "
          << kStallWindow << " iterations before (less than tenfold smaller)";
        throw NumericalError(m.str());
      }
    };
    G.generation = gen.generate(control_functions(aux_spec, next, nxy), nxy, level_options);
    if (!G.generation.converged) {
      std::ostringstream m;
      m << "body grid: the elliptic generator did not converge at level " << level << " in "
        << G.generation.iterations << " iterations (last change "
        << (G.generation.history.empty() ? 0.0 : G.generation.history.back().max_change) << ")";
      throw NumericalError(m.str());
    }
    aux = std::move(next);
    axy = std::move(nxy);
  }
  // The whole grid: the layers, then the elliptic part.
  G.xy.x.assign(static_cast<std::size_t>(Lk.n_points()), 0.0);
  G.xy.y.assign(G.xy.x.size(), 0.0);
  out.outer_point.assign(static_cast<std::size_t>(Lk.n_points()), -1);
  for (int g = 0; g < Lk.n_points(); ++g) {
    const LocalPoint p = Lk.copies(g).front();
    Point v;
    if (p.segment < kRing && p.j < nh) {
      v = rows[p.j][(start[p.segment] + p.i) % N];
    } else {
      const int ga = aux.global(p.segment, p.i, p.segment < kRing ? p.j - nh : p.j);
      v = {axy.x[ga], axy.y[ga]};
      out.outer_point[g] = ga;
    }
    G.xy.x[g] = v.x, G.xy.y[g] = v.y;
  }
  out.outer.spec = lv.aux;
  out.outer.control = control_functions(lv.aux, aux, axy);
  out.outer.generation = G.generation;
  G.control = control_functions(G.spec, Lk, G.xy);
  std::vector<int> held;
  for (int p = 0; p < kRing; ++p)
    for (int j = 1; j <= nh; ++j)
      for (int i = 0; i < Lk.il(p); ++i) {
        const int g = Lk.global(p, i, j);
        if (g >= 0 && Lk.kind(g) == PointKind::Interior) held.push_back(g);
      }
  reproducing_control(Lk, G.xy, held, G.control);

  // Quality.
  BodyGridQuality& q = out.quality;
  q.grid = grid_quality(G.spec, Lk, G.xy);
  if (q.grid.folded()) {
    std::ostringstream m;
    const std::string& w = q.grid.overall.worst_cell;
    int s = 0;
    std::istringstream(w.substr(w.find(' ') + 1)) >> s;
    m << "body grid folds: " << q.grid.overall.n_folded << " cells, the worst at " << w << " ("
      << body_grid_segment_role(s - 1) << ")";
    // A circle whose body spacing exceeds the surface spacing has a ring coarser than the
    // blocks around it (every grid of docs/grid.md's circle table has at most 1.2 times).
    if (circle && mean_spacing > dx)
      m << "; the circle's body spacing " << fmt(mean_spacing) << " is " << fmt(mean_spacing / dx)
        << " times the surface spacing " << fmt(dx) << ": give at least "
        << static_cast<int>(std::ceil(L / dx)) << " body points (a body spacing at most the surface spacing)"
        << " or a coarser surface_spacing";
    throw NumericalError(m.str());
  }
  const std::array<int, kRing> ring_segments{kFront, kUpper, kRearAbove, kRearBelow, kLower};
  q.layers = row_band_quality(Lk, G.xy, ring_segments, 0, nh, q.grid.orientation);
  q.body_cells = row_band_quality(Lk, G.xy, ring_segments, 0, 1, q.grid.orientation);
  q.trailing_edge_limit = sec.lifting() ? std::sin(0.5 * sec.trailing_edge_angle_deg() * std::numbers::pi / 180.0) : 1.0;

  // Roles.
  BodyGridRoles& r = out.roles;
  r.free_surface = {{kUpperLeft, Side::North}, {kTop, Side::North}, {kUpperRight, Side::North}};
  r.body = {{kRearBelow, Side::South}, {kLower, Side::South}, {kFront, Side::South}, {kUpper, Side::South},
            {kRearAbove, Side::South}};
  if (sec.lifting()) r.wake = {{kRearAbove, Side::East}, {kRightAbove, Side::South}};
  r.inflow = {{kLowerLeft, Side::West}, {kLeft, Side::West}, {kUpperLeft, Side::West}};
  r.outflow = {{kLowerRight, Side::East}, {kRightBelow, Side::East}, {kRightAbove, Side::East}, {kUpperRight, Side::East}};
  r.bottom = {{kLowerLeft, Side::South}, {kBottom, Side::South}, {kLowerRight, Side::South}};

  BodyGridLayout& lay = out.layout;
  lay.body_points = N;
  const int S = 1 << prm.level;
  lay.surface_stations = d.surface * S + 1;
  lay.layer_rows = nh;
  lay.surface_spacing = dx / S;
  lay.layer_thickness = T;
  lay.first_layer = T * lv.heights[1];
  lay.end_spacing = d.end_spacing / S;
  lay.middle_spacing = s_u / S;
  for (int p = 0; p < kRing; ++p) lay.ring_intervals.push_back(d.ring[p] << prm.level);
  out.outer.linking = std::move(aux);
  out.outer.xy = std::move(axy);
  return out;
}

}  // namespace segwave::grid
