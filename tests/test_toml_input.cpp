// The strict TOML reader: the text guard in front of toml++, typed getters with ranges,
// unknown keys, side references and points, every problem with file:line, key and value,
// all thrown at once.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "segwave/core/error.hpp"
#include "toml_input.hpp"

using namespace segwave;
using namespace segwave::app;
using segwave::grid::Point;
using segwave::grid::Side;
using segwave::grid::SideRef;
namespace fs = std::filesystem;

namespace {

// The problems of finish() (or of parsing), or {} if there were none.
std::vector<std::string> problems_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

std::vector<std::string> guard(std::string_view text) { return check_toml_text(text, "g.toml"); }

// Exactly one problem, containing every fragment.
void expect_one(const std::vector<std::string>& problems, const std::vector<std::string>& fragments) {
  ASSERT_EQ(problems.size(), 1u) << (problems.empty() ? "no problem" : problems[0] + " ...");
  for (const auto& f : fragments)
    EXPECT_NE(problems[0].find(f), std::string::npos) << problems[0] << "\n  lacks: " << f;
}

}  // namespace

// --- the guard ----------------------------------------------------------------------

TEST(TomlGuard, RejectsTheInputsThatBreakToml33) {
  // U+032A outside a string: toml++ 3.3 reaches __builtin_unreachable looking for whitespace.
  expect_one(guard("\xcc\xaa"), {"g.toml:1:", "non-ASCII character outside a string or comment"});
  expect_one(guard("a = 1\nb\xd0\x88 = 2\n"), {"g.toml:2:", "non-ASCII"});  // U+0408 after a key
  // A table header that does not start with a name: an assumption toml++ 3.3 does not check.
  expect_one(guard("[&"), {"g.toml:1:", "a table header must be [name] or [[name]]", "'&'"});
  expect_one(guard("x = 1\n[+"), {"g.toml:2:", "'+'"});
  expect_one(guard("[[ ]"), {"table header", "']'"});
  expect_one(guard("[[\n"), {"the end of the line"});
  // A line-ending backslash in a """ string followed by U+00A7.
  expect_one(guard("s = \"\"\"\\\n\xc2\xa7\"\"\"\n"), {"g.toml:2:", "line-ending backslash"});
  expect_one(guard("s = \"\"\"\\  \t\xc2\xa7\"\"\"\n"), {"line-ending backslash"});
  expect_one(guard("s = \"\"\"\\\xc2\xa7\"\"\"\n"), {"backslash followed by a non-ASCII"});
  // A '}' where an array expects a value: toml++ 3.3 asserts (parse_value, !is_value_terminator).
  expect_one(guard("a = [1, }"), {"g.toml:1:", "'}' does not close the array"});
  expect_one(guard("a = [\n# c\n}"), {"g.toml:3:", "'}' does not close"});
  expect_one(guard("t = { a = 1 ]"), {"']' does not close the inline table"});
  expect_one(guard("a = 1 }"), {"'}' does not close anything"});
  EXPECT_TRUE(guard("a = [{ b = [1, 2] }, { c = \"]}\" }]\n[[t]]\nx = 1\n").empty());
  // A non-ASCII character in a value toml++ scans as a number, boolean or date (up to the
  // next whitespace, ',', ']', '}' or '#', quotes included): found by the fuzz target
  // toml_input (the two files as it found them, then reduced).
  for (const char* name : {"number_then_quote.toml", "number_then_bom.toml"}) {
    std::ifstream in(fs::path(SEGWAVE_SOURCE_DIR) / "tests" / "data" / "fuzz_toml_input" / name, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_GT(text.size(), 30u) << name;
    expect_one(guard(text), {"g.toml:2:", "a non-ASCII character in a value that is not a quoted string"});
  }
  expect_one(guard("a = 3\"\xc2\xa7\""), {"g.toml:1:", "not a quoted string"});
  expect_one(guard("a = [1, 2x\xc2\xa1]"), {"not a quoted string"});
  expect_one(guard("t = { a = true\xd0\x88 }"), {"not a quoted string"});
  expect_one(guard("d = 1979-05-27 \"\xc2\xa7\""), {"not a quoted string"});  // toml++ reads on after a date
  EXPECT_TRUE(guard("d = 1979-05-27 07:32:00Z # \xc2\xa7\na = [1, \"\xc2\xa7\", 2.5e3 ,\"\xc2\xa7\"]\n"
                    "t = { x = -inf, y = \"\xc2\xa7\" }\nd2 = 1979-05-27 # \xc2\xa7\n").empty());
  // Two quotes before the closing three belong to the string: what follows is outside.
  expect_one(guard("s = \"\"\"x\"\"\"\"\xc2\xa7\n"), {"non-ASCII character outside"});
  expect_one(guard("s = '''x'''''\xc2\xa7\n"), {"non-ASCII character outside"});
}

TEST(TomlGuard, RejectsInvalidUtf8NamingTheLine) {
  for (const char* bad : {"a = \"\xff\"", "a = \"\xc0\xaf\"", "a = \"\xed\xa0\x80\"", "a = \"\xf4\x90\x80\x80\"",
                          "a = \"\xe2\x82\"", "a = \"\x80\"", "# \xc3\n"})
    expect_one(guard(std::string("x = 1\n") + bad), {"g.toml:2:", "invalid UTF-8"});
}

TEST(TomlGuard, LimitsNestingAndDottedKeys) {
  std::string deep16 = "a = " + std::string(16, '[') + std::string(16, ']');
  EXPECT_TRUE(guard(deep16).empty());
  expect_one(guard("a = " + std::string(17, '[') + std::string(17, ']')), {"nested more than 16"});
  expect_one(guard("a = " + std::string(9, '[') + "{b = " + std::string(8, '[')), {"nested more than 16"});
  std::string key16 = "a";
  for (int k = 1; k < 16; ++k) key16 += ".a";
  EXPECT_TRUE(guard(key16 + " = 1").empty());
  expect_one(guard(key16 + ".a = 1"), {"more than 16 dotted parts"});
  expect_one(guard("[" + key16 + ".a]"), {"more than 16 dotted parts"});
  expect_one(guard("t = { " + key16 + ".b = 1 }"), {"more than 16 dotted parts"});
  // Dots in values (numbers, strings) are not key parts.
  EXPECT_TRUE(guard("p = [" + std::string(200, '1') +
                    ".5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, "
                    "12.5, 13.5, 14.5, 15.5, 16.5, 17.5]\nq = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r\"")
                  .empty());
}

TEST(TomlGuard, AcceptsNonAsciiInStringsAndCommentsAndAByteOrderMark) {
  const std::string text =
      "\xEF\xBB\xBF# caf\xc3\xa9\nname = \"D\xc3\xbc"
      "ncan \xc2\xa7 1983\" # \xe2\x82\xac\n"
      "lit = 'S\xc3\xa3o'\nml = \"\"\"\n\xc3\xa9t\xc3\xa9\"\"\"\n[\"t\xc3\xa9\"]\nk = 1\n";
  EXPECT_TRUE(guard(text).empty()) << guard(text)[0];
  TomlDocument doc = TomlDocument::parse(text, "u.toml");
  std::string name;
  doc.root().require("name", name);
  EXPECT_EQ(name, "D\xc3\xbcncan \xc2\xa7 1983");
}

// The guard is only stricter than TOML where toml++ 3.3 fails: every case file passes it.
TEST(TomlGuard, AcceptsEveryTomlFileOfTheCases) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SEGWAVE_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".toml") {
      std::ifstream in(e.path(), std::ios::binary);
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      const auto problems = guard(text);
      EXPECT_TRUE(problems.empty()) << e.path() << ": " << problems[0];
      EXPECT_NO_THROW(TomlDocument::parse(text, e.path().string())) << e.path();
      ++files;
    }
  EXPECT_GE(files, 15);
}

