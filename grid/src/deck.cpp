#include "segwave/grid/deck.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"
#include "segwave/core/memory.hpp"

namespace segwave::grid {
namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> out;
  int line = 1;
  std::size_t k = 0;
  while (k < text.size()) {
    const char c = text[k];
    if (c == '\n') {
      ++line;
      ++k;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      ++k;
    } else {
      const std::size_t b = k;
      while (k < text.size() && text[k] != ' ' && text[k] != '\t' && text[k] != '\r' && text[k] != '\n' &&
             text[k] != ',')
        ++k;
      out.push_back({std::string(text.substr(b, k - b)), line});
    }
  }
  return out;
}

class Reader {
 public:
  Reader(std::vector<Token> t, std::string source) : t_(std::move(t)), source_(std::move(source)) {}
  bool done() const { return k_ >= t_.size(); }
  int line() const { return done() ? (t_.empty() ? 1 : t_.back().line) : t_[k_].line; }

  double real(const std::string& what) { return number(next(what), what); }
  int integer(const std::string& what) {
    const Token& tok = next(what);
    const double v = number(tok, what);
    if (v != std::floor(v)) fail(tok.line, "'" + tok.text + "' is not a whole number (" + what + ")");
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      fail(tok.line, "'" + tok.text + "' is out of the range of an integer (" +
                         std::to_string(std::numeric_limits<int>::min()) + " to " +
                         std::to_string(std::numeric_limits<int>::max()) + ") for " + what);
    return static_cast<int>(v);
  }
  [[noreturn]] void fail(int ln, const std::string& message) const {
    throw InputError(source_, {source_ + ":" + std::to_string(ln) + ": " + message});
  }

 private:
  double number(const Token& tok, const std::string& what) const {
    double v = 0;
    const char* b = tok.text.data();
    const char* e = b + tok.text.size();
    if (*b == '+') ++b;
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range && p == e)
      fail(tok.line, "'" + tok.text + "' is out of the range of a double (" + what + ")");
    if (ec != std::errc() || p != e || !std::isfinite(v))
      fail(tok.line, "'" + tok.text + "' is not a number (" + what + ")");
    return v;
  }
  const Token& next(const std::string& what) {
    if (done())
      throw InputError(source_, {source_ + ":" + std::to_string(line()) + ": the deck ends (after this line) where " +
                                 what + " was expected"});
    return t_[k_++];
  }
  std::vector<Token> t_;
  std::size_t k_ = 0;
  std::string source_;
};

}  // namespace

