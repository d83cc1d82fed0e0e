// haptex.sensor.fingertip_force — the strain-gauge fingertip force sensor of each finger
// (Okamura, Turner & Cutkosky 1997 §4.2: "forces can be measured to an accuracy of approximately
// 0.02 N"): the contact force and moment on the distal link, through a first-order low-pass, plus
// Gaussian noise; and intrinsic contact sensing (Bicchi, Salisbury & Brock 1993), the contact
// location on the known tip shape from the measured force and moment. README.md beside this file
// lists the parameters, conventions and channels.
#include <haptex/plugin.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kChannelsPerFinger = 12;

constexpr const char* kChannelNames[HAPTEX_NUM_FINGERS][kChannelsPerFinger] = {
    {"left_force_normal_N", "left_force_normal_true_N", "left_force_tangential_N",
     "left_force_tangential_true_N", "left_force_x_N", "left_force_x_true_N", "left_force_y_N",
     "left_force_y_true_N", "left_moment_Nm", "left_moment_true_Nm", "left_contact_u_m",
     "left_contact_u_true_m"},
    {"right_force_normal_N", "right_force_normal_true_N", "right_force_tangential_N",
     "right_force_tangential_true_N", "right_force_x_N", "right_force_x_true_N", "right_force_y_N",
     "right_force_y_true_N", "right_moment_Nm", "right_moment_true_Nm", "right_contact_u_m",
     "right_contact_u_true_m"}};

using haptex::plugin::is_distal_link_of;

// The tip's known surface in the tip frame T (origin at the pad centre, x the outward normal).
struct TipShape {
  bool round = false;
  double radius_m = 0.0;  // round: the arc's centre is at (−radius_m, 0) in T
};

// Reference point of the moment, in T: the arc centre of a round tip, the pad centre of a flat one.
double reference_x_T(const TipShape& tip) { return tip.round ? -tip.radius_m : 0.0; }

// Intrinsic contact sensing, planar: the contact point is where the line of action of the force f
// (exerted by the tip on the object, in T) with moment m about the reference point meets the tip
// surface. Returns u in the array frame A (arc length from the pad centre on a round tip, y_T on a
// flat one), or NaN when the normal component is below min_normal_N.
//  - flat tip: the pad line x_T = 0; r = (0, u) with r × f = −u f_x = m, so u = −m / f_x;
//  - round tip: r (from the arc centre) = r0 + s f̂ with r0 = m (f_y, −f_x)/|f|² the foot of the
//    line, and |r| = R gives s = ±sqrt(R² − |r0|²); at the contact the force points out of the tip
//    (f·n > 0), so s > 0. If noise puts the line outside the circle (|r0| > R), s = 0: the point of
//    the circle nearest to the line.
double intrinsic_contact_u_m(const TipShape& tip, double f_x, double f_y, double m, double min_normal_N) {
  if (!(f_x > min_normal_N)) return kNaN;
  if (!tip.round) return -m / f_x;
  const double f2 = f_x * f_x + f_y * f_y;
  const double r0x = m * f_y / f2, r0y = -m * f_x / f2;
  const double r02 = r0x * r0x + r0y * r0y;
  const double R = tip.radius_m;
  double rx, ry;
  if (r02 < R * R) {
    const double s = std::sqrt(R * R - r02), fn = std::sqrt(f2);
    rx = r0x + s * f_x / fn;
    ry = r0y + s * f_y / fn;
  } else {
    rx = r0x;
    ry = r0y;
  }
  return R * std::atan2(ry, rx);
}

