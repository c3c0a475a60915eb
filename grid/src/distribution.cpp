#include "segwave/grid/distribution.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"

namespace segwave::grid {
namespace {

void require_np(int np, const char* what) {
  SEGWAVE_REQUIRE(np >= 2, what << ": np = " << np << " (need at least 2 points)");
}

/// Bisection for an increasing function f on [lo, hi] with f(lo) < 0 < f(hi).
template <class F>
double bisect(F f, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 1e-16 * std::max(1.0, std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) < 0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/// Scale to end exactly at 1 and check strict monotonicity.
std::vector<double> finish(std::vector<double> t, const char* what) {
  const double last = t.back();
  for (double& v : t) v /= last;
  t.front() = 0.0;
  t.back() = 1.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    SEGWAVE_REQUIRE(t[k] > t[k - 1], what << ": the distribution is not strictly increasing at index " << k
                                          << " (t = " << t[k - 1] << ", " << t[k] << ")");
  return t;
}

std::vector<double> cumulative(const std::vector<double>& ds) {
  std::vector<double> t(ds.size() + 1, 0.0);
  for (std::size_t k = 0; k < ds.size(); ++k) t[k + 1] = t[k] + ds[k];
  return t;
}

void require_spacing(double ds, const char* what, const char* name) {
  SEGWAVE_REQUIRE(std::isfinite(ds) && ds > 0.0, what << ": " << name << " spacing = " << ds << " (need > 0)");
  SEGWAVE_REQUIRE(ds < 1.0, what << ": " << name << " spacing = " << ds
                                 << " is not smaller than the interval (1, or the curve length)");
}

// delta with sinh(delta)/delta = b (b > 1) or sin(delta)/delta = b (0 < b < 1).
double vinokur_delta(double b) {
  if (b > 1.0) {
    double hi = 1.0;
    while (std::sinh(hi) / hi < b) hi *= 2.0;
    return bisect([b](double d) { return std::sinh(d) / d - b; }, 1e-300, hi);
  }
  return bisect([b](double d) { return b - std::sin(d) / d; }, 1e-300, std::numbers::pi);
}

// u(xi) in [0, 1] with end slopes delta/sinh(delta) (b > 1) or delta/sin(delta) (b < 1).
double vinokur_u(double xi, double b, double delta) {
  if (delta < 1e-8) return xi;
  // (1 + tanh(a)/tanh(b)) / 2 with a = delta (xi - 1/2), b = delta / 2, written without the
  // cancellation near xi = 0: tanh a + tanh b = sinh(a + b) / (cosh a cosh b).
  if (b > 1.0) return std::sinh(delta * xi) / (2.0 * std::cosh(delta * (xi - 0.5)) * std::sinh(0.5 * delta));
  return std::sin(delta * xi) / (2.0 * std::cos(delta * (xi - 0.5)) * std::sin(0.5 * delta));
}

std::vector<double> vinokur_two_sided_raw(int np, double s0, double s1) {
  const int n = np - 1;
  const double b = 1.0 / (n * std::sqrt(s0 * s1));
  const double a = std::sqrt(s1 / s0);
  const double delta = std::abs(b - 1.0) < 1e-14 ? 0.0 : vinokur_delta(b);
  std::vector<double> t(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k) {
    const double u = vinokur_u(static_cast<double>(k) / n, b, delta);
    t[static_cast<std::size_t>(k)] = u / (a + (1.0 - a) * u);
  }
  t.front() = 0.0;
  t.back() = 1.0;
  return t;
}

std::vector<double> vinokur_one_sided_raw(int np, double s0) {
  const int n = np - 1;
  const double b = 1.0 / (n * s0);
  const double delta = std::abs(b - 1.0) < 1e-14 ? 0.0 : vinokur_delta(b);
  std::vector<double> t(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k) {
    const double xi = static_cast<double>(k) / n;
    if (delta < 1e-8) t[static_cast<std::size_t>(k)] = xi;
    // 1 + tanh(delta (xi - 1) / 2) / tanh(delta / 2), without cancellation near xi = 0.
    else if (b > 1.0)
      t[static_cast<std::size_t>(k)] =
          std::sinh(0.5 * delta * xi) / (std::cosh(0.5 * delta * (xi - 1.0)) * std::sinh(0.5 * delta));
    else
      t[static_cast<std::size_t>(k)] =
          std::sin(0.5 * delta * xi) / (std::cos(0.5 * delta * (xi - 1.0)) * std::sin(0.5 * delta));
  }
  t.front() = 0.0;
  t.back() = 1.0;
  return t;
}

std::string trim_comment(std::string line) {
  if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
  std::replace(line.begin(), line.end(), ',', ' ');
  return line;
}

}  // namespace

std::vector<double> even_distribution(int np) {
  require_np(np, "EVEN");
  std::vector<double> t(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k) t[static_cast<std::size_t>(k)] = static_cast<double>(k) / (np - 1);
  return t;
}

std::vector<double> validate_distribution(std::vector<double> v, const std::string& source) {
  SEGWAVE_REQUIRE(v.size() >= 2, source << ": " << v.size() << " values (a distribution needs at least 2)");
  SEGWAVE_REQUIRE(std::abs(v.front()) <= 1e-12, source << ": first value " << v.front() << " (must be 0)");
  SEGWAVE_REQUIRE(std::abs(v.back() - 1.0) <= 1e-12, source << ": last value " << v.back() << " (must be 1)");
  v.front() = 0.0;
  v.back() = 1.0;
  for (std::size_t k = 1; k < v.size(); ++k)
    SEGWAVE_REQUIRE(std::isfinite(v[k]) && v[k] > v[k - 1], source << ": value " << k << " (0-based) = " << v[k]
                                                                    << " does not exceed value " << k - 1 << " = "
                                                                    << v[k - 1] << " (must be strictly increasing)");
  return v;
}

std::vector<double> read_distribution_file(const std::filesystem::path& file) {
  std::ifstream in = open_input_file(file, "distribution file");
  std::vector<double> v;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(trim_comment(line));
    std::string word;
    while (fields >> word) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      SEGWAVE_REQUIRE(used == word.size(), file.string() << ":" << number << ": '" << word << "' is not a number");
      v.push_back(value);
    }
  }
  return validate_distribution(std::move(v), file.string());
}

