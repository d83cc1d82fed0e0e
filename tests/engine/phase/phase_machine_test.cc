// The exploration phase machine without physics: the role and cycle tables, every end event,
// the bypass (transition 4), termination, both rotation directions, the m_start / m_stop
// hysteresis, the start-up ramp, the counts, and rejected measurements and configs.
#include "phase/phase_machine.h"

#include "core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace haptex {
namespace {

using P = ExplorationPhase;
using E = PhaseEndEvent;

constexpr double kDt = 0.01;

// A quiet measurement: both grasps comfortable, far from the limits, goal not reached.
PhaseMeasurement calm(double time_s) {
  PhaseMeasurement m;
  m.time_s = time_s;
  m.workspace_margin_rad = {0.5, 0.5};
  m.hold_margin_rad = deg_to_rad(30.0);
  m.next_grasp_margin_rad = deg_to_rad(30.0);
  return m;
}

PhaseMachineConfig config(RotationDirection d = RotationDirection::clockwise) {
  PhaseMachineConfig c;
  c.direction = d;
  c.startup_duration_s = 0.1;
  c.phase_time_limit_s = 5.0;
  return c;
}

// Drives a machine tick by tick with a clock.
struct Driver {
  PhaseMachine machine;
  int ticks = 0;  // time is ticks · kDt, not an accumulated sum
  explicit Driver(const PhaseMachineConfig& c) : machine(c) {}

  PhaseStepOutput tick(PhaseMeasurement m) {
    m.time_s = ticks++ * kDt;
    return machine.step(m);
  }
  PhaseStepOutput tick() { return tick(calm(0.0)); }
  // runs calm ticks until the start-up segment is over
  void settle() {
    for (int i = 0; i < 15; ++i) ASSERT_EQ(tick().status, PhaseStepStatus::ok);
  }
  // ends the current phase at a workspace limit with the given next/bypass margins
  PhaseStepOutput end_at_limit(double next_deg, double bypass_deg = std::nan("")) {
    settle();
    PhaseMeasurement m = calm(0.0);
    m.moving_finger_at_limit = true;
    m.next_grasp_margin_rad = deg_to_rad(next_deg);
    m.bypass_grasp_margin_rad = deg_to_rad(bypass_deg);
    return tick(m);
  }
};

TEST(PhaseTables, Roles) {
  const PhaseRoles r1 = PhaseMachine::roles(P::phase1, false);
  EXPECT_TRUE(r1.finger_holds[kLeftFinger]);
  EXPECT_TRUE(r1.finger_holds[kRightFinger]);
  EXPECT_EQ(r1.moving_finger, -1);
  EXPECT_FALSE(r1.palm_holds);
  EXPECT_FALSE(r1.palm_contact);
  EXPECT_TRUE(r1.workspace_counts[kLeftFinger] && r1.workspace_counts[kRightFinger]);
  EXPECT_TRUE(PhaseMachine::roles(P::phase1, true).palm_contact);
  EXPECT_FALSE(PhaseMachine::roles(P::phase1, true).palm_holds);

  const PhaseRoles r2 = PhaseMachine::roles(P::phase2, false);
  EXPECT_TRUE(r2.finger_holds[kLeftFinger]);
  EXPECT_FALSE(r2.finger_holds[kRightFinger]);
  EXPECT_EQ(r2.moving_finger, kRightFinger);
  EXPECT_TRUE(r2.palm_holds);
  EXPECT_FALSE(r2.workspace_counts[kLeftFinger]);
  EXPECT_TRUE(r2.workspace_counts[kRightFinger]);

  const PhaseRoles r3 = PhaseMachine::roles(P::phase3, false);
  EXPECT_FALSE(r3.finger_holds[kLeftFinger]);
  EXPECT_TRUE(r3.finger_holds[kRightFinger]);
  EXPECT_EQ(r3.moving_finger, kLeftFinger);
  EXPECT_TRUE(r3.palm_holds);
  EXPECT_TRUE(r3.workspace_counts[kLeftFinger]);
  EXPECT_FALSE(r3.workspace_counts[kRightFinger]);

  const PhaseRoles none = PhaseMachine::roles(P::terminated, true);
  EXPECT_FALSE(none.finger_holds[0] || none.finger_holds[1] || none.palm_holds);
}

TEST(PhaseTables, CyclesAndBypassTargets) {
  const auto cw = RotationDirection::clockwise;
  const auto ccw = RotationDirection::counter_clockwise;
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase1, cw), P::phase2);
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase2, cw), P::phase3);
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase3, cw), P::phase1);
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase1, ccw), P::phase3);
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase3, ccw), P::phase2);
  EXPECT_EQ(PhaseMachine::nominal_next(P::phase2, ccw), P::phase1);
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase1, cw), P::phase3);
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase2, cw), P::phase1);  // the paper's case
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase3, cw), P::phase2);
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase1, ccw), P::phase2);
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase3, ccw), P::phase1);
  EXPECT_EQ(PhaseMachine::bypass_target(P::phase2, ccw), P::phase3);
  EXPECT_EQ(PhaseMachine::nominal_next(P::terminated, cw), P::terminated);
}