class FingertipForceSensor : public haptex::plugin::Sensor {
 public:
  explicit FingertipForceSensor(const haptex::plugin::Params& p)
      : noise_N_(p.number("noise_N")),
        moment_noise_Nm_(p.number("moment_noise_Nm")),
        bandwidth_Hz_(p.number("bandwidth_Hz")),
        min_contact_force_N_(p.number("min_contact_force_N")) {
    enabled_ = haptex::plugin::fingers_from_param(p.string("fingers"));
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      if (!enabled_[static_cast<size_t>(f)]) continue;
      for (const char* name : kChannelNames[f]) haptex::plugin::add_channel(channels_, name);
    }
  }

  void reset(const haptex_world_view& /*initial_view*/) override {
    filters_ = {};
    for (int i = 0; i < channels_.count; ++i) channels_.values[i] = kNaN;
  }

  void step(const haptex_sensor_input& input, haptex_sensor_output& out) override {
    const haptex_world_view& view = *input.view;
    out.num_tactile = 0;
    int channel = 0;
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      if (!enabled_[static_cast<size_t>(f)]) continue;
      sense(input, view, f, &channels_.values[channel]);
      channel += kChannelsPerFinger;
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  // First-order low-pass state of (normal, tangential, moment), in the tip frame.
  struct Filter {
    bool started = false;
    double y[3] = {0.0, 0.0, 0.0};
  };

  void sense(const haptex_sensor_input& input, const haptex_world_view& view, int f, double* ch) {
    const haptex_finger_state& finger = view.fingers[f];
    const haptex_pose2& X_WT = finger.X_WT;
    const double c = std::cos(X_WT.theta_rad), s = std::sin(X_WT.theta_rad);
    TipShape tip;
    tip.round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0.0;
    tip.radius_m = tip.round ? finger.tip_radius_m : 0.0;
    const double x_ref_T = reference_x_T(tip);

    // truth: force exerted by the distal link on whatever it touches, and its moment about the
    // reference point, from every contact on the distal link
    double fx_T = 0.0, fy_T = 0.0, m = 0.0, weight = 0.0, u_weighted = 0.0;
    for (int i = 0; i < view.num_contacts && i < HAPTEX_MAX_CONTACTS; ++i) {
      const haptex_contact& k = view.contacts[i];
      const bool a = is_distal_link_of(k.body_a, f), b = is_distal_link_of(k.body_b, f);
      if (!a && !b) continue;
      // force on body a is N n + T t with t = (−n.y, n.x); the tip exerts the opposite of the
      // force it receives
      const double fa_x = k.normal_force_N * k.n_W.x - k.tangential_force_N * k.n_W.y;
      const double fa_y = k.normal_force_N * k.n_W.y + k.tangential_force_N * k.n_W.x;
      const double sign = a ? -1.0 : 1.0;  // tip is a: it exerts −f_a; tip is b: it exerts +f_a
      const double gx = sign * fa_x, gy = sign * fa_y;
      const haptex_vec2 p_W = a ? k.p_W_on_a : k.p_W_on_b;
      const double dx = p_W.x - X_WT.x_m, dy = p_W.y - X_WT.y_m;
      const double px_T = c * dx + s * dy, py_T = -s * dx + c * dy;
      const double gx_T = c * gx + s * gy, gy_T = -s * gx + c * gy;
      fx_T += gx_T;
      fy_T += gy_T;
      m += (px_T - x_ref_T) * gy_T - py_T * gx_T;
      weight += k.normal_force_N;
      u_weighted += k.normal_force_N * (tip.round ? tip.radius_m * std::atan2(py_T, px_T + tip.radius_m) : py_T);
    }

    // sensor: first-order low-pass of the truth, then additive noise per axis
    Filter& flt = filters_[static_cast<size_t>(f)];
    const double truth[3] = {fx_T, fy_T, m};
    if (view.time_step_s != alpha_time_step_s_) {  // (once per time step, not per finger and tick)
      alpha_time_step_s_ = view.time_step_s;
      alpha_ = bandwidth_Hz_ > 0.0 ? 1.0 - std::exp(-2.0 * kPi * bandwidth_Hz_ * view.time_step_s) : 1.0;
    }
    const double alpha = alpha_;
    for (int i = 0; i < 3; ++i) {
      if (!flt.started) flt.y[i] = truth[i];
      flt.y[i] += alpha * (truth[i] - flt.y[i]);
    }
    flt.started = true;
    // the three draws in one call when the host has the batch call (the same values)
    const haptex_rng& rng = input.rng;
    double z[3];
    if (rng.normal_fill != nullptr) {
      rng.normal_fill(rng.context, z, 3);
    } else {
      for (double& zi : z) zi = rng.normal(rng.context);
    }
    const double n_meas = flt.y[0] + noise_N_ * z[0];
    const double t_meas = flt.y[1] + noise_N_ * z[1];
    const double m_meas = flt.y[2] + moment_noise_Nm_ * z[2];

    ch[0] = n_meas;
    ch[1] = fx_T;
    ch[2] = t_meas;
    ch[3] = fy_T;
    ch[4] = c * n_meas - s * t_meas;  // back to W
    ch[5] = c * fx_T - s * fy_T;
    ch[6] = s * n_meas + c * t_meas;
    ch[7] = s * fx_T + c * fy_T;
    ch[8] = m_meas;
    ch[9] = m;
    ch[10] = intrinsic_contact_u_m(tip, n_meas, t_meas, m_meas, min_contact_force_N_);
    ch[11] = weight > 0.0 ? u_weighted / weight : kNaN;
  }

  double noise_N_ = 0.0;
  double moment_noise_Nm_ = 0.0;
  double bandwidth_Hz_ = 0.0;
  double min_contact_force_N_ = 0.0;
  double alpha_time_step_s_ = kNaN;  // the time step alpha_ is the low-pass gain of
  double alpha_ = 1.0;
  std::array<bool, HAPTEX_NUM_FINGERS> enabled_{};
  std::array<Filter, HAPTEX_NUM_FINGERS> filters_{};
  haptex_channels channels_{};
};

using haptex::plugin::number_param;
using haptex::plugin::string_param;

const haptex_param_decl kParams[] = {
    number_param("noise_N", 0.02, 0.0, 10.0, "N", "standard deviation of the Gaussian noise per force axis"),
    number_param("moment_noise_Nm", 1e-4, 0.0, 1.0, "N*m",
                 "standard deviation of the Gaussian noise of the moment about the reference point"),
    number_param("bandwidth_Hz", 200.0, 0.0, 1e6, "Hz", "first-order low-pass corner (0: no filter)"),
    number_param("min_contact_force_N", 0.06, 0.0, 10.0, "N",
                 "intrinsic contact location only when the measured normal force exceeds this"),
    string_param("fingers", "both", "which fingertips carry a sensor: both, left or right"),
};

const haptex_plugin_descriptor kFingertipForce = haptex::plugin::describe<FingertipForceSensor>(
    "haptex.sensor.fingertip_force", "1.0.0",
    "fingertip force/moment with low-pass and noise, and intrinsic contact location on the tip shape",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kFingertipForce)
