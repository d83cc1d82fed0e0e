// Stick-slip detectors (SCIENCE.md §5.3) on synthetic signals built from the exact §5.1
// spring–mass oracle [D]: the force-drop detector fires once per slip of the saw-tooth and
// measures ΔF = 2(μ_s − μ_k)N, and stays silent on σ = 0.02 N noise; the spectral index peaks at
// f = 1/T and is low for noise.
#include <haptex/stick_slip.hpp>

#include "support/stick_slip_oracle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>
#include <vector>

namespace haptex::stick_slip {
namespace {

constexpr double kDt = 1e-3;
constexpr double kNoise_N = 0.02;

// §5.1: tangential stiffness k, mass m, normal force N, drive speed V, μ_s − μ_k = dmu.
using Oracle = test::SpringDrivenStickSlip;
using test::sawtooth_N;

TEST(StickSlipOracle, PeriodsMatchTheScienceTable) {
  EXPECT_NEAR((Oracle{0.02, 500, 0.005, 0.2}.period_s()), 0.0711, 0.0001);
  EXPECT_NEAR((Oracle{0.02, 500, 0.010, 0.2}.period_s()), 0.0500, 0.0001);
  EXPECT_NEAR((Oracle{0.02, 2000, 0.005, 0.2}.period_s()), 0.0250, 0.0001);
  EXPECT_NEAR((Oracle{0.005, 500, 0.005, 0.1}.period_s()), 0.0356, 0.0001);
  const Oracle o{0.02, 500, 0.005, 0.2};
  EXPECT_NEAR(o.f_max_N(), 0.30, 1e-12);
  EXPECT_NEAR(o.f_min_N(), 0.18, 1e-12);
}

TEST(ForceDrop, DetectorStateIsFixedSize) {
  static_assert(std::is_trivially_copyable_v<ForceDropDetector>, "no owned heap storage");
  ForceDropDetector d(ForceDropConfig{});
  EXPECT_NEAR(d.threshold_N(), 0.06, 1e-15);  // max(3 * 0.02, 0.05)
  EXPECT_EQ(d.window_samples(), 30);
}

TEST(ForceDrop, FiresOncePerSlipAndMeasuresTheDrop) {
  for (const Oracle& o : {Oracle{0.02, 500, 0.005, 0.2}, Oracle{0.02, 2000, 0.005, 0.2}}) {
    ForceDropDetector d(ForceDropConfig{});
    std::mt19937_64 rng(2024);
    std::normal_distribution<double> noise(0.0, kNoise_N);
    const double duration = 3.0, warmup = 0.5;
    long fired_after_warmup = 0;
    double drop_sum = 0.0;
    long drops_measured = 0;
    bool pending = false;
    const long n = std::lround(duration / kDt);
    for (long i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) * kDt;
      const bool fired = d.update(sawtooth_N(o, t) + noise(rng));
      if (pending && !d.in_drop()) {
        drop_sum += d.last_drop_N();
        ++drops_measured;
        pending = false;
      }
      if (fired && t >= warmup) {
        ++fired_after_warmup;
        pending = true;
      }
    }
    // slips whose detection falls after the warm-up: one per period (the default smoothing misses
    // about 1 in 10 of the short slips of the T = 25 ms case, and never detects one slip twice)
    const double expected = (duration - warmup) / o.period_s();
    const bool short_slip = o.t_slip_s() < 0.02;
    EXPECT_LE(static_cast<double>(fired_after_warmup), expected + 1.0) << "T = " << o.period_s();
    EXPECT_GE(static_cast<double>(fired_after_warmup), (short_slip ? 0.85 : 1.0) * expected - 1.0) << "T = " << o.period_s();
    const double mean_drop = drop_sum / static_cast<double>(drops_measured);
    const double true_drop = -(o.f_max_N() - o.f_min_N());  // −0.12 N = −2(μ_s − μ_k)N
    std::printf("[ drop ] T = %.1f ms (t_slip %.1f ms): %ld detections, mean dF = %.4f N (true %.4f)\n",
                o.period_s() * 1e3, o.t_slip_s() * 1e3, fired_after_warmup, mean_drop, true_drop);
    // the 30 Hz smoothing shrinks the drops: within 15 % for t_slip = 23 ms, 45 % for 13 ms
    const double tolerance = short_slip ? 0.45 : 0.15;
    EXPECT_NEAR(mean_drop, true_drop, tolerance * std::abs(true_drop)) << "T = " << o.period_s();
    EXPECT_NEAR(friction_difference_from_drop(mean_drop, o.N), o.mu_difference, tolerance * o.mu_difference);
  }
}

TEST(ForceDrop, SilentOnNoiseOfTwentyMillinewtons) {
  ForceDropDetector white(ForceDropConfig{}), smooth(ForceDropConfig{}), drift(ForceDropConfig{});
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 1.0);
  // sensor-like noise: white noise through the fingertip sensor's 200 Hz first-order low-pass,
  // rescaled to σ = 0.02 N
  const double alpha = 1.0 - std::exp(-2.0 * kPi * 200.0 * kDt);
  const double lp_sigma = std::sqrt(alpha / (2.0 - alpha));
  double lp = 0.0;
  const long n = 20000;  // 20 s
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * kDt;
    white.update(0.25 + kNoise_N * noise(rng));
    lp += alpha * (noise(rng) - lp);
    smooth.update(0.25 + kNoise_N * lp / lp_sigma);
    // slow changes of the friction force (1 Hz, ±0.1 N) are not slips
    drift.update(0.25 + 0.1 * std::sin(2.0 * kPi * t) + kNoise_N * noise(rng));
  }
  EXPECT_EQ(white.drop_count(), 0);
  EXPECT_EQ(smooth.drop_count(), 0);
  EXPECT_EQ(drift.drop_count(), 0);
}

TEST(ForceDrop, RejectsABadConfiguration) {
  ForceDropConfig c;
  c.window_s = 1.0;  // 1000 samples
  EXPECT_NE(validate(c).find("window_s"), std::string::npos);
  EXPECT_THROW(ForceDropDetector{c}, std::invalid_argument);
}

TEST(SpectralIndex, PeaksAtTheStickSlipFrequency) {
  for (const Oracle& o : {Oracle{0.02, 500, 0.005, 0.2}, Oracle{0.02, 2000, 0.005, 0.2}}) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, kNoise_N);
    std::vector<double> x(500);
    for (size_t i = 0; i < x.size(); ++i) x[i] = sawtooth_N(o, 0.3 + static_cast<double>(i) * kDt) + noise(rng);
    const SpectralIndex s = spectral_index(x.data(), 500, kDt);
    ASSERT_GT(s.bins, 0);
    EXPECT_NEAR(s.peak_Hz, 1.0 / o.period_s(), 2.0) << "bin spacing 2 Hz";
    EXPECT_GT(s.index, 100.0);
  }
}

TEST(SpectralIndex, LowForNoiseAndNaNForBadInput) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, kNoise_N);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(500);
    for (double& v : x) v = 0.25 + noise(rng);
    worst = std::max(worst, spectral_index(x.data(), 500, kDt).index);
  }
  EXPECT_LT(worst, 30.0);
  std::vector<double> x(1000, 0.0);
  EXPECT_EQ(spectral_index(x.data(), 1000, kDt).bins, 0);
  EXPECT_TRUE(std::isnan(spectral_index(x.data(), 8, kDt).index));
  EXPECT_EQ(spectral_index(x.data(), 64, kDt, 600.0, 700.0).bins, 0);  // band above Nyquist
}

}  // namespace
}  // namespace haptex::stick_slip