std::vector<double> parse_distribution(const std::string& text) {
  std::istringstream fields(trim_comment(text));
  std::vector<double> v;
  std::string word;
  while (fields >> word) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    SEGWAVE_REQUIRE(used == word.size(), "inline distribution: '" << word << "' is not a number");
    v.push_back(value);
  }
  return validate_distribution(std::move(v), "inline distribution");
}

double geometric_ratio_for_first(int np, double first) {
  require_np(np, "geometric");
  require_spacing(first, "geometric", "first");
  const int n = np - 1;
  SEGWAVE_REQUIRE(n >= 2, "geometric: np = 2 has a single interval of spacing 1, not " << first);
  if (std::abs(first * n - 1.0) < 1e-15) return 1.0;
  // sum_{k<n} r^k = 1 / first, solved for x = log r; S(x) = expm1(n x) / expm1(x) increases.
  const auto f = [n, first](double x) {
    const double s = std::abs(x) < 1e-300 ? n : std::expm1(n * x) / std::expm1(x);
    return s - 1.0 / first;
  };
  return std::exp(bisect(f, -50.0, 50.0));
}

std::vector<double> geometric_by_ratio(int np, double ratio) {
  require_np(np, "geometric");
  SEGWAVE_REQUIRE(std::isfinite(ratio) && ratio > 0.0, "geometric: ratio = " << ratio << " (need > 0)");
  std::vector<double> ds(static_cast<std::size_t>(np - 1));
  double d = 1.0;
  for (double& v : ds) v = d, d *= ratio;
  return finish(cumulative(ds), "geometric");
}

