#pragma once
/// A case file and the command line's overrides of its keys (`--set key=value`).
///
/// An override is one TOML assignment with a dotted key, "free_surface.speed=0.9" or
/// 'grid.input="fine.toml"' (strings quoted as in TOML); it replaces the key's value or adds
/// the key, creating missing tables (TomlDocument::set). The case's reader then checks the
/// result exactly as it checks the file, so an override is held to the same rules: a wrong
/// type, a value out of range or an unknown key is an error naming the key and the value.
///
/// The effective case is what the reader sees. It is echoed and written to the output
/// directory as case.toml, with the files it names (grid.file, grid.input, reference.data)
/// made absolute, so that `segwave run DIR/case.toml` repeats the run from its output alone.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "toml_input.hpp"

namespace segwave::app {

struct CaseInput {
  std::filesystem::path file;          ///< the case file; paths in it are relative to its folder
  std::vector<std::string> overrides;  ///< "dotted.key=value", applied in order
};

/// The case file (through the strict reader's text guard) with the overrides applied; its
/// table() is what the case's reader walks. (A copy of a toml::table loses the values'
/// source lines, so readers keep the document.) Throws InputError naming the file (and
/// line) if it is not TOML, and "--set" with the assignment if an override is not TOML or
/// crosses a value that is not a table.
TomlDocument case_document(const CaseInput& input);

/// Where a value of case_document's table came from, for messages: "file:line", or "--set" for a
/// value an override gave.
std::string value_source(const std::string& file, const toml::node* n);

/// The effective case as TOML text: a comment naming the case file and the overrides, then
/// the table with its file paths made absolute.
std::string effective_case_text(const CaseInput& input);

/// Writes effective_case_text to dir/case.toml (atomically, creating dir) and echoes it to
/// `out` ("effective case (dir/case.toml):" and the text indented) when there are overrides,
/// or a one-line note when the case is the file as it is.
void record_effective_case(const CaseInput& input, const std::filesystem::path& dir, std::ostream& out);

}  // namespace segwave::app
