#include "toml_input.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_text_bytes = std::size_t{64} << 20;
constexpr int max_nesting = 16;
constexpr int max_key_parts = 16;
constexpr std::size_t max_value_chars = 60;

// Shortest round-trip text of a number, exponent without '+' and leading zeros: 1e6, 2.5e-5.
std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string exp = s.substr(e + 1);
    const bool negative = !exp.empty() && exp[0] == '-';
    if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) exp.erase(0, 1);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    s = s.substr(0, e + 1) + (negative ? "-" : "") + exp;
  }
  return s;
}

std::string quoted_text(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

const char* type_text(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

// A value as the user would write it, cut to max_value_chars.
std::string value_text(const toml::node& node) {
  std::string s;
  if (const auto* v = node.as_string())
    s = quoted_text(v->get());
  else if (const auto* i = node.as_integer())
    s = std::to_string(i->get());
  else if (const auto* d = node.as_floating_point())
    s = number_text(d->get());
  else if (const auto* b = node.as_boolean())
    s = b->get() ? "true" : "false";
  else if (const auto* a = node.as_array()) {
    s = "[";
    for (std::size_t k = 0; k < a->size() && s.size() <= max_value_chars; ++k)
      s += (k ? ", " : "") + value_text(*a->get(k));
    s += "]";
  } else if (const auto* t = node.as_table()) {
    s = "{";
    bool first = true;
    for (const auto& [k, element] : *t) {
      if (s.size() > max_value_chars) break;
      s += (first ? " " : ", ") + std::string(k.str()) + " = " + value_text(element);
      first = false;
    }
    s += first ? "}" : " }";
  } else {
    s = type_text(node);  // dates and times: no input of segwave has them
  }
  if (s.size() > max_value_chars) s = s.substr(0, max_value_chars - 3) + "...";
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<grid::Side> side_of(const toml::node& node) {
  if (const auto* i = node.as_integer(); i && i->get() >= 1 && i->get() <= 4) return static_cast<grid::Side>(i->get());
  if (const auto* s = node.as_string())
    for (grid::Side side : grid::all_sides)
      if (lower(grid::side_name(side)) == lower(s->get())) return side;
  return std::nullopt;
}

constexpr const char* side_names = "\"east\", \"north\", \"west\" or \"south\" (or 1..4)";

// --- the text guard ---------------------------------------------------------------

// Length of the UTF-8 sequence at text[k] if it is valid (shortest form, no surrogates,
// at most U+10FFFF); 0 otherwise.
std::size_t utf8_length(std::string_view text, std::size_t k) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char c = b(k);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // overlong
    if (c == 0xED) hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // overlong
    if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (k + n > text.size()) return 0;
  if (b(k + 1) < lo || b(k + 1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (b(k + i) < 0x80 || b(k + i) > 0xBF) return 0;
  return n;
}

class Guard {
 public:
  Guard(std::string_view text, const std::string& source) : t_(text), source_(source) {}

  std::vector<std::string> run() {
    if (t_.size() > max_text_bytes) {
      problem("the text is " + std::to_string(t_.size()) + " bytes, more than the " + std::to_string(max_text_bytes) +
              " a TOML input may have");
      return problems_;
    }
    for (std::size_t k = 0; k < t_.size();) {  // UTF-8 first: the scan below relies on it
      const std::size_t n = utf8_length(t_, k);
      if (n == 0) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(t_[k])));
        line_ = 1 + static_cast<int>(std::count(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(k), '\n'));
        problem(std::string("invalid UTF-8 (byte ") + buf + "); a TOML file must be UTF-8 text");
        return problems_;
      }
      k += n;
    }
    line_ = 1;
    if (t_.substr(0, 3) == "\xEF\xBB\xBF") k_ = 3;  // a byte-order mark
    start_key(true);
    while (k_ < t_.size() && problems_.size() < 20) step();
    return problems_;
  }

 private:
  enum class Mode { Normal, Comment, Basic, Literal, MultiBasic, MultiLiteral };

  char at(std::size_t k) const { return k < t_.size() ? t_[k] : '\0'; }
  bool non_ascii(std::size_t k) const { return k < t_.size() && static_cast<unsigned char>(t_[k]) >= 0x80; }
  std::size_t run_of(char q) const {
    std::size_t n = 0;
    while (at(k_ + n) == q) ++n;
    return n;
  }
  void problem(const std::string& message) {
    problems_.push_back(source_ + ":" + std::to_string(line_) + ": " + message);
  }
  void start_key(bool at_line_start) {
    in_key_ = true;
    key_parts_ = 1;
    line_start_ = at_line_start;
  }
  void newline() {
    ++line_;
    if (stack_.empty() && mode_ == Mode::Normal) start_key(true);
  }

  void step() {
    const char c = t_[k_];
    switch (mode_) {
      case Mode::Comment:
        if (c == '\n') {
          mode_ = Mode::Normal;
          newline();
        }
        ++k_;
        return;
      case Mode::Basic:
        if (c == '\\' && at(k_ + 1) != '\n')
          k_ += 2;
        else {
          if (c == '"' || c == '\n') mode_ = Mode::Normal;  // a newline ends it (toml++ reports it)
          if (c == '\n') newline();
          ++k_;
        }
        return;
      case Mode::Literal:
        if (c == '\'' || c == '\n') mode_ = Mode::Normal;
        if (c == '\n') newline();
        ++k_;
        return;
      case Mode::MultiBasic:
        multi_basic(c);
        return;
      case Mode::MultiLiteral:
        if (c == '\'') return close_multi('\'');
        if (c == '\n') ++line_;
        ++k_;
        return;
      case Mode::Normal:
        normal(c);
        return;
    }
  }

  // Up to two quotes before the closing three belong to the string.
  void close_multi(char q) {
    const std::size_t n = run_of(q);
    k_ += n;
    if (n >= 3) mode_ = Mode::Normal;
  }

  void multi_basic(char c) {
    if (c == '"') return close_multi('"');
    if (c == '\n') ++line_;
    if (c != '\\') {
      ++k_;
      return;
    }
    const char e = at(k_ + 1);
    if (non_ascii(k_ + 1)) {
      problem("a backslash followed by a non-ASCII character in a \"\"\" string");
      k_ += 2;
      return;
    }
    if (e == ' ' || e == '\t' || e == '\r' || e == '\n') {  // a line-ending backslash
      std::size_t j = k_ + 1;
      while (j < t_.size() && (t_[j] == ' ' || t_[j] == '\t' || t_[j] == '\r' || t_[j] == '\n')) {
        if (t_[j] == '\n') ++line_;
        ++j;
      }
      if (non_ascii(j)) problem("a non-ASCII character right after a line-ending backslash in a \"\"\" string");
      k_ = j;
      return;
    }
    k_ += 2;  // an escape: the escaped character cannot end the string
  }

  void normal(char c) {
    if (non_ascii(k_)) {
      problem("a non-ASCII character outside a string or comment");
      k_ += utf8_length(t_, k_);
      return;
    }
    const bool line_start = line_start_;
    if (c != ' ' && c != '\t' && c != '\r') line_start_ = false;
    switch (c) {
      case '\n':
        ++k_;
        return newline();
      case '#':
        mode_ = Mode::Comment;
        ++k_;
        return;
      case '"':
        if (run_of('"') >= 3) {
          mode_ = Mode::MultiBasic;
          k_ += 3;
        } else if (run_of('"') == 2) {
          k_ += 2;  // ""
        } else {
          mode_ = Mode::Basic;
          ++k_;
        }
        return;
      case '\'':
        if (run_of('\'') >= 3) {
          mode_ = Mode::MultiLiteral;
          k_ += 3;
        } else if (run_of('\'') == 2) {
          k_ += 2;
        } else {
          mode_ = Mode::Literal;
          ++k_;
        }
        return;
      case '=':
        in_key_ = false;
        ++k_;
        return;
      case '.':
        if (in_key_ && ++key_parts_ > max_key_parts)
          problem("a key of more than " + std::to_string(max_key_parts) + " dotted parts");
        ++k_;
        return;
      case ',':
        if (!stack_.empty() && stack_.back() == '{') start_key(false);
        ++k_;
        return;
      case '[':
        if (stack_.empty() && line_start) return header();
        if (!stack_.empty() && stack_.back() == 'H') {
          problem("'[' inside a table header");
          ++k_;
          return;
        }
        return open('[');
      case '{':
        if (!stack_.empty() && stack_.back() == 'H') {
          problem("'{' inside a table header");
          ++k_;
          return;
        }
        open('{');
        start_key(false);
        return;
      case ']':
      case '}': {
        // A closing bracket must close the innermost open one: toml++ 3.3 asserts on a
        // '}' where an array expects a value ("a = [1, }").
        const char open = stack_.empty() ? '\0' : stack_.back();
        if (c == '}' ? open != '{' : open != '[' && open != 'H') {
          problem(std::string("'") + c + "' does not close " +
                  (open == '\0'  ? std::string("anything")
                   : open == '{' ? std::string("the inline table opened before it (a '}' was expected)")
                                 : std::string("the array or table header opened before it (a ']' was expected)")));
          k_ = t_.size();  // nothing after this can be scanned sensibly
          return;
        }
        if (open == 'H' && c == ']' && at(k_ + 1) == ']' && header_array_) ++k_;
        if (open == 'H') in_key_ = false;
        stack_.pop_back();
        ++k_;
        return;
      }
      case ' ':
      case '\t':
      case '\r':
        ++k_;
        return;
      default:
        if (!in_key_) return bare_value();
        ++k_;
        return;
    }
  }

  // A value that is not a string, array or inline table (a number, boolean, date, or
  // something invalid): toml++ 3.3 reads it up to the next value terminator, quotes
  // included, testing each character for whitespace, which is undefined behaviour for
  // U+00A1..U+0499 and others (a = 3"\xc2\xa7"). No non-ASCII character may appear there;
  // a date followed by a space goes on with the time after it, as toml++ reads it.
  void bare_value() {
    const std::size_t begin = k_;
    scan_bare();
    if (k_ - begin == 10 && t_[begin + 4] == '-' && t_[begin + 7] == '-' && at(k_) == ' ') {
      ++k_;
      scan_bare();
    }
  }

  void scan_bare() {
    while (k_ < t_.size()) {
      const char c = t_[k_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ']' || c == '}' || c == ',' || c == '#') return;
      if (non_ascii(k_)) {
        problem("a non-ASCII character in a value that is not a quoted string");
        k_ += utf8_length(t_, k_);
      } else {
        ++k_;
      }
    }
  }

  void open(char c) {
    stack_.push_back(c);
    if (static_cast<int>(stack_.size()) > max_nesting) {
      problem("arrays or inline tables nested more than " + std::to_string(max_nesting) + " deep");
      k_ = t_.size();  // nothing after this can be scanned sensibly
      return;
    }
    ++k_;
  }

  // [name] or [[name]]: the name must start with a bare-key character or a quote.
  void header() {
    ++k_;
    header_array_ = at(k_) == '[';
    if (header_array_) ++k_;
    while (at(k_) == ' ' || at(k_) == '\t') ++k_;
    const char c = at(k_);
    const bool bare = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (!bare && c != '"' && c != '\'' && !non_ascii(k_)) {
      std::string shown = c == '\n' || c == '\0' ? std::string("the end of the line") : "'" + std::string(1, c) + "'";
      problem("a table header must be [name] or [[name]] (found " + shown + " after the '[')");
    }
    stack_.push_back('H');
    start_key(false);
  }

  std::string_view t_;
  const std::string& source_;
  std::size_t k_ = 0;
  int line_ = 1;
  Mode mode_ = Mode::Normal;
  std::vector<char> stack_;  // '[' array, '{' inline table, 'H' table header
  bool in_key_ = true;
  bool line_start_ = true;
  bool header_array_ = false;
  int key_parts_ = 1;
  std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> check_toml_text(std::string_view text, const std::string& source) {
  return Guard(text, source).run();
}

// --- bounds ---------------------------------------------------------------------------

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return allow_nonfinite;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Bounds::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + number_text(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + number_text(hi);
  return "";
}

std::string IntBounds::text() const {
  constexpr auto min = std::numeric_limits<std::int64_t>::min(), max = std::numeric_limits<std::int64_t>::max();
  if (lo != min && hi != max) return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (lo != min) return ">= " + std::to_string(lo);
  if (hi != max) return "<= " + std::to_string(hi);
  return "";
}

// --- the document ---------------------------------------------------------------------

struct TomlTable::State {
  std::string source;
  toml::table root;
  std::vector<std::string> problems;
  struct Record {
    const toml::table* table;
    std::string path;
    std::vector<std::string> asked;  // in the order asked
  };
  std::vector<Record> records;
  std::map<const toml::table*, std::size_t> index;

  Record& record(const toml::table* t, const std::string& path) {
    auto [it, added] = index.emplace(t, records.size());
    if (added) records.push_back({t, path, {}});
    return records[it->second];
  }
  // "file:line" of a node (its own file: a --set override has its own).
  std::string where(const toml::node* node) const {
    std::string out = source;
    if (node) {
      const auto& src = node->source();
      if (src.path && !src.path->empty()) out = *src.path;
      if (src.begin.line > 0) out += ":" + std::to_string(src.begin.line);
    }
    return out;
  }
  void add(const toml::node* node, const std::string& message) { problems.push_back(where(node) + ": " + message); }
};

namespace {

std::string child(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string expect_text(const std::string& what, const std::string& bounds) {
  return bounds.empty() ? what : what + " " + bounds;
}

// Parses text that passed the guard; throws InputError with toml++'s message.
toml::table parse_checked(std::string_view text, const std::string& source) {
  if (auto problems = check_toml_text(text, source); !problems.empty()) throw InputError(source, std::move(problems));
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source, {source + ":" + std::to_string(e.source().begin.line) + ":" +
                              std::to_string(e.source().begin.column) + ": " + std::string(e.description())});
  }
}

}  // namespace

TomlDocument::TomlDocument() : state_(std::make_unique<TomlTable::State>()) {}
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlDocument TomlDocument::parse(std::string_view text, const std::string& source) {
  TomlDocument doc;
  doc.state_->source = source;
  doc.state_->root = parse_checked(text, source);
  return doc;
}

TomlDocument TomlDocument::parse_file(const fs::path& file) {
  const std::string name = file.string();
  std::ifstream in = open_input_file(file, "TOML file");
  std::error_code ec;
  if (const auto size = fs::file_size(file, ec); !ec && size > max_text_bytes)
    throw InputError(name, {name + ": " + std::to_string(size) + " bytes, more than the " +
                            std::to_string(max_text_bytes) + " a TOML input may have"});
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), name);
}

