#include <gtest/gtest.h>

#include "segwave/core/error.hpp"
#include "segwave/grid/spec.hpp"

using namespace segwave::grid;

TEST(Spec, SideNumbersFollowInmesh) {
  EXPECT_EQ(side_from_number(1), Side::East);
  EXPECT_EQ(side_from_number(4), Side::South);
  EXPECT_EQ(side_label(3, Side::North), "segment 3, side 2 (North)");
  EXPECT_THROW(side_from_number(5), segwave::Error);
}
