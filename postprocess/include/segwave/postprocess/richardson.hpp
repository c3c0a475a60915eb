#pragma once
/// Richardson extrapolation and Roache's grid convergence index (GCI) of a quantity computed
/// on three levels refined by a constant ratio (coarse f1, medium f2, fine f3).
namespace segwave::postprocess {

struct Richardson {
  bool converging = false;  ///< (f1 - f2) / (f2 - f3) > 1: monotone and shrinking differences
  double order = 0.0;       ///< observed p = ln((f1 - f2) / (f2 - f3)) / ln r (converging only;
                            ///< otherwise the formal order given)
  double extrapolated = 0.0;  ///< f3 + (f3 - f2) / (r^p - 1) (converging); f3 otherwise
  double error_bar = 0.0;     ///< fine-level GCI, absolute: Fs |f3 - f2| / (r^p - 1), Fs = 1.25
                              ///< (converging) or 3 with the formal order (otherwise)
};

/// ratio > 1. Levels that agree to the last bit give order = formal order, error_bar = 0.
Richardson richardson(double coarse, double medium, double fine, double ratio = 2.0, double formal_order = 2.0);

}  // namespace segwave::postprocess