std::vector<double> geometric_by_first(int np, double first) {
  if (np == 2) {
    SEGWAVE_REQUIRE(std::abs(first - 1.0) < 1e-12, "geometric: np = 2 has a single interval of spacing 1, not " << first);
    return {0.0, 1.0};
  }
  const double r = geometric_ratio_for_first(np, first);
  std::vector<double> ds(static_cast<std::size_t>(np - 1));
  double d = first;
  for (double& v : ds) v = d, d *= r;
  return finish(cumulative(ds), "geometric");
}

std::vector<double> exponential_contraction(int np, double k) {
  require_np(np, "exponential");
  SEGWAVE_REQUIRE(std::isfinite(k) && std::abs(k) <= 700.0, "exponential: k = " << k << " (need |k| <= 700)");
  std::vector<double> t(static_cast<std::size_t>(np));
  for (int i = 0; i < np; ++i) {
    const double r = static_cast<double>(i) / (np - 1);
    t[static_cast<std::size_t>(i)] = std::abs(k) < 1e-300 ? r : std::expm1(k * r) / std::expm1(k);
  }
  return finish(std::move(t), "exponential");
}

double exponential_k_for_first(int np, double first) {
  require_np(np, "exponential");
  require_spacing(first, "exponential", "first");
  const int n = np - 1;
  SEGWAVE_REQUIRE(n >= 2, "exponential: np = 2 has a single interval of spacing 1, not " << first);
  const auto g = [n](double k) { return std::abs(k) < 1e-300 ? 1.0 / n : std::expm1(k / n) / std::expm1(k); };
  SEGWAVE_REQUIRE(first > g(700.0) && first < g(-700.0),
                  "exponential: first spacing " << first << " is out of reach of equation 50 with " << np << " points");
  // g decreases with k.
  return bisect([&](double k) { return first - g(k); }, -700.0, 700.0);
}

namespace {

// The raw Vinokur spacings (s0, s1) whose discrete end spacings with np points are first and last.
std::pair<double, double> vinokur_two_sided_parameters(int np, double first, double last) {
  double s0 = first, s1 = last;
  for (int it = 0; it < 500; ++it) {
    const std::vector<double> t = vinokur_two_sided_raw(np, s0, s1);
    const double a0 = t[1] - t[0], a1 = t.back() - t[t.size() - 2];
    const double e0 = first / a0, e1 = last / a1;
    if (std::abs(e0 - 1.0) < 1e-14 && std::abs(e1 - 1.0) < 1e-14) break;
    s0 *= e0, s1 *= e1;
    SEGWAVE_REQUIRE(std::isfinite(s0) && std::isfinite(s1) && s0 > 0 && s1 > 0,
                    "vinokur: spacings first = " << first << ", last = " << last << " cannot be reached with " << np
                                                 << " points");
  }
  const std::vector<double> t = vinokur_two_sided_raw(np, s0, s1);
  const double a0 = t[1] - t[0], a1 = t.back() - t[t.size() - 2];
  SEGWAVE_REQUIRE(std::abs(a0 / first - 1.0) < 1e-10 && std::abs(a1 / last - 1.0) < 1e-10,
                  "vinokur: spacings first = " << first << ", last = " << last << " cannot be reached with " << np
                                               << " points (reached " << a0 << ", " << a1 << ")");
  return {s0, s1};
}

void require_vinokur_input(int np, double first, double last) {
  require_np(np, "vinokur");
  require_spacing(first, "vinokur", "first");
  require_spacing(last, "vinokur", "last");
  const int n = np - 1;
  if (n == 1) {
    SEGWAVE_REQUIRE(false, "vinokur: np = 2 has a single interval of spacing 1 (first = " << first << ", last = "
                                                                                         << last << ")");
  }
  if (n == 2) {
    SEGWAVE_REQUIRE(std::abs(first + last - 1.0) < 1e-12,
                    "vinokur: with np = 3 first + last must be 1, got " << first << " + " << last);
    return;
  }
  SEGWAVE_REQUIRE(first + last < 1.0, "vinokur: first + last spacing = " << first << " + " << last
                                                                         << " is not smaller than the interval");
}

}  // namespace

std::vector<double> vinokur_two_sided(int np, double first, double last) {
  require_vinokur_input(np, first, last);
  if (np == 3) return {0.0, first, 1.0};
  const auto [s0, s1] = vinokur_two_sided_parameters(np, first, last);
  return finish(vinokur_two_sided_raw(np, s0, s1), "vinokur");
}

