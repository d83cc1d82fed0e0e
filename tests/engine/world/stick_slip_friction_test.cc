// Static/kinetic friction with a stick state (world/stick_slip_friction.h) in a real Bullet world,
// against analytic truth (SCIENCE.md §5.1):
//  - the spring-driven stick-slip block: a box resting on the palm (normal force N = m g) pulled
//    through a spring of stiffness k whose far end moves at constant speed V. With ξ0 = (μs − μk)N
//    and ω = sqrt(k/m) the exact limit cycle has the breakaway force μs N, the re-stick force
//    (2μk − μs)N (so the drop 2(μs − μk)N), the stick time 2ξ0/(kV), the slip time
//    (π + 2 atan(kV/(ω ξ0)))/ω, and during the slip the spring force swings through
//    μk N ± sqrt(ξ0² + (kV/ω)²);
//  - the same block behind a damped drive (spring k and dashpot c in parallel, both pulled at V):
//    stick-slip persists only below a critical drive speed V_c, which the slip's closed-form
//    damped oscillation gives; above it the block breaks away once and slides on;
//  - the hysteresis of the two coefficients on an incline with μk < tan θ < μs: a block at rest
//    stays at rest; kicked, it keeps sliding with a = g (sin θ − μk cos θ).
#include "world/world.h"

#include "world_test_scenes.h"

#include "support/stick_slip_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace haptex {
namespace {

constexpr double kMass_kg = 0.02;
constexpr double kMuS = 1.0, kMuK = 0.8, kDmu = kMuS - kMuK;

// A 40 x 10 mm box of 20 g resting on a wide palm (its bottom face on y = 0), fingers far away.
SceneConfig block_on_palm(double gravity_x, double gravity_y) {
  SceneConfig s = test::scene_with_fingers_away();
  s.world.gravity_m_s2 = {gravity_x, gravity_y};
  s.hand.palm.width_m = 0.3;
  s.object.name = "block";
  s.object.shape = ObjectShape::box;
  s.object.size_m = {0.04, 0.01};
  s.object.depth_m = 0.03;
  s.object.mass_kg = kMass_kg;
  s.object.friction_static = kMuS;
  s.object.friction_kinetic = kMuK;
  s.object.X_WO = Pose2{0.0, 0.005, 0.0};
  return s;
}

const World::FrictionPair* palm_pair(const World& w) {
  static World::FrictionPair found;
  for (const World::FrictionPair& p : w.friction_pairs()) {
    const bool palm_object = (p.a.kind == HAPTEX_BODY_PALM && p.b.kind == HAPTEX_BODY_OBJECT) ||
                             (p.a.kind == HAPTEX_BODY_OBJECT && p.b.kind == HAPTEX_BODY_PALM);
    if (palm_object) {
      found = p;
      return &found;
    }
  }
  return nullptr;
}

struct SpringRun {
  std::vector<double> force_N;       // spring force applied in each tick
  std::vector<double> x_m;           // block position after each tick
  std::vector<int> slipping;         // palm–block pair slipping after each tick
  double dt_s = 0.0;
};

// N = m g with g = N / m; the spring end starts at the block after a settling time. c_N_s_m: a
// dashpot beside the spring, on the block's velocity relative to the drive's.
SpringRun run_spring_block(double normal_N, double k_N_m, double V_m_s, double duration_s, double dt_s = 1e-3,
                           double c_N_s_m = 0.0) {
  SceneConfig s = block_on_palm(0.0, -normal_N / kMass_kg);
  s.world.time_step_s = dt_s;
  World w(s);
  const double dt = s.world.time_step_s;
  for (int i = 0; i < std::lround(0.1 / dt); ++i) EXPECT_TRUE(w.step(test::zero_commands()).ok);  // settle
  const double x0 = w.view().X_WO.x_m;
  SpringRun run;
  run.dt_s = dt;
  const long n = std::lround(duration_s / dt);
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const double force =
        k_N_m * (x0 + V_m_s * t - w.view().X_WO.x_m) + c_N_s_m * (V_m_s - w.view().V_WO.vx_m_s);
    w.set_object_force_W({force, 0.0});
    const StepReport r = w.step(test::zero_commands());
    EXPECT_TRUE(r.ok) << r.reason;
    if (!r.ok) break;
    run.force_N.push_back(force);
    run.x_m.push_back(w.view().X_WO.x_m);
    const World::FrictionPair* p = palm_pair(w);
    run.slipping.push_back(p != nullptr && p->slipping ? 1 : 0);
  }
  return run;
}

