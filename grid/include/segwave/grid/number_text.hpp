#pragma once
/// Fast text of numbers for the ASCII grid files: the same characters as an std::ostream
/// with precision(17) and the default float field writes (printf's %.17g, which reads
/// back to the same double), by std::to_chars instead of the stream's locale machinery
/// (about 8 times fewer instructions per value).
#include <charconv>
#include <string>

namespace segwave::grid {

/// Appends the %.17g text of v to text.
inline void append_number(std::string& text, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  text.append(buf, r.ptr);
}

/// Appends the decimal text of n to text.
inline void append_number(std::string& text, long n) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, n);
  text.append(buf, r.ptr);
}

}  // namespace segwave::grid
