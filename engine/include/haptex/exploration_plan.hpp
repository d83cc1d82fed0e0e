// Header-only planning helpers for the exploration planners (standard library only): exact
// inverse kinematics of the planar 3-link finger for a tip pose, the pure-rolling tip pose of
// phase 1, the contact placement of phases 2/3, and the phase plans that the planner plugins
// share (they differ only in the fingertip-orientation rule).
#ifndef HAPTEX_EXPLORATION_PLAN_HPP
#define HAPTEX_EXPLORATION_PLAN_HPP

#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin_abi.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace haptex::exploration {

namespace kin = haptex::kinematics;
inline constexpr double kPlanPi = 3.14159265358979323846;

struct IkSolution {
  bool ok = false;
  kin::JointVector q_rad{};
  double margin_rad = -1e9;  // workspace margin (min distance to a joint limit); < 0 outside
};

// Exact IK for the tip pose X_WT: joint 2 sits (link 2 + tip offset) behind the tip along its
// angle; joints 0 and 1 reach it as a two-link arm (both elbow solutions tried, the one with the
// larger workspace margin kept). ok = reachable and inside the limits.
inline IkSolution solve_tip_pose(const haptex_finger_state& finger, const haptex_pose2& X_WT) {
  IkSolution best;
  const double l0 = finger.link_length_m[0], l1 = finger.link_length_m[1];
  const double l2 = finger.link_length_m[2] + finger.tip_offset_m;
  const double wx = X_WT.x_m - l2 * std::cos(X_WT.theta_rad) - finger.X_WB.x_m;
  const double wy = X_WT.y_m - l2 * std::sin(X_WT.theta_rad) - finger.X_WB.y_m;
  const double d2 = wx * wx + wy * wy;
  const double c1 = (d2 - l0 * l0 - l1 * l1) / (2 * l0 * l1);
  if (c1 < -1.0 || c1 > 1.0) return best;
  for (const double s : {1.0, -1.0}) {
    const double q1 = s * std::acos(c1);
    const double a0 = std::atan2(wy, wx) - std::atan2(l1 * std::sin(q1), l0 + l1 * std::cos(q1));
    kin::JointVector q{std::remainder(a0 - finger.X_WB.theta_rad, 2 * kPlanPi), q1, 0.0};
    q[2] = std::remainder(X_WT.theta_rad - finger.X_WB.theta_rad - q[0] - q[1], 2 * kPlanPi);
    const double margin = kin::workspace_margin_rad(finger, q);
    if (margin > best.margin_rad) {
      best.q_rad = q;
      best.margin_rad = margin;
      best.ok = margin >= 0.0;
    }
  }
  return best;
}

inline haptex_vec2 unit_vec(double a) { return {std::cos(a), std::sin(a)}; }

// Phase 1, pure rolling with the tip orientation kept: the tip pose after the object (centre c,
// radius R) turned by dtheta from the start pose T0 (see exploration_task.hpp).
inline haptex_pose2 rolling_tip_pose(const haptex_finger_state& finger, const haptex_pose2& T0,
                                     haptex_vec2 c, double R, double dtheta) {
  const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0;
  const double r = finger.tip_radius_m;
  if (round) {
    const double ax = T0.x_m - r * std::cos(T0.theta_rad), ay = T0.y_m - r * std::sin(T0.theta_rad);
    const double rho = std::hypot(ax - c.x, ay - c.y);
    const double phi = std::atan2(ay - c.y, ax - c.x) + dtheta * R / (R + r);
    return {c.x + rho * std::cos(phi) + r * std::cos(T0.theta_rad),
            c.y + rho * std::sin(phi) + r * std::sin(T0.theta_rad), T0.theta_rad};
  }
  const double phi = std::atan2(T0.y_m - c.y, T0.x_m - c.x);
  return {T0.x_m - R * dtheta * std::sin(phi), T0.y_m + R * dtheta * std::cos(phi), T0.theta_rad};
}

// Where on its pad a tip at X_WT touches the surface point p_W: the offset along the pad's y axis
// as a fraction of the half width (a round pad: the arc angle toward p_W over the arc's half angle).
inline double pad_fraction_at(const haptex_finger_state& finger, const haptex_pose2& X_WT, haptex_vec2 p_W) {
  const double yx = -std::sin(X_WT.theta_rad), yy = std::cos(X_WT.theta_rad);
  if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0) {
    const double r = finger.tip_radius_m;
    const double ax = X_WT.x_m - r * std::cos(X_WT.theta_rad), ay = X_WT.y_m - r * std::sin(X_WT.theta_rad);
    const double dx = p_W.x - ax, dy = p_W.y - ay, d = std::hypot(dx, dy);
    if (d < 1e-12) return 0.0;
    const double along = std::asin(std::clamp((dx * yx + dy * yy) / d, -1.0, 1.0));
    const double edge = std::asin(std::min(1.0, finger.tip_half_width_m / r));
    return along / edge;
  }
  return ((p_W.x - X_WT.x_m) * yx + (p_W.y - X_WT.y_m) * yy) / finger.tip_half_width_m;
}