const std::string& TomlDocument::source() const { return state_->source; }
const toml::table& TomlDocument::table() const { return state_->root; }
const std::vector<std::string>& TomlDocument::problems() const { return state_->problems; }
void TomlDocument::add_problem(std::string message) { state_->problems.push_back(std::move(message)); }

TomlTable TomlDocument::root() {
  state_->record(&state_->root, "");
  return TomlTable(state_.get(), &state_->root, "");
}

void TomlDocument::set(std::string_view assignment) {
  const std::string source = "--set";
  toml::table given = parse_checked(assignment, source);
  std::vector<std::string> problems;
  // Tables named by dotted keys are merged into; values and inline tables replace.
  auto merge = [&](auto&& self, toml::table& into, toml::table& from, const std::string& path) -> void {
    for (auto&& [k, v] : from) {
      const std::string name = child(path, k.str());
      toml::node* existing = into.get(k.str());
      toml::table* sub = v.as_table();
      if (sub && !sub->is_inline() && existing) {
        if (toml::table* target = existing->as_table()) {
          self(self, *target, *sub, name);
          continue;
        }
        problems.push_back(source + ": " + std::string(assignment) + ": " + name + " is " + type_text(*existing) +
                           " in " + state_->source + ", not a table");
        continue;
      }
      into.insert_or_assign(k.str(), std::move(v));
    }
  };
  merge(merge, state_->root, given, "");
  if (!problems.empty()) throw InputError(source, std::move(problems));
}

