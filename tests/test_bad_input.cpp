// Bad input through the `segwave` program itself (a child process, so that an abort or an
// uncaught exception is seen as such): every row runs the program on an input under
// tests/bad_input/ and checks exit status 1, a message naming the file and line, key or
// value, and that --out holds no file afterwards.
//
// Adding a case: put the input under tests/bad_input/<reader>/ and add a row to rows()
// below. In the arguments and the expected fragments, {in} is the input's path, {data}
// tests/bad_input and {out} the row's output directory. Every file under tests/bad_input
// must be the input of a row (a test checks it).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

struct BadInput {
  std::string name;                 ///< test name (letters, digits, _)
  std::string input;                ///< the input, relative to tests/bad_input
  std::vector<std::string> args;    ///< segwave's arguments
  std::vector<std::string> expect;  ///< fragments the error output must contain
  std::vector<std::string> env{};   ///< NAME=value added to the environment
};

// `segwave grid <input> --out <out>`: the grid inputs (decks and TOML grid cases).
BadInput grid(std::string name, std::string input, std::vector<std::string> expect, std::vector<std::string> env = {}) {
  return {std::move(name), std::move(input), {"grid", "{in}", "--out", "{out}"}, std::move(expect), std::move(env)};
}

// `segwave grid --restart <input> --out <out>`.
BadInput restart(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"grid", "--restart", "{in}", "--out", "{out}"}, std::move(expect)};
}

std::vector<BadInput> rows() {
  return {
      // INMESH decks (grid/src/deck.cpp, grid/src/validate.cpp)
      grid("deck_il_1e9", "deck/il_1e9.inp", {"{in}:2: segment 1: IL = 1000000000, JL = 5: 5000000000 points, more than the 67108864 a segment may have"}),
      grid("deck_il_2e9", "deck/il_2e9.inp", {"{in}:2: segment 1: IL = 2000000000, JL = 5: 10000000000 points"}),
      grid("deck_il_3e9", "deck/il_3e9.inp", {"{in}:2: '3e9' is out of the range of an integer (-2147483648 to 2147483647) for IL of card (2) of segment 1"}),
      grid("deck_100000_squared", "deck/torus_100000.inp", {"{in}:2: segment 1: IL = 100000, JL = 100000: 10000000000 points"}),
      grid("deck_total_points", "deck/total_points.inp", {"{in}: the grid has 72000000 points in its 2 segments, more than the 67108864 a grid may have"}, {"SEGWAVE_MEMORY_LIMIT=1024T"}),
      grid("deck_memory", "deck/memory.inp", {"{in}:2: segment 1: IL = 3000, JL = 3000: generating it needs about", "more than the 1.0 GiB available (SEGWAVE_MEMORY_LIMIT)"}, {"SEGWAVE_MEMORY_LIMIT=1G"}),
      grid("deck_is_a_directory", "deck", {"{in}: is a directory, not a deck"}),
      grid("deck_missing", "deck/no_such_deck.inp", {"{in}: cannot read the deck: No such file or directory"}),
      grid("deck_whole_number", "deck/il_fraction.inp", {"{in}:2: '5.5' is not a whole number (IL of card (2) of segment 1)"}),
      grid("deck_too_small", "deck/il_2.inp", {"{in}:2: segment 1: IL = 2, JL = 5: each must be 3 or more"}),
      grid("deck_double_range", "deck/e1_1e400.inp", {"{in}:1: '1e400' is out of the range of a double (E1 of card (1))"}),
      grid("deck_not_a_number", "deck/not_a_number.inp", {"{in}:4: 'zero' is not a number (y of boundary point 2 of 5 of segment 1, side 1 (East))"}),
      grid("deck_truncated", "deck/truncated.inp", {"{in}:4: the deck ends (after this line) where x of boundary point 5 of 5 of segment 1, side 1 (East) was expected"}),
      grid("deck_max_iterations", "deck/max_0.inp", {"{in}:1: MAX = 0 must be at least 1"}),
      grid("deck_init", "deck/int_2.inp", {"{in}:1: INT = 2 must be 0 (initial run) or 1 (restart)"}),
      grid("deck_side_number", "deck/nsid_7.inp", {"{in}:3: segment 1: NSID = 7 is not a side"}),
      // restart files (grid/src/restart.cpp)
      restart("restart_not_restart", "restart/not_restart.sgw", {"{in}:1: not a segwave restart file (first line 'segwave-checkpoint 1')"}),
      restart("restart_no_mesh", "restart/no_mesh.sgw", {"{in}: no 'mesh' section"}),
      restart("restart_huge", "restart/huge.sgw", {"{in}:3: segment 1: IL = 30000, JL = 30000: 900000000 points, more than the 67108864"}),
      restart("restart_invalid_grid", "restart/invalid_grid.sgw", {"{in}:7: segment 1, side 4 (South): matched to segment 1, side 3 (West)"}),
      restart("restart_block_size", "restart/block_size.sgw", {"{in}: mesh block 1 should be 5 x 5"}),
      restart("restart_not_finite", "restart/not_finite.sgw", {"{in}: mesh block 1: point 2 is missing or not a finite number"}),
      restart("restart_truncated", "restart/truncated.sgw", {"{in}: mesh block 1: point 9 is missing or not a finite number"}),
      restart("restart_is_a_directory", "restart", {"{in}: is a directory, not a restart file"}),
      // TOML grid cases (cases/src/grid_input.cpp through the strict reader)
      grid("toml_unknown_key", "grid_toml/unknown_key.toml", {"{in}:4: sor.tolerence = 1e-6: unknown key (allowed in [sor]: e1, e2, max_iterations, relaxation)"}),
      grid("toml_unknown_table", "grid_toml/unknown_table.toml", {"{in}:15: [segment[1].esat]: unknown table (allowed in [segment[1]]: il, jl, east, north, west, south)", "{in}:1: segment[1].east: missing (required in [segment[1]])"}),
      grid("toml_wrong_type", "grid_toml/wrong_type.toml", {"{in}:2: segment[1].il = \"13\": expected an integer in [3, 2147483647], found a string"}),
      grid("toml_64_bit", "grid_toml/il_64_bit.toml", {"{in}:2: segment[1].il = 4294967318: must be in [3, 2147483647]"}),
      grid("toml_20000_squared", "grid_toml/20000_squared.toml", {"{in}:2: segment[1].il = 20000: IL = 20000, JL = 20000: 400000000 points, more than the 67108864 a segment may have"}),
      grid("toml_not_finite", "grid_toml/not_finite.toml", {"{in}:7: segment[1].south.points[2] = [nan, 0]: the coordinates must be finite numbers"}),
      grid("toml_table_header", "grid_toml/table_header.toml", {"{in}:3: a table header must be [name] or [[name]] (found '&' after the '[')"}),
      grid("toml_non_ascii", "grid_toml/non_ascii.toml", {"{in}:3: a non-ASCII character outside a string or comment"}),
      grid("toml_bad_side", "grid_toml/bad_side.toml", {"{in}:18: segment[1].east.side = \"eest\": expected a side \"east\", \"north\", \"west\" or \"south\" (or 1..4)"}),
      grid("toml_side_type", "grid_toml/side_type.toml", {"{in}:5: segment[1].south.type = \"wall\": must be one of \"fixed\", \"match\""}),
      grid("toml_arc_radius", "grid_toml/arc_radius.toml", {"{in}:7: segment[1].south.arc.radius = -1: must be > 0"}),
      grid("toml_relaxation", "grid_toml/relaxation.toml", {"{in}:2: sor.relaxation = 2.5: must be in (0, 2)"}),
      grid("toml_syntax", "grid_toml/syntax.toml", {"{in}:4:"}),
      grid("toml_two_shapes", "grid_toml/two_shapes.toml", {"{in}:4: [segment[1].south]: a fixed side needs exactly one of points, line, arc (found 2)"}),
  };
}

