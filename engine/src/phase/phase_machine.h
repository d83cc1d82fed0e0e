// The exploration phase machine of Okamura, Turner & Cutkosky 1997 (§3.1–3.2, Figure 2) as pure,
// table-driven logic over per-tick measurements. No physics, no world access: it runs in step 2
// of the tick ("the phase machine and planner consume measurements", STYLE habit 5) and tells the
// controllers which fingers hold, which one moves, and how far the start-up ramp has come.
//
// Phases (the ids are bound to grasp roles, whatever the direction):
//   phase1  both fingers hold and rotate the object (palm contact optional)
//   phase2  left finger + palm hold the object; the right finger rolls/slides
//   phase3  right finger + palm hold the object; the left finger rolls/slides
//
// Cycles. Clockwise (the paper's): 1 → 2 → 3 → 1, Figure 2's transitions ①②③.
// Counter-clockwise is the mirrored cycle: mirror the hand through its vertical axis, which
// swaps left and right and turns clockwise into counter-clockwise. The step after phase 1 then
// needs the RIGHT finger + palm to hold while the left rolls, so the cycle visits 1 → 3 → 2 → 1:
// the same three grasps with the roles of left and right swapped relative to the clockwise cycle.
// A forward step is labelled by its position in the cycle (1: out of phase 1, 2: the middle
// step, 3: back into phase 1), so counter-clockwise 1→3 is "mirrored ①".
//
// Events that end a phase, checked in this order (the first that holds wins):
//   grasp_lost            measured margin of the holding grasp < m_stop
//   grasp_lost_predicted  predicted margin along the remaining planned motion < m_stop
//   workspace_limit       a finger whose workspace counts in this phase is at its joint limits
//   goal_reached          the planner says the phase's goal is reached
//   time_limit            the phase has run for phase_time_limit_s
// During the start-up segment of a phase only grasp_lost is checked (a phase therefore lasts at
// least startup_duration_s unless its grasp fails, which also rules out zero-time loops).
//
// Where a phase goes when it ends (Figure 2: "④ bypass next phase if cannot do forward
// transition"; the paper's usual case is a workspace limit before the next grasp is stable, but
// any end event without a stable next grasp is handled the same way):
//   next grasp margin ≥ m_start                        → nominal next phase (①②③)
//   otherwise, bypass allowed                          → the phase after next (④, a bypass)
//   otherwise                                          → terminated, "no stable grasp within the
//                                                         workspace"
// A bypass is allowed when the bypass target's predicted grasp margin is ≥ m_start or not
// evaluated (NaN), and fewer than max_consecutive_bypasses bypasses happened since phase 1 last
// began (only phase 1 turns the object: a return to it is progress and resets the count; phases
// 2 and 3 alternating through bypasses while phase 1's grasp is never stable are not).
//
// Hysteresis (SCIENCE §3.4): accepting a grasp needs margin ≥ m_start (10°), ending a phase for
// instability needs margin < m_stop (5°); a margin between the two neither starts nor stops.
//
// Nothing here throws after construction or allocates in step(): reasons are static strings,
// numbers ride along in PhaseTransition, and describe() formats them for logs.
#pragma once

#include "grasp/grasp_stability.h"

#include <array>
#include <limits>
#include <string>