void TomlDocument::finish() {
  for (const auto& rec : state_->records) {
    std::vector<const toml::node*> unknown;
    for (const auto& [k, v] : *rec.table)
      if (std::find(rec.asked.begin(), rec.asked.end(), k.str()) == rec.asked.end()) unknown.push_back(&v);
    std::sort(unknown.begin(), unknown.end(),
              [](const toml::node* a, const toml::node* b) { return a->source().begin.line < b->source().begin.line; });
    std::string allowed;
    for (const auto& a : rec.asked) allowed += (allowed.empty() ? "" : ", ") + a;
    const std::string in = rec.path.empty() ? "at the top level" : "in [" + rec.path + "]";
    const std::string tail =
        allowed.empty() ? " (nothing is allowed " + in + ")" : " (allowed " + in + ": " + allowed + ")";
    for (const toml::node* v : unknown) {
      std::string key;
      for (const auto& [k, node] : *rec.table)
        if (&node == v) key = std::string(k.str());
      const std::string name = child(rec.path, key);
      if (v->is_table() && !v->as_table()->is_inline())
        state_->add(v, "[" + name + "]: unknown table" + tail);
      else if (v->is_array_of_tables() && !v->as_array()->empty() && !v->as_array()->get(0)->as_table()->is_inline())
        state_->add(v, "[[" + name + "]]: unknown table" + tail);
      else
        state_->add(v, name + " = " + value_text(*v) + ": unknown key" + tail);
    }
  }
  if (!state_->problems.empty()) throw InputError(state_->source, state_->problems);
}

