// INMESH deck errors through the `segwave grid` command: every error class
// stops the run with a non-zero status, a message naming the line, the segment and the
// side, and nothing written in the --out directory. Plus: TOML and deck routes give
// identical grids; a restart of a converged run without modifications converges at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "grid_input.hpp"
#include "segwave/grid/deck.hpp"

namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("segwave_test_deck_" + name);
  fs::remove_all(d);
  return d;
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file);
  for (const auto& l : lines) out << l << '\n';
}

/// mesh1.inp (cases/mesh1) with line `n` (1-based) replaced, or erased when `text` is
/// empty and erase is set. Layout of a segment: card (2), then East card (3) (matched),
/// North card (3) + 10 points, West card (3), South card (3) + 10 points: 25 lines.
/// Segment s starts at line 2 + 25 (s - 1) (index 1 + 25 (s - 1)).
const std::vector<std::string>& mesh1_lines() {
  static const auto lines = read_lines(fs::path(SEGWAVE_SOURCE_DIR) / "cases/mesh1/mesh1.inp");
  return lines;
}

struct Failure {
  int status = 0;
  std::string err;
  bool out_dir_exists = true;
};

Failure run_bad_deck(const std::string& name, std::vector<std::string> lines) {
  const fs::path dir = tmp(name);
  fs::create_directories(dir);
  const fs::path deck = dir / (name + ".inp");
  write_lines(deck, lines);
  const fs::path out_dir = dir / "out";
  std::ostringstream out, err;
  Failure f;
  f.status = segwave::app::run_segwave({"grid", deck.string(), "--out", out_dir.string()}, out, err);
  f.err = err.str();
  f.out_dir_exists = fs::exists(out_dir);
  return f;
}

void expect_error(const Failure& f, const std::string& line_tag, const std::vector<std::string>& fragments) {
  EXPECT_NE(f.status, 0);
  EXPECT_FALSE(f.out_dir_exists) << "nothing may be written for a bad deck";
  EXPECT_NE(f.err.find(line_tag), std::string::npos) << "expected '" << line_tag << "' in:\n" << f.err;
  for (const auto& frag : fragments) EXPECT_NE(f.err.find(frag), std::string::npos) << "expected '" << frag << "' in:\n" << f.err;
}

TEST(DeckFile, LayoutOfTheBaseDeckIsAsAssumed) {
  const auto& L = mesh1_lines();
  ASSERT_EQ(L.size(), 1u + 8u * 25u);
  EXPECT_EQ(L[1], "1 10 17");
  EXPECT_EQ(L[2], "1 0 2 3 0 0");
  EXPECT_EQ(L[26], "2 10 17");
  EXPECT_EQ(L[27], "1 0 3 3 0 0");
}

TEST(DeckErrors, TruncatedDeckNamesTheLastLineSegmentAndSide) {
  auto L = mesh1_lines();
  L.resize(L.size() - 3);  // segment 8's South data loses its last 3 points
  const auto f = run_bad_deck("truncated", L);
  expect_error(f, "truncated.inp:198:", {"deck ends", "boundary point 8 of 10", "segment 8, side 4 (South)"});
}

TEST(DeckErrors, MissingCard3NamesLineAndSegment) {
  auto L = mesh1_lines();
  L.erase(L.begin() + 14);  // segment 1's West card (3) "3 0 8 1 0 0" (line 15)
  const auto f = run_bad_deck("missing_card", L);
  // The South card (3) and its data come third; segment 2's card (2) "2 10 17" (now
  // line 26) is then read as the fourth card (3) of segment 1: North a second time.
  expect_error(f, "missing_card.inp:26:", {"segment 1, side 2 (North)", "defined twice", "card (3) of this segment missing"});
}

TEST(DeckErrors, DataCountNotMatchingIlNamesTheSegmentAndSide) {
  auto L = mesh1_lines();
  L.erase(L.begin() + 9);  // one of the 10 North points of segment 1 (line 10)
  const auto f = run_bad_deck("count", L);
  // The West card (3) "3 0 8 1 0 0" gives the 10th point (3, 0); then "8" is read as
  // NSID of the third card (3), at line 14: the hint names North, the short side.
  expect_error(f, "count.inp:14:", {"segment 1", "boundary data of segment 1, side 2 (North) longer or shorter"});
}

