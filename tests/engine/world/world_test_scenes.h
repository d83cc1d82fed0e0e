// Small scene builders and independent reference computations for the world tests. Nothing here
// uses Bullet: the references (planar forward kinematics, force sums) are written from the
// conventions in plugin_abi.h so that the tests check the world against them.
#pragma once

#include "core/scene.h"

#include <haptex/plugin_abi.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace haptex::test {

// "1.234e-05": for RecordProperty, which the test XML keeps.
inline std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

inline haptex_commands zero_commands() {
  haptex_commands c{};
  return c;
}

// The default hand and object, with both finger bases moved far out (x = ±0.25 m, pointing up)
// so no finger can touch the palm region or an object near x = 0.
inline SceneConfig scene_with_fingers_away() {
  SceneConfig s;
  s.hand.left.base_W = Pose2{-0.25, 0.0, deg_to_rad(90.0)};
  s.hand.right.base_W = Pose2{0.25, 0.0, deg_to_rad(90.0)};
  return s;
}

// Planar forward kinematics (plugin_abi.h): link i points along phi_i = theta_B + q_0 + ... + q_i;
// joint i at the start of link i. Returns the point `along_m` along link `link` from its joint.
inline haptex_vec2 fk_point(const haptex_finger_state& f, int link, double along_m) {
  double x = f.X_WB.x_m, y = f.X_WB.y_m, phi = f.X_WB.theta_rad;
  for (int i = 0; i < link; ++i) {
    phi += f.q_rad[i];
    x += f.link_length_m[i] * std::cos(phi);
    y += f.link_length_m[i] * std::sin(phi);
  }
  phi += f.q_rad[link];
  return {x + along_m * std::cos(phi), y + along_m * std::sin(phi)};
}

inline double fk_angle(const haptex_finger_state& f, int link) {
  double phi = f.X_WB.theta_rad;
  for (int i = 0; i <= link; ++i) phi += f.q_rad[i];
  return phi;
}

// Joint positions of a finger (joint i at index i) from the planar FK.
inline haptex_vec2 joint_W(const haptex_finger_state& f, int joint) { return fk_point(f, joint, 0.0); }

// Joint torques tau = J^T F that make the finger push with force F_W (world frame) at point p_W
// of its distal link: tau_i = ((p - p_i) x F)_z.
inline void jacobian_transpose(const haptex_finger_state& f, haptex_vec2 p_W, haptex_vec2 F_W,
                               double* tau) {
  for (int i = 0; i < HAPTEX_JOINTS_PER_FINGER; ++i) {
    const haptex_vec2 pi = joint_W(f, i);
    tau[i] = (p_W.x - pi.x) * F_W.y - (p_W.y - pi.y) * F_W.x;
  }
}

// Joint torques that cancel gravity g_W on the links (point masses at the link COMs):
// tau_i = -sum_{k >= i} ((c_k - p_i) x m_k g)_z.
inline void gravity_compensation(const haptex_finger_state& f, haptex_vec2 g_W, double* tau) {
  for (int i = 0; i < HAPTEX_JOINTS_PER_FINGER; ++i) {
    const haptex_vec2 pi = joint_W(f, i);
    tau[i] = 0.0;
    for (int k = i; k < HAPTEX_JOINTS_PER_FINGER; ++k) {
      const haptex_vec2 ck = fk_point(f, k, f.link_com_m[k]);
      const double m = f.link_mass_kg[k];
      tau[i] -= (ck.x - pi.x) * m * g_W.y - (ck.y - pi.y) * m * g_W.x;
    }
  }
}

// A grasp controller for tests: gravity compensation plus J^T of a squeeze force of `squeeze_N`
// at each tip, pointing from the tip toward the object's centre, plus joint damping `d`.
inline haptex_commands squeeze_commands(const haptex_world_view& v, double squeeze_N, double d) {
  haptex_commands c{};
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
    const haptex_finger_state& s = v.fingers[f];
    const haptex_vec2 tip{s.X_WT.x_m, s.X_WT.y_m};
    const double dx = v.X_WO.x_m - tip.x, dy = v.X_WO.y_m - tip.y;
    const double len = std::hypot(dx, dy);
    const haptex_vec2 F{squeeze_N * dx / len, squeeze_N * dy / len};
    double t_jt[HAPTEX_JOINTS_PER_FINGER], t_g[HAPTEX_JOINTS_PER_FINGER];
    jacobian_transpose(s, tip, F, t_jt);
    gravity_compensation(s, v.gravity_W_m_s2, t_g);
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
      c.joint_torque_Nm[f][j] = t_jt[j] + t_g[j] - d * s.qd_rad_s[j];
    }
  }
  return c;
}

inline bool is_object(const haptex_body_ref& r) { return r.kind == HAPTEX_BODY_OBJECT; }

// Force of one contact on body_a (plugin_abi.h): Fn * n + Ft * t, t = (-n.y, n.x).
inline haptex_vec2 force_on_a(const haptex_contact& c) {
  return {c.normal_force_N * c.n_W.x - c.tangential_force_N * c.n_W.y,
          c.normal_force_N * c.n_W.y + c.tangential_force_N * c.n_W.x};
}

// Sum of all contact forces acting on the object.
inline haptex_vec2 contact_force_on_object(const haptex_world_view& v) {
  haptex_vec2 sum{0.0, 0.0};
  for (int i = 0; i < v.num_contacts; ++i) {
    const haptex_contact& c = v.contacts[i];
    const haptex_vec2 f = force_on_a(c);
    if (is_object(c.body_a)) {
      sum.x += f.x;
      sum.y += f.y;
    }
    if (is_object(c.body_b)) {
      sum.x -= f.x;
      sum.y -= f.y;
    }
  }
  return sum;
}

}  // namespace haptex::test
