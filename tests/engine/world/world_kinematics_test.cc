// Finger kinematics, joint limits and torque application of the Bullet world, checked against an
// independent planar forward kinematics and against the dynamics' own scaling laws.
#include "world/world.h"

#include "core/errors.h"
#include "world_test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace haptex {
namespace {

using test::fk_angle;
using test::fk_point;
using test::scene_with_fingers_away;
using test::zero_commands;

// Max distance between the planar FK (from the view's joint angles) and Bullet's own link
// transforms, over the joints, link ends and the tip frame of both fingers.
double fk_error(const World& w) {
  const haptex_world_view& v = w.view();
  double err = 0.0;
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
    const haptex_finger_state& s = v.fingers[f];
    for (int l = 0; l < HAPTEX_JOINTS_PER_FINGER; ++l) {
      for (double frac : {0.0, 0.5, 1.0}) {
        const double along = frac * s.link_length_m[l];
        const haptex_vec2 ref = fk_point(s, l, along);
        // a point off the axis too, to catch a wrong link orientation
        const haptex_vec2 ref_off = {ref.x - 0.003 * std::sin(fk_angle(s, l)),
                                     ref.y + 0.003 * std::cos(fk_angle(s, l))};
        const haptex_vec2 got = w.link_point_W(f, l, {along, 0.0});
        const haptex_vec2 got_off = w.link_point_W(f, l, {along, 0.003});
        err = std::max({err, std::hypot(got.x - ref.x, got.y - ref.y),
                        std::hypot(got_off.x - ref_off.x, got_off.y - ref_off.y)});
      }
    }
    const int d = HAPTEX_JOINTS_PER_FINGER - 1;
    const haptex_vec2 tip = fk_point(s, d, s.link_length_m[d] + s.tip_offset_m);
    err = std::max(err, std::hypot(s.X_WT.x_m - tip.x, s.X_WT.y_m - tip.y));
    err = std::max(err, std::abs(s.X_WT.theta_rad - fk_angle(s, d)));
  }
  return err;
}

TEST(WorldKinematics, ForwardKinematicsMatchesBulletForRandomConfigurations) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    SceneConfig s = scene_with_fingers_away();
    s.world.gravity_m_s2 = {0.0, 0.0};
    for (FingerConfig* fc : {&s.hand.left, &s.hand.right}) {
      fc->base_W.theta_rad = 2.0 * kPi * u01(rng) - kPi;
      for (int j = 0; j < 3; ++j) {
        fc->initial_joint_deg[j] =
            fc->joint_min_deg[j] + u01(rng) * (fc->joint_max_deg[j] - fc->joint_min_deg[j]);
      }
    }
    World w(s);
    const haptex_world_view& v = w.view();
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(v.fingers[0].q_rad[j], deg_to_rad(s.hand.left.initial_joint_deg[j]), 1e-12);
      EXPECT_NEAR(v.fingers[1].q_rad[j], deg_to_rad(s.hand.right.initial_joint_deg[j]), 1e-12);
    }
    worst = std::max(worst, fk_error(w));
  }
  EXPECT_LT(worst, 1e-6);
  RecordProperty("max_fk_error_m", test::sci(worst));
}

TEST(WorldKinematics, ForwardKinematicsStillMatchesAfterMotion) {
  SceneConfig s = scene_with_fingers_away();
  s.world.substeps = 3;
  World w(s);
  haptex_commands c = zero_commands();
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    for (int j = 0; j < 3; ++j) {
      c.joint_torque_Nm[0][j] = 0.004 * std::sin(0.02 * k + j);
      c.joint_torque_Nm[1][j] = -0.004 * std::cos(0.03 * k + j);
    }
    ASSERT_TRUE(w.step(c).ok);
    worst = std::max(worst, fk_error(w));
  }
  EXPECT_LT(worst, 1e-6);
  // the fingers did move
  EXPECT_GT(std::abs(w.view().fingers[0].q_rad[0] - deg_to_rad(s.hand.left.initial_joint_deg[0])),
            1e-3);
}

