#include "side_roles.hpp"

#include <algorithm>
#include <string>

namespace segwave::app {

SideRoles side_roles(const grid::BodyGridRoles& r) {
  SideRoles s;
  s.origin = "[body_grid]";
  s.sides["free_surface"] = r.free_surface;
  s.sides["body"] = r.body;
  if (!r.wake.empty()) s.sides["wake"] = r.wake;
  s.sides["inflow"] = r.inflow;
  s.sides["outflow"] = r.outflow;
  s.sides["bottom"] = r.bottom;
  return s;
}

SideRoles read_side_roles(TomlTable table, const grid::GridSpec& spec) {
  SideRoles s;
  s.origin = "[grid.roles]";
  const int n = spec.n_segments();
  std::vector<std::pair<grid::SideRef, std::string_view>> seen;
  for (std::string_view role : side_role_names) {
    std::vector<grid::SideRef> sides;
    if (!table.read(role, sides, n)) continue;
    bool ok = true;
    for (const grid::SideRef& r : sides) {
      const std::string label =
          "segment " + std::to_string(r.segment + 1) + " side " + std::string(grid::side_name(r.side));
      const auto other = std::find_if(seen.begin(), seen.end(), [&r](const auto& p) { return p.first == r; });
      if (other != seen.end()) {
        table.problem(role, label + " is also " + (other->second == role ? "in this list" : "a " + std::string(other->second) + " side") +
                                " (one role per side)");
        ok = false;
      }
      seen.emplace_back(r, role);
      if (n == 0) continue;
      const bool fixed = spec.segments[static_cast<std::size_t>(r.segment)].side(r.side).fixed();
      if (role == "wake" && fixed) {
        table.problem(role, label + " of " + spec.source + " is a fixed side (the wake cut is on matched sides)");
        ok = false;
      } else if (role != "wake" && !fixed) {
        table.problem(role, label + " of " + spec.source + " is a matched side (the " + std::string(role) +
                                " takes fixed sides)");
        ok = false;
      }
    }
    if (ok) s.sides[std::string(role)] = std::move(sides);
  }
  return s;
}

std::vector<postprocess::SideRole> cgns_side_roles(const std::vector<postprocess::SideRole>& named,
                                                   const SideRoles& roles) {
  std::vector<postprocess::SideRole> all = named;
  for (std::string_view role : side_role_names) {
    const auto it = roles.sides.find(role);
    if (it == roles.sides.end()) continue;
    for (const grid::SideRef& side : it->second)
      if (std::none_of(all.begin(), all.end(), [&side](const postprocess::SideRole& r) { return r.side == side; }))
        all.push_back({std::string(role), side});
  }
  return all;
}

}  // namespace segwave::app