// --- typed getters ----------------------------------------------------------------------

TEST(TomlInput, WrongTypesAreErrorsNotDefaults) {
  TomlDocument doc = TomlDocument::parse("[free_surface]\nend_time = \"0.5\"\ndt = true\nsteps = 3.0\n", "c.toml");
  auto fs_ = doc.root().table("free_surface");
  ASSERT_TRUE(fs_);
  double end_time = 7, dt = 8;
  int steps = 9;
  EXPECT_FALSE(fs_->read("end_time", end_time, Bounds::left_open(0, 1e6)));
  EXPECT_FALSE(fs_->read("dt", dt, Bounds::positive()));
  EXPECT_FALSE(fs_->read("steps", steps, IntBounds::at_least(1)));
  EXPECT_EQ(end_time, 7);  // unchanged
  EXPECT_EQ(dt, 8);
  EXPECT_EQ(steps, 9);
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(
      p,
      (std::vector<std::string>{
          "c.toml:2: free_surface.end_time = \"0.5\": expected a number in (0, 1e6], found a string",
          "c.toml:3: free_surface.dt = true: expected a number > 0, found a boolean",
          "c.toml:4: free_surface.steps = 3: expected an integer in [1, 2147483647], found a floating-point number"}));
}

TEST(TomlInput, IntegersAreAcceptedAsRealsAndRangesNameTheirBounds) {
  TomlDocument doc = TomlDocument::parse("a = 2\nb = 0\nc = 1e30\nd = -1\ne = 1.0\nf = 0.0\n", "r.toml");
  TomlTable t = doc.root();
  double a = 0, b = 5, c = 5, d = 5, e = 5, f = 5;
  EXPECT_TRUE(t.read("a", a, Bounds::positive()));
  EXPECT_EQ(a, 2.0);
  EXPECT_FALSE(t.read("b", b, Bounds::left_open(0, 1)));
  EXPECT_FALSE(t.read("c", c, Bounds::left_open(0, 1e6)));
  EXPECT_FALSE(t.read("d", d, Bounds::non_negative()));
  EXPECT_FALSE(t.read("e", e, Bounds::right_open(0, 1)));
  EXPECT_TRUE(t.read("f", f, Bounds::closed(0, 1)));
  EXPECT_EQ(f, 0.0);
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p,
            (std::vector<std::string>{"r.toml:2: b = 0: must be in (0, 1]", "r.toml:3: c = 1e30: must be in (0, 1e6]",
                                      "r.toml:4: d = -1: must be >= 0", "r.toml:5: e = 1: must be in [0, 1)"}));
}

