// SharedLibrary (core): a library loaded with dlopen gives the functions of its header, and a
// missing library or function is a segwave::Error naming it and what needed it.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "segwave/core/error.hpp"
#include "segwave/core/shared_library.hpp"

namespace {

std::string message_of(void (*action)()) {
  try {
    action();
  } catch (const segwave::Error& e) {
    return e.what();
  }
  return "";
}

TEST(SharedLibrary, LoadedFunctionIsTheLibrarysOwn) {
  const segwave::SharedLibrary libm("libm.so.6", "a test of SharedLibrary");
  const auto cosine = libm.function<double (*)(double)>("cos");
  for (const double x : {0.0, 0.5, 1.0, 3.0}) EXPECT_EQ(cosine(x), std::cos(x)) << x;
}

TEST(SharedLibrary, MissingLibraryOrFunctionIsAnErrorNamingIt) {
  const std::string no_library = message_of([] { segwave::SharedLibrary("libsegwave_absent.so.0", "the absent solver"); });
  EXPECT_NE(no_library.find("the absent solver needs the shared library libsegwave_absent.so.0, which cannot be loaded: "),
            std::string::npos)
      << no_library;
  EXPECT_NE(no_library.find("libsegwave_absent.so.0: cannot open shared object file"), std::string::npos) << no_library;

  const std::string no_function = message_of([] {
    const segwave::SharedLibrary libm("libm.so.6", "the cosine");
    libm.function<double (*)(double)>("segwave_no_such_function");
  });
  EXPECT_NE(no_function.find("the cosine: the shared library libm.so.6 has no function segwave_no_such_function"),
            std::string::npos)
      << no_function;
}

}  // namespace
