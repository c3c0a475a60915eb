#pragma once
/// How much memory a run may use, and byte counts as people read them.
#include <cstdint>
#include <string>

namespace segwave {

/// The memory a run may use, in bytes, and where the figure comes from.
struct MemoryLimit {
  std::int64_t bytes = 0;
  std::string source;  ///< "physical memory", "SEGWAVE_MEMORY_LIMIT", "the address-space limit (ulimit -v)"
};

/// The environment variable SEGWAVE_MEMORY_LIMIT if set (bytes, or with a suffix K, M, G
/// or T: powers of 1024), else the smaller of the physical memory and the address-space
/// limit (RLIMIT_AS). Throws InputError if SEGWAVE_MEMORY_LIMIT is not such a size.
MemoryLimit memory_limit();

/// "1.5 GiB", "640 MiB", "12 KiB", "100 B".
std::string bytes_text(std::int64_t bytes);

}  // namespace segwave
