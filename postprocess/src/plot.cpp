#include "segwave/postprocess/plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace segwave::postprocess {
namespace {

std::string quote(const std::string& s) {
  std::ostringstream q;
  q << '\'';
  for (char c : s) {
    if (c == '\'') q << "'\\''";
    else q << c;
  }
  q << '\'';
  return q.str();
}

bool imports_matplotlib(const std::string& python) {
  std::ostringstream cmd_text;
  cmd_text << quote(python) << " -c 'import matplotlib' >/dev/null 2>&1";
  const std::string cmd = cmd_text.str();
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

std::optional<std::string> find_matplotlib_python(std::string* why) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SEGWAVE_PYTHON"); env != nullptr && *env != '\0') candidates.emplace_back(env);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  std::ostringstream tried;
  for (const auto& c : candidates) {
    if (imports_matplotlib(c)) return c;
    tried << (tried.tellp() > 0 ? ", " : "") << c;
  }
  if (why != nullptr) {
    std::ostringstream w;
    w << "no Python interpreter with matplotlib found (tried " << tried.str() << "; set SEGWAVE_PYTHON)";
    *why = w.str();
  }
  return std::nullopt;
}

std::optional<std::filesystem::path> find_script(const std::string& script) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SEGWAVE_SCRIPTS_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  // This file is postprocess/src/plot.cpp of the source tree: its scripts are ../scripts.
  dirs.push_back(fs::path(__FILE__).parent_path().parent_path() / "scripts");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      dirs.push_back(p / "postprocess" / "scripts");
  for (const auto& d : dirs)
    if (fs::exists(d / script, ec)) return d / script;
  return std::nullopt;
}

PlotResult run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  PlotResult r;
  std::string why;
  const auto python = find_matplotlib_python(&why);
  if (!python) {
    r.message = std::string("picture skipped: ").append(why);
    return r;
  }
  const auto path = find_script(script);
  if (!path) {
    std::ostringstream m;
    m << "picture skipped: script " << script << " not found (set SEGWAVE_SCRIPTS_DIR)";
    r.message = m.str();
    return r;
  }
  std::ostringstream cmd;
  cmd << quote(*python) << ' ' << quote(path->string());
  for (const auto& a : args) cmd << ' ' << quote(a);
  cmd << " 2>&1";
  // Capture the script's output: it becomes part of the message on failure.
  std::string output;
  int status = -1;
  if (FILE* pipe = ::popen(cmd.str().c_str(), "r"); pipe != nullptr) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
    status = ::pclose(pipe);
  }
  r.made = status == 0;
  std::ostringstream m;
  if (r.made) m << "picture made with " << *python << ' ' << path->string();
  else m << "picture failed: " << path->string() << " returned status " << status << ":\n" << output;
  r.message = m.str();
  return r;
}

}  // namespace segwave::postprocess
