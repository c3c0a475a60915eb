#include "segwave/core/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "segwave/core/error.hpp"

namespace segwave {

MemoryLimit memory_limit() {
  if (const char* env = std::getenv("SEGWAVE_MEMORY_LIMIT"); env && *env) {
    const std::string text(env);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(env, &end);
    double scale = 1;
    if (end && *end) {
      switch (std::toupper(static_cast<unsigned char>(*end))) {
        case 'K': scale = 0x1p10; break;
        case 'M': scale = 0x1p20; break;
        case 'G': scale = 0x1p30; break;
        case 'T': scale = 0x1p40; break;
        default: scale = 0;
      }
      ++end;
      if (*end == 'i' || *end == 'I') ++end;
      if (*end == 'B' || *end == 'b') ++end;
    }
    const double bytes = v * scale;
    if (errno != 0 || scale == 0 || (end && *end) || !(bytes >= 1) || bytes > 0x1p62)
      throw InputError("SEGWAVE_MEMORY_LIMIT",
                       {"SEGWAVE_MEMORY_LIMIT = '" + text + "' is not a size (bytes, or a number with K, M, G or T)"});
    return {static_cast<std::int64_t>(bytes), "SEGWAVE_MEMORY_LIMIT"};
  }
  MemoryLimit limit{std::numeric_limits<std::int64_t>::max(), "physical memory"};
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) limit.bytes = static_cast<std::int64_t>(pages) * page;
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
      static_cast<std::int64_t>(as.rlim_cur) < limit.bytes)
    limit = {static_cast<std::int64_t>(as.rlim_cur), "the address-space limit (ulimit -v)"};
  return limit;
}

std::string bytes_text(std::int64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024 && u < 6) {
    v /= 1024;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 || v >= 100 ? "%.0f %s" : "%.1f %s", v, units[u]);
  return buf;
}

}  // namespace segwave
