// The strict TOML reader on arbitrary bytes: the guard and toml++ behind it, then the
// getters through the TOML grid reader (parse_grid_toml reads every kind of value).
#include <cstdint>

#include "fuzz_input.hpp"
#include "grid_input.hpp"
#include "segwave/core/error.hpp"
#include "toml_input.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::limit_memory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::text(data, size);
  try {
    segwave::app::parse_grid_toml(text, "fuzz.toml");
  } catch (const segwave::Error&) {
  }
  try {  // the same text as an override (--set)
    segwave::app::TomlDocument doc = segwave::app::TomlDocument::parse("[a]\nb = 1\n", "base.toml");
    doc.set(text);
    doc.finish();
  } catch (const segwave::Error&) {
  }
  return 0;
}
