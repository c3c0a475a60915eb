#pragma once
/// A shared library loaded with dlopen when it is first needed, so that a process which
/// never needs it does not load it and its dependencies at start (the dynamic loader's
/// relocations of a library such as OpenBLAS cost milliseconds in every process start).
/// The library stays loaded until the process exits.
#include <string>

namespace segwave {

class SharedLibrary {
 public:
  /// Loads `file` (a soname, found where the dynamic loader finds libraries, or a path);
  /// `purpose` says what needs it. Throws segwave::Error naming the file, the purpose and
  /// the loader's message when it cannot be loaded.
  SharedLibrary(std::string file, std::string purpose);

  /// The function `name` of the library as a pointer of type F (declare F from the
  /// library's header, `decltype(&name)`, so that the types are the header's). Throws
  /// segwave::Error when the library has no such symbol.
  template <class F>
  F function(const char* name) const {
    return reinterpret_cast<F>(address(name));
  }

 private:
  void* address(const char* name) const;
  void* handle_ = nullptr;  ///< never closed
  std::string file_, purpose_;
};

}  // namespace segwave

/// The function `name` (an identifier declared by the library's header) of SharedLibrary
/// `library`, with the header's type: SEGWAVE_LIBRARY_FUNCTION(umfpack, umfpack_di_solve).
#define SEGWAVE_LIBRARY_FUNCTION(library, name) (library).function<decltype(&name)>(#name)