// The full nominal cycle in each direction, with the Figure 2 labels and the counts.
void run_nominal_cycle(RotationDirection d, const std::vector<P>& expected) {
  Driver drv(config(d));
  EXPECT_EQ(drv.tick().phase, P::phase1);
  for (size_t i = 0; i + 1 < expected.size(); ++i) {
    const PhaseStepOutput out = drv.end_at_limit(30.0);
    ASSERT_EQ(out.status, PhaseStepStatus::transitioned);
    ASSERT_TRUE(out.transitioned);
    EXPECT_EQ(out.transition.from, expected[i]);
    EXPECT_EQ(out.transition.to, expected[i + 1]);
    EXPECT_EQ(out.phase, expected[i + 1]);
    EXPECT_EQ(out.transition.event, E::workspace_limit);
    EXPECT_FALSE(out.transition.is_bypass);
    EXPECT_EQ(out.transition.figure2_label, static_cast<int>(i % 3) + 1);
    EXPECT_STREQ(out.transition.reason, "workspace limit reached");
  }
  const PhaseCounts& n = drv.machine.counts();
  EXPECT_EQ(n.entries[0], 3);  // 1 2 3 1 2 3 1
  EXPECT_EQ(n.entries[1], 2);
  EXPECT_EQ(n.entries[2], 2);
  EXPECT_EQ(n.transitions, 6);
  EXPECT_EQ(n.bypasses, 0);
  EXPECT_EQ(n.cycles, 2);
  EXPECT_FALSE(drv.machine.terminated());
  EXPECT_STREQ(drv.machine.termination_reason(), "");
}

TEST(PhaseMachine, ClockwiseCycle) {
  run_nominal_cycle(RotationDirection::clockwise,
                    {P::phase1, P::phase2, P::phase3, P::phase1, P::phase2, P::phase3, P::phase1});
}

TEST(PhaseMachine, CounterClockwiseIsTheMirroredCycle) {
  run_nominal_cycle(RotationDirection::counter_clockwise,
                    {P::phase1, P::phase3, P::phase2, P::phase1, P::phase3, P::phase2, P::phase1});
}

TEST(PhaseMachine, FirstTickStartsTheInitialPhase) {
  PhaseMachineConfig c = config();
  c.initial_phase = P::phase3;
  PhaseMachine m(c);
  EXPECT_EQ(m.counts().entries[2], 0);
  const PhaseStepOutput out = m.step(calm(1.5));
  EXPECT_EQ(out.status, PhaseStepStatus::ok);
  EXPECT_EQ(out.phase, P::phase3);
  EXPECT_EQ(out.roles.moving_finger, kLeftFinger);
  EXPECT_EQ(out.time_in_phase_s, 0.0);
  EXPECT_EQ(out.ramp_weight, 0.0);
  EXPECT_EQ(m.counts().entries[2], 1);
}