namespace haptex {

enum class ExplorationPhase : int { phase1 = 0, phase2 = 1, phase3 = 2, terminated = 3 };
inline constexpr int kNumExplorationPhases = 3;  // phase1..phase3

enum class RotationDirection : int { clockwise = 0, counter_clockwise = 1 };

enum class PhaseEndEvent : int {
  none = 0,
  grasp_lost,            // measured holding-grasp margin < m_stop
  grasp_lost_predicted,  // predicted holding-grasp margin < m_stop
  workspace_limit,       // a finger that counts in this phase reached its joint limits
  goal_reached,          // the phase's goal is reached
  time_limit,            // phase_time_limit_s elapsed
};

// Finger indices follow haptex_finger_id: 0 = left, 1 = right.
inline constexpr int kLeftFinger = 0;
inline constexpr int kRightFinger = 1;

// Who does what in a phase.
struct PhaseRoles {
  std::array<bool, 2> finger_holds{false, false};  // [left, right]: holds the object
  int moving_finger = -1;  // the finger that rolls/slides (kLeftFinger / kRightFinger); −1 in
                           // phase 1, where both fingers hold and rotate the object together
  bool palm_holds = false;  // the palm is part of the holding grasp
  bool palm_contact = false;  // the palm is touched (holding, or optional contact in phase 1)
  // Fingers whose workspace margin ends the phase: the moving finger, or both in phase 1.
  std::array<bool, 2> workspace_counts{false, false};
};

// Measurements for one tick (all for the state after the previous physics step). Required
// fields start as NaN so that a field nobody wrote is caught (step() then fails).
struct PhaseMeasurement {
  double time_s = std::numeric_limits<double>::quiet_NaN();  // required; non-decreasing
  // Distance of each finger to its nearest joint limit, rad (min over its joints); required for
  // the fingers whose workspace counts in the current phase, ignored for the others.
  std::array<double, 2> workspace_margin_rad{std::numeric_limits<double>::quiet_NaN(),
                                             std::numeric_limits<double>::quiet_NaN()};
  bool moving_finger_at_limit = false;  // a finger whose workspace counts hit its joint limits
  // Margin of the current holding grasp, rad (for example TwoContactClosure::margin_rad or
  // FrictionMargin::margin_rad); required.
  double hold_margin_rad = std::numeric_limits<double>::quiet_NaN();
  // Lowest predicted margin of the holding grasp along the rest of the planned motion, rad;
  // optional (NaN: no prediction, not checked).
  double predicted_hold_margin_rad = std::numeric_limits<double>::quiet_NaN();
  // Predicted margin of the NOMINAL NEXT phase's grasp at the current configuration, rad;
  // required.
  double next_grasp_margin_rad = std::numeric_limits<double>::quiet_NaN();
  // Predicted margin of the bypass target's grasp (the phase after next) at the current
  // configuration, rad; optional (NaN: not evaluated, a bypass is attempted anyway).
  double bypass_grasp_margin_rad = std::numeric_limits<double>::quiet_NaN();
  bool goal_reached = false;  // the planner's goal for this phase is reached
};

struct PhaseMachineConfig {
  RotationDirection direction = RotationDirection::clockwise;
  ExplorationPhase initial_phase = ExplorationPhase::phase1;  // phase1..phase3
  GraspHysteresis hysteresis{};  // m_start = 10°, m_stop = 5°; start > stop
  double startup_duration_s = 0.25;  // start-up (ramp) segment of every phase; [0, phase_time_limit_s)
  double phase_time_limit_s = 30.0;  // a phase ends after this long; (0, ∞]
  // A finger whose workspace margin is ≤ this counts as at its limit, rad; [0, π).
  double workspace_limit_margin_rad = 0.0;
  // Bypasses allowed since phase 1 last began; [0, 100]. A bypass that would exceed it
  // terminates the exploration instead.
  int max_consecutive_bypasses = 2;
  bool phase1_palm_contact = false;  // phase 1 keeps (optional) contact with the palm
};

// Checks a config; on failure returns false and sets *message to
// "PhaseMachineConfig::<field> = <value>; violated constraint <constraint>".
bool validate_phase_machine_config(const PhaseMachineConfig& config, std::string* message);

enum class PhaseStepStatus : int {
  ok = 0,          // same phase, nothing happened
  transitioned,    // a phase ended and another one started at this tick
  terminated,      // the exploration ended (at this tick, or earlier)
  failed,          // the measurement was invalid; the machine's state is unchanged
};

struct PhaseTransition {
  ExplorationPhase from = ExplorationPhase::phase1;
  ExplorationPhase to = ExplorationPhase::phase1;  // terminated for a termination
  PhaseEndEvent event = PhaseEndEvent::none;       // what ended the phase
  bool is_bypass = false;  // transition ④
  // Figure 2 label: 1, 2, 3 for the forward steps in cycle order (mirrored for
  // counter-clockwise), 4 for a bypass, 0 for a termination.
  int figure2_label = 0;
  const char* reason = "";  // static text: the end event, the bypass, or the termination reason
  const char* detail = "";  // static text: why a bypass or termination was chosen; may be empty
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double time_in_phase_s = std::numeric_limits<double>::quiet_NaN();  // duration of `from`
  double hold_margin_rad = std::numeric_limits<double>::quiet_NaN();
  double next_grasp_margin_rad = std::numeric_limits<double>::quiet_NaN();
};

struct PhaseStepOutput {
  PhaseStepStatus status = PhaseStepStatus::ok;
  ExplorationPhase phase = ExplorationPhase::phase1;  // the phase to run now (after this tick)
  PhaseRoles roles{};
  // Start-up ramp of the current phase, 0 → 1 linearly over startup_duration_s (1 when that is
  // 0). The controller blends: command = (1 − w) · (previous phase's end values) + w · (this
  // phase's desired values). 0 after termination.
  double ramp_weight = 0.0;
  bool in_startup = false;
  double time_in_phase_s = 0.0;
  bool transitioned = false;  // true when `transition` describes a transition at this tick
  PhaseTransition transition{};
  const char* message = "";  // for failed: which measurement field is wrong
};

struct PhaseCounts {
  std::array<int, kNumExplorationPhases> entries{0, 0, 0};  // times each phase was started
                                                            // (the initial phase included)
  int transitions = 0;  // phase-to-phase transitions (termination excluded)
  int bypasses = 0;     // transitions ④
  int consecutive_bypasses = 0;  // since phase 1 last began
  // Returns to phase 1 after both phase 2 and phase 3 have run since phase 1 last started (or
  // since the start, when the exploration starts elsewhere).
  int cycles = 0;
};

class PhaseMachine {
 public:
  // @throws ConfigError if validate_phase_machine_config fails.
  explicit PhaseMachine(const PhaseMachineConfig& config);