// --- tables ---------------------------------------------------------------------------

int TomlTable::line() const { return static_cast<int>(table_->source().begin.line); }

bool TomlTable::has(std::string_view key) const { return table_->get(key) != nullptr; }

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

const toml::node* TomlTable::get(std::string_view key) {
  auto& asked = state_->record(table_, path_).asked;
  if (std::find(asked.begin(), asked.end(), key) == asked.end()) asked.emplace_back(key);
  return table_->get(key);
}

void TomlTable::skip(std::initializer_list<std::string_view> keys) {
  for (auto key : keys) get(key);
}

void TomlTable::missing(std::string_view key) {
  get(key);
  state_->add(path_.empty() ? nullptr : table_,
              child(path_, key) + ": missing (required" + (path_.empty() ? std::string(")") : " in [" + path_ + "])"));
}

void TomlTable::problem(std::string_view key, const std::string& message) {
  const toml::node* n = get(key);
  if (n)
    state_->add(n, child(path_, key) + " = " + value_text(*n) + ": " + message);
  else
    state_->add(table_, child(path_, key) + ": " + message);
}

void TomlTable::problem(const std::string& message) {
  state_->add(table_, (path_.empty() ? std::string("top level") : "[" + path_ + "]") + ": " + message);
}

namespace {

// Element checks: each stores a valid value and returns std::nullopt, or returns what is
// wrong ("expected ..., found ..." / "must be ...") and leaves the value alone.
using Problem = std::optional<std::string>;

Problem real_of(const toml::node& n, const Bounds& bounds, double& value) {
  double v = 0;
  if (const auto* d = n.as_floating_point())
    v = d->get();
  else if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    return "expected " + expect_text("a number", bounds.text()) + ", found " + type_text(n);
  if (!std::isfinite(v) && !bounds.allow_nonfinite)
    return "must be a finite number" + (bounds.text().empty() ? std::string() : " " + bounds.text());
  if (!bounds.contains(v)) return "must be " + bounds.text();
  value = v;
  return std::nullopt;
}

Problem point_of(const toml::node& n, const Bounds& bounds, grid::Point& p) {
  const auto* a = n.as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    return "expected a point [x, y] of two numbers, found " +
           (a ? "an array of " + std::to_string(a->size()) + (a->size() == 1 ? " value" : " values")
              : std::string(type_text(n)));
  const double x = (*a)[0].value<double>().value_or(0), y = (*a)[1].value<double>().value_or(0);
  if (!bounds.contains(x) || !bounds.contains(y))
    return std::string(std::isfinite(x) && std::isfinite(y) ? "each coordinate must be " + bounds.text()
                                                            : "the coordinates must be finite numbers");
  p = {x, y};
  return std::nullopt;
}

Problem side_of_node(const toml::node& n, grid::Side& value) {
  const auto side = side_of(n);
  if (!side) return std::string("expected a side ") + side_names;
  value = *side;
  return std::nullopt;
}

Problem side_ref_of(const toml::node& n, int n_segments, grid::SideRef& ref) {
  const auto* a = n.as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_integer())
    return std::string("expected [segment, \"side\"] with a side ") + side_names;
  const std::int64_t s = *(*a)[0].value<std::int64_t>();
  const std::int64_t hi = n_segments > 0 ? n_segments : std::numeric_limits<int>::max();
  if (s < 1 || s > hi)
    return "the segment must be " +
           (n_segments > 0 ? "1.." + std::to_string(n_segments) + " (the grid has " + std::to_string(n_segments) + ")"
                           : std::string("a segment number >= 1"));
  const auto side = side_of(*a->get(1));
  if (!side) return std::string("the side must be ") + side_names;
  ref = {static_cast<int>(s - 1), *side};
  return std::nullopt;
}

