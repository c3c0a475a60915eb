#include "segwave/coupling/checkpoint.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <sstream>
#include <string_view>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"

namespace segwave::coupling {
namespace {

bool is_name(std::string_view s, bool dash) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || (dash && c == '-')))
      return false;
  return true;
}

// The lines of a checkpoint, read one at a time with their numbers; every problem is an
// InputError naming file:line.
class Lines {
 public:
  Lines(std::string text, std::string source) : text_(std::move(text)), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_, {source_ + ":" + std::to_string(line_) + ": " + message});
  }

  // The next line split at spaces; `expected` tokens, or fail naming `what`.
  const std::vector<std::string_view>& next(std::size_t expected, const char* what) {
    if (pos_ >= text_.size()) {
      ++line_;
      fail(std::string("the file ends where ") + what + " should be");
    }
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view line(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    tokens_.clear();
    for (std::size_t a = 0; a < line.size();) {
      if (line[a] == ' ') {
        ++a;
        continue;
      }
      const std::size_t b = std::min(line.find(' ', a), line.size());
      tokens_.push_back(line.substr(a, b - a));
      a = b;
    }
    if (tokens_.size() != expected)
      fail(std::string("expected ") + what + " (" + std::to_string(expected) + " values), found '" +
           std::string(line.substr(0, 80)) + "'");
    return tokens_;
  }

  // A line "<keyword> <count>": a count the rest of the file can hold (one line of at
  // least two characters per item).
  std::size_t count(const char* keyword) {
    const auto& t = next(2, keyword);
    if (t[0] != keyword) fail(std::string("expected '") + keyword + " <count>', found '" + std::string(t[0]) + "'");
    return count_of(t[1], keyword);
  }

  std::size_t count_of(std::string_view token, const char* what) {
    const std::int64_t n = integer(token, what);
    const auto left = static_cast<std::int64_t>((text_.size() - std::min(pos_, text_.size())) / 2);
    if (n < 0 || n > left)
      fail(std::string(what) + " count " + std::to_string(n) + ": must be from 0 to " + std::to_string(left) +
           " (what the rest of the file can hold)");
    return static_cast<std::size_t>(n);
  }

  std::int64_t integer(std::string_view token, const char* what) const {
    const std::string s(token);
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
      fail(std::string(what) + " = '" + s.substr(0, 40) + "': expected an integer (64-bit)");
    return v;
  }

  double real(std::string_view token, const char* what) const {
    const std::string s(token);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') fail(std::string(what) + " = '" + s.substr(0, 40) + "': expected a number");
    if (!std::isfinite(v)) fail(std::string(what) + " = " + s.substr(0, 40) + ": must be finite");
    return v;
  }

  void keyword(std::string_view token, const char* expected) const {
    if (token != expected) fail(std::string("expected '") + expected + "', found '" + std::string(token.substr(0, 40)) + "'");
  }

  // The next `n` lines of one real each.
  std::vector<double> reals(std::size_t n, const char* what) {
    std::vector<double> v;
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(real(next(1, what)[0], what));
    return v;
  }

  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
};

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  const FreeSurfaceState& s = c.state;
  SEGWAVE_REQUIRE(c.case_id.empty() || is_name(c.case_id, true), "checkpoint: case id '" << c.case_id << "'");
  SEGWAVE_REQUIRE(s.eta.size() == s.x.size() && s.phi_s.size() == s.x.size() && c.grid.x.size() == c.grid.y.size(),
                  "checkpoint: inconsistent sizes");
  // A later run starts from this file: durable, and either complete or the previous one.
  write_file_atomically(
      file,
      [&](std::ostream& out) {
        out << std::hexfloat;
        out << "segwave-checkpoint 2\ncase " << (c.case_id.empty() ? "-" : c.case_id) << "\ntime " << s.time
            << " step " << s.step << " circulation " << s.circulation << '\n';
        out << "stations " << s.x.size() << '\n';
        for (std::size_t j = 0; j < s.x.size(); ++j) out << s.x[j] << ' ' << s.eta[j] << ' ' << s.phi_s[j] << '\n';
        out << "wake " << s.wake_jump.size() << '\n';
        for (double v : s.wake_jump) out << v << '\n';
        out << "grid " << c.grid.x.size() << '\n';
        for (std::size_t k = 0; k < c.grid.x.size(); ++k) out << c.grid.x[k] << ' ' << c.grid.y[k] << '\n';
        out << "pressure " << c.pressure.size() << '\n';
        for (const auto& p : c.pressure) {
          out << "sample " << p.time << ' ' << p.phi.size() << '\n';
          for (double v : p.phi) out << v << '\n';
        }
        out << "series " << c.series.size() << '\n';
        for (const auto& [name, values] : c.series) {
          SEGWAVE_REQUIRE(is_name(name, false), "checkpoint: series name '" << name << "'");
          out << name << ' ' << values.size() << '\n';
          for (double v : values) out << v << '\n';
        }
        out << "end\n";
      },
      Durability::Durable);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  Lines in(read_input_file(file, "checkpoint"), file.string());
  Checkpoint c;
  const auto& magic = in.next(2, "the header 'segwave-checkpoint 2'");
  if (magic[0] != "segwave-checkpoint") in.fail("not a segwave checkpoint (the first line is not 'segwave-checkpoint 2')");
  if (magic[1] != "2") in.fail("checkpoint format " + std::string(magic[1].substr(0, 20)) + ": this program reads format 2");
  {
    const auto& t = in.next(2, "'case <id>'");
    in.keyword(t[0], "case");
    if (t[1] != "-") {
      if (!is_name(t[1], true)) in.fail("case id '" + std::string(t[1].substr(0, 40)) + "': letters, digits, - and _");
      c.case_id = std::string(t[1]);
    }
  }
  FreeSurfaceState& s = c.state;
  {
    const auto& t = in.next(6, "'time <t> step <n> circulation <Gamma>'");
    in.keyword(t[0], "time");
    in.keyword(t[2], "step");
    in.keyword(t[4], "circulation");
    s.time = in.real(t[1], "time");
    const std::int64_t step = in.integer(t[3], "step");
    s.circulation = in.real(t[5], "circulation");
    if (s.time < 0) in.fail("time = " + std::to_string(s.time) + ": must be >= 0");
    if (step < 0 || step > std::numeric_limits<long>::max()) in.fail("step = " + std::to_string(step) + ": must be >= 0");
    s.step = static_cast<long>(step);
  }
  const std::size_t n = in.count("stations");
  s.x.reserve(n), s.eta.reserve(n), s.phi_s.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto& t = in.next(3, "a station 'x eta phi_s'");
    s.x.push_back(in.real(t[0], "x"));
    s.eta.push_back(in.real(t[1], "eta"));
    s.phi_s.push_back(in.real(t[2], "phi_s"));
    if (j > 0 && !(s.x[j] > s.x[j - 1])) in.fail("x = " + std::to_string(s.x[j]) + ": the stations must increase");
  }
  s.wake_jump = in.reals(in.count("wake"), "wake jump");
  const std::size_t p = in.count("grid");
  c.grid.x.reserve(p), c.grid.y.reserve(p);
  for (std::size_t k = 0; k < p; ++k) {
    const auto& t = in.next(2, "a grid point 'x y'");
    c.grid.x.push_back(in.real(t[0], "grid x"));
    c.grid.y.push_back(in.real(t[1], "grid y"));
  }
  const std::size_t k = in.count("pressure");
  if (k > 2) in.fail("pressure count " + std::to_string(k) + ": the history holds at most 2 samples");
  for (std::size_t a = 0; a < k; ++a) {
    const auto& t = in.next(3, "'sample <time> <count>'");
    in.keyword(t[0], "sample");
    PressureForces::Sample sample;
    sample.time = in.real(t[1], "sample time");
    const std::size_t m = in.count_of(t[2], "sample");
    sample.phi = in.reals(m, "body potential");
    c.pressure.push_back(std::move(sample));
  }
  const std::size_t n_series = in.count("series");
  for (std::size_t a = 0; a < n_series; ++a) {
    const auto& t = in.next(2, "'<name> <count>'");
    if (!is_name(t[0], false)) in.fail("series name '" + std::string(t[0].substr(0, 40)) + "': letters, digits and _");
    std::string name(t[0]);
    if (c.series.count(name)) in.fail("series " + name + " is given twice");
    const std::size_t m = in.count_of(t[1], "series");
    c.series[name] = in.reals(m, "series value");
  }
  in.keyword(in.next(1, "'end'")[0], "end");
  if (!in.at_end()) in.fail("text after 'end'");
  return c;
}

}  // namespace segwave::coupling
