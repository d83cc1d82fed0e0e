// Contacts of the Bullet world against physical truth: force balance of a resting object, the
// soft pad's spring law, body identification and contact geometry, and failure reports.
#include "world/world.h"

#include "world_test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace haptex {
namespace {

using test::contact_force_on_object;
using test::force_on_a;
using test::scene_with_fingers_away;
using test::zero_commands;

struct RestCase {
  ObjectShape shape;
  int substeps;
  const char* name;
};

class RestingObject : public ::testing::TestWithParam<RestCase> {};

// An object dropped from 0.5 mm onto the palm: after settling, the contacts carry its weight
// exactly (Newton: sum of contact forces = -m g), and the planar lock keeps z, vz, wx, wy and
// the out-of-plane quaternion components at exactly zero all the time.
TEST_P(RestingObject, ContactForcesBalanceGravityAndStayInPlane) {
  const RestCase rc = GetParam();
  SceneConfig s = scene_with_fingers_away();
  s.world.substeps = rc.substeps;
  s.object.shape = rc.shape;
  const double half_height = rc.shape == ObjectShape::box ? 0.5 * s.object.size_m.y : s.object.radius_m;
  s.object.X_WO = Pose2{0.003, s.hand.palm.top_y_m + half_height + 0.0005, 0.0};
  World w(s);
  const double weight = s.object.mass_kg * 9.81;
  for (int k = 0; k < 600; ++k) {
    const StepReport r = w.step(zero_commands());
    ASSERT_TRUE(r.ok) << r.reason;
    const World::OutOfPlane o = w.object_out_of_plane();
    ASSERT_EQ(o.z_m, 0.0);
    ASSERT_EQ(o.vz_m_s, 0.0);
    ASSERT_EQ(o.omega_x_rad_s, 0.0);
    ASSERT_EQ(o.omega_y_rad_s, 0.0);
    ASSERT_EQ(o.quat_x, 0.0);
    ASSERT_EQ(o.quat_y, 0.0);
  }
  const haptex_world_view& v = w.view();
  ASSERT_GT(v.num_contacts, 0);
  for (int i = 0; i < v.num_contacts; ++i) {
    const haptex_contact& c = v.contacts[i];
    const bool palm_object = (c.body_a.kind == HAPTEX_BODY_PALM && c.body_b.kind == HAPTEX_BODY_OBJECT) ||
                             (c.body_a.kind == HAPTEX_BODY_OBJECT && c.body_b.kind == HAPTEX_BODY_PALM);
    EXPECT_TRUE(palm_object) << "contact " << i;
    for (const haptex_body_ref* r : {&c.body_a, &c.body_b}) {
      EXPECT_EQ(r->finger, -1);
      EXPECT_EQ(r->link, -1);
    }
    EXPECT_NEAR(std::hypot(c.n_W.x, c.n_W.y), 1.0, 1e-12);
    EXPECT_GE(c.normal_force_N, 0.0);
  }
  const haptex_vec2 f = contact_force_on_object(v);
  EXPECT_NEAR(f.y, weight, 0.005 * weight);
  EXPECT_NEAR(f.x, 0.0, 0.005 * weight);
  EXPECT_NEAR(v.V_WO.vy_m_s, 0.0, 1e-6);
  RecordProperty("force_balance_rel_error", test::sci(std::abs(f.y - weight) / weight));
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, RestingObject,
    ::testing::Values(RestCase{ObjectShape::sphere, 1, "sphere_1"},
                      RestCase{ObjectShape::sphere, 4, "sphere_4"},
                      RestCase{ObjectShape::disc, 1, "disc_1"},
                      RestCase{ObjectShape::box, 1, "box_1"},
                      RestCase{ObjectShape::box, 4, "box_4"}),
    [](const ::testing::TestParamInfo<RestCase>& i) { return std::string(i.param.name); });

// Soft pad. In zero gravity the left finger, bent into an L (distal link pointing down), presses
// its pad onto the top of an object lying on the palm with a Jacobian-transpose force of 0.3 N
// applied at the tip surface centre; the pad is frictionless so the contact force is statically
// determinate. In the static state (1) the pad–object pair carries the commanded 0.3 N (statics,
// independent of Bullet's force readout), (2) that force is k × penetration (Bullet's implicit
// spring erp = h k / (h k + d), cfm = 1 / (h k + d), with the pair's k shared among its points),
// whatever the number of points Bullet uses (a flat pad on a box top comes as 4), and (3) the
// object is in equilibrium between pad and palm.
struct PadCase {
  TipShape tip;
  ObjectShape object;
  int substeps;
  const char* name;
};

class SoftPad : public ::testing::TestWithParam<PadCase> {};

TEST_P(SoftPad, StaticNormalForceIsStiffnessTimesPenetration) {
  const PadCase pc = GetParam();
  constexpr double kPress_N = 0.3;
  SceneConfig s;
  s.world.gravity_m_s2 = {0.0, 0.0};
  s.world.substeps = pc.substeps;
  s.hand.palm.width_m = 0.2;
  s.object.shape = pc.object;
  s.object.size_m = {0.06, 0.02};
  s.object.radius_m = 0.023;
  s.object.mass_kg = 0.1;
  const double half_height = pc.object == ObjectShape::box ? 0.01 : 0.023;
  s.object.X_WO = Pose2{0.0, half_height, 0.0};
  FingerConfig& f = s.hand.left;
  f.tip.shape = pc.tip;
  f.tip.radius_m = 0.025;
  f.tip.stiffness_N_m = 1000.0;
  f.tip.damping_N_s_m = 5.0;
  f.tip.friction = 0.0;
  f.joint_damping_Nm_s_rad = 5e-4;
  const double reach = f.link_lengths_m[2] + f.tip.thickness_m;  // distal joint to tip apex
  f.base_W = Pose2{-(f.link_lengths_m[0] + f.link_lengths_m[1]), 2.0 * half_height + reach, 0.0};
  f.joint_min_deg = {-150.0, -150.0, -150.0};
  f.joint_max_deg = {150.0, 150.0, 150.0};
  f.initial_joint_deg = {0.0, 0.0, -90.0};
  s.hand.right.base_W = Pose2{0.3, 0.0, deg_to_rad(90.0)};

  World w(s);
  for (int k = 0; k < 1500; ++k) {
    haptex_commands c = zero_commands();
    const haptex_finger_state& fs = w.view().fingers[0];
    test::jacobian_transpose(fs, {fs.X_WT.x_m, fs.X_WT.y_m}, {0.0, -kPress_N}, c.joint_torque_Nm[0]);
    const StepReport r = w.step(c);
    ASSERT_TRUE(r.ok) << r.reason;
  }
  const haptex_world_view& v = w.view();
  EXPECT_LT(std::hypot(v.V_WO.vx_m_s, v.V_WO.vy_m_s), 1e-3);
  int points = 0;
  double fn = 0.0, depth_min = 1.0, depth_max = 0.0;
  for (int i = 0; i < v.num_contacts; ++i) {
    const haptex_contact& ct = v.contacts[i];
    const haptex_body_ref& other = ct.body_a.kind == HAPTEX_BODY_FINGER_LINK ? ct.body_a : ct.body_b;
    if (other.kind != HAPTEX_BODY_FINGER_LINK) continue;
    ASSERT_EQ(other.finger, 0);
    ASSERT_EQ(other.link, 2);
    EXPECT_NEAR(std::abs(ct.n_W.y), 1.0, 1e-4);  // the top of the object
    fn += ct.normal_force_N;
    if (ct.penetration_m <= 0.0) continue;  // a speculative point, not touching
    ++points;
    depth_min = std::min(depth_min, ct.penetration_m);
    depth_max = std::max(depth_max, ct.penetration_m);
  }
  ASSERT_GT(points, 0);
  const double k = f.tip.stiffness_N_m;
  EXPECT_NEAR(fn, kPress_N, 0.02 * kPress_N);
  EXPECT_NEAR(fn, k * depth_max, 0.02 * fn);
  EXPECT_NEAR(fn, k * depth_min, 0.02 * fn);
  const haptex_vec2 net = contact_force_on_object(v);
  EXPECT_NEAR(net.x, 0.0, 1e-2 * fn);
  EXPECT_NEAR(net.y, 0.0, 1e-2 * fn);
  RecordProperty("pad_points", points);
  RecordProperty("pad_normal_force_N", test::sci(fn));
  RecordProperty("k_depth_rel_error", test::sci(std::abs(fn - k * depth_max) / fn));
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, SoftPad,
    ::testing::Values(PadCase{TipShape::round, ObjectShape::box, 1, "round_on_box_1"},
                      PadCase{TipShape::round, ObjectShape::box, 4, "round_on_box_4"},
                      PadCase{TipShape::round, ObjectShape::disc, 1, "round_on_disc_1"},
                      PadCase{TipShape::flat, ObjectShape::box, 1, "flat_on_box_1"},
                      PadCase{TipShape::flat, ObjectShape::disc, 4, "flat_on_disc_4"}),
    [](const ::testing::TestParamInfo<PadCase>& i) { return std::string(i.param.name); });

// In the default scene (zero gravity) both pads start on the ball's sides; a light squeeze keeps
// them there. Each distal link reports a contact with the object at its tip surface centre, with
// the normal pointing from B into A.
TEST(WorldContacts, PadContactsNameTheFingerAndTheDistalLink) {
  SceneConfig s;
  s.world.gravity_m_s2 = {0.0, 0.0};
  World w(s);
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(w.step(test::squeeze_commands(w.view(), 0.1, 0.0)).ok);
  const haptex_world_view& v = w.view();
  int found[2] = {0, 0};
  for (int i = 0; i < v.num_contacts; ++i) {
    const haptex_contact& c = v.contacts[i];
    const bool a_is_finger = c.body_a.kind == HAPTEX_BODY_FINGER_LINK;
    const haptex_body_ref& finger = a_is_finger ? c.body_a : c.body_b;
    const haptex_body_ref& other = a_is_finger ? c.body_b : c.body_a;
    if (finger.kind != HAPTEX_BODY_FINGER_LINK || other.kind != HAPTEX_BODY_OBJECT) continue;
    ASSERT_GE(finger.finger, 0);
    ASSERT_LE(finger.finger, 1);
    EXPECT_EQ(finger.link, 2);
    EXPECT_EQ(other.finger, -1);
    EXPECT_EQ(other.link, -1);
    if (c.normal_force_N <= 0.0) continue;
    ++found[finger.finger];
    // contact point on the pad is (close to) the tip surface centre
    const haptex_pose2& T = v.fingers[finger.finger].X_WT;
    const haptex_vec2 p_finger = a_is_finger ? c.p_W_on_a : c.p_W_on_b;
    EXPECT_LT(std::hypot(p_finger.x - T.x_m, p_finger.y - T.y_m), 1e-3);
    // n_W points from body_b into body_a
    const haptex_vec2 from_b_to_a =
        a_is_finger ? haptex_vec2{T.x_m - v.X_WO.x_m, T.y_m - v.X_WO.y_m}
                    : haptex_vec2{v.X_WO.x_m - T.x_m, v.X_WO.y_m - T.y_m};
    const double len = std::hypot(from_b_to_a.x, from_b_to_a.y);
    EXPECT_GT((c.n_W.x * from_b_to_a.x + c.n_W.y * from_b_to_a.y) / len, 0.99);
    EXPECT_LT(std::abs(c.z_W_m), 0.008);  // within the pad's depth
  }
  EXPECT_GE(found[0], 1);
  EXPECT_GE(found[1], 1);
}

// The friction and normal force reported obey Coulomb's cone: with the default μ = 1 (pad 1.0 x
// object 1.0), no contact ever reports |Ft| > μ Fn.
TEST(WorldContacts, FrictionStaysInsideTheCone) {
  SceneConfig s;
  s.world.substeps = 2;
  World w(s);
  int samples = 0;
  for (int k = 0; k < 600; ++k) {
    haptex_commands c = test::squeeze_commands(w.view(), 0.3, 2e-4);
    for (int j = 0; j < 3; ++j) {  // wiggle
      c.joint_torque_Nm[0][j] += 0.004 * std::sin(0.05 * k + j);
      c.joint_torque_Nm[1][j] += 0.004 * std::cos(0.04 * k + j);
    }
    ASSERT_TRUE(w.step(c).ok);
    const haptex_world_view& v = w.view();
    for (int i = 0; i < v.num_contacts; ++i) {
      const haptex_contact& ct = v.contacts[i];
      EXPECT_LE(std::abs(ct.tangential_force_N), 1.0 * ct.normal_force_N + 1e-9);
      EXPECT_GE(ct.normal_force_N, 0.0);
      if (ct.normal_force_N > 0.0 && ct.body_b.kind == HAPTEX_BODY_OBJECT &&
          ct.body_a.kind == HAPTEX_BODY_FINGER_LINK) {
        ++samples;
      }
    }
  }
  EXPECT_GT(samples, 300);
}

// A ball with a ridge (a compound whose centre of mass is off O's origin, the ball's centre)
// dropped ridge-first onto the palm is kicked into rolling. While it rolls on its round part the
// ball's centre, O's origin, stays at height R and moves at v = -omega R; its centre of mass does
// neither (it is 2e-5 m off the centre). So the view must report the pose and twist of O.
TEST(WorldContacts, CompoundObjectReportsThePoseOfItsFrameNotOfItsCentreOfMass) {
  SceneConfig s = scene_with_fingers_away();
  s.object.features.push_back(SurfaceFeatureConfig{});  // ridge 3 mm high, 4 mm wide
  s.object.features[0].angle_deg = 200.0;
  const double R = s.object.radius_m;
  s.object.X_WO = Pose2{0.001, R + 0.003, 0.7};
  World w(s);
  EXPECT_NEAR(w.view().X_WO.x_m, 0.001, 1e-15);
  EXPECT_NEAR(w.view().X_WO.y_m, R + 0.003, 1e-15);
  EXPECT_NEAR(w.view().X_WO.theta_rad, 0.7, 1e-15);
  double worst_y = 0.0, worst_v = 0.0, min_speed = 1.0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(w.step(zero_commands()).ok);
    if (k < 60) continue;
    const haptex_world_view& v = w.view();
    worst_y = std::max(worst_y, std::abs(v.X_WO.y_m - R));
    worst_v = std::max({worst_v, std::abs(v.V_WO.vx_m_s + v.V_WO.omega_rad_s * R),
                        std::abs(v.V_WO.vy_m_s)});
    min_speed = std::min(min_speed, std::abs(v.V_WO.vx_m_s));
  }
  EXPECT_GT(min_speed, 0.01);  // it does roll (about 0.1 m/s)
  EXPECT_LT(worst_y, 2e-6);
  EXPECT_LT(worst_v, 1e-5);
  RecordProperty("rolling_height_error_m", test::sci(worst_y));
  RecordProperty("rolling_velocity_error_m_s", test::sci(worst_v));
}

TEST(WorldReports, ObjectLeavingTheSceneIsNotOk) {
  SceneConfig s = scene_with_fingers_away();
  s.object.X_WO = Pose2{0.0, -0.99, 0.0};  // below the palm, falling
  World w(s);
  StepReport r;
  for (int k = 0; k < 200 && r.ok; ++k) r = w.step(zero_commands());
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("left the scene"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("t = "), std::string::npos) << r.reason;
}

TEST(WorldReports, NonFiniteCommandIsRejectedWithoutStepping) {
  SceneConfig s;
  World w(s);
  haptex_commands c = zero_commands();
  c.joint_torque_Nm[1][2] = std::nan("");
  const StepReport r = w.step(c);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("[1][2]"), std::string::npos) << r.reason;
  EXPECT_EQ(w.view().tick, 0u);
  EXPECT_EQ(w.internal_steps(), 0);
}

}  // namespace
}  // namespace haptex
