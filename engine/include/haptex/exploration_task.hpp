// Header-only helpers that turn an exploration task (plugin_abi.h haptex_task) into fingertip
// targets, shared by the exploration controllers. Standard library only.
//
// Phase 1 (both fingers hold and rotate the object, planned as pure rolling): the object turns by
// Δθ about its (fixed) centre c0 while each fingertip keeps its orientation. Pure rolling then
// moves each contact by Δσ = Δθ / (κ_f + κ_o) on both surfaces (SCIENCE §2.2, test 5):
//   flat tip (κ_f = 0): the pad translates along the surface tangent by R Δθ;
//   round tip (radius r): the arc centre orbits c0 at |a0 − c0| through Δθ · R / (R + r).
// Phases 2 and 3: the moving finger's contact goes to the task's target point on the model; a
// round tip is placed so that its arc touches there with the task's tip orientation, a flat pad
// lies tangent there (its orientation is fixed by the surface). The holding finger stays where
// the phase found it.
// Normal directions are force-controlled (the controller presses along `d_in_W`); only the
// tangential direction and the tip angle follow the targets.
#ifndef HAPTEX_EXPLORATION_TASK_HPP
#define HAPTEX_EXPLORATION_TASK_HPP

#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin_abi.h>

#include <cmath>
#include <cstdint>

namespace haptex::exploration {

namespace kin = haptex::kinematics;

inline double wrap_pi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

// What a controller remembers from the first tick of a phase.
struct PhaseLatch {
  uint64_t phase_index = 0;  // 0: nothing latched yet
  haptex_pose2 X_WT0[HAPTEX_NUM_FINGERS]{};
  haptex_vec2 c0_W{};      // model centre at the phase start
  double theta_O0_rad = 0;  // the object target's orientation at the phase start
};

// Returns true when a new phase started (and latches it).
inline bool latch_phase(PhaseLatch& latch, const haptex_task& task, const haptex_world_view& view) {
  if (latch.phase_index == task.phase_index && latch.phase_index != 0) return false;
  latch.phase_index = task.phase_index;
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) latch.X_WT0[f] = kin::tip_pose_W(view.fingers[f]);
  latch.c0_W = {task.object.X_WO.x_m, task.object.X_WO.y_m};
  latch.theta_O0_rad = task.X_WO_target.theta_rad;
  return true;
}

struct TipTarget {
  haptex_pose2 X_WT_des{};  // desired tip pose
  haptex_vec2 d_in_W{};     // unit direction to press along (toward the model centre)
  double press_N = 0.0;     // force along d_in_W
};

// Direction from the tip toward the model centre c (from the arc centre for a round tip).
inline haptex_vec2 inward_direction(const haptex_finger_state& finger, haptex_vec2 c_W) {
  const haptex_vec2 a = kin::tip_arc_centre_W(finger);
  double dx = c_W.x - a.x, dy = c_W.y - a.y;
  const double d = std::hypot(dx, dy);
  if (d < 1e-9) return {std::cos(finger.X_WT.theta_rad), std::sin(finger.X_WT.theta_rad)};
  return {dx / d, dy / d};
}

inline TipTarget tip_target(const haptex_world_view& view, const haptex_task& task,
                            const PhaseLatch& latch, int f) {
  const haptex_finger_state& finger = view.fingers[f];
  const haptex_vec2 c{task.object.X_WO.x_m, task.object.X_WO.y_m};
  const double R = task.object.radius_m;
  const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0;
  const double r = finger.tip_radius_m;
  TipTarget out;
  out.d_in_W = inward_direction(finger, c);
  const haptex_pose2 T0 = latch.X_WT0[f];
  const bool moving = task.phase != HAPTEX_TASK_PHASE1 && task.moving_finger == f;
  if (task.phase == HAPTEX_TASK_PHASE1) {
    const double dtheta = task.X_WO_target.theta_rad - latch.theta_O0_rad;
    const haptex_vec2 c0 = latch.c0_W;
    if (round) {
      const double ax = T0.x_m - r * std::cos(T0.theta_rad), ay = T0.y_m - r * std::sin(T0.theta_rad);
      const double rho = std::hypot(ax - c0.x, ay - c0.y);
      const double phi = std::atan2(ay - c0.y, ax - c0.x) + dtheta * R / (R + r);
      out.X_WT_des = {c0.x + rho * std::cos(phi) + r * std::cos(T0.theta_rad),
                      c0.y + rho * std::sin(phi) + r * std::sin(T0.theta_rad), T0.theta_rad};
    } else {
      const double phi = std::atan2(T0.y_m - c0.y, T0.x_m - c0.x);
      out.X_WT_des = {T0.x_m - R * dtheta * std::sin(phi), T0.y_m + R * dtheta * std::cos(phi),
                      T0.theta_rad};
    }
    out.press_N = task.internal_force_N;
  } else if (moving) {
    const haptex_vec2 p = task.p_WC_target, n = task.n_C_W_target;
    if (round) {
      const double th = task.tip_theta_W_target_rad;
      out.X_WT_des = {p.x + r * n.x + r * std::cos(th), p.y + r * n.y + r * std::sin(th), th};
    } else {
      out.X_WT_des = {p.x, p.y, std::atan2(-n.y, -n.x)};
    }
    out.press_N = task.normal_force_N;
  } else {  // holding (phases 2/3), or terminated: stay where the phase found the tip
    out.X_WT_des = T0;
    out.press_N = task.phase == HAPTEX_TASK_NONE ? task.hold_force_N : task.hold_force_N;
  }
  return out;
}

}  // namespace haptex::exploration

#endif  // HAPTEX_EXPLORATION_TASK_HPP
