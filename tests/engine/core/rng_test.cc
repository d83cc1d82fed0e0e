#include "core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace haptex {
namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Rng, ForkedStreamsAreIndependentOfDrawOrder) {
  Rng parent(7);
  Rng first = parent.fork(1);
  parent.next_u64();  // drawing from the parent does not change what a fork gives
  Rng again = parent.fork(1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(first.next_u64(), again.next_u64());
  EXPECT_NE(parent.fork(1).next_u64(), parent.fork(2).next_u64());
}

TEST(Rng, UniformAndNormalHaveTheRightMoments) {
  Rng rng(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
  }
  // Standard errors: uniform mean 0.29/sqrt(n) = 6.5e-4; normal mean 2.2e-3; variance 3.2e-3;
  // fourth moment (3) about 0.02. Bounds at about 5 standard errors.
  EXPECT_NEAR(su / n, 0.5, 3.5e-3);
  EXPECT_NEAR(sn / n, 0.0, 1.2e-2);
  EXPECT_NEAR(sn2 / n, 1.0, 1.6e-2);
  EXPECT_NEAR(sn4 / n, 3.0, 0.1);
}

// The ziggurat's draws follow N(0, 1) across the whole range: a chi-square test over 200
// equiprobable bins of the normal CDF (so every layer, wedge and the tail are covered), and the
// tail beyond the ziggurat's base (r = 3.654, where Marsaglia's tail sampler takes over) holds
// its exact share.
TEST(Rng, NormalDrawsFollowTheNormalDistribution) {
  Rng rng(2026);
  const int n = 2000000, bins = 200;
  std::vector<long> count(bins, 0);
  long beyond_base = 0, beyond_2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
    ++count[std::min(bins - 1, static_cast<int>(cdf * bins))];
    if (std::abs(z) > 3.6541528853610088) ++beyond_base;
    if (std::abs(z) > 2.0) ++beyond_2;
  }
  double chi2 = 0.0;
  const double expected = static_cast<double>(n) / bins;
  for (long c : count) chi2 += (static_cast<double>(c) - expected) * (static_cast<double>(c) - expected) / expected;
  // 199 degrees of freedom: mean 199, standard deviation 20; the bound is 5 standard deviations
  EXPECT_LT(chi2, 199.0 + 5.0 * 20.0);
  // P(|z| > r) = erfc(r / sqrt 2) = 2.58e-4: 516 expected of 2e6 (sd 23); P(|z| > 2) = 0.0455
  const double p_base = std::erfc(3.6541528853610088 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(beyond_base), p_base * n, 5.0 * std::sqrt(p_base * n));
  const double p2 = std::erfc(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(beyond_2), p2 * n, 5.0 * std::sqrt(p2 * n));
}

TEST(Rng, CHandleDrawsFromTheSameStream) {
  Rng a(5), b(5);
  haptex_rng handle = a.c_handle();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(handle.next_u64(handle.context), b.next_u64());
  EXPECT_EQ(handle.normal(handle.context), b.normal());
  // a batch is the same draws as one call each
  double batch[64];
  handle.normal_fill(handle.context, batch, 64);
  for (double z : batch) EXPECT_EQ(z, b.normal());
  EXPECT_EQ(handle.next_u64(handle.context), b.next_u64());
}

TEST(Rng, DerivedSeedsDiffer) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(9, 3), derive_seed(9, 3));
}

}  // namespace
}  // namespace haptex
