// Header-only finger kinematics: forward kinematics of hand-computed poses, Jacobians and gravity
// torques against central finite differences, the wrench mapping against virtual power.
#include <haptex/finger_kinematics.hpp>

#include "finger_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace haptex {
namespace {

namespace kin = haptex::kinematics;
using test::kDeg;
using test::make_finger;

constexpr double kL0 = 0.045, kL1 = 0.035, kL2 = 0.025, kOff = 0.004;

TEST(FingerKinematics, StraightFingerPointsAlongItsBase) {
  // base at 90°, all joints at zero: every link points up, tip at the summed lengths + offset
  haptex_finger_state f = make_finger(0.01, 0.02, 90.0 * kDeg);
  const kin::JointVector q{0.0, 0.0, 0.0};
  const kin::FingerPoints_W pts = kin::joint_positions_W(f, q);
  EXPECT_NEAR(pts.p_WJ[0].x, 0.01, 1e-15);
  EXPECT_NEAR(pts.p_WJ[0].y, 0.02, 1e-15);
  EXPECT_NEAR(pts.p_WJ[1].x, 0.01, 1e-15);
  EXPECT_NEAR(pts.p_WJ[1].y, 0.02 + kL0, 1e-15);
  EXPECT_NEAR(pts.p_WJ[2].y, 0.02 + kL0 + kL1, 1e-15);
  EXPECT_NEAR(pts.p_WE.y, 0.02 + kL0 + kL1 + kL2, 1e-15);
  const haptex_pose2 X_WT = kin::tip_pose_W(f, q);
  EXPECT_NEAR(X_WT.x_m, 0.01, 1e-15);
  EXPECT_NEAR(X_WT.y_m, 0.02 + kL0 + kL1 + kL2 + kOff, 1e-15);
  EXPECT_NEAR(X_WT.theta_rad, 90.0 * kDeg, 1e-15);
}

TEST(FingerKinematics, BentFingerByHand) {
  // base at the origin pointing up; q = (0, 90°, −90°): link 0 up, link 1 to the left (180°),
  // link 2 up again: tip at (−L1, L0 + L2 + offset), pad facing up
  haptex_finger_state f = make_finger(0.0, 0.0, 90.0 * kDeg);
  const kin::JointVector q{0.0, 90.0 * kDeg, -90.0 * kDeg};
  const kin::FingerPoints_W pts = kin::joint_positions_W(f, q);
  EXPECT_NEAR(pts.p_WJ[2].x, -kL1, 1e-15);
  EXPECT_NEAR(pts.p_WJ[2].y, kL0, 1e-15);
  const haptex_pose2 X_WT = kin::tip_pose_W(f, q);
  EXPECT_NEAR(X_WT.x_m, -kL1, 1e-15);
  EXPECT_NEAR(X_WT.y_m, kL0 + kL2 + kOff, 1e-15);
  EXPECT_NEAR(X_WT.theta_rad, 90.0 * kDeg, 1e-15);
  // a point 1 cm along and 2 mm to the left of the distal link
  const haptex_vec2 p = kin::distal_point_W(f, q, {0.01, 0.002});
  EXPECT_NEAR(p.x, -kL1 - 0.002, 1e-15);
  EXPECT_NEAR(p.y, kL0 + 0.01, 1e-15);
  // the round tip's arc centre lies tip_radius behind the surface centre
  f.tip_shape = HAPTEX_TIP_ROUND;
  f.tip_radius_m = 0.025;
  const haptex_vec2 c = kin::tip_arc_centre_W(f, q);
  EXPECT_NEAR(c.x, -kL1, 1e-15);
  EXPECT_NEAR(c.y, kL0 + kL2 + kOff - 0.025, 1e-15);
}

TEST(FingerKinematics, StateOverloadsReadQFromTheState) {
  haptex_finger_state f = make_finger();
  f.q_rad[0] = 0.3;
  f.q_rad[1] = -1.1;
  f.q_rad[2] = -0.4;
  const kin::JointVector q{0.3, -1.1, -0.4};
  EXPECT_EQ(kin::tip_pose_W(f).x_m, kin::tip_pose_W(f, q).x_m);
  EXPECT_EQ(kin::tip_jacobian_W(f)[1][0], kin::tip_jacobian_W(f, q)[1][0]);
  EXPECT_EQ(kin::workspace_margin_rad(f), kin::workspace_margin_rad(f, q));
}

// Central differences of (x, y, theta) of the tip / of a distal point.
kin::Jacobian3 numeric_jacobian(const haptex_finger_state& f, const kin::JointVector& q, haptex_vec2 p_L2P) {
  const double h = 1e-6;
  kin::Jacobian3 J{};
  for (int j = 0; j < 3; ++j) {
    kin::JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const haptex_vec2 pp = kin::distal_point_W(f, qp, p_L2P);
    const haptex_vec2 pm = kin::distal_point_W(f, qm, p_L2P);
    J[0][j] = (pp.x - pm.x) / (2 * h);
    J[1][j] = (pp.y - pm.y) / (2 * h);
    J[2][j] = (kin::distal_link_pose_W(f, qp).theta_rad - kin::distal_link_pose_W(f, qm).theta_rad) / (2 * h);
  }
  return J;
}

TEST(FingerKinematics, JacobiansMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> offset(-0.03, 0.03);
  for (int trial = 0; trial < 50; ++trial) {
    const haptex_finger_state f = make_finger(offset(rng), offset(rng), angle(rng));
    const kin::JointVector q{angle(rng), angle(rng), angle(rng)};
    // tip
    const kin::Jacobian3 J_WT = kin::tip_jacobian_W(f, q);
    const kin::Jacobian3 J_num = numeric_jacobian(f, q, kin::p_L2T_m(f));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(J_WT[r][c], J_num[r][c], 1e-7) << r << "," << c;
    // an arbitrary point on the distal link
    const haptex_vec2 p_L2P{offset(rng), offset(rng)};
    const kin::Jacobian3 J_WP = kin::distal_point_jacobian_W(f, q, p_L2P);
    const kin::Jacobian3 J_pnum = numeric_jacobian(f, q, p_L2P);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(J_WP[r][c], J_pnum[r][c], 1e-7) << r << "," << c;
  }
}

TEST(FingerKinematics, GravityTorquesAreTheGradientOfPotentialEnergy) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const haptex_finger_state f = make_finger(0.0, 0.0, angle(rng));
    const kin::JointVector q{angle(rng), angle(rng), angle(rng)};
    const haptex_vec2 g{std::sin(angle(rng)) * 9.81, -9.81};
    const kin::JointVector tau = kin::gravity_compensation_torques_Nm(f, q, g);
    for (int j = 0; j < 3; ++j) {
      kin::JointVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const double dV = (kin::gravity_potential_J(f, qp, g) - kin::gravity_potential_J(f, qm, g)) / (2 * h);
      EXPECT_NEAR(tau[j], dV, 1e-9) << "joint " << j;
    }
  }
}

