#include "runner/object_model.h"

#include "core/errors.h"
#include "core/rng.h"
#include "objects/objects.h"
#include "runner/polyline_index.h"

#include <haptex/finger_kinematics.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <numeric>

namespace haptex {

namespace {

namespace kin = haptex::kinematics;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 add(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 scale(Vec2 a, double s) { return {a.x * s, a.y * s}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 perp(Vec2 a) { return {-a.y, a.x}; }  // +90°: the CCW tangent of an outward normal
bool finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }
Vec2 to_vec(haptex_vec2 v) { return {v.x, v.y}; }
haptex_vec2 to_c(Vec2 v) { return {v.x, v.y}; }
Vec2 rotate(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec_json(Vec2 v) { return json::array({finite_or_null(v.x), finite_or_null(v.y)}); }

// X_AB applied to a point given in B.
Vec2 apply(const haptex_pose2& X, Vec2 p_B) {
  return add(Vec2{X.x_m, X.y_m}, rotate(p_B, X.theta_rad));
}
// X_AB⁻¹ applied to a point given in A.
Vec2 apply_inverse(const haptex_pose2& X, Vec2 p_A) {
  return rotate(sub(p_A, Vec2{X.x_m, X.y_m}), -X.theta_rad);
}
// X_AC = X_AB · X_BC
haptex_pose2 compose(const haptex_pose2& X_AB, const haptex_pose2& X_BC) {
  const Vec2 p = apply(X_AB, Vec2{X_BC.x_m, X_BC.y_m});
  return {p.x, p.y, X_AB.theta_rad + X_BC.theta_rad};
}
haptex_pose2 inverse(const haptex_pose2& X) {
  const Vec2 p = rotate(Vec2{-X.x_m, -X.y_m}, -X.theta_rad);
  return {p.x, p.y, -X.theta_rad};
}

}  // namespace

// ============================================================================== tick sampling

const haptex_tactile_frame* tactile_frame_of(const haptex_sensor_output& output, int finger) {
  for (int i = 0; i < std::clamp(output.num_tactile, 0, HAPTEX_NUM_FINGERS); ++i)
    if (output.tactile[i].finger == finger) return &output.tactile[i];
  return nullptr;
}

int tactile_peak_count(const haptex_tactile_frame& frame, double threshold_fraction,
                       double dip_fraction) {
  const int rows = std::clamp(frame.rows, 0, 16), cols = std::clamp(frame.cols, 0, 16);
  if (rows * cols <= 0 || rows * cols > HAPTEX_MAX_TACTILE_ELEMENTS) return 0;
  double column[16] = {};
  double top = 0.0;
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) column[c] += std::max(0.0, frame.pressure_Pa[r * cols + c]);
    top = std::max(top, column[c]);
  }
  if (!(top > 0.0)) return 0;
  int peaks = 0;
  double last_peak = 0.0, low_since = kInf;
  for (int c = 0; c < cols; ++c) {
    const double left = c > 0 ? column[c - 1] : 0.0, right = c + 1 < cols ? column[c + 1] : 0.0;
    low_since = std::min(low_since, column[c]);
    if (column[c] < threshold_fraction * top || column[c] < left || column[c] <= right) continue;
    // a new peak only if the profile dipped enough since the last one
    if (peaks == 0 || low_since < dip_fraction * std::min(last_peak, column[c])) {
      ++peaks;
      last_peak = column[c];
    } else {
      last_peak = std::max(last_peak, column[c]);
    }
    low_since = kInf;
  }
  return peaks;
}

namespace {

// Contact points of one pad whose normals differ by more than this touch two different surfaces.
constexpr double kBridgeNormalTurn_rad = 10.0 * kPi / 180.0;

// Sharpness and spread of a measured image (elements above 5 % of the peak, weights p − T).
void tactile_shape(const haptex_tactile_frame& frame, double& peak_fraction, double& spread_m) {
  peak_fraction = kNaN;
  spread_m = kNaN;
  const int rows = frame.rows, cols = frame.cols;
  if (rows <= 0 || cols <= 0 || rows * cols > HAPTEX_MAX_TACTILE_ELEMENTS) return;
  double peak = 0.0, sum = 0.0;
  for (int i = 0; i < rows * cols; ++i) {
    peak = std::max(peak, frame.pressure_Pa[i]);
    sum += frame.pressure_Pa[i];
  }
  if (!(peak > 0.0) || !(sum > 0.0)) return;
  peak_fraction = peak / sum;
  const double floor = 0.05 * peak;
  double w = 0.0, su = 0.0, suu = 0.0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double p = frame.pressure_Pa[r * cols + c] - floor;
      if (p <= 0.0) continue;
      const double u = (c - 0.5 * (cols - 1)) * frame.pitch_m;
      w += p;
      su += p * u;
      suu += p * u * u;
    }
  if (w > 0.0) spread_m = std::sqrt(std::max(0.0, suu / w - (su / w) * (su / w)));
}

}  // namespace

TickSample make_tick_sample(const haptex_world_view& view, const haptex_task& task,
                            const std::array<bool, 2>& touching,
                            const std::array<Vec2, 2>& p_WC_W,
                            const std::array<Vec2, 2>& n_out_W,
                            const std::array<Vec2, 2>& f_tip_on_object_W,
                            bool palm_touching, Vec2 p_WC_palm_W, Vec2 f_palm_on_object_W,
                            const haptex_tactile_frame* tactile_left,
                            const haptex_tactile_frame* tactile_right) {
  TickSample t;
  t.time_s = view.time_s;
  t.tick = view.tick;
  t.phase = task.phase;
  t.phase_index = task.phase_index;
  t.ramp_weight = task.ramp_weight;
  t.palm_holds = task.palm_holds != 0;
  t.X_WO_est = task.object.X_WO;  // the estimate, never view.X_WO
  t.estimate_valid = task.object.valid != 0;
  t.palm_touching = palm_touching;
  if (palm_touching) {
    t.p_WC_palm_W = p_WC_palm_W;
    t.palm_normal_N = f_palm_on_object_W.y;  // the palm faces +y
    t.palm_tangential_N = f_palm_on_object_W.x;
  }
  const haptex_tactile_frame* tactile[2] = {tactile_left, tactile_right};
  for (int f = 0; f < 2; ++f) {
    TickFinger& tf = t.fingers[static_cast<size_t>(f)];
    const haptex_finger_state& finger = view.fingers[f];
    tf.in_contact = task.tip_in_contact[f] != 0;
    tf.touching = touching[static_cast<size_t>(f)];
    tf.is_moving = task.moving_finger == f;
    tf.is_holding = task.finger_holds[f] != 0;
    tf.X_WT = kin::tip_pose_W(finger);
    tf.tip_shape = finger.tip_shape;
    tf.tip_radius_m = finger.tip_radius_m;
    tf.tip_half_width_m = finger.tip_half_width_m;
    if (tf.touching) {
      const Vec2 n = n_out_W[static_cast<size_t>(f)];
      const double nn = norm(n);
      tf.p_WC_W = p_WC_W[static_cast<size_t>(f)];
      tf.n_out_W = nn > 0 ? scale(n, 1.0 / nn) : Vec2{kNaN, kNaN};
      const Vec2 force = f_tip_on_object_W[static_cast<size_t>(f)];
      tf.normal_N = std::max(0.0, -dot(force, tf.n_out_W));
      tf.tangential_N = dot(force, perp(tf.n_out_W));
      // velocity of the distal link's material point at C
      const haptex_pose2 X_WL = kin::distal_link_pose_W(finger, kin::joint_positions_rad(finger));
      const Vec2 d = rotate(sub(tf.p_WC_W, Vec2{X_WL.x_m, X_WL.y_m}), -X_WL.theta_rad);
      const kin::Jacobian3 J = kin::distal_point_jacobian_W(finger, to_c(d));
      Vec2 v{};
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
        v.x += J[0][j] * finger.qd_rad_s[j];
        v.y += J[1][j] * finger.qd_rad_s[j];
      }
      tf.v_WCf_W = v;
    }
    // the pad's simultaneous contact points (two of them far apart: the pad bridges)
    double spread = 0.0;
    for (int i = 0; i < view.num_contacts; ++i) {
      const haptex_contact& a = view.contacts[i];
      const bool a_obj = a.body_a.kind == HAPTEX_BODY_OBJECT;
      const haptex_body_ref& oa = a_obj ? a.body_b : a.body_a;
      if ((!a_obj && a.body_b.kind != HAPTEX_BODY_OBJECT) || oa.kind != HAPTEX_BODY_FINGER_LINK ||
          oa.finger != f || oa.link != HAPTEX_JOINTS_PER_FINGER - 1 || a.normal_force_N <= 0.0)
        continue;
      const Vec2 pa = to_vec(a_obj ? a.p_W_on_a : a.p_W_on_b);
      for (int k = i + 1; k < view.num_contacts; ++k) {
        const haptex_contact& b = view.contacts[k];
        const bool b_obj = b.body_a.kind == HAPTEX_BODY_OBJECT;
        const haptex_body_ref& ob = b_obj ? b.body_b : b.body_a;
        if ((!b_obj && b.body_b.kind != HAPTEX_BODY_OBJECT) || ob.kind != HAPTEX_BODY_FINGER_LINK ||
            ob.finger != f || ob.link != HAPTEX_JOINTS_PER_FINGER - 1 || b.normal_force_N <= 0.0)
          continue;
        // two places of differently oriented surface (a flat patch's points share one normal)
        const double turn = std::acos(std::clamp(dot(to_vec(a.n_W), to_vec(b.n_W)) * (a_obj == b_obj ? 1.0 : -1.0), -1.0, 1.0));
        if (turn > kBridgeNormalTurn_rad) spread = std::max(spread, norm(sub(pa, to_vec(b_obj ? b.p_W_on_a : b.p_W_on_b))));
      }
    }
    tf.contact_spread_m = spread;
    if (const haptex_tactile_frame* fr = tactile[f]; fr && fr->finger == f) {
      tf.has_tactile = true;
      tf.tactile_u_m = fr->centroid_u_m;
      tactile_shape(*fr, tf.tactile_peak_fraction, tf.tactile_spread_m);
      tf.tactile_peaks = tactile_peak_count(*fr);
    }
  }
  return t;
}

}  // namespace haptex