// A role name's sides (appended to `out`).
Problem role_sides_of(const toml::node& n, const SideRoles& roles, std::vector<grid::SideRef>& out) {
  const std::string name = n.as_string()->get();
  std::string all;
  for (std::string_view r : side_role_names) all += (all.empty() ? "" : ", ") + std::string(r);
  if (std::find(side_role_names.begin(), side_role_names.end(), name) == side_role_names.end())
    return "unknown role (roles: " + all + ")";
  const auto it = roles.sides.find(name);
  if (it == roles.sides.end() || it->second.empty())
    return "the grid has no " + name + " sides (" +
           (roles.known().empty() ? std::string("it names none: name them in [grid.roles] or give [segment, \"side\"] pairs")
                                  : "roles from " + roles.origin + ": " + roles.known()) +
           ")";
  out.insert(out.end(), it->second.begin(), it->second.end());
  return std::nullopt;
}

}  // namespace

std::string SideRoles::known() const {
  std::string t;
  for (std::string_view r : side_role_names)
    if (const auto it = sides.find(r); it != sides.end() && !it->second.empty()) t += (t.empty() ? "" : ", ") + std::string(r);
  return t;
}

template <class T, class Check>
bool TomlTable::read_one(std::string_view key, T& value, Check check) {
  const toml::node* n = get(key);
  if (!n) return false;
  if (Problem bad = check(*n, value)) {
    state_->add(n, child(path_, key) + " = " + value_text(*n) + ": " + *bad);
    return false;
  }
  return true;
}

