#include "segwave/core/shared_library.hpp"

#include <dlfcn.h>

#include <utility>

#include "segwave/core/error.hpp"

namespace segwave {

SharedLibrary::SharedLibrary(std::string file, std::string purpose)
    : file_(std::move(file)), purpose_(std::move(purpose)) {
  handle_ = dlopen(file_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    throw Error(purpose_ + " needs the shared library " + file_ + ", which cannot be loaded: " +
                (why ? why : "no reason given"));
  }
}

void* SharedLibrary::address(const char* name) const {
  dlerror();
  void* found = dlsym(handle_, name);
  if (found == nullptr) {
    const char* why = dlerror();
    throw Error(purpose_ + ": the shared library " + file_ + " has no function " + name + " (" +
                (why ? why : "a null symbol") + ")");
  }
  return found;
}

}  // namespace segwave
