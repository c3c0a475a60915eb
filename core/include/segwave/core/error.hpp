#pragma once
/// Error handling for segwave.
///
/// Two kinds of checks, as in deal.II's AssertThrow / Assert:
///  - SEGWAVE_REQUIRE(cond, message): always on, for user input and numerical
///    failures; throws segwave::Error with the message (which should carry the values).
///  - SEGWAVE_ASSERT(cond): debug-only internal invariant.
/// InputError carries a list of problems so that a whole input can be checked
/// before anything fails (OpenFOAM's blockMesh style).
#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace segwave {

/// Base error; what() is a complete, user-facing message.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Several problems with one input, all found before failing.
class InputError : public Error {
 public:
  InputError(std::string source, std::vector<std::string> problems)
      : Error(format(source, problems)), source_(std::move(source)), problems_(std::move(problems)) {}
  const std::vector<std::string>& problems() const { return problems_; }
  const std::string& source() const { return source_; }

 private:
  static std::string format(const std::string& source, const std::vector<std::string>& problems) {
    std::ostringstream out;
    out << (source.empty() ? std::string("input") : source) << ": " << problems.size()
        << (problems.size() == 1 ? " problem" : " problems");
    for (const auto& p : problems) out << "\n  - " << p;
    return out.str();
  }
  std::string source_;
  std::vector<std::string> problems_;
};

/// Numerical failure (divergence, folded cells, non-finite values).
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace segwave

#define SEGWAVE_REQUIRE(cond, message)                    \
  do {                                                    \
    if (!(cond)) {                                        \
      std::ostringstream segwave_msg_;                    \
      segwave_msg_ << message;                            \
      throw ::segwave::Error(segwave_msg_.str());         \
    }                                                     \
  } while (false)

#define SEGWAVE_ASSERT(cond) assert(cond)
