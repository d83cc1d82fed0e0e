#include "runner/exploration.h"

#include "core/build_info.h"
#include "core/errors.h"
#include "core/rng.h"
#include "grasp/friction_margin.h"
#include "grasp/grasp_stability.h"
#include "objects/objects.h"
#include "phase/phase_machine.h"
#include "runner/box_tracker.h"
#include "runner/object_model.h"
#include "runner/output_files.h"
#include "runner/run_stats.h"
#include "runner/sensor_set.h"
#include "runner/tick.h"
#include "runner/dynamic_sensor_stats.h"
#include "runner/slip_truth.h"
#include "runner/tactile_scoring.h"
#include "runner/stick_slip_monitor.h"
#include "world/world.h"

#include <haptex/exploration_plan.hpp>
#include <haptex/exploration_task.hpp>
#include <haptex/finger_kinematics.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <vector>

namespace haptex {

namespace {

namespace kin = haptex::kinematics;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint64_t kControllerStream = 1;
constexpr uint64_t kPlannerStream = 2;
constexpr double kAtLimitTolerance_rad = 0.5 * kPi / 180.0;  // time-at-limit metric (as trial.cc)
// A fingertip counts as out of contact only after this long without touching (Bullet drops and
// re-creates manifold points from tick to tick while a soft pad rolls).
constexpr double kContactLossDebounce_s = 0.03;
// A phase's goal counts as reached this long after its planned motion has ended (settling).
constexpr double kGoalSettle_s = 0.15;
// The cycle starts once both fingertips have touched for this long (the squeeze has settled)...
constexpr double kAcquireSettle_s = 0.05;
// ... or at the latest this long after the trial start, touching or not.
constexpr double kAcquireTimeout_s = 0.5;
// Grasp margins are evaluated every this many ticks (5 ms at 1 kHz: well inside the time a
// grasp takes to change; phases last hundreds of ticks).
constexpr long kMarginEveryTicks = 5;
// A phase 1 planned to turn the object less than this is stalled (its workspace is used up).
const double kStalledRotation_rad = 2.0 * kPi / 180.0;
// A grasp whose required contact is missing gets this margin (certainly lost, finite for JSON).
const double kNoGraspMargin_rad = -kPi / 2;
const char* kFingerNames[2] = {"left", "right"};

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }
Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 add(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 scale(Vec2 a, double s) { return {a.x * s, a.y * s}; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 to_vec(haptex_vec2 v) { return {v.x, v.y}; }
haptex_vec2 to_c(Vec2 v) { return {v.x, v.y}; }

// What the hand senses of its contacts with the object in one tick (the tactile and force
// sensing the paper's hand has), without the object's true pose.
struct Sensed {
  std::array<bool, 2> tip_touch{false, false};  // this tick
  std::array<Vec2, 2> p_WC_tip{};                // force-weighted contact point on the object
  std::array<Vec2, 2> n_out_W_tip{};             // outward object normal there
  std::array<double, 2> tip_normal_N{0, 0};
  std::array<double, 2> tip_tangential_N{0, 0};
  std::array<Vec2, 2> f_tip_on_object_W{};
  std::array<int, 2> link_contacts{0, 0};
  // A pad can touch the object in two places whose normals differ (a ridge beside the contact):
  // its contacts split into up to two patches (normals within kPatchSpread_rad of the heaviest
  // contact's, and the rest), each a force-weighted point and normal, for the grasp analysis.
  std::array<int, 2> tip_patches{0, 0};
  std::array<std::array<Vec2, 2>, 2> p_WC_patch{};
  std::array<std::array<Vec2, 2>, 2> n_out_W_patch{};
  bool palm_touch = false;
  Vec2 p_WC_palm{};
  double palm_normal_N = 0.0;
  Vec2 f_palm_on_object_W{};
};

constexpr double kPatchSpread_rad = 10.0 * kPi / 180.0;

Sensed sense(const haptex_world_view& view) {
  Sensed s;
  struct Acc {
    double w = 0;
    Vec2 p{}, n{};
    int count = 0;
  };
  Acc tip[2], palm;
  // each tip's contacts, for the patches (fixed storage: the steady tick allocates nothing)
  struct TipContact {
    Vec2 p, n_out;
    double w;
  };
  constexpr int kMaxTipContacts = 16;
  std::array<std::array<TipContact, kMaxTipContacts>, 2> tip_contacts;
  std::array<int, 2> num_tip_contacts{0, 0};
  for (int i = 0; i < view.num_contacts; ++i) {
    const haptex_contact& c = view.contacts[i];
    const bool object_is_a = c.body_a.kind == HAPTEX_BODY_OBJECT;
    const bool object_is_b = c.body_b.kind == HAPTEX_BODY_OBJECT;
    if (!object_is_a && !object_is_b) continue;
    if (c.normal_force_N <= 0.0 && c.penetration_m <= 0.0) continue;  // speculative, unloaded
    const haptex_body_ref& other = object_is_a ? c.body_b : c.body_a;
    const double sign = object_is_a ? 1.0 : -1.0;
    const Vec2 n = to_vec(c.n_W);
    const Vec2 t{-n.y, n.x};
    const Vec2 f = scale(add(scale(n, c.normal_force_N), scale(t, c.tangential_force_N)), sign);
    // n_W points from b into a: into the object when the object is a.
    const Vec2 n_out = scale(n, -sign);
    const Vec2 p = to_vec(object_is_a ? c.p_W_on_a : c.p_W_on_b);
    const double w = std::max(c.normal_force_N, 1e-6);
    Acc* acc = nullptr;
    if (other.kind == HAPTEX_BODY_FINGER_LINK && other.finger >= 0 && other.finger < 2) {
      if (other.link == HAPTEX_JOINTS_PER_FINGER - 1) {
        acc = &tip[other.finger];
        int& k = num_tip_contacts[static_cast<size_t>(other.finger)];
        if (k < kMaxTipContacts) tip_contacts[static_cast<size_t>(other.finger)][static_cast<size_t>(k++)] = {p, n_out, w};
        s.tip_normal_N[other.finger] += c.normal_force_N;
        s.tip_tangential_N[other.finger] += sign * c.tangential_force_N;
        s.f_tip_on_object_W[other.finger] = add(s.f_tip_on_object_W[other.finger], f);
      } else {
        s.link_contacts[other.finger] += 1;
      }
    } else if (other.kind == HAPTEX_BODY_PALM) {
      acc = &palm;
      s.palm_normal_N += c.normal_force_N;
      s.f_palm_on_object_W = add(s.f_palm_on_object_W, f);
    }
    if (!acc) continue;
    acc->w += w;
    acc->p = add(acc->p, scale(p, w));
    acc->n = add(acc->n, scale(n_out, w));
    acc->count += 1;
  }
  for (int f = 0; f < 2; ++f) {
    if (tip[f].count == 0) continue;
    s.tip_touch[f] = true;
    s.p_WC_tip[f] = scale(tip[f].p, 1.0 / tip[f].w);
    const double nn = norm(tip[f].n);
    s.n_out_W_tip[f] = nn > 0 ? scale(tip[f].n, 1.0 / nn) : Vec2{0, 1};
    // patches: around the heaviest contact's normal, and the rest
    const auto& cs = tip_contacts[static_cast<size_t>(f)];
    const int n_cs = num_tip_contacts[static_cast<size_t>(f)];
    int heaviest = 0;
    for (int i = 1; i < n_cs; ++i)
      if (cs[static_cast<size_t>(i)].w > cs[static_cast<size_t>(heaviest)].w) heaviest = i;
    const Vec2 n_main = cs[static_cast<size_t>(heaviest)].n_out;
    Acc patch[2];
    for (int i = 0; i < n_cs; ++i) {
      const TipContact& c = cs[static_cast<size_t>(i)];
      Acc& a = patch[dot(c.n_out, n_main) >= std::cos(kPatchSpread_rad) ? 0 : 1];
      a.w += c.w;
      a.p = add(a.p, scale(c.p, c.w));
      a.n = add(a.n, scale(c.n_out, c.w));
      a.count += 1;
    }
    if (patch[1].count == 0) {  // one patch: the tip's contact as above
      s.tip_patches[f] = 1;
      s.p_WC_patch[f][0] = s.p_WC_tip[f];
      s.n_out_W_patch[f][0] = s.n_out_W_tip[f];
    } else {
      s.tip_patches[f] = 2;
      for (int k = 0; k < 2; ++k) {
        s.p_WC_patch[f][k] = scale(patch[k].p, 1.0 / patch[k].w);
        const double pn = norm(patch[k].n);
        s.n_out_W_patch[f][k] = pn > 0 ? scale(patch[k].n, 1.0 / pn) : s.n_out_W_tip[f];
      }
    }
  }
  if (palm.count > 0) {
    s.palm_touch = true;
    s.p_WC_palm = scale(palm.p, 1.0 / palm.w);
  }
  return s;
}


nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int task_phase_of(ExplorationPhase p) {
  switch (p) {
    case ExplorationPhase::phase1: return HAPTEX_TASK_PHASE1;
    case ExplorationPhase::phase2: return HAPTEX_TASK_PHASE2;
    case ExplorationPhase::phase3: return HAPTEX_TASK_PHASE3;
    case ExplorationPhase::terminated: break;
  }
  return HAPTEX_TASK_NONE;
}

// The sensed fingertip contacts, as the task hands them to the controller.
void fill_task_contacts(haptex_task& task, const std::array<bool, 2>& in_contact,
                        const std::array<Vec2, 2>& p_WC, const std::array<Vec2, 2>& n_out) {
  for (int f = 0; f < 2; ++f) {
    task.tip_in_contact[f] = in_contact[static_cast<size_t>(f)] ? 1 : 0;
    task.p_WC_tip[f] = to_c(p_WC[static_cast<size_t>(f)]);
    task.n_C_W_tip[f] = to_c(n_out[static_cast<size_t>(f)]);
  }
}

// Perimeter coverage on the true contour, in 1 mm arc-length bins, per fingertip.
class Coverage {
 public:
  explicit Coverage(const ObjectConfig& object) {
    contour_ = true_contour(object, 2.5e-4);
    num_bins_ = std::max(1, static_cast<int>(std::ceil(contour_.perimeter_m / 1e-3)));
    for (auto& b : bins_) b.assign(static_cast<size_t>(num_bins_), 0);
  }
  // p_WC on the object surface; X_WO the object's true pose (scoring uses the truth).
  void touch(int finger, Vec2 p_WC, const haptex_pose2& X_WO) {
    const long best = nearest_sample(p_WC, X_WO);
    if (best < 0) return;  // not on the surface
    const int bin = std::min(num_bins_ - 1, static_cast<int>(contour_.arc_length_m[static_cast<size_t>(best)] / 1e-3));
    bins_[static_cast<size_t>(finger)][static_cast<size_t>(bin)] = 1;
  }
  // Where p_WC (on the object surface) lies along the true contour; NaN when it is not within
  // 3 mm of it. X_WO: the object's true pose.
  double arc_length_at(Vec2 p_WC, const haptex_pose2& X_WO) const {
    const long best = nearest_sample(p_WC, X_WO);
    return best < 0 ? std::numeric_limits<double>::quiet_NaN() : contour_.arc_length_m[static_cast<size_t>(best)];
  }
  const TrueContour& contour() const { return contour_; }
  double fraction(int finger) const {
    long n = 0;
    for (const char b : bins_[static_cast<size_t>(finger)]) n += b;
    return static_cast<double>(n) / num_bins_;
  }
  double fraction_any() const {
    long n = 0;
    for (int i = 0; i < num_bins_; ++i) n += (bins_[0][static_cast<size_t>(i)] || bins_[1][static_cast<size_t>(i)]) ? 1 : 0;
    return static_cast<double>(n) / num_bins_;
  }
  double perimeter_m() const { return contour_.perimeter_m; }
  int num_bins() const { return num_bins_; }

 private:
  // The contour sample nearest to p_WC, or -1 when none is within 3 mm.
  long nearest_sample(Vec2 p_WC, const haptex_pose2& X_WO) const {
    const double c = std::cos(X_WO.theta_rad), s = std::sin(X_WO.theta_rad);
    const Vec2 d{p_WC.x - X_WO.x_m, p_WC.y - X_WO.y_m};
    const Vec2 p_O{c * d.x + s * d.y, -s * d.x + c * d.y};
    size_t best = 0;
    double best_d2 = kInf;
    for (size_t i = 0; i < contour_.points_O.size(); ++i) {
      const double dx = contour_.points_O[i].x - p_O.x, dy = contour_.points_O[i].y - p_O.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    if (contour_.points_O.empty() || best_d2 > 3e-3 * 3e-3) return -1;
    return static_cast<long>(best);
  }

  TrueContour contour_;
  int num_bins_ = 1;
  std::array<std::vector<char>, 2> bins_;
};

// A box model counts as standing on a corner (not lying on a face) beyond this tilt.
constexpr double kBoxTilted_rad = 1.0 * kPi / 180.0;
// An ellipse model counts as leaning (its palm support not below its centre) beyond this offset.
constexpr double kEllipseTilted_m = 1e-3;

PhaseMachineConfig phase_config(const ExplorationConfig& e) {
  PhaseMachineConfig c;
  c.direction = e.direction == ExplorationDirection::clockwise ? RotationDirection::clockwise
                                                               : RotationDirection::counter_clockwise;
  c.hysteresis.start_margin_rad = deg_to_rad(e.start_margin_deg);
  c.hysteresis.stop_margin_rad = deg_to_rad(e.stop_margin_deg);
  c.startup_duration_s = e.startup_duration_s;
  c.phase_time_limit_s = e.phase_time_limit_s;
  c.workspace_limit_margin_rad = deg_to_rad(e.workspace_limit_margin_deg);
  c.max_consecutive_bypasses = e.max_consecutive_bypasses;
  c.phase1_palm_contact = e.phase1_palm_contact;
  return c;
}

// The exploration state between ticks.
class Explorer {
 public:
  Explorer(const ExperimentConfig& config, const haptex_world_view& view)
      : e_(config.exploration),
        view_(view),
        palm_enabled_(config.scene.hand.palm.enabled),
        box_(config.exploration.object_model.shape == PlannerModelShape::box),
        ellipse_(config.exploration.object_model.shape == PlannerModelShape::ellipse),
        shaped_(box_ || ellipse_),
        shape_(ellipse_ ? TrackedShape::ellipse : TrackedShape::rectangle),
        half_{0.5 * config.exploration.object_model.size_m.x, 0.5 * config.exploration.object_model.size_m.y},
        tracker_(BoxTrackerConfig{half_, shape_}) {
    // the circle the centre is first placed with (c = p - R n) and the contact travel is timed on:
    // a box's inscribed one, an ellipse's of equal area
    R_ = box_ ? std::min(half_.x, half_.y) : ellipse_ ? std::sqrt(half_.x * half_.y) : e_.object_model.radius_m;
    mass_ = e_.object_model.mass_kg > 0 ? e_.object_model.mass_kg : view.object_mass_kg;
    rotation_sign_ = e_.direction == ExplorationDirection::clockwise ? -1.0 : 1.0;
  }

  // ---- 1. sense
  void sense_tick(double h) {
    const Sensed now = sense(view_);
    for (int f = 0; f < 2; ++f) {
      if (now.tip_touch[f]) {
        since_touch_s_[f] = 0;
        p_WC_[f] = now.p_WC_tip[f];
        n_out_[f] = now.n_out_W_tip[f];
        patches_[f] = now.tip_patches[f];
        p_WC_patch_[f] = now.p_WC_patch[f];
        n_out_patch_[f] = now.n_out_W_patch[f];
      } else {
        since_touch_s_[f] += h;
      }
      ever_touched_[f] = ever_touched_[f] || now.tip_touch[f];
      in_contact_[f] = ever_touched_[f] && since_touch_s_[f] < kContactLossDebounce_s;
    }
    sensed_ = now;
    // the model's centre from each sensed contact: c = p − R n_out
    Vec2 sum{};
    int k = 0;
    for (int f = 0; f < 2; ++f)
      if (now.tip_touch[f]) {
        sum = add(sum, sub(now.p_WC_tip[f], scale(now.n_out_W_tip[f], R_)));
        ++k;
      }
    if (now.palm_touch) {
      sum = add(sum, Vec2{now.p_WC_palm.x, now.p_WC_palm.y + R_});
      ++k;
    }
    estimate_valid_ = k > 0;
    if (k > 0) {
      const Vec2 c = scale(sum, 1.0 / k);
      if (has_centre_) {
        const Vec2 v = scale(sub(c, c_), 1.0 / h);
        v_c_ = add(scale(v_c_, 0.9), scale(v, 0.1));  // low-pass: contact points jitter
      }
      c_ = c;
      has_centre_ = true;
    }
    // orientation from the holding fingers' contact velocities (no slip at a holding contact)
    double omega_sum = 0;
    int n_omega = 0;
    for (int f = 0; f < 2; ++f) {
      if (!now.tip_touch[f] || !roles_.finger_holds[static_cast<size_t>(f)]) continue;
      const haptex_finger_state& finger = view_.fingers[f];
      const haptex_pose2 X = kin::distal_link_pose_W(finger, kin::joint_positions_rad(finger));
      const double cs = std::cos(X.theta_rad), sn = std::sin(X.theta_rad);
      const Vec2 d = sub(now.p_WC_tip[f], Vec2{X.x_m, X.y_m});
      const haptex_vec2 p_L2P{cs * d.x + sn * d.y, -sn * d.x + cs * d.y};
      const kin::Jacobian3 J = kin::distal_point_jacobian_W(finger, p_L2P);
      Vec2 v{};
      for (int j = 0; j < 3; ++j) {
        v.x += J[0][j] * finger.qd_rad_s[j];
        v.y += J[1][j] * finger.qd_rad_s[j];
      }
      const Vec2 r = sub(now.p_WC_tip[f], c_);
      const double r2 = dot(r, r);
      if (r2 < 1e-8) continue;
      omega_sum += cross(r, sub(v, v_c_)) / r2;
      ++n_omega;
    }
    const double omega = n_omega ? omega_sum / n_omega : 0.0;
    omega_est_ = 0.8 * omega_est_ + 0.2 * omega;
    theta_est_ += omega_est_ * h;
    if (shaped_) track_box(h);
  }

  // A box or ellipse model: its pose, orientation included, from every point where the hand
  // touches the object this tick (box_tracker.h), in place of the circle's estimate above. The
  // first touch starts it at the circle estimate's centre and orientation 0 (the model's axes
  // along W).
  void track_box(double h) {
    std::array<Vec2, BoxTracker::kMaxPoints> points, normals;
    std::array<haptex_body_ref, BoxTracker::kMaxPoints> body_of{};
    std::array<double, BoxTracker::kMaxPoints> weight{};
    int n = 0;
    for (int i = 0; i < view_.num_contacts && n < BoxTracker::kMaxPoints; ++i) {
      const haptex_contact& c = view_.contacts[i];
      const bool object_is_a = c.body_a.kind == HAPTEX_BODY_OBJECT;
      if (!object_is_a && c.body_b.kind != HAPTEX_BODY_OBJECT) continue;
      if (c.normal_force_N <= 0.0 && c.penetration_m <= 0.0) continue;  // speculative, unloaded
      const haptex_body_ref& other = object_is_a ? c.body_b : c.body_a;
      if (other.kind != HAPTEX_BODY_FINGER_LINK && other.kind != HAPTEX_BODY_PALM) continue;
      // n_W points from b into a: into the object when it is a
      const Vec2 nrm = scale(to_vec(c.n_W), object_is_a ? -1.0 : 1.0);
      const Vec2 p = to_vec(object_is_a ? c.p_W_on_a : c.p_W_on_b);
      if (ellipse_) {
        // one point per touching body, force-weighted: on a curved surface a soft pad's (or the
        // palm's) few contact points lie anywhere on a patch several mm wide, and where on the
        // ellipse the contact is is what shows its turn
        int k = 0;
        while (k < n && !(body_of[static_cast<size_t>(k)].kind == other.kind &&
                          body_of[static_cast<size_t>(k)].finger == other.finger &&
                          body_of[static_cast<size_t>(k)].link == other.link))
          ++k;
        const double w = std::max(c.normal_force_N, 1e-6);
        if (k == n) {
          body_of[static_cast<size_t>(n)] = other;
          weight[static_cast<size_t>(n)] = 0.0;
          points[static_cast<size_t>(n)] = Vec2{};
          normals[static_cast<size_t>(n)] = Vec2{};
          ++n;
        }
        const size_t s = static_cast<size_t>(k);
        points[s] = add(points[s], scale(p, w));
        normals[s] = add(normals[s], scale(nrm, w));
        weight[s] += w;
        continue;
      }
      normals[static_cast<size_t>(n)] = nrm;
      points[static_cast<size_t>(n++)] = p;
    }
    if (ellipse_) {
      for (int k = 0; k < n; ++k) {
        const size_t s = static_cast<size_t>(k);
        points[s] = scale(points[s], 1.0 / weight[s]);
        const double len = std::hypot(normals[s].x, normals[s].y);
        normals[s] = len > 0.0 ? scale(normals[s], 1.0 / len) : Vec2{0.0, 1.0};
      }
    }
    if (!tracker_started_) {
      if (n == 0 || !has_centre_) return;
      tracker_.reset(c_, 0.0);
      tracker_started_ = true;
      box_c_ = c_;
      box_theta_ = 0.0;
    }
    tracker_.update(points.data(), normals.data(), n);
    const Vec2 c = tracker_.centre_W_m();
    const double theta = tracker_.theta_W_rad();
    v_box_ = add(scale(v_box_, 0.9), scale(scale(sub(c, box_c_), 1.0 / h), 0.1));  // low-pass
    omega_box_ = 0.8 * omega_box_ + 0.2 * (theta - box_theta_) / h;
    box_c_ = c;
    box_theta_ = theta;
    c_ = c;
    v_c_ = v_box_;
    theta_est_ = theta;
    omega_est_ = omega_box_;
    estimate_valid_ = true;
  }

  // A box model's lowest corner now, of two level ones the one on the side it turns to (clockwise:
  // +x); phase 1 pivots it there.
  // An ellipse's lowest point (it rolls on the palm: the point moves as it turns).
  Vec2 pivot_corner_W() const { return BoxTracker::lowest_corner_W(c_, theta_est_, half_, -rotation_sign_, shape_); }
  // Whether the model leans on its palm support (a box on a corner, an ellipse not on an axis):
  // the palm's support then is not below the centre.
  bool tilted_on_palm() const {
    if (ellipse_) return std::abs(pivot_corner_W().x - c_.x) > kEllipseTilted_m;
    return std::abs(BoxTracker::tilt_from_face_rad(theta_est_)) > kBoxTilted_rad;
  }

  haptex_object_estimate estimate() const {
    haptex_object_estimate o{};
    o.X_WO = {c_.x, c_.y, theta_est_};
    o.V_WO = {v_c_.x, v_c_.y, omega_est_};
    o.radius_m = R_;
    o.mass_kg = mass_;
    o.valid = estimate_valid_ ? 1 : 0;
    o.orientation_measured = shaped_ && tracker_started_ ? 1 : 0;
    o.box_half_extents_m = shaped_ ? to_c(half_) : haptex_vec2{0.0, 0.0};
    o.model_shape = box_ ? HAPTEX_MODEL_BOX : ellipse_ ? HAPTEX_MODEL_ELLIPSE : HAPTEX_MODEL_CIRCLE;
    return o;
  }

  // ---- grasp margins (friction margin under gravity and the moving finger's push)
  GraspContact tip_grasp_contact(int f) const {
    return GraspContact{p_WC_[f], scale(n_out_[f], -1.0), e_.planner_mu};
  }
  // The tip's contacts for the grasp analysis: its one contact, or its two patches (a pad that
  // also touches a feature beside the contact is held by both). Returns how many it wrote.
  int add_tip_grasp_contacts(int f, GraspContact* out) const {
    if (patches_[f] < 2) {
      out[0] = tip_grasp_contact(f);
      return 1;
    }
    for (int k = 0; k < 2; ++k)
      out[k] = GraspContact{p_WC_patch_[f][static_cast<size_t>(k)], scale(n_out_patch_[f][static_cast<size_t>(k)], -1.0), e_.planner_mu};
    return 2;
  }
  GraspContact palm_grasp_contact() const {
    // measured when touching, else where the model would touch the palm
    const Vec2 p = sensed_.palm_touch ? sensed_.p_WC_palm : Vec2{c_.x, view_.palm_top_y_m};
    return GraspContact{p, Vec2{0, 1}, e_.planner_mu};
  }
  // warm start of each phase's grasp margin (the same margins, fewer LPs: friction_margin.h)
  mutable std::array<FrictionMarginWarmStart, 3> margin_warm_{};
  double margin_of(std::span<const GraspContact> contacts, Vec2 extra_force_W, Vec2 extra_at_W,
                   FrictionMarginWarmStart* warm = nullptr) const {
    ObjectWrench w = gravity_wrench(mass_, Vec2{view_.gravity_W_m_s2.x, view_.gravity_W_m_s2.y}, c_, c_);
    w.f_W_N = add(w.f_W_N, extra_force_W);
    w.tau_R_Nm += cross(sub(extra_at_W, c_), extra_force_W);
    FrictionMarginOptions opt;
    opt.f_max_N = e_.grasp_max_force_N;
    opt.p_WR_m = c_;
    opt.rho_m = R_;
    opt.tolerance_rad = 1e-6;
    opt.warm_start = warm;
    const FrictionMargin m = friction_margin(contacts, w, opt);
    if (!m.valid) return kNoGraspMargin_rad;
    return std::max(m.margin_rad, kNoGraspMargin_rad);
  }
  // Margin of the grasp of `phase` at the current configuration. `measured_push`: the moving
  // finger's push is its measured force (current grasp) or the nominal normal force (prediction).
  double grasp_margin(ExplorationPhase phase, bool measured_push) const {
    if (phase == ExplorationPhase::phase1) {
      if (!in_contact_[0] || !in_contact_[1]) return kNoGraspMargin_rad;
      GraspContact cs[4];
      int n = add_tip_grasp_contacts(0, cs);
      n += add_tip_grasp_contacts(1, cs + n);
      return margin_of(std::span<const GraspContact>(cs, static_cast<size_t>(n)), Vec2{}, c_, &margin_warm_[0]);
    }
    if (!palm_enabled_) return kNoGraspMargin_rad;
    const int holder = phase == ExplorationPhase::phase2 ? 0 : 1;
    const int mover = 1 - holder;
    if (!in_contact_[holder]) return kNoGraspMargin_rad;
    GraspContact cs[3];
    int n = add_tip_grasp_contacts(holder, cs);
    cs[n++] = palm_grasp_contact();
    Vec2 push{}, at = c_;
    if (in_contact_[mover]) {
      push = measured_push ? sensed_.f_tip_on_object_W[mover]
                           : scale(n_out_[mover], -e_.normal_force_N);
      at = p_WC_[mover];
    }
    const std::span<const GraspContact> grasp(cs, static_cast<size_t>(n));
    const double with_push = margin_of(grasp, push, at, &margin_warm_[static_cast<size_t>(phase)]);
    // A box's (an ellipse's) holder and palm must hold it by themselves: the moving finger's push
    // can have a moment about the corner (point) it stands on that keeps it up, but the finger
    // moves on (a circle's push, along a normal through its centre, holds nothing up).
    if (shaped_) return std::min(with_push, margin_of(grasp, Vec2{}, c_));
    return with_push;
  }

  // The holding grasp's margin at the end of the planned motion, on the model: in phase 1 both
  // contacts rolled by the planned rotation (a round pad's contact moves round the model by
  // Δθ·R/(R + r), a flat pad's stays), in phases 2/3 with the moving finger's nominal push at its
  // planned final contact. Feeds the phase machine's predicted loss of stability.
  double predicted_final_margin(ExplorationPhase phase, double planned_rotation_rad,
                                double final_contact_angle_O_rad) const {
    if (phase == ExplorationPhase::phase1) {
      if (!in_contact_[0] || !in_contact_[1]) return kNoGraspMargin_rad;
      GraspContact cs[2];
      for (int f = 0; f < 2; ++f) {
        const haptex_finger_state& finger = view_.fingers[f];
        const Vec2 d = sub(p_WC_[f], c_);
        double a = std::atan2(d.y, d.x);
        if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0)
          a += planned_rotation_rad * R_ / (R_ + finger.tip_radius_m);
        cs[f] = GraspContact{add(c_, scale(unit_at(a), R_)), scale(unit_at(a), -1.0), e_.planner_mu};
      }
      return margin_of(cs, Vec2{}, c_);
    }
    if (!palm_enabled_) return kNoGraspMargin_rad;
    const int holder = phase == ExplorationPhase::phase2 ? 0 : 1;
    if (!in_contact_[holder]) return kNoGraspMargin_rad;
    GraspContact cs[3];
    int n = add_tip_grasp_contacts(holder, cs);
    cs[n++] = palm_grasp_contact();
    const Vec2 u = unit_at(final_contact_angle_O_rad + theta_est_);
    return margin_of(std::span<const GraspContact>(cs, static_cast<size_t>(n)), scale(u, -e_.normal_force_N),
                     add(c_, scale(u, R_)));
  }

  // ---- workspace: joint margins, and the pad's own extent (a contact at the pad's edge)
  double joint_margin(int f) const { return kin::workspace_margin_rad(view_.fingers[f]); }
  // Where the contact sits on finger f's pad, as a fraction of the half width (0 at the centre).
  double pad_position(int f) const {
    const haptex_finger_state& finger = view_.fingers[f];
    const haptex_pose2 X_WT = kin::tip_pose_W(finger);
    const Vec2 y_T{-std::sin(X_WT.theta_rad), std::cos(X_WT.theta_rad)};
    if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0) {
      const Vec2 a = to_vec(kin::tip_arc_centre_W(finger));
      const Vec2 d = sub(p_WC_[f], a);
      const double along = std::asin(std::clamp(dot(d, y_T) / finger.tip_radius_m, -1.0, 1.0));
      const double edge = std::asin(std::min(1.0, finger.tip_half_width_m / finger.tip_radius_m));
      return along / edge;
    }
    return dot(sub(p_WC_[f], Vec2{X_WT.x_m, X_WT.y_m}), y_T) / finger.tip_half_width_m;
  }
  // A flat pad lying flush on a box's face: its contact points span at least half the pad's
  // width. Its contact is the whole pad, never "at its edge" (where the force-weighted point may
  // wander as the load shifts between the ends).
  bool pad_flush_on_box(int f) const {
    const haptex_finger_state& finger = view_.fingers[f];
    if (!box_ || finger.tip_shape == HAPTEX_TIP_ROUND) return false;
    const haptex_pose2 X_WT = kin::tip_pose_W(finger);
    const Vec2 y_T{-std::sin(X_WT.theta_rad), std::cos(X_WT.theta_rad)};
    double lo = kInf, hi = -kInf;
    for (int i = 0; i < view_.num_contacts; ++i) {
      const haptex_contact& c = view_.contacts[i];
      if (!haptex::exploration::is_pad_contact(c, f) || (c.normal_force_N <= 0.0 && c.penetration_m <= 0.0)) continue;
      const Vec2 p = to_vec(c.body_a.kind == HAPTEX_BODY_OBJECT ? c.p_W_on_a : c.p_W_on_b);
      const double y = dot(sub(p, Vec2{X_WT.x_m, X_WT.y_m}), y_T);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    return hi - lo >= finger.tip_half_width_m;
  }
  // The contact lies in the outer 15 % of the pad's half width (its arc, on a round pad).
  bool contact_at_pad_edge(int f) const {
    if (!in_contact_[f] || pad_flush_on_box(f)) return false;
    return std::abs(pad_position(f)) > 0.85;
  }

  // Contact angle of finger f around the model, in the object (model) frame.
  double contact_angle_O(int f) const {
    const Vec2 d = sub(p_WC_[f], c_);
    return std::atan2(d.y, d.x) - theta_est_;
  }

  const ExplorationConfig& e_;
  const haptex_world_view& view_;
  bool palm_enabled_;
  bool box_ = false;      // the planner's model is a box: its pose comes from track_box()
  bool ellipse_ = false;  // an ellipse: likewise
  bool shaped_ = false;   // either
  TrackedShape shape_ = TrackedShape::rectangle;
  Vec2 half_{};           // the box's half size, the ellipse's semi-axes
  BoxTracker tracker_;
  bool tracker_started_ = false;
  Vec2 box_c_{}, v_box_{};
  double box_theta_ = 0.0, omega_box_ = 0.0;
  double R_ = 0.02, mass_ = 0.0, rotation_sign_ = -1.0;
  Sensed sensed_{};
  std::array<double, 2> since_touch_s_{kInf, kInf};
  std::array<bool, 2> ever_touched_{false, false};
  std::array<bool, 2> in_contact_{false, false};
  std::array<Vec2, 2> p_WC_{}, n_out_{};
  std::array<int, 2> patches_{1, 1};
  std::array<std::array<Vec2, 2>, 2> p_WC_patch_{}, n_out_patch_{};
  Vec2 c_{}, v_c_{};
  bool has_centre_ = false, estimate_valid_ = false;
  double theta_est_ = 0.0, omega_est_ = 0.0;
  PhaseRoles roles_{};
};

}  // namespace

TrialSummary run_exploration_trial(const ExperimentConfig& config, const PluginRegistry& registry,
                                   const TrialOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ExplorationConfig& ex = config.exploration;

  // ---- set-up (may throw) -------------------------------------------------------------
  const DiscoveredPlugin& controller_plugin = registry.require(config.controller, HAPTEX_KIND_CONTROLLER);
  const ResolvedParams controller_params = ResolvedParams::resolve(*controller_plugin.descriptor, config.controller);
  const DiscoveredPlugin& planner_plugin = registry.require(ex.planner, HAPTEX_KIND_PLANNER);
  const ResolvedParams planner_params = ResolvedParams::resolve(*planner_plugin.descriptor, ex.planner);
  const DiscoveredPlugin& estimator_plugin = registry.require(ex.estimator, HAPTEX_KIND_ESTIMATOR);
  const ResolvedParams estimator_params = ResolvedParams::resolve(*estimator_plugin.descriptor, ex.estimator);
  PhaseMachine machine(phase_config(ex));  // throws ConfigError for a bad config

  const bool write = !options.run_directory.empty();
  const std::string dir = options.run_directory;
  if (write) make_directories(dir);
  {
    std::map<std::string, std::string> provenance = {
        {"haptex_version", haptex_version()},
        {"compiler", compiler_id()},
        {"build", build_type()},
        {"controller_plugin_version", controller_plugin.descriptor->version},
        {"controller_plugin_library", controller_plugin.library_path},
        {"planner_plugin_version", planner_plugin.descriptor->version},
        {"planner_plugin_library", planner_plugin.library_path},
        {"estimator_plugin_version", estimator_plugin.descriptor->version},
        {"estimator_plugin_library", estimator_plugin.library_path},
    };
    ExperimentConfig resolved = config;
    // every declared parameter of every plugin (controller, sensors, planner) with its value
    add_declared_params(resolved, [&](const PluginChoice& c, haptex_plugin_kind k) {
      return ResolvedParams::resolve(*registry.require(c, k).descriptor, c).as_text();
    });
    if (write) write_file_atomically(dir + "/config.resolved.yaml", resolved_yaml(resolved, provenance));
  }

  World world(config.scene);
  Rng trial_rng(config.seed);
  Rng controller_rng = trial_rng.fork(kControllerStream);
  Rng planner_rng = trial_rng.fork(kPlannerStream);
  PluginInstance controller = PluginInstance::create(controller_plugin, controller_params);
  PluginInstance planner = PluginInstance::create(planner_plugin, planner_params);
  SensorSet sensors(config, registry, trial_rng);
  if (write) sensors.open_tactile_log(dir);
  Coverage coverage(config.scene.object);
  SlipTruth slip_truth = [&coverage] {
    std::vector<double> features_m;
    for (const TrueFeature& feature : coverage.contour().features) features_m.push_back(feature.arc_length_m);
    return SlipTruth(SlipTruthConfig{}, std::move(features_m), coverage.perimeter_m());
  }();
  // what the hand learns about the object from touch (object_model.json, summary "object_model")
  PluginInstance estimator = PluginInstance::create(estimator_plugin, estimator_params);
  ObjectModelBuilder object_model(config, &estimator);
  // stick-slip of each fingertip from its tangential and normal force (events.jsonl)
  StickSlipMonitorConfig stick_slip_config;
  stick_slip_config.sample_period_s = config.scene.world.time_step_s;
  StickSlipMonitor stick_slip(stick_slip_config);
  // tactile images scored against the exact contact (summary.json) and their sharpness (timeseries)
  std::unique_ptr<ObjectDistanceField> truth_field;
  int tactile_sensor = -1;
  for (size_t i = 0; i < config.sensors.size() && tactile_sensor < 0; ++i)
    if (config.sensors[i].name == "haptex.sensor.tactile_array") tactile_sensor = static_cast<int>(i);
  if (tactile_sensor >= 0) truth_field = std::make_unique<ObjectDistanceField>(build_object_geometry(config.scene.object));
  std::array<TactileLocalisationScore, 2> tactile_score;
  std::array<PadContactScorer, 2> pad_truth;  // (per finger: its rays are kept from tick to tick)

  EventLog events;
  CsvWriter timeseries;
  if (write) events.open(dir + "/events.jsonl");

  std::vector<std::string> columns = {
      "time_s", "tick", "phase", "ramp_weight", "object_x_m", "object_y_m", "object_theta_rad",
      "est_x_m", "est_y_m", "est_theta_rad", "model_x_m", "model_y_m", "model_theta_rad", "hold_margin_deg", "next_margin_deg",
      "bypass_margin_deg", "palm_normal_force_N"};
  for (const char* f : kFingerNames) {
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
      columns.push_back(std::string(f) + "_q" + std::to_string(j) + "_rad");
      columns.push_back(std::string(f) + "_tau" + std::to_string(j) + "_Nm");
    }
    for (const char* suffix : {"_tip_x_m", "_tip_y_m", "_tip_theta_rad", "_tip_normal_force_N",
                               "_tip_tangential_force_N", "_workspace_margin_deg", "_link_contacts"})
      columns.push_back(std::string(f) + suffix);
  }
  std::string reset_error = controller.reset(world.view());
  if (reset_error.empty()) reset_error = sensors.reset(world.view());
  // Step 1 of tick 0: sensors read the initial state.
  if (reset_error.empty()) reset_error = sensors.sense(world.view());
  const std::string planner_reset_error = planner.reset(world.view());
  const size_t first_sensor_column = columns.size();
  for (const std::string& c : sensors.channel_columns()) columns.push_back(c);
  // The stick-slip detector reads what the hand measures: the fingertip force sensor's tangential
  // and normal force when the experiment has one (its noise and bandwidth included), else the
  // world's contact forces on the pads.
  // (index in sensors.channel_columns() of the first `plugin` sensor's "<finger>_<name>", or -1)
  auto channel_of = [&](const char* plugin, const std::string& name) {
    std::array<int, 2> index{-1, -1};
    for (size_t i = 0; i < config.sensors.size(); ++i) {
      if (config.sensors[i].name != plugin) continue;
      const std::vector<std::string>& cc = sensors.channel_columns();
      for (int f = 0; f < 2; ++f)
        for (size_t c = 0; c < cc.size(); ++c)
          if (cc[c] == "sensor" + std::to_string(i) + "_" + kFingerNames[f] + "_" + name)
            index[static_cast<size_t>(f)] = static_cast<int>(c);
      break;
    }
    return index;
  };
  const std::array<int, 2> measured_tangential_channel = channel_of("haptex.sensor.fingertip_force", "force_tangential_N");
  const std::array<int, 2> measured_normal_channel = channel_of("haptex.sensor.fingertip_force", "force_normal_N");
  std::vector<double> sensor_values(sensors.channel_columns().size(), 0.0);
  // The object model's feature evidence reads the dynamic skin sensor's measured acceleration
  // (the first haptex.sensor.dynamic, when the experiment has one).
  const std::array<int, 2> measured_skin_accel_channel = channel_of("haptex.sensor.dynamic", "skin_accel_m_s2");
  // the dynamic skin sensors near features and elsewhere (summary.json "dynamic_sensors")
  DynamicSensorStats dynamic_stats = [&] {
    std::vector<std::string> names;
    for (const PluginChoice& s : config.sensors) names.push_back(s.name);
    std::vector<double> features_m;
    for (const TrueFeature& feature : coverage.contour().features) features_m.push_back(feature.arc_length_m);
    return DynamicSensorStats(names, sensors.channel_columns(), std::move(features_m), coverage.perimeter_m());
  }();
  const bool stick_slip_from_sensor = measured_tangential_channel[0] >= 0 || measured_tangential_channel[1] >= 0;
  const bool read_sensor_values = stick_slip_from_sensor || dynamic_stats.active() ||
                                  measured_skin_accel_channel[0] >= 0 || measured_skin_accel_channel[1] >= 0;
  const size_t first_sharpness_column = columns.size();
  if (tactile_sensor >= 0)
    for (const char* f : kFingerNames)
      for (const char* suffix : {"_tactile_peak_to_mean", "_tactile_elongation", "_tactile_peak_fraction"})
        columns.push_back(std::string(f) + suffix);
  const haptex_channels* channels = controller.channels();
  const int num_channels = channels ? std::clamp<int>(channels->count, 0, HAPTEX_MAX_CHANNELS) : 0;
  for (int i = 0; i < num_channels; ++i)
    columns.push_back(std::string("controller_") +
                      (channels->names[i] ? channels->names[i] : ("channel" + std::to_string(i))));
  if (write) timeseries.open(dir + "/timeseries.csv", columns);
  std::vector<double> row(columns.size(), kNaN);

  const haptex_world_view& view = world.view();
  events.write(event_json(view, "trial_start",
                          {{"seed", config.seed},
                           {"experiment", config.name},
                           {"controller", config.controller.name},
                           {"planner", ex.planner.name},
                           {"direction", ex.direction == ExplorationDirection::clockwise ? "clockwise"
                                                                                          : "counter_clockwise"}}));

  // ---- the loop (nothing below throws) ------------------------------------------------------
  const double h = config.scene.world.time_step_s;
  const long total_ticks = std::max(1L, std::lround(config.duration_s / h));
  const haptex_pose2 X_WO_initial = view.X_WO;
  Explorer x(config, view);

  std::string status = "completed";
  std::string reason = "duration reached";
  if (!reset_error.empty() || !planner_reset_error.empty()) {
    status = "failed";
    reason = reset_error.empty() ? planner_reset_error : reset_error;
  }

  haptex_task task{};
  task.struct_size = sizeof(haptex_task);
  task.moving_finger = -1;
  haptex_commands commands{};
  haptex_controller_input input{};
  input.view = &view;
  input.rng = controller_rng.c_handle();
  input.task = &task;

  // the running phase's plan
  haptex_planner_output plan{};
  double phase_start_theta_est = 0.0;
  Vec2 phase_start_centre{};
  Vec2 pivot_W{}, pivot_centre_W{};  // box model, phase 1 on the palm: the corner it turns about
  double move_start_angle_O = 0.0, move_duration_s = 0.0, move_pad_offset_m = 0.0;
  std::array<double, 2> margin_at_phase_start{kInf, kInf};
  std::array<double, 2> ws_min_in_phase{kInf, kInf};
  std::array<double, 2> pad_at_phase_start{0.0, 0.0};
  uint64_t phase_index = 0;
  bool need_plan = true;
  bool acquired = false;
  double predicted_margin_rad = kNaN;  // the holding grasp at the end of the planned motion
  int stalled_phase1s = 0;  // consecutive phase 1s that could plan (almost) no rotation
  bool stalled = false;
  std::array<double, 3> margins_now{kNoGraspMargin_rad, kNoGraspMargin_rad, kNoGraspMargin_rad};  // hold, next, bypass
  ExplorationPhase phase_of_margins = ExplorationPhase::phase1;  // the phase margins_now was computed for
  double both_touching_s = 0.0;
  Vec2 home_centre{};  // phase 1 brings the object back to where the grasp was made
  // where the first grasp touched the object (world angles about the model centre): a moving
  // finger goes back there, and return_overshoot_deg beyond, to regain its workspace
  std::array<double, 2> home_contact_angle_W{0.0, kPi};

  Stat hold_margin_stat, next_margin_stat;
  long ticks_below_stop = 0, ticks_at_limit = 0, ticks_with_link_contacts = 0, ticks_measured = 0;
  long grasp_lost_events = 0;
  double min_hold_margin = kInf;
  std::array<Stat, 2> normal_force_moving;
  std::array<Stat, 2> normal_force_sq_error;  // (measured − normal_force_N)², while moving
  nlohmann::json phases_log = nlohmann::json::array();
  nlohmann::json bypass_log = nlohmann::json::array();  // transition 4s and whether they recovered
  int pending_bypass = -1;
  double phase_start_time = 0.0, phase_start_theta_true = X_WO_initial.theta_rad;
  double theta_true_unwrapped = X_WO_initial.theta_rad, last_theta_true = X_WO_initial.theta_rad;
  bool rotation_goal_reached = false;
  std::array<bool, 2> tip_in_contact_logged{false, false};
  const double stop_after_rad = deg_to_rad(ex.stop_after_rotation_deg);
  const double stop_margin_rad = deg_to_rad(ex.stop_margin_deg);

  long tick = 0;
  for (; status == "completed" && tick < total_ticks; ++tick) {
    if (interrupt_requested()) {
      status = "interrupted";
      reason = "interrupted by signal";
      break;
    }
    // ---- 1. sense
    x.sense_tick(h);
    const ExplorationPhase phase_now = machine.phase();
    const PhaseRoles roles_now = PhaseMachine::roles(phase_now, ex.phase1_palm_contact);

    // The cycle starts once the initial grasp is made (both fingertips touch and the squeeze has
    // settled; tick 0 sees no contacts yet) or after kAcquireTimeout_s, whichever is first.
    if (!acquired) {
      both_touching_s = (x.in_contact_[0] && x.in_contact_[1]) ? both_touching_s + h : 0.0;
      acquired = both_touching_s >= kAcquireSettle_s || view.time_s >= kAcquireTimeout_s;
      if (!acquired) {
        task.phase = HAPTEX_TASK_PHASE1;
        task.phase_index = 0;
        for (int f = 0; f < 2; ++f) task.finger_holds[f] = 1;
        task.moving_finger = -1;
        task.palm_contact = ex.phase1_palm_contact ? 1 : 0;
        task.ramp_weight = 1.0;
        task.object = x.estimate();
        fill_task_contacts(task, x.in_contact_, x.p_WC_, x.n_out_);
        task.X_WO_target = task.object.X_WO;
        task.V_WO_target = {0, 0, 0};
        task.internal_force_N = ex.internal_force_N;
        task.hold_force_N = ex.hold_force_N;
        task.normal_force_N = ex.normal_force_N;
        commands = haptex_commands{};
        const std::string err = controller.step(&input, &commands);
        const StepReport rep = err.empty() ? world.step(commands) : StepReport{false, err};
        if (!rep.ok) {
          status = "failed";
          reason = rep.reason;
          break;
        }
        continue;
      }
      events.write(event_json(view, "grasp_acquired", {{"left", x.in_contact_[0]}, {"right", x.in_contact_[1]}}));
      home_centre = x.c_;
      for (int f = 0; f < 2; ++f) {
        const Vec2 d = sub(x.p_WC_[f], x.c_);
        home_contact_angle_W[f] = std::atan2(d.y, d.x);
      }
      phase_start_time = view.time_s;
    }
    // ---- 2. phase machine (measurements of the current phase)
    PhaseMeasurement m;
    m.time_s = view.time_s;
    bool pad_edge = false;
    for (int f = 0; f < 2; ++f) {
      const double margin = x.joint_margin(f);
      ws_min_in_phase[f] = std::min(ws_min_in_phase[f], margin);
      // A finger that starts a phase at a limit and moves away from it is not "at" it: only a
      // margin that shrank during this phase ends the phase.
      const bool approached = margin < margin_at_phase_start[f] - deg_to_rad(0.5);
      m.workspace_margin_rad[f] = approached ? margin : std::max(margin, deg_to_rad(ex.workspace_limit_margin_deg) + 1e-6);
      // (likewise a contact that starts at a pad's edge and moves away from it)
      const bool pad_approached = std::abs(x.pad_position(f)) > std::abs(pad_at_phase_start[f]) + 0.05;
      if (roles_now.workspace_counts[static_cast<size_t>(f)] && x.contact_at_pad_edge(f) && pad_approached &&
          view.time_s - phase_start_time > ex.startup_duration_s)
        pad_edge = true;
    }
    m.moving_finger_at_limit = pad_edge;
    // During a phase's start-up the measured push still holds the previous phase's forces being
    // ramped out: the holding grasp is judged with the nominal push until the start-up is over.
    const bool in_startup = view.time_s - phase_start_time < ex.startup_duration_s;
    const ExplorationPhase next = PhaseMachine::nominal_next(phase_now, machine.config().direction);
    const ExplorationPhase bypass = PhaseMachine::bypass_target(phase_now, machine.config().direction);
    // The three friction-margin LPs are half the cost of a tick: they run at the rate the phase
    // machine needs (every kMarginEveryTicks ticks, and on a phase's first tick), not every tick.
    // (and whenever the phase changed: the margins of the previous phase's grasps say nothing
    // about this one's, and a stale low one would end the new phase at once)
    if (need_plan || tick % kMarginEveryTicks == 0 || phase_now != phase_of_margins) {
      phase_of_margins = phase_now;
      margins_now[0] = x.grasp_margin(phase_now, !in_startup);
      margins_now[1] = x.grasp_margin(next, false);
      margins_now[2] = x.grasp_margin(bypass, false);
    }
    m.hold_margin_rad = margins_now[0];
    m.predicted_hold_margin_rad = predicted_margin_rad;
    m.next_grasp_margin_rad = margins_now[1];
    m.bypass_grasp_margin_rad = margins_now[2];
    const double t_in_phase = view.time_s - phase_start_time;
    if (phase_now == ExplorationPhase::phase1) {
      const double planned_end = ex.startup_duration_s + std::abs(plan.object_rotation_rad) /
                                                             std::max(1e-6, std::abs(plan.object_rotation_rate_rad_s));
      m.goal_reached = !need_plan && t_in_phase > planned_end + kGoalSettle_s;
    } else {
      m.goal_reached = !need_plan && t_in_phase > ex.startup_duration_s + move_duration_s + kGoalSettle_s;
    }
    const PhaseStepOutput out = machine.step(m);
    if (out.status == PhaseStepStatus::failed) {
      status = "failed";
      reason = std::string("phase machine: ") + out.message;
      break;
    }
    if (out.transitioned) {
      const PhaseTransition& tr = out.transition;
      if (tr.event == PhaseEndEvent::grasp_lost) ++grasp_lost_events;
      nlohmann::json rec = {{"from", to_string(tr.from)},
                            {"to", to_string(tr.to)},
                            {"end_event", to_string(tr.event)},
                            {"bypass", tr.is_bypass},
                            {"figure2_label", tr.figure2_label},
                            {"reason", tr.reason},
                            {"detail", tr.detail},
                            {"time_in_phase_s", tr.time_in_phase_s},
                            {"hold_margin_deg", finite_or_null(rad_to_deg(tr.hold_margin_rad))},
                            {"next_grasp_margin_deg", finite_or_null(rad_to_deg(tr.next_grasp_margin_rad))},
                            {"bypass_grasp_margin_deg", finite_or_null(rad_to_deg(m.bypass_grasp_margin_rad))},
                            {"workspace_margin_deg", {rad_to_deg(x.joint_margin(0)), rad_to_deg(x.joint_margin(1))}},
                            {"pad_edge", pad_edge}};
      events.write(event_json(view, tr.to == ExplorationPhase::terminated ? "exploration_terminated"
                                                                         : "phase_transition",
                              rec));
      nlohmann::json ph = {{"phase", to_string(tr.from)},
                           {"start_s", phase_start_time},
                           {"duration_s", tr.time_in_phase_s},
                           {"end_event", to_string(tr.event)},
                           {"object_rotation_deg", rad_to_deg(theta_true_unwrapped - phase_start_theta_true)},
                           {"planned_rotation_deg", tr.from == ExplorationPhase::phase1 ? nlohmann::json(rad_to_deg(plan.object_rotation_rad)) : nlohmann::json(nullptr)},
                           {"region", plan.region},
                           {"min_workspace_margin_deg", {rad_to_deg(ws_min_in_phase[0]), rad_to_deg(ws_min_in_phase[1])}},
                           // the holding grasp's margin: predicted at the phase start for its end, and realised
                           {"predicted_final_margin_deg", finite_or_null(rad_to_deg(predicted_margin_rad))},
                           {"hold_margin_at_end_deg", finite_or_null(rad_to_deg(m.hold_margin_rad))}};
      phases_log.push_back(ph);
      // Did the cycle recover from a bypass? The phase a bypass led into counts as recovered when
      // it ends by reaching its goal or its workspace (not by losing the grasp, not terminated).
      if (pending_bypass >= 0) {
        const bool recovered = tr.to != ExplorationPhase::terminated &&
                               (tr.event == PhaseEndEvent::goal_reached || tr.event == PhaseEndEvent::workspace_limit);
        bypass_log[static_cast<size_t>(pending_bypass)]["recovered"] = recovered;
        bypass_log[static_cast<size_t>(pending_bypass)]["next_phase_end"] = to_string(tr.event);
        pending_bypass = -1;
      }
      if (tr.is_bypass) {
        bypass_log.push_back({{"t_s", view.time_s}, {"from", to_string(tr.from)}, {"to", to_string(tr.to)},
                              {"reason", tr.reason}, {"recovered", tr.to != ExplorationPhase::terminated ? nlohmann::json(nullptr) : nlohmann::json(false)}});
        if (tr.to != ExplorationPhase::terminated) pending_bypass = static_cast<int>(bypass_log.size()) - 1;
      }
      need_plan = true;
      phase_start_time = view.time_s;
      phase_start_theta_true = theta_true_unwrapped;
    }
    if (machine.terminated()) {
      status = "terminated";
      reason = machine.termination_reason();
      break;
    }
    x.roles_ = out.roles;

    // ---- planning at the start of each phase, from the model
    if (need_plan) {
      need_plan = false;
      ++phase_index;
      for (int f = 0; f < 2; ++f) {
        margin_at_phase_start[f] = x.joint_margin(f);
        pad_at_phase_start[f] = x.in_contact_[f] ? x.pad_position(f) : 0.0;
        ws_min_in_phase[f] = margin_at_phase_start[f];
      }
      haptex_planner_input pin{};
      pin.view = &view;
      pin.rng = planner_rng.c_handle();
      pin.phase = task_phase_of(out.phase);
      pin.moving_finger = out.roles.moving_finger;
      pin.direction = ex.direction == ExplorationDirection::clockwise ? 0 : 1;
      pin.object = x.estimate();
      pin.mu = ex.planner_mu;
      for (int f = 0; f < 2; ++f) {
        pin.tip_in_contact[f] = x.in_contact_[f] ? 1 : 0;
        pin.p_WC_tip[f] = to_c(x.p_WC_[f]);
        pin.n_C_W_tip[f] = to_c(x.n_out_[f]);
      }
      pin.max_object_rotation_rad = deg_to_rad(ex.max_phase1_rotation_deg);
      if (out.roles.moving_finger >= 0) {
        const int mf = out.roles.moving_finger;
        pin.start_contact_angle_O_rad = x.contact_angle_O(mf);
        // Phase 1 carried the moving finger's contact along with the rotation; the finger goes
        // back against the rotation, to where the first grasp touched and return_overshoot_deg
        // beyond, so that the next phase 1 has its workspace again (at most contact_travel_deg).
        const double world_angle = pin.start_contact_angle_O_rad + x.theta_est_;
        const double against = -x.rotation_sign_;
        const double goal_W = home_contact_angle_W[static_cast<size_t>(mf)] + against * deg_to_rad(ex.return_overshoot_deg);
        const double travel = std::clamp(against * wrap_pi(goal_W - world_angle), 0.0, deg_to_rad(ex.contact_travel_deg));
        pin.goal_contact_angle_O_rad = pin.start_contact_angle_O_rad + against * travel;
      }
      // the running estimate from touch replaces the initial model's radius once it is usable
      // (the centre stays the runner's, whose radius is the initial model's: feeding the
      // estimate into it as well measured worse on the square)
      const PlannerModel learned = object_model.model_for_planner();
      if (ex.plan_with_estimate && learned.from_data && !x.shaped_) pin.object.radius_m = learned.radius_m;
      // a box turned on the palm pivots about its lowest corner on the side it turns to
      pivot_W = x.pivot_corner_W();
      pivot_centre_W = x.c_;
      if (x.shaped_ && x.tracker_started_ && out.phase == ExplorationPhase::phase1 && out.roles.palm_contact) {
        pin.p_W_palm_pivot = to_c(pivot_W);
        pin.palm_pivot_valid = 1;
      }
      plan = haptex_planner_output{};
      plan.region = HAPTEX_PLANNER_NO_REGION;
      const std::string perr = planner.step(&pin, &plan);
      if (!perr.empty()) {
        status = "failed";
        reason = perr;
        break;
      }
      // A phase 1 that can plan (almost) no rotation, cycle after cycle, means the workspace
      // left no stable grasp that turns the object: the cycle would repeat without end.
      if (out.phase == ExplorationPhase::phase1) {
        stalled_phase1s = std::abs(plan.object_rotation_rad) < kStalledRotation_rad ? stalled_phase1s + 1 : 0;
        if (stalled_phase1s > ex.max_consecutive_bypasses) {
          stalled = true;
          status = "terminated";
          reason = "no stable grasp within the workspace";
          events.write(event_json(view, "exploration_terminated",
                                  {{"from", "phase1"},
                                   {"reason", reason},
                                   {"detail", std::to_string(stalled_phase1s) +
                                                  " phase 1s in a row could plan less than 2 deg of rotation"}}));
          break;
        }
      }
      phase_start_theta_est = x.theta_est_;
      phase_start_centre = x.c_;
      // with the palm holding, the object is meant to rest on it (phase 1 may have lifted it)
      const double resting_height_m = x.shaped_ ? BoxTracker::support_height_m(x.theta_est_, x.half_, x.shape_) : x.R_;
      if (out.roles.palm_holds) phase_start_centre.y = std::min(phase_start_centre.y, view.palm_top_y_m + resting_height_m);
      if (out.roles.moving_finger >= 0) {
        move_start_angle_O = pin.start_contact_angle_O_rad;
        const int mf = out.roles.moving_finger;
        // a flat pad also slides back to centre itself on the contact
        const haptex_finger_state& finger = view.fingers[mf];
        move_pad_offset_m = 0.0;
        if (finger.tip_shape != HAPTEX_TIP_ROUND) {
          const haptex_pose2 X_WT = kin::tip_pose_W(finger);
          move_pad_offset_m = dot(sub(x.p_WC_[mf], Vec2{X_WT.x_m, X_WT.y_m}),
                                  Vec2{-std::sin(X_WT.theta_rad), std::cos(X_WT.theta_rad)});
        }
        // the contact goes round the model at the planner's speed; a flat pad re-centres itself
        // on the contact at pad_recentre_speed_m_s (the contact speed when 0), whichever takes longer
        const double travel_m = std::abs(plan.final_contact_angle_O_rad - move_start_angle_O) * x.R_;
        const double recentre_speed = ex.pad_recentre_speed_m_s > 0 ? ex.pad_recentre_speed_m_s : plan.contact_speed_m_s;
        move_duration_s = plan.contact_speed_m_s > 0
                              ? std::max(travel_m / plan.contact_speed_m_s, std::abs(move_pad_offset_m) / recentre_speed)
                              : 0.0;
      }
      predicted_margin_rad = x.predicted_final_margin(out.phase, plan.object_rotation_rad, plan.final_contact_angle_O_rad);
      events.write(event_json(view, "phase_start",
                              {{"phase", to_string(out.phase)},
                               {"phase_index", phase_index},
                               {"planned_rotation_deg", rad_to_deg(plan.object_rotation_rad)},
                               {"predicted_final_margin_deg", finite_or_null(rad_to_deg(predicted_margin_rad))},
                               {"planned_rotation_rate_deg_s", rad_to_deg(plan.object_rotation_rate_rad_s)},
                               {"start_contact_angle_O_deg", rad_to_deg(pin.start_contact_angle_O_rad)},
                               {"final_contact_angle_O_deg", rad_to_deg(plan.final_contact_angle_O_rad)},
                               {"tip_theta_start_deg", rad_to_deg(plan.tip_theta_start_W_rad)},
                               {"tip_theta_final_deg", rad_to_deg(plan.tip_theta_final_W_rad)},
                               {"region", plan.region},
                               {"object_estimate", {x.c_.x, x.c_.y, x.theta_est_}}}));
    }

    // ---- the task for this tick
    task.phase = task_phase_of(out.phase);
    task.phase_index = phase_index;
    for (int f = 0; f < 2; ++f) task.finger_holds[f] = out.roles.finger_holds[static_cast<size_t>(f)] ? 1 : 0;
    task.moving_finger = out.roles.moving_finger;
    task.palm_holds = out.roles.palm_holds ? 1 : 0;
    task.palm_contact = out.roles.palm_contact ? 1 : 0;
    task.ramp_weight = out.ramp_weight;
    task.time_in_phase_s = out.time_in_phase_s;
    task.object = x.estimate();
    fill_task_contacts(task, x.in_contact_, x.p_WC_, x.n_out_);
    task.palm_pivot_valid = 0;
    task.palm_pivot_tilted = 0;
    if (x.shaped_ && x.tracker_started_ && (out.roles.palm_holds || out.roles.palm_contact)) {
      // a box pivots on one corner for the whole phase 1; an ellipse rolls, on its lowest point now
      const Vec2 corner = out.phase == ExplorationPhase::phase1 && x.box_ ? pivot_W : x.pivot_corner_W();
      task.p_W_palm_pivot = to_c(corner);
      task.palm_pivot_valid = 1;
      task.palm_pivot_tilted = x.tilted_on_palm() ? 1 : 0;
    }
    task.internal_force_N = ex.internal_force_N;
    task.hold_force_N = ex.hold_force_N;
    task.normal_force_N = ex.normal_force_N;
    const double t_move = std::max(0.0, out.time_in_phase_s - ex.startup_duration_s);
    if (out.phase == ExplorationPhase::phase1) {
      const double rate = std::abs(plan.object_rotation_rate_rad_s);
      const double turned = std::min(std::abs(plan.object_rotation_rad), rate * t_move);
      const double sign = plan.object_rotation_rad < 0 ? -1.0 : 1.0;
      const bool moving = turned < std::abs(plan.object_rotation_rad);
      task.X_WO_target = {home_centre.x, home_centre.y, phase_start_theta_est + sign * turned};
      if (x.box_ && task.palm_contact) {  // the centre turns about the pivot corner on the palm
        const double a = sign * turned, cs = std::cos(a), sn = std::sin(a);
        const Vec2 r = sub(pivot_centre_W, pivot_W);
        task.X_WO_target.x_m = pivot_W.x + cs * r.x - sn * r.y;
        task.X_WO_target.y_m = pivot_W.y + sn * r.x + cs * r.y;
      } else if (x.ellipse_ && task.palm_contact) {  // rolled on the palm: its centre rises and falls
        task.X_WO_target.y_m = view.palm_top_y_m + BoxTracker::support_height_m(task.X_WO_target.theta_rad, x.half_, x.shape_);
      } else if (x.shaped_) {  // turned in the air about its centre: lifted as its lowest point drops
        task.X_WO_target.y_m += BoxTracker::support_height_m(task.X_WO_target.theta_rad, x.half_, x.shape_) -
                                BoxTracker::support_height_m(phase_start_theta_est, x.half_, x.shape_);
      }
      task.V_WO_target = {0.0, 0.0, moving && t_move > 0 ? sign * rate : 0.0};
    } else {
      const double s = move_duration_s > 0 ? std::clamp(t_move / move_duration_s, 0.0, 1.0) : 1.0;
      const double angle_O = move_start_angle_O + s * (plan.final_contact_angle_O_rad - move_start_angle_O);
      // in the frame the phase was planned in: the object is meant to stay put, and chasing a
      // drifting estimate would follow the drag of the moving finger
      const Vec2 n = unit_at(angle_O + phase_start_theta_est);
      task.contact_angle_O_rad = angle_O;
      task.p_WC_target = to_c(add(phase_start_centre, scale(n, x.R_)));
      task.n_C_W_target = to_c(n);
      if (x.shaped_) {  // on the model's surface where the ray at angle_O leaves it (as the planner has it)
        haptex_object_estimate planned = x.estimate();
        planned.X_WO = {phase_start_centre.x, phase_start_centre.y, phase_start_theta_est};
        const haptex::exploration::ModelSurfacePoint sp = haptex::exploration::model_surface_at(planned, angle_O);
        task.p_WC_target = sp.p_W;
        task.n_C_W_target = sp.n_W;
      }
      task.pad_offset_m = (1.0 - s) * move_pad_offset_m;
      task.tip_theta_W_target_rad = plan.tip_theta_start_W_rad + s * (plan.tip_theta_final_W_rad - plan.tip_theta_start_W_rad);
      task.X_WO_target = {phase_start_centre.x, phase_start_centre.y, phase_start_theta_est};
      task.V_WO_target = {0, 0, 0};
    }

    // ---- 3. controller, 4. physics, and step 1 of the next tick: the sensors on the new state
    {
      std::string tick_error = control_step_and_sense(controller, input, commands, world, sensors);
      if (!tick_error.empty()) {
        status = "failed";
        reason = std::move(tick_error);
        break;
      }
      // their channels, once, for what reads them below (the object model, the dynamic-sensor
      // statistics, the stick-slip detector)
      if (read_sensor_values) sensors.channel_values(sensor_values.data());
    }

    // ---- metrics of the new state
    theta_true_unwrapped += wrap_pi(view.X_WO.theta_rad - last_theta_true);
    last_theta_true = view.X_WO.theta_rad;
    const Sensed after = sense(view);
    {
      const haptex_tactile_frame* tactile[2] = {nullptr, nullptr};
      if (tactile_sensor >= 0)
        for (int f = 0; f < 2; ++f)
          tactile[f] = tactile_frame_of(sensors.output(static_cast<size_t>(tactile_sensor)), f);
      object_model.record_truth_for_scoring(view.time_s, view.X_WO);  // scoring only
      TickSample tick_sample =
          make_tick_sample(view, task, after.tip_touch, after.p_WC_tip, after.n_out_W_tip, after.f_tip_on_object_W,
                           after.palm_touch, after.p_WC_palm, after.f_palm_on_object_W, tactile[0], tactile[1]);
      for (int f = 0; f < 2; ++f)
        if (const int ch = measured_skin_accel_channel[static_cast<size_t>(f)]; ch >= 0)
          tick_sample.fingers[static_cast<size_t>(f)].skin_accel_m_s2 = sensor_values[static_cast<size_t>(ch)];
      const std::string model_error = object_model.add_tick(tick_sample);
      if (!model_error.empty()) {
        status = "failed";
        reason = model_error;
        break;
      }
    }
    // stick-slip of the sliding finger, while it slides (phase changes and start-up ramps move
    // the forces too, and are not stick-slip)
    for (int f = 0; f < 2; ++f) {
      if (out.roles.moving_finger != f || t_move <= 0) {
        slip_truth.unwatch(f);
        continue;
      }
      if (dynamic_stats.active()) {
        dynamic_stats.add(f, sensor_values.data(),
                          after.tip_touch[f] ? coverage.arc_length_at(after.p_WC_tip[f], view.X_WO)
                                             : std::numeric_limits<double>::quiet_NaN());
      }
      double tangential_N = after.tip_tangential_N[f], normal_N = after.tip_normal_N[f];
      const int t_ch = measured_tangential_channel[static_cast<size_t>(f)], n_ch = measured_normal_channel[static_cast<size_t>(f)];
      if (t_ch >= 0 && n_ch >= 0) {
        tangential_N = sensor_values[static_cast<size_t>(t_ch)];
        normal_N = sensor_values[static_cast<size_t>(n_ch)];
      }
      for (const StickSlipEvent& e : stick_slip.update(view.time_s, f, tangential_N, normal_N)) {
        events.write(event_json(view, "stick_slip", e.details()));
        slip_truth.add_detected(f, e.time_s);
      }
      // the truth beside it: the world's stick/slip state of this pad's pair with the object
      World::FrictionPair pair;
      const bool tracked = world.fingertip_friction_pair(f, pair);
      if (slip_truth.update(view.time_s, f, tracked, tracked && pair.slipping, tracked ? pair.transitions : 0)) {
        slip_truth.locate_onset(f, after.tip_touch[f] ? coverage.arc_length_at(after.p_WC_tip[f], view.X_WO)
                                                       : std::numeric_limits<double>::quiet_NaN());
        if (const SlipTruth::Onset* o = slip_truth.last_onset(f))
          events.write(event_json(view, "slip_onset_true",
                                  {{"finger", kFingerNames[f]},
                                   {"stick_before_s", finite_or_null(o->stick_before_s)},
                                   {"stick_slip", o->stick_slip},
                                   {"arc_length_m", finite_or_null(o->arc_length_m)},
                                   {"feature_distance_m", finite_or_null(o->feature_distance_m)}}));
      }
    }
    for (int f = 0; f < 2; ++f) {
      if (after.tip_touch[f]) coverage.touch(f, after.p_WC_tip[f], view.X_WO);
      if (after.tip_touch[f] != tip_in_contact_logged[f]) {
        tip_in_contact_logged[f] = after.tip_touch[f];
        events.write(event_json(view, after.tip_touch[f] ? "tip_contact_made" : "tip_contact_lost",
                                {{"finger", kFingerNames[f]}}));
      }
      if (out.roles.moving_finger == f && t_move > 0) {
        normal_force_moving[f].add(after.tip_normal_N[f]);
        const double e = after.tip_normal_N[f] - ex.normal_force_N;
        normal_force_sq_error[f].add(e * e);
      }
    }
    hold_margin_stat.add(m.hold_margin_rad);
    next_margin_stat.add(m.next_grasp_margin_rad);
    min_hold_margin = std::min(min_hold_margin, m.hold_margin_rad);
    ++ticks_measured;
    if (m.hold_margin_rad < stop_margin_rad) ++ticks_below_stop;
    bool at_limit = false;
    for (const haptex_finger_state& finger : view.fingers)
      at_limit = at_limit || kin::workspace_margin_rad(finger) < kAtLimitTolerance_rad;
    ticks_at_limit += at_limit ? 1 : 0;
    ticks_with_link_contacts += (after.link_contacts[0] + after.link_contacts[1]) > 0 ? 1 : 0;

    if (timeseries.enabled() && tick % config.output.timeseries_every_ticks == 0) {
      size_t k = 0;
      row[k++] = view.time_s;
      row[k++] = static_cast<double>(view.tick);
      row[k++] = task.phase;
      row[k++] = task.ramp_weight;
      row[k++] = view.X_WO.x_m;
      row[k++] = view.X_WO.y_m;
      row[k++] = theta_true_unwrapped;
      row[k++] = x.c_.x;
      row[k++] = x.c_.y;
      row[k++] = x.theta_est_;
      const haptex_pose2 X_WO_model = object_model.frame_W();  // θ accumulated, not wrapped
      row[k++] = X_WO_model.x_m;
      row[k++] = X_WO_model.y_m;
      row[k++] = X_WO_model.theta_rad;
      row[k++] = rad_to_deg(m.hold_margin_rad);
      row[k++] = rad_to_deg(m.next_grasp_margin_rad);
      row[k++] = rad_to_deg(m.bypass_grasp_margin_rad);
      row[k++] = after.palm_normal_N;
      for (int f = 0; f < 2; ++f) {
        const haptex_finger_state& finger = view.fingers[f];
        for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
          row[k++] = finger.q_rad[j];
          row[k++] = finger.tau_applied_Nm[j];
        }
        row[k++] = finger.X_WT.x_m;
        row[k++] = finger.X_WT.y_m;
        row[k++] = finger.X_WT.theta_rad;
        row[k++] = after.tip_normal_N[f];
        row[k++] = after.tip_tangential_N[f];
        row[k++] = rad_to_deg(kin::workspace_margin_rad(finger));
        row[k++] = after.link_contacts[f];
      }
      k = first_sensor_column;  // sensor channels, tactile sharpness, then the controller's
      sensors.channel_values(row.data() + k);
      k += sensors.channel_columns().size();
      if (tactile_sensor >= 0) {
        k = first_sharpness_column;
        for (int f = 0; f < 2; ++f) {
          const haptex_sensor_output& so = sensors.output(static_cast<size_t>(tactile_sensor));
          const haptex_tactile_frame* frame = nullptr;
          for (int i = 0; i < so.num_tactile; ++i)
            if (so.tactile[i].finger == f) frame = &so.tactile[i];
          ImageSharpness sh;
          if (frame && frame->in_contact) sh = image_sharpness(frame->pressure_Pa, frame->rows, frame->cols, frame->pitch_m);
          row[k++] = sh.peak_to_mean;
          row[k++] = sh.elongation;
          row[k++] = sh.peak_fraction;
          // localisation against the exact contact (about 800 rays: at the logging rate only)
          if (frame && frame->in_contact && truth_field)
            tactile_score[static_cast<size_t>(f)].add(frame->centroid_u_m, pad_truth[static_cast<size_t>(f)](*truth_field, view.fingers[f], view.X_WO));
        }
      }
      for (int i = 0; i < num_channels; ++i) row[k++] = channels->values[i];
      timeseries.write_row(row.data());
    }
    if (options.print_progress && tick % 1000 == 999) {
      std::fprintf(stderr, "\r  t = %.1f / %.1f s  %s  rotation %.0f deg", view.time_s, config.duration_s,
                   to_string(machine.phase()), rad_to_deg(theta_true_unwrapped - X_WO_initial.theta_rad));
      std::fflush(stderr);
    }
    // the exploration's goal: the object has turned far enough (in the cycle's direction), and
    // the cycle has come back to phase 1 (a finished cycle)
    const double turned = x.rotation_sign_ * (theta_true_unwrapped - X_WO_initial.theta_rad);
    if (turned >= stop_after_rad && !rotation_goal_reached) {
      rotation_goal_reached = true;
      events.write(event_json(view, "rotation_goal_reached", {{"object_rotation_deg", rad_to_deg(turned)}}));
    }
    // (still turned that far when the cycle is back in phase 1: phases 2/3 may give a little back)
    if (rotation_goal_reached && turned >= stop_after_rad && out.transitioned && out.phase == ExplorationPhase::phase1) {
      status = "completed";
      reason = "object turned stop_after_rotation_deg and the cycle returned to phase 1";
      ++tick;
      break;
    }
  }
  if (options.print_progress) std::fprintf(stderr, "\n");
  if (status == "completed" && reason == "duration reached" && !machine.terminated())
    reason = "duration reached (time limit)";
  // the running phase, as far as it got
  phases_log.push_back({{"phase", to_string(machine.phase())},
                        {"start_s", phase_start_time},
                        {"duration_s", view.time_s - phase_start_time},
                        {"end_event", machine.terminated() ? "terminated" : "trial_end"},
                        {"object_rotation_deg", rad_to_deg(theta_true_unwrapped - phase_start_theta_true)},
                        {"region", plan.region},
                        {"predicted_final_margin_deg", finite_or_null(rad_to_deg(predicted_margin_rad))},
                        {"hold_margin_at_end_deg", finite_or_null(rad_to_deg(margins_now[0]))}});

