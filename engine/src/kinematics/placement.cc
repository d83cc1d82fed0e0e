// Fingertip placement on a contour by IK within the joint limits (placement.h).
#include "kinematics/placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace haptex {

namespace {

double joint_margin_rad(const haptex_finger_state& f, const std::array<double, 3>& q) {
  double m = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 3; ++j) m = std::min({m, q[j] - f.q_min_rad[j], f.q_max_rad[j] - q[j]});
  return m;
}

}  // namespace

haptex_finger_state finger_state_at_mid_range(const FingerConfig& fc) {
  haptex_finger_state s{};
  s.X_WB = {fc.base_W.x_m, fc.base_W.y_m, fc.base_W.theta_rad};
  for (int j = 0; j < 3; ++j) {
    s.link_length_m[j] = fc.link_lengths_m[j];
    s.link_mass_kg[j] = fc.link_masses_kg[j];
    s.link_com_m[j] = 0.5 * fc.link_lengths_m[j];
    s.q_min_rad[j] = deg_to_rad(fc.joint_min_deg[j]);
    s.q_max_rad[j] = deg_to_rad(fc.joint_max_deg[j]);
    s.q_rad[j] = 0.5 * (s.q_min_rad[j] + s.q_max_rad[j]);
  }
  s.tip_shape = fc.tip.shape == TipShape::round ? HAPTEX_TIP_ROUND : HAPTEX_TIP_FLAT;
  s.tip_radius_m = fc.tip.shape == TipShape::round ? fc.tip.radius_m : 0.0;
  s.tip_offset_m = fc.tip.thickness_m;
  s.tip_half_width_m = fc.tip.half_width_m;
  return s;
}

TipPlacement place_tip_on_contour(const haptex_finger_state& finger, const std::vector<Vec2>& points_W,
                                  const std::vector<Vec2>& normals_W, const TipPlacementOptions& options) {
  if (points_W.empty() || points_W.size() != normals_W.size())
    throw std::invalid_argument("place_tip_on_contour: points and normals must be non-empty and of equal length");
  const double pn = std::hypot(options.preferred_normal_W.x, options.preferred_normal_W.y);
  if (!(pn > 0.0)) throw std::invalid_argument("place_tip_on_contour: preferred_normal_W must be non-zero");
  if (!(options.max_normal_deviation_deg > 0.0 && options.max_normal_deviation_deg <= 180.0))
    throw std::invalid_argument("place_tip_on_contour: max_normal_deviation_deg must be in (0, 180]");
  if (!(options.preload_m >= 0.0 && options.preload_m <= 0.01))
    throw std::invalid_argument("place_tip_on_contour: preload_m must be in [0, 0.01]");
  if (!(options.min_joint_margin_deg >= 0.0 && options.min_joint_margin_deg <= 90.0))
    throw std::invalid_argument("place_tip_on_contour: min_joint_margin_deg must be in [0, 90]");

  const Vec2 pref{options.preferred_normal_W.x / pn, options.preferred_normal_W.y / pn};
  TipIkOptions ik_options = options.ik;
  ik_options.match_angle = true;
  const double min_margin_rad = deg_to_rad(options.min_joint_margin_deg);

  TipPlacement best;
  bool best_comfortable = false;
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    const Vec2 n = normals_W[i];
    const double nn = std::hypot(n.x, n.y);
    if (!(nn > 0.0)) continue;
    const double deviation_deg =
        rad_to_deg(std::acos(std::clamp((n.x * pref.x + n.y * pref.y) / nn, -1.0, 1.0)));
    if (deviation_deg > options.max_normal_deviation_deg) continue;
    ++best.candidates;
    const Vec2 u{n.x / nn, n.y / nn};
    const haptex_pose2 target{points_W[i].x - options.preload_m * u.x, points_W[i].y - options.preload_m * u.y,
                              std::atan2(-u.y, -u.x)};
    // from the finger's own angles (the caller's seed, e.g. mid-range): the same branch of the
    // IK for every sample, so neighbouring samples get neighbouring solutions
    const TipIkResult r = solve_tip_ik(finger, target, ik_options);
    if (!r.reached) continue;
    const double margin = joint_margin_rad(finger, r.q_rad);
    const bool comfortable = margin >= min_margin_rad;
    bool better = false;
    if (!best.found) better = true;
    else if (comfortable != best_comfortable) better = comfortable;
    else if (comfortable) better = deviation_deg < best.normal_deviation_deg;
    else better = rad_to_deg(margin) > best.joint_margin_deg;
    if (!better) continue;
    best.found = true;
    best_comfortable = comfortable;
    best.contour_index = i;
    best.contact_W = points_W[i];
    best.normal_W = u;
    best.normal_deviation_deg = deviation_deg;
    best.joint_margin_deg = rad_to_deg(margin);
    best.ik = r;
  }
  return best;
}

}  // namespace haptex
