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

#include <algorithm>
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
      const double th = std::atan2(-n.y, -n.x);  // the pad lies tangent to the surface
      out.X_WT_des = {p.x + task.pad_offset_m * std::sin(th), p.y - task.pad_offset_m * std::cos(th), th};
    }
    out.press_N = task.normal_force_N;
  } else {  // holding (phases 2/3), or terminated: stay where the phase found the tip
    out.X_WT_des = T0;
    out.press_N = task.hold_force_N;
  }
  return out;
}

// The object's rotation since the phase latch as the fingertips' motion tells it, assuming the
// planned pure rolling with the tips' orientation kept (the inverse of tip_target's phase 1):
// a flat pad moved along the surface tangent by d means Δθ = d / R; a round tip's arc centre that
// orbited the centre by Δφ means Δθ = Δφ (R + r) / R. Averaged over the touching fingertips,
// measured relative to the model centre's motion. Rates likewise from the tip twists V[f].
struct RollingTurn {
  double dtheta_rad = 0.0;
  double omega_rad_s = 0.0;
  int fingers_used = 0;
};
inline RollingTurn rolling_turn_since_latch(const haptex_world_view& view, const PhaseLatch& latch,
                                            const haptex_task& task, const double V[][3]) {
  RollingTurn out;
  const haptex_vec2 c{task.object.X_WO.x_m, task.object.X_WO.y_m};
  const double R = task.object.radius_m;
  const haptex_vec2 v_c{task.object.V_WO.vx_m_s, task.object.V_WO.vy_m_s};
  double sum = 0.0, sum_rate = 0.0;
  int n = 0;
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
    if (!task.tip_in_contact[f] || R <= 0) continue;
    const haptex_finger_state& finger = view.fingers[f];
    const haptex_pose2 T = kin::tip_pose_W(finger), T0 = latch.X_WT0[f];
    const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0;
    const double r = finger.tip_radius_m;
    if (round) {
      const double a0x = T0.x_m - r * std::cos(T0.theta_rad) - latch.c0_W.x, a0y = T0.y_m - r * std::sin(T0.theta_rad) - latch.c0_W.y;
      const double ax = T.x_m - r * std::cos(T.theta_rad) - c.x, ay = T.y_m - r * std::sin(T.theta_rad) - c.y;
      const double dphi = std::remainder(std::atan2(ay, ax) - std::atan2(a0y, a0x), 2.0 * 3.14159265358979323846);
      sum += dphi * (R + r) / R;
      // arc-centre velocity relative to the centre, about the centre
      const double vax = V[f][0] + r * std::sin(T.theta_rad) * V[f][2] - v_c.x;
      const double vay = V[f][1] - r * std::cos(T.theta_rad) * V[f][2] - v_c.y;
      const double rho2 = ax * ax + ay * ay;
      if (rho2 > 1e-12) sum_rate += (ax * vay - ay * vax) / rho2 * (R + r) / R;
    } else {
      const double phi = std::atan2(T0.y_m - latch.c0_W.y, T0.x_m - latch.c0_W.x);
      const double tx = -std::sin(phi), ty = std::cos(phi);
      const double dx = (T.x_m - T0.x_m) - (c.x - latch.c0_W.x), dy = (T.y_m - T0.y_m) - (c.y - latch.c0_W.y);
      sum += (dx * tx + dy * ty) / R;
      sum_rate += ((V[f][0] - v_c.x) * tx + (V[f][1] - v_c.y) * ty) / R;
    }
    ++n;
  }
  if (n > 0) {
    out.dtheta_rad = sum / n;
    out.omega_rad_s = sum_rate / n;
  }
  out.fingers_used = n;
  return out;
}

