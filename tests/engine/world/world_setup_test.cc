// The tuned Bullet set-up (WorldOptions, world/bullet_setup.h, world/round_pad_shape.h) leaves the
// physics as it was: each tuning, switched off on its own, gives the same trajectories and
// contacts as the tuned world under the same commands — in a held grasp, while contacts are made
// and broken, and with the pads pressed on each other. Also: what each set-up hands Bullet's
// narrowphase and solver (WorldStepStats), and that joint-limit rows appear only at a limit.
#include "world/world.h"
#include "world/world_checks.h"

#include "world_test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace haptex {
namespace {

using test::zero_commands;

// ---- the round pad's support points -----------------------------------------------------------

TEST(RoundPadShape, SupportPointsAreThoseOfTheFullHullScanBitForBit) {
  for (double radius_m : {0.025, 0.015, 0.0105}) {
    TipConfig tip;
    tip.shape = TipShape::round;
    tip.radius_m = radius_m;
    const world_checks::SupportCheck c = world_checks::round_pad_support(tip, 200000, 12345);
    EXPECT_EQ(c.mismatches, 0) << "radius " << radius_m << ": " << c.mismatches << " of " << c.directions;
    EXPECT_GT(c.directions, 200000);
  }
}

// ---- trajectories of the set-ups under the same commands --------------------------------------

// The physical state of a view, and its contacts as a set (Bullet lists manifolds in creation
// order, which the set-ups may change; the contacts themselves must not).
struct Snapshot {
  std::vector<double> state;
  std::vector<std::tuple<int, int, int, int, int, int, double, double, double, double>> contacts;
};

Snapshot snapshot(const haptex_world_view& v) {
  Snapshot s;
  for (const haptex_finger_state& f : v.fingers) {
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
      s.state.push_back(f.q_rad[j]);
      s.state.push_back(f.qd_rad_s[j]);
      s.state.push_back(f.tau_applied_Nm[j]);
    }
  }
  for (double x : {v.X_WO.x_m, v.X_WO.y_m, v.X_WO.theta_rad, v.V_WO.vx_m_s, v.V_WO.vy_m_s, v.V_WO.omega_rad_s})
    s.state.push_back(x);
  for (int i = 0; i < v.num_contacts; ++i) {
    const haptex_contact& c = v.contacts[i];
    s.contacts.emplace_back(c.body_a.kind, c.body_a.finger, c.body_a.link, c.body_b.kind, c.body_b.finger,
                            c.body_b.link, c.p_W_on_a.x, c.p_W_on_a.y, c.normal_force_N, c.tangential_force_N);
  }
  std::sort(s.contacts.begin(), s.contacts.end());
  return s;
}

using Controller = std::function<haptex_commands(const haptex_world_view&, int tick)>;

// A contact the tuned pair filter never lets happen: a link on the palm, or two links of one finger.
bool filtered_out(const haptex_contact& c) {
  const haptex_body_ref &a = c.body_a, &b = c.body_b;
  const bool links = a.kind == HAPTEX_BODY_FINGER_LINK && b.kind == HAPTEX_BODY_FINGER_LINK;
  const bool palm_link = (a.kind == HAPTEX_BODY_PALM && b.kind == HAPTEX_BODY_FINGER_LINK) ||
                         (b.kind == HAPTEX_BODY_PALM && a.kind == HAPTEX_BODY_FINGER_LINK);
  return palm_link || (links && a.finger == b.finger);
}

struct Comparison {
  int first_difference_tick = -1;  // -1: bit for bit identical all along
  int first_filtered_contact_tick = -1;  // world b touched with a pair the tuned filter drops
  double max_state_difference = 0.0;
  int ticks_with_contacts = 0;
  int max_contacts = 0;
  bool contacts_made_and_broken = false;
};