TEST(TomlInput, NonFiniteNumbersOnlyWhereAllowed) {
  TomlDocument doc = TomlDocument::parse("a = inf\nb = nan\nc = -inf\nd = inf\n", "n.toml");
  TomlTable t = doc.root();
  double a = 1, b = 1, c = 1, d = 1;
  EXPECT_FALSE(t.read("a", a, Bounds::positive()));
  EXPECT_FALSE(t.read("b", b));
  EXPECT_FALSE(t.read("c", c));
  EXPECT_TRUE(t.read("d", d, Bounds::positive().nonfinite_allowed()));
  EXPECT_TRUE(std::isinf(d));
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{"n.toml:1: a = inf: must be a finite number > 0",
                                         "n.toml:2: b = nan: must be a finite number",
                                         "n.toml:3: c = -inf: must be a finite number"}));
}

TEST(TomlInput, SixtyFourBitIntegersAreCheckedBeforeNarrowing) {
  TomlDocument doc = TomlDocument::parse("il = 4294967318\nevery = 4294967297\nbig = 4294967297\nneg = -3\n", "i.toml");
  TomlTable t = doc.root();
  int il = 5, every = 5, neg = 5;
  long long big = 0;
  EXPECT_FALSE(t.read("il", il, IntBounds::at_least(3)));
  EXPECT_FALSE(t.read("every", every, IntBounds::closed(1, 1000000)));
  EXPECT_TRUE(t.read("big", big));
  EXPECT_FALSE(t.read("neg", neg, IntBounds::at_least(0)));
  EXPECT_EQ(il, 5);
  EXPECT_EQ(every, 5);
  EXPECT_EQ(big, 4294967297LL);
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{"i.toml:1: il = 4294967318: must be in [3, 2147483647]",
                                         "i.toml:2: every = 4294967297: must be in [1, 1000000]",
                                         "i.toml:4: neg = -3: must be in [0, 2147483647]"}));
}

