// The Winkler contact of one fingertip pad with the object, as the physics loaded it: the part
// every skin sensor model shares (the tactile array, the dynamic sensors). Header-only, for
// plugins: it reads the host's world view and shape query (plugin_abi.h) and solves
// haptex/tactile_model.hpp's ArrayModel over the pad.
//
// Per call, for finger f:
//  - the load F_n is the sum of normal_force_N over the view's contacts between the object and the
//    finger's distal link whose point on the link lies on the pad (within kPadTolerance_m of its
//    surface); their points seed the contact search, and their force-weighted mean u (array frame
//    A) is the true contact location;
//  - the gap along the pad's outward normal comes from the host's exact ray query when it has one,
//    else by marching on its signed distance; every answer is checked for NaN;
//  - a solve whose smallest gap is beyond kPadTolerance_m (the pad nowhere near the surface,
//    although Bullet reported a contact within its margins) loads nothing.
// The model then holds the pressure (render(), loaded cells) until the next call.
#ifndef HAPTEX_PAD_CONTACT_HPP
#define HAPTEX_PAD_CONTACT_HPP

#include <haptex/plugin.hpp>
#include <haptex/plugin_abi.h>
#include <haptex/tactile_model.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace haptex::tactile {

// The pad's skin and sub-grid from a plugin's parameters (rows, cols, pitch_m, skin_depth_m,
// winkler_stiffness_Pa_m, subsamples, kernel_radius_m), the part of ArrayConfig every skin
// sensor on the pad declares; the measurement fields keep their defaults.
inline ArrayConfig pad_skin_config(const plugin::Params& p) {
  ArrayConfig c;
  c.rows = static_cast<int>(p.integer("rows"));
  c.cols = static_cast<int>(p.integer("cols"));
  c.pitch_m = p.number("pitch_m");
  c.skin_depth_m = p.number("skin_depth_m");
  c.winkler_stiffness_Pa_m = p.number("winkler_stiffness_Pa_m");
  c.subsamples = static_cast<int>(p.integer("subsamples"));
  c.kernel_radius_m = p.number("kernel_radius_m");
  return c;
}

class PadContact {
 public:
  // Rays longer than this count as missing the object.
  static constexpr double kMaxGap_m = 0.01;
  // A contact loads the pad only if its point on the link lies within this distance of the pad's
  // surface (others are on the distal link's capsule), and a contact is made only if the pad comes
  // this close to the object somewhere (Bullet reports contacts up to its collision margins).
  static constexpr double kPadTolerance_m = 0.001;

  struct Rotation {  // cos and sin of a planar rotation angle
    double c = 1.0, s = 0.0;
  };

  struct Result {
    double normal_force_N = 0.0;  // F_n on the pad (N)
    double true_contact_u_m = kNaN;  // force-weighted contact u in A; NaN without load
    ContactSolution solution;     // status ok: the model holds the pressure
  };

  // `who` names the plugin in error messages. @throws std::invalid_argument for a bad config.
  PadContact(const ArrayConfig& config, double pad_half_depth_m, std::string who)
      : model_(config), rays_(model_.grid_u(), model_.grid_v()), pad_half_depth_m_(pad_half_depth_m),
        who_(std::move(who)) {}

  ArrayModel& model() { return model_; }
  const ArrayModel& model() const { return model_; }