// Steps a world of each set-up with the commands the controller computes from world a's view.
Comparison compare(const SceneConfig& scene, const WorldOptions& oa, const WorldOptions& ob,
                   const Controller& controller, int ticks) {
  auto a = std::make_unique<World>(scene, oa);
  auto b = std::make_unique<World>(scene, ob);
  Comparison r;
  int previous_contacts = 0;
  bool made = false, broken = false;
  for (int k = 0; k < ticks; ++k) {
    const haptex_commands c = controller(a->view(), k);
    const StepReport ra = a->step(c);
    const StepReport rb = b->step(c);
    EXPECT_TRUE(ra.ok && rb.ok) << ra.reason << rb.reason;
    if (!ra.ok || !rb.ok) break;
    const Snapshot sa = snapshot(a->view()), sb = snapshot(b->view());
    for (size_t i = 0; i < sa.state.size(); ++i)
      r.max_state_difference = std::max(r.max_state_difference, std::abs(sa.state[i] - sb.state[i]));
    if (r.first_difference_tick < 0 && (sa.state != sb.state || sa.contacts != sb.contacts)) r.first_difference_tick = k;
    for (int i = 0; i < b->view().num_contacts && r.first_filtered_contact_tick < 0; ++i)
      if (filtered_out(b->view().contacts[i])) r.first_filtered_contact_tick = k;
    const int n = a->view().num_contacts;
    r.ticks_with_contacts += n > 0 ? 1 : 0;
    r.max_contacts = std::max(r.max_contacts, n);
    made = made || n > previous_contacts;
    broken = broken || n < previous_contacts;
    previous_contacts = n;
  }
  r.contacts_made_and_broken = made && broken;
  return r;
}

// Held ball with torque noise (the determinism test's grasp): contacts persist.
haptex_commands noisy_squeeze(const haptex_world_view& v, int tick) {
  static thread_local std::mt19937_64 rng;
  if (tick == 0) rng.seed(7);
  std::uniform_real_distribution<double> noise(-0.003, 0.003);
  haptex_commands c = test::squeeze_commands(v, 0.3, 2e-4);
  for (int j = 0; j < 3; ++j) {
    c.joint_torque_Nm[0][j] += noise(rng);
    c.joint_torque_Nm[1][j] += noise(rng);
  }
  return c;
}

// The fingers let the ball drop onto the palm, open, close on it again and lift it: pad, palm and
// link contacts are made and broken.
haptex_commands open_and_close(const haptex_world_view& v, int tick) {
  const int phase = tick % 1200;
  const double squeeze_N = phase < 300 ? 0.3 : phase < 600 ? -0.15 : 0.45;
  return test::squeeze_commands(v, squeeze_N, 2e-4);
}

// No object between the fingers: the pads are pressed on each other (round on flat, the default
// hand; or round on round).
haptex_commands pads_together(const haptex_world_view& v, int) {
  haptex_commands c{};
  for (int f = 0; f < 2; ++f) {
    const haptex_finger_state& s = v.fingers[f];
    const haptex_finger_state& o = v.fingers[1 - f];
    const double dx = o.X_WT.x_m - s.X_WT.x_m, dy = o.X_WT.y_m - s.X_WT.y_m;
    const double len = std::max(std::hypot(dx, dy), 1e-9);
    double t_jt[3], t_g[3];
    test::jacobian_transpose(s, {s.X_WT.x_m, s.X_WT.y_m}, {0.2 * dx / len, 0.2 * dy / len}, t_jt);
    test::gravity_compensation(s, v.gravity_W_m_s2, t_g);
    for (int j = 0; j < 3; ++j) c.joint_torque_Nm[f][j] = t_jt[j] + t_g[j] - 2e-4 * s.qd_rad_s[j];
  }
  return c;
}

SceneConfig pads_scene(bool both_round) {
  SceneConfig s;
  s.world.gravity_m_s2 = {0.0, 0.0};
  s.object.X_WO = Pose2{0.6, 0.3, 0.0};  // far away: nothing touches it
  if (both_round) {
    s.hand.left.tip.shape = TipShape::round;
    s.hand.left.tip.radius_m = 0.015;
    s.hand.right.tip.radius_m = 0.015;
  }
  return s;
}

