// Inverse kinematics within joint limits, and the sampled tip workspace.
#include "kinematics/kinematics.h"

#include "finger_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace haptex {
namespace {

namespace kin = haptex::kinematics;
using test::kDeg;
using test::make_finger;

void expect_within_limits(const haptex_finger_state& f, const std::array<double, 3>& q) {
  for (int j = 0; j < 3; ++j) {
    EXPECT_GE(q[j], f.q_min_rad[j]) << "joint " << j;
    EXPECT_LE(q[j], f.q_max_rad[j]) << "joint " << j;
  }
}

TEST(TipIk, ReachesReachablePosesTo1nm) {
  const haptex_finger_state f = make_finger();  // starts at mid-range
  std::mt19937 rng(3);
  int trials = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // a target that some in-limit configuration reaches
    kin::JointVector q_true{};
    for (int j = 0; j < 3; ++j) {
      std::uniform_real_distribution<double> d(f.q_min_rad[j], f.q_max_rad[j]);
      q_true[j] = d(rng);
    }
    const haptex_pose2 target = kin::tip_pose_W(f, q_true);
    const TipIkResult r = solve_tip_ik(f, target);
    ++trials;
    ASSERT_TRUE(r.reached) << "trial " << trial << ": error " << r.position_error_m << " m, "
                           << r.angle_error_rad << " rad after " << r.iterations << " iterations";
    EXPECT_LE(r.position_error_m, 1e-9);
    EXPECT_LE(std::abs(r.angle_error_rad), 1e-9);
    const haptex_pose2 X = kin::tip_pose_W(f, r.q_rad);
    EXPECT_NEAR(X.x_m, target.x_m, 1e-9);
    EXPECT_NEAR(X.y_m, target.y_m, 1e-9);
    EXPECT_NEAR(X.x_m, r.X_WT.x_m, 1e-15);
    expect_within_limits(f, r.q_rad);
  }
  EXPECT_EQ(trials, 200);
}

TEST(TipIk, PositionOnlyIgnoresTheAngle) {
  const haptex_finger_state f = make_finger();
  haptex_pose2 target = kin::tip_pose_W(f, {30.0 * kDeg, -80.0 * kDeg, -40.0 * kDeg});
  target.theta_rad += 2.0;  // an angle no configuration near there has
  TipIkOptions options;
  options.match_angle = false;
  const TipIkResult r = solve_tip_ik(f, target, options);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.position_error_m, 1e-9);
  EXPECT_EQ(r.angle_error_rad, 0.0);
  expect_within_limits(f, r.q_rad);
}

TEST(TipIk, TooFarTargetStopsAtFullStretchWithinLimits) {
  // straight along the base direction (q = 0 is inside the proximal and distal ranges, but the
  // middle joint is limited to [−140°, −30°]), so the best reach is short of the target
  haptex_finger_state f = make_finger(0.0, 0.0, 90.0 * kDeg);
  const haptex_pose2 target{0.0, 0.5, 90.0 * kDeg};
  TipIkOptions options;
  options.match_angle = false;
  const TipIkResult r = solve_tip_ik(f, target, options);
  EXPECT_FALSE(r.reached);
  expect_within_limits(f, r.q_rad);
  EXPECT_TRUE(r.at_joint_limit);
  EXPECT_GT(r.position_error_m, 0.5 - (0.045 + 0.035 + 0.025 + 0.004));

  // with the middle joint allowed to straighten, the residual is exactly the missing distance
  f.q_max_rad[1] = 10.0 * kDeg;
  const TipIkResult s = solve_tip_ik(f, target, options);
  EXPECT_FALSE(s.reached);
  EXPECT_NEAR(s.position_error_m, 0.5 - (0.045 + 0.035 + 0.025 + 0.004), 1e-9);
  expect_within_limits(f, s.q_rad);
}

TEST(TipIk, TargetOnlyReachableOutsideTheLimitsIsNotReached) {
  const haptex_finger_state f = make_finger();
  // reachable by a configuration with the middle joint at −10°, outside its range [−140, −30]
  const haptex_pose2 target = kin::tip_pose_W(f, {20.0 * kDeg, -10.0 * kDeg, -20.0 * kDeg});
  const TipIkResult r = solve_tip_ik(f, target);
  EXPECT_FALSE(r.reached);
  EXPECT_GT(r.position_error_m + std::abs(r.angle_error_rad), 1e-6);
  expect_within_limits(f, r.q_rad);
}

TEST(TipIk, RejectsBadOptions) {
  const haptex_finger_state f = make_finger();
  TipIkOptions bad;
  bad.max_iterations = 0;
  EXPECT_THROW(solve_tip_ik(f, {0, 0.1, 0}, bad), std::invalid_argument);
  bad = {};
  bad.position_tolerance_m = 0.0;
  EXPECT_THROW(solve_tip_ik(f, {0, 0.1, 0}, bad), std::invalid_argument);
}

TEST(TipWorkspace, SamplesCoverTheGridWithinLimits) {
  const haptex_finger_state f = make_finger();
  const int n = 7;
  const std::vector<WorkspaceSample> samples = sample_tip_workspace(f, n);
  ASSERT_EQ(samples.size(), static_cast<size_t>(n * n * n));
  bool min_corner = false, max_corner = false;
  for (const WorkspaceSample& s : samples) {
    expect_within_limits(f, s.q_rad);
    const haptex_pose2 X = kin::tip_pose_W(f, s.q_rad);
    EXPECT_EQ(X.x_m, s.X_WT.x_m);
    EXPECT_EQ(X.y_m, s.X_WT.y_m);
    EXPECT_EQ(X.theta_rad, s.X_WT.theta_rad);
    min_corner = min_corner || (s.q_rad[0] == f.q_min_rad[0] && s.q_rad[1] == f.q_min_rad[1] &&
                                s.q_rad[2] == f.q_min_rad[2]);
    max_corner = max_corner || (s.q_rad[0] == f.q_max_rad[0] && s.q_rad[1] == f.q_max_rad[1] &&
                                s.q_rad[2] == f.q_max_rad[2]);
  }
  EXPECT_TRUE(min_corner);
  EXPECT_TRUE(max_corner);
  // every sample is within the finger's reach of its base
  for (const WorkspaceSample& s : samples)
    EXPECT_LE(std::hypot(s.X_WT.x_m - f.X_WB.x_m, s.X_WT.y_m - f.X_WB.y_m), 0.109 + 1e-15);

  const std::vector<WorkspaceSample> one = sample_tip_workspace(f, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].q_rad[1], 0.5 * (f.q_min_rad[1] + f.q_max_rad[1]), 1e-15);
  EXPECT_THROW(sample_tip_workspace(f, 0), std::invalid_argument);
}

}  // namespace
}  // namespace haptex
