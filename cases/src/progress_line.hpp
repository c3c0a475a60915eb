#pragma once
/// A one-line progress display for long commands: the text is redrawn in place ('\r') on
/// the display stream (stderr), at most once per interval and only after the work has run
/// for a delay, so that short runs print nothing. A log written to another stream through
/// log() erases the display before each of its lines and redraws it after, so a convergence
/// record on stdout and the display on stderr can share one terminal.
#include <chrono>
#include <memory>
#include <ostream>
#include <string>

namespace segwave::app {

class ProgressLine {
 public:
  /// Shows nothing before `delay_seconds`; redraws at most every `interval_seconds`.
  explicit ProgressLine(std::ostream& display, double delay_seconds = 1.0, double interval_seconds = 1.0);
  ~ProgressLine();  ///< finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Offers the current text; drawn when the delay and the interval have passed, or at once
  /// with `force` when something was drawn before (the final state).
  void update(const std::string& text, bool force = false);
  /// Ends the display with a newline if anything was drawn.
  void finish();
  /// A stream that writes to `out`, erasing the display before each line and redrawing it
  /// after. Valid while this object lives; one per ProgressLine.
  std::ostream& log(std::ostream& out);

 private:
  class Passthrough;
  void erase();
  void redraw();

  std::ostream& display_;
  std::chrono::steady_clock::time_point start_, last_;
  double delay_, interval_;
  std::string text_;
  bool drawn_ = false;    // something was drawn since the start
  bool visible_ = false;  // the text is on the display's current line
  std::unique_ptr<Passthrough> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

}  // namespace segwave::app