struct Variant {
  const char* name;
  WorldOptions options;
};

std::vector<Variant> variants() {
  WorldOptions hull, uncull, unfiltered;
  hull.fast_round_pad = false;
  uncull.cull_narrowphase = false;
  unfiltered.filter_pairs = false;
  return {{"hull_pad", hull}, {"no_culling", uncull}, {"no_pair_filter", unfiltered}, {"naive", WorldOptions::naive()}};
}

struct SceneCase {
  const char* name;
  std::function<SceneConfig()> scene;
  Controller controller;
  int ticks;
  bool contacts_change;  // the scenario makes and breaks contacts
};

std::vector<SceneCase> scene_cases() {
  return {
      {"held_ball", [] { return SceneConfig{}; }, noisy_squeeze, 2000, false},
      {"held_ball_4_substeps", [] { SceneConfig s; s.world.substeps = 4; return s; }, noisy_squeeze, 1000, false},
      {"open_and_close", [] { return SceneConfig{}; }, open_and_close, 3600, true},
      {"pads_round_on_flat", [] { return pads_scene(false); }, pads_together, 1500, false},
      {"pads_round_on_round", [] { return pads_scene(true); }, pads_together, 1500, false},
  };
}

// Every tuning, off on its own (and all of them off), against the tuned world, in every scene.
// The round-pad shape and the narrowphase culling are exact by construction: bit for bit
// everywhere. Without the pair filter the physics is the same bit for bit too, until a pair the
// filter drops actually touches — which the filter exists to prevent: a link on the palm, or a
// finger on itself (in open_and_close the right finger curls until its distal link meets its
// proximal one; the tuned world, by design, lets a finger pass through itself).
TEST(WorldSetup, EachTuningLeavesTrajectoriesAndContactsBitIdentical) {
  for (const SceneCase& sc : scene_cases()) {
    for (const Variant& var : variants()) {
      const Comparison r = compare(sc.scene(), WorldOptions{}, var.options, sc.controller, sc.ticks);
      if (var.options.filter_pairs) {
        EXPECT_EQ(r.first_difference_tick, -1)
            << sc.name << " vs " << var.name << ": first difference at tick " << r.first_difference_tick
            << ", max state difference " << r.max_state_difference;
      } else if (r.first_difference_tick >= 0) {
        EXPECT_GE(r.first_filtered_contact_tick, 0) << sc.name << " vs " << var.name << ": differs at tick "
                                                    << r.first_difference_tick << " without a filtered contact";
        EXPECT_GE(r.first_difference_tick, r.first_filtered_contact_tick) << sc.name << " vs " << var.name;
        RecordProperty(std::string(sc.name) + "_" + var.name + "_first_filtered_contact_tick",
                       r.first_filtered_contact_tick);
      }
      EXPECT_GT(r.ticks_with_contacts, sc.ticks / 3) << sc.name << ": the comparison must cover contacts";
      if (sc.contacts_change) {
        EXPECT_TRUE(r.contacts_made_and_broken) << sc.name;
      }
      RecordProperty(std::string(sc.name) + "_" + var.name + "_max_contacts", r.max_contacts);
    }
  }
}

// ---- what Bullet is handed ---------------------------------------------------------------------