TEST(TomlInput, UnknownKeysAndTablesListWhatIsAllowed) {
  TomlDocument doc = TomlDocument::parse(
      "title = \"x\"\n[free_surface]\nend_time = 1.0\nmax_slop = 0.8\ncourant = 0.5\n[beeach]\nlength = 2\n"
      "[free_surface.filter]\nevery = 2\n",
      "u.toml");
  TomlTable root = doc.root();
  std::string title;
  root.read("title", title);
  auto f = root.table("free_surface");
  double end_time = 0, courant = 0, max_slope = 0;
  f->read("end_time", end_time);
  f->read("courant", courant);
  f->read("max_slope", max_slope);
  root.table("beach");
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{
                   "u.toml:6: [beeach]: unknown table (allowed at the top level: title, free_surface, beach)",
                   "u.toml:4: free_surface.max_slop = 0.8: unknown key (allowed in [free_surface]: end_time, courant, "
                   "max_slope)",
                   "u.toml:8: [free_surface.filter]: unknown table (allowed in [free_surface]: end_time, courant, "
                   "max_slope)"}));
}

TEST(TomlInput, MissingKeysAndAllProblemsAtOnce) {
  TomlDocument doc = TomlDocument::parse("[grid]\nfile = 3\n[run]\n", "m.toml");
  TomlTable root = doc.root();
  auto grid = root.table("grid", true);
  auto run = root.table("run", true);
  auto absent = root.table("output", true);
  EXPECT_FALSE(absent);
  std::string file;
  double end_time = 0;
  grid->require("file", file);
  run->require("end_time", end_time, Bounds::positive());
  std::string kind;
  run->require("kind", kind, {"steady", "free_surface"});
  try {
    doc.finish();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "m.toml");
    ASSERT_EQ(e.problems().size(), 4u) << e.what();
    EXPECT_EQ(e.problems()[0], "m.toml: output: missing (required)");
    EXPECT_EQ(e.problems()[1], "m.toml:2: grid.file = 3: expected a string, found an integer");
    EXPECT_EQ(e.problems()[2], "m.toml:3: run.end_time: missing (required in [run])");
    EXPECT_EQ(e.problems()[3], "m.toml:3: run.kind: missing (required in [run])");
  }
}

TEST(TomlInput, ChoicesBooleansAndStrings) {
  TomlDocument doc = TomlDocument::parse("type = \"wall\"\nok = \"yes\"\nname = \"n\"\nflag = true\n", "s.toml");
  TomlTable t = doc.root();
  std::string type = "fixed", name;
  bool ok = false, flag = false;
  EXPECT_FALSE(t.read("type", type, {"fixed", "match"}));
  EXPECT_EQ(type, "fixed");
  EXPECT_FALSE(t.read("ok", ok));
  EXPECT_TRUE(t.read("name", name));
  EXPECT_TRUE(t.read("flag", flag));
  EXPECT_TRUE(flag);
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{"s.toml:1: type = \"wall\": must be one of \"fixed\", \"match\"",
                                         "s.toml:2: ok = \"yes\": expected true or false, found a string"}));
}

