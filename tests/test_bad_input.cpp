// Bad input through the `segwave` program itself (a child process, so that an abort or an
// uncaught exception is seen as such): every row runs the program on an input under
// tests/bad_input/ and checks exit status 1, a message naming the file and line, key or
// value, and that --out holds no file afterwards. Then an --out that cannot be written
// (a directory without write permission, run as an unprivileged user when the test runs
// as root; a read-only file system).
//
// Adding a case: put the input under tests/bad_input/<reader>/ and add a row to rows()
// below. In the arguments and the expected fragments, {in} is the input's path, {data}
// tests/bad_input and {out} the row's output directory. Every file under tests/bad_input
// must be the input of a row (a test checks it).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <grp.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mount_namespace.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

struct BadInput {
  std::string name;                 ///< test name (letters, digits, _)
  std::string input;                ///< the input, relative to tests/bad_input
  std::vector<std::string> args;    ///< segwave's arguments
  std::vector<std::string> expect;  ///< fragments the error output must contain
  std::vector<std::string> env{};   ///< NAME=value added to the environment
  int status = 1;                   ///< the exit status (2: the command line itself is wrong)
};

// `segwave grid <input> --out <out>`: the grid inputs (decks and TOML grid cases).
BadInput grid(std::string name, std::string input, std::vector<std::string> expect, std::vector<std::string> env = {}) {
  return {std::move(name), std::move(input), {"grid", "{in}", "--out", "{out}"}, std::move(expect), std::move(env)};
}

// `segwave grid --restart <input> --out <out>`.
BadInput restart(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"grid", "--restart", "{in}", "--out", "{out}"}, std::move(expect)};
}

// `segwave run <input> --out <out>`: free-surface and steady cases.
BadInput run(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"run", "{in}", "--out", "{out}"}, std::move(expect)};
}

// `segwave run <tank case> --resume <input> --out <out>`: checkpoints.
BadInput resume(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input),
          {"run", "{data}/../../cases/standing_wave_tank/standing_wave_tank.toml", "--resume", "{in}", "--out", "{out}"},
          std::move(expect)};
}

// `segwave body-grid <input> --out <out>`.
BadInput body_grid(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"body-grid", "{in}", "--out", "{out}"}, std::move(expect)};
}

// `segwave linear <input> --out <out>`.
BadInput linear(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"linear", "{in}", "--out", "{out}"}, std::move(expect)};
}

