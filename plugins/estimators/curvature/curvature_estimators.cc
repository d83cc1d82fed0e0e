// haptex.estimator.arc_fit and haptex.estimator.profile_fit: what the robot learns from its
// contact samples (see README.md). Both fit curvature along each path of contact samples, place
// it on the host's contour, flag features relative to the surrounding surface and the fingertip
// radius, fit the object as one circle from the still segments (the planner's model) and the
// kinetic friction from the sliding samples. They differ in the local curvature:
//   arc_fit      (A) arc fits (points and normals) over windows of window_m along each path;
//   profile_fit  (C) a piecewise-linear curvature profile per path with a robust smoothness
//                    prior, so features stand out as sparse peaks.
// The fits are the estimation module's (Ceres stays behind it); this file sees project types only.
#include <haptex/plugin.hpp>

#include "estimation/object_estimators.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace est = haptex::estimation;
using haptex::plugin::bool_param;
using haptex::plugin::number_param;
using haptex::plugin::string_param;

est::RobustLoss parse_loss(const std::string& name, double scale, const char* key) {
  est::RobustLoss l;
  l.scale = scale;
  if (name == "huber") l.kind = est::LossKind::huber;
  else if (name == "cauchy") l.kind = est::LossKind::cauchy;
  else if (name == "none") l.kind = est::LossKind::none;
  else throw std::invalid_argument(std::string(key) + " = '" + name + "'; allowed: huber, cauchy, none");
  return l;
}

void copy_text(char* out, size_t size, const std::string& text) { std::snprintf(out, size, "%s", text.c_str()); }

class CurvatureEstimator : public haptex::plugin::Estimator {
 public:
  CurvatureEstimator(const haptex::plugin::Params& p, est::LocalMethod method) {
    local_.method = method;
    local_.step_m = p.number("step_m");
    if (method == est::LocalMethod::arc_windows) {
      local_.window_m = p.number("window_m");
      if (local_.window_m < 2 * local_.step_m)
        throw std::invalid_argument("window_m = " + std::to_string(local_.window_m) +
                                    " must be at least 2 * step_m = " + std::to_string(2 * local_.step_m));
    } else {
      local_.profile.smoothness_lambda_m2 = p.number("smoothness_lambda_m2");
      local_.profile.smoothness_loss = {haptex::estimation::LossKind::huber, p.number("smoothness_huber")};
    }
    position_sigma_m_ = p.number("position_sigma_m");
    normal_sigma_rad_ = p.number("normal_sigma_deg") * haptex::kPi / 180.0;
    loss_ = parse_loss(p.string("loss"), p.number("loss_scale"), "loss");
    features_.threshold_factor = p.number("threshold_factor");
    features_.flat_tip_threshold_1_m = p.number("flat_tip_threshold_1_m");
    features_.surrounding_window_m = p.number("surrounding_window_m");
    features_.min_width_m = p.number("min_feature_width_m");
    circle_.min_segment_m = p.number("min_segment_m");
    friction_.min_slip_speed_m_s = p.number("min_slip_speed_m_s");
    friction_.force_sigma_N = p.number("force_sigma_N");
    detect_ = p.boolean("detect_features");
    resighting_window_m_ = p.number("resighting_window_m");
  }