// Each end event on its own ends phase 2 (clockwise) and leads to phase 3.
TEST(PhaseMachine, EveryEndEvent) {
  struct Case {
    E event;
    const char* reason;
    void (*set)(PhaseMeasurement&);
  };
  const std::vector<Case> cases{
      {E::grasp_lost, "grasp lost: holding-grasp margin below m_stop",
       [](PhaseMeasurement& m) { m.hold_margin_rad = deg_to_rad(4.0); }},
      {E::grasp_lost_predicted, "grasp about to be lost: predicted holding-grasp margin below m_stop",
       [](PhaseMeasurement& m) { m.predicted_hold_margin_rad = deg_to_rad(3.0); }},
      {E::workspace_limit, "workspace limit reached",
       [](PhaseMeasurement& m) { m.moving_finger_at_limit = true; }},
      {E::workspace_limit, "workspace limit reached",
       [](PhaseMeasurement& m) { m.workspace_margin_rad[kRightFinger] = 0.0; }},
      {E::goal_reached, "phase goal reached", [](PhaseMeasurement& m) { m.goal_reached = true; }},
  };
  for (const Case& c : cases) {
    PhaseMachineConfig cfg = config();
    cfg.initial_phase = P::phase2;
    Driver drv(cfg);
    drv.settle();
    PhaseMeasurement m = calm(0.0);
    c.set(m);
    const PhaseStepOutput out = drv.tick(m);
    ASSERT_EQ(out.status, PhaseStepStatus::transitioned) << to_string(c.event);
    EXPECT_EQ(out.transition.event, c.event);
    EXPECT_EQ(out.transition.from, P::phase2);
    EXPECT_EQ(out.transition.to, P::phase3);
    EXPECT_EQ(out.transition.figure2_label, 2);
    EXPECT_STREQ(out.transition.reason, c.reason);
    EXPECT_NEAR(out.transition.time_in_phase_s, 0.15, 1e-12);
  }
}

TEST(PhaseMachine, TimeLimitEndsThePhase) {
  PhaseMachineConfig cfg = config();
  cfg.phase_time_limit_s = 0.5;
  Driver drv(cfg);
  PhaseStepOutput out;
  int ticks = 0;
  do {
    out = drv.tick();
    ++ticks;
  } while (out.status == PhaseStepStatus::ok && ticks < 1000);
  EXPECT_EQ(out.transition.event, E::time_limit);
  EXPECT_EQ(out.transition.to, P::phase2);
  EXPECT_NEAR(out.transition.time_in_phase_s, 0.5, kDt);
  EXPECT_GE(out.transition.time_in_phase_s, 0.5);
}

TEST(PhaseMachine, WorkspaceOfTheHoldingFingerDoesNotCount) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;  // the left finger holds
  Driver drv(cfg);
  drv.settle();
  PhaseMeasurement m = calm(0.0);
  m.workspace_margin_rad[kLeftFinger] = 0.0;
  EXPECT_EQ(drv.tick(m).status, PhaseStepStatus::ok);
  m.workspace_margin_rad[kLeftFinger] = std::nan("");  // not required for a holding finger
  EXPECT_EQ(drv.tick(m).status, PhaseStepStatus::ok);
  // in phase 1 both fingers count
  Driver one(config());
  one.settle();
  PhaseMeasurement m1 = calm(0.0);
  m1.workspace_margin_rad[kLeftFinger] = 0.0;
  EXPECT_EQ(one.tick(m1).transition.event, E::workspace_limit);
}

