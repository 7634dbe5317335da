// The one seeded generator (core/split_mix64.h): its published reference sequence, unbiased
// integers, and the streams built on it agreeing with it.
#include "core/split_mix64.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace urbanray {
namespace {

TEST(SplitMix64, MatchesTheReferenceSequence) {
  // Vigna's splitmix64.c seeded with 0: the published first outputs.
  SplitMix64 random(0);
  EXPECT_EQ(random.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(random.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(random.next(), 0x06C45D188009454Full);
  EXPECT_EQ(random.next(), 0xF88BB8A8724C81ECull);
}

TEST(SplitMix64, TheMixIsTheFirstDrawOfAStream) {
  for (const std::uint64_t seed : {0ull, 1ull, 42ull, 0xFFFFFFFFFFFFFFFFull}) {
    SplitMix64 random(seed);
    EXPECT_EQ(random.next(), split_mix64_mix(seed));
    // Draw k from a state s is the mix of s + (k - 1) increments.
    const std::uint64_t state = random.state();
    EXPECT_EQ(random.next(), split_mix64_mix(state));
    EXPECT_EQ(random.next(), split_mix64_mix(state + kSplitMix64Increment));
  }
}

TEST(SplitMix64, UniformIsTheTop53BitsInTheUnitInterval) {
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_EQ(unit_interval(~0ull), 1.0 - 0x1.0p-53);
  SplitMix64 a(7), b(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniform(), unit_interval(b.next()));
}

TEST(SplitMix64, BelowStaysInRangeAndCoversIt) {
  SplitMix64 random(42);
  std::vector<int> seen(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const std::uint64_t value = random.below(7);
    ASSERT_LT(value, 7u);
    ++seen[value];
  }
  // Each value's count is Binomial(7000, 1/7): mean 1000, standard deviation 29.3; 6 sigma.
  for (const int count : seen) EXPECT_NEAR(count, 1000, 176);
  EXPECT_EQ(random.below(1), 0u);
}

}  // namespace
}  // namespace urbanray
