#include "progress_line.hpp"

#include <streambuf>

namespace segwave::app {

// Unbuffered: every character goes to `out` at once, lines framed by erase and redraw.
class ProgressLine::Passthrough : public std::streambuf {
 public:
  Passthrough(ProgressLine& line, std::ostream& out) : line_(line), out_(out) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (line_start_) line_.erase();
    out_.put(traits_type::to_char_type(c));
    line_start_ = traits_type::to_char_type(c) == '\n';
    if (line_start_) {
      out_.flush();
      line_.redraw();
    }
    return c;
  }
  int sync() override {
    out_.flush();
    return out_.good() ? 0 : -1;
  }

 private:
  ProgressLine& line_;
  std::ostream& out_;
  bool line_start_ = true;
};

ProgressLine::ProgressLine(std::ostream& display, double delay_seconds, double interval_seconds)
    : display_(display),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      delay_(delay_seconds),
      interval_(interval_seconds) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(const std::string& text, bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const bool due = since_start >= delay_ && (!drawn_ || since_last >= interval_);
  if (!due && !(force && drawn_)) return;
  erase();
  text_ = text;
  drawn_ = true;
  last_ = now;
  redraw();
}

void ProgressLine::finish() {
  if (visible_) display_ << '\n' << std::flush;
  visible_ = false;
  drawn_ = false;
}

std::ostream& ProgressLine::log(std::ostream& out) {
  buffer_ = std::make_unique<Passthrough>(*this, out);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
  return *stream_;
}

void ProgressLine::erase() {
  if (!visible_) return;
  display_ << '\r' << std::string(text_.size(), ' ') << '\r' << std::flush;
  visible_ = false;
}

void ProgressLine::redraw() {
  if (!drawn_ || visible_) return;
  display_ << '\r' << text_ << std::flush;
  visible_ = true;
}

}  // namespace segwave::app
