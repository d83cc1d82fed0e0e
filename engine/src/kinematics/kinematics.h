// Engine-side finger kinematics on top of the header-only forward kinematics
// (haptex/finger_kinematics.hpp): inverse kinematics of the tip pose within joint limits, and a
// sampled map of the tip's reachable workspace. Plain types in the interface; Eigen inside.
#pragma once

#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin_abi.h>

#include <array>
#include <vector>

namespace haptex {

struct TipIkOptions {
  // false: position-only IK (the tip angle is free and ignored in the residual)
  bool match_angle = true;
  // weight of the tip angle error against the position error, in m per rad; <= 0 means the sum
  // of the finger's link lengths plus tip offset (its reach)
  double angle_weight_m_per_rad = 0.0;
  double initial_damping_m = 1e-3;        // Levenberg–Marquardt λ (m/rad, as J), adapted per step
  int max_iterations = 200;               // [1, 1e6]
  double position_tolerance_m = 1e-10;    // "reached" when both errors are within tolerance
  double angle_tolerance_rad = 1e-10;
};

struct TipIkResult {
  std::array<double, 3> q_rad{};      // always within [q_min_rad, q_max_rad]
  haptex_pose2 X_WT{};                // tip pose at q_rad
  bool reached = false;               // both errors within tolerance
  double position_error_m = 0.0;      // |p_target − p_WT(q)|
  double angle_error_rad = 0.0;       // target − theta_T, wrapped to (−π, π]; 0 when !match_angle
  int iterations = 0;
  bool at_joint_limit = false;        // some joint ended exactly on a limit
};

// Damped-least-squares (Levenberg–Marquardt) inverse kinematics for the tip frame T, starting
// from `finger.q_rad` projected into the joint limits. Each step solves
// (J_fᵀ J_f + λ² I) dq_f = J_fᵀ e over the free joints f (a joint on a limit whose step would leave
// the range is held there), projects q + dq onto the limits, and is accepted only if the weighted
// residual decreases (then λ shrinks; otherwise λ grows and the step is retried). For a reachable
// target it converges quadratically; for an unreachable one it stops at a local minimum of the
// residual within the limits and reports reached = false with the remaining error.
// @pre the finger's lengths are > 0 and q_min_rad <= q_max_rad for every joint.
// @throws std::invalid_argument for options out of range.
TipIkResult solve_tip_ik(const haptex_finger_state& finger, const haptex_pose2& X_WT_target,
                         const TipIkOptions& options = {});

struct WorkspaceSample {
  std::array<double, 3> q_rad{};
  haptex_pose2 X_WT{};
};

// The tip pose over a regular grid in joint space: each joint takes `samples_per_joint` values
// evenly spaced over [q_min_rad, q_max_rad], both limits included (a single sample is the middle
// of the range). Returns samples_per_joint³ samples, joint 2 varying fastest.
// @throws std::invalid_argument unless 1 <= samples_per_joint <= 1000.
std::vector<WorkspaceSample> sample_tip_workspace(const haptex_finger_state& finger, int samples_per_joint);

}  // namespace haptex
