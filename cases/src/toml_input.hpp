#pragma once
/// The strict TOML reader every TOML input of segwave goes through.
///
/// A TomlDocument is a parsed file (or string) plus the record of which keys the program
/// asked for. Values are read through TomlTable getters that check the type (an integer is
/// accepted where a real is expected, nothing else is converted: end_time = "0.5" is an
/// error), finiteness (inf and nan only where a getter allows them), ranges (64-bit
/// integers are checked before they are narrowed) and shapes (points, side references).
/// A getter that finds a problem records it and leaves the destination unchanged, so that
/// reading continues; finish() adds every key and table that no getter asked for (a typo
/// such as max_slop), with the keys that are allowed there, and throws one InputError
/// with all problems. Every problem names file:line, the dotted key and the value:
///
///   case.toml:12: free_surface.end_time = "0.5": expected a number in (0, 1e6], found a string
///   case.toml:14: free_surface.max_slop = 0.8: unknown key (allowed in [free_surface]: dt, end_time, ...)
///
/// Use:
///
///   TomlDocument doc = TomlDocument::parse_file(path);   // throws InputError if not TOML
///   TomlTable root = doc.root();
///   root.require("end_time", c.end_time, Bounds::left_open(0, 1e6));
///   root.read("courant", c.courant, Bounds::left_open(0, 1));   // optional: keeps the default
///   if (auto beach = root.table("beach")) beach->read("length", c.beach_length, Bounds::positive());
///   for (TomlTable seg : root.tables("segment")) seg.require("il", il, IntBounds::at_least(3));
///   doc.finish();                                         // throws InputError with every problem
///
/// Before toml++ sees any text, a guard checks it (check_toml_text): strict UTF-8,
/// non-ASCII characters only inside strings and comments (and none in a value that is not a
/// string, up to its terminator: toml++ reads "3\"..." to the next whitespace, ',', ']',
/// '}' or '#' as one value), table headers that start with a name, at most 16 levels of nested arrays/inline tables and 16 dotted-key parts, and at
/// most 64 MiB. toml++ 3.3 reaches undefined behaviour or a failed assertion on some inputs
/// outside these rules (non-ASCII bytes where it looks for whitespace, "[&", "[+", a
/// non-ASCII character after a line-ending backslash); the fuzz target toml_input runs
/// the parser behind this guard under the sanitizers.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace toml {
inline namespace v3 {
class node;
class table;
}  // namespace v3
}  // namespace toml

namespace segwave::app {

/// An interval for real values, printed as in mathematics: "(0, 1e6]". An infinite end is
/// open. Non-finite values (inf, nan) are rejected unless allow_nonfinite.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  bool allow_nonfinite = false;

  static Bounds any() { return {}; }                                                ///< any finite number
  static Bounds positive() { return {0.0, Bounds{}.hi, true, true}; }               ///< (0, inf)
  static Bounds non_negative() { return {0.0, Bounds{}.hi, false, true}; }          ///< [0, inf)
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }     ///< [lo, hi]
  static Bounds open(double lo, double hi) { return {lo, hi, true, true}; }         ///< (lo, hi)
  static Bounds left_open(double lo, double hi) { return {lo, hi, true, false}; }   ///< (lo, hi]
  static Bounds right_open(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)
  /// The same bounds, and inf/nan accepted as well.
  Bounds nonfinite_allowed() const {
    Bounds b = *this;
    b.allow_nonfinite = true;
    return b;
  }
  bool contains(double v) const;
  /// "in (0, 1e6]", "> 0", ">= 0", "< 1" or "" (any finite number).
  std::string text() const;
};

/// A closed interval for integers. The getter's destination type narrows it further
/// (an int destination never accepts more than INT_MAX).
struct IntBounds {
  std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  std::int64_t hi = std::numeric_limits<std::int64_t>::max();

  static IntBounds any() { return {}; }
  static IntBounds at_least(std::int64_t lo) { return {lo, IntBounds{}.hi}; }
  static IntBounds closed(std::int64_t lo, std::int64_t hi) { return {lo, hi}; }
  bool contains(std::int64_t v) const { return v >= lo && v <= hi; }
  /// "in [3, 100000]", ">= 3" or "".
  std::string text() const;
};