  void step(const haptex_estimator_input& in, haptex_estimator_output& out) override {
    if (in.struct_size != sizeof(haptex_estimator_input))
      throw std::invalid_argument("haptex_estimator_input.struct_size = " + std::to_string(in.struct_size) +
                                  ", expected " + std::to_string(sizeof(haptex_estimator_input)) +
                                  " (host and plugin built against different ABI headers)");
    if (in.num_samples > 0 && !in.samples) throw std::invalid_argument("num_samples > 0 but samples is NULL");
    // the noise model: ours when set, else the host's
    const double sp = position_sigma_m_ > 0 ? position_sigma_m_ : in.position_sigma_m;
    const double sn = normal_sigma_rad_ > 0 ? normal_sigma_rad_ : in.normal_sigma_rad;
    if (!(sp > 0) || !(sn > 0))
      throw std::invalid_argument("no noise model: position_sigma_m = " + std::to_string(sp) +
                                  ", normal_sigma = " + std::to_string(sn) + " rad (both must be > 0)");
    est::ArcFitOptions arc;
    arc.position_sigma_m = sp;
    arc.normal_sigma_rad = sn;
    arc.loss = loss_;
    local_.arc = arc;
    local_.profile.position_sigma_m = sp;
    local_.profile.normal_sigma_rad = sn;
    local_.profile.data_loss = loss_;
    circle_.arc = arc;
    circle_.arc.max_curvature_sigma_1_m = 1e9;  // weighting, not a usable flag, judges a segment

    // ---- observations
    obs_.resize(in.num_samples);
    for (uint32_t i = 0; i < in.num_samples; ++i) {
      const haptex_estimator_sample& s = in.samples[i];
      est::ContactObservation& o = obs_[i];
      o.time_s = s.time_s;
      o.finger = s.finger;
      o.phase = s.phase;
      o.segment = s.segment;
      o.moving = (s.flags & HAPTEX_SAMPLE_MOVING) != 0;
      o.holding = (s.flags & HAPTEX_SAMPLE_HOLDING) != 0;
      o.sliding = (s.flags & HAPTEX_SAMPLE_SLIDING) != 0;
      o.tactile = (s.flags & HAPTEX_SAMPLE_TACTILE) != 0;
      o.s_m = s.arc_length_m;
      o.p_O = {s.p_OC.x, s.p_OC.y};
      o.n_O = {s.n_C_O.x, s.n_C_O.y};
      o.tip_angle_O_rad = s.X_OT.theta_rad;
      o.tip_curvature_1_m = s.tip_curvature_1_m;
      o.contact_on_tip_m = s.contact_on_tip_m;
      o.normal_N = s.normal_force_N;
      o.tangential_N = s.tangential_force_N;
      o.slip_speed_m_s = s.slip_speed_m_s;
      o.tactile_peak_fraction = s.tactile_peak_fraction;
      o.tactile_spread_m = s.tactile_spread_m;
      o.tactile_peaks = s.tactile_peaks;
      o.contact_spread_m = s.contact_spread_m;
      o.force_transient_N = s.force_transient_N;
      o.skin_accel_m_s2 = s.skin_accel_m_s2;
      // the plugin's own noise model, when set, overrides the host's
      o.position_sigma_m = position_sigma_m_ > 0 ? position_sigma_m_ : s.position_sigma_m;
      o.normal_sigma_rad = normal_sigma_rad_ > 0 ? normal_sigma_rad_ : s.normal_sigma_rad;
    }
    const std::vector<est::Path> paths = est::split_paths(obs_);

    // ---- curvature along every path (cached: a finished path does not change)
    std::vector<est::CurvaturePoint> curvature;
    std::vector<est::SegmentArc> segments;
    std::vector<std::pair<double, double>> ranges;
    for (size_t i = 0; i < paths.size(); ++i) {
      const est::Path& path = paths[i];
      const Key key{path.samples.front(), path.samples.size()};
      auto it = cache_.find(key);
      if (it == cache_.end()) {
        Cached c;
        c.points = est::local_curvature(obs_, {path}, local_);
        if (path.still) c.arc = est::fit_segment_arc(obs_, path, static_cast<int>(i), circle_);
        it = cache_.emplace(key, std::move(c)).first;
      }
      std::vector<est::CurvaturePoint> pts = it->second.points;
      est::place_on_contour(obs_, path, static_cast<int>(i), pts);
      curvature.insert(curvature.end(), pts.begin(), pts.end());
      if (path.still) {
        est::SegmentArc sa = it->second.arc;
        sa.path = static_cast<int>(i);
        segments.push_back(sa);
        ranges.push_back(est::host_s_range(obs_, path));
      }
    }
    std::stable_sort(curvature.begin(), curvature.end(),
                     [](const est::CurvaturePoint& a, const est::CurvaturePoint& b) { return a.s_m < b.s_m; });
    // forget paths that grew (their keys changed)
    if (cache_.size() > 4 * paths.size() + 64) cache_.clear();

    // ---- features (kept across updates: see keep_first_sightings), then the circle without them
    std::vector<est::DetectedFeature> features;
    if (detect_) features = keep_first_sightings(est::detect_features(obs_, paths, curvature, features_));
    std::vector<std::pair<double, double>> exclude;
    for (const est::DetectedFeature& f : features)
      exclude.push_back({std::min(f.s_begin_m, f.s_end_m) - 2e-3, std::max(f.s_begin_m, f.s_end_m) + 2e-3});
    const est::CircleEstimate circle = est::combine_segments(segments, ranges, exclude, circle_);
    const est::FrictionEstimate friction = est::estimate_friction(obs_, friction_);

    // ---- output
    out.usable = circle.summary.usable ? 1 : 0;
    out.curvature_1_m = circle.curvature_1_m.value;
    out.curvature_sigma_1_m = circle.curvature_1_m.sigma;
    out.curvature_predicted_sigma_1_m = circle.predicted_sigma_1_m;
    out.radius_m = circle.radius_m.value;
    out.radius_sigma_m = circle.radius_m.sigma;
    out.arc_length_used_m = circle.arc_length_used_m;
    out.samples_used = circle.samples_used;
    out.friction_usable = friction.summary.usable ? 1 : 0;
    out.friction_samples = friction.samples;
    out.mu_k = friction.mu_k.value;
    out.mu_k_sigma = friction.mu_k.sigma;
    int n = 0;
    for (const est::CurvaturePoint& c : curvature) {
      if (n >= HAPTEX_MAX_CURVATURE_SAMPLES) break;
      haptex_curvature_sample& o = out.curvature[n++];
      o.arc_length_m = c.s_m;
      o.p_O = {c.p_O.x, c.p_O.y};
      o.curvature_1_m = c.curvature_1_m.value;
      o.sigma_1_m = c.curvature_1_m.sigma;
      o.segment = c.segment;
      o.finger = c.finger;
    }
    out.num_curvature = n;
    n = 0;
    for (const est::DetectedFeature& f : features) {
      if (n >= HAPTEX_MAX_FEATURES) break;
      haptex_feature& o = out.features[n++];
      o.kind = f.kind == est::FeatureKind::ridge    ? HAPTEX_FEATURE_RIDGE
               : f.kind == est::FeatureKind::groove ? HAPTEX_FEATURE_GROOVE
               : f.kind == est::FeatureKind::corner ? HAPTEX_FEATURE_CORNER
                                                    : HAPTEX_FEATURE_BUMP;
      o.convexity = f.convexity == est::FeatureConvexity::convex ? HAPTEX_FEATURE_CONVEX : HAPTEX_FEATURE_CONCAVE;
      o.evidence = (f.evidence_curvature ? HAPTEX_EVIDENCE_CURVATURE : 0u) |
                   (f.evidence_tactile ? HAPTEX_EVIDENCE_TACTILE : 0u) |
                   (f.evidence_dynamic ? HAPTEX_EVIDENCE_DYNAMIC : 0u) |
                   (f.evidence_kinematic ? HAPTEX_EVIDENCE_KINEMATIC : 0u);
      o.arc_length_m = f.s_m;
      o.p_O = {f.p_O.x, f.p_O.y};
      o.width_m = f.width_m;
      o.height_m = f.height_m;
      o.turning_rad = f.turning_rad;
      o.score = f.score;
    }
    out.num_features = n;
    copy_text(out.message, sizeof(out.message),
              (circle.summary.usable ? circle.summary.message : "curvature not usable: " + circle.summary.message) +
                  "; " + std::to_string(out.num_curvature) + " curvature estimates on " +
                  std::to_string(paths.size()) + " paths; " + std::to_string(features.size()) + " features" +
                  (resighting_shift_m_ > 0 ? " (one seen again " + std::to_string(resighting_shift_m_ * 1e3).substr(0, 4) +
                                                 " mm from its first place: the frame drifted)"
                                           : std::string()) +
                  "; friction: " + friction.summary.message);
  }

