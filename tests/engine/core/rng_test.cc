#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Rng, CHandleDrawsFromTheSameStream) {
  Rng a(5), b(5);
  haptex_rng handle = a.c_handle();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(handle.next_u64(handle.context), b.next_u64());
  EXPECT_EQ(handle.normal(handle.context), b.normal());
}

TEST(Rng, DerivedSeedsDiffer) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(9, 3), derive_seed(9, 3));
}

}  // namespace
}  // namespace haptex