TEST(DeckErrors, MatchToASideWithAnotherNumberOfPoints) {
  auto L = mesh1_lines();
  // Segment 2 gets JL = 16: its East/West sides have 16 points, segment 1's East 17.
  L[26] = "2 10 16";
  const auto f = run_bad_deck("npoints", L);
  expect_error(f, "npoints.inp:3:", {"segment 1, side 1 (East)", "17 points", "segment 2, side 3 (West)", "16"});
}

TEST(DeckErrors, NonSymmetricMatch) {
  auto L = mesh1_lines();
  L[2] = "1 0 3 3 0 0";  // segment 1 East -> segment 3 West, but 3 West -> 2 East
  const auto f = run_bad_deck("nonsym", L);
  expect_error(f, "nonsym.inp:3:", {"segment 1, side 1 (East)", "segment 3, side 3 (West)"});
}

TEST(DeckErrors, UnknownSideNumberInMatch) {
  auto L = mesh1_lines();
  L[2] = "1 0 2 5 0 0";
  const auto f = run_bad_deck("msid", L);
  expect_error(f, "msid.inp:3:", {"segment 1, side 1 (East)", "MSID = 5"});
}

TEST(DeckErrors, UnknownSideNumberInCard3) {
  auto L = mesh1_lines();
  L[2] = "7 0 2 3 0 0";
  const auto f = run_bad_deck("nsid", L);
  expect_error(f, "nsid.inp:3:", {"segment 1", "NSID = 7"});
}

TEST(DeckErrors, NonNumberNamesLineSegmentAndSide) {
  auto L = mesh1_lines();
  L[6] = "2.9 -0.5O";  // letter O for zero: point 3 of segment 1's North side (line 7)
  const auto f = run_bad_deck("nan", L);
  expect_error(f, "nan.inp:7:", {"'-0.5O' is not a number", "boundary point 3 of 10", "segment 1, side 2 (North)"});
}

TEST(DeckErrors, BadControlCardInRestartNamesLine) {
  const fs::path dir = tmp("badmods");
  std::ostringstream out, err;
  ASSERT_EQ(segwave::app::run_segwave({"grid", (fs::path(SEGWAVE_SOURCE_DIR) / "cases/mesh1/mesh1.inp").string(),
                                       "--out", (dir / "m1").string()},
                                      out, err),
            0)
      << err.str();
  write_lines(dir / "mods.inp", {"1e-3 1e-6 100 1.5 1", "1 2 1 2", "9 4 1 4"});
  const int status = segwave::app::run_segwave(
      {"grid", "--restart", (dir / "m1/restart.sgw").string(), (dir / "mods.inp").string(), "--out",
       (dir / "m2").string()},
      out, err);
  EXPECT_NE(status, 0);
  EXPECT_FALSE(fs::exists(dir / "m2"));
  EXPECT_NE(err.str().find("mods.inp:3: card (5) 9 4 1 4: segment 9 does not exist (1..8)"), std::string::npos)
      << err.str();
}

// ---- Free format and reversed data (NTYP < 0) give the same grid -------------------

std::string grid_of_deck(const std::string& name, const std::vector<std::string>& lines) {
  const fs::path dir = tmp(name);
  fs::create_directories(dir);
  write_lines(dir / (name + ".inp"), lines);
  std::ostringstream out, err;
  const int status =
      segwave::app::run_segwave({"grid", (dir / (name + ".inp")).string(), "--out", (dir / "out").string()}, out, err);
  EXPECT_EQ(status, 0) << err.str();
  return slurp(dir / "out/grid.xyz");
}