 private:
  // The estimated object frame drifts, so a feature seen again later can come out elsewhere in O.
  // Features are therefore kept from one update to the next at the place of their first sighting
  // (the least drift): a detection of the same kind within match_distance of a kept feature, or
  // within resighting_window_m of one that this update did not otherwise confirm, is that feature
  // again. A kept feature that the update does not detect at all is dropped (it was noise).
  std::vector<est::DetectedFeature> keep_first_sightings(std::vector<est::DetectedFeature> now) {
    std::vector<est::DetectedFeature> out;
    std::vector<bool> used(now.size(), false);
    resighting_shift_m_ = 0.0;
    for (const double window : {features_.match_distance_m, resighting_window_m_}) {
      for (est::DetectedFeature& k : kept_) {
        if (k.sightings < 0) continue;  // already confirmed in this update
        double best = window;
        int at = -1;
        for (size_t i = 0; i < now.size(); ++i) {
          if (used[i] || now[i].convexity != k.convexity || now[i].kind != k.kind) continue;
          const double d = std::hypot(now[i].p_O.x - k.p_O.x, now[i].p_O.y - k.p_O.y);
          if (d <= best) {
            best = d;
            at = static_cast<int>(i);
          }
        }
        if (at < 0) continue;
        used[static_cast<size_t>(at)] = true;
        est::DetectedFeature f = k;  // first place; the rest from now
        const est::DetectedFeature& n = now[static_cast<size_t>(at)];
        f.evidence_curvature |= n.evidence_curvature;
        f.evidence_tactile |= n.evidence_tactile;
        f.evidence_dynamic |= n.evidence_dynamic;
        f.evidence_kinematic |= n.evidence_kinematic;
        f.score = std::max(f.score, n.score);
        if (best <= features_.match_distance_m && std::abs(n.height_m) > std::abs(f.height_m)) {
          f.height_m = n.height_m;
          f.width_m = n.width_m;
        }
        f.sightings = std::max(f.sightings, n.sightings);
        resighting_shift_m_ = std::max(resighting_shift_m_, best > features_.match_distance_m ? best : 0.0);
        k = f;
        k.sightings = -1 - k.sightings;  // mark confirmed (restored below)
        out.push_back(f);
      }
    }
    for (size_t i = 0; i < now.size(); ++i)
      if (!used[i]) {
        out.push_back(now[i]);
        kept_.push_back(now[i]);
        kept_.back().sightings = -1 - kept_.back().sightings;
      }
    // drop what this update did not confirm; unmark the rest
    std::vector<est::DetectedFeature> next;
    for (est::DetectedFeature& k : kept_)
      if (k.sightings < 0) {
        k.sightings = -1 - k.sightings;
        next.push_back(k);
      }
    kept_ = std::move(next);
    std::sort(out.begin(), out.end(), [](const est::DetectedFeature& a, const est::DetectedFeature& b) { return a.s_m < b.s_m; });
    return out;
  }