using Oracle = test::SpringDrivenStickSlip;

// Breakaways (stick -> slip) and re-sticks, with the spring force of the tick whose solve decided
// them (the pair state after tick i is decided from tick i − 1's solve: saturated at μs, or
// stopped below μk), and the extremes of the spring force over each slip.
struct Cycles {
  std::vector<double> breakaway_s, breakaway_N, restick_N, max_N, min_N, slip_s;
};

Cycles cycles(const SpringRun& r) {
  Cycles c;
  long slip_start = -1;
  for (size_t i = 1; i < r.slipping.size(); ++i) {
    if (r.slipping[i] && !r.slipping[i - 1]) {
      slip_start = static_cast<long>(i);
      c.breakaway_s.push_back(static_cast<double>(i) * r.dt_s);
      c.breakaway_N.push_back(r.force_N[i - 1]);
    }
    if (!r.slipping[i] && r.slipping[i - 1] && slip_start >= 0) {
      c.restick_N.push_back(r.force_N[i - 1]);
      c.slip_s.push_back(static_cast<double>(static_cast<long>(i) - slip_start) * r.dt_s);
      // extremes of the spring force over the slip and the tick around it
      const auto lo = r.force_N.begin() + std::max(0L, slip_start - 1);
      const auto hi = r.force_N.begin() + static_cast<long>(std::min(i + 2, r.force_N.size()));
      c.max_N.push_back(*std::max_element(lo, hi));
      c.min_N.push_back(*std::min_element(lo, hi));
    }
  }
  return c;
}

double mean(const std::vector<double>& v, size_t skip = 0) {
  double s = 0.0;
  for (size_t i = skip; i < v.size(); ++i) s += v[i];
  return s / static_cast<double>(v.size() - skip);
}