TEST(WorldSetup, TunedWorldRunsTheNarrowphaseOnlyOnPairsThatTouch) {
  SceneConfig s;
  World tuned(s), naive(s, WorldOptions::naive());
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(tuned.step(test::squeeze_commands(tuned.view(), 0.3, 2e-4)).ok);
    ASSERT_TRUE(naive.step(test::squeeze_commands(naive.view(), 0.3, 2e-4)).ok);
  }
  const WorldStepStats t = tuned.last_step_stats(), n = naive.last_step_stats();
  // The held ball touches the two pads: the tuned world examines those and at most a neighbour
  // or two (a pair counts once its AABBs come within the contact threshold).
  EXPECT_LE(t.narrowphase_pairs, 4);
  EXPECT_GE(t.narrowphase_pairs, 2);
  EXPECT_GT(n.narrowphase_pairs, 3 * t.narrowphase_pairs);
  EXPECT_EQ(t.contact_points, n.contact_points);
  EXPECT_EQ(t.multibody_contact_rows, n.multibody_contact_rows);
  EXPECT_GT(t.multibody_contact_rows, 0);
  RecordProperty("tuned_narrowphase_pairs", t.narrowphase_pairs);
  RecordProperty("naive_narrowphase_pairs", n.narrowphase_pairs);
  RecordProperty("naive_broadphase_pairs", n.broadphase_pairs);
}

// Bullet 3.24 builds a joint-limit row only in a step that starts at or beyond the limit: none in
// a grasp far from the limits, and rows while a joint is pushed into its limit (which holds).
TEST(WorldSetup, JointLimitRowsExistOnlyAtALimit) {
  auto hold_still = [](const World& w) {  // gravity compensation and damping
    haptex_commands c = zero_commands();
    for (int f = 0; f < 2; ++f) {
      const haptex_finger_state& fs = w.view().fingers[f];
      test::gravity_compensation(fs, w.view().gravity_W_m_s2, c.joint_torque_Nm[f]);
      for (int j = 0; j < 3; ++j) c.joint_torque_Nm[f][j] -= 1e-3 * fs.qd_rad_s[j];
    }
    return c;
  };
  {
    SceneConfig s = test::scene_with_fingers_away();
    for (FingerConfig* f : {&s.hand.left, &s.hand.right})
      for (int j = 0; j < 3; ++j) f->initial_joint_deg[j] = 0.5 * (f->joint_min_deg[j] + f->joint_max_deg[j]);
    World w(s);
    int rows = 0;
    for (int k = 0; k < 500; ++k) {
      ASSERT_TRUE(w.step(hold_still(w)).ok);
      rows += w.last_step_stats().limit_rows;
    }
    EXPECT_EQ(rows, 0);
    EXPECT_EQ(w.last_step_stats().limit_constraints, 6);
  }
  SceneConfig s = test::scene_with_fingers_away();
  World w(s);
  const double lmax = deg_to_rad(s.hand.left.joint_max_deg[1]);
  int ticks_starting_at_limit = 0;
  double worst_over = 0.0;
  for (int k = 0; k < 600; ++k) {
    haptex_commands c = hold_still(w);
    c.joint_torque_Nm[0][1] += 0.05;  // left middle joint into its upper limit
    const bool starts_at_limit = w.view().fingers[0].q_rad[1] >= lmax;
    ASSERT_TRUE(w.step(c).ok);
    if (starts_at_limit) {
      ++ticks_starting_at_limit;
      EXPECT_GE(w.last_step_stats().limit_rows, 1) << "tick " << k;
    }
    if (k >= 300) worst_over = std::max(worst_over, std::abs(w.view().fingers[0].q_rad[1] - lmax));
  }
  EXPECT_GT(ticks_starting_at_limit, 100);
  EXPECT_LT(worst_over, 1e-3);
}

// step_bullet_only() is the same physics as step() (it only skips bookkeeping).
TEST(WorldSetup, BulletOnlyStepsGiveTheSameState) {
  SceneConfig s;
  World a(s), b(s);
  for (int k = 0; k < 1000; ++k) {
    const haptex_commands c = noisy_squeeze(a.view(), k);
    ASSERT_TRUE(a.step(c).ok);
    b.step_bullet_only(c);
  }
  b.sync_view();
  EXPECT_EQ(snapshot(a.view()).state, snapshot(b.view()).state);
  EXPECT_EQ(a.view().tick, b.view().tick);
  EXPECT_EQ(a.internal_steps(), b.internal_steps());
}

}  // namespace
}  // namespace haptex