TEST(PhaseMachine, WorkspaceThreshold) {
  PhaseMachineConfig cfg = config();
  cfg.workspace_limit_margin_rad = deg_to_rad(2.0);
  Driver drv(cfg);
  drv.settle();
  PhaseMeasurement m = calm(0.0);
  m.workspace_margin_rad[kRightFinger] = deg_to_rad(2.5);
  EXPECT_EQ(drv.tick(m).status, PhaseStepStatus::ok);
  m.workspace_margin_rad[kRightFinger] = deg_to_rad(2.0);
  EXPECT_EQ(drv.tick(m).transition.event, E::workspace_limit);
}

TEST(PhaseMachine, EventPriority) {
  Driver drv(config());
  drv.settle();
  PhaseMeasurement m = calm(0.0);
  m.hold_margin_rad = deg_to_rad(1.0);
  m.predicted_hold_margin_rad = deg_to_rad(1.0);
  m.moving_finger_at_limit = true;
  m.goal_reached = true;
  EXPECT_EQ(drv.tick(m).transition.event, E::grasp_lost);
  drv.settle();
  m.hold_margin_rad = deg_to_rad(30.0);
  EXPECT_EQ(drv.tick(m).transition.event, E::grasp_lost_predicted);
  drv.settle();
  m.predicted_hold_margin_rad = std::nan("");
  EXPECT_EQ(drv.tick(m).transition.event, E::workspace_limit);
  drv.settle();
  m.moving_finger_at_limit = false;
  EXPECT_EQ(drv.tick(m).transition.event, E::goal_reached);
}

// Transition 4: a workspace limit before the next grasp is stable skips the next phase.
TEST(PhaseMachine, BypassClockwisePhase2SkipsPhase3) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;
  Driver drv(cfg);
  const PhaseStepOutput out = drv.end_at_limit(/*next*/ 7.0, /*bypass*/ 20.0);
  ASSERT_EQ(out.status, PhaseStepStatus::transitioned);
  EXPECT_TRUE(out.transition.is_bypass);
  EXPECT_EQ(out.transition.figure2_label, 4);
  EXPECT_EQ(out.transition.from, P::phase2);
  EXPECT_EQ(out.transition.to, P::phase1);
  EXPECT_EQ(out.transition.event, E::workspace_limit);
  EXPECT_STREQ(out.transition.reason,
               "workspace limit reached before a stable grasp for the next phase; bypassing it "
               "(transition 4)");
  EXPECT_STREQ(out.transition.detail, "the bypass target's grasp margin is at least m_start");
  EXPECT_EQ(drv.machine.counts().bypasses, 1);
  EXPECT_EQ(drv.machine.counts().consecutive_bypasses, 0);  // back in phase 1: the object turns again
  EXPECT_EQ(drv.machine.counts().cycles, 0);  // phase 3 never ran
}

TEST(PhaseMachine, BypassInEveryPhaseAndDirection) {
  for (const auto d : {RotationDirection::clockwise, RotationDirection::counter_clockwise}) {
    for (const P start : {P::phase1, P::phase2, P::phase3}) {
      PhaseMachineConfig cfg = config(d);
      cfg.initial_phase = start;
      Driver drv(cfg);
      const PhaseStepOutput out = drv.end_at_limit(2.0);  // bypass target not evaluated
      ASSERT_EQ(out.status, PhaseStepStatus::transitioned);
      EXPECT_TRUE(out.transition.is_bypass);
      EXPECT_EQ(out.phase, PhaseMachine::bypass_target(start, d));
      EXPECT_NE(out.phase, PhaseMachine::nominal_next(start, d));
      EXPECT_STREQ(out.transition.detail, "the bypass target's grasp was not evaluated");
    }
  }
  // counter-clockwise phase 3 (right finger + palm hold, left rolls) bypasses phase 2
  PhaseMachineConfig cfg = config(RotationDirection::counter_clockwise);
  cfg.initial_phase = P::phase3;
  Driver drv(cfg);
  EXPECT_EQ(drv.end_at_limit(2.0).phase, P::phase1);
}