TEST(TomlInput, PointsAndArraysOfNumbers) {
  TomlDocument doc = TomlDocument::parse(
      "c = [1, 2.5]\nbad = [1]\nnan_p = [nan, 1]\nname = [\"a\", 2]\n"
      "pts = [[0, 0], [1, 0.5], [2]]\nxs = [0.5, 1, inf]\ngood = [[0, 0], [1, 1]]\n",
      "p.toml");
  TomlTable t = doc.root();
  Point c, bad{9, 9}, nan_p, name;
  EXPECT_TRUE(t.read("c", c));
  EXPECT_EQ(c.x, 1.0);
  EXPECT_EQ(c.y, 2.5);
  EXPECT_FALSE(t.read("bad", bad));
  EXPECT_EQ(bad.x, 9.0);
  EXPECT_FALSE(t.read("nan_p", nan_p));
  EXPECT_FALSE(t.read("name", name));
  std::vector<Point> pts{{7, 7}}, good;
  EXPECT_FALSE(t.read("pts", pts));
  EXPECT_EQ(pts.size(), 1u);  // unchanged
  EXPECT_TRUE(t.read("good", good));
  ASSERT_EQ(good.size(), 2u);
  EXPECT_EQ(good[1].y, 1.0);
  std::vector<double> xs;
  EXPECT_FALSE(t.read("xs", xs, Bounds::positive()));
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{
                   "p.toml:2: bad = [1]: expected a point [x, y] of two numbers, found an array of 1 value",
                   "p.toml:3: nan_p = [nan, 1]: the coordinates must be finite numbers",
                   "p.toml:4: name = [\"a\", 2]: expected a point [x, y] of two numbers, found an array of 2 values",
                   "p.toml:5: pts[3] = [2]: expected a point [x, y] of two numbers, found an array of 1 value",
                   "p.toml:6: xs[3] = inf: must be a finite number > 0"}));
}

TEST(TomlInput, SideReferencesAreOneBasedPairsConvertedToSideRef) {
  TomlDocument doc = TomlDocument::parse(
      "sides = [[1, \"north\"], [2, \"West\"], [3, 2]]\nbody = [2, \"south\"]\n"
      "bad = [[0, \"north\"], [4, \"east\"], [1, \"up\"], [1], \"x\"]\nside = \"EAST\"\nside2 = 5\n",
      "s.toml");
  TomlTable t = doc.root();
  std::vector<SideRef> sides, bad;
  SideRef body;
  EXPECT_TRUE(t.read("sides", sides, 3));
  ASSERT_EQ(sides.size(), 3u);
  EXPECT_EQ(sides[0], (SideRef{0, Side::North}));
  EXPECT_EQ(sides[1], (SideRef{1, Side::West}));
  EXPECT_EQ(sides[2], (SideRef{2, Side::North}));
  EXPECT_TRUE(t.read("body", body, 3));
  EXPECT_EQ(body, (SideRef{1, Side::South}));
  EXPECT_FALSE(t.read("bad", bad, 3));
  Side side = Side::West, side2 = Side::West;
  EXPECT_TRUE(t.read("side", side));
  EXPECT_EQ(side, Side::East);
  EXPECT_FALSE(t.read("side2", side2));
  const auto p = problems_of([&] { doc.finish(); });
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], "s.toml:3: bad[1] = [0, \"north\"]: the segment must be 1..3 (the grid has 3)");
  EXPECT_EQ(p[1], "s.toml:3: bad[2] = [4, \"east\"]: the segment must be 1..3 (the grid has 3)");
  EXPECT_NE(p[2].find("bad[3] = [1, \"up\"]: the side must be \"east\", \"north\", \"west\" or \"south\""),
            std::string::npos)
      << p[2];
  EXPECT_NE(p[3].find("bad[4] = [1]: expected [segment, \"side\"]"), std::string::npos) << p[3];
  EXPECT_NE(p[4].find("bad[5] = \"x\": expected [segment, \"side\"]"), std::string::npos) << p[4];
  EXPECT_NE(p[5].find("s.toml:5: side2 = 5: expected a side"), std::string::npos) << p[5];
}

