// The free-surface checkpoint reader (coupling::read_checkpoint) on arbitrary bytes.
#include <cstdint>

#include "fuzz_input.hpp"
#include "segwave/core/error.hpp"
#include "segwave/coupling/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    segwave::coupling::read_checkpoint(fuzz::as_file(data, size, "checkpoint.txt"));
  } catch (const segwave::Error&) {
  }
  return 0;
}