TEST(FingerKinematics, GravityTorqueOfAHorizontalFingerByHand) {
  // base pointing along +x, straight, gravity −y: joint j carries Σ_{i>=j} m_i g (x_Ci − x_Jj)
  const haptex_finger_state f = make_finger(0.0, 0.0, 0.0);
  const kin::JointVector tau = kin::gravity_compensation_torques_Nm(f, {0.0, 0.0, 0.0}, {0.0, -9.81});
  const double m0 = 0.015, m1 = 0.010, m2 = 0.008;
  const double x0 = kL0 / 2, x1 = kL0 + kL1 / 2, x2 = kL0 + kL1 + kL2 / 2;
  EXPECT_NEAR(tau[0], 9.81 * (m0 * x0 + m1 * x1 + m2 * x2), 1e-15);
  EXPECT_NEAR(tau[1], 9.81 * (m1 * (x1 - kL0) + m2 * (x2 - kL0)), 1e-15);
  EXPECT_NEAR(tau[2], 9.81 * m2 * kL2 / 2, 1e-15);
  // pointing straight up, gravity does no torque
  const haptex_finger_state up = make_finger(0.0, 0.0, 90.0 * kDeg);
  for (double t : kin::gravity_compensation_torques_Nm(up, {0.0, 0.0, 0.0}, {0.0, -9.81}))
    EXPECT_NEAR(t, 0.0, 1e-15);
}

TEST(FingerKinematics, WrenchTorquesSatisfyVirtualPower) {
  // τ·q̇ = f·v + m ω for the tip twist (v, ω) = J q̇
  const haptex_finger_state f = make_finger();
  const kin::JointVector q{0.4, -1.2, -0.5};
  const kin::JointVector qd{0.3, -0.7, 1.1};
  const kin::Jacobian3 J = kin::tip_jacobian_W(f, q);
  const kin::JointVector tau = kin::joint_torques_for_wrench_Nm(J, 0.3, -0.2, 0.01);
  double v[3] = {0, 0, 0};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[r] += J[r][c] * qd[c];
  EXPECT_NEAR(tau[0] * qd[0] + tau[1] * qd[1] + tau[2] * qd[2], 0.3 * v[0] - 0.2 * v[1] + 0.01 * v[2], 1e-15);
}

TEST(FingerKinematics, WorkspaceMarginIsTheDistanceToTheNearestLimit) {
  const haptex_finger_state f = make_finger();  // limits (−15, 95), (−140, −30), (−100, 10) deg
  EXPECT_NEAR(kin::workspace_margin_rad(f, {0.0, -85.0 * kDeg, -45.0 * kDeg}), 15.0 * kDeg, 1e-15);
  EXPECT_NEAR(kin::workspace_margin_rad(f, {40.0 * kDeg, -35.0 * kDeg, -45.0 * kDeg}), 5.0 * kDeg, 1e-15);
  EXPECT_NEAR(kin::workspace_margin_rad(f, {40.0 * kDeg, -85.0 * kDeg, 12.0 * kDeg}), -2.0 * kDeg, 1e-15);
  EXPECT_EQ(kin::workspace_margin_rad(f, {-15.0 * kDeg, -85.0 * kDeg, -45.0 * kDeg}), 0.0);
}

}  // namespace
}  // namespace haptex
