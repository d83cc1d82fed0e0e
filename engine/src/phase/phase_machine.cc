// The exploration phase machine: role table, cycle table, end-event table, and the decision
// between a nominal transition, a bypass and termination.
#include "phase/phase_machine.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace haptex {
namespace {

constexpr int index_of(ExplorationPhase p) { return static_cast<int>(p); }

// ------------------------------------------------------------------ role table

struct RoleSpec {
  std::array<bool, 2> finger_holds;
  int moving_finger;
  bool palm_holds;
  std::array<bool, 2> workspace_counts;
};

constexpr std::array<RoleSpec, kNumExplorationPhases> kRoleTable{{
    // phase1: both fingers hold and rotate the object; both fingers move with it
    {{true, true}, -1, false, {true, true}},
    // phase2: left finger + palm hold; the right finger rolls/slides
    {{true, false}, kRightFinger, true, {false, true}},
    // phase3: right finger + palm hold; the left finger rolls/slides
    {{false, true}, kLeftFinger, true, {true, false}},
}};

// ------------------------------------------------------------------ cycle table

// cycle order per direction, starting at phase 1 (counter-clockwise is the mirrored cycle)
constexpr std::array<std::array<ExplorationPhase, kNumExplorationPhases>, 2> kCycleOrder{{
    {ExplorationPhase::phase1, ExplorationPhase::phase2, ExplorationPhase::phase3},
    {ExplorationPhase::phase1, ExplorationPhase::phase3, ExplorationPhase::phase2},
}};

int cycle_position(ExplorationPhase p, RotationDirection d) {
  const auto& order = kCycleOrder[static_cast<size_t>(d)];
  for (int i = 0; i < kNumExplorationPhases; ++i) {
    if (order[static_cast<size_t>(i)] == p) return i;
  }
  return -1;
}

// ------------------------------------------------------------------ end-event table

struct EventSpec {
  PhaseEndEvent event;
  const char* name;
  const char* nominal_reason;  // phase ended, next grasp stable
  const char* bypass_reason;   // phase ended before a stable grasp for the next phase
  bool checked_in_startup;
};

constexpr std::array<EventSpec, 6> kEventTable{{
    {PhaseEndEvent::none, "none", "", "", false},
    {PhaseEndEvent::grasp_lost, "grasp_lost",
     "grasp lost: holding-grasp margin below m_stop",
     "grasp lost before a stable grasp for the next phase; bypassing it (transition 4)", true},
    {PhaseEndEvent::grasp_lost_predicted, "grasp_lost_predicted",
     "grasp about to be lost: predicted holding-grasp margin below m_stop",
     "grasp about to be lost before a stable grasp for the next phase; bypassing it "
     "(transition 4)",
     false},
    {PhaseEndEvent::workspace_limit, "workspace_limit", "workspace limit reached",
     "workspace limit reached before a stable grasp for the next phase; bypassing it "
     "(transition 4)",
     false},
    {PhaseEndEvent::goal_reached, "goal_reached", "phase goal reached",
     "phase goal reached without a stable grasp for the next phase; bypassing it (transition 4)",
     false},
    {PhaseEndEvent::time_limit, "time_limit", "phase time limit reached",
     "phase time limit reached before a stable grasp for the next phase; bypassing it "
     "(transition 4)",
     false},
}};

const EventSpec& event_spec(PhaseEndEvent e) { return kEventTable[static_cast<size_t>(e)]; }

// the order the end events are checked in (the first that holds ends the phase)
constexpr std::array<PhaseEndEvent, 5> kEventPriority{
    PhaseEndEvent::grasp_lost, PhaseEndEvent::grasp_lost_predicted, PhaseEndEvent::workspace_limit,
    PhaseEndEvent::goal_reached, PhaseEndEvent::time_limit};

// ------------------------------------------------------------------ config messages

bool fail(std::string* message, const char* field, double value, const char* constraint) {
  if (message) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "PhaseMachineConfig::%s = %g; violated constraint %s",
                  field, value, constraint);
    *message = buffer;
  }
  return false;
}

}  // namespace