template <class T, class Check>
bool TomlTable::read_array(std::string_view key, std::vector<T>& values, const char* what, Check check) {
  const toml::node* n = get(key);
  if (!n) return false;
  const std::string name = child(path_, key);
  const auto* a = n->as_array();
  if (!a) {
    state_->add(n, name + " = " + value_text(*n) + ": expected " + what + ", found " + type_text(*n));
    return false;
  }
  std::vector<T> out(a->size());
  bool ok = true;
  for (std::size_t k = 0; k < a->size(); ++k)
    if (Problem bad = check(*a->get(k), out[k])) {
      state_->add(a->get(k), name + "[" + std::to_string(k + 1) + "] = " + value_text(*a->get(k)) + ": " + *bad);
      ok = false;
    }
  if (ok) values = std::move(out);
  return ok;
}

bool TomlTable::read(std::string_view key, double& value, Bounds bounds) {
  return read_one(key, value, [&](const toml::node& n, double& v) { return real_of(n, bounds, v); });
}

template <class I>
bool TomlTable::read_integer(std::string_view key, I& value, IntBounds bounds) {
  bounds.lo = std::max<std::int64_t>(bounds.lo, std::numeric_limits<I>::min());
  bounds.hi = std::min<std::int64_t>(bounds.hi, std::numeric_limits<I>::max());
  return read_one(key, value, [&](const toml::node& n, I& v) -> Problem {
    const auto* i = n.as_integer();
    if (!i) return "expected " + expect_text("an integer", bounds.text()) + ", found " + type_text(n);
    if (!bounds.contains(i->get())) return "must be " + bounds.text();
    v = static_cast<I>(i->get());
    return std::nullopt;
  });
}