TEST(PhaseMachine, OtherEndEventsWithoutAStableNextGraspAlsoBypass) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;
  Driver drv(cfg);
  drv.settle();
  PhaseMeasurement m = calm(0.0);
  m.hold_margin_rad = deg_to_rad(4.0);
  m.next_grasp_margin_rad = deg_to_rad(8.0);
  const PhaseStepOutput out = drv.tick(m);
  EXPECT_TRUE(out.transition.is_bypass);
  EXPECT_EQ(out.transition.event, E::grasp_lost);
  EXPECT_EQ(out.phase, P::phase1);
}

TEST(PhaseMachine, TerminatesWhenTheBypassGraspIsNotStableEither) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;
  Driver drv(cfg);
  const PhaseStepOutput out = drv.end_at_limit(/*next*/ 7.0, /*bypass*/ 9.0);
  ASSERT_EQ(out.status, PhaseStepStatus::terminated);
  EXPECT_TRUE(out.transitioned);
  EXPECT_EQ(out.phase, P::terminated);
  EXPECT_EQ(out.transition.from, P::phase2);
  EXPECT_EQ(out.transition.to, P::terminated);
  EXPECT_EQ(out.transition.figure2_label, 0);
  EXPECT_FALSE(out.transition.is_bypass);
  EXPECT_STREQ(out.transition.reason, "no stable grasp within the workspace");
  EXPECT_STREQ(out.transition.detail,
               "the next phase's grasp and the bypass target's grasp are both below m_start");
  EXPECT_EQ(out.ramp_weight, 0.0);
  EXPECT_FALSE(out.roles.finger_holds[0] || out.roles.finger_holds[1]);
  EXPECT_TRUE(drv.machine.terminated());
  EXPECT_STREQ(drv.machine.termination_reason(), kNoStableGraspReason);
  // nothing moves afterwards
  const PhaseStepOutput later = drv.tick();
  EXPECT_EQ(later.status, PhaseStepStatus::terminated);
  EXPECT_FALSE(later.transitioned);
  EXPECT_EQ(drv.machine.counts().transitions, 0);
}

// From phase 1, bypasses alone go 1 → 3 → 2 → 1: the third returns to phase 1, which is progress
// (the object turns again), so a chain of bypasses can end the exploration for n ≤ 2.
TEST(PhaseMachine, TerminatesAfterNConsecutiveBypassesWithoutProgress) {
  for (const int n : {0, 1, 2}) {
    PhaseMachineConfig cfg = config();
    cfg.max_consecutive_bypasses = n;
    Driver drv(cfg);
    for (int i = 0; i < n; ++i) {
      const PhaseStepOutput out = drv.end_at_limit(5.0);
      ASSERT_EQ(out.status, PhaseStepStatus::transitioned) << "n " << n << " bypass " << i;
      ASSERT_TRUE(out.transition.is_bypass);
    }
    const PhaseStepOutput last = drv.end_at_limit(5.0);
    ASSERT_EQ(last.status, PhaseStepStatus::terminated) << "n " << n;
    EXPECT_STREQ(last.transition.reason, kNoStableGraspReason);
    EXPECT_STREQ(last.transition.detail,
                 "max_consecutive_bypasses bypasses since phase 1 last ran (phases 2 and 3 alone do not turn the object)");
    EXPECT_EQ(drv.machine.counts().bypasses, n);
  }
}