// The model decides from the last solve, so a pair starts slipping one step after its friction
// saturated: the measured period is the analytic one plus about one step (and the tick
// quantisation of the cycle), the slip amplitude a little larger. The spring force is evaluated
// once per tick, so the runs at 0.25 ms ticks show the errors shrinking with the step.
TEST(StickSlipFriction, SpringDrivenBlockHasTheAnalyticPeriodAndDrop) {
  struct Case {
    Oracle o;
    double dt_s;
  };
  // SCIENCE §5.1 table: m = 20 g, N = 0.3 N, μs − μk = 0.2
  for (const Case& c : {Case{{kMass_kg, 500.0, 0.005, kDmu}, 1e-3}, Case{{kMass_kg, 500.0, 0.010, kDmu}, 1e-3},
                        Case{{kMass_kg, 2000.0, 0.005, kDmu}, 1e-3}, Case{{kMass_kg, 500.0, 0.005, kDmu}, 2.5e-4},
                        Case{{kMass_kg, 2000.0, 0.005, kDmu}, 2.5e-4}}) {
    const Oracle& o = c.o;
    SCOPED_TRACE("k = " + std::to_string(o.k_N_m) + " N/m, V = " + std::to_string(o.V_m_s) + " m/s, dt " +
                 std::to_string(c.dt_s) + " s");
    const SpringRun run = run_spring_block(o.N, o.k_N_m, o.V_m_s, 1.6, c.dt_s);
    const Cycles cy = cycles(run);
    ASSERT_GE(cy.breakaway_s.size(), 8u);
    ASSERT_GE(cy.restick_N.size(), 7u);
    // the first breakaway starts from an unstretched spring: skip it
    const double period =
        (cy.breakaway_s.back() - cy.breakaway_s[1]) / static_cast<double>(cy.breakaway_s.size() - 2);
    const double peak = mean(cy.breakaway_N, 1), trough = mean(cy.restick_N, 1);
    const double drop = peak - trough;
    const double swing = 0.5 * (mean(cy.max_N, 1) - mean(cy.min_N, 1));
    const double dt = run.dt_s, rise = o.k_N_m * o.V_m_s * dt;  // drive force increase per tick
    std::printf("[ stick-slip ] k %.0f N/m V %.0f mm/s dt %.2f ms: period %.2f ms (analytic %.2f), slip %.1f ms "
                "(%.1f), breakaway %.4f N (%.4f), re-stick %.4f N (%.4f), drop %.4f N (%.4f), swing %.4f N "
                "(%.4f)\n",
                o.k_N_m, o.V_m_s * 1e3, dt * 1e3, period * 1e3, o.period_s() * 1e3, mean(cy.slip_s, 1) * 1e3,
                o.t_slip_s() * 1e3, peak, kMuS * o.N, trough, (2.0 * kMuK - kMuS) * o.N, drop, 2.0 * o.xi0_N(), swing,
                o.swing_N());
    // SCIENCE §5.1: period and drop within 10 %
    EXPECT_NEAR(period, o.period_s(), 0.10 * o.period_s());
    EXPECT_NEAR(drop, 2.0 * o.xi0_N(), 0.10 * 2.0 * o.xi0_N());
    // tighter, what the discretisation explains: the period within [−1, +2] ticks (tick
    // quantisation of the cycle plus the one-step lag), the breakaway force within one tick's
    // rise of the drive above μs N, the re-stick force within two ticks' rise, the slip swing
    // within 5 % plus one tick's rise
    EXPECT_GE(period, o.period_s() - dt);
    EXPECT_LE(period, o.period_s() + 2.0 * dt + 1e-9);
    EXPECT_GE(peak, kMuS * o.N - 1e-9);
    EXPECT_LE(peak, kMuS * o.N + 1.01 * rise);
    EXPECT_NEAR(trough, (2.0 * kMuK - kMuS) * o.N, 2.0 * rise);
    EXPECT_NEAR(swing, o.swing_N(), 0.05 * o.swing_N() + rise);
  }
}

// Stick-slip needs a drive slow enough for the slip's oscillation to bring the block back to
// rest: with damping ζ there is a critical speed V_c (with none, every speed sticks again, the
// test above). Below V_c the block sticks and slips over and over, above it it breaks away once
// and never sticks again. This is why a fingertip sliding along a smooth surface under an
// impedance controller sticks and slips at one contact speed and slides smoothly at another.
// Checked at 0.8 and 1.25 V_c: the model decides a pair's state from the previous solve, and that
// one-step lag moves the simulated threshold up a little (measured between 1.05 and 1.2 V_c at
// 1 ms steps for these three drives).
TEST(StickSlipFriction, DampedDriveSticksAndSlipsOnlyBelowTheCriticalSpeed) {
  using test::DampedDrive;
  for (const DampedDrive d : {DampedDrive{0.3, 500.0, 0.1, kMass_kg, kMuS - kMuK}, DampedDrive{0.3, 500.0, 0.2, kMass_kg, kMuS - kMuK},
                              DampedDrive{0.3, 2000.0, 0.15, kMass_kg, kMuS - kMuK}}) {
    const double V_c = d.critical_speed_m_s();
    ASSERT_TRUE(d.resticks(0.99 * V_c));
    ASSERT_FALSE(d.resticks(1.01 * V_c));
    for (const double ratio : {0.8, 1.25}) {
      const double V = ratio * V_c;
      SCOPED_TRACE("k = " + std::to_string(d.k_N_m) + " N/m, zeta " + std::to_string(d.zeta) + ", V = " +
                   std::to_string(ratio) + " V_c");
      const SpringRun run = run_spring_block(d.normal_N, d.k_N_m, V, 1.5, 1e-3, d.c_N_s_m());
      const Cycles cy = cycles(run);
      std::printf("[ damped drive ] k %.0f N/m zeta %.2f: V_c %.2f mm/s; at %.2f V_c: %zu breakaways, %zu re-sticks\n",
                  d.k_N_m, d.zeta, V_c * 1e3, ratio, cy.breakaway_s.size(), cy.restick_N.size());
      if (ratio < 1.0) {
        EXPECT_GE(cy.restick_N.size(), 4u) << "below the critical speed the block must keep sticking and slipping";
      } else {
        EXPECT_EQ(cy.breakaway_s.size(), 1u) << "above the critical speed the block breaks away once";
        EXPECT_EQ(cy.restick_N.size(), 0u) << "and never sticks again";
        EXPECT_TRUE(!run.slipping.empty() && run.slipping.back());
      }
    }
  }
}