  // Solves finger f's pad contact. R_WO: cos and sin of the object's angle (once per tick for
  // both fingertips). @throws std::runtime_error when the shape query answers NaN.
  Result solve(const haptex_sensor_input& input, Rotation R_WO, int f) {
    const haptex_world_view& view = *input.view;
    const haptex_finger_state& finger = view.fingers[f];
    const Pose2d X_WT{finger.X_WT.x_m, finger.X_WT.y_m, finger.X_WT.theta_rad};
    const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0.0;
    rays_.set_shape(round, finger.tip_radius_m, finger.tip_half_width_m, pad_half_depth_m_);
    // X_OT = X_WO⁻¹ X_WT from the two rotations' cos and sin (no trigonometry of its own)
    const Rotation R_WT{std::cos(X_WT.theta_rad), std::sin(X_WT.theta_rad)};
    const double dx_W = X_WT.x_m - view.X_WO.x_m, dy_W = X_WT.y_m - view.X_WO.y_m;
    const Pose2d X_OT{R_WO.c * dx_W + R_WO.s * dy_W, -R_WO.s * dx_W + R_WO.c * dy_W,
                      X_WT.theta_rad - view.X_WO.theta_rad};
    rays_.set_pose(X_OT, R_WT.c * R_WO.c + R_WT.s * R_WO.s, R_WT.s * R_WO.c - R_WT.c * R_WO.s);
    if (round && (finger.tip_radius_m != arc_radius_m_ || finger.tip_half_width_m != arc_half_width_m_)) {
      // the pad's half arc angle, for on_pad (once per tip shape, not per contact)
      arc_radius_m_ = finger.tip_radius_m;
      arc_half_width_m_ = finger.tip_half_width_m;
      half_arc_rad_ = std::asin(std::min(1.0, finger.tip_half_width_m / finger.tip_radius_m));
    }

    // the normal force this fingertip applied on the object, the contact points on the pad (as
    // search seeds) and their force-weighted mean (the true contact location)
    const double c = R_WT.c, s = R_WT.s;
    double normal_force_N = 0.0, u_weighted = 0.0;  // over the contacts on the pad
    int num_seeds = 0;
    for (int i = 0; i < view.num_contacts && i < HAPTEX_MAX_CONTACTS; ++i) {
      const haptex_contact& k = view.contacts[i];
      const bool a_is_tip = plugin::is_distal_link_of(k.body_a, f) && k.body_b.kind == HAPTEX_BODY_OBJECT;
      const bool b_is_tip = plugin::is_distal_link_of(k.body_b, f) && k.body_a.kind == HAPTEX_BODY_OBJECT;
      if (!a_is_tip && !b_is_tip) continue;
      const haptex_vec2 p_W = a_is_tip ? k.p_W_on_a : k.p_W_on_b;
      const double dx = p_W.x - X_WT.x_m, dy = p_W.y - X_WT.y_m;
      const double x_T = c * dx + s * dy, y_T = -s * dx + c * dy;
      const double u = rays_.u_of_point_T(x_T, y_T);
      if (!on_pad(finger, round, half_arc_rad_, x_T, y_T, u)) continue;
      seeds_[static_cast<size_t>(num_seeds++)] = model_.nearest_cell(u, k.z_W_m);
      normal_force_N += k.normal_force_N;
      u_weighted += k.normal_force_N * u;
    }

    Result r;
    r.normal_force_N = normal_force_N;
    if (!(normal_force_N > 0.0)) {
      model_.clear();
      return r;
    }
    r.true_contact_u_m = u_weighted / normal_force_N;
    const haptex_shape_query& q = input.object_shape;
    // every answer of the host's query is checked (a NaN would steer the search anywhere): a
    // comparison per call
    bool query_nan = false;
    auto sdf = [&q, &query_nan](double x, double y, double z) {
      const double d = q.signed_distance_m(q.context, x, y, z);
      query_nan |= std::isnan(d);
      return d;
    };
    if (q.ray_gap_m != nullptr) {
      // the host's exact ray query: one call per cell instead of marching on the distance
      auto ray_gap = [&q, &query_nan](double px, double py, double pz, double nx, double ny) {
        const double g = q.ray_gap_m(q.context, px, py, pz, nx, ny, kMaxGap_m);
        query_nan |= std::isnan(g);
        return g;
      };
      auto gap = [&](int iu, int iv, double /*cutoff_m*/) { return rays_.gap_by_query_m(ray_gap, iu, iv); };
      r.solution = model_.solve(gap, normal_force_N, seeds_.data(), num_seeds);
    } else {
      auto gap = [&](int iu, int iv, double cutoff_m) { return rays_.gap_m(sdf, iu, iv, kMaxGap_m, cutoff_m); };
      r.solution = model_.solve(gap, normal_force_N, seeds_.data(), num_seeds);
    }
    if (query_nan) {
      model_.clear();
      throw std::runtime_error(who_ + ": the object's shape query returned NaN");
    }
    if (r.solution.status == ContactSolution::Status::ok && r.solution.min_gap_m > kPadTolerance_m) {
      model_.clear();  // the pad is nowhere near the surface: nothing to press on
      r.solution.status = ContactSolution::Status::no_surface;
    }
    return r;
  }

 private:
  // Whether a point (x_T, y_T) of the distal link lies on the pad's surface (within tolerance).
  // half_arc_rad: asin(min(1, half width / radius)) of a round pad.
  // u_m: the point's u on the pad (PadRays::u_of_point_T; for a round pad the arc length R·φ, which
  // the caller needs anyway, so the arc test costs no second atan2).
  static bool on_pad(const haptex_finger_state& finger, bool round, double half_arc_rad, double x_T, double y_T,
                     double u_m) {
    if (!round) return std::abs(x_T) <= kPadTolerance_m && std::abs(y_T) <= finger.tip_half_width_m + kPadTolerance_m;
    const double R = finger.tip_radius_m;
    const double r = std::hypot(x_T + R, y_T);
    return std::abs(r - R) <= kPadTolerance_m && x_T + R > 0.0 && std::abs(u_m) <= R * half_arc_rad + kPadTolerance_m;
  }

  ArrayModel model_;
  PadRays rays_;
  std::array<GridPoint, HAPTEX_MAX_CONTACTS> seeds_{};
  double pad_half_depth_m_ = 0.0;
  std::string who_;
  // round pad: the shape half_arc_rad_ was computed for (NaN: none yet)
  double arc_radius_m_ = kNaN, arc_half_width_m_ = kNaN, half_arc_rad_ = kNaN;
};

}  // namespace haptex::tactile

#endif  // HAPTEX_PAD_CONTACT_HPP