// ============================================================================== the builder

namespace haptex {

namespace {

constexpr double kBridgeSpread_m = 1e-3;       // two contact points this far apart: bridging
constexpr double kNormalSampleStep_rad = 1.0 * kPi / 180.0;  // also sample every 1° of normal turn
constexpr uint64_t kEstimatorStream = 3;       // controller 1, planner 2, sensors 100+
// A still segment ends when the object turned this much while held: its samples must share one
// pose for the segment's fits to be free of the pose estimate.
constexpr double kSegmentTurn_rad = 0.5 * kPi / 180.0;
// A holding contact using this much of the friction cone (|f_t| / μ f_n) is taken to slide, and
// for kSlipMemory_s after it: a contact in stick-slip alternates sliding and sticking ticks, and
// its rolling reads wrong in both (measured on the ridge run: +0.3° per sticking tick while the
// palm and the truth agree on −0.05°).
constexpr double kSlipFrictionUse = 0.95;
constexpr double kSlipMemory_s = 0.02;
// A contact whose friction use exceeds the kinetic cone by this factor is sticking: sliding
// friction cannot exceed μk f_n, so only static friction explains it (ridge run: the palm holds
// at 0.97 of its cone against μk = 0.8 while rolling exactly with the truth).
constexpr double kStaticFrictionUse = 1.05;
// A contact closer than this to a found feature's extent is "on the feature". A compromise: a
// 25 mm round pad can rest on a 3 mm ridge's corner farther out (up to about sqrt(2·25·3) ≈ 12 mm),
// but every false feature also blinds the builder to contacts within this distance of it.
constexpr double kFeatureClearance_m = 3e-3;

const char* kind_name(int kind) {
  switch (kind) {
    case HAPTEX_FEATURE_RIDGE: return "ridge";
    case HAPTEX_FEATURE_GROOVE: return "groove";
    case HAPTEX_FEATURE_CORNER: return "corner";
    default: return "bump";
  }
}

json evidence_json(uint32_t e) {
  json a = json::array();
  if (e & HAPTEX_EVIDENCE_CURVATURE) a.push_back("curvature");
  if (e & HAPTEX_EVIDENCE_TACTILE) a.push_back("tactile");
  if (e & HAPTEX_EVIDENCE_DYNAMIC) a.push_back("dynamic");
  if (e & HAPTEX_EVIDENCE_KINEMATIC) a.push_back("kinematic");
  return a;
}

std::string bounded_text(const char* text, size_t size) {
  size_t n = 0;
  while (n < size && text[n] != '\0') ++n;
  return std::string(text, n);
}

// Nearest point of a closed polyline (dense samples) to p: the distance and the sample index.
struct Nearest {
  double distance_m = kInf;
  size_t index = 0;
};
Nearest nearest_on(const PolylineIndex& index, Vec2 p) {
  const std::vector<Vec2>& poly = index.points();
  Nearest best;
  const size_t n = poly.size();
  // The same samples win, with the same hypot distances, as when every sample's hypot is
  // compared: a sample whose squared distance exceeds the smallest squared distance by more than
  // their rounding (relative 1e-9, far above a few ulps) is farther for hypot too, so only the
  // samples within that band get a hypot (in index order: the first nearest wins, as before).
  // The grid index finds the smallest squared distance and the band's samples exactly as a scan
  // of all samples would (polyline_index.h).
  const double q_min = index.min_squared_distance(p);
  const bool filter = q_min > 1e-200 && q_min < 1e200;  // no underflow or overflow in the squares
  if (filter) {
    thread_local std::vector<int> band;
    index.within_squared_distance(p, q_min * (1.0 + 1e-9), band);
    for (const int i : band) {
      const double d = norm(sub(poly[static_cast<size_t>(i)], p));
      if (d < best.distance_m) best = {d, static_cast<size_t>(i)};
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      const double d = norm(sub(poly[i], p));
      if (d < best.distance_m) best = {d, i};
    }
  }
  if (n < 2) return best;
  // refine on the two segments around the nearest sample
  for (const size_t j : {(best.index + n - 1) % n, best.index}) {
    const Vec2 a = poly[j], b = poly[(j + 1) % n];
    const Vec2 ab = sub(b, a);
    const double L2 = dot(ab, ab);
    if (!(L2 > 0)) continue;
    const double u = std::clamp(dot(sub(p, a), ab) / L2, 0.0, 1.0);
    best.distance_m = std::min(best.distance_m, norm(sub(add(a, scale(ab, u)), p)));
  }
  return best;
}

// Rigid transform (rotation about the origin, then translation) that best maps `from` onto `to`
// (paired points, least squares).
haptex_pose2 kabsch(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  Vec2 a{}, b{};
  const double n = static_cast<double>(from.size());
  for (size_t i = 0; i < from.size(); ++i) {
    a = add(a, scale(from[i], 1.0 / n));
    b = add(b, scale(to[i], 1.0 / n));
  }
  double sc = 0, ss = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const Vec2 p = sub(from[i], a), q = sub(to[i], b);
    sc += dot(p, q);
    ss += p.x * q.y - p.y * q.x;
  }
  const double th = std::atan2(ss, sc);
  const Vec2 t = sub(b, rotate(a, th));
  return {t.x, t.y, th};
}

}  // namespace

struct ObjectModelBuilder::Impl {
  ObjectModelOptions o;
  PluginInstance* estimator = nullptr;
  std::string estimator_name = "none", estimator_version;
  double initial_radius_m = 0.023;
  std::array<double, 2> tip_mu_k{1.0, 1.0};
  std::array<double, 2> pad_stiffness_N_m{0.0, 0.0};
  double friction_mu = 1.0;  // the friction the planner assumes (exploration.planner_mu)
  double object_mu_k = 1.0;
  std::unique_ptr<Rng> rng;

  // the builder's object frame
  bool have_pose = false;
  haptex_pose2 X_WO_b{};
  haptex_pose2 last_est{};
  bool last_est_valid = false;
  bool still = false;
  int next_segment = 0;
  int segment = -1;
  bool phase_seen = false;
  uint64_t last_phase_index = 0;
  double last_time_s = kNaN;
  double segment_turn_rad = 0.0;  // the frame's turn since the current segment started

  struct LastKept {
    bool valid = false;
    Vec2 p_O{};
    double psi = 0.0;
    int segment = -1;
    uint64_t phase_index = 0;
    double last_ft = kNaN;
    double max_dft = 0.0;
    double max_skin_accel = kNaN;  // largest |skin acceleration| since the last kept sample (NaN: no sensor)
  };
  std::array<LastKept, 2> last{};
  std::vector<haptex_estimator_sample> samples;

  // reconstructed contour (recomputed at every estimator call)
  std::vector<Vec2> contour_O;      // observed bins, in angle order
  std::vector<double> contour_angle;  // polar angle of each bin centre
  std::vector<double> contour_s;
  double perimeter_m = kNaN;
  double coverage = 0.0;

  // where and when each reported feature was first reported (for scoring at first sighting)
  struct Sighting {
    int kind = 0;
    Vec2 p_O{};
    double time_s = 0.0;
    haptex_pose2 X_WO_b{};
  };
  std::vector<Sighting> sightings;
  std::vector<std::pair<double, haptex_pose2>> truth_history;  // scoring only
  double now_s = 0.0;

