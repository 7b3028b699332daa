#include "vh/base/angles.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace vh {
namespace {

TEST(WrapAngle, NaNStaysNaN) { EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<float>::quiet_NaN()))); }

TEST(WrapAngle, HugeAnglesEndInRangeWithoutLooping) {
  for (float a : {1e6f, -1e6f, 3e38f, -3e38f}) {
    float w = wrap_angle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
  }
}

TEST(WrapAngle, HalfOpenAtMinusPi) {
  EXPECT_FLOAT_EQ(wrap_angle(kPi), kPi);
  EXPECT_FLOAT_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-5f);
  EXPECT_NEAR(wrap_angle(0.5f + 4 * kPi), 0.5f, 1e-5f);
  EXPECT_NEAR(wrap_angle(-0.5f - 2 * kPi), -0.5f, 1e-5f);
}

TEST(Heading, ForwardAndHeadingAreInverse) {
  for (float h = -3.0f; h <= 3.0f; h += 0.25f) {
    EXPECT_NEAR(heading_of(forward(h)), h, 1e-5f);
    EXPECT_NEAR(glm::length(forward(h)), 1.0f, 1e-6f);
  }
  // Heading 0 faces +Z; a quarter turn left (+π/2) faces +X.
  EXPECT_NEAR(forward(0).z, 1.0f, 1e-6f);
  EXPECT_NEAR(forward(kHalfPi).x, 1.0f, 1e-6f);
}

TEST(Pitch, OfDirections) {
  EXPECT_NEAR(pitch_of({0, 1, 0}), kHalfPi, 1e-6f);
  EXPECT_NEAR(pitch_of({1, 1, 0}), kPi / 4, 1e-6f);
  EXPECT_NEAR(pitch_of({0, -1, 1}), -kPi / 4, 1e-6f);
  EXPECT_NEAR(kRadToDeg * kDegToRad, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace vh