  timeseries.close();
  sensors.close();
  events.write(event_json(view, "trial_end", {{"status", status}, {"reason", reason}}));
  events.close();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // ---- summary ------------------------------------------------------------------------------
  const PhaseCounts& counts = machine.counts();
  nlohmann::json summary;
  summary["status"] = status;
  summary["termination_reason"] = reason;
  summary["experiment"] = config.name;
  summary["seed"] = config.seed;
  summary["sim_time_s"] = view.time_s;
  summary["wall_time_s"] = wall_s;
  summary["steps"] = tick;
  summary["real_time_factor"] = wall_s > 0 ? nlohmann::json(view.time_s / wall_s) : nlohmann::json(nullptr);
  summary["controller"] = {{"name", config.controller.name}, {"version", controller_plugin.descriptor->version}};
  summary["planner"] = {{"name", ex.planner.name}, {"version", planner_plugin.descriptor->version}};
  summary["phase_counts"] = {{"phase1", counts.entries[0]}, {"phase2", counts.entries[1]}, {"phase3", counts.entries[2]}};
  summary["transitions"] = counts.transitions;
  summary["bypass_count"] = counts.bypasses;
  {
    int recovered = 0;
    for (const nlohmann::json& b : bypass_log) recovered += b["recovered"].is_boolean() && b["recovered"].get<bool>() ? 1 : 0;
    summary["bypasses"] = {{"count", counts.bypasses},
                           {"recovered", recovered},
                           {"events", bypass_log},
                           {"note", "a bypass (transition 4) counts as recovered when the phase it led into ended "
                                    "by its goal or its workspace, not by losing the grasp or terminating; "
                                    "null: the trial ended during that phase"}};
  }
  summary["cycles"] = counts.cycles;
  summary["exploration_terminated"] = machine.terminated() || stalled;
  summary["grasp_lost_events"] = grasp_lost_events;
  const double total_rotation = theta_true_unwrapped - X_WO_initial.theta_rad;
  summary["object_rotation_deg"] = rad_to_deg(total_rotation);
  summary["object_rotation_in_direction_deg"] = rad_to_deg(x.rotation_sign_ * total_rotation);
  summary["coverage"] = {{"perimeter_m", coverage.perimeter_m()},
                         {"bin_m", 1e-3},
                         {"bins", coverage.num_bins()},
                         {"left", coverage.fraction(0)},
                         {"right", coverage.fraction(1)},
                         {"either", coverage.fraction_any()},
                         {"note", "fraction of the true contour's 1 mm arc-length bins touched by each "
                                  "fingertip (contact points mapped into the true object frame); the "
                                  "whole contour, not only the r_f-accessible part"}};
  summary["grasp_margin_deg"] = {{"hold", hold_margin_stat.json(180.0 / kPi)},
                                 {"next", next_margin_stat.json(180.0 / kPi)},
                                 {"hold_min", finite_or_null(rad_to_deg(min_hold_margin))},
                                 {"time_below_stop_s", static_cast<double>(ticks_below_stop) * h},
                                 {"fraction_below_stop", ticks_measured ? static_cast<double>(ticks_below_stop) / static_cast<double>(ticks_measured) : 0.0}};
  summary["moving_finger_normal_force_N"] = {{"left", normal_force_moving[0].json()},
                                             {"right", normal_force_moving[1].json()},
                                             {"target", ex.normal_force_N}};
  for (int f = 0; f < 2; ++f)
    if (normal_force_sq_error[f].count)
      summary["moving_finger_normal_force_N"][kFingerNames[f]]["rms_error"] = std::sqrt(normal_force_sq_error[f].mean());
  summary["stick_slip_events"] = {{"left", stick_slip.events(0)}, {"right", stick_slip.events(1)},
                                  {"isolated_drops", {{"left", stick_slip.isolated_drops(0)}, {"right", stick_slip.isolated_drops(1)}}},
                                  {"source", stick_slip_from_sensor ? "haptex.sensor.fingertip_force (measured)"
                                                                    : "the world's pad contact forces (no force sensor)"},
                                  {"note", "detected from the sliding tip's tangential force (haptex/stick_slip.hpp force-drop detector), "
                                           "reported only in trains (another drop within 0.25 s; isolated drops are counted, "
                                           "not reported); each is a stick_slip line in events.jsonl"}};
  summary["stick_slip_truth"] = slip_truth.summary();
  if (dynamic_stats.active()) summary["dynamic_sensors"] = dynamic_stats.summary();
  if (tactile_sensor >= 0)
    summary["tactile_localisation"] = {{"left", tactile_score[0].json()}, {"right", tactile_score[1].json()},
                                       {"note", "image centroid vs the exact contact on the pad (across the pad), over the "
                                                "logged in-contact frames"}};
  summary["time_at_joint_limits_s"] = static_cast<double>(ticks_at_limit) * h;
  summary["time_with_link_contacts_s"] = static_cast<double>(ticks_with_link_contacts) * h;
  summary["object_final_offset_m"] = std::hypot(view.X_WO.x_m - X_WO_initial.x_m, view.X_WO.y_m - X_WO_initial.y_m);
  summary["phases"] = phases_log;
  {
    const std::string model_error = object_model.finish();
    if (write) write_file_atomically(dir + "/object_model.json", object_model.object_model_json().dump(1) + "\n");
    summary["object_model"] = object_model.scores(config.scene.object, view.X_WO, x.estimate().X_WO);
    summary["object_model"]["estimator"] = {{"name", ex.estimator.name}, {"version", estimator_plugin.descriptor->version}};
    if (!model_error.empty()) {
      summary["object_model"]["error"] = model_error;
      if (status != "failed") {
        status = "failed";
        reason = model_error;
        summary["status"] = status;
        summary["termination_reason"] = reason;
      }
    }
  }

  TrialSummary result;
  result.status = status;
  result.termination_reason = reason;
  result.seed = config.seed;
  result.sim_time_s = view.time_s;
  result.wall_time_s = wall_s;
  result.steps = tick;
  result.summary_json = summary.dump(2) + "\n";
  if (write) write_file_atomically(dir + "/summary.json", result.summary_json);
  return result;
}

}  // namespace haptex