// Where on its pad a tip at X_WT touches the model (centre c, radius R): the offset along the
// pad's y axis as a fraction of the pad's half width (|x| > 1 is off the pad). A round pad touches
// a circle toward its centre, a flat one at the foot of the perpendicular from it.
inline double pad_fraction(const haptex_finger_state& finger, const haptex_pose2& X_WT, haptex_vec2 c,
                           double R) {
  (void)R;
  return pad_fraction_at(finger, X_WT, c);
}

// Phases 2/3: the tip pose that touches the model at contact angle phi_W (world) with tip angle
// theta (a flat pad's angle is fixed by the surface: phi_W + π).
inline haptex_pose2 contact_tip_pose(const haptex_finger_state& finger, haptex_vec2 c, double R,
                                     double phi_W, double theta) {
  const haptex_vec2 n = unit_vec(phi_W);
  const haptex_vec2 p{c.x + R * n.x, c.y + R * n.y};
  if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0) {
    const double r = finger.tip_radius_m;
    return {p.x + r * n.x + r * std::cos(theta), p.y + r * n.y + r * std::sin(theta), theta};
  }
  return {p.x, p.y, phi_W + kPlanPi};
}

// The model's surface where the ray from its centre at angle_O (object frame) leaves it: the
// point and the outward unit normal, in W. A circle of radius_m, a box of box_half_extents_m
// (the face the ray leaves through gives the normal), or an ellipse of those semi-axes.
struct ModelSurfacePoint {
  haptex_vec2 p_W{};
  haptex_vec2 n_W{};
};
inline bool has_extents(const haptex_object_estimate& o) {
  return o.box_half_extents_m.x > 0 && o.box_half_extents_m.y > 0;
}
inline bool is_box(const haptex_object_estimate& o) { return has_extents(o) && o.model_shape != HAPTEX_MODEL_ELLIPSE; }
inline bool is_ellipse(const haptex_object_estimate& o) { return has_extents(o) && o.model_shape == HAPTEX_MODEL_ELLIPSE; }
inline ModelSurfacePoint model_surface_at(const haptex_object_estimate& o, double angle_O) {
  const double th = o.X_WO.theta_rad;
  ModelSurfacePoint s;
  if (!has_extents(o)) {
    s.n_W = unit_vec(angle_O + th);
    s.p_W = {o.X_WO.x_m + o.radius_m * s.n_W.x, o.X_WO.y_m + o.radius_m * s.n_W.y};
    return s;
  }
  const double hx = o.box_half_extents_m.x, hy = o.box_half_extents_m.y;
  const double dx = std::cos(angle_O), dy = std::sin(angle_O);
  if (is_ellipse(o)) {  // t (dx, dy) on (x/a)^2 + (y/b)^2 = 1; the normal along (x/a^2, y/b^2)
    const double t = 1.0 / std::sqrt(dx * dx / (hx * hx) + dy * dy / (hy * hy));
    const double px = t * dx, py = t * dy;
    const double gx = px / (hx * hx), gy = py / (hy * hy), g = std::hypot(gx, gy);
    const double cs = std::cos(th), sn = std::sin(th);
    s.p_W = {o.X_WO.x_m + cs * px - sn * py, o.X_WO.y_m + sn * px + cs * py};
    s.n_W = {(cs * gx - sn * gy) / g, (sn * gx + cs * gy) / g};
    return s;
  }
  const double tx = std::abs(dx) > 1e-12 ? hx / std::abs(dx) : 1e300;
  const double ty = std::abs(dy) > 1e-12 ? hy / std::abs(dy) : 1e300;
  const double t = std::min(tx, ty);
  const double px = t * dx, py = t * dy;
  const double nx = tx <= ty ? std::copysign(1.0, dx) : 0.0, ny = tx <= ty ? 0.0 : std::copysign(1.0, dy);
  const double cs = std::cos(th), sn = std::sin(th);
  s.p_W = {o.X_WO.x_m + cs * px - sn * py, o.X_WO.y_m + sn * px + cs * py};
  s.n_W = {cs * nx - sn * ny, sn * nx + cs * ny};
  return s;
}

// The tip pose that touches the model surface point s with tip angle theta (a flat pad lies on
// the surface: its angle is fixed by the normal).
inline haptex_pose2 surface_tip_pose(const haptex_finger_state& finger, const ModelSurfacePoint& s, double theta) {
  if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0) {
    const double r = finger.tip_radius_m;
    return {s.p_W.x + r * s.n_W.x + r * std::cos(theta), s.p_W.y + r * s.n_W.y + r * std::sin(theta), theta};
  }
  return {s.p_W.x, s.p_W.y, std::atan2(s.n_W.y, s.n_W.x) + kPlanPi};
}

// Two-contact Nguyen margin on the model (both normals through the centre): contacts at world
// angles a and b on a circle: margin = atan μ − (π − Δ)/2, Δ the central angle between them.
inline double circle_two_contact_margin(double a, double b, double mu) {
  const double delta = std::abs(std::remainder(a - b, 2 * kPlanPi));
  return std::atan(mu) - (kPlanPi - delta) / 2;
}

