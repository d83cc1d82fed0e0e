// StickSlipMonitor (runner/stick_slip_monitor.h) on synthetic fingertip signals with known
// answers: the saw-tooth of the exact SCIENCE §5.1 spring–mass oracle (peak μs N, trough
// (2μk − μs)N, stick 2ξ0/(kV), slip (π + 2φ)/ω) plus 0.02 N noise gives one event per slip with
// ΔF ≈ −2(μs − μk)N, μs − μk, the slip frequency and the interval; noise, slow drift and making or
// losing contact give none.
#include "runner/stick_slip_monitor.h"

#include "support/stick_slip_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace haptex {
namespace {

constexpr double kDt = 1e-3;
constexpr double kPi = 3.14159265358979323846;

using Oracle = test::SpringDrivenStickSlip;
using test::sawtooth_N;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(StickSlipMonitor, OneEventPerSlipWithTheOraclesDropFrequencyAndInterval) {
  for (const Oracle& o : {Oracle{0.02, 500, 0.005, 0.2}, Oracle{0.02, 500, 0.010, 0.2}}) {
    SCOPED_TRACE("T = " + std::to_string(o.period_s()));
    StickSlipMonitor monitor;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 0.02);
    const double duration = 4.0, warmup = 0.6;  // warm-up: the 0.5 s spectral window fills
    std::vector<StickSlipEvent> events;
    for (long i = 0; i < std::lround(duration / kDt); ++i) {
      const double t = static_cast<double>(i) * kDt;
      // the left finger slides with stick-slip (friction pointing along −t: the sign is ignored)
      for (const StickSlipEvent& e : monitor.update(t, 0, -(sawtooth_N(o, t) + noise(rng)), o.N + noise(rng)))
        if (e.time_s >= warmup) events.push_back(e);
      EXPECT_TRUE(monitor.update(t, 1, 0.1 + noise(rng), 0.3 + noise(rng)).empty());  // right: steady
    }
    const double expected = (duration - warmup) / o.period_s();
    EXPECT_GE(static_cast<double>(events.size()), expected - 1.5);
    EXPECT_LE(static_cast<double>(events.size()), expected + 1.0);
    std::vector<double> drops, dmus, freqs, intervals;
    for (const StickSlipEvent& e : events) {
      EXPECT_EQ(e.finger, 0);
      EXPECT_GE(e.reported_time_s, e.time_s);
      EXPECT_LE(e.reported_time_s - e.time_s, o.t_slip_s() + 0.03);
      EXPECT_NEAR(e.normal_N, o.N, 0.02);
      drops.push_back(e.drop_N);
      dmus.push_back(e.mu_difference);
      freqs.push_back(e.frequency_Hz);
      intervals.push_back(e.interval_s);
    }
    const double true_drop = -(o.f_max_N() - o.f_min_N());  // −2(μs − μk)N = −0.12 N
    std::printf("[ monitor ] T %.1f ms: %zu events (expected %.1f), median dF %.4f N (%.4f), dmu %.3f (%.3f), "
                "f %.2f Hz (%.2f), interval %.1f ms\n",
                o.period_s() * 1e3, events.size(), expected, median(drops), true_drop, median(dmus), o.mu_difference,
                median(freqs), 1.0 / o.period_s(), median(intervals) * 1e3);
    // the detector's 30 Hz smoothing reads these drops ~12 % low (stick_slip.hpp)
    EXPECT_NEAR(median(drops), true_drop, 0.20 * std::abs(true_drop));
    EXPECT_NEAR(median(dmus), o.mu_difference, 0.20 * o.mu_difference);
    EXPECT_NEAR(median(freqs), 1.0 / o.period_s(), 1.0 / 0.512 + 1e-9);  // one bin
    EXPECT_NEAR(median(intervals), o.period_s(), 2e-3);
    EXPECT_EQ(monitor.events(1), 0);
  }
}

TEST(StickSlipMonitor, SilentOnNoiseDriftAndContactChanges) {
  StickSlipMonitor monitor;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.02);
  long events = 0;
  for (long i = 0; i < 30000; ++i) {  // 30 s
    const double t = static_cast<double>(i) * kDt;
    // left: steady sliding with noise and a slow (0.5 Hz) swing of the friction force
    events += monitor.update(t, 0, 0.25 + 0.08 * std::sin(kPi * t) + noise(rng), 0.3 + noise(rng)).count;
    // right: touches for 0.3 s every 0.5 s (loading to 0.25 N tangential within 20 ms), so its
    // tangential force falls to zero whenever the contact is lost
    const double phase = std::fmod(t, 0.5);
    const bool touching = phase < 0.3;
    const double load = touching ? std::min(1.0, phase / 0.02) : 0.0;
    events += monitor.update(t, 1, load * 0.25 + (touching ? noise(rng) : 0.0), load * 0.3).count;
  }
  EXPECT_EQ(events, 0);
}