  std::unique_ptr<haptex_estimator_output> out = std::make_unique<haptex_estimator_output>();
  bool have_output = false;
  int updates = 0;
  double estimator_wall_s = 0.0;
  std::string last_error;
  std::string last_message = "no estimate yet";

  int num_bins() const { return std::max(1, static_cast<int>(std::lround(360.0 / o.contour_bin_deg))); }
  int bin_of(double angle) const {
    const int n = num_bins();
    const double u = (angle + kPi) / (2 * kPi);
    return std::clamp(static_cast<int>(std::floor(u * n)), 0, n - 1);
  }
  double bin_centre(int b) const { return -kPi + (b + 0.5) * 2 * kPi / num_bins(); }

  // ---- contour and arc length
  void rebuild_contour() {
    const int n = num_bins();
    std::vector<std::vector<double>> radii(static_cast<size_t>(n));
    for (const haptex_estimator_sample& s : samples) {
      if (s.contact_spread_m > kBridgeSpread_m) continue;  // the mean of two points is off the surface
      const Vec2 p = to_vec(s.p_OC);
      const double r = norm(p);
      if (!(r > 0)) continue;
      radii[static_cast<size_t>(bin_of(std::atan2(p.y, p.x)))].push_back(r);
    }
    contour_O.clear();
    contour_angle.clear();
    contour_s.clear();
    int observed = 0;
    for (int b = 0; b < n; ++b) {
      std::vector<double>& r = radii[static_cast<size_t>(b)];
      if (r.empty()) continue;
      ++observed;
      std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
      const double a = bin_centre(b);
      contour_O.push_back(scale(Vec2{std::cos(a), std::sin(a)}, r[r.size() / 2]));
      contour_angle.push_back(a);
    }
    coverage = static_cast<double>(observed) / n;
    perimeter_m = kNaN;
    if (contour_O.size() < 3) return;
    // arc length from the +x ray, CCW, around the closed polyline (gaps bridged by chords), on
    // radii smoothed by a running median over 5 observed bins: bin-to-bin scatter would otherwise
    // lengthen the polyline
    const size_t m = contour_O.size();
    std::vector<Vec2> smooth(m);
    for (size_t i = 0; i < m; ++i) {
      double r5[5];
      for (int d = -2; d <= 2; ++d) r5[d + 2] = norm(contour_O[(i + m + static_cast<size_t>(d + 2) - 2) % m]);
      std::sort(r5, r5 + 5);
      smooth[i] = scale(Vec2{std::cos(contour_angle[i]), std::sin(contour_angle[i])}, r5[2]);
    }
    const std::vector<Vec2>& poly = m >= 5 ? smooth : contour_O;
    size_t first = 0;  // first point at angle >= 0
    while (first < m && contour_angle[first] < 0) ++first;
    first %= m;
    const size_t before = (first + m - 1) % m;
    // where the chord from `before` to `first` crosses the +x ray
    const Vec2 a = poly[before], b = poly[first];
    const double denom = a.y - b.y;
    const double u = std::abs(denom) > 1e-15 ? std::clamp(a.y / denom, 0.0, 1.0) : 0.0;
    const Vec2 origin = add(a, scale(sub(b, a), u));
    contour_s.assign(m, 0.0);
    double s = norm(sub(b, origin));
    for (size_t k = 0; k < m; ++k) {
      const size_t i = (first + k) % m;
      if (k > 0) s += norm(sub(poly[i], poly[(i + m - 1) % m]));
      contour_s[i] = s;
    }
    perimeter_m = s + norm(sub(origin, a));
  }
  // s at a polar angle (interpolated between the neighbouring contour points); NaN without contour
  double arc_length_at(double angle) const {
    const size_t m = contour_O.size();
    if (m < 3 || !std::isfinite(perimeter_m)) return kNaN;
    size_t hi = 0;
    while (hi < m && contour_angle[hi] < angle) ++hi;
    const size_t i1 = hi % m, i0 = (hi + m - 1) % m;
    double a0 = contour_angle[i0], a1 = contour_angle[i1];
    if (a1 <= a0) a1 += 2 * kPi;
    double a = angle;
    if (a < a0) a += 2 * kPi;
    const double f = a1 > a0 ? std::clamp((a - a0) / (a1 - a0), 0.0, 1.0) : 0.0;
    double s0 = contour_s[i0], s1 = contour_s[i1];
    if (s1 < s0) s1 += perimeter_m;  // across the origin
    return std::fmod(s0 + f * (s1 - s0), perimeter_m);
  }
  void assign_arc_lengths() {
    for (haptex_estimator_sample& s : samples) {
      const Vec2 p = to_vec(s.p_OC);
      s.arc_length_m = arc_length_at(std::atan2(p.y, p.x));
    }
  }

  // ---- the estimator
  std::string run_estimator(int request) {
    rebuild_contour();
    assign_arc_lengths();
    if (!estimator) {
      last_message = "no estimator plugin";
      return {};
    }
    haptex_estimator_input in{};
    in.struct_size = sizeof(haptex_estimator_input);
    in.request = request;
    in.samples = samples.data();
    in.num_samples = static_cast<uint32_t>(samples.size());
    in.contour_perimeter_m = coverage > 0.98 ? perimeter_m : kNaN;
    in.position_sigma_m = o.position_sigma_m;
    in.normal_sigma_rad = o.normal_sigma_flat_rad;
    in.initial_radius_m = initial_radius_m;
    in.rng = rng->c_handle();
    haptex_estimator_output& r = *out;
    r.usable = 0;
    r.num_curvature = 0;
    r.num_features = 0;
    r.friction_usable = 0;
    r.message[0] = '\0';
    const auto wall0 = std::chrono::steady_clock::now();
    const std::string error = estimator->step(&in, &r);
    estimator_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    ++updates;
    if (!error.empty()) {
      have_output = false;
      last_error = error;
      return error;
    }
    r.num_curvature = std::clamp(r.num_curvature, 0, HAPTEX_MAX_CURVATURE_SAMPLES);
    r.num_features = std::clamp(r.num_features, 0, HAPTEX_MAX_FEATURES);
    have_output = true;
    last_message = bounded_text(r.message, sizeof(r.message));
    for (int i = 0; i < r.num_features; ++i) {
      const Vec2 p = to_vec(r.features[i].p_O);
      bool known = false;
      for (const Sighting& sg : sightings) known = known || (sg.kind == r.features[i].kind && norm(sub(sg.p_O, p)) < 1e-6);
      if (!known) sightings.push_back({r.features[i].kind, p, now_s, X_WO_b});
    }
    return {};
  }

