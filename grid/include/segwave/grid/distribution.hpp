#pragma once
/// Point distributions on [0, 1] (INMESH Appendix B, DPAC) and their transfer to curves.
///
/// Every generator returns np values t_0 = 0 < t_1 < ... < t_{np-1} = 1 (end points exact,
/// strictly increasing). Spacings ("first", "last") are fractions of the unit interval; the
/// generators that take end spacings reproduce them exactly (to ~1e-13 relative) for the
/// *discrete* first/last interval t_1 - t_0, t_{np-1} - t_{np-2}, not just for the derivative of a
/// continuous stretching function. Bad input (np < 2, spacing <= 0 or larger than the
/// interval, impossible combinations) throws segwave::Error naming the value.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "segwave/grid/curve.hpp"

namespace segwave::grid {

/// EVEN: t_k = k / (np - 1).
std::vector<double> even_distribution(int np);

/// EVALF input check: >= 2 values, first within 1e-12 of 0 and last within 1e-12 of 1 (then set
/// exactly), strictly increasing. `source` names the input in messages (file name, "inline").
/// Throws naming the index and the value.
std::vector<double> validate_distribution(std::vector<double> values, const std::string& source);
/// EVALF values from a file: numbers separated by white space or commas, '#' comments.
/// Errors name the file and line.
std::vector<double> read_distribution_file(const std::filesystem::path& file);
/// EVALF values given inline: "0, 0.1, 0.3, 1" (commas or blanks).
std::vector<double> parse_distribution(const std::string& text);

/// Geometric progression with the given first spacing: t_{k+1} - t_k = first * ratio^k, the ratio
/// found so that the intervals sum to 1. Requires 0 < first < 1 (first = 1 / (np-1) is uniform).
std::vector<double> geometric_by_first(int np, double first);
/// Geometric progression with the given ratio (> 0) of consecutive spacings.
std::vector<double> geometric_by_ratio(int np, double ratio);
/// The ratio found by geometric_by_first (for reports).
double geometric_ratio_for_first(int np, double first);

/// Exponential contraction of the algebraic mesh generation report (its equation 50, Smith and Weigel):
/// t(r) = (e^{k r} - 1) / (e^k - 1), r = k_index / (np - 1). k > 0 clusters towards t = 0,
/// k < 0 towards t = 1, k = 0 is uniform.
std::vector<double> exponential_contraction(int np, double k);
/// The k of equation 50 whose first discrete spacing is `first` (0 < first < 1).
double exponential_k_for_first(int np, double first);

/// Vinokur (1983, J. Comput. Phys. 50, 215-234) two-sided stretching with first and last
/// spacing: with B = 1 / ((np-1) sqrt(first last)), A = sqrt(last / first), delta from
/// sinh(delta)/delta = B (B > 1, tanh form) or sin(delta)/delta = B (B < 1, tan form),
/// u = (1 + tanh(delta (xi - 1/2)) / tanh(delta / 2)) / 2, t = u / (A + (1 - A) u).
/// Vinokur's formula matches the end *slopes*; the two spacings passed to it are corrected
/// iteratively so that the discrete end spacings equal first and last.
/// Requires first, last > 0 and first + last < 1 (np > 2), first = last = 1 for np = 2.
std::vector<double> vinokur_two_sided(int np, double first, double last);
/// vinokur_two_sided(np, first, last) refined `level` times: the same stretching function
/// (Vinokur's B and A of the np-point distribution) sampled at (np - 1) 2^level + 1 points, so
/// every 2^level-th point is a point of the np-point distribution (to round-off) and each level
/// halves every spacing up to the stretching's variation across one interval. Level 0 is
/// vinokur_two_sided itself.
std::vector<double> vinokur_two_sided_refined(int np, double first, double last, int level);
/// geometric_by_ratio(np, ratio) refined `level` times: (np - 1) 2^level intervals in the ratio
/// ratio^(1 / 2^level), the np-point distribution's points every 2^level-th point.
std::vector<double> geometric_by_ratio_refined(int np, double ratio, int level);
/// Vinokur one-sided stretching with the first spacing (t = 1 + tanh(delta (xi - 1) / 2) /
/// tanh(delta / 2), or its tan form), discrete first spacing made exact.
std::vector<double> vinokur_one_sided(int np, double first);

/// ZONES: [0, 1] split into zones (a, b) that tile it in order. Within a zone the spacing is
/// constant, expanding (each interval `ratio` times the previous one, left to right) or
/// contracting (each interval 1/ratio times the previous one). The np - 1 intervals are shared
/// among zones in proportion to their width (largest remainders, at least one per zone).
struct Zone {
  enum class Kind { Constant, Expanding, Contracting };
  double start = 0.0;
  double end = 1.0;
  Kind kind = Kind::Constant;
  double ratio = 1.0;  ///< > 1 for expanding and contracting zones (ignored for constant)
  int line = 0;        ///< input line, 0 if not from a file
};
std::vector<double> zones_distribution(std::span<const Zone> zones, int np);
/// Zones file: one zone per line "start end kind [ratio]", kind = constant | expand | contract,
/// '#' comments. Errors name file and line.
std::vector<Zone> read_zones_file(const std::filesystem::path& file);

/// Spacings t_{k+1} - t_k.
std::vector<double> spacings(std::span<const double> t);

/// Points at the normalised arc lengths t (validated as a distribution) on the curve: DPAC's
/// transfer of a [0, 1] distribution to the curve.
std::vector<Point> distribute_on_curve(const Curve& curve, std::span<const double> t);

}  // namespace segwave::grid