fs::path data_dir() { return fs::path(SEGWAVE_SOURCE_DIR) / "tests" / "bad_input"; }

std::string substitute(std::string s, const fs::path& in, const fs::path& out) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", in.string()},
                                   {"{data}", data_dir().string()},
                                   {"{out}", out.string()}})
    for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct ProgramRun {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
};

// Runs the segwave program with args and extra environment, stdout/stderr into files of dir.
ProgramRun run_program(const std::vector<std::string>& args, const std::vector<std::string>& env, const fs::path& dir) {
  std::vector<std::string> argv_s{SEGWAVE_PROGRAM};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s(env.begin(), env.end());
  for (char** e = environ; *e; ++e) env_s.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string out_file = (dir / "stdout.txt").string(), err_file = (dir / "stderr.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ProgramRun r;
  if (posix_spawn(&pid, SEGWAVE_PROGRAM, &actions, nullptr, argv.data(), envp.data()) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

// Regular files under dir (none if it does not exist).
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  if (fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (!e.is_directory()) files.push_back(e.path().string());
  return files;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

}  // namespace

TEST_P(BadInputTest, ExitsWithStatus1NamingTheProblemAndWritesNothing) {
  const BadInput& row = GetParam();
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "bad_input" / row.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path in = data_dir() / row.input, out = dir / "out";
  std::vector<std::string> args;
  for (const auto& a : row.args) args.push_back(substitute(a, in, out));
  const ProgramRun r = run_program(args, row.env, dir);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  for (const auto& f : row.expect) {
    const std::string fragment = substitute(f, in, out);
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr:\n" << r.err << "lacks:\n" << fragment;
  }
  EXPECT_EQ(files_under(out), std::vector<std::string>{}) << "partial output in " << out;
}

INSTANTIATE_TEST_SUITE_P(Rows, BadInputTest, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<BadInput>& row) { return row.param.name; });

TEST(BadInputTable, EveryInputIsARowAndEveryRowIsDistinct) {
  std::set<std::string> used, names;
  for (const BadInput& row : rows()) {
    used.insert(row.input);
    EXPECT_TRUE(names.insert(row.name).second) << "two rows named " << row.name;
  }
  for (const auto& e : fs::recursive_directory_iterator(data_dir()))
    if (e.is_regular_file()) {
      const std::string rel = fs::relative(e.path(), data_dir()).string();
      EXPECT_TRUE(used.count(rel)) << "tests/bad_input/" << rel << " is not the input of any row";
    }
  EXPECT_GE(rows().size(), 25u);
}
