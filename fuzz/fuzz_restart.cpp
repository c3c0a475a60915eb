// The restart-file reader on arbitrary bytes, then the warm start it feeds (the mesh
// blocks laid onto the linking of the stored grid).
#include <cstdint>

#include "fuzz_input.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/restart.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::limit_memory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const segwave::grid::RestartState st = segwave::grid::read_restart(fuzz::as_file(data, size, "restart.sgw"));
    const auto linking = segwave::grid::Linking::build(st.spec);
    segwave::grid::Coordinates xy = segwave::grid::initial_coordinates(st.spec, linking);
    segwave::grid::coordinates_from_blocks(linking, st.blocks, xy);
  } catch (const segwave::Error&) {
  }
  return 0;
}
