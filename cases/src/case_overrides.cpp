#include "case_overrides.hpp"

#include <ostream>
#include <sstream>

#include "segwave/core/atomic_file.hpp"

namespace segwave::app {
namespace fs = std::filesystem;

TomlDocument case_document(const CaseInput& input) {
  TomlDocument doc = TomlDocument::parse_file(input.file);
  for (const std::string& assignment : input.overrides) doc.set(assignment);
  return doc;
}

std::string value_source(const std::string& file, const toml::node* n) {
  if (n && n->source().path && *n->source().path == "--set") return "--set";
  if (n && n->source().begin.line > 0) return file + ":" + std::to_string(n->source().begin.line);
  return file;
}

std::string effective_case_text(const CaseInput& input) {
  toml::table t = case_document(input).table();  // a copy: its paths are rewritten
  const fs::path folder = fs::absolute(input.file).parent_path();
  // The keys that name files relative to the case's folder (docs/flow.md, docs/free_surface.md).
  const std::pair<const char*, const char*> file_keys[] = {{"grid", "file"}, {"grid", "input"}, {"reference", "data"}};
  for (const auto& [table, key] : file_keys)
    if (toml::table* sub = t[table].as_table())
      if (auto* value = sub->get_as<std::string>(key); value && fs::path(value->get()).is_relative())
        *value = (folder / value->get()).lexically_normal().string();
  std::ostringstream s;
  s << "# The effective case: " << fs::absolute(input.file).lexically_normal().string();
  for (const std::string& o : input.overrides) s << "\n#   --set " << o;
  s << "\n# (files named in it made absolute)\n\n" << t << "\n";
  return s.str();
}

void record_effective_case(const CaseInput& input, const fs::path& dir, std::ostream& out) {
  const std::string text = effective_case_text(input);
  fs::create_directories(dir);
  write_file_atomically(dir / "case.toml", [&](std::ostream& f) { f << text; });
  if (input.overrides.empty()) {
    out << "case " << input.file.string() << " (no overrides), copied to " << (dir / "case.toml").string() << "\n";
    return;
  }
  out << "effective case (" << (dir / "case.toml").string() << "):\n";
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
}

}  // namespace segwave::app