// A drop that never recovers (the finger goes on sliding at a lower friction) is reported after
// max_drop_duration_s, with the drop measured up to then.
TEST(StickSlipMonitor, ADropThatDoesNotRecoverIsReportedAfterTheTimeout) {
  StickSlipMonitorConfig c;
  ASSERT_EQ(c.drop.highpass_Hz, 0.0);  // (with a high-pass the step would recover by itself)
  c.max_drop_duration_s = 0.05;
  c.train_gap_s = 0.0;  // report single drops (by default one alone is not stick-slip)
  StickSlipMonitor monitor(c);
  std::vector<StickSlipEvent> events;
  for (long i = 0; i < 1000; ++i) {
    const double t = static_cast<double>(i) * kDt;
    const double ft = t < 0.5 ? 0.3 : 0.1;  // a step down of 0.2 N at 0.5 s
    for (const StickSlipEvent& e : monitor.update(t, 0, ft, 0.3)) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].time_s, 0.5, 0.01);
  EXPECT_NEAR(events[0].reported_time_s, events[0].time_s + 0.05, 1.5e-3);
  // the 30 Hz smoothing of the step has settled to within 0.2 N · e^{−2π·30 Hz·50 ms} = 1.6e-5 N
  EXPECT_NEAR(events[0].drop_N, -0.2, 2e-5);
  EXPECT_TRUE(std::isnan(events[0].interval_s));
}

TEST(StickSlipMonitor, SameSamplesGiveTheSameEventsAndJson) {
  const Oracle o{0.02, 500, 0.005, 0.2};
  auto run = [&] {
    StickSlipMonitor monitor;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::vector<std::string> lines;
    for (long i = 0; i < 2000; ++i) {
      const double t = static_cast<double>(i) * kDt;
      for (const StickSlipEvent& e : monitor.update(t, 1, sawtooth_N(o, t) + noise(rng), 0.3))
        lines.push_back(e.details().dump());
    }
    return lines;
  };
  const std::vector<std::string> a = run(), b = run();
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  const nlohmann::json first = nlohmann::json::parse(a.front());
  for (const char* key : {"finger", "slip_time_s", "drop_N", "normal_N", "mu_difference", "frequency_Hz",
                          "spectral_index", "interval_s"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_EQ(first["finger"], 1);
  EXPECT_TRUE(first["interval_s"].is_null());  // the first event of the finger
}

// Stick-slip is an oscillation: one drop alone (a step down of the friction force, a start-up
// transient) is counted but not reported; two within train_gap_s are both reported, the first
// when the second has ended; later drops of the train at once.
TEST(StickSlipMonitor, OnlyDropsInATrainAreReported) {
  StickSlipMonitorConfig c;
  c.max_drop_duration_s = 0.05;
  StickSlipMonitor monitor(c);
  // 0.2 N steps down (each reported after the 50 ms timeout) and back up 0.1 s later: drops at
  // 0.5 s (alone), then 2.0, 2.2, 2.4 s (a train: 0.2 s apart, within the 0.25 s gap)
  auto force = [](double t) {
    for (double t0 : {0.5, 2.0, 2.2, 2.4})
      if (t >= t0 && t < t0 + 0.1) return 0.1;
    return 0.3;
  };
  std::vector<std::pair<double, double>> reported;  // (sample time, event time)
  for (long i = 0; i < 3000; ++i) {
    const double t = static_cast<double>(i) * kDt;
    for (const StickSlipEvent& e : monitor.update(t, 0, force(t), 0.3)) reported.emplace_back(t, e.time_s);
  }
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_NEAR(reported[0].second, 2.0, 0.01);
  EXPECT_NEAR(reported[1].second, 2.2, 0.01);
  EXPECT_EQ(reported[0].first, reported[1].first);  // held until the second drop was due
  EXPECT_NEAR(reported[1].first, 2.25, 2e-3);
  EXPECT_NEAR(reported[2].second, 2.4, 0.01);
  EXPECT_NEAR(reported[2].first, 2.45, 2e-3);  // at once: the train goes on
  EXPECT_EQ(monitor.events(0), 3);
  EXPECT_EQ(monitor.isolated_drops(0), 1);  // the one at 0.5 s
}

TEST(StickSlipMonitor, RejectsABadConfiguration) {
  StickSlipMonitorConfig c;
  c.sample_period_s = 0.0;
  EXPECT_THROW(StickSlipMonitor{c}, std::invalid_argument);
  c = {};
  c.max_drop_duration_s = -1.0;
  EXPECT_THROW(StickSlipMonitor{c}, std::invalid_argument);
  c = {};
  c.train_gap_s = -0.1;
  EXPECT_THROW(StickSlipMonitor{c}, std::invalid_argument);
}

}  // namespace
}  // namespace haptex