bool validate_phase_machine_config(const PhaseMachineConfig& c, std::string* message) {
  const int direction = static_cast<int>(c.direction);
  if (direction != 0 && direction != 1) {
    return fail(message, "direction", direction, "direction is clockwise or counter_clockwise");
  }
  const int initial = index_of(c.initial_phase);
  if (initial < 0 || initial >= kNumExplorationPhases) {
    return fail(message, "initial_phase", initial, "initial_phase is phase1, phase2 or phase3");
  }
  if (!std::isfinite(c.hysteresis.stop_margin_rad)) {
    return fail(message, "hysteresis.stop_margin_rad", c.hysteresis.stop_margin_rad,
                "stop_margin_rad is finite");
  }
  if (!(c.hysteresis.start_margin_rad > c.hysteresis.stop_margin_rad) ||
      !std::isfinite(c.hysteresis.start_margin_rad)) {
    return fail(message, "hysteresis.start_margin_rad", c.hysteresis.start_margin_rad,
                "start_margin_rad > stop_margin_rad (finite)");
  }
  if (!(c.phase_time_limit_s > 0.0)) {
    return fail(message, "phase_time_limit_s", c.phase_time_limit_s, "phase_time_limit_s > 0");
  }
  if (!(c.startup_duration_s >= 0.0) || !std::isfinite(c.startup_duration_s)) {
    return fail(message, "startup_duration_s", c.startup_duration_s,
                "startup_duration_s >= 0 (finite)");
  }
  if (!(c.startup_duration_s < c.phase_time_limit_s)) {
    return fail(message, "startup_duration_s", c.startup_duration_s,
                "startup_duration_s < phase_time_limit_s");
  }
  if (!(c.workspace_limit_margin_rad >= 0.0) || !(c.workspace_limit_margin_rad < kPi)) {
    return fail(message, "workspace_limit_margin_rad", c.workspace_limit_margin_rad,
                "0 <= workspace_limit_margin_rad < pi");
  }
  if (c.max_consecutive_bypasses < 0 || c.max_consecutive_bypasses > 100) {
    return fail(message, "max_consecutive_bypasses", c.max_consecutive_bypasses,
                "0 <= max_consecutive_bypasses <= 100");
  }
  return true;
}

PhaseMachine::PhaseMachine(const PhaseMachineConfig& config) : config_(config) {
  std::string message;
  if (!validate_phase_machine_config(config, &message)) throw ConfigError(message);
  phase_ = config.initial_phase;
}

PhaseRoles PhaseMachine::roles(ExplorationPhase phase, bool phase1_palm_contact) {
  PhaseRoles r;
  const int i = index_of(phase);
  if (i < 0 || i >= kNumExplorationPhases) return r;  // terminated: nobody holds
  const RoleSpec& spec = kRoleTable[static_cast<size_t>(i)];
  r.finger_holds = spec.finger_holds;
  r.moving_finger = spec.moving_finger;
  r.palm_holds = spec.palm_holds;
  r.palm_contact = spec.palm_holds || (phase == ExplorationPhase::phase1 && phase1_palm_contact);
  r.workspace_counts = spec.workspace_counts;
  return r;
}

ExplorationPhase PhaseMachine::nominal_next(ExplorationPhase phase, RotationDirection direction) {
  const int pos = cycle_position(phase, direction);
  if (pos < 0) return ExplorationPhase::terminated;
  return kCycleOrder[static_cast<size_t>(direction)]
                    [static_cast<size_t>((pos + 1) % kNumExplorationPhases)];
}

ExplorationPhase PhaseMachine::bypass_target(ExplorationPhase phase, RotationDirection direction) {
  return nominal_next(nominal_next(phase, direction), direction);
}

void PhaseMachine::enter(ExplorationPhase to, double time_s) {
  // a return to phase 1 after both others ran is one cycle
  if (to == ExplorationPhase::phase1) {
    if (visited_since_phase1_[1] && visited_since_phase1_[2]) ++counts_.cycles;
    visited_since_phase1_ = {false, false, false};
  }
  visited_since_phase1_[static_cast<size_t>(index_of(to))] = true;
  ++counts_.entries[static_cast<size_t>(index_of(to))];
  phase_ = to;
  phase_start_s_ = time_s;
}