// Whether contact c is between the object and finger f's distal link (its pad).
inline bool is_pad_contact(const haptex_contact& c, int f) {
  const haptex_body_ref* other = c.body_a.kind == HAPTEX_BODY_OBJECT   ? &c.body_b
                                 : c.body_b.kind == HAPTEX_BODY_OBJECT ? &c.body_a
                                                                       : nullptr;
  return other && other->kind == HAPTEX_BODY_FINGER_LINK && other->finger == f &&
         other->link == HAPTEX_JOINTS_PER_FINGER - 1;
}

// The normal force the object presses on finger f's distal link with (force sensing), summed over
// the tick's contacts.
inline double measured_tip_normal_N(const haptex_world_view& view, int f) {
  double sum = 0.0;
  for (int i = 0; i < view.num_contacts; ++i)
    if (is_pad_contact(view.contacts[i], f)) sum += view.contacts[i].normal_force_N;
  return sum;
}

// Largest angle between the normals of finger f's loaded pad contacts with the object (0 for
// fewer than two): a pad that also touches a feature beside its contact sees two directions.
inline double pad_contact_normal_spread_rad(const haptex_world_view& view, int f) {
  double min_cos = 1.0;
  for (int i = 0; i < view.num_contacts; ++i) {
    const haptex_contact& a = view.contacts[i];
    if (!is_pad_contact(a, f) || a.normal_force_N <= 0.0) continue;
    for (int j = i + 1; j < view.num_contacts; ++j) {
      const haptex_contact& b = view.contacts[j];
      if (!is_pad_contact(b, f) || b.normal_force_N <= 0.0) continue;
      // n_W points from body b into body a, so orient both as seen from the object
      const double sa = a.body_a.kind == HAPTEX_BODY_OBJECT ? 1.0 : -1.0;
      const double sb = b.body_a.kind == HAPTEX_BODY_OBJECT ? 1.0 : -1.0;
      min_cos = std::min(min_cos, sa * sb * (a.n_W.x * b.n_W.x + a.n_W.y * b.n_W.y));
    }
  }
  return std::acos(std::clamp(min_cos, -1.0, 1.0));
}

// The normal force between the object and the palm (the palm's own force sensing), summed.
inline double measured_palm_normal_N(const haptex_world_view& view) {
  double sum = 0.0;
  for (int i = 0; i < view.num_contacts; ++i) {
    const haptex_contact& c = view.contacts[i];
    if ((c.body_a.kind == HAPTEX_BODY_OBJECT && c.body_b.kind == HAPTEX_BODY_PALM) ||
        (c.body_b.kind == HAPTEX_BODY_OBJECT && c.body_a.kind == HAPTEX_BODY_PALM))
      sum += c.normal_force_N;
  }
  return sum;
}

// A planar wrench on the object: force in W and torque about the reference point (its centre).
struct PlanarWrench {
  haptex_vec2 f_W_N{};
  double tau_Nm = 0.0;
};

struct TwoContactForces {
  haptex_vec2 f_W_N[2]{};   // force each fingertip applies to the object at its contact
  double squeeze_N = 0.0;   // internal force along the line between the contacts
  bool inside_cones = true; // both forces inside the requested cone fraction
};