// `segwave algebraic --input <input> --out <out> --no-png`.
BadInput algebraic(std::string name, std::string input, std::vector<std::string> expect) {
  return {std::move(name), std::move(input), {"algebraic", "--input", "{in}", "--out", "{out}", "--no-png"}, std::move(expect)};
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
      // Free-surface cases (cases/src/free_surface_case.cpp, through the strict TOML reader)
      run("fs_unknown_key", "free_surface/unknown_key.toml", {"{in}:8: free_surface.max_slop = 0.8: unknown key (allowed in [free_surface]: gravity, speed"}),
      run("fs_end_time_string", "free_surface/end_time_string.toml", {"{in}:8: free_surface.end_time = \"0.5\": expected a number in (0, 1e6], found a string"}),
      run("fs_end_time_inf", "free_surface/end_time_inf.toml", {"{in}:8: free_surface.end_time = inf: must be a finite number in (0, 1e6]"}),
      run("fs_end_time_1e30", "free_surface/end_time_1e30.toml", {"{in}:8: free_surface.end_time = 1e30: must be in (0, 1e6]"}),
      run("fs_courant_0", "free_surface/courant_0.toml", {"{in}:8: free_surface.courant = 0: must be in (0, 1]"}),
      run("fs_courant_negative", "free_surface/courant_negative.toml", {"{in}:8: free_surface.courant = -0.5: must be in (0, 1]"}),
      run("fs_dt_inf", "free_surface/dt_inf.toml", {"{in}:8: free_surface.dt = inf: must be a finite number in [0, 1000]"}),
      run("fs_dt_nan", "free_surface/dt_nan.toml", {"{in}:8: free_surface.dt = nan: must be a finite number in [0, 1000]"}),
      run("fs_dt_string", "free_surface/dt_string.toml", {"{in}:8: free_surface.dt = \"0.0113\": expected a number in [0, 1000], found a string"}),
      run("fs_output_every_64_bit", "free_surface/output_every_64_bit.toml", {"{in}:8: free_surface.output_every = 4294967297: must be in [1, 2147483647]"}),
      run("fs_amplitude_nan", "free_surface/amplitude_nan.toml", {"{in}:7: free_surface.amplitude = nan: must be a finite number in [-1000, 1000]"}),
      run("fs_filter_points_6", "free_surface/filter_points_6.toml", {"{in}:8: free_surface.filter_points = 6: the smoothing filter has 5 or 7 points"}),
      run("fs_laplace_solver_unknown", "free_surface/laplace_solver_unknown.toml", {"{in}:8: free_surface.laplace_solver = \"multigrid\": must be one of \"kept_factor\", \"amg\", \"direct\""}),
      run("fs_too_many_steps", "free_surface/too_many_steps.toml", {"{in}: free_surface.end_time = 1e+06 s with dt = 1e-06 s is 1e+12 steps (at most 1e+09"}),
      run("fs_grid_typo", "free_surface/grid_typo.toml", {"{in}:4: grid.tolerence = 1e-9: unknown key (allowed in [grid]: input, roles, surface, body, wake"}),
      run("fs_grid_missing", "free_surface/grid_missing.toml", {"{in}:2: grid.input = \"no_such_grid.toml\": {data}/free_surface/no_such_grid.toml: cannot read the TOML file: No such file or directory"}),
      run("fs_no_grid_table", "free_surface/no_grid_table.toml", {"{in}: grid: missing (required)"}),
      run("fs_surface_segment_3", "free_surface/surface_segment_3.toml", {"{in}:3: grid.surface[2] = [3, \"north\"]: the segment must be 1..2 (the grid has 2)"}),
      run("fs_surface_string", "free_surface/surface_string.toml", {"{in}:3: grid.surface = \"north\": unknown role (roles: free_surface, body, wake, inflow, outflow, bottom)"}),
      run("fs_role_unknown", "free_surface/role_unknown.toml", {"{in}:3: grid.surface[2] = \"top\": unknown role (roles: free_surface, body, wake, inflow, outflow, bottom)"}),
      run("fs_role_not_in_grid", "free_surface/role_not_in_grid.toml", {"{in}:3: grid.body = \"body\": the grid has no body sides (roles from [grid.roles]: free_surface, bottom)"}),
      run("fs_surface_matched_side", "free_surface/surface_matched_side.toml", {"{in}:3: grid.surface = [[1, \"east\"]]: segment 1 side East of", "tank_grid.toml is a matched side"}),
      run("fs_table_typo", "free_surface/table_typo.toml", {"{in}:5: [free_surfce]: unknown table (allowed at the top level: stream, grid, body, boundary, wake)"}),
      run("fs_beach_length_0", "free_surface/beach_length_0.toml", {"{in}:11: beach[1].end = 1: equals start (a beach has a length)"}),
      run("fs_momentum_flux_section_upstream", "free_surface/momentum_flux_section_upstream.toml", {"{in}: 2 problems", "{in}:11: momentum_flux.sections = [1.5, 0.5]: a section at x = 0.500000 m is not downstream of upstream = 1.000000 m", "{in}:11: momentum_flux.sections = [1.5, 0.5]: the momentum-flux drag needs a body (grid.body)"}),
      run("fs_reference_kind", "free_surface/reference_kind.toml", {"{in}:10: reference.kind = \"standing\": must be one of \"standing_wave\", \"cylinder\", \"duncan\""}),
      run("fs_body_grid_too_shallow", "free_surface/body_grid_too_shallow.toml", {"{in}: [body_grid]: the body's top is 0.03298 below the surface: with near-body layers of 0.008245 the top block would be 0.02473 high, less than the surface spacing 0.04: deepen the body or refine surface_spacing"}),
      // Body grids from parameters (grid/src/body_grid.cpp, cases/src/body_grid_input.cpp): a parameter set that cannot be gridded
      body_grid("body_grid_above_surface", "body_grid/above_surface.toml", {"{in}: 1 problem", "[body_grid]: NACA 0012 reaches y = 0.01202, above the still surface (depth 0.005 for chord 0.203 at 5 deg)"}),
      body_grid("body_grid_thin_top_block", "body_grid/thin_top_block.toml", {"[body_grid]: the body's top is 0.03298 below the surface", "deepen the body or refine surface_spacing"}),
      body_grid("body_grid_too_few_body_points", "body_grid/too_few_body_points.toml", {"[body_grid]: body_points = 26 leaves -76 intervals for the leading- and trailing-edge zones after the surfaces' middles (51 each, set by surface spacing 0.005): need >= 12"}),
      body_grid("body_grid_unknown_key", "body_grid/unknown_key.toml", {"{in}:2: body_grid.body_point = 96: unknown key (allowed in [body_grid]: section, digits"}),
      // Steady cases (cases/src/run_command.cpp)
      run("steady_unknown_key", "steady/unknown_key.toml", {"{in}:10: body.chrod = 1: unknown key (allowed in [body]: section, digits"}),
      run("steady_speed_0", "steady/speed_0.toml", {"{in}:2: stream.speed = 0: must not be 0"}),
      run("steady_speed_string", "steady/speed_string.toml", {"{in}:2: stream.speed = \"fast\": expected a number in [-1000, 1000], found a string"}),
      run("steady_alpha_nan", "steady/alpha_nan.toml", {"{in}:8: body.alpha_deg = nan: must be a finite number in (-90, 90)"}),
      run("steady_points_64_bit", "steady/points_64_bit.toml", {"{in}:9: body.points = 1099511627776: must be in [16, 1048576]"}),
      run("steady_condition_unknown", "steady/condition_unknown.toml", {"{in}:24: boundary[2].condition = \"slip\": must be one of \"body\", \"wall\""}),
      {"steady_resume", "steady/resume_steady.toml", {"run", "{in}", "--resume", "{data}/checkpoint/other_case.txt", "--out", "{out}"}, {"{in}: --resume {data}/checkpoint/other_case.txt: a steady case (no [free_surface] table) has no checkpoint to continue from"}},
      // The linear reference's cases (cases/src/linear_command.cpp)
      linear("linear_unknown_key", "linear/unknown_key.toml", {"{in}:8: body.radius_typo = 1: unknown key (allowed in [body]: section, digits, chord, alpha_deg, radius, depth)"}),
      linear("linear_table_typo", "linear/table_typo.toml", {"{in}:16: [panel]: unknown table (allowed at the top level: body, stream, panels, elevation)"}),
      linear("linear_speed_string", "linear/speed_string.toml", {"{in}:13: stream.speed = \"0.8\": expected a number in (0, 1000], found a string"}),
      linear("linear_digits_integer", "linear/digits_integer.toml", {"{in}:7: body.digits = 12: expected a string, found an integer"}),
      linear("linear_surface_unknown", "linear/surface_unknown.toml", {"{in}:15: stream.surface = \"wavy\": must be one of \"kelvin\", \"unbounded\", \"rigid_lid\", \"zero_potential\""}),
      linear("linear_depth_inf", "linear/depth_inf.toml", {"{in}:8: body.depth = inf: must be a finite number in (0, 1e6]"}),
      linear("linear_alpha_60", "linear/alpha_60.toml", {"{in}:9: body.alpha_deg = 60: must be in (-45, 45)"}),
      linear("linear_count_64_bit", "linear/count_64_bit.toml", {"{in}:15: panels.count = 4294967552: must be in [32, 4096]"}),
      linear("linear_count_not_multiple_of_8", "linear/count_not_multiple_of_8.toml", {"{in}:17: panels.count = 100: must be a multiple of 8"}),
      linear("linear_points_1", "linear/points_1.toml", {"{in}:22: elevation.points = 1: must be in [2, 100000]"}),
      linear("linear_window_reversed", "linear/window_reversed.toml", {"{in}:21: elevation.x_to = -2: must be greater than elevation.x_from = -1"}),
      // The algebraic grids' cases (cases/src/algebraic_command.cpp)
      algebraic("algebraic_unknown_key", "algebraic/unknown_key.toml", {"{in}:12: mesh.njj = 5: unknown key (allowed in [mesh]: ni, nj, blending)"}),
      algebraic("algebraic_ni_string", "algebraic/ni_string.toml", {"{in}:10: mesh.ni = \"9\": expected an integer in [2, 1048576], found a string"}),
      algebraic("algebraic_ni_1", "algebraic/ni_1.toml", {"{in}:10: mesh.ni = 1: must be in [2, 1048576]"}),
      algebraic("algebraic_points_1e10", "algebraic/points_1e10.toml", {"{in}:11: mesh.nj = 100000: mesh.ni x mesh.nj = 10000000000 points, more than the 67108864 a grid may have"}),
      algebraic("algebraic_radius_nan", "algebraic/radius_nan.toml", {"{in}:44: surface[6].radius = nan: must be a finite number in (0, 1e6]"}),
      algebraic("algebraic_kind_unknown", "algebraic/kind_unknown.toml", {"{in}:15: surface[1].kind = \"spline\": must be one of \"line\", \"arc\""}),
      algebraic("algebraic_two_surfaces", "algebraic/two_surfaces.toml", {"{in}:1: top level: need at least 3 [[surface]] tables (found 2)"}),
      // Checkpoints (coupling/src/checkpoint.cpp, the run's checks)
      resume("checkpoint_other_case", "checkpoint/other_case.txt", {"{in}:2: case fnv1a64-0000000000000000: the checkpoint belongs to another case"}),
      resume("checkpoint_format_1", "checkpoint/format_1.txt", {"{in}:1: checkpoint format 1: this program reads format 2"}),
      resume("checkpoint_not_a_checkpoint", "checkpoint/not_a_checkpoint.txt", {"{in}:1: expected the header 'segwave-checkpoint 2'"}),
      resume("checkpoint_negative_step", "checkpoint/negative_step.txt", {"{in}:3: step = -5: must be >= 0"}),
      resume("checkpoint_step_1e300", "checkpoint/step_1e300.txt", {"{in}:3: step = '1e300': expected an integer (64-bit)"}),
      resume("checkpoint_step_nan", "checkpoint/step_nan.txt", {"{in}:3: step = 'nan': expected an integer (64-bit)"}),
      resume("checkpoint_time_inf", "checkpoint/time_inf.txt", {"{in}:3: time = inf: must be finite"}),
      resume("checkpoint_eta_nan", "checkpoint/eta_nan.txt", {"{in}:5: eta = nan: must be finite"}),
      resume("checkpoint_station_count_1e30", "checkpoint/station_count_1e30.txt", {"{in}:4: stations = '1e30': expected an integer (64-bit)"}),
      resume("checkpoint_negative_station_count", "checkpoint/negative_station_count.txt", {"{in}:4: stations count -1: must be from 0 to"}),
      resume("checkpoint_station_count_huge", "checkpoint/station_count_huge.txt", {"{in}:4: stations count 999999999999: must be from 0 to 29 (what the rest of the file can hold)"}),
      resume("checkpoint_negative_wake_count", "checkpoint/negative_wake_count.txt", {"{in}:7: wake count -1: must be from 0 to"}),
      resume("checkpoint_truncated", "checkpoint/truncated.txt", {"{in}:6: the file ends where a station 'x eta phi_s' should be"}),
      resume("checkpoint_directory", "checkpoint", {"{in}: is a directory, not a checkpoint"}),
      resume("checkpoint_missing", "checkpoint/no_such_checkpoint.txt", {"{in}: cannot read the checkpoint: No such file or directory"}),
      // The command line
      {"cli_out_is_a_file", "cli/out_is_a_file.txt", {"grid", "{data}/../../cases/mesh1/mesh1.inp", "--out", "{in}"}, {"segwave grid: error: filesystem error: cannot create directories: Not a directory [{in}]"}},
      {"cli_out_below_a_file", "cli/out_is_a_file.txt", {"grid", "{data}/../../cases/mesh1/mesh1.inp", "--out", "{in}/out"}, {"filesystem error: cannot create directories: Not a directory [{in}/out]"}},
      {"cli_out_in_proc", "../../cases/mesh1/mesh1.inp", {"grid", "{in}", "--out", "/proc/segwave_out"}, {"filesystem error: cannot create directories: No such file or directory [/proc/segwave_out]"}},
      {"cli_max_iterations_0", "../../cases/mesh1/mesh1.inp", {"grid", "{in}", "--max-iterations", "0", "--out", "{out}"}, {"--max-iterations: Value 0 not in range 1 to 1000000"}, {}, 2},
      {"cli_tolerance_negative", "../../cases/mesh1/mesh1.inp", {"grid", "{in}", "--tolerance", "-1", "--out", "{out}"}, {"--tolerance: '-1': the tolerance must be a number in (0, 1]"}, {}, 2},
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

// What the child does before it runs the program, for the outputs that cannot be written.
struct ChildSetup {
  bool unprivileged = false;  ///< as root, run as the user nobody (65534), to whom permissions apply
  fs::path read_only;         ///< bind-mounted read-only over itself in a private mount namespace
};

// In the child: applies the setup; returns what failed ("" if all went well).
std::string apply_setup(const ChildSetup& setup) {
  if (!setup.read_only.empty()) {
    const char* dir = setup.read_only.c_str();
    if (!segwave::test::enter_private_mount_namespace() || ::mount(dir, dir, nullptr, MS_BIND, nullptr) != 0 ||
        ::mount(nullptr, dir, nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
      return std::string("read-only bind mount: ") + std::strerror(errno);
  }
  if (setup.unprivileged && ::getuid() == 0) {
    constexpr uid_t nobody = 65534;
    if (::setgroups(0, nullptr) != 0 || ::setgid(nobody) != 0 || ::setuid(nobody) != 0)
      return std::string("cannot become the user nobody: ") + std::strerror(errno);
    if (::getuid() == 0 || ::geteuid() == 0) return "still root after setuid";
  }
  return "";
}

// Runs the segwave program with args and extra environment, stdout/stderr into files of
// dir, in a child process prepared by `setup`; status 125 and the reason on stderr if the
// setup fails.
ProgramRun run_program(const std::vector<std::string>& args, const std::vector<std::string>& env, const fs::path& dir,
                       const ChildSetup& setup = {}) {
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
  const int out_fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ProgramRun r;
  const pid_t pid = out_fd >= 0 && err_fd >= 0 ? ::fork() : -1;
  if (pid == 0) {
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    const std::string failed = apply_setup(setup);
    if (failed.empty()) ::execve(SEGWAVE_PROGRAM, argv.data(), envp.data());
    const std::string message = (failed.empty() ? std::string("execve: ") + std::strerror(errno) : failed) + "\n";
    [[maybe_unused]] const ssize_t n = ::write(2, message.data(), message.size());
    ::_exit(125);
  }
  if (pid > 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  if (out_fd >= 0) ::close(out_fd);
  if (err_fd >= 0) ::close(err_fd);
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
  EXPECT_EQ(r.status, row.status) << r.out << r.err;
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
  EXPECT_GE(rows().size(), 60u);
}

namespace {

// The commands that write into --out, each on a small good input.
std::vector<std::pair<std::string, std::vector<std::string>>> writing_commands() {
  const std::string cases = fs::path(SEGWAVE_SOURCE_DIR) / "cases";
  return {{"grid", {"grid", cases + "/mesh1/mesh1.inp"}},
          {"run", {"run", cases + "/standing_wave_tank/standing_wave_tank.toml", "--set", "free_surface.end_time=0.0565"}},
          {"linear", {"linear", cases + "/linear_reference/submerged_cylinder.toml"}}};
}

// A fresh directory for a test, writable again first if an earlier run left it locked.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "bad_input" / name;
  if (fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_directory()) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);
  return dir;
}

// Runs every writing command with --out `locked`/out (a new directory) and --out `locked`
// (an existing one), where `setup` makes `locked` unwritable; checks exit status 1, the
// message (the directory or file, and `reason`), and that nothing was written.
void check_unwritable(const fs::path& dir, const fs::path& locked, const ChildSetup& setup, const std::string& reason) {
  for (const auto& [command, args] : writing_commands())
    for (const fs::path& out : {locked / "out", locked}) {
      SCOPED_TRACE(command + " --out " + out.string());
      std::vector<std::string> a = args;
      a.insert(a.end(), {"--out", out.string()});
      const ProgramRun r = run_program(a, {}, dir, setup);
      EXPECT_EQ(r.status, 1) << r.out << r.err;
      const std::string expect = out == locked
                                     ? "cannot write " + (locked / "").string()
                                     : "filesystem error: cannot create directories: " + reason + " [" + out.string() + "]";
      EXPECT_NE(r.err.find("segwave " + command + ": error: "), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(expect), std::string::npos) << r.err << "lacks: " << expect;
      EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
      EXPECT_TRUE(fs::is_directory(locked));
      EXPECT_EQ(files_under(locked), std::vector<std::string>{}) << "written into " << locked;
    }
}

}  // namespace

// A directory without write permission. Root may write anywhere, so a test run as root runs
// the program as the user nobody.
TEST(UnwritableOutput, ADirectoryWithoutWritePermissionIsAnErrorAndNothingIsWritten) {
  const fs::path dir = fresh_dir("unwritable_permissions");
  const fs::path locked = dir / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  RecordProperty("program_user", ::getuid() == 0 ? "nobody" : "the test's user");
  check_unwritable(dir, locked, {.unprivileged = true, .read_only = {}}, "Permission denied");
  fs::permissions(locked, fs::perms::owner_all);
}

// A read-only file system: the directory bind-mounted read-only over itself in a private
// mount namespace of the program's process (as root, or in an unprivileged user namespace).
TEST(UnwritableOutput, AReadOnlyFileSystemIsAnErrorAndNothingIsWritten) {
  const fs::path dir = fresh_dir("unwritable_read_only");
  const fs::path locked = dir / "read_only";
  fs::create_directory(locked);
  check_unwritable(dir, locked, {.unprivileged = false, .read_only = locked}, "Read-only file system");
}