TEST(DeckFormat, LineBreaksCommasAndReversedDataGiveTheSameGrid) {
  const auto& L = mesh1_lines();
  const std::string reference = grid_of_deck("format_ref", L);
  ASSERT_GT(reference.size(), 10000u);
  // 1. All numbers on three lines, separated by commas and tabs.
  std::string all;
  for (const auto& l : L) all += l + " ";
  for (char& c : all)
    if (c == ' ') c = ',';
  const std::size_t third = all.size() / 3;
  const std::size_t a = all.find(',', third), b = all.find(',', 2 * third);
  std::vector<std::string> free_format{all.substr(0, a), all.substr(a + 1, b - a - 1) + "\t", all.substr(b + 1)};
  EXPECT_EQ(grid_of_deck("format_free", free_format), reference);
  // 2. Segment 1's North data given east to west with NTYP = -1 (lines 4..14).
  std::vector<std::string> rev = L;
  ASSERT_EQ(rev[3], "2 1 0 0 0 0");
  rev[3] = "2 -1 0 0 0 0";
  std::reverse(rev.begin() + 4, rev.begin() + 14);
  ASSERT_NE(rev[4], L[4]);
  EXPECT_EQ(grid_of_deck("format_reversed", rev), reference);
  // 3. The same data reversed but NTYP kept +1 is a different (here: invalid) problem:
  //    the North side's corners no longer meet the matched neighbours' data.
  rev[3] = "2 1 0 0 0 0";
  const auto f = run_bad_deck("format_reversed_wrong", rev);
  EXPECT_NE(f.status, 0);
}

// ---- Same grid from a TOML case and from a deck --------------------------------------

TEST(DeckAndToml, SameGridFromBothRoutes) {
  const fs::path dir = tmp("toml_vs_deck");
  fs::create_directories(dir);
  const fs::path toml = fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml";
  // The deck of the same problem (free format, as a user would write it).
  const auto spec = segwave::app::read_grid_input(toml);
  ASSERT_EQ(spec.n_segments(), 2);
  std::ofstream(dir / "quarter_annulus.inp") << segwave::grid::format_deck(spec);
  std::ostringstream out, err;
  ASSERT_EQ(segwave::app::run_segwave({"grid", toml.string(), "--out", (dir / "toml").string()}, out, err), 0)
      << err.str();
  ASSERT_EQ(segwave::app::run_segwave(
                {"grid", (dir / "quarter_annulus.inp").string(), "--out", (dir / "deck").string()}, out, err),
            0)
      << err.str();
  const std::string a = slurp(dir / "toml/grid.xyz"), b = slurp(dir / "deck/grid.xyz");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  // The deck reads back into the same spec (sizes, side types, point data).
  const auto deck = segwave::grid::read_deck(dir / "quarter_annulus.inp");
  ASSERT_EQ(deck.spec.n_segments(), 2);
  EXPECT_EQ(deck.spec.segment(1).il, 13);
  EXPECT_EQ(deck.spec.segment(2).il, 8);
  EXPECT_EQ(deck.spec.segment(1).side(segwave::grid::Side::West).points.size(), 17u);
}

// ---- Restart of a converged run without modifications ---------------------------------

TEST(Restart, ConvergedRunRestartsInOneIteration) {
  const fs::path dir = tmp("restart_nomods");
  std::ostringstream out, err;
  ASSERT_EQ(segwave::app::run_segwave({"grid", (fs::path(SEGWAVE_SOURCE_DIR) / "cases/mesh1/mesh1.inp").string(),
                                       "--out", (dir / "a").string()},
                                      out, err),
            0);
  ASSERT_EQ(segwave::app::run_segwave({"grid", "--restart", (dir / "a/restart.sgw").string(), "--out",
                                       (dir / "b").string()},
                                      out, err),
            0)
      << err.str();
  const auto qa = nlohmann::json::parse(slurp(dir / "a/quality.json"));
  const auto qb = nlohmann::json::parse(slurp(dir / "b/quality.json"));
  // The cold run does real work (Newton-Krylov from the transfinite start: 7 iterations).
  EXPECT_GT(qa["iterations"].get<int>(), 5);
  EXPECT_TRUE(qb["converged"].get<bool>());
  EXPECT_EQ(qb["iterations"].get<int>(), 1);
  EXPECT_LT(qb["final_max_change"].get<double>(), 1e-9);
}

}  // namespace
