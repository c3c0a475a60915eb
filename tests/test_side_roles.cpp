// Sides named by role in case files: [grid.roles] of a deck or TOML grid case, role names in
// the free-surface [grid] lists and in the steady [[boundary]], [body] and [wake] tables,
// against the same cases written with segment numbers; the builder's roles; the strict
// reader's messages for unknown roles and roles the grid does not have.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "free_surface_case.hpp"
#include "segwave/core/error.hpp"

using namespace segwave;
namespace fs = std::filesystem;
using grid::Side;
using grid::SideRef;

namespace {

const fs::path cases = fs::path(SEGWAVE_SOURCE_DIR) / "cases";
const std::string tank_grid = (cases / "standing_wave_tank" / "tank_grid.toml").string();

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

app::FreeSurfaceCase read_case(const fs::path& file) { return app::read_free_surface_case({file, {}}); }

std::string tank_roles() {
  return "[grid.roles]\nfree_surface = [[1, \"north\"], [2, \"north\"]]\nbottom = [[1, \"south\"], [2, \"south\"]]\n"
         "inflow = [[1, \"west\"]]\noutflow = [[2, \"east\"]]\n\n";
}

const std::string tank_free_surface = "[free_surface]\namplitude = 0.002\nwavenumber = 3.141592653589793\nend_time = 0.1\n";

std::string problems_of(const fs::path& file) {
  try {
    read_case(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SideRoles, FreeSurfaceSidesByRoleEqualTheSegmentNumbers) {
  const fs::path dir = case_harness::test_output_dir("side_roles_fs");
  // surface from [grid.roles] by default, by a role name, and by a list mixing both forms.
  const auto by_default = read_case(write(dir, "default.toml", "[grid]\ninput = \"" + tank_grid + "\"\n" + tank_roles() + tank_free_surface));
  const auto by_name = read_case(write(dir, "name.toml", "[grid]\ninput = \"" + tank_grid + "\"\nsurface = \"free_surface\"\n" +
                                                               tank_roles() + tank_free_surface));
  const auto mixed = read_case(write(dir, "mixed.toml", "[grid]\ninput = \"" + tank_grid +
                                                            "\"\nsurface = [[1, \"north\"], \"outflow\"]\n" + tank_roles() +
                                                            tank_free_surface));
  const std::vector<SideRef> north{{0, Side::North}, {1, Side::North}};
  EXPECT_EQ(by_default.flow.surface, north);
  EXPECT_EQ(by_name.flow.surface, north);
  EXPECT_EQ((std::vector<SideRef>{{0, Side::North}, {1, Side::East}}), mixed.flow.surface);
  EXPECT_EQ(by_name.roles.sides.at("bottom"), (std::vector<SideRef>{{0, Side::South}, {1, Side::South}}));
  EXPECT_EQ(by_name.roles.known(), "free_surface, inflow, outflow, bottom");
  EXPECT_TRUE(by_name.flow.body.sides.empty());
  // The same states as the committed case, which names the sides by number.
  const auto numbered = read_case(cases / "standing_wave_tank" / "standing_wave_tank.toml");
  EXPECT_EQ(numbered.flow.surface, by_default.flow.surface);
}

TEST(SideRoles, BodyGridCasesKnowTheBuildersRoles) {
  const auto c = read_case(cases / "translating_hydrofoil" / "translating_hydrofoil.toml");
  ASSERT_TRUE(c.body_grid);
  EXPECT_EQ(c.roles.origin, "[body_grid]");
  EXPECT_EQ(c.roles.known(), "free_surface, body, wake, inflow, outflow, bottom");
  EXPECT_EQ(c.roles.sides.at("free_surface"), c.flow.surface);
  EXPECT_EQ(c.roles.sides.at("body"), c.flow.body.sides);
  EXPECT_EQ(c.roles.sides.at("wake"), c.flow.body.cut);
  // The layout of grid/body_grid.hpp (0-based segments here): inflow on the West sides of
  // 6, 14, 13, outflow on the East sides of 8, 9, 10, 11, bottom on the South sides of 6, 7, 8.
  EXPECT_EQ(c.roles.sides.at("inflow"), (std::vector<SideRef>{{5, Side::West}, {13, Side::West}, {12, Side::West}}));
  EXPECT_EQ(c.roles.sides.at("outflow"),
            (std::vector<SideRef>{{7, Side::East}, {8, Side::East}, {9, Side::East}, {10, Side::East}}));
  EXPECT_EQ(c.roles.sides.at("bottom"), (std::vector<SideRef>{{5, Side::South}, {6, Side::South}, {7, Side::South}}));
}

TEST(SideRoles, UnknownRolesAndRolesTheGridLacksNameFileLineKeyAndWhatIsAllowed) {
  const fs::path dir = case_harness::test_output_dir("side_roles_bad");
  const std::string head = "[grid]\ninput = \"" + tank_grid + "\"\n";
  struct Row {
    std::string name, text;
    std::vector<std::string> expect;  // fragments of the message
  };
  const std::vector<Row> rows{
      {"unknown", "surface = \"free_surfac\"\n" + tank_roles(),
       {"unknown.toml:3: grid.surface = \"free_surfac\": unknown role (roles: free_surface, body, wake, inflow, outflow, "
        "bottom)"}},
      {"lacks", "surface = \"free_surface\"\nbody = [\"body\"]\n" + tank_roles(),
       {"lacks.toml:4: grid.body[1] = \"body\": the grid has no body sides (roles from [grid.roles]: free_surface, "
        "inflow, outflow, bottom)"}},
      {"none", "surface = \"free_surface\"\n",
       {"none.toml:3: grid.surface = \"free_surface\": the grid has no free_surface sides (it names none: name them in "
        "[grid.roles] or give [segment, \"side\"] pairs)"}},
      {"key", "[grid.roles]\nfree_surface = [[1, \"north\"]]\ninlet = [[1, \"west\"]]\n",
       {"key.toml:5: grid.roles.inlet = [[1, \"west\"]]: unknown key (allowed in [grid.roles]: free_surface, body, wake, "
        "inflow, outflow, bottom)"}},
      {"matched", "[grid.roles]\nfree_surface = [[1, \"north\"]]\ninflow = [[1, \"east\"]]\n",
       {"matched.toml:5: grid.roles.inflow = [[1, \"east\"]]: segment 1 side East of",
        "is a matched side (the inflow takes fixed sides)"}},
      {"twice", "[grid.roles]\nfree_surface = [[1, \"north\"]]\nbottom = [[1, \"north\"]]\n",
       {"twice.toml:5: grid.roles.bottom = [[1, \"north\"]]: segment 1 side North is also a free_surface side (one role "
        "per side)"}},
      {"segment", "[grid.roles]\nfree_surface = [[3, \"north\"]]\n",
       {"segment.toml:4: grid.roles.free_surface[1] = [3, \"north\"]: the segment must be 1..2 (the grid has 2)"}},
  };
  for (const Row& r : rows) {
    const std::string m = problems_of(write(dir, r.name + ".toml", head + r.text + tank_free_surface));
    for (const std::string& e : r.expect) EXPECT_NE(m.find(e), std::string::npos) << r.name << ": " << m;
  }
}

// The corner flow (cases/corner_flow_steady) with every side named by role gives the summary
// of the committed case, which names them by number.
TEST(SideRoles, SteadyConditionsBodyByRoleEqualTheSegmentNumbers) {
  const fs::path dir = case_harness::test_output_dir("side_roles_steady");
  const std::string grid = (cases / "quarter_annulus" / "quarter_annulus.toml").string();
  const fs::path file = write(dir, "roles.toml",
                              "[grid]\nfile = \"" + grid +
                                  "\"\n[grid.roles]\nbody = [[1, \"south\"]]\nbottom = [[2, \"south\"]]\n"
                                  "free_surface = [[1, \"north\"], [2, \"north\"]]\ninflow = [[1, \"west\"]]\n"
                                  "outflow = [[2, \"east\"]]\n\n[body]\nrole = \"body\"\nchord = 1.0\n\n"
                                  "[[boundary]]\nrole = [\"body\", \"bottom\"]\ncondition = \"wall\"\n"
                                  "[[boundary]]\nrole = \"free_surface\"\ncondition = \"wall\"\n"
                                  "[[boundary]]\nrole = \"inflow\"\ncondition = \"potential\"\nvalue = 0.0\n"
                                  "[[boundary]]\nrole = \"outflow\"\ncondition = \"potential\"\nvalue = 1.5707963267948966\n");
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", file.string(), "--out", (dir / "roles").string(), "--no-vtk"}, out, err), 0) << err.str();
  ASSERT_EQ(app::run_segwave({"run", (cases / "corner_flow_steady" / "input.toml").string(), "--out",
                              (dir / "numbers").string(), "--no-vtk"},
                             out, err),
            0)
      << err.str();
  const auto a = case_harness::read_summary(dir / "roles"), b = case_harness::read_summary(dir / "numbers");
  for (const char* key : {"lift_coefficient", "drag_coefficient", "circulation", "surface_circulation", "unknowns"})
    EXPECT_EQ(a[key], b[key]) << key;
  std::ifstream ra(dir / "roles" / "surface.csv"), rb(dir / "numbers" / "surface.csv");
  std::stringstream ta, tb;
  ta << ra.rdbuf();
  tb << rb.rdbuf();
  EXPECT_EQ(ta.str(), tb.str());

  // A role the grid lacks, and role with segment: file, line, key, value, what is allowed.
  const fs::path bad = write(dir, "bad.toml",
                             "[grid]\nfile = \"" + grid +
                                 "\"\n[grid.roles]\nbody = [[1, \"south\"]]\n\n[body]\nrole = \"body\"\nsegment = 1\n\n"
                                 "[[boundary]]\nrole = \"inflow\"\ncondition = \"wall\"\n");
  out.str("");
  err.str("");
  EXPECT_EQ(app::run_segwave({"run", bad.string(), "--out", (dir / "bad_out").string()}, out, err), 1);
  EXPECT_NE(err.str().find("bad.toml:8: body.segment = 1: not with role (the role names the sides)"), std::string::npos)
      << err.str();
  EXPECT_NE(err.str().find("bad.toml:11: boundary[1].role = \"inflow\": the grid has no inflow sides (roles from "
                           "[grid.roles]: body)"),
            std::string::npos)
      << err.str();
  EXPECT_FALSE(fs::exists(dir / "bad_out" / "summary.json"));
}
