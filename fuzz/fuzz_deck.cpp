// The INMESH deck reader on arbitrary bytes: parse, validate, and link the grids that are
// valid (the linking is where sizes and topology meet the allocation).
#include <cstdint>

#include "fuzz_input.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::limit_memory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const segwave::grid::Deck deck = segwave::grid::parse_deck(fuzz::text(data, size), "fuzz.inp");
    if (!deck.restart && segwave::grid::validate(deck.spec).empty()) segwave::grid::Linking::build(deck.spec);
  } catch (const segwave::Error&) {
  }
  return 0;
}
