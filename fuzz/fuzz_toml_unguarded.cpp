// toml++ 3.3 without the strict reader's guard, on arbitrary bytes: shows what the guard
// is for (this target finds undefined behaviour and failed assertions in seconds; see
// docs/reliability.md). Not one of the readers segwave uses.
#include <cstdint>

#include <toml++/toml.h>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const toml::table t = toml::parse(fuzz::text(data, size), std::string_view("fuzz.toml"));
  } catch (const toml::parse_error&) {
  }
  return 0;
}