bool TomlTable::read(std::string_view key, int& value, IntBounds bounds) { return read_integer(key, value, bounds); }
bool TomlTable::read(std::string_view key, long& value, IntBounds bounds) { return read_integer(key, value, bounds); }
bool TomlTable::read(std::string_view key, long long& value, IntBounds bounds) {
  return read_integer(key, value, bounds);
}

bool TomlTable::read(std::string_view key, bool& value) {
  return read_one(key, value, [](const toml::node& n, bool& v) -> Problem {
    if (const auto* b = n.as_boolean()) {
      v = b->get();
      return std::nullopt;
    }
    return std::string("expected true or false, found ") + type_text(n);
  });
}

bool TomlTable::read(std::string_view key, std::string& value) { return read(key, value, {}); }

bool TomlTable::read(std::string_view key, std::vector<std::string>& values) {
  return read_array(key, values, "an array of strings", [](const toml::node& n, std::string& v) -> Problem {
    const auto* s = n.as_string();
    if (!s) return std::string("expected a string, found ") + type_text(n);
    v = s->get();
    return std::nullopt;
  });
}

bool TomlTable::read_values(std::string_view key, std::vector<std::string>& values) {
  return read_array(key, values, "an array of values", [](const toml::node& n, std::string& v) -> Problem {
    if (const auto* d = n.as_floating_point()) {
      if (!std::isfinite(d->get())) return std::string("expected a finite number");
      v = number_text(d->get());
      if (v.find_first_of(".e") == std::string::npos) v += ".0";  // stays a float
      return std::nullopt;
    }
    if (!n.as_string() && !n.as_integer() && !n.as_boolean())
      return std::string("expected a number, a string or true/false, found ") + type_text(n);
    v = value_text(n);
    return std::nullopt;
  });
}

bool TomlTable::read(std::string_view key, std::string& value, std::initializer_list<std::string_view> choices) {
  return read_one(key, value, [&](const toml::node& n, std::string& v) -> Problem {
    const auto* s = n.as_string();
    if (!s) return std::string("expected a string, found ") + type_text(n);
    if (choices.size() > 0 && std::find(choices.begin(), choices.end(), s->get()) == choices.end()) {
      std::string list;
      for (auto c : choices) list += (list.empty() ? "" : ", ") + quoted_text(c);
      return "must be one of " + list;
    }
    v = s->get();
    return std::nullopt;
  });
}