std::vector<double> vinokur_two_sided_refined(int np, double first, double last, int level) {
  SEGWAVE_REQUIRE(level >= 0 && level <= 20, "vinokur: refinement level " << level << " (need 0..20)");
  require_vinokur_input(np, first, last);
  const int scale = 1 << level;
  const int np_fine = (np - 1) * scale + 1;
  if (np == 3) {  // two intervals: the stretching through 0, first, 1 is not defined; split each interval evenly
    std::vector<double> t(static_cast<std::size_t>(np_fine));
    for (int k = 0; k < np_fine; ++k) {
      const double u = static_cast<double>(k) / scale;
      t[static_cast<std::size_t>(k)] = u <= 1.0 ? u * first : first + (u - 1.0) * (1.0 - first);
    }
    return finish(std::move(t), "vinokur");
  }
  // The same stretching function (the same B and A of Vinokur's formula) with 2^level
  // times the intervals: the raw spacings scale with the interval count.
  const auto [s0, s1] = vinokur_two_sided_parameters(np, first, last);
  return finish(vinokur_two_sided_raw(np_fine, s0 / scale, s1 / scale), "vinokur");
}

std::vector<double> geometric_by_ratio_refined(int np, double ratio, int level) {
  SEGWAVE_REQUIRE(level >= 0 && level <= 20, "geometric: refinement level " << level << " (need 0..20)");
  require_np(np, "geometric");
  SEGWAVE_REQUIRE(std::isfinite(ratio) && ratio > 0.0, "geometric: ratio = " << ratio << " (need > 0)");
  const int scale = 1 << level;
  return geometric_by_ratio((np - 1) * scale + 1, std::pow(ratio, 1.0 / scale));
}

std::vector<double> vinokur_one_sided(int np, double first) {
  require_np(np, "vinokur");
  require_spacing(first, "vinokur", "first");
  SEGWAVE_REQUIRE(np > 2, "vinokur: np = 2 has a single interval of spacing 1, not " << first);
  // The discrete first spacing increases with Vinokur's slope parameter s: bisection in log s.
  const auto spacing_of = [np](double s) { return vinokur_one_sided_raw(np, s)[1]; };
  const double lo = std::log(first) - 40.0, hi = std::log(first) + 40.0;
  const auto f = [&](double x) { return spacing_of(std::exp(x)) - first; };
  SEGWAVE_REQUIRE(f(lo) < 0 && f(hi) > 0, "vinokur: first spacing " << first << " cannot be reached with " << np
                                                                    << " points (one-sided)");
  const double s = std::exp(bisect(f, lo, hi));
  auto t = vinokur_one_sided_raw(np, s);
  return finish(std::move(t), "vinokur");
}