  // ---- sampling
  void sample_finger(int f, const TickSample& t) {
    const TickFinger& tf = t.fingers[static_cast<size_t>(f)];
    LastKept& lk = last[static_cast<size_t>(f)];
    if (!tf.touching || !tf.in_contact) {
      lk.last_ft = kNaN;
      return;
    }
    if (std::isfinite(tf.tangential_N)) {
      if (std::isfinite(lk.last_ft)) lk.max_dft = std::max(lk.max_dft, std::abs(tf.tangential_N - lk.last_ft));
      lk.last_ft = tf.tangential_N;
    }
    if (std::isfinite(tf.skin_accel_m_s2))
      lk.max_skin_accel = std::isfinite(lk.max_skin_accel) ? std::max(lk.max_skin_accel, std::abs(tf.skin_accel_m_s2))
                                                           : std::abs(tf.skin_accel_m_s2);
    if (!(tf.normal_N >= o.min_normal_force_N) || !finite(tf.p_WC_W) || !finite(tf.n_out_W)) return;
    // the measured contact: from the tactile centroid on the pad when there is one
    const Vec2 o_T{tf.X_WT.x_m, tf.X_WT.y_m};
    const Vec2 x_T{std::cos(tf.X_WT.theta_rad), std::sin(tf.X_WT.theta_rad)}, y_T = perp(x_T);
    const bool round = tf.tip_shape == HAPTEX_TIP_ROUND && tf.tip_radius_m > 0;
    const double r_f = tf.tip_radius_m;
    Vec2 p_W = tf.p_WC_W, n_W = tf.n_out_W;
    double on_tip = kNaN;
    const bool tactile = o.use_tactile && tf.has_tactile && std::isfinite(tf.tactile_u_m);
    if (tactile) {
      on_tip = tf.tactile_u_m;
      if (round) {
        const double a = on_tip / r_f;
        const Vec2 dir = add(scale(x_T, std::cos(a)), scale(y_T, std::sin(a)));
        p_W = add(sub(o_T, scale(x_T, r_f)), scale(dir, r_f));
        n_W = scale(dir, -1.0);
      } else {
        p_W = add(o_T, scale(y_T, on_tip));
        n_W = scale(x_T, -1.0);
      }
      if (o.correct_pad_indentation && pad_stiffness_N_m[static_cast<size_t>(f)] > 0)
        p_W = add(p_W, scale(n_W, tf.normal_N / pad_stiffness_N_m[static_cast<size_t>(f)]));
    } else if (round) {
      const Vec2 d = sub(p_W, sub(o_T, scale(x_T, r_f)));
      on_tip = r_f * std::atan2(dot(d, y_T), dot(d, x_T));
    } else {
      on_tip = dot(sub(p_W, o_T), y_T);
    }
    const Vec2 p_O = apply_inverse(X_WO_b, p_W);
    const Vec2 n_O = rotate(n_W, -X_WO_b.theta_rad);
    const double psi = std::atan2(n_O.y, n_O.x);
    const int seg = (still && tf.is_moving) ? segment : -1;
    // a holder of a still object does not explore: one sample per phase records where it holds
    const bool holder_still = still && !tf.is_moving;
    const bool new_phase = !lk.valid || seg != lk.segment || t.phase_index != lk.phase_index;
    const bool keep = new_phase || (!holder_still && (norm(sub(p_O, lk.p_O)) >= o.sample_spacing_m ||
                                                      std::abs(wrap_pi(psi - lk.psi)) >= kNormalSampleStep_rad));
    if (!keep) return;
    haptex_estimator_sample s{};
    s.time_s = t.time_s;
    s.finger = f;
    s.phase = t.phase;
    s.segment = seg;
    const Vec2 t_W = perp(n_W);
    const double slip = still ? dot(tf.v_WCf_W, t_W) : kNaN;
    s.flags = (tf.is_moving ? HAPTEX_SAMPLE_MOVING : 0u) | (tf.is_holding ? HAPTEX_SAMPLE_HOLDING : 0u) |
              (seg >= 0 ? HAPTEX_SAMPLE_STILL : 0u) |
              (std::abs(slip) > o.slip_speed_min_m_s ? HAPTEX_SAMPLE_SLIDING : 0u) |
              (tactile ? HAPTEX_SAMPLE_TACTILE : 0u);
    s.arc_length_m = kNaN;
    s.p_OC = to_c(p_O);
    s.n_C_O = to_c(n_O);
    const Vec2 pT_O = apply_inverse(X_WO_b, o_T);
    s.X_OT = {pT_O.x, pT_O.y, wrap_pi(tf.X_WT.theta_rad - X_WO_b.theta_rad)};
    s.tip_curvature_1_m = round ? 1.0 / r_f : 0.0;
    s.contact_on_tip_m = on_tip;
    s.normal_force_N = tf.normal_N;
    s.tangential_force_N = tf.tangential_N;
    s.slip_speed_m_s = slip;
    s.tactile_peak_fraction = tf.has_tactile ? tf.tactile_peak_fraction : kNaN;
    s.tactile_spread_m = tf.has_tactile ? tf.tactile_spread_m : kNaN;
    s.tactile_peaks = tf.has_tactile ? tf.tactile_peaks : 0;
    s.contact_spread_m = tf.contact_spread_m;
    s.force_transient_N = lk.max_dft;
    s.skin_accel_m_s2 = lk.max_skin_accel;
    s.position_sigma_m = still ? o.position_sigma_m : std::hypot(o.position_sigma_m, o.turning_position_sigma_m);
    s.normal_sigma_rad = round ? o.normal_sigma_round_rad : o.normal_sigma_flat_rad;
    samples.push_back(s);
    lk.valid = true;
    lk.p_O = p_O;
    lk.psi = psi;
    lk.segment = seg;
    lk.phase_index = t.phase_index;
    lk.max_dft = 0.0;
    lk.max_skin_accel = kNaN;
  }

  // ---- the rotation from the holding contacts' rolling kinematics (see the header)
  struct Rolling {
    bool valid = false;
    double tip_theta_rad = 0.0;
    double on_tip_m = 0.0;
  };
  std::array<Rolling, 3> rolling{};                  // left, right, palm
  std::array<double, 3> last_slip_s{-kInf, -kInf, -kInf};  // when each last used its cone
  std::array<double, 3> kappa_hat{kNaN, kNaN, kNaN};  // κ̂_o near each contact (per phase)
  uint64_t kappa_phase = ~0ull;

  static double on_tip_of(const TickFinger& tf) {
    const Vec2 o_T{tf.X_WT.x_m, tf.X_WT.y_m};
    const Vec2 x_T{std::cos(tf.X_WT.theta_rad), std::sin(tf.X_WT.theta_rad)}, y_T = perp(x_T);
    if (tf.tip_shape == HAPTEX_TIP_ROUND && tf.tip_radius_m > 0) {
      const Vec2 d = sub(tf.p_WC_W, sub(o_T, scale(x_T, tf.tip_radius_m)));
      return tf.tip_radius_m * std::atan2(dot(d, y_T), dot(d, x_T));
    }
    return dot(sub(tf.p_WC_W, o_T), y_T);
  }
  // the object as a circle, when the estimate says it is one
  bool round_estimate() const {
    const haptex_estimator_output& r = *out;
    return have_output && r.usable && r.curvature_1_m > 0 && r.curvature_sigma_1_m < 0.2 * r.curvature_1_m;
  }
  double radius_hat() const { return round_estimate() ? 1.0 / out->curvature_1_m : initial_radius_m; }
  // A contact (W) on or beside a feature the estimate has found: there the object is not the
  // circle the rolling and centre formulas assume (the ridge run: the ball pivoting on its ridge
  // on the palm, 17° per phase 3 read wrong; a holder on the ridge's flank, the centre 3–5 mm off).
  bool near_feature(Vec2 p_W) const {
    if (!have_output || !finite(p_W)) return false;
    const Vec2 p_O = apply_inverse(X_WO_b, p_W);
    for (int i = 0; i < out->num_features; ++i) {
      const haptex_feature& f = out->features[i];
      if (norm(sub(p_O, to_vec(f.p_O))) <= 0.5 * f.width_m + kFeatureClearance_m) return true;
    }
    return false;
  }
  // κ̂_o near a point of O: the circle when it is one, else the local estimates within 3 mm
  // (weighted median), else the initial model
  double kappa_near(Vec2 p_O) const {
    const haptex_estimator_output& r = *out;
    if (round_estimate()) return r.curvature_1_m;
    if (have_output) {
      std::vector<std::pair<double, double>> vw;
      for (int i = 0; i < r.num_curvature; ++i) {
        const haptex_curvature_sample& c = r.curvature[i];
        if (norm(sub(to_vec(c.p_O), p_O)) <= 3e-3 && c.sigma_1_m > 0 && std::isfinite(c.curvature_1_m))
          vw.push_back({c.curvature_1_m, 1.0 / (c.sigma_1_m * c.sigma_1_m)});
      }
      if (!vw.empty()) {
        std::sort(vw.begin(), vw.end());
        double total = 0, acc = 0;
        for (const auto& [v, w] : vw) total += w;
        for (const auto& [v, w] : vw) {
          acc += w;
          if (acc >= 0.5 * total) return v;
        }
      }
    }
    return 1.0 / initial_radius_m;
  }
  // The friction a sliding contact shows: the builder's own μ̂_k once usable, else the planner's
  // μ. With the planner's μ = 1 against a true μk = 0.8, a sliding holder never reached 0.9 of
  // the assumed cone and its sliding was read as rolling (the ridge run: 29° of frame drift, all
  // in phase 2 while the flat holder slid and the palm rolled).
  double slip_mu() const {
    return have_output && out->friction_usable && out->mu_k > 0 ? out->mu_k : friction_mu;
  }
  // A contact with normal force f_n and tangential f_t slides now or slid within kSlipMemory_s.
  // Called once per contact and tick.
  // Unknown forces (NaN) are no evidence of sliding; a use above kStaticFrictionUse is sticking.
  bool slipping(int c, double time_s, double f_t, double f_n) {
    const double use = std::abs(f_t) / (slip_mu() * f_n);
    if (use >= kSlipFrictionUse && use <= kStaticFrictionUse) last_slip_s[static_cast<size_t>(c)] = time_s;
    return time_s - last_slip_s[static_cast<size_t>(c)] <= kSlipMemory_s;
  }
  // Δθ_O of this tick from the holding contacts that rolled since the last tick, the best kind
  // present that neither slips nor touches a found feature: flat pads, else the palm, else the
  // runner's increment, else round pads. A round pad's rolling comes after the runner's estimate
  // (which averages both fingers): alone it read −9° over the first 60 ms of a ridge-run phase 1
  // in which the ball turned −1.7°.
  double rolling_rotation(const TickSample& t, double runner_increment, bool runner_valid) {
    if (t.phase_index != kappa_phase) {  // κ̂ near each contact, once per phase
      kappa_phase = t.phase_index;
      for (int f = 0; f < 2; ++f) {
        const TickFinger& tf = t.fingers[static_cast<size_t>(f)];
        kappa_hat[static_cast<size_t>(f)] =
            finite(tf.p_WC_W) ? kappa_near(apply_inverse(X_WO_b, tf.p_WC_W)) : 1.0 / initial_radius_m;
      }
      kappa_hat[2] = finite(t.p_WC_palm_W) ? kappa_near(apply_inverse(X_WO_b, t.p_WC_palm_W)) : 1.0 / initial_radius_m;
    }
    double flat_sum = 0, round_sum = 0, palm_sum = 0;
    int flat_n = 0, round_n = 0, palm_n = 0;
    for (int c = 0; c < 3; ++c) {
      Rolling& r = rolling[static_cast<size_t>(c)];
      bool touching = false, round = false;
      double theta = 0.0, u = 0.0, kf = 0.0;
      if (c < 2) {
        const TickFinger& tf = t.fingers[static_cast<size_t>(c)];
        // a holding pad at the edge of its friction cone may be sliding: its rolling says nothing
        touching = tf.touching && tf.is_holding && finite(tf.p_WC_W) &&
                   !slipping(c, t.time_s, tf.tangential_N, tf.normal_N) && !near_feature(tf.p_WC_W);
        if (touching) {
          round = tf.tip_shape == HAPTEX_TIP_ROUND && tf.tip_radius_m > 0;
          theta = tf.X_WT.theta_rad;
          u = on_tip_of(tf);
          kf = round ? 1.0 / tf.tip_radius_m : 0.0;
        }
      } else {  // the palm while it holds: a fixed flat pad facing +y, whose y axis is −x
        touching = t.palm_holds && t.palm_touching && finite(t.p_WC_palm_W) &&
                   !slipping(c, t.time_s, t.palm_tangential_N, t.palm_normal_N) && !near_feature(t.p_WC_palm_W);
        theta = 0.5 * kPi;
        u = -t.p_WC_palm_W.x;
      }
      if (!touching) {
        r.valid = false;
        continue;
      }
      if (r.valid) {
        const double inc = wrap_pi(theta - r.tip_theta_rad) + (kf + kappa_hat[static_cast<size_t>(c)]) * (u - r.on_tip_m);
        (c == 2 ? palm_sum : round ? round_sum : flat_sum) += inc;
        (c == 2 ? palm_n : round ? round_n : flat_n) += 1;
      }
      r = {true, theta, u};
    }
    if (flat_n > 0) return flat_sum / flat_n;
    if (palm_n > 0) return palm_sum;
    if (runner_valid) return runner_increment;
    if (round_n > 0) return round_sum / round_n;
    return 0.0;
  }
  // The centre while the palm holds: from the palm and the holding fingers only (the runner's
  // estimate also averages in the moving finger's contact), with the circle of radius R̂, leaving
  // out contacts on a found feature (unless that leaves none). Once the estimate says the object
  // is round, the palm alone when it can: its normal is known exactly, while a holding pad's
  // sensed normal scatters (a round pad's by 2–3°, 1 mm of centre).
  bool held_centre(const TickSample& t, Vec2& c_W) const {
    const double R = radius_hat();
    const bool palm = t.palm_touching && finite(t.p_WC_palm_W);
    const Vec2 c_palm = add(t.p_WC_palm_W, Vec2{0.0, R});
    if (palm && round_estimate() && !near_feature(t.p_WC_palm_W)) {
      c_W = c_palm;
      return true;
    }
    for (const bool skip_features : {true, false}) {
      Vec2 sum{};
      int n = 0;
      if (palm && !(skip_features && near_feature(t.p_WC_palm_W))) {
        sum = add(sum, c_palm);
        ++n;
      }
      for (const TickFinger& tf : t.fingers)
        if (tf.touching && tf.is_holding && finite(tf.p_WC_W) && finite(tf.n_out_W) &&
            !(skip_features && near_feature(tf.p_WC_W))) {
          sum = add(sum, sub(tf.p_WC_W, scale(tf.n_out_W, R)));
          ++n;
        }
      if (n > 0) {
        c_W = scale(sum, 1.0 / n);
        return true;
      }
    }
    return false;
  }

