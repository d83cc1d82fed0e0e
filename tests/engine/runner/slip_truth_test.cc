// SlipTruth: slip onsets from a friction pair's stick/slip state, stick-slip versus slides from
// rest, nearness to features along a closed contour, and the detector's precision and recall.
#include "runner/slip_truth.h"

#include <gtest/gtest.h>

#include <cmath>

namespace haptex {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Feeds a square-wave stick/slip state: stick for stick_s, slip for slip_s, n cycles, 1 ms ticks,
// starting stuck at t0. Returns the time after the last tick.
double feed_cycles(SlipTruth& truth, int finger, double t0, int n, double stick_s, double slip_s, long& transitions,
                   double arc_length_m) {
  const double h = 1e-3;
  double t = t0;
  bool slipping = false;
  for (int c = 0; c < n; ++c) {
    for (double u = 0; u < stick_s - 1e-12; u += h, t += h) {
      if (slipping) ++transitions;
      slipping = false;
      truth.update(t, finger, true, slipping, transitions);
    }
    for (double u = 0; u < slip_s - 1e-12; u += h, t += h) {
      if (!slipping) ++transitions;
      slipping = true;
      if (truth.update(t, finger, true, slipping, transitions)) truth.locate_onset(finger, arc_length_m);
    }
  }
  return t;
}

TEST(SlipTruth, RepeatedShortSticksAreStickSlipTheFirstSlideIsFromRest) {
  SlipTruth truth(SlipTruthConfig{}, {}, 0.1);
  long transitions = 0;
  feed_cycles(truth, 0, 0.0, 10, 0.03, 0.02, transitions, 0.01);
  const nlohmann::json s = truth.summary();
  EXPECT_EQ(s["left"]["slip_onsets"], 10);
  EXPECT_EQ(s["left"]["slides_from_rest"], 1);   // the first: nothing slipped before it
  EXPECT_EQ(s["left"]["stick_slip_onsets"], 9);  // each after a 30 ms stick
  EXPECT_EQ(s["left"]["stick_slip_onsets_near_features"], 0);  // no features at all
  EXPECT_EQ(s["left"]["stick_slip_onsets_elsewhere"], 9);
  EXPECT_EQ(s["right"]["slip_onsets"], 0);
  EXPECT_TRUE(s["detector_precision"].is_null());  // nothing detected
  EXPECT_EQ(s["detector_recall"], 0.0);
}

TEST(SlipTruth, ALongStickMakesTheNextSlideOneFromRest) {
  SlipTruth truth(SlipTruthConfig{}, {}, 0.1);
  long transitions = 0;
  // 0.5 s sticks (> max_stick_s 0.2 s): every slide starts from rest
  feed_cycles(truth, 1, 0.0, 4, 0.5, 0.05, transitions, 0.01);
  const nlohmann::json s = truth.summary();
  EXPECT_EQ(s["right"]["slip_onsets"], 4);
  EXPECT_EQ(s["right"]["slides_from_rest"], 4);
  EXPECT_EQ(s["right"]["stick_slip_onsets"], 0);
}

TEST(SlipTruth, NearnessToAFeatureIsMeasuredAlongTheClosedContour) {
  // features at 1 mm and 50 mm of a 100 mm contour; near: within 5 mm
  SlipTruth truth(SlipTruthConfig{}, {0.001, 0.05}, 0.1);
  long transitions = 0;
  double t = feed_cycles(truth, 0, 0.0, 3, 0.03, 0.02, transitions, 0.098);  // 3 mm from 1 mm, across s = 0
  t = feed_cycles(truth, 0, t, 3, 0.03, 0.02, transitions, 0.030);           // 20 mm from both
  feed_cycles(truth, 0, t, 3, 0.03, 0.02, transitions, 0.0545);               // 4.5 mm from 50 mm
  const nlohmann::json s = truth.summary();
  EXPECT_EQ(s["left"]["slip_onsets"], 9);
  EXPECT_EQ(s["left"]["stick_slip_onsets"], 8);
  EXPECT_EQ(s["left"]["stick_slip_onsets_near_features"], 5);  // 2 + 3 (the first one was from rest)
  EXPECT_EQ(s["left"]["stick_slip_onsets_elsewhere"], 3);
}

TEST(SlipTruth, ASticksOfATickWithinASlideIsABounceNotAnOnset) {
  SlipTruth truth(SlipTruthConfig{}, {}, 0.1);
  EXPECT_FALSE(truth.update(0.000, 0, true, false, 0));
  EXPECT_TRUE(truth.update(0.001, 0, true, true, 1));   // from rest
  ASSERT_NE(truth.last_onset(0), nullptr);
  EXPECT_TRUE(std::isnan(truth.last_onset(0)->stick_before_s));
  EXPECT_TRUE(std::isnan(truth.last_onset(0)->arc_length_m));  // not located
  EXPECT_FALSE(truth.update(0.002, 0, true, true, 1));  // still sliding
  EXPECT_FALSE(truth.update(0.003, 0, true, true, 3));  // stuck and broke loose within the tick
  EXPECT_EQ(truth.last_onset(0), nullptr);
  EXPECT_FALSE(truth.update(0.004, 0, true, false, 4));  // stuck for one tick (< min_stick_s 2 ms)
  EXPECT_FALSE(truth.update(0.005, 0, true, true, 5));
  EXPECT_FALSE(truth.update(0.006, 0, true, false, 6));  // a real stick of 10 ms
  EXPECT_TRUE(truth.update(0.016, 0, true, true, 7));
  EXPECT_NEAR(truth.last_onset(0)->stick_before_s, 0.010, 1e-12);
  EXPECT_TRUE(truth.last_onset(0)->stick_slip);
  const nlohmann::json s = truth.summary();
  EXPECT_EQ(s["left"]["slip_onsets"], 2);
  EXPECT_EQ(s["left"]["bounces"], 2);
  EXPECT_EQ(s["left"]["stick_slip_onsets"], 1);
}

TEST(SlipTruth, WatchingStartsFromRestAndASlideInProgressIsNoOnset) {
  SlipTruth truth(SlipTruthConfig{}, {}, 0.1);
  // the finger becomes watched while its pair already slides: not an onset
  EXPECT_FALSE(truth.update(0.000, 0, true, true, 5));
  EXPECT_FALSE(truth.update(0.001, 0, true, true, 5));
  // it sticks briefly and slips again: a stick-slip onset
  EXPECT_FALSE(truth.update(0.002, 0, true, false, 6));
  EXPECT_TRUE(truth.update(0.010, 0, true, true, 7));
  EXPECT_TRUE(truth.last_onset(0)->stick_slip);
  // unwatched (a phase change) and watched again: the next slide is from rest
  truth.unwatch(0);
  EXPECT_FALSE(truth.update(0.100, 0, true, false, 8));
  EXPECT_TRUE(truth.update(0.110, 0, true, true, 9));
  EXPECT_FALSE(truth.last_onset(0)->stick_slip);
  // contact lost (the pair is no longer tracked) and made again: from rest too
  EXPECT_FALSE(truth.update(0.120, 0, false, false, 0));
  EXPECT_FALSE(truth.update(0.121, 0, true, false, 0));
  EXPECT_TRUE(truth.update(0.130, 0, true, true, 1));
  EXPECT_FALSE(truth.last_onset(0)->stick_slip);
}

TEST(SlipTruth, DetectorPrecisionAndRecallAgainstTheTrueOnsets) {
  SlipTruth truth(SlipTruthConfig{}, {}, 0.1);
  long transitions = 0;
  // stick 30 ms, slip 20 ms: onsets at 30, 80, 130, ... ms (10 of them; 9 stick-slip)
  feed_cycles(truth, 0, 0.0, 10, 0.03, 0.02, transitions, kNaN);
  truth.add_detected(0, 0.085);  // 5 ms after the onset at 80 ms: matched
  truth.add_detected(0, 0.140);  // 10 ms after 130 ms: matched (window 50 ms before .. 10 ms after)
  truth.add_detected(0, 0.400);  // 20 ms after the onset at 380 ms: matched
  truth.add_detected(1, 0.085);  // the other finger never slipped: unmatched
  const nlohmann::json s = truth.summary();
  EXPECT_EQ(s["left"]["detected_events"], 3);
  EXPECT_EQ(s["left"]["detected_matching_a_true_onset"], 3);
  EXPECT_EQ(s["right"]["detected_matching_a_true_onset"], 0);
  EXPECT_DOUBLE_EQ(s["detector_precision"].get<double>(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(s["detector_recall"].get<double>(), 3.0 / 9.0);
}

}  // namespace
}  // namespace haptex