  std::vector<est::DetectedFeature> kept_;
  double resighting_window_m_ = 0.02;
  double resighting_shift_m_ = 0.0;
  using Key = std::pair<size_t, size_t>;  // a path by its first sample and its length
  struct Cached {
    std::vector<est::CurvaturePoint> points;
    est::SegmentArc arc;
  };
  est::LocalCurvatureOptions local_;
  est::CircleOptions circle_;
  est::FeatureOptions features_;
  est::FrictionOptions friction_;
  est::RobustLoss loss_;
  double position_sigma_m_ = 0.0, normal_sigma_rad_ = 0.0;
  bool detect_ = true;
  std::vector<est::ContactObservation> obs_;
  std::map<Key, Cached> cache_;
};

class ArcFitEstimator : public CurvatureEstimator {
 public:
  explicit ArcFitEstimator(const haptex::plugin::Params& p) : CurvatureEstimator(p, est::LocalMethod::arc_windows) {}
};
class ProfileFitEstimator : public CurvatureEstimator {
 public:
  explicit ProfileFitEstimator(const haptex::plugin::Params& p) : CurvatureEstimator(p, est::LocalMethod::profile) {}
};

#define HAPTEX_COMMON_ESTIMATOR_PARAMS                                                                              \
  number_param("position_sigma_m", 0.0, 0.0, 0.01, "m", "σ of a contact point; 0: the host's noise model"),         \
      number_param("normal_sigma_deg", 0.0, 0.0, 45.0, "deg", "σ of a normal's angle; 0: the host's noise model"),  \
      string_param("loss", "huber", "robust loss on the data residuals: huber, cauchy or none"),                   \
      number_param("loss_scale", 2.0, 0.1, 100.0, "sigma", "where the loss leaves its quadratic zone, in σ"),       \
      number_param("threshold_factor", 1.0, 0.05, 100.0, "",                                                       \
                   "c: a feature is where |κ − κ_surrounding| > c / r_f (SCIENCE §1.2)"),                           \
      number_param("flat_tip_threshold_1_m", 40.0, 0.1, 1e5, "1/m", "the threshold c / r_f for a flat fingertip"), \
      number_param("surrounding_window_m", 0.02, 0.002, 1.0, "m", "arc over which the surrounding κ is the median"), \
      number_param("min_feature_width_m", 0.0, 0.0, 0.05, "m", "flagged intervals shorter than this are dropped"),  \
      number_param("min_segment_m", 0.0015, 0.0, 0.1, "m", "still segments shorter than this do not enter the circle"), \
      number_param("min_slip_speed_m_s", 0.001, 0.0, 1.0, "m/s", "sliding faster than this: a friction sample"),   \
      number_param("force_sigma_N", 0.02, 1e-6, 10.0, "N", "σ of a force reading (friction fit)"),                 \
      number_param("resighting_window_m", 0.02, 0.0, 0.2, "m",                                                  \
                   "a feature found again this close to where it was first seen is the same one (the frame drifts)"), \
      bool_param("detect_features", true, "flag features (off: curvature and friction only)")