  // ---- planner model
  PlannerModel planner_model(const Vec2* p_W_query) const {
    PlannerModel pm;
    pm.radius_m = initial_radius_m;
    const haptex_estimator_output& r = *out;
    const bool circle = have_output && r.usable && r.curvature_1_m > 0 && std::isfinite(r.radius_m) &&
                        r.curvature_sigma_1_m < 0.2 * r.curvature_1_m;
    if (have_output && r.usable) {
      pm.curvature_1_m = r.curvature_1_m;
      pm.curvature_sigma_1_m = r.curvature_sigma_1_m;
    }
    if (p_W_query && have_pose) {
      const Vec2 q = apply_inverse(X_WO_b, *p_W_query);
      const double angle = std::atan2(q.y, q.x);
      // the contour near the query: the observed bins within ±2
      const size_t m = contour_O.size();
      for (size_t i = 0; i < m; ++i) {
        if (std::abs(wrap_pi(contour_angle[i] - angle)) > 2.01 * deg_to_rad(o.contour_bin_deg)) continue;
        pm.support_distance_m = norm(contour_O[i]);
        const Vec2 tangent = sub(contour_O[(i + 1) % m], contour_O[(i + m - 1) % m]);
        pm.normal_angle_O_rad = std::atan2(-tangent.x, tangent.y) ;  // tangent turned by −90°
        break;
      }
      if (have_output) {  // local curvature: the estimates within ±2 mm of the query
        const double s_q = arc_length_at(angle);
        double w = 0, k = 0;
        for (int i = 0; i < r.num_curvature && std::isfinite(s_q); ++i) {
          const haptex_curvature_sample& c = r.curvature[i];
          double ds = std::abs(c.arc_length_m - s_q);
          if (std::isfinite(perimeter_m)) ds = std::min(ds, perimeter_m - ds);
          if (!(ds <= 2e-3) || !(c.sigma_1_m > 0)) continue;
          w += 1.0 / (c.sigma_1_m * c.sigma_1_m);
          k += c.curvature_1_m / (c.sigma_1_m * c.sigma_1_m);
        }
        if (w > 0) {
          pm.curvature_1_m = k / w;
          pm.curvature_sigma_1_m = 1.0 / std::sqrt(w);
        }
      }
    }
    if (circle) {
      pm.from_data = true;
      pm.radius_m = r.radius_m;
      pm.radius_sigma_m = r.radius_sigma_m;
      pm.message = "the estimated circle (" + last_message + ")";
    } else if (std::isfinite(pm.support_distance_m)) {
      pm.from_data = true;  // not (yet) a circle: the observed distance to the surface at the query
      pm.radius_m = pm.support_distance_m;
      pm.message = "not a circle: the observed surface's distance at the planned contact";
    } else {
      pm.message = have_output ? "the initial model (" + last_message + ")" : "the initial model (no estimate yet)";
    }
    return pm;
  }
};

ObjectModelBuilder::ObjectModelBuilder(const ExperimentConfig& config, PluginInstance* estimator,
                                       ObjectModelOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  std::vector<std::string> problems;
  if (!(options.sample_spacing_m > 0)) problems.push_back("ObjectModelOptions::sample_spacing_m must be > 0");
  if (!(options.min_normal_force_N >= 0)) problems.push_back("ObjectModelOptions::min_normal_force_N must be >= 0");
  if (!(options.slip_speed_min_m_s > 0)) problems.push_back("ObjectModelOptions::slip_speed_min_m_s must be > 0");
  if (!(options.position_sigma_m > 0)) problems.push_back("ObjectModelOptions::position_sigma_m must be > 0");
  if (!(options.turning_position_sigma_m >= 0)) problems.push_back("ObjectModelOptions::turning_position_sigma_m must be >= 0");
  if (!(options.centre_filter_s >= 0)) problems.push_back("ObjectModelOptions::centre_filter_s must be >= 0");
  if (!(options.normal_sigma_flat_rad > 0) || !(options.normal_sigma_round_rad > 0))
    problems.push_back("ObjectModelOptions::normal_sigma_flat_rad and normal_sigma_round_rad must be > 0");
  if (!(options.contour_bin_deg > 0 && options.contour_bin_deg <= 10))
    problems.push_back("ObjectModelOptions::contour_bin_deg must be in (0, 10]");
  if (estimator && estimator->kind() != HAPTEX_KIND_ESTIMATOR)
    problems.push_back("plugin '" + estimator->name() + "' is a " + plugin_kind_name(estimator->kind()) +
                       " plugin, not an estimator");
  if (!problems.empty()) throw ConfigError(problems);
  m.o = options;
  m.estimator = estimator;
  if (estimator) {
    m.estimator_name = estimator->name();
    m.estimator_version = estimator->version();
  }
  m.initial_radius_m = config.exploration.object_model.radius_m;
  m.tip_mu_k = {config.scene.hand.left.tip.friction_kinetic, config.scene.hand.right.tip.friction_kinetic};
  m.object_mu_k = config.scene.object.friction_kinetic;
  m.pad_stiffness_N_m = {config.scene.hand.left.tip.stiffness_N_m, config.scene.hand.right.tip.stiffness_N_m};
  m.friction_mu = config.exploration.planner_mu;
  m.rng = std::make_unique<Rng>(Rng(config.seed).fork(kEstimatorStream));
  m.samples.reserve(options.reserve_samples);
}