PhaseStepOutput PhaseMachine::output(PhaseStepStatus status, double time_s) const {
  PhaseStepOutput out;
  out.status = status;
  out.phase = phase_;
  out.roles = roles(phase_, config_.phase1_palm_contact);
  if (phase_ == ExplorationPhase::terminated || !started_) {
    out.ramp_weight = 0.0;
    out.time_in_phase_s = 0.0;
    return out;
  }
  out.time_in_phase_s = time_s - phase_start_s_;
  if (config_.startup_duration_s > 0.0) {
    out.in_startup = out.time_in_phase_s < config_.startup_duration_s;
    out.ramp_weight = std::min(1.0, std::max(0.0, out.time_in_phase_s / config_.startup_duration_s));
  } else {
    out.ramp_weight = 1.0;
  }
  return out;
}

PhaseStepOutput PhaseMachine::step(const PhaseMeasurement& m) {
  // after termination nothing changes
  if (terminated()) return output(PhaseStepStatus::terminated, last_time_s_);

  // reject measurements that were not written or go back in time (state unchanged)
  auto failed = [&](const char* why) {
    PhaseStepOutput out = output(PhaseStepStatus::failed, last_time_s_);
    out.message = why;
    return out;
  };
  if (!std::isfinite(m.time_s)) return failed("PhaseMeasurement::time_s is not finite");
  if (started_ && m.time_s < last_time_s_) {
    return failed("PhaseMeasurement::time_s went backwards");
  }
  if (std::isnan(m.hold_margin_rad)) {
    return failed("PhaseMeasurement::hold_margin_rad is NaN (required)");
  }
  if (std::isnan(m.next_grasp_margin_rad)) {
    return failed("PhaseMeasurement::next_grasp_margin_rad is NaN (required)");
  }
  const PhaseRoles current = roles(phase_, config_.phase1_palm_contact);
  for (int f = 0; f < 2; ++f) {
    if (current.workspace_counts[static_cast<size_t>(f)] &&
        std::isnan(m.workspace_margin_rad[static_cast<size_t>(f)])) {
      return failed(f == kLeftFinger
                        ? "PhaseMeasurement::workspace_margin_rad[left] is NaN (required here)"
                        : "PhaseMeasurement::workspace_margin_rad[right] is NaN (required here)");
    }
  }

  // the first tick starts the initial phase
  if (!started_) {
    started_ = true;
    enter(phase_, m.time_s);
  }
  last_time_s_ = m.time_s;
  const double time_in_phase_s = m.time_s - phase_start_s_;
  const bool in_startup = time_in_phase_s < config_.startup_duration_s;

  // which end event holds, in priority order
  auto holds = [&](PhaseEndEvent e) {
    switch (e) {
      case PhaseEndEvent::grasp_lost:
        return config_.hysteresis.lost(m.hold_margin_rad);
      case PhaseEndEvent::grasp_lost_predicted:
        return config_.hysteresis.lost(m.predicted_hold_margin_rad);  // NaN: not checked
      case PhaseEndEvent::workspace_limit: {
        bool at_limit = m.moving_finger_at_limit;
        for (int f = 0; f < 2; ++f) {
          if (current.workspace_counts[static_cast<size_t>(f)] &&
              m.workspace_margin_rad[static_cast<size_t>(f)] <= config_.workspace_limit_margin_rad) {
            at_limit = true;
          }
        }
        return at_limit;
      }
      case PhaseEndEvent::goal_reached:
        return m.goal_reached;
      case PhaseEndEvent::time_limit:
        return time_in_phase_s >= config_.phase_time_limit_s;
      case PhaseEndEvent::none:
        break;
    }
    return false;
  };
  PhaseEndEvent event = PhaseEndEvent::none;
  for (const PhaseEndEvent e : kEventPriority) {
    if (in_startup && !event_spec(e).checked_in_startup) continue;
    if (holds(e)) {
      event = e;
      break;
    }
  }
  if (event == PhaseEndEvent::none) return output(PhaseStepStatus::ok, m.time_s);

  // the phase ends: nominal next, bypass, or termination
  PhaseTransition tr;
  tr.from = phase_;
  tr.event = event;
  tr.time_s = m.time_s;
  tr.time_in_phase_s = time_in_phase_s;
  tr.hold_margin_rad = m.hold_margin_rad;
  tr.next_grasp_margin_rad = m.next_grasp_margin_rad;
  const bool forward_ok = config_.hysteresis.accepts(m.next_grasp_margin_rad);
  const bool bypass_not_evaluated = std::isnan(m.bypass_grasp_margin_rad);
  const bool bypass_grasp_ok =
      bypass_not_evaluated || config_.hysteresis.accepts(m.bypass_grasp_margin_rad);
  const bool bypass_budget_ok = counts_.consecutive_bypasses < config_.max_consecutive_bypasses;
  if (forward_ok) {
    tr.to = nominal_next(phase_, config_.direction);
    tr.figure2_label = cycle_position(phase_, config_.direction) + 1;
    tr.reason = event_spec(event).nominal_reason;
  } else if (bypass_grasp_ok && bypass_budget_ok) {
    tr.to = bypass_target(phase_, config_.direction);
    tr.is_bypass = true;
    tr.figure2_label = 4;
    tr.reason = event_spec(event).bypass_reason;
    tr.detail = bypass_not_evaluated ? "the bypass target's grasp was not evaluated"
                                     : "the bypass target's grasp margin is at least m_start";
    ++counts_.bypasses;
    ++counts_.consecutive_bypasses;
  } else {
    tr.to = ExplorationPhase::terminated;
    tr.figure2_label = 0;
    tr.reason = kNoStableGraspReason;
    tr.detail = !bypass_grasp_ok
                    ? "the next phase's grasp and the bypass target's grasp are both below m_start"
                    : "max_consecutive_bypasses bypasses since phase 1 last ran (phases 2 and 3 alone do not turn the object)";
  }
  // Only phase 1 turns the object: a return to it is progress and resets the bypass count
  // (phases 2 and 3 alternating through bypasses, the object never turned, is not).
  if (tr.to == ExplorationPhase::phase1) counts_.consecutive_bypasses = 0;
  last_transition_ = tr;

  if (tr.to == ExplorationPhase::terminated) {
    phase_ = ExplorationPhase::terminated;
    termination_reason_ = kNoStableGraspReason;
    PhaseStepOutput out = output(PhaseStepStatus::terminated, m.time_s);
    out.transitioned = true;
    out.transition = tr;
    return out;
  }
  enter(tr.to, m.time_s);
  ++counts_.transitions;
  PhaseStepOutput out = output(PhaseStepStatus::transitioned, m.time_s);
  out.transitioned = true;
  out.transition = tr;
  return out;
}

