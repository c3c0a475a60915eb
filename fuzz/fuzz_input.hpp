#pragma once
// What the fuzz targets share: the input as text, written to a file for the readers that
// take a path, and the limits that keep one input's work small.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Replaces the file's content with the input.
inline void write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                               static_cast<std::streamsize>(size));
}

/// The input written to a file of this process (the readers under test open a path).
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const char* name) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("segwave_fuzz_" + std::to_string(::getpid()) + "_" + name);
  write_file(file, data, size);
  return file;
}

/// A memory limit well below libFuzzer's 2 GB, so that the size checks (not the
/// allocator) stop large grids.
inline void limit_memory() { ::setenv("SEGWAVE_MEMORY_LIMIT", "256M", 1); }

}  // namespace fuzz
