// Header-only planar kinematics of one 3-link finger, on the plugin ABI's haptex_finger_state.
// Standard library only (no Eigen), so controllers and other plugins can use it.
//
// Convention (plugin_abi.h): link i points along phi_i = X_WB.theta_rad + q_0 + ... + q_i, from +x
// of W, counter-clockwise; joint i sits at the start of link i; joint 0 is at the base B. The
// distal link frame L2 has its origin at joint 2 and x along the distal link. The tip frame T has
// its origin at the tip surface centre, p_WT = p_WJ2 + (link_length_m[2] + tip_offset_m) x_L2, and
// the same orientation as L2 (theta_T = phi_2; x_T is the pad's outward normal).
//
// Jacobians are 3×3, J[row][col]: rows (x, y, theta) of the point or frame in W, columns q_0..q_2.
// Every function has an overload that reads the joint angles from `finger.q_rad` and one that
// takes them explicitly (for planning, finite differences, inverse kinematics).
#ifndef HAPTEX_FINGER_KINEMATICS_HPP
#define HAPTEX_FINGER_KINEMATICS_HPP

#include <haptex/plugin_abi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace haptex::kinematics {

inline constexpr int kJoints = HAPTEX_JOINTS_PER_FINGER;
static_assert(kJoints == 3, "the planar finger kinematics assume three joints");

using JointVector = std::array<double, 3>;                // one value per joint, proximal first
using Jacobian3 = std::array<std::array<double, 3>, 3>;  // J[row (x, y, theta)][joint]

inline JointVector joint_positions_rad(const haptex_finger_state& finger) {
  return {finger.q_rad[0], finger.q_rad[1], finger.q_rad[2]};
}

// Absolute link directions phi_i (rad, from +x of W, counter-clockwise).
inline JointVector link_angles_W_rad(const haptex_finger_state& finger, const JointVector& q_rad) {
  JointVector phi{};
  double acc = finger.X_WB.theta_rad;
  for (int i = 0; i < kJoints; ++i) {
    acc += q_rad[i];
    phi[i] = acc;
  }
  return phi;
}

// Positions in W of the three joints and of the end of the distal link (before the pad).
struct FingerPoints_W {
  std::array<haptex_vec2, 3> p_WJ{};  // joint i at the start of link i
  haptex_vec2 p_WE{};                 // end of the distal link
};

inline FingerPoints_W joint_positions_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  const JointVector phi = link_angles_W_rad(finger, q_rad);
  FingerPoints_W out;
  haptex_vec2 p{finger.X_WB.x_m, finger.X_WB.y_m};
  for (int i = 0; i < kJoints; ++i) {
    out.p_WJ[i] = p;
    p.x += finger.link_length_m[i] * std::cos(phi[i]);
    p.y += finger.link_length_m[i] * std::sin(phi[i]);
  }
  out.p_WE = p;
  return out;
}
inline FingerPoints_W joint_positions_W(const haptex_finger_state& finger) {
  return joint_positions_W(finger, joint_positions_rad(finger));
}

// X_WL2: pose of the distal link frame (origin at joint 2, x along the link).
inline haptex_pose2 distal_link_pose_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  const FingerPoints_W pts = joint_positions_W(finger, q_rad);
  return {pts.p_WJ[2].x, pts.p_WJ[2].y, link_angles_W_rad(finger, q_rad)[2]};
}

// p_WP of a point P fixed on the distal link, given as p_L2P in the distal link frame.
inline haptex_vec2 distal_point_W(const haptex_finger_state& finger, const JointVector& q_rad,
                                  haptex_vec2 p_L2P) {
  const haptex_pose2 X = distal_link_pose_W(finger, q_rad);
  const double c = std::cos(X.theta_rad);
  const double s = std::sin(X.theta_rad);
  return {X.x_m + c * p_L2P.x - s * p_L2P.y, X.y_m + s * p_L2P.x + c * p_L2P.y};
}
inline haptex_vec2 distal_point_W(const haptex_finger_state& finger, haptex_vec2 p_L2P) {
  return distal_point_W(finger, joint_positions_rad(finger), p_L2P);
}

// The tip surface centre in the distal link frame: (link_length_m[2] + tip_offset_m, 0).
inline haptex_vec2 p_L2T_m(const haptex_finger_state& finger) {
  return {finger.link_length_m[2] + finger.tip_offset_m, 0.0};
}

// X_WT: the tip frame (origin at the tip surface centre, x along the distal link).
inline haptex_pose2 tip_pose_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  const haptex_vec2 p = distal_point_W(finger, q_rad, p_L2T_m(finger));
  return {p.x, p.y, link_angles_W_rad(finger, q_rad)[2]};
}
inline haptex_pose2 tip_pose_W(const haptex_finger_state& finger) {
  return tip_pose_W(finger, joint_positions_rad(finger));
}

// Centre of a round tip's arc (tip_radius_m behind the tip surface centre, on the link axis).
// For a flat tip (tip_radius_m = 0) this is the tip surface centre itself.
inline haptex_vec2 tip_arc_centre_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  return distal_point_W(finger, q_rad, {p_L2T_m(finger).x - finger.tip_radius_m, 0.0});
}
inline haptex_vec2 tip_arc_centre_W(const haptex_finger_state& finger) {
  return tip_arc_centre_W(finger, joint_positions_rad(finger));
}