TEST(PhaseMachine, OnlyAReturnToPhase1ResetsTheBypassCount) {
  {
    Driver drv(config());  // default: 2 bypasses
    EXPECT_TRUE(drv.end_at_limit(5.0).transition.is_bypass);  // 1 → 3
    EXPECT_EQ(drv.machine.counts().consecutive_bypasses, 1);
    const PhaseStepOutput back = drv.end_at_limit(15.0);      // 3 → 1 (nominal): the object turns again
    EXPECT_FALSE(back.transition.is_bypass);
    EXPECT_EQ(back.phase, P::phase1);
    EXPECT_EQ(drv.machine.counts().consecutive_bypasses, 0);
    EXPECT_TRUE(drv.end_at_limit(5.0).transition.is_bypass);  // 1 → 3
    EXPECT_TRUE(drv.end_at_limit(5.0).transition.is_bypass);  // 3 → 2
    EXPECT_FALSE(drv.machine.terminated());
    EXPECT_EQ(drv.machine.counts().bypasses, 3);
  }
  {
    // phases 2 and 3 alternating (2 → 3 nominal, 3 → 2 bypassing phase 1, whose grasp is never
    // stable) do not turn the object: a nominal transition between them is no progress
    Driver drv(config());
    EXPECT_TRUE(drv.end_at_limit(5.0).transition.is_bypass);  // 1 → 3
    EXPECT_TRUE(drv.end_at_limit(5.0).transition.is_bypass);  // 3 → 2
    const PhaseStepOutput forward = drv.end_at_limit(15.0);   // 2 → 3
    EXPECT_FALSE(forward.transition.is_bypass);
    EXPECT_EQ(forward.phase, P::phase3);
    EXPECT_EQ(drv.machine.counts().consecutive_bypasses, 2);
    const PhaseStepOutput last = drv.end_at_limit(5.0);       // 3 → 2 would be the third
    EXPECT_EQ(last.status, PhaseStepStatus::terminated);
    EXPECT_STREQ(last.transition.reason, kNoStableGraspReason);
  }
}

// SCIENCE §3.4: a margin oscillating between 6° and 9° neither accepts a new grasp (< 10°)
// nor ends the phase (≥ 5°).
TEST(PhaseMachine, HysteresisBetweenStopAndStart) {
  PhaseMachineConfig cfg = config();
  cfg.max_consecutive_bypasses = 0;  // a phase end without a stable next grasp terminates
  Driver drv(cfg);
  for (int i = 0; i < 300; ++i) {
    PhaseMeasurement m = calm(0.0);
    const double deg = 7.5 + 1.5 * std::sin(0.37 * i);  // 6°..9°
    m.hold_margin_rad = deg_to_rad(deg);
    m.predicted_hold_margin_rad = deg_to_rad(deg);
    m.next_grasp_margin_rad = deg_to_rad(deg);
    const PhaseStepOutput out = drv.tick(m);
    ASSERT_EQ(out.status, PhaseStepStatus::ok) << "tick " << i << " margin " << deg;
  }
  // a phase end with the next grasp at 9° is not accepted for a forward transition ...
  Driver fwd(config());
  EXPECT_TRUE(fwd.end_at_limit(9.0).transition.is_bypass);
  // ... at 10° it is
  EXPECT_FALSE(fwd.end_at_limit(10.0).transition.is_bypass);
  // and the phase ends for instability only below 5°
  Driver stop(config());
  stop.settle();
  PhaseMeasurement m = calm(0.0);
  m.hold_margin_rad = deg_to_rad(5.0);
  EXPECT_EQ(stop.tick(m).status, PhaseStepStatus::ok);
  m.hold_margin_rad = deg_to_rad(4.99);
  EXPECT_EQ(stop.tick(m).transition.event, E::grasp_lost);
}

