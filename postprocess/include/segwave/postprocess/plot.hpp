#pragma once
/// PNG pictures through the project's matplotlib scripts (postprocess/scripts/*.py).
///
/// The C++ side never links a plotting library: it writes data files and runs a script with a
/// Python interpreter that can import matplotlib. If none is found the picture is skipped with a
/// message (never an exception), so a missing matplotlib does not fail a run.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace segwave::postprocess {

/// A python3 that imports matplotlib: $SEGWAVE_PYTHON if set, then /usr/bin/python3, then
/// python3 on PATH. std::nullopt if none works; `why` (if given) then says what was tried.
std::optional<std::string> find_matplotlib_python(std::string* why = nullptr);

/// The scripts directory: $SEGWAVE_SCRIPTS_DIR if set, else postprocess/scripts of the source tree
/// this library was compiled from, else the first `postprocess/scripts` found walking up from the
/// running executable. std::nullopt if none contains `script`.
std::optional<std::filesystem::path> find_script(const std::string& script);

struct PlotResult {
  bool made = false;    ///< true if the script ran and returned 0
  std::string message;  ///< what happened (for the user), always set
};

/// Runs `python script args...` (arguments are shell-quoted). Never throws.
PlotResult run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace segwave::postprocess
