// Loading the MPI module of `segwave sweep` (sweep_ranks.hpp).
#include "sweep_ranks.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "segwave/core/error.hpp"

namespace segwave::app {
namespace fs = std::filesystem;

std::unique_ptr<SweepRanks> open_sweep_ranks() {
  std::vector<fs::path> places;
  if (const char* named = std::getenv("SEGWAVE_MPI_MODULE"); named != nullptr && *named != '\0') {
    places.emplace_back(named);
  } else {
    Dl_info self{};
    if (dladdr(reinterpret_cast<void*>(&open_sweep_ranks), &self) != 0 && self.dli_fname != nullptr)
      places.push_back(fs::weakly_canonical(fs::path(self.dli_fname)).parent_path() / sweep_ranks_module);
#ifdef SEGWAVE_MPI_MODULE_DIR
    const fs::path built = fs::path(SEGWAVE_MPI_MODULE_DIR) / sweep_ranks_module;
    if (places.empty() || fs::weakly_canonical(built) != places.front()) places.push_back(built);
#endif
  }
  std::ostringstream tried;
  for (const fs::path& place : places) {
    if (!fs::exists(place)) {
      tried << "\n  " << place.string() << ": no such file";
      continue;
    }
    // RTLD_GLOBAL: the plugins Open MPI loads in MPI_Init may take symbols of libmpi from the
    // global scope, as when the program is linked against it.
    void* module = dlopen(place.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (module == nullptr) {
      tried << "\n  " << dlerror();
      continue;
    }
    using Open = SweepRanks* (*)(int);
    auto open = reinterpret_cast<Open>(dlsym(module, sweep_ranks_symbol));
    if (open == nullptr) {
      tried << "\n  " << place.string() << ": no function " << sweep_ranks_symbol;
      continue;
    }
    SweepRanks* ranks = open(sweep_ranks_abi);
    if (ranks == nullptr) {
      tried << "\n  " << place.string() << ": built for another interface version (this program: "
            << sweep_ranks_abi << ")";
      continue;
    }
    return std::unique_ptr<SweepRanks>(ranks);  // the module stays loaded until exit
  }
  std::ostringstream message;
  message << "sweep under MPI: cannot load the MPI module " << sweep_ranks_module
          << " (built with the program; it links Open MPI):" << tried.str();
  throw Error(message.str());
}

}  // namespace segwave::app