Deck parse_deck(std::string_view text, const std::string& source) {
  Reader r(tokenize(text), source);
  Deck deck;
  deck.spec.source = source;
  SorParameters& sor = deck.spec.sor;
  sor.e1 = r.real("E1 of card (1)");
  sor.e2 = r.real("E2 of card (1)");
  const int ln_max = r.line();
  sor.max_iterations = r.integer("MAX of card (1)");
  sor.relaxation = r.real("RF of card (1)");
  const int ln_int = r.line();
  const int init = r.integer("INT of card (1)");
  if (init != 0 && init != 1) r.fail(ln_int, "INT = " + std::to_string(init) + " must be 0 (initial run) or 1 (restart)");
  if (sor.max_iterations < 1) r.fail(ln_max, "MAX = " + std::to_string(sor.max_iterations) + " must be at least 1");
  deck.restart = init == 1;
  const MemoryLimit memory = memory_limit();
  if (deck.restart) {
    while (!r.done()) {
      ControlModification m;
      m.line = r.line();
      m.nseg = r.integer("NSEG of card (5)");
      m.nsid = r.integer("NSID of card (5)");
      m.kseg = r.integer("KSEG of card (5)");
      m.ksid = r.integer("KSID of card (5)");
      deck.modifications.push_back(m);
    }
    return deck;
  }
  while (!r.done()) {
    SegmentSpec seg;
    seg.line = r.line();
    const int expected = deck.spec.n_segments() + 1;
    const std::string card2 = "card (2) of segment " + std::to_string(expected);
    seg.number = r.integer("NSEG of " + card2);
    seg.il = r.integer("IL of " + card2);
    seg.jl = r.integer("JL of " + card2);
    if (seg.number != expected)
      r.fail(seg.line, "segment " + std::to_string(seg.number) + " found where segment " + std::to_string(expected) +
                           " was expected (segments are numbered in order); was the previous side's boundary data "
                           "longer or shorter than its IL/JL?");
    // Before the side data is read: IL and JL are the lengths of its lists.
    if (const std::string m = segment_size_problem(seg.il, seg.jl, memory.bytes, memory.source); !m.empty())
      r.fail(seg.line, "segment " + std::to_string(seg.number) + ": " + m);
    std::array<bool, 4> seen{false, false, false, false};
    std::string previous;  // label of the side read before, for count-mismatch hints
    for (int c = 0; c < 4; ++c) {
      const int ln = r.line();
      const std::string card3 = "card (3) " + std::to_string(c + 1) + " of 4 of segment " + std::to_string(seg.number);
      const int nsid = r.integer("NSID of " + card3);
      if (nsid < 1 || nsid > 4)
        r.fail(ln, "segment " + std::to_string(seg.number) + ": NSID = " + std::to_string(nsid) +
                       " is not a side (1 East, 2 North, 3 West, 4 South)" +
                       (c > 0 ? "; was the boundary data of " + previous + " longer or shorter than its IL/JL?"
                              : std::string()));
      if (seen[nsid - 1])
        r.fail(ln, side_label(seg.number, static_cast<Side>(nsid)) +
                       " is defined twice (is a card (3) of this segment missing, or was the previous side's "
                       "boundary data longer or shorter than its IL/JL?)");
      seen[nsid - 1] = true;
      const Side side = static_cast<Side>(nsid);
      const std::string here = side_label(seg.number, side);
      SideSpec& sd = seg.side(side);
      sd.line = ln;
      previous = here;
      sd.ntyp = r.integer("NTYP of " + here);
      sd.mseg = r.integer("MSEG of " + here);
      sd.msid = r.integer("MSID of " + here);
      sd.kseg = r.integer("KSEG of " + here);
      sd.ksid = r.integer("KSID of " + here);
      if (sd.ntyp < -2 || sd.ntyp > 2)
        r.fail(ln, here + ": NTYP = " + std::to_string(sd.ntyp) + " is not one of 0, +-1, +-2");
      if (sd.ntyp != 0) {
        const int np = seg.n_side_points(side);
        for (int k = 0; k < np; ++k) {
          const std::string what = "boundary point " + std::to_string(k + 1) + " of " + std::to_string(np) + " of " + here;
          const double x = r.real("x of " + what);
          const double y = r.real("y of " + what);
          sd.points.push_back({x, y});
        }
        if (sd.ntyp < 0) std::reverse(sd.points.begin(), sd.points.end());
      }
    }
    deck.spec.segments.push_back(std::move(seg));
  }
  if (deck.spec.segments.empty()) r.fail(r.line(), "an initial run (INT = 0) needs at least one segment (card (2))");
  return deck;
}

Deck read_deck(const std::filesystem::path& file) { return parse_deck(read_input_file(file, "deck"), file.string()); }

std::string format_deck(const GridSpec& spec) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << spec.sor.e1 << ' ' << spec.sor.e2 << ' ' << spec.sor.max_iterations << ' ' << spec.sor.relaxation << " 0\n";
  for (const SegmentSpec& seg : spec.segments) {
    out << seg.number << ' ' << seg.il << ' ' << seg.jl << '\n';
    for (Side side : all_sides) {
      const SideSpec& sd = seg.side(side);
      out << static_cast<int>(side) << ' ' << std::abs(sd.ntyp) << ' ' << sd.mseg << ' ' << sd.msid << ' ' << sd.kseg
          << ' ' << sd.ksid << '\n';
      for (const Point& p : sd.points) out << p.x << ' ' << p.y << '\n';
    }
  }
  return out.str();
}

}  // namespace segwave::grid