// Phase 1's force distribution: contact forces f_1, f_2 at p_1, p_2 (inward normals n_in) that
// apply the object wrench w about c. The grasp matrix G (3×4: [I I; r_1× r_2×]) has the
// minimum-norm solution Gᵀ(GGᵀ)⁻¹w; its null space is the squeeze s along u = (p_2 − p_1)/|·|
// (f_1 += s u, f_2 −= s u). s is the smallest value ≥ min_squeeze_N that puts both forces inside
// the cone |f_t| ≤ mu_use f_n (each cone condition is linear in s), capped at max_squeeze_N.
inline TwoContactForces distribute_two_contact_wrench(haptex_vec2 c, const PlanarWrench& w,
                                                      const haptex_vec2 p[2], const haptex_vec2 n_in[2],
                                                      double min_squeeze_N, double mu_use,
                                                      double max_squeeze_N) {
  TwoContactForces out;
  const double r1x = p[0].x - c.x, r1y = p[0].y - c.y, r2x = p[1].x - c.x, r2y = p[1].y - c.y;
  // G rows: [1 0 1 0], [0 1 0 1], [-r1y r1x -r2y r2x]
  const double G[3][4] = {{1, 0, 1, 0}, {0, 1, 0, 1}, {-r1y, r1x, -r2y, r2x}};
  double A[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      A[i][j] = 0;
      for (int k = 0; k < 4; ++k) A[i][j] += G[i][k] * G[j][k];
    }
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                     A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  double g[4] = {0.5 * w.f_W_N.x, 0.5 * w.f_W_N.y, 0.5 * w.f_W_N.x, 0.5 * w.f_W_N.y};
  if (std::abs(det) > 1e-18) {  // (contacts at one point: share the force, no torque)
    const double b[3] = {w.f_W_N.x, w.f_W_N.y, w.tau_Nm};
    double inv[3][3];
    inv[0][0] = (A[1][1] * A[2][2] - A[1][2] * A[2][1]) / det;
    inv[0][1] = (A[0][2] * A[2][1] - A[0][1] * A[2][2]) / det;
    inv[0][2] = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) / det;
    inv[1][0] = (A[1][2] * A[2][0] - A[1][0] * A[2][2]) / det;
    inv[1][1] = (A[0][0] * A[2][2] - A[0][2] * A[2][0]) / det;
    inv[1][2] = (A[0][2] * A[1][0] - A[0][0] * A[1][2]) / det;
    inv[2][0] = (A[1][0] * A[2][1] - A[1][1] * A[2][0]) / det;
    inv[2][1] = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) / det;
    inv[2][2] = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) / det;
    double y[3];
    for (int i = 0; i < 3; ++i) y[i] = inv[i][0] * b[0] + inv[i][1] * b[1] + inv[i][2] * b[2];
    for (int k = 0; k < 4; ++k) g[k] = G[0][k] * y[0] + G[1][k] * y[1] + G[2][k] * y[2];
  }
  double ux = p[1].x - p[0].x, uy = p[1].y - p[0].y;
  const double d = std::hypot(ux, uy);
  if (d > 1e-9) {
    ux /= d;
    uy /= d;
  } else {
    ux = n_in[0].x;
    uy = n_in[0].y;
  }
  double s = min_squeeze_N;
  bool feasible = true;
  for (int i = 0; i < 2; ++i) {
    const double sigma = i == 0 ? 1.0 : -1.0;
    const double nx = n_in[i].x, ny = n_in[i].y, tx = -ny, ty = nx;
    const double gx = g[2 * i], gy = g[2 * i + 1];
    const double a = gx * nx + gy * ny, bn = sigma * (ux * nx + uy * ny);
    const double ct = gx * tx + gy * ty, dt = sigma * (ux * tx + uy * ty);
    // f_n = a + bn s, f_t = ct + dt s; need f_t ≤ mu f_n and −f_t ≤ mu f_n
    const double k1 = mu_use * bn - dt, r1 = ct - mu_use * a;
    const double k2 = mu_use * bn + dt, r2 = -ct - mu_use * a;
    if (k1 > 1e-12) s = std::max(s, r1 / k1); else if (r1 > 0) feasible = false;
    if (k2 > 1e-12) s = std::max(s, r2 / k2); else if (r2 > 0) feasible = false;
  }
  if (s > max_squeeze_N) {
    s = max_squeeze_N;
    feasible = false;
  }
  out.squeeze_N = s;
  out.inside_cones = feasible;
  out.f_W_N[0] = {g[0] + s * ux, g[1] + s * uy};
  out.f_W_N[1] = {g[2] - s * ux, g[3] - s * uy};
  return out;
}

}  // namespace haptex::exploration

#endif  // HAPTEX_EXPLORATION_TASK_HPP