bool TomlTable::read(std::string_view key, grid::Point& value, Bounds bounds) {
  return read_one(key, value, [&](const toml::node& n, grid::Point& p) { return point_of(n, bounds, p); });
}

bool TomlTable::read(std::string_view key, std::vector<double>& values, Bounds bounds) {
  return read_array(key, values, "an array of numbers",
                    [&](const toml::node& n, double& v) { return real_of(n, bounds, v); });
}

bool TomlTable::read(std::string_view key, std::vector<grid::Point>& values, Bounds bounds) {
  return read_array(key, values, "an array of points [[x, y], ...]",
                    [&](const toml::node& n, grid::Point& p) { return point_of(n, bounds, p); });
}

bool TomlTable::read(std::string_view key, grid::Side& value) { return read_one(key, value, side_of_node); }

bool TomlTable::read(std::string_view key, grid::SideRef& value, int n_segments) {
  return read_one(key, value, [&](const toml::node& n, grid::SideRef& r) { return side_ref_of(n, n_segments, r); });
}

bool TomlTable::read(std::string_view key, std::vector<grid::SideRef>& values, int n_segments) {
  return read_array(key, values, "a list of [segment, \"side\"] pairs",
                    [&](const toml::node& n, grid::SideRef& r) { return side_ref_of(n, n_segments, r); });
}

bool TomlTable::read(std::string_view key, std::vector<grid::SideRef>& values, int n_segments, const SideRoles& roles) {
  const toml::node* n = get(key);
  if (!n) return false;
  const std::string name = child(path_, key);
  std::vector<grid::SideRef> out;
  if (n->is_string()) {
    if (Problem bad = role_sides_of(*n, roles, out)) {
      state_->add(n, name + " = " + value_text(*n) + ": " + *bad);
      return false;
    }
    values = std::move(out);
    return true;
  }
  const auto* a = n->as_array();
  if (!a) {
    state_->add(n, name + " = " + value_text(*n) + ": expected a role name or a list of [segment, \"side\"] pairs and role names, found " +
                       type_text(*n));
    return false;
  }
  bool ok = true;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node& e = *a->get(k);
    grid::SideRef r;
    Problem bad = e.is_string() ? role_sides_of(e, roles, out) : side_ref_of(e, n_segments, r);
    if (bad) {
      state_->add(&e, name + "[" + std::to_string(k + 1) + "] = " + value_text(e) + ": " + *bad);
      ok = false;
    } else if (!e.is_string()) {
      out.push_back(r);
    }
  }
  if (ok) values = std::move(out);
  return ok;
}

std::optional<TomlTable> TomlTable::table(std::string_view key, bool required) {
  const toml::node* n = get(key);
  const std::string name = child(path_, key);
  if (!n) {
    if (required) missing(key);
    return std::nullopt;
  }
  const toml::table* t = n->as_table();
  if (!t) {
    state_->add(n, name + " = " + value_text(*n) + ": expected a table [" + name + "] or " + std::string(key) +
                       " = { ... }, found " + type_text(*n));
    return std::nullopt;
  }
  state_->record(t, name);
  return TomlTable(state_, t, name);
}

std::vector<TomlTable> TomlTable::tables(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return {};
  const std::string name = child(path_, key);
  const auto* a = n->as_array();
  if (!a) {
    state_->add(n, (n->is_table() ? "[" + name + "]" : name + " = " + value_text(*n)) + ": expected [[" + name +
                       "]] tables (an array of tables), found " + type_text(*n));
    return {};
  }
  std::vector<TomlTable> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const std::string element = name + "[" + std::to_string(k + 1) + "]";
    if (const toml::table* t = a->get(k)->as_table()) {
      state_->record(t, element);
      out.push_back(TomlTable(state_, t, element));
    } else {
      state_->add(a->get(k),
                  element + " = " + value_text(*a->get(k)) + ": expected a table, found " + type_text(*a->get(k)));
    }
  }
  return out;
}

}  // namespace segwave::app
