#include "segwave/grid/spec.hpp"

#include <string>

#include "segwave/core/error.hpp"

namespace segwave::grid {

std::string_view side_name(Side side) {
  switch (side) {
    case Side::East: return "East";
    case Side::North: return "North";
    case Side::West: return "West";
    case Side::South: return "South";
  }
  return "?";
}

Side side_from_number(int number) {
  SEGWAVE_REQUIRE(number >= 1 && number <= 4,
                  "side number " << number << " is not one of 1 (East), 2 (North), 3 (West), 4 (South)");
  return static_cast<Side>(number);
}

std::string side_label(int segment_number, Side side) {
  return "segment " + std::to_string(segment_number) + ", side " + std::to_string(static_cast<int>(side)) +
         " (" + std::string(side_name(side)) + ")";
}

std::string side_label(SideRef ref) { return side_label(ref.segment + 1, ref.side); }

}  // namespace segwave::grid
