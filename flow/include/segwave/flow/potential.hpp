#pragma once
/// A potential on a linked grid with wake cuts: the value type every flow and coupling
/// function takes and returns instead of a loose (phi, jumps) pair.
#include <vector>

namespace segwave::flow {

/// phi at every global point (at a cut point the A-side value) and, per cut of the
/// LaplaceSolver, the jump phi_B - phi_A at each of its points (the cut's normal order).
/// Empty jumps (or an empty inner vector) mean no jump.
struct Potential {
  std::vector<double> phi;
  std::vector<std::vector<double>> jumps;
};

}  // namespace segwave::flow