ObjectModelBuilder::~ObjectModelBuilder() = default;

std::string ObjectModelBuilder::add_tick(const TickSample& t) {
  Impl& m = *impl_;
  std::string error;
  if (m.phase_seen && t.phase_index != m.last_phase_index && !m.samples.empty())
    error = m.run_estimator(HAPTEX_ESTIMATE_UPDATE);
  m.phase_seen = true;
  m.last_phase_index = t.phase_index;
  m.now_s = t.time_s;
  // the frame (see the header): rotation from the holding contacts' rolling, position from the
  // contacts (the palm and the holders while the palm holds, else the runner's estimate)
  const bool held = (t.phase == HAPTEX_TASK_PHASE2 || t.phase == HAPTEX_TASK_PHASE3) && t.palm_holds &&
                    t.ramp_weight >= 1.0;
  if (t.estimate_valid && !m.have_pose) {
    m.X_WO_b = t.X_WO_est;
    m.have_pose = true;
  } else if (m.have_pose) {
    const double runner = m.last_est_valid && t.estimate_valid ? wrap_pi(t.X_WO_est.theta_rad - m.last_est.theta_rad) : 0.0;
    const double turn = m.rolling_rotation(t, runner, m.last_est_valid && t.estimate_valid);
    m.X_WO_b.theta_rad += turn;
    m.segment_turn_rad += turn;
    Vec2 c{m.X_WO_b.x_m, m.X_WO_b.y_m};
    const bool have_c = t.palm_holds ? m.held_centre(t, c) : t.estimate_valid;
    if (!t.palm_holds && t.estimate_valid) c = {t.X_WO_est.x_m, t.X_WO_est.y_m};
    if (have_c) {  // low-passed: the contacts scatter from tick to tick
      const double dt = m.last_time_s < t.time_s ? t.time_s - m.last_time_s : 0.0;
      const double a = m.o.centre_filter_s > 0 ? std::min(1.0, dt / m.o.centre_filter_s) : 1.0;
      m.X_WO_b.x_m += a * (c.x - m.X_WO_b.x_m);
      m.X_WO_b.y_m += a * (c.y - m.X_WO_b.y_m);
    }
  }
  if (t.estimate_valid) {
    m.last_est = t.X_WO_est;
    m.last_est_valid = true;
  }
  // a still segment: held, and split once the object has turned by more than kSegmentTurn_rad
  if (held && (!m.still || std::abs(m.segment_turn_rad) > kSegmentTurn_rad)) {
    m.segment = m.next_segment++;
    m.segment_turn_rad = 0.0;
  }
  m.still = held;
  m.last_time_s = t.time_s;
  if (!m.have_pose) return error;
  for (int f = 0; f < 2; ++f) m.sample_finger(f, t);
  return error;
}

std::string ObjectModelBuilder::finish() {
  return impl_->run_estimator(HAPTEX_ESTIMATE_FINAL);
}

PlannerModel ObjectModelBuilder::model_for_planner() const { return impl_->planner_model(nullptr); }
PlannerModel ObjectModelBuilder::model_for_planner(Vec2 p_W_query) const {
  return impl_->planner_model(&p_W_query);
}

void ObjectModelBuilder::record_truth_for_scoring(double time_s, const haptex_pose2& X_WO_true) {
  auto& h = impl_->truth_history;
  if (h.empty() || time_s >= h.back().first + 0.01) h.push_back({time_s, X_WO_true});
}

haptex_pose2 ObjectModelBuilder::frame_W() const { return impl_->X_WO_b; }
size_t ObjectModelBuilder::num_samples() const { return impl_->samples.size(); }
const std::vector<haptex_estimator_sample>& ObjectModelBuilder::samples() const { return impl_->samples; }

namespace {

// Everything about the truth the scores need, in the true object frame O.
struct TruthItem {
  std::string type;  // ridge, groove, corner
  bool convex = true;
  Vec2 p_O{};
  double width_m = 0.0, height_m = kNaN;
};

std::vector<TruthItem> truth_items(const ObjectConfig& object, const TrueContour& tc) {
  std::vector<TruthItem> items;
  for (size_t i = 0; i < object.features.size(); ++i) {
    const SurfaceFeatureConfig& f = object.features[i];
    TruthItem t;
    const bool ridge = f.kind == FeatureKind::ridge;
    t.type = ridge ? "ridge" : "groove";
    t.convex = ridge;
    const double a = deg_to_rad(f.angle_deg);
    const double r = object.radius_m + (ridge ? f.height_m : -f.height_m);  // top (bottom) centre
    t.p_O = {r * std::cos(a), r * std::sin(a)};
    t.width_m = f.width_m;
    t.height_m = ridge ? f.height_m : -f.height_m;
    items.push_back(t);
  }
  for (const TrueFeature& f : tc.features) {
    if (f.source_feature >= 0) continue;  // part of a ridge/groove above
    TruthItem t;
    t.type = "corner";
    t.convex = f.type == TrueFeature::Type::convex;
    t.p_O = f.p_O;
    items.push_back(t);
  }
  return items;
}

// Mean of the true curvature over ±half_m of arc around sample j (the truth smoothed like an
// estimator's window).
double smoothed_truth(const TrueContour& tc, size_t j, double half_m) {
  const size_t n = tc.curvature_1_m.size();
  const long k = std::max(0L, std::lround(half_m / tc.sample_spacing_m));
  double sum = 0;
  for (long d = -k; d <= k; ++d) sum += tc.curvature_1_m[(j + n + static_cast<size_t>(d % static_cast<long>(n) + static_cast<long>(n))) % n];
  return sum / static_cast<double>(2 * k + 1);
}

json prf(int true_pos_det, int detections, int true_pos_truth, int truths) {
  const double p = detections ? static_cast<double>(true_pos_det) / detections : kNaN;
  const double r = truths ? static_cast<double>(true_pos_truth) / truths : kNaN;
  const double f1 = (std::isfinite(p) && std::isfinite(r) && p + r > 0) ? 2 * p * r / (p + r) : kNaN;
  return {{"precision", finite_or_null(p)}, {"recall", finite_or_null(r)}, {"f1", finite_or_null(f1)},
          {"detected", detections}, {"true", truths}, {"matched", true_pos_truth}};
}

}  // namespace