TEST(TomlInput, ArraysOfTablesNameTheirElements) {
  TomlDocument doc = TomlDocument::parse("[[segment]]\nil = 5\n[[segment]]\nil = 2\njl = 5\nkl = 1\n", "t.toml");
  std::vector<int> il;
  for (TomlTable seg : doc.root().tables("segment")) {
    int v = 0, jl = 0;
    seg.read("il", v, IntBounds::at_least(3));
    seg.read("jl", jl, IntBounds::at_least(3));
    il.push_back(v);
  }
  EXPECT_EQ(il, (std::vector<int>{5, 0}));
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p,
            (std::vector<std::string>{"t.toml:4: segment[2].il = 2: must be in [3, 2147483647]",
                                      "t.toml:6: segment[2].kl = 1: unknown key (allowed in [segment[2]]: il, jl)"}));
  // A single [segment] where [[segment]] is expected.
  TomlDocument one = TomlDocument::parse("[segment]\nil = 5\n", "t.toml");
  EXPECT_TRUE(one.root().tables("segment").empty());
  expect_one(problems_of([&] { one.finish(); }), {"t.toml:1: [segment]: expected [[segment]] tables"});
}

TEST(TomlInput, ProblemsOfTheCallerShareTheFormat) {
  TomlDocument doc =
      TomlDocument::parse("[side]\npoints = [[0, 0]]\nline = { from = [0, 0], to = [1, 0] }\n", "c.toml");
  auto side = doc.root().table("side");
  side->problem("points", "give one of points, line, arc");
  side->problem("the side has 2 shapes");
  Point from, to;
  side->table("line")->read("from", from);
  side->table("line")->read("to", to);
  const auto p = problems_of([&] { doc.finish(); });
  EXPECT_EQ(p, (std::vector<std::string>{"c.toml:2: side.points = [[0, 0]]: give one of points, line, arc",
                                         "c.toml:1: [side]: the side has 2 shapes"}));
}

TEST(TomlInput, SyntaxErrorsAndFilesThatAreNotTomlNameTheFile) {
  expect_one(problems_of([] { TomlDocument::parse("a = 1\nb = \n", "x.toml"); }), {"x.toml:2:"});
  expect_one(problems_of([] { TomlDocument::parse("a = 1\na = 2\n", "x.toml"); }), {"x.toml:2:", "redefine"});
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "toml_input";
  fs::remove_all(dir);
  fs::create_directories(dir / "case.toml");
  expect_one(problems_of([&] { TomlDocument::parse_file(dir / "case.toml"); }), {"case.toml: is a directory, not a TOML file"});
  expect_one(problems_of([&] { TomlDocument::parse_file(dir / "none.toml"); }), {"none.toml: cannot read the TOML file: No such file or directory"});
  std::ofstream(dir / "ok.toml") << "a = 1.5\n";
  TomlDocument doc = TomlDocument::parse_file(dir / "ok.toml");
  double a = 0;
  doc.root().require("a", a);
  EXPECT_EQ(a, 1.5);
  EXPECT_NO_THROW(doc.finish());
}

TEST(TomlInput, OverridesReplaceValuesAndNameTheirSource) {
  TomlDocument doc =
      TomlDocument::parse("[free_surface]\nend_time = 1.0\ndt = 0.1\n[grid]\nfile = \"g.inp\"\n", "o.toml");
  doc.set("free_surface.end_time=2.5");
  doc.set("beach.length = 3");  // a table that was not there
  doc.set("free_surface.dt=\"0.2\"");
  auto f = doc.root().table("free_surface");
  double end_time = 0, dt = 0, length = 0;
  EXPECT_TRUE(f->read("end_time", end_time));
  EXPECT_EQ(end_time, 2.5);
  EXPECT_FALSE(f->read("dt", dt));
  EXPECT_TRUE(doc.root().table("beach")->read("length", length));
  EXPECT_EQ(length, 3.0);
  std::string file;
  doc.root().table("grid")->read("file", file);
  EXPECT_EQ(file, "g.inp");
  expect_one(problems_of([&] { doc.finish(); }), {"--set:1: free_surface.dt = \"0.2\": expected a number"});
  // A path through a value, and an assignment that is not TOML.
  expect_one(problems_of([&] { doc.set("grid.file.name=1"); }), {"--set", "grid.file is a string", "not a table"});
  expect_one(problems_of([&] { doc.set("end_time"); }), {"--set:1:"});
  expect_one(problems_of([&] { doc.set("[&"); }), {"--set:1:", "table header"});
}