TEST(PhaseMachine, StartupRamp) {
  PhaseMachineConfig cfg = config();
  cfg.startup_duration_s = 0.1;  // 10 ticks
  Driver drv(cfg);
  std::vector<double> w;
  for (int i = 0; i < 13; ++i) w.push_back(drv.tick().ramp_weight);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(w[static_cast<size_t>(i)], 0.1 * i, 1e-12);
  EXPECT_EQ(w[11], 1.0);
  EXPECT_EQ(w[12], 1.0);
  // a new phase starts its own ramp at 0
  PhaseMeasurement m = calm(0.0);
  m.moving_finger_at_limit = true;
  const PhaseStepOutput out = drv.tick(m);
  ASSERT_TRUE(out.transitioned);
  EXPECT_EQ(out.ramp_weight, 0.0);
  EXPECT_TRUE(out.in_startup);
  EXPECT_EQ(out.time_in_phase_s, 0.0);
  EXPECT_NEAR(drv.tick().ramp_weight, 0.1, 1e-12);
  // zero duration: no ramp
  PhaseMachineConfig no_ramp = config();
  no_ramp.startup_duration_s = 0.0;
  Driver drv0(no_ramp);
  const PhaseStepOutput first = drv0.tick();
  EXPECT_EQ(first.ramp_weight, 1.0);
  EXPECT_FALSE(first.in_startup);
}

TEST(PhaseMachine, DuringStartupOnlyAMeasuredGraspLossEndsThePhase) {
  PhaseMachineConfig cfg = config();
  cfg.startup_duration_s = 0.1;
  Driver drv(cfg);
  PhaseMeasurement m = calm(0.0);
  m.moving_finger_at_limit = true;
  m.goal_reached = true;
  m.predicted_hold_margin_rad = deg_to_rad(1.0);
  for (int i = 0; i < 10; ++i) {
    const PhaseStepOutput out = drv.tick(m);
    ASSERT_EQ(out.status, PhaseStepStatus::ok) << i;
    EXPECT_TRUE(out.in_startup);
  }
  // start-up over: the deferred events apply (predicted loss first)
  EXPECT_EQ(drv.tick(m).transition.event, E::grasp_lost_predicted);
  // a measured loss ends the phase even in start-up
  PhaseMeasurement lost = calm(0.0);
  lost.hold_margin_rad = deg_to_rad(2.0);
  const PhaseStepOutput out = drv.tick(lost);
  EXPECT_TRUE(out.transitioned);
  EXPECT_EQ(out.transition.event, E::grasp_lost);
  EXPECT_NEAR(out.transition.time_in_phase_s, kDt, 1e-12);
}

TEST(PhaseMachine, CyclesNeedBothOtherPhases) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;  // starting elsewhere: 2 → 3 → 1 completes a cycle
  Driver drv(cfg);
  drv.end_at_limit(30.0);
  EXPECT_EQ(drv.end_at_limit(30.0).phase, P::phase1);
  EXPECT_EQ(drv.machine.counts().cycles, 1);
  // 1 → 2 → (bypass) 1: phase 3 did not run, no cycle
  drv.end_at_limit(30.0);
  EXPECT_EQ(drv.end_at_limit(5.0).phase, P::phase1);
  EXPECT_EQ(drv.machine.counts().cycles, 1);
  EXPECT_EQ(drv.machine.counts().entries[0], 2);
  EXPECT_EQ(drv.machine.counts().entries[1], 2);
  EXPECT_EQ(drv.machine.counts().entries[2], 1);
  EXPECT_EQ(drv.machine.counts().transitions, 4);
}

TEST(PhaseMachine, RolesFollowThePhaseAndPalmOption) {
  PhaseMachineConfig cfg = config();
  cfg.phase1_palm_contact = true;
  Driver drv(cfg);
  const PhaseStepOutput first = drv.tick();
  EXPECT_TRUE(first.roles.palm_contact);
  EXPECT_FALSE(first.roles.palm_holds);
  const PhaseStepOutput out = drv.end_at_limit(30.0);
  EXPECT_EQ(out.roles.moving_finger, kRightFinger);
  EXPECT_TRUE(out.roles.palm_holds);
}

