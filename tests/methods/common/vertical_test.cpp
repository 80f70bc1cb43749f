// The z-up check and the lowest z.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "methods/common/vertical.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

TEST(Vertical, ZUpAndLowestZ) {
  Frame f;
  EXPECT_NO_THROW(require_z_up(f, "z up"));
  f.up = Vec3(0, 1, 0);
  EXPECT_EQ(message_of([&] { require_z_up(f, "the stalk along z (z up)"); }),
            "needs the stalk along z (z up); the sample's up is (0, 1, 0)");
  const std::vector<Vec3> pts{{0, 0, 0.3}, {1, 0, -0.2}, {0, 1, 0.1}};
  EXPECT_EQ(lowest_z(pts), -0.2);
  EXPECT_TRUE(std::isinf(lowest_z({})));
}