/// The text guard run before toml++ parses anything (see the file comment). Returns the
/// problems ("source:line: ..."); empty if toml++ may parse the text.
std::vector<std::string> check_toml_text(std::string_view text, const std::string& source);

/// True if every check passed. Use it with getters so that all of them run (a braced list
/// is evaluated in order, without short-circuit) and every problem is reported:
/// all_passed({t.require("from", a), t.require("to", b)}).
inline bool all_passed(std::initializer_list<bool> checks) {
  for (bool ok : checks)
    if (!ok) return false;
  return true;
}

class TomlDocument;

/// The roles a case can name sides by, in this order in messages.
inline constexpr std::array<std::string_view, 6> side_role_names{"free_surface", "body",    "wake",
                                                                 "inflow",       "outflow", "bottom"};

/// The sides of a case's grid by role (the names of side_role_names): the roles the grid
/// knows, each with its sides in order (0-based segments), and where they come from for
/// messages ("[body_grid]", "[grid.roles]"; "" when the grid names none).
struct SideRoles {
  std::map<std::string, std::vector<grid::SideRef>, std::less<>> sides;
  std::string origin;
  /// The roles with sides, comma-separated in side_role_names order ("" if none).
  std::string known() const;
};

/// One table of a TomlDocument (a [table], an element of [[tables]] or an inline table).
/// A light handle: valid while its document lives.
class TomlTable {
 public:
  /// Dotted name for messages: "free_surface", "segment[2].east" (array elements 1-based);
  /// "" for the root.
  const std::string& path() const { return path_; }
  /// Line of the table in its file (0 if not known).
  int line() const;

  /// Whether the key is present (does not count as reading it).
  bool has(std::string_view key) const;
  /// The keys of this table, sorted (does not count as reading them).
  std::vector<std::string> keys() const;
  /// Marks a key as read by another reader of the same file (a table some other part of
  /// the program reads): finish() does not report it.
  void allow(std::string_view key) { get(key); }

  // Optional keys: an absent key leaves `value` unchanged (its default) and returns false;
  // a present key is checked and returns true if it was stored. Every read key is allowed.
  bool read(std::string_view key, double& value, Bounds bounds = Bounds::any());
  bool read(std::string_view key, int& value, IntBounds bounds = IntBounds::any());
  bool read(std::string_view key, long& value, IntBounds bounds = IntBounds::any());
  bool read(std::string_view key, long long& value, IntBounds bounds = IntBounds::any());
  bool read(std::string_view key, bool& value);
  bool read(std::string_view key, std::string& value);
  /// A string that must be one of `choices` (the message lists them).
  bool read(std::string_view key, std::string& value, std::initializer_list<std::string_view> choices);
  /// [x, y], each component within bounds.
  bool read(std::string_view key, grid::Point& value, Bounds bounds = Bounds::any());
  /// An array of numbers, each within bounds.
  bool read(std::string_view key, std::vector<double>& values, Bounds bounds = Bounds::any());
  /// An array of [x, y] points.
  bool read(std::string_view key, std::vector<grid::Point>& values, Bounds bounds = Bounds::any());
  /// An array of strings.
  bool read(std::string_view key, std::vector<std::string>& values);
  /// An array of plain values (finite numbers, strings, booleans), each as TOML text
  /// ("0.5", "3", "\"fine.inp\"", "true"): values handed on as they were written.
  bool read_values(std::string_view key, std::vector<std::string>& values);
  /// A side: "east", "north", "west", "south" (any case) or its INMESH number 1..4.
  bool read(std::string_view key, grid::Side& value);
  /// A side reference [segment, "side"] with a 1-based segment (1..n_segments when
  /// n_segments > 0), converted to the 0-based grid::SideRef.
  bool read(std::string_view key, grid::SideRef& value, int n_segments = 0);
  /// An array of side references [[segment, "side"], ...].
  bool read(std::string_view key, std::vector<grid::SideRef>& values, int n_segments = 0);
  /// A side list that may name sides by role: one role name ("free_surface"), or an array
  /// whose elements are [segment, "side"] pairs or role names; a role name stands for the
  /// sides roles.sides holds for it, in order. A name not in side_role_names, or a role the
  /// grid has no sides of, is a problem that lists what is allowed.
  bool read(std::string_view key, std::vector<grid::SideRef>& values, int n_segments, const SideRoles& roles);