// Equal coefficients: no pair is managed (the solver gets Bullet's own μ), and the block under
// the same drive never sticks again after it broke away: it slides with the spring force
// oscillating about μ N by kV/ω (the §5.1 swing with ξ0 = 0).
TEST(StickSlipFriction, EqualCoefficientsGiveSteadySlidingAndNoManagedPairs) {
  SceneConfig s = block_on_palm(0.0, -15.0);
  s.object.friction_kinetic = s.object.friction_static;
  World w(s);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double x0 = w.view().X_WO.x_m;
  const double k = 500.0, V = 0.005;
  double late_min = 1e9, late_max = -1e9;
  for (int i = 0; i < 1000; ++i) {
    const double force = k * (x0 + V * i * 1e-3 - w.view().X_WO.x_m);
    w.set_object_force_W({force, 0.0});
    ASSERT_TRUE(w.step(test::zero_commands()).ok);
    EXPECT_TRUE(w.friction_pairs().empty());
    if (i > 500) {
      late_min = std::min(late_min, force);
      late_max = std::max(late_max, force);
    }
  }
  const double swing = k * V / std::sqrt(k / kMass_kg);
  EXPECT_NEAR(late_max, 0.3 + swing, 0.1 * swing);
  EXPECT_NEAR(late_min, 0.3 - swing, 0.1 * swing);
}

TEST(StickSlipFriction, SameSceneGivesTheSameBits) {
  const SpringRun a = run_spring_block(0.3, 500.0, 0.005, 0.4);
  const SpringRun b = run_spring_block(0.3, 500.0, 0.005, 0.4);
  ASSERT_EQ(a.x_m.size(), b.x_m.size());
  for (size_t i = 0; i < a.x_m.size(); ++i) ASSERT_EQ(a.x_m[i], b.x_m[i]) << "tick " << i;
}