std::vector<double> zones_distribution(std::span<const Zone> zones, int np) {
  require_np(np, "ZONES");
  SEGWAVE_REQUIRE(!zones.empty(), "ZONES: no zones given");
  const auto where = [](const Zone& z) {
    std::ostringstream s;
    s << "zone (" << z.start << ", " << z.end << ")";
    if (z.line > 0) s << " on line " << z.line;
    return s.str();
  };
  SEGWAVE_REQUIRE(std::abs(zones.front().start) < 1e-12, "ZONES: the first zone starts at " << zones.front().start << " (must be 0)");
  SEGWAVE_REQUIRE(std::abs(zones.back().end - 1.0) < 1e-12, "ZONES: the last zone ends at " << zones.back().end << " (must be 1)");
  for (std::size_t z = 0; z < zones.size(); ++z) {
    SEGWAVE_REQUIRE(zones[z].end > zones[z].start, "ZONES: " << where(zones[z]) << " is empty or reversed");
    if (z > 0)
      SEGWAVE_REQUIRE(std::abs(zones[z].start - zones[z - 1].end) < 1e-12,
                      "ZONES: " << where(zones[z]) << " does not start where the previous zone ends (" << zones[z - 1].end << ")");
    if (zones[z].kind != Zone::Kind::Constant)
      SEGWAVE_REQUIRE(std::isfinite(zones[z].ratio) && zones[z].ratio > 1.0,
                      "ZONES: " << where(zones[z]) << ": ratio = " << zones[z].ratio << " (need > 1)");
  }
  const int n = np - 1;
  const auto nz = static_cast<int>(zones.size());
  SEGWAVE_REQUIRE(n >= nz, "ZONES: np = " << np << " gives " << n << " intervals for " << nz << " zones (need >= one each)");
  // Largest-remainder allocation, at least one interval per zone.
  std::vector<int> count(zones.size(), 1);
  std::vector<double> want(zones.size());
  int used = nz;
  for (std::size_t z = 0; z < zones.size(); ++z) want[z] = n * (zones[z].end - zones[z].start);
  while (used < n) {
    std::size_t best = 0;
    double best_gap = -1e300;
    for (std::size_t z = 0; z < zones.size(); ++z)
      if (want[z] - count[z] > best_gap) best_gap = want[z] - count[z], best = z;
    ++count[best];
    ++used;
  }
  std::vector<double> t{0.0};
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const Zone& zone = zones[z];
    const double q = zone.kind == Zone::Kind::Expanding ? zone.ratio
                     : zone.kind == Zone::Kind::Contracting ? 1.0 / zone.ratio : 1.0;
    std::vector<double> ds(static_cast<std::size_t>(count[z]));
    double d = 1.0;
    for (double& v : ds) v = d, d *= q;
    const double sum = std::accumulate(ds.begin(), ds.end(), 0.0);
    const double width = zone.end - zone.start;
    double pos = zone.start;
    for (std::size_t k = 0; k + 1 < ds.size(); ++k) t.push_back(pos += ds[k] * width / sum);
    t.push_back(zone.end);
  }
  return finish(std::move(t), "ZONES");
}

std::vector<Zone> read_zones_file(const std::filesystem::path& file) {
  std::ifstream in = open_input_file(file, "zones file");
  std::vector<Zone> zones;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(trim_comment(line));
    std::string kind;
    Zone z;
    z.line = number;
    if (!(fields >> z.start)) {
      std::istringstream probe(trim_comment(line));
      std::string w;
      SEGWAVE_REQUIRE(!(probe >> w), file.string() << ":" << number << ": expected 'start end kind [ratio]', got '" << line << "'");
      continue;
    }
    SEGWAVE_REQUIRE(fields >> z.end >> kind, file.string() << ":" << number << ": expected 'start end kind [ratio]', got '" << line << "'");
    if (kind == "constant") z.kind = Zone::Kind::Constant;
    else if (kind == "expand" || kind == "expanding") z.kind = Zone::Kind::Expanding;
    else if (kind == "contract" || kind == "contracting") z.kind = Zone::Kind::Contracting;
    else SEGWAVE_REQUIRE(false, file.string() << ":" << number << ": zone kind '" << kind << "' (need constant, expand or contract)");
    if (z.kind != Zone::Kind::Constant)
      SEGWAVE_REQUIRE(fields >> z.ratio, file.string() << ":" << number << ": zone '" << kind << "' needs a ratio");
    std::string extra;
    SEGWAVE_REQUIRE(!(fields >> extra), file.string() << ":" << number << ": unexpected '" << extra << "'");
    zones.push_back(z);
  }
  SEGWAVE_REQUIRE(!zones.empty(), file.string() << ": no zones");
  return zones;
}

std::vector<double> spacings(std::span<const double> t) {
  std::vector<double> ds;
  for (std::size_t k = 1; k < t.size(); ++k) ds.push_back(t[k] - t[k - 1]);
  return ds;
}

std::vector<Point> distribute_on_curve(const Curve& curve, std::span<const double> t) {
  const auto v = validate_distribution(std::vector<double>(t.begin(), t.end()), "distribution");
  std::vector<Point> p;
  p.reserve(v.size());
  for (double s : v) p.push_back(curve.point_at(s));
  return p;
}

}  // namespace segwave::grid
