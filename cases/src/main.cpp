#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

#include "commands.hpp"

namespace {

// The allocator tuned for a process that builds and frees large arrays (grids, sparse
// matrices, multigrid levels): blocks up to 32 MB from the heap, freed memory kept there
// for reuse instead of returned to the system and faulted in again, the heap grown in steps
// of 64 MB and those asked to be backed by transparent huge pages (where the kernel grants
// them on request; a refusal changes nothing but the speed). Page faults otherwise take a
// large share of a short run on a virtual machine.
void tune_allocator() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  void* probe = std::malloc(std::size_t{1} << 20);  // grows the heap by the top pad
  const std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::uintptr_t lo = (reinterpret_cast<std::uintptr_t>(probe) + huge - 1) & ~(huge - 1);
  const std::uintptr_t hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(huge - 1);
  if (probe && hi > lo && hi - lo <= (std::uintptr_t{128} << 20)) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  std::free(probe);
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    return segwave::app::run_segwave(args, std::cout, std::cerr);
  } catch (const std::exception& e) {  // run_segwave reports the commands' own failures
    std::cerr << "segwave: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "segwave: internal error: an unknown exception\n";
  }
  return 1;
}