// Incline (gravity tilted by θ, tan θ = 0.9 between μk = 0.8 and μs = 1): the block at rest holds
// (static friction), and once kicked it slides on with a = g (sin θ − μk cos θ) (kinetic).
TEST(StickSlipFriction, InclineBetweenTheCoefficientsHoldsAtRestAndSlidesOnceKicked) {
  const double g = 15.0, theta = std::atan(0.9);
  SceneConfig s = block_on_palm(-g * std::sin(theta), -g * std::cos(theta));
  World w(s);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double x_rest = w.view().X_WO.x_m;
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  EXPECT_NEAR(w.view().X_WO.x_m, x_rest, 1e-6) << "static friction must hold the block";
  const World::FrictionPair* p = palm_pair(w);
  ASSERT_NE(p, nullptr);
  EXPECT_FALSE(p->slipping);
  EXPECT_EQ(p->mu, kMuS);

  // kick down the slope for 10 ms, then let it slide
  for (int i = 0; i < 10; ++i) {
    w.set_object_force_W({-0.1, 0.0});
    ASSERT_TRUE(w.step(test::zero_commands()).ok);
  }
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double v0 = w.view().V_WO.vx_m_s;
  const double steps = 100;
  for (int i = 0; i < steps; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double a = -(w.view().V_WO.vx_m_s - v0) / (steps * s.world.time_step_s);
  const double expected = g * (std::sin(theta) - kMuK * std::cos(theta));
  std::printf("[ incline ] sliding acceleration %.4f m/s^2 (analytic %.4f)\n", a, expected);
  EXPECT_LT(v0, -0.01);
  EXPECT_NEAR(a, expected, 0.02 * expected);
  p = palm_pair(w);
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(p->slipping);
  EXPECT_EQ(p->mu, kMuK);
}

// A scene built in code that lowers only the static coefficient (here a frictionless block, its
// kinetic value left at 1.0) keeps μk = μs: the block slides down the incline with
// a = g sin θ, and no pair is managed.
TEST(StickSlipFriction, KineticAboveStaticCountsAsStatic) {
  const double g = 15.0, theta = 0.3;
  SceneConfig s = block_on_palm(-g * std::sin(theta), -g * std::cos(theta));
  s.object.friction_static = 0.0;
  s.object.friction_kinetic = 1.0;
  World w(s);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double v0 = w.view().V_WO.vx_m_s;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const double a = -(w.view().V_WO.vx_m_s - v0) / 0.1;
  EXPECT_NEAR(a, g * std::sin(theta), 1e-3 * g);
  EXPECT_TRUE(w.friction_pairs().empty());
}

// World::fingertip_friction_pair (the runner's per-tick ground truth of stick-slip) is the pad's
// entry of friction_pairs(), found without allocating; nothing when the pad does not touch or when
// its pair has mu_s = mu_k.
TEST(StickSlipFriction, FingertipPairIsThePadsEntryOfTheFrictionPairs) {
  for (const double mu_k : {0.8, 1.0}) {
    SCOPED_TRACE("object mu_k = " + std::to_string(mu_k));
    SceneConfig s;  // the default grasp scene: both pads on the ball
    s.object.friction_static = 1.0;
    s.object.friction_kinetic = mu_k;
    World w(s);
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(w.step(test::squeeze_commands(w.view(), 0.3, 2e-4)).ok);
    const std::vector<World::FrictionPair> all = w.friction_pairs();
    for (int f = 0; f < 2; ++f) {
      World::FrictionPair got;
      const bool found = w.fingertip_friction_pair(f, got);
      const World::FrictionPair* expected = nullptr;
      for (const World::FrictionPair& p : all) {
        const auto pad = [f](const haptex_body_ref& r) {
          return r.kind == HAPTEX_BODY_FINGER_LINK && r.finger == f && r.link == HAPTEX_JOINTS_PER_FINGER - 1;
        };
        if ((pad(p.a) && p.b.kind == HAPTEX_BODY_OBJECT) || (pad(p.b) && p.a.kind == HAPTEX_BODY_OBJECT)) expected = &p;
      }
      if (mu_k == 1.0) {
        EXPECT_FALSE(found) << "mu_s = mu_k: the pair cannot stick and slip, the model does not track it";
        continue;
      }
      ASSERT_NE(expected, nullptr) << "finger " << f << " holds the ball";
      ASSERT_TRUE(found);
      EXPECT_EQ(got.slipping, expected->slipping);
      EXPECT_EQ(got.mu, expected->mu);
      EXPECT_EQ(got.transitions, expected->transitions);
      EXPECT_EQ(got.tangential_speed_m_s, expected->tangential_speed_m_s);
      EXPECT_FALSE(got.slipping) << "a held ball sticks";
    }
  }
  // pads that touch nothing, while the object's pair with the palm is tracked
  World away(block_on_palm(0.0, -9.81));  // fingers away, mu_k 0.8
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(away.step(test::zero_commands()).ok);
  EXPECT_NE(palm_pair(away), nullptr) << "the resting object's pair with the palm is tracked";
  World::FrictionPair none;
  EXPECT_FALSE(away.fingertip_friction_pair(0, none));
  EXPECT_FALSE(away.fingertip_friction_pair(1, none));
}

}  // namespace
}  // namespace haptex