TEST(WorldKinematics, StaticFingerFieldsComeFromTheConfig) {
  SceneConfig s;
  World w(s);
  const haptex_world_view& v = w.view();
  EXPECT_EQ(v.struct_size, sizeof(haptex_world_view));
  EXPECT_EQ(v.tick, 0u);
  EXPECT_EQ(v.time_s, 0.0);
  EXPECT_EQ(v.time_step_s, s.world.time_step_s);
  const FingerConfig* fcs[2] = {&s.hand.left, &s.hand.right};
  for (int f = 0; f < 2; ++f) {
    const haptex_finger_state& fs = v.fingers[f];
    const FingerConfig& fc = *fcs[f];
    EXPECT_EQ(fs.X_WB.x_m, fc.base_W.x_m);
    EXPECT_EQ(fs.X_WB.theta_rad, fc.base_W.theta_rad);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(fs.link_length_m[j], fc.link_lengths_m[j]);
      EXPECT_EQ(fs.link_mass_kg[j], fc.link_masses_kg[j]);
      EXPECT_EQ(fs.link_com_m[j], 0.5 * fc.link_lengths_m[j]);
      EXPECT_DOUBLE_EQ(fs.q_min_rad[j], deg_to_rad(fc.joint_min_deg[j]));
      EXPECT_DOUBLE_EQ(fs.q_max_rad[j], deg_to_rad(fc.joint_max_deg[j]));
      EXPECT_EQ(fs.tau_applied_Nm[j], 0.0);
    }
    EXPECT_EQ(fs.tip_offset_m, fc.tip.thickness_m);
    EXPECT_EQ(fs.tip_half_width_m, fc.tip.half_width_m);
  }
  EXPECT_EQ(v.fingers[0].tip_shape, HAPTEX_TIP_FLAT);
  EXPECT_EQ(v.fingers[0].tip_radius_m, 0.0);
  EXPECT_EQ(v.fingers[1].tip_shape, HAPTEX_TIP_ROUND);
  EXPECT_EQ(v.fingers[1].tip_radius_m, 0.025);
  EXPECT_EQ(v.object_mass_kg, s.object.mass_kg);
  EXPECT_DOUBLE_EQ(v.object_inertia_zz_kg_m2, 0.4 * 0.03 * 0.023 * 0.023);
  EXPECT_EQ(v.palm_top_y_m, 0.0);
  EXPECT_EQ(v.X_WO.x_m, s.object.X_WO.x_m);
  EXPECT_EQ(v.X_WO.y_m, s.object.X_WO.y_m);

  World w2(s);
  ASSERT_TRUE(w2.step(zero_commands()).ok);
  ASSERT_TRUE(w2.step(zero_commands()).ok);
  EXPECT_EQ(w2.view().tick, 2u);
  EXPECT_DOUBLE_EQ(w2.view().time_s, 2.0 * s.world.time_step_s);
  EXPECT_EQ(w2.internal_steps(), 2);
}

TEST(WorldKinematics, InitialAngleOutsideLimitsIsAConfigError) {
  SceneConfig s;
  s.hand.left.initial_joint_deg[1] = -20.0;  // limits [-140, -30]
  try {
    World w(s);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hand.left.initial_joint_deg[1]"), std::string::npos)
        << e.what();
  }
}

TEST(WorldKinematics, ImpossibleRoundTipIsAConfigError) {
  SceneConfig s;
  s.hand.right.tip.radius_m = 0.008;  // smaller than the half width 0.010
  EXPECT_THROW(World w(s), ConfigError);
  s = SceneConfig{};
  s.hand.right.tip.radius_m = 0.011;  // arc sagitta 6.4 mm > pad thickness 4 mm
  EXPECT_THROW(World w(s), ConfigError);
}

// A failure half-way through building (after the palm is in the Bullet world) must unwind cleanly.
TEST(WorldKinematics, ConfigErrorDuringBuildUnwinds) {
  SceneConfig s;
  s.object.shape = ObjectShape::box;
  s.object.size_m = {0.004, 0.004};
  s.object.collision_margin_m = 0.004;  // larger than half the box's half size
  EXPECT_THROW(World w(s), ConfigError);
  World ok{SceneConfig{}};  // and the process is still fine
  EXPECT_TRUE(ok.step(zero_commands()).ok);
}

// A constant torque of 0.05 N·m pushes a joint into each of its limits (fingers in free space,
// gravity on). The other joints get gravity compensation and damping, as a controller would give
// them: with several limits engaged at once and a flailing finger, Bullet's 10 Gauss–Seidel
// iterations can leave about 1 mrad of violation (see the report).
class JointLimit : public ::testing::TestWithParam<int> {};

TEST_P(JointLimit, HoldsAgainstAConstantTorque) {
  SceneConfig s = scene_with_fingers_away();
  s.world.substeps = GetParam();
  World w(s);
  const double lmax = deg_to_rad(s.hand.left.joint_max_deg[1]);   // -30 deg
  const double rmin = deg_to_rad(s.hand.right.joint_min_deg[1]);  // +30 deg (mirrored)
  double worst_over = 0.0, worst_beyond = 0.0;
  for (int k = 0; k < 600; ++k) {
    haptex_commands c = zero_commands();
    for (int f = 0; f < 2; ++f) {
      const haptex_finger_state& fs = w.view().fingers[f];
      test::gravity_compensation(fs, w.view().gravity_W_m_s2, c.joint_torque_Nm[f]);
      for (int j = 0; j < 3; ++j) c.joint_torque_Nm[f][j] -= 1e-3 * fs.qd_rad_s[j];
    }
    c.joint_torque_Nm[0][1] += 0.05;  // left middle joint into its upper limit
    c.joint_torque_Nm[1][1] -= 0.05;  // right middle joint into its lower limit
    ASSERT_TRUE(w.step(c).ok);
    const haptex_world_view& v = w.view();
    worst_beyond = std::max({worst_beyond, v.fingers[0].q_rad[1] - lmax, rmin - v.fingers[1].q_rad[1]});
    if (k >= 300) {
      worst_over = std::max({worst_over, std::abs(v.fingers[0].q_rad[1] - lmax),
                             std::abs(v.fingers[1].q_rad[1] - rmin)});
    }
  }
  EXPECT_LT(worst_over, 1e-3);
  // the impact on the limit overshoots by about (impact speed) x (internal step)
  EXPECT_LT(worst_beyond, 0.03);
  RecordProperty("max_limit_error_rad", test::sci(worst_over));
  RecordProperty("max_overshoot_rad", test::sci(worst_beyond));
}