const char* to_string(ExplorationPhase phase) {
  switch (phase) {
    case ExplorationPhase::phase1: return "phase1";
    case ExplorationPhase::phase2: return "phase2";
    case ExplorationPhase::phase3: return "phase3";
    case ExplorationPhase::terminated: return "terminated";
  }
  return "unknown";
}

const char* to_string(PhaseEndEvent event) {
  const auto i = static_cast<size_t>(event);
  return i < kEventTable.size() ? kEventTable[i].name : "unknown";
}

const char* to_string(RotationDirection direction) {
  return direction == RotationDirection::clockwise ? "clockwise" : "counter_clockwise";
}

const char* to_string(PhaseStepStatus status) {
  switch (status) {
    case PhaseStepStatus::ok: return "ok";
    case PhaseStepStatus::transitioned: return "transitioned";
    case PhaseStepStatus::terminated: return "terminated";
    case PhaseStepStatus::failed: return "failed";
  }
  return "unknown";
}

std::string describe(const PhaseTransition& t) {
  char kind[48];
  if (t.to == ExplorationPhase::terminated) {
    std::snprintf(kind, sizeof kind, "termination");
  } else if (t.is_bypass) {
    std::snprintf(kind, sizeof kind, "bypass, transition 4");
  } else {
    std::snprintf(kind, sizeof kind, "transition %d", t.figure2_label);
  }
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "t = %.3f s: %s -> %s (%s, event %s): %s%s%s [hold margin %.1f deg, next-grasp "
                "margin %.1f deg, %.3f s in phase]",
                t.time_s, to_string(t.from), to_string(t.to), kind, to_string(t.event), t.reason,
                t.detail[0] ? "; " : "", t.detail, rad_to_deg(t.hold_margin_rad),
                rad_to_deg(t.next_grasp_margin_rad), t.time_in_phase_s);
  return buffer;
}

}  // namespace haptex