// J_WP: Jacobian of (x, y) of a point P fixed on the distal link and of the distal link's angle.
// Column j is (−(y_P − y_Jj), x_P − x_Jj, 1): joint j turns everything beyond it about itself.
inline Jacobian3 distal_point_jacobian_W(const haptex_finger_state& finger, const JointVector& q_rad,
                                         haptex_vec2 p_L2P) {
  const FingerPoints_W pts = joint_positions_W(finger, q_rad);
  const haptex_vec2 p = distal_point_W(finger, q_rad, p_L2P);
  Jacobian3 J{};
  for (int j = 0; j < kJoints; ++j) {
    J[0][j] = -(p.y - pts.p_WJ[j].y);
    J[1][j] = p.x - pts.p_WJ[j].x;
    J[2][j] = 1.0;
  }
  return J;
}
inline Jacobian3 distal_point_jacobian_W(const haptex_finger_state& finger, haptex_vec2 p_L2P) {
  return distal_point_jacobian_W(finger, joint_positions_rad(finger), p_L2P);
}

// J_WT: Jacobian of (x, y, theta) of the tip frame.
inline Jacobian3 tip_jacobian_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  return distal_point_jacobian_W(finger, q_rad, p_L2T_m(finger));
}
inline Jacobian3 tip_jacobian_W(const haptex_finger_state& finger) {
  return tip_jacobian_W(finger, joint_positions_rad(finger));
}

// tau = Jᵀ w: joint torques (N·m) that exert the planar wrench w = (f_x_N, f_y_N, m_z_Nm) at the
// point the Jacobian belongs to (for J_WT: the force at the tip surface centre, in W).
inline JointVector joint_torques_for_wrench_Nm(const Jacobian3& J, double f_x_N, double f_y_N,
                                               double m_z_Nm) {
  JointVector tau{};
  for (int j = 0; j < kJoints; ++j) tau[j] = J[0][j] * f_x_N + J[1][j] * f_y_N + J[2][j] * m_z_Nm;
  return tau;
}

// p_WCi: centre of mass of link i, link_com_m[i] along link i from joint i.
inline std::array<haptex_vec2, 3> link_coms_W(const haptex_finger_state& finger, const JointVector& q_rad) {
  const FingerPoints_W pts = joint_positions_W(finger, q_rad);
  const JointVector phi = link_angles_W_rad(finger, q_rad);
  std::array<haptex_vec2, 3> out{};
  for (int i = 0; i < kJoints; ++i)
    out[i] = {pts.p_WJ[i].x + finger.link_com_m[i] * std::cos(phi[i]),
              pts.p_WJ[i].y + finger.link_com_m[i] * std::sin(phi[i])};
  return out;
}

// Gravitational potential energy V = −Σ m_i g·p_WCi (J), zero at the world origin.
inline double gravity_potential_J(const haptex_finger_state& finger, const JointVector& q_rad,
                                  haptex_vec2 g_W_m_s2) {
  const std::array<haptex_vec2, 3> com = link_coms_W(finger, q_rad);
  double v = 0.0;
  for (int i = 0; i < kJoints; ++i)
    v -= finger.link_mass_kg[i] * (g_W_m_s2.x * com[i].x + g_W_m_s2.y * com[i].y);
  return v;
}

// Gravity compensation: the joint torques (N·m) that hold the finger still against gravity,
// tau = ∂V/∂q = −Σ_i m_i J_WCiᵀ g. Apply them in addition to the controller's own torques.
inline JointVector gravity_compensation_torques_Nm(const haptex_finger_state& finger,
                                                   const JointVector& q_rad, haptex_vec2 g_W_m_s2) {
  const FingerPoints_W pts = joint_positions_W(finger, q_rad);
  const std::array<haptex_vec2, 3> com = link_coms_W(finger, q_rad);
  JointVector tau{};
  for (int j = 0; j < kJoints; ++j) {
    for (int i = j; i < kJoints; ++i) {
      // column j of the COM Jacobian of link i: (−(y_Ci − y_Jj), x_Ci − x_Jj)
      const double jx = -(com[i].y - pts.p_WJ[j].y);
      const double jy = com[i].x - pts.p_WJ[j].x;
      tau[j] -= finger.link_mass_kg[i] * (jx * g_W_m_s2.x + jy * g_W_m_s2.y);
    }
  }
  return tau;
}
inline JointVector gravity_compensation_torques_Nm(const haptex_finger_state& finger, haptex_vec2 g_W_m_s2) {
  return gravity_compensation_torques_Nm(finger, joint_positions_rad(finger), g_W_m_s2);
}

// Workspace margin (rad): min over joints of the distance to the nearer joint limit. Negative
// when a joint is outside its range.
inline double workspace_margin_rad(const haptex_finger_state& finger, const JointVector& q_rad) {
  double margin = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kJoints; ++j)
    margin = std::min({margin, q_rad[j] - finger.q_min_rad[j], finger.q_max_rad[j] - q_rad[j]});
  return margin;
}
inline double workspace_margin_rad(const haptex_finger_state& finger) {
  return workspace_margin_rad(finger, joint_positions_rad(finger));
}

}  // namespace haptex::kinematics

#endif  // HAPTEX_FINGER_KINEMATICS_HPP