TEST(PhaseMachine, RejectsMeasurementsThatWereNotWritten) {
  Driver drv(config());
  drv.settle();
  const PhaseCounts before = drv.machine.counts();
  PhaseMeasurement m = calm(0.0);
  m.hold_margin_rad = std::nan("");
  PhaseStepOutput out = drv.tick(m);
  EXPECT_EQ(out.status, PhaseStepStatus::failed);
  EXPECT_STREQ(out.message, "PhaseMeasurement::hold_margin_rad is NaN (required)");
  m = calm(0.0);
  m.next_grasp_margin_rad = std::nan("");
  EXPECT_EQ(drv.tick(m).status, PhaseStepStatus::failed);
  m = calm(0.0);
  m.workspace_margin_rad[kLeftFinger] = std::nan("");  // counts in phase 1
  EXPECT_EQ(drv.tick(m).status, PhaseStepStatus::failed);
  EXPECT_EQ(drv.machine.step(PhaseMeasurement{}).status, PhaseStepStatus::failed);  // time NaN
  // time going backwards
  out = drv.machine.step(calm(0.0));
  EXPECT_EQ(out.status, PhaseStepStatus::failed);
  EXPECT_STREQ(out.message, "PhaseMeasurement::time_s went backwards");
  // the state did not change
  EXPECT_EQ(drv.machine.phase(), P::phase1);
  EXPECT_EQ(drv.machine.counts().transitions, before.transitions);
  EXPECT_EQ(drv.tick().status, PhaseStepStatus::ok);
  // a machine whose first measurement is bad has not started
  PhaseMachine fresh(config());
  EXPECT_EQ(fresh.step(PhaseMeasurement{}).status, PhaseStepStatus::failed);
  EXPECT_EQ(fresh.counts().entries[0], 0);
}

TEST(PhaseMachineConfig, Validation) {
  std::string message;
  EXPECT_TRUE(validate_phase_machine_config(PhaseMachineConfig{}, &message));
  PhaseMachineConfig c;
  c.hysteresis.start_margin_rad = deg_to_rad(4.0);
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  EXPECT_NE(message.find("PhaseMachineConfig::hysteresis.start_margin_rad"), std::string::npos);
  EXPECT_NE(message.find("violated constraint start_margin_rad > stop_margin_rad"),
            std::string::npos);
  c = PhaseMachineConfig{};
  c.startup_duration_s = -0.1;
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  EXPECT_EQ(message,
            "PhaseMachineConfig::startup_duration_s = -0.1; violated constraint "
            "startup_duration_s >= 0 (finite)");
  c = PhaseMachineConfig{};
  c.startup_duration_s = 40.0;
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  c = PhaseMachineConfig{};
  c.max_consecutive_bypasses = -1;
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  c = PhaseMachineConfig{};
  c.initial_phase = P::terminated;
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  c = PhaseMachineConfig{};
  c.phase_time_limit_s = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(validate_phase_machine_config(c, &message));
  c.phase_time_limit_s = std::nan("");
  EXPECT_FALSE(validate_phase_machine_config(c, &message));
  EXPECT_THROW(PhaseMachine{c}, ConfigError);
  const PhaseMachineConfig defaults;
  EXPECT_EQ(defaults.max_consecutive_bypasses, 2);
  EXPECT_NEAR(rad_to_deg(defaults.hysteresis.start_margin_rad), 10.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(defaults.hysteresis.stop_margin_rad), 5.0, 1e-12);
}

TEST(PhaseMachine, DescribeTransition) {
  PhaseMachineConfig cfg = config();
  cfg.initial_phase = P::phase2;
  Driver drv(cfg);
  const PhaseStepOutput out = drv.end_at_limit(7.0);
  const std::string text = describe(out.transition);
  EXPECT_NE(text.find("phase2 -> phase1 (bypass, transition 4, event workspace_limit)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("next-grasp margin 7.0 deg"), std::string::npos) << text;
  EXPECT_STREQ(to_string(P::phase3), "phase3");
  EXPECT_STREQ(to_string(E::time_limit), "time_limit");
  EXPECT_STREQ(to_string(RotationDirection::counter_clockwise), "counter_clockwise");
  EXPECT_STREQ(to_string(PhaseStepStatus::transitioned), "transitioned");
}

}  // namespace
}  // namespace haptex