inline constexpr double kPlanMinMargin_rad = 2.0 * kPlanPi / 180.0;  // keep this far from limits

// Phase 1: rotate as far as the workspace and the pure-rolling contacts allow, up to the maximum.
inline void plan_phase1(const haptex_planner_input& in, double rate_rad_s, haptex_planner_output& out) {
  const double sign = in.direction == 0 ? -1.0 : 1.0;
  const haptex_vec2 c{in.object.X_WO.x_m, in.object.X_WO.y_m};
  const double R = in.object.radius_m;
  const double step = 1.0 * kPlanPi / 180.0;
  double best = 0.0;
  for (double a = step; a <= in.max_object_rotation_rad + 1e-12; a += step) {
    bool ok = true;
    for (int f = 0; f < HAPTEX_NUM_FINGERS && ok; ++f) {
      const haptex_finger_state& finger = in.view->fingers[f];
      if (in.palm_pivot_valid) {  // a box pivoting on the palm carries the tips round the corner
        const haptex_pose2 T0 = kin::tip_pose_W(finger);
        const double cs = std::cos(sign * a), sn = std::sin(sign * a);
        const double rx = T0.x_m - in.p_W_palm_pivot.x, ry = T0.y_m - in.p_W_palm_pivot.y;
        const haptex_pose2 T{in.p_W_palm_pivot.x + cs * rx - sn * ry, in.p_W_palm_pivot.y + sn * rx + cs * ry,
                             T0.theta_rad + sign * a};
        const IkSolution ik = solve_tip_pose(finger, T);
        ok = ik.ok && ik.margin_rad >= kPlanMinMargin_rad;
        continue;
      }
      const haptex_pose2 T = rolling_tip_pose(finger, kin::tip_pose_W(finger), c, R, sign * a);
      const IkSolution ik = solve_tip_pose(finger, T);
      // the contact rolls along the pad: keep it inside the pad (the model centre stays put)
      ok = ik.ok && ik.margin_rad >= kPlanMinMargin_rad && std::abs(pad_fraction(finger, T, c, R)) <= 0.8;
    }
    if (!ok) break;
    best = a;
  }
  out.object_rotation_rad = sign * std::max(best, step);  // at least a step: the physics decides
  out.object_rotation_rate_rad_s = sign * rate_rad_s;
}

// Phases 2/3: move the contact from the start toward the goal angle as far as the finger can
// follow with the orientation rule `theta_at(s, phi_W)` (s ∈ [0, 1] along the path).
inline void plan_moving(const haptex_planner_input& in, double speed_m_s,
                        const std::function<double(double s, double phi_W)>& theta_at,
                        haptex_planner_output& out) {
  const int f = in.moving_finger;
  const haptex_finger_state& finger = in.view->fingers[f];
  const haptex_vec2 c{in.object.X_WO.x_m, in.object.X_WO.y_m};
  const double R = in.object.radius_m;
  const double th0 = in.object.X_WO.theta_rad;
  const double a0 = in.start_contact_angle_O_rad, a1 = in.goal_contact_angle_O_rad;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(a1 - a0) / (kPlanPi / 180.0))));
  double best = a0;
  for (int i = 1; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    const double a = a0 + s * (a1 - a0);
    bool ok;
    if (has_extents(in.object)) {  // on the box's faces, round its corners; round the ellipse
      const ModelSurfacePoint sp = model_surface_at(in.object, a);
      const haptex_pose2 T = surface_tip_pose(finger, sp, theta_at(s, a + th0));
      const IkSolution ik = solve_tip_pose(finger, T);
      ok = ik.ok && ik.margin_rad >= kPlanMinMargin_rad && std::abs(pad_fraction_at(finger, T, sp.p_W)) <= 0.9;
    } else {
      const haptex_pose2 T = contact_tip_pose(finger, c, R, a + th0, theta_at(s, a + th0));
      const IkSolution ik = solve_tip_pose(finger, T);
      ok = ik.ok && ik.margin_rad >= kPlanMinMargin_rad && std::abs(pad_fraction(finger, T, c, R)) <= 0.9;
    }
    if (!ok) break;
    best = a;
  }
  // at least a small step toward the goal: the measured workspace limit ends the phase (a goal
  // at the start angle still moves the tip: it re-centres the pad on the contact)
  if (best == a0 && a1 != a0) best = a0 + (a1 > a0 ? 1.0 : -1.0) * (kPlanPi / 90.0);
  out.final_contact_angle_O_rad = best;
  out.tip_theta_start_W_rad = kin::tip_pose_W(finger).theta_rad;
  const double sf = a1 != a0 ? (best - a0) / (a1 - a0) : 1.0;
  out.tip_theta_final_W_rad = theta_at(sf, best + th0);
  // a flat pad on a box's face lies flush on it: its angle is the face's, not the rule's
  if (is_box(in.object) && !(finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0))
    out.tip_theta_final_W_rad = surface_tip_pose(finger, model_surface_at(in.object, best), 0.0).theta_rad;
  out.contact_speed_m_s = speed_m_s;
}

}  // namespace haptex::exploration

#endif  // HAPTEX_EXPLORATION_PLAN_HPP
