#include "segwave/postprocess/richardson.hpp"

#include <cmath>

#include "segwave/core/error.hpp"

namespace segwave::postprocess {

Richardson richardson(double coarse, double medium, double fine, double ratio, double formal_order) {
  SEGWAVE_REQUIRE(ratio > 1.0, "richardson: refinement ratio " << ratio << " (need > 1)");
  SEGWAVE_REQUIRE(formal_order > 0.0, "richardson: formal order " << formal_order << " (need > 0)");
  SEGWAVE_REQUIRE(std::isfinite(coarse) && std::isfinite(medium) && std::isfinite(fine),
                  "richardson: non-finite level values " << coarse << ", " << medium << ", " << fine);
  Richardson r;
  r.extrapolated = fine;
  r.order = formal_order;
  const double d_fine = fine - medium, d_coarse = medium - coarse;
  if (d_fine == 0.0) return r;  // converged to rounding
  const double q = d_coarse / d_fine;
  if (q > 1.0) {
    r.converging = true;
    r.order = std::log(q) / std::log(ratio);
    const double denominator = std::pow(ratio, r.order) - 1.0;
    r.extrapolated = fine + d_fine / denominator;
    r.error_bar = 1.25 * std::abs(d_fine) / denominator;
  } else {
    r.error_bar = 3.0 * std::abs(d_fine) / (std::pow(ratio, formal_order) - 1.0);
  }
  return r;
}

}  // namespace segwave::postprocess