INSTANTIATE_TEST_SUITE_P(Substeps, JointLimit, ::testing::Values(1, 4));

// From rest in zero gravity, one tick of a constant torque gives qd = h M(q0)^-1 tau + O(a h^2)
// relative (a = joint acceleration), whatever the number of substeps, if the torque is written
// once per substep. Accumulating it (tau, 2 tau, 3 tau, 4 tau) would give 2.5 times the velocity
// with 4 substeps. The torque is tiny so that a h^2 ~ 1e-8 and the check can be tight.
TEST(WorldTorque, IsWrittenNotAccumulatedAcrossSubsteps) {
  constexpr double kTau = 1e-6;  // N·m
  auto one_tick_qd = [&](int substeps, std::array<double, 6>* tau_applied) {
    SceneConfig s = scene_with_fingers_away();
    s.world.gravity_m_s2 = {0.0, 0.0};
    s.world.substeps = substeps;
    World w(s);
    haptex_commands c = zero_commands();
    for (int j = 0; j < 3; ++j) {
      c.joint_torque_Nm[0][j] = kTau;
      c.joint_torque_Nm[1][j] = -kTau;
    }
    EXPECT_TRUE(w.step(c).ok);
    std::array<double, 6> qd{};
    for (int f = 0; f < 2; ++f) {
      for (int j = 0; j < 3; ++j) {
        qd[3 * f + j] = w.view().fingers[f].qd_rad_s[j];
        (*tau_applied)[3 * f + j] = w.view().fingers[f].tau_applied_Nm[j];
      }
    }
    return qd;
  };
  std::array<double, 6> tau1{}, tau4{};
  const std::array<double, 6> qd1 = one_tick_qd(1, &tau1);
  const std::array<double, 6> qd4 = one_tick_qd(4, &tau4);
  double worst = 0.0, norm = 0.0;
  for (int i = 0; i < 6; ++i) norm = std::max(norm, std::abs(qd1[i]));
  ASSERT_GT(norm, 0.0);
  for (int i = 0; i < 6; ++i) {
    worst = std::max(worst, std::abs(qd4[i] - qd1[i]) / norm);
    EXPECT_EQ(tau1[i], (i < 3 ? kTau : -kTau));
    EXPECT_EQ(tau4[i], (i < 3 ? kTau : -kTau));
  }
  EXPECT_LT(worst, 1e-6);
  RecordProperty("relative_qd_difference", test::sci(worst));
}

// Joint damping is the torque -d·qd written with the command; the view reports its mean over
// the substeps.
TEST(WorldTorque, JointDampingOpposesVelocity) {
  SceneConfig s = scene_with_fingers_away();
  s.world.gravity_m_s2 = {0.0, 0.0};
  s.world.substeps = 2;
  s.hand.left.joint_damping_Nm_s_rad = 2e-4;
  World w(s);
  haptex_commands c = zero_commands();
  c.joint_torque_Nm[0][0] = 2e-3;
  for (int k = 0; k < 49; ++k) ASSERT_TRUE(w.step(c).ok);
  const haptex_finger_state before = w.view().fingers[0];
  ASSERT_TRUE(w.step(c).ok);
  const haptex_finger_state& f = w.view().fingers[0];
  ASSERT_GT(f.qd_rad_s[0], 1e-3);
  // the torque written at the start of each substep is cmd - d·qd(start of substep), so the mean
  // lies between the values for the velocities at the start and at the end of the tick
  for (int j = 0; j < 3; ++j) {
    const double a = c.joint_torque_Nm[0][j] - 2e-4 * before.qd_rad_s[j];
    const double b = c.joint_torque_Nm[0][j] - 2e-4 * f.qd_rad_s[j];
    EXPECT_GE(f.tau_applied_Nm[j], std::min(a, b) - 1e-15) << "joint " << j;
    EXPECT_LE(f.tau_applied_Nm[j], std::max(a, b) + 1e-15) << "joint " << j;
    EXPECT_NE(f.tau_applied_Nm[j], c.joint_torque_Nm[0][j]) << "joint " << j;
  }
  // right finger: no damping, torque is exactly the command (zero)
  for (int j = 0; j < 3; ++j) EXPECT_EQ(w.view().fingers[1].tau_applied_Nm[j], 0.0);
}

}  // namespace
}  // namespace haptex