json ObjectModelBuilder::scores(const ObjectConfig& truth, const haptex_pose2& X_WO_true_now,
                                const haptex_pose2& X_WO_est_now) const {
  const Impl& m = *impl_;
  const haptex_estimator_output& r = *m.out;
  json j;
  TrueContour tc;
  try {
    tc = true_contour(truth, 1e-4);
  } catch (const std::exception& e) {
    return {{"error", std::string("no ground truth: ") + e.what()}};
  }
  const std::vector<TruthItem> items = truth_items(truth, tc);
  std::vector<Vec2> coarse_points;  // the truth every ~0.5 mm, for the alignment search
  for (size_t i = 0; i < tc.points_O.size(); i += 5) coarse_points.push_back(tc.points_O[i]);
  const PolylineIndex coarse(coarse_points), truth_points(tc.points_O);

  // the builder's frame in the true object frame, from the final poses
  const haptex_pose2 T_final = compose(inverse(X_WO_true_now), m.X_WO_b);
  const haptex_pose2 T_runner = compose(inverse(X_WO_true_now), X_WO_est_now);
  j["frame_error"] = {
      {"builder", {{"position_m", std::hypot(T_final.x_m, T_final.y_m)}, {"rotation_deg", rad_to_deg(wrap_pi(T_final.theta_rad))}}},
      {"runner_estimate", {{"position_m", std::hypot(T_runner.x_m, T_runner.y_m)}, {"rotation_deg", rad_to_deg(wrap_pi(T_runner.theta_rad))}}},
      {"note", "pose of the estimated object frame in the true one at the end (0 = no drift); both "
               "estimates start at orientation 0, so the rotation counts from the true initial orientation"}};

  // best rigid alignment: ICP from every 10° of rotation about the true frame, keep the best
  auto rms_of = [&](const haptex_pose2& T, const PolylineIndex& target) {
    double sum = 0;
    for (const Vec2& p : m.contour_O) {
      const double d = nearest_on(target, apply(T, p)).distance_m;
      sum += d * d;
    }
    return m.contour_O.empty() ? kInf : std::sqrt(sum / static_cast<double>(m.contour_O.size()));
  };
  auto icp = [&](haptex_pose2 T, const PolylineIndex& target, int iterations) {
    std::vector<Vec2> from(m.contour_O.size()), to(m.contour_O.size());
    for (int it = 0; it < iterations; ++it) {
      for (size_t i = 0; i < m.contour_O.size(); ++i) {
        from[i] = m.contour_O[i];
        to[i] = target.points()[nearest_on(target, apply(T, m.contour_O[i])).index];
      }
      T = kabsch(from, to);
    }
    return T;
  };
  haptex_pose2 T_best = T_final;
  if (m.contour_O.size() >= 3) {
    double best = rms_of(T_final, coarse);
    for (int k = 0; k < 36; ++k) {
      haptex_pose2 T0 = T_final;
      T0.theta_rad += deg_to_rad(10.0 * k);
      const Vec2 c = apply(T0, Vec2{});
      T0.x_m -= c.x - T_final.x_m;  // rotate about the frame's own origin
      T0.y_m -= c.y - T_final.y_m;
      const haptex_pose2 T = icp(T0, coarse, 6);
      const double e = rms_of(T, coarse);
      if (e < best) {
        best = e;
        T_best = T;
      }
    }
    T_best = icp(T_best, truth_points, 10);
  }
  const haptex_pose2 D = compose(inverse(T_final), T_best);
  j["alignment"] = {{"rotation_deg", rad_to_deg(wrap_pi(D.theta_rad))},
                    {"translation_m", std::hypot(D.x_m, D.y_m)},
                    {"note", "the best rigid alignment of the contour to the truth, relative to the "
                             "final-pose mapping (on a circle the rotation is not observable)"}};

  // features: greedy matching by distance within max(2 mm, width/2), per convexity; `to_true`
  // maps output feature i into the true object frame
  auto score_features = [&](const std::function<Vec2(int)>& to_true) {
    struct Det { Vec2 p; bool convex; std::string type; double height, width; };
    std::vector<Det> dets;
    if (m.have_output)
      for (int i = 0; i < r.num_features; ++i) {
        const haptex_feature& f = r.features[i];
        dets.push_back({to_true(i), f.convexity != HAPTEX_FEATURE_CONCAVE, kind_name(f.kind), f.height_m, f.width_m});
      }
    struct Pair { double d; size_t t, k; };
    std::vector<Pair> pairs;
    for (size_t t = 0; t < items.size(); ++t)
      for (size_t k = 0; k < dets.size(); ++k) {
        const double d = norm(sub(items[t].p_O, dets[k].p));
        if (items[t].convex == dets[k].convex && d <= std::max(2e-3, 0.5 * items[t].width_m)) pairs.push_back({d, t, k});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<int> truth_match(items.size(), -1), det_match(dets.size(), -1);
    for (const Pair& p : pairs)
      if (truth_match[p.t] < 0 && det_match[p.k] < 0) {
        truth_match[p.t] = static_cast<int>(p.k);
        det_match[p.k] = static_cast<int>(p.t);
      }
    json per = json::object(), matched = json::array();
    for (const bool convex : {true, false}) {
      int d_all = 0, d_ok = 0, t_all = 0, t_ok = 0;
      for (size_t k = 0; k < dets.size(); ++k)
        if (dets[k].convex == convex) { ++d_all; d_ok += det_match[k] >= 0 ? 1 : 0; }
      for (size_t t = 0; t < items.size(); ++t)
        if (items[t].convex == convex) { ++t_all; t_ok += truth_match[t] >= 0 ? 1 : 0; }
      per[convex ? "convex" : "concave"] = prf(d_ok, d_all, t_ok, t_all);
    }
    int d_ok = 0, t_ok = 0;
    double loc_sum = 0, loc_max = 0;
    for (size_t k = 0; k < dets.size(); ++k) d_ok += det_match[k] >= 0 ? 1 : 0;
    for (size_t t = 0; t < items.size(); ++t) {
      if (truth_match[t] < 0) continue;
      ++t_ok;
      const Det& d = dets[static_cast<size_t>(truth_match[t])];
      const double err = norm(sub(items[t].p_O, d.p));
      loc_sum += err;
      loc_max = std::max(loc_max, err);
      matched.push_back({{"true_type", items[t].type}, {"detected_type", d.type}, {"true_p_O", vec_json(items[t].p_O)},
                         {"detected_p_O", vec_json(d.p)}, {"localisation_error_m", err},
                         {"height_error_m", std::isfinite(items[t].height_m) ? finite_or_null(d.height - items[t].height_m) : json(nullptr)},
                         {"width_error_m", items[t].width_m > 0 ? finite_or_null(d.width - items[t].width_m) : json(nullptr)}});
    }
    json feats = prf(d_ok, static_cast<int>(dets.size()), t_ok, static_cast<int>(items.size()));
    feats["per_convexity"] = std::move(per);
    feats["matched"] = std::move(matched);
    feats["localisation_error_mean_m"] = t_ok ? json(loc_sum / t_ok) : json(nullptr);
    feats["localisation_error_max_m"] = t_ok ? json(loc_max) : json(nullptr);
    const double explored_m = m.coverage * (std::isfinite(m.perimeter_m) ? m.perimeter_m : 0.0);
    feats["false_positives_per_100mm"] = explored_m > 0 ? json((static_cast<int>(dets.size()) - d_ok) / (explored_m / 0.1)) : json(nullptr);
    feats["note"] = "a ridge (groove) counts once, at its top (bottom) centre; corners of the contour one each; "
                    "match: same convexity, within max(2 mm, width/2)";
    return feats;
  };
  auto evaluate = [&](const haptex_pose2& T) {
    json e;
    // shape: model -> truth, and the covered truth -> model
    double sum = 0, worst = 0;
    std::vector<Vec2> model_T;
    for (const Vec2& p : m.contour_O) model_T.push_back(apply(T, p));
    const PolylineIndex model_index(model_T);
    for (const Vec2& p : model_T) {
      const double d = nearest_on(truth_points, p).distance_m;
      sum += d * d;
      worst = std::max(worst, d);
    }
    double back = 0;
    if (!model_T.empty()) {
      for (const Vec2& q : coarse_points) {
        const double a = std::atan2(q.y - T.y_m, q.x - T.x_m) - T.theta_rad;  // polar angle in O_est
        bool covered = false;
        for (const double ca : m.contour_angle)
          if (std::abs(wrap_pi(ca - a)) <= deg_to_rad(m.o.contour_bin_deg)) { covered = true; break; }
        if (covered) back = std::max(back, nearest_on(model_index, q).distance_m);
      }
    }
    e["shape"] = {{"rms_m", model_T.empty() ? json(nullptr) : json(std::sqrt(sum / static_cast<double>(model_T.size())))},
                  {"max_m", model_T.empty() ? json(nullptr) : json(worst)},
                  {"hausdorff_m", model_T.empty() ? json(nullptr) : json(std::max(worst, back))},
                  {"points", model_T.size()}};
    // curvature along the surface
    double s_raw = 0, s_smooth = 0, s_bg = 0;
    int n = 0, n_bg = 0;
    if (m.have_output) {
      for (int i = 0; i < r.num_curvature; ++i) {
        const haptex_curvature_sample& c = r.curvature[i];
        if (!std::isfinite(c.curvature_1_m)) continue;
        const Nearest q = nearest_on(truth_points, apply(T, to_vec(c.p_O)));
        const double raw = tc.curvature_1_m[q.index];
        const double smooth = smoothed_truth(tc, q.index, 2e-3);
        s_raw += (c.curvature_1_m - raw) * (c.curvature_1_m - raw);
        s_smooth += (c.curvature_1_m - smooth) * (c.curvature_1_m - smooth);
        ++n;
        bool near_feature = false;
        for (const TruthItem& t : items) near_feature = near_feature || norm(sub(t.p_O, tc.points_O[q.index])) < 5e-3 + 0.5 * t.width_m;
        if (!near_feature) {
          s_bg += (c.curvature_1_m - smooth) * (c.curvature_1_m - smooth);
          ++n_bg;
        }
      }
    }
    e["curvature"] = {{"rms_error_1_m", n ? json(std::sqrt(s_smooth / n)) : json(nullptr)},
                      {"rms_error_raw_1_m", n ? json(std::sqrt(s_raw / n)) : json(nullptr)},
                      {"rms_error_away_from_features_1_m", n_bg ? json(std::sqrt(s_bg / n_bg)) : json(nullptr)},
                      {"samples", n},
                      {"note", "against the true curvature averaged over ±2 mm (raw: unsmoothed); "
                               "away from features: > 5 mm + half a width from every true feature"}};
    e["features"] = score_features([&](int i) { return apply(T, to_vec(r.features[i].p_O)); });
    return e;
  };
  j["as_estimated"] = evaluate(T_final);
  j["aligned"] = evaluate(T_best);
  // each feature where it was first seen, with the poses of that moment (the truth's from
  // record_truth_for_scoring): what the sensing found, apart from the frame's later drift
  if (!m.truth_history.empty() && m.have_output) {
    auto true_pose_at = [&](double t_s) {
      auto it = std::lower_bound(m.truth_history.begin(), m.truth_history.end(), t_s,
                                 [](const std::pair<double, haptex_pose2>& a, double t) { return a.first < t; });
      if (it == m.truth_history.end()) --it;
      return it->second;
    };
    json fs = score_features([&](int i) {
      const haptex_feature& f = r.features[i];
      const Impl::Sighting* best = nullptr;
      for (const Impl::Sighting& sg : m.sightings)
        if (sg.kind == f.kind && norm(sub(sg.p_O, to_vec(f.p_O))) < 1e-6) best = &sg;
      const haptex_pose2 X_b = best ? best->X_WO_b : m.X_WO_b;
      const haptex_pose2 X_t = best ? true_pose_at(best->time_s) : X_WO_true_now;
      return apply_inverse(X_t, apply(X_b, to_vec(f.p_O)));
    });
    fs["note"] = "each feature mapped with the builder's frame and the true pose at the update that first reported it";
    j["at_first_sighting"] = std::move(fs);
  }

  // radius (round objects) and the estimator's own account
  const bool round = truth.shape == ObjectShape::sphere || truth.shape == ObjectShape::disc;
  json rad;
  rad["estimate_m"] = m.have_output ? finite_or_null(r.radius_m) : json(nullptr);
  rad["sigma_m"] = m.have_output ? finite_or_null(r.radius_sigma_m) : json(nullptr);
  rad["usable"] = m.have_output && r.usable != 0;
  if (round) {
    rad["true_m"] = truth.radius_m;
    rad["error_rel"] = m.have_output ? finite_or_null((r.radius_m - truth.radius_m) / truth.radius_m) : json(nullptr);
  }
  const double kappa = m.have_output ? r.curvature_1_m : kNaN;
  rad["curvature_1_m"] = finite_or_null(kappa);
  rad["curvature_sigma_1_m"] = m.have_output ? finite_or_null(r.curvature_sigma_1_m) : json(nullptr);
  rad["curvature_predicted_sigma_1_m"] = m.have_output ? finite_or_null(r.curvature_predicted_sigma_1_m) : json(nullptr);
  rad["arc_used_m"] = m.have_output ? finite_or_null(r.arc_length_used_m) : json(nullptr);
  rad["samples_used"] = m.have_output ? r.samples_used : 0;
  j["radius"] = std::move(rad);

  // friction: the truth is the pad–object pair's kinetic coefficient (the product), weighted by
  // where the sliding samples were taken
  std::array<long, 2> sliding{0, 0};
  for (const haptex_estimator_sample& s : m.samples)
    if (s.flags & HAPTEX_SAMPLE_SLIDING) ++sliding[static_cast<size_t>(s.finger & 1)];
  const std::array<double, 2> mu_true{m.tip_mu_k[0] * truth.friction_kinetic, m.tip_mu_k[1] * truth.friction_kinetic};
  const double total = static_cast<double>(sliding[0] + sliding[1]);
  const double mu_t = total > 0 ? (static_cast<double>(sliding[0]) * mu_true[0] + static_cast<double>(sliding[1]) * mu_true[1]) / total
                                 : 0.5 * (mu_true[0] + mu_true[1]);
  const double mu_e = m.have_output && r.friction_usable ? r.mu_k : kNaN;
  j["friction"] = {{"mu_k_estimate", finite_or_null(mu_e)},
                   {"mu_k_sigma", m.have_output ? finite_or_null(r.mu_k_sigma) : json(nullptr)},
                   {"mu_k_true", mu_t},
                   {"mu_k_true_by_finger", {mu_true[0], mu_true[1]}},
                   {"error", finite_or_null(mu_e - mu_t)},
                   {"error_rel", finite_or_null((mu_e - mu_t) / mu_t)},
                   {"samples", m.have_output ? r.friction_samples : 0}};
  j["coverage"] = m.coverage;
  return j;
}

json ObjectModelBuilder::object_model_json() const {
  const Impl& m = *impl_;
  const haptex_estimator_output& r = *m.out;
  json j;
  j["schema"] = "haptex.object_model/1";
  j["frame"] = "O_est: the hand's estimate of the object frame (rotation from the holding contacts' rolling, "
               "position from the contacts); never the ground truth";
  j["frame_W_final"] = {{"x_m", m.X_WO_b.x_m}, {"y_m", m.X_WO_b.y_m}, {"theta_rad", m.X_WO_b.theta_rad}};
  j["estimator"] = {{"name", m.estimator_name},
                    {"version", m.estimator_version},
                    {"usable", m.have_output && r.usable != 0},
                    {"updates", m.updates},
                    {"wall_time_s", m.estimator_wall_s},
                    {"message", m.last_error.empty() ? m.last_message : m.last_error}};
  json contour = json::array(), cs = json::array();
  for (size_t i = 0; i < m.contour_O.size(); ++i) {
    contour.push_back(vec_json(m.contour_O[i]));
    cs.push_back(finite_or_null(i < m.contour_s.size() ? m.contour_s[i] : kNaN));
  }
  j["contour_O"] = std::move(contour);
  j["contour_s_m"] = std::move(cs);
  j["perimeter_m"] = m.coverage > 0.98 ? finite_or_null(m.perimeter_m) : json(nullptr);
  j["coverage"] = m.coverage;
  json curv = json::array();
  json feats = json::array();
  if (m.have_output) {
    for (int i = 0; i < r.num_curvature; ++i) {
      const haptex_curvature_sample& c = r.curvature[i];
      curv.push_back({{"s_m", finite_or_null(c.arc_length_m)},
                      {"kappa_1_m", finite_or_null(c.curvature_1_m)},
                      {"sigma_1_m", finite_or_null(c.sigma_1_m)},
                      {"p_O", vec_json(to_vec(c.p_O))},
                      {"segment", c.segment},
                      {"finger", c.finger == 0 ? "left" : "right"}});
    }
    for (int i = 0; i < r.num_features; ++i) {
      const haptex_feature& f = r.features[i];
      feats.push_back({{"type", kind_name(f.kind)},
                       {"convexity", f.convexity == HAPTEX_FEATURE_CONCAVE ? "concave" : "convex"},
                       {"s_m", finite_or_null(f.arc_length_m)},
                       {"p_O", vec_json(to_vec(f.p_O))},
                       {"height_m", finite_or_null(f.height_m)},
                       {"width_m", finite_or_null(f.width_m)},
                       {"turning_deg", finite_or_null(rad_to_deg(f.turning_rad))},
                       {"score", finite_or_null(f.score)},
                       {"evidence", evidence_json(f.evidence)}});
    }
  }
  j["curvature"] = std::move(curv);
  const bool have = m.have_output;
  j["radius"] = {{"radius_m", have ? finite_or_null(r.radius_m) : json(nullptr)},
                 {"sigma_m", have ? finite_or_null(r.radius_sigma_m) : json(nullptr)},
                 {"curvature_1_m", have ? finite_or_null(r.curvature_1_m) : json(nullptr)},
                 {"sigma_1_m", have ? finite_or_null(r.curvature_sigma_1_m) : json(nullptr)},
                 {"predicted_sigma_1_m", have ? finite_or_null(r.curvature_predicted_sigma_1_m) : json(nullptr)},
                 {"arc_used_m", have ? finite_or_null(r.arc_length_used_m) : json(nullptr)},
                 {"samples_used", have ? r.samples_used : 0},
                 {"usable", have && r.usable != 0}};
  j["features"] = std::move(feats);
  j["friction"] = {{"mu_k", have ? finite_or_null(r.mu_k) : json(nullptr)},
                   {"sigma", have ? finite_or_null(r.mu_k_sigma) : json(nullptr)},
                   {"samples", have ? r.friction_samples : 0},
                   {"usable", have && r.friction_usable != 0}};
  long still = 0, sliding = 0, tactile = 0;
  std::vector<int> segs;
  for (const haptex_estimator_sample& s : m.samples) {
    still += (s.flags & HAPTEX_SAMPLE_STILL) ? 1 : 0;
    sliding += (s.flags & HAPTEX_SAMPLE_SLIDING) ? 1 : 0;
    tactile += (s.flags & HAPTEX_SAMPLE_TACTILE) ? 1 : 0;
  }
  j["samples"] = {{"kept", m.samples.size()},
                  {"still", still},
                  {"still_segments", m.next_segment},
                  {"sliding", sliding},
                  {"tactile", tactile}};
  return j;
}

}  // namespace haptex
