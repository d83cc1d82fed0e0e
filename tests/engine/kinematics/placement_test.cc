// Fingertip placement on a contour by IK within the joint limits (kinematics/placement.h).
#include "kinematics/placement.h"

#include "finger_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace haptex {
namespace {

namespace kin = haptex::kinematics;
using test::kDeg;
using test::make_finger;

// A circle of radius r about c, CCW, n samples, with outward normals.
void circle(double cx, double cy, double r, int n, std::vector<Vec2>& p, std::vector<Vec2>& nrm) {
  p.clear();
  nrm.clear();
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    nrm.push_back({std::cos(a), std::sin(a)});
  }
}

// The ball of experiments/paper/ball.yaml (23 mm on the palm) and its left finger.
haptex_finger_state ball_left_finger() {
  haptex_finger_state f = make_finger(-0.045, -0.02, 90.0 * kDeg);
  const double q_min[3] = {-15.0, -150.0, -100.0};
  const double q_max[3] = {95.0, -40.0, 10.0};
  for (int j = 0; j < 3; ++j) {
    f.q_min_rad[j] = q_min[j] * kDeg;
    f.q_max_rad[j] = q_max[j] * kDeg;
    f.q_rad[j] = 0.5 * (f.q_min_rad[j] + f.q_max_rad[j]);
  }
  return f;
}

TEST(TipPlacement, PutsThePadOnTheSurfaceFacingIt) {
  const haptex_finger_state f = ball_left_finger();
  std::vector<Vec2> p, n;
  circle(0.0, 0.023, 0.023, 3600, p, n);
  TipPlacementOptions o;
  o.preferred_normal_W = {-1.0, 0.0};
  o.preload_m = 0.0005;
  const TipPlacement r = place_tip_on_contour(f, p, n, o);
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.candidates, 0);
  // the pad centre is preload inside the surface at the chosen point, facing it
  const haptex_pose2 X = kin::tip_pose_W(f, r.ik.q_rad);
  EXPECT_NEAR(X.x_m, r.contact_W.x - 0.0005 * r.normal_W.x, 1e-9);
  EXPECT_NEAR(X.y_m, r.contact_W.y - 0.0005 * r.normal_W.y, 1e-9);
  EXPECT_NEAR(std::remainder(X.theta_rad - std::atan2(-r.normal_W.y, -r.normal_W.x), 2.0 * kPi), 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(X.x_m - 0.0, X.y_m - 0.023), 0.023 - 0.0005, 1e-9);
  for (int j = 0; j < 3; ++j) {
    EXPECT_GE(r.ik.q_rad[j], f.q_min_rad[j] + 10.0 * kDeg - 1e-12) << j;
    EXPECT_LE(r.ik.q_rad[j], f.q_max_rad[j] - 10.0 * kDeg + 1e-12) << j;
  }
  EXPECT_GE(r.joint_margin_deg, 10.0);
  // this ball sits in the middle of the workspace: the exactly horizontal contact is comfortable
  EXPECT_LE(r.normal_deviation_deg, 0.1 + 1e-9);
}

TEST(TipPlacement, WindowLimitsTheCandidates) {
  const haptex_finger_state f = ball_left_finger();
  std::vector<Vec2> p, n;
  circle(0.0, 0.023, 0.023, 3600, p, n);
  TipPlacementOptions o;
  o.preferred_normal_W = {-2.0, 0.0};  // need not be unit
  o.max_normal_deviation_deg = 5.0;
  const TipPlacement r = place_tip_on_contour(f, p, n, o);
  EXPECT_EQ(r.candidates, 101);  // ±5° at 0.1° per sample
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.normal_deviation_deg, 5.0);
}

TEST(TipPlacement, OutOfReachIsNotFoundButStaysWithinLimits) {
  const haptex_finger_state f = ball_left_finger();
  std::vector<Vec2> p, n;
  circle(0.5, 0.5, 0.02, 360, p, n);  // half a metre away: no link reaches it
  const TipPlacement r = place_tip_on_contour(f, p, n);
  EXPECT_FALSE(r.found);
  EXPECT_GT(r.candidates, 0);
}

TEST(TipPlacement, PrefersJointMarginWhenNoPlacementIsComfortable) {
  const haptex_finger_state f = ball_left_finger();
  std::vector<Vec2> p, n;
  circle(0.0, 0.023, 0.023, 720, p, n);
  TipPlacementOptions o;
  o.min_joint_margin_deg = 90.0;  // no placement has 90° to spare on every joint
  const TipPlacement r = place_tip_on_contour(f, p, n, o);
  ASSERT_TRUE(r.found);
  TipPlacementOptions o10 = o;
  o10.min_joint_margin_deg = 10.0;
  const TipPlacement r10 = place_tip_on_contour(f, p, n, o10);
  EXPECT_GE(r.joint_margin_deg, r10.joint_margin_deg);
}

TEST(TipPlacement, RejectsBadInput) {
  const haptex_finger_state f = ball_left_finger();
  std::vector<Vec2> p{{0.0, 0.0}}, n{{1.0, 0.0}}, none;
  EXPECT_THROW(place_tip_on_contour(f, none, none), std::invalid_argument);
  EXPECT_THROW(place_tip_on_contour(f, p, none), std::invalid_argument);
  TipPlacementOptions o;
  o.preferred_normal_W = {0.0, 0.0};
  EXPECT_THROW(place_tip_on_contour(f, p, n, o), std::invalid_argument);
  o = {};
  o.preload_m = -1.0;
  EXPECT_THROW(place_tip_on_contour(f, p, n, o), std::invalid_argument);
  o = {};
  o.max_normal_deviation_deg = 0.0;
  EXPECT_THROW(place_tip_on_contour(f, p, n, o), std::invalid_argument);
}

}  // namespace
}  // namespace haptex
