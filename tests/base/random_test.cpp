#include "vh/base/random.h"

#include <random>

#include <gtest/gtest.h>

namespace vh {
namespace {

// The C++ standard fixes std::mt19937_64's 10000th output from its default
// seed ([rand.predef]); the stream is that engine.
TEST(Random, IsMt19937_64) {
  Random r;
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = r.next();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(Random, SameSeedSameStreamAndReseedRestarts) {
  Random a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
  a.seed(7);
  Random c(7);
  for (int i = 0; i < 700; ++i) ASSERT_EQ(a.next(), c.next());
}

// Stories recorded before the stream was vhuman's own drew through libstdc++'s
// distribution; the same numbers keep their outputs byte-identical.
TEST(Random, UniformDrawsWhatTheStandardLibraryDistributionDraws) {
  Random r(20261217);
  std::mt19937_64 e(20261217);
  for (int i = 0; i < 5000; ++i) {
    const float lo = -1.0f + 0.001f * static_cast<float>(i % 7), hi = lo + 0.5f + static_cast<float>(i % 5);
    ASSERT_EQ(r.uniform(lo, hi), std::uniform_real_distribution<float>(lo, hi)(e)) << i;
    ASSERT_EQ(r.uniform(0.0, 3.0), std::uniform_real_distribution<double>(0.0, 3.0)(e)) << i;
  }
}

TEST(Random, UniformStaysInHalfOpenRange) {
  Random r(3);
  for (int i = 0; i < 100000; ++i) {
    float u = r.uniform(0.25f, 0.75f);
    ASSERT_GE(u, 0.25f);
    ASSERT_LT(u, 0.75f);
  }
  EXPECT_EQ(r.uniform(2.0f, 2.0f), 2.0f);
}

}  // namespace
}  // namespace vh
