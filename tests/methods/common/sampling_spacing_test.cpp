// sampling_spacing (methods/common/sampling_spacing.hpp): the density
// estimate behind every spacing-scaled default of the leaf area methods.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "methods/common/sampling_spacing.hpp"
#include "support/area_shapes.hpp"
#include "support/errors.hpp"

using namespace tb;
using namespace tb::test;

// The density estimate behind every spacing-scaled default: a square grid
// of pitch h has its 8th neighbour at sqrt(2) h, so s = h sqrt(pi / 4).
TEST(SamplingSpacing, OfAGrid) {
  const double h = 0.001;
  EXPECT_NEAR(sampling_spacing(grid(40, 30, h).points, "t"), h * std::sqrt(std::numbers::pi / 4), 1e-12);
}