  /// Required keys: as read(), and an absent key is a problem.
  template <class T, class... Args>
  bool require(std::string_view key, T& value, Args&&... args) {
    if (!has(key)) {
      missing(key);
      return false;
    }
    return read(key, value, std::forward<Args>(args)...);
  }
  bool require(std::string_view key, std::string& value, std::initializer_list<std::string_view> choices) {
    if (!has(key)) {
      missing(key);
      return false;
    }
    return read(key, value, choices);
  }

  /// A sub-table [path.key] or key = { ... }; nullopt (and a problem if `required`) when
  /// absent, and a problem if the key holds something else.
  std::optional<TomlTable> table(std::string_view key, bool required = false);
  /// The tables of [[path.key]] (or key = [{...}, ...]); empty when absent.
  std::vector<TomlTable> tables(std::string_view key);

  /// Allows keys without reading them: for a table whose other values cannot be checked
  /// (its `type` is wrong), so that they are not reported as unknown as well.
  void skip(std::initializer_list<std::string_view> keys);

  /// Records a problem about a key of this table ("file:line: path.key = value: message");
  /// for checks that involve several values. The key counts as allowed.
  void problem(std::string_view key, const std::string& message);
  /// Records a problem about the table itself ("file:line: [path]: message").
  void problem(const std::string& message);

 private:
  friend class TomlDocument;
  struct State;
  TomlTable(State* state, const toml::table* table, std::string path)
      : state_(state), table_(table), path_(std::move(path)) {}
  const toml::node* get(std::string_view key);  // marks the key asked for; nullptr if absent
  void missing(std::string_view key);
  template <class I>
  bool read_integer(std::string_view key, I& value, IntBounds bounds);
  // One value / an array of values checked by `check(node, value) -> optional<problem>`.
  template <class T, class Check>
  bool read_one(std::string_view key, T& value, Check check);
  template <class T, class Check>
  bool read_array(std::string_view key, std::vector<T>& values, const char* what, Check check);

  State* state_;
  const toml::table* table_;
  std::string path_;
};

/// A parsed TOML file or string and the record of what was read from it.
class TomlDocument {
 public:
  /// Reads and parses a file; throws InputError naming the file (and line) if it cannot be
  /// read, is not a regular file, fails the guard or is not TOML.
  static TomlDocument parse_file(const std::filesystem::path& file);
  /// Parses text; `source` names it in messages.
  static TomlDocument parse(std::string_view text, const std::string& source);

  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  /// Applies an override "dotted.key = value" (the value in TOML syntax, e.g.
  /// free_surface.end_time=0.5 or name="a b"), replacing or adding that value; its
  /// messages name the source "--set". Missing tables on the way are created. Throws
  /// InputError if the assignment is not TOML or its path crosses a value that is not a
  /// table. Elements of arrays of tables cannot be addressed. Apply overrides before
  /// reading: a TomlTable taken earlier may refer to a replaced table.
  void set(std::string_view assignment);

  TomlTable root();
  const std::string& source() const;
  /// The parsed table with the overrides applied (for readers that walk it themselves and
  /// for writing the effective input back out).
  const toml::table& table() const;

  /// The problems recorded so far.
  const std::vector<std::string>& problems() const;
  /// Adds a problem (already formatted, e.g. from a check across tables).
  void add_problem(std::string message);
  /// Adds the unknown keys of every table that was read from, and throws InputError with
  /// every problem if there is any. Call once, after all reading.
  void finish();

 private:
  TomlDocument();
  std::unique_ptr<TomlTable::State> state_;
};

}  // namespace segwave::app