  // One tick. The first call starts the initial phase at m.time_s. Never throws.
  PhaseStepOutput step(const PhaseMeasurement& m);

  ExplorationPhase phase() const { return phase_; }
  bool terminated() const { return phase_ == ExplorationPhase::terminated; }
  const PhaseCounts& counts() const { return counts_; }
  const char* termination_reason() const { return termination_reason_; }  // "" while running
  const PhaseTransition& last_transition() const { return last_transition_; }
  const PhaseMachineConfig& config() const { return config_; }

  // The role table and the cycle table (pure functions of the phase and the direction).
  static PhaseRoles roles(ExplorationPhase phase, bool phase1_palm_contact);
  static ExplorationPhase nominal_next(ExplorationPhase phase, RotationDirection direction);
  static ExplorationPhase bypass_target(ExplorationPhase phase, RotationDirection direction);

 private:
  void enter(ExplorationPhase to, double time_s);
  PhaseStepOutput output(PhaseStepStatus status, double time_s) const;

  PhaseMachineConfig config_;
  ExplorationPhase phase_ = ExplorationPhase::phase1;
  bool started_ = false;
  double phase_start_s_ = 0.0;
  double last_time_s_ = 0.0;
  std::array<bool, kNumExplorationPhases> visited_since_phase1_{false, false, false};
  PhaseCounts counts_{};
  const char* termination_reason_ = "";
  PhaseTransition last_transition_{};
};

// The reason text every termination carries.
inline constexpr const char* kNoStableGraspReason = "no stable grasp within the workspace";

const char* to_string(ExplorationPhase phase);
const char* to_string(PhaseEndEvent event);
const char* to_string(RotationDirection direction);
const char* to_string(PhaseStepStatus status);

// "t = 1.420 s: phase2 -> phase1 (bypass, transition 4): workspace limit ... [hold margin 12.0°,
// next-grasp margin 7.0°]" — for event logs; allocates, so not for the tick loop's hot path.
std::string describe(const PhaseTransition& transition);

}  // namespace haptex