const haptex_param_decl kArcParams[] = {
    number_param("window_m", 0.003, 1e-4, 0.1, "m", "length of the arc windows along each path"),
    number_param("step_m", 0.0005, 1e-5, 0.05, "m", "spacing of the windows' centres"),
    HAPTEX_COMMON_ESTIMATOR_PARAMS,
};
const haptex_param_decl kProfileParams[] = {
    number_param("step_m", 0.0005, 1e-5, 0.05, "m", "node spacing of the curvature profile"),
    number_param("smoothness_lambda_m2", 1e-4, 1e-9, 1.0, "m^2",
                 "λ of the smoothness prior λ Δκ/Δs (a node-to-node step of λ⁻¹·Δs² costs one σ)"),
    number_param("smoothness_huber", 1.0, 0.01, 1e3, "sigma", "Huber scale of the prior: beyond it a step costs linearly"),
    HAPTEX_COMMON_ESTIMATOR_PARAMS,
};
#undef HAPTEX_COMMON_ESTIMATOR_PARAMS

const haptex_plugin_descriptor kArc = haptex::plugin::describe<ArcFitEstimator>(
    "haptex.estimator.arc_fit", "0.1.0",
    "local arc fits (points and normals) over sliding windows; features, circle, friction", kArcParams);
const haptex_plugin_descriptor kProfile = haptex::plugin::describe<ProfileFitEstimator>(
    "haptex.estimator.profile_fit", "0.1.0",
    "curvature-profile fit with a robust smoothness prior; features, circle, friction", kProfileParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kArc, &kProfile)
