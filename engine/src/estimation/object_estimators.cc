// Paths, local curvature, the circle of the still segments, features and friction.
#include "estimation/object_estimators.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "estimation/cost_functions.h"
#include "estimation/residuals.h"
#include "estimation/solver_support.h"

namespace haptex::estimation {
namespace {

using detail::num;

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 add(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 scale(Vec2 a, double s) { return {a.x * s, a.y * s}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

bool bridged(const ContactObservation& o, double bridge_spread_m) {
  return o.contact_spread_m > bridge_spread_m || o.tactile_peaks >= 2;
}

// Weighted median of values (weights > 0).
double weighted_median(std::vector<std::pair<double, double>> vw) {
  if (vw.empty()) return kNaN;
  std::sort(vw.begin(), vw.end());
  double total = 0;
  for (const auto& [v, w] : vw) total += w;
  double acc = 0;
  for (const auto& [v, w] : vw) {
    acc += w;
    if (acc >= 0.5 * total) return v;
  }
  return vw.back().first;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Dynamic evidence of one observation against its finger's typical values (medians): a force
// transient above max(0.05 N, 3 × typical), or a skin-acceleration burst above
// max(0.05 m/s², 3 × typical) when the pad has a dynamic skin sensor.
struct DynamicBackground {
  double force_transient_N = kNaN;
  double skin_accel_m_s2 = kNaN;
};
// Each finger's typical tactile sharpness and dynamic signals over all observations: the
// background the evidence of one place stands out of.
void typical_per_finger(const std::vector<ContactObservation>& obs, double sharp[2], DynamicBackground typical[2]) {
  for (int f = 0; f < 2; ++f) {
    std::vector<double> a, b, c;
    for (const ContactObservation& o : obs)
      if ((o.finger & 1) == f) {
        a.push_back(o.tactile_peak_fraction);
        b.push_back(o.force_transient_N);
        c.push_back(o.skin_accel_m_s2);
      }
    sharp[f] = median(a);
    typical[f] = {median(b), median(c)};
  }
}
bool dynamic_evidence(const ContactObservation& o, const DynamicBackground& typical) {
  auto above = [](double x, double floor, double median) {
    return std::isfinite(x) && x > std::max(floor, 3.0 * (std::isfinite(median) ? median : 0.0));
  };
  return above(o.force_transient_N, 0.05, typical.force_transient_N) ||
         above(o.skin_accel_m_s2, 0.05, typical.skin_accel_m_s2);
}

// Host arc length at a path position: from the nearest path sample that has one.
double host_s_at(const std::vector<ContactObservation>& obs, const Path& path, double path_s) {
  double best = kInf, s = kNaN;
  for (size_t k = 0; k < path.samples.size(); ++k) {
    const ContactObservation& o = obs[path.samples[k]];
    if (!std::isfinite(o.s_m)) continue;
    const double d = std::abs(path.path_s_m[k] - path_s);
    if (d < best) {
      best = d;
      s = o.s_m + (path_s - path.path_s_m[k]);
    }
  }
  return s;
}

Vec2 point_at(const std::vector<ContactObservation>& obs, const Path& path, double path_s) {
  const size_t n = path.samples.size();
  if (n == 0) return {kNaN, kNaN};
  if (path_s <= path.path_s_m.front()) return obs[path.samples.front()].p_O;
  for (size_t k = 1; k < n; ++k) {
    if (path.path_s_m[k] < path_s) continue;
    const double a = path.path_s_m[k - 1], b = path.path_s_m[k];
    const double f = b > a ? (path_s - a) / (b - a) : 0.0;
    const Vec2 p = obs[path.samples[k - 1]].p_O, q = obs[path.samples[k]].p_O;
    return add(p, scale(sub(q, p), f));
  }
  return obs[path.samples.back()].p_O;
}

// The fits' σ for a path: its first sample's noise model when it has one.
ArcFitOptions with_noise(ArcFitOptions o, const ContactObservation& first) {
  if (first.position_sigma_m > 0) o.position_sigma_m = first.position_sigma_m;
  if (first.normal_sigma_rad > 0) o.normal_sigma_rad = first.normal_sigma_rad;
  return o;
}

}  // namespace

// ================================================================================ paths

std::vector<Path> split_paths(const std::vector<ContactObservation>& obs, double bridge_spread_m,
                              double max_gap_m) {
  std::vector<Path> paths;
  int current[2] = {-1, -1};
  for (size_t i = 0; i < obs.size(); ++i) {
    const ContactObservation& o = obs[i];
    const int f = o.finger & 1;
    if (bridged(o, bridge_spread_m)) continue;
    if (!std::isfinite(o.p_O.x) || !std::isfinite(o.p_O.y)) continue;
    int p = current[f];
    if (p >= 0) {
      const Path& cur = paths[static_cast<size_t>(p)];
      const ContactObservation& last = obs[cur.samples.back()];
      const bool same = cur.phase == o.phase && cur.segment == o.segment &&
                        o.time_s - last.time_s < 0.1 && norm(sub(o.p_O, last.p_O)) <= max_gap_m;
      if (!same) p = -1;
    }
    if (p < 0) {
      Path np;
      np.finger = f;
      np.phase = o.phase;
      np.segment = o.segment;
      np.still = o.segment >= 0;
      np.rolling = !np.still && o.phase == 1 && o.holding;  // haptex_task_phase 1: the object turns
      paths.push_back(np);
      p = static_cast<int>(paths.size()) - 1;
      current[f] = p;
    }
    Path& path = paths[static_cast<size_t>(p)];
    const double s = path.samples.empty() ? 0.0
                                          : path.path_s_m.back() + norm(sub(o.p_O, obs[path.samples.back()].p_O));
    path.samples.push_back(i);
    path.path_s_m.push_back(s);
  }
  return paths;
}

// ================================================================================ local curvature

std::vector<CurvaturePoint> local_curvature(const std::vector<ContactObservation>& obs,
                                            const std::vector<Path>& paths,
                                            const LocalCurvatureOptions& options) {
  std::vector<CurvaturePoint> out;
  for (size_t pi = 0; pi < paths.size(); ++pi) {
    const Path& path = paths[pi];
    const size_t n = path.samples.size();
    if (!(path.still || (path.rolling && options.use_rolling)) || n < static_cast<size_t>(options.min_samples))
      continue;
    const double length = path.path_s_m.back();
    if (!(length >= options.min_path_m)) continue;
    auto push = [&](double ps, const Estimate& k) {
      CurvaturePoint c;
      c.path_s_m = ps;
      c.s_m = host_s_at(obs, path, ps);
      c.p_O = point_at(obs, path, ps);
      c.curvature_1_m = k;
      c.path = static_cast<int>(pi);
      c.segment = path.segment;
      c.finger = path.finger;
      out.push_back(c);
    };
    const ArcFitOptions arc = with_noise(options.arc, obs[path.samples.front()]);
    if (options.method == LocalMethod::arc_windows) {
      const double w = std::max(options.window_m, 2 * options.step_m);
      const int steps = length > w ? static_cast<int>(std::floor((length - w) / options.step_m)) + 1 : 1;
      const double first = length > w ? 0.5 * (length - (steps - 1) * options.step_m) : 0.5 * length;
      std::vector<Vec2> pts, nrm;
      for (int k = 0; k < steps; ++k) {
        const double c = first + k * options.step_m;
        pts.clear();
        nrm.clear();
        for (size_t j = 0; j < n; ++j) {
          if (std::abs(path.path_s_m[j] - c) > 0.5 * w) continue;
          pts.push_back(obs[path.samples[j]].p_O);
          nrm.push_back(obs[path.samples[j]].n_O);
        }
        if (pts.size() < static_cast<size_t>(options.min_samples)) continue;
        const ArcFit fit = fit_arc(pts, nrm, arc);
        if (!fit.summary.usable) continue;
        push(c, fit.curvature_1_m);
      }
    } else {
      std::vector<ProfileSample> ps;
      for (size_t j = 0; j < n; ++j) {
        ProfileSample s;
        s.arc_length_m = path.path_s_m[j];
        s.p_O = obs[path.samples[j]].p_O;
        s.normal_O = obs[path.samples[j]].n_O;
        ps.push_back(s);
      }
      ProfileFitOptions po = options.profile;
      po.position_sigma_m = arc.position_sigma_m;
      po.normal_sigma_rad = arc.normal_sigma_rad;
      po.node_spacing_m = options.step_m;
      po.min_samples = options.min_samples;
      const ProfileFit fit = fit_curvature_profile(ps, po);
      if (!fit.summary.usable) continue;
      for (size_t j = 0; j < fit.curvature_1_m.size(); ++j) push(fit.node_arc_length_m[j], fit.curvature_1_m[j]);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const CurvaturePoint& a, const CurvaturePoint& b) { return a.s_m < b.s_m; });
  return out;
}

void place_on_contour(const std::vector<ContactObservation>& obs, const Path& path, int path_index,
                      std::vector<CurvaturePoint>& points) {
  for (CurvaturePoint& c : points) {
    c.s_m = host_s_at(obs, path, c.path_s_m);
    c.p_O = point_at(obs, path, c.path_s_m);
    c.path = path_index;
    c.segment = path.segment;
    c.finger = path.finger;
  }
}

// ================================================================================ the circle

double arc_curvature_limit_1_m(int num_points, double arc_length_m, double sigma_p_m, double sigma_psi_rad) {
  if (num_points < 1 || !(arc_length_m > 0)) return kInf;
  const double n = num_points;
  double info = 0.0;
  if (std::isfinite(sigma_p_m) && sigma_p_m > 0) {
    const double s = std::sqrt(720.0 / n) * sigma_p_m / (arc_length_m * arc_length_m);
    info += 1.0 / (s * s);
  }
  if (std::isfinite(sigma_psi_rad) && sigma_psi_rad > 0) {
    const double s = sigma_psi_rad * std::sqrt(12.0 / n) / arc_length_m;
    info += 1.0 / (s * s);
  }
  if (sigma_p_m == 0.0 || sigma_psi_rad == 0.0) return 0.0;
  return info > 0 ? 1.0 / std::sqrt(info) : kInf;
}

std::pair<double, double> host_s_range(const std::vector<ContactObservation>& obs, const Path& path) {
  double lo = kInf, hi = -kInf;
  for (const size_t i : path.samples)
    if (std::isfinite(obs[i].s_m)) {
      lo = std::min(lo, obs[i].s_m);
      hi = std::max(hi, obs[i].s_m);
    }
  return hi >= lo ? std::pair<double, double>{lo, hi} : std::pair<double, double>{kNaN, kNaN};
}

SegmentArc fit_segment_arc(const std::vector<ContactObservation>& obs, const Path& path, int path_index,
                           const CircleOptions& options) {
  SegmentArc sa;
  sa.path = path_index;
  sa.segment = path.segment;
  sa.finger = path.finger;
  sa.samples = static_cast<int>(path.samples.size());
  sa.length_m = path.path_s_m.empty() ? 0.0 : path.path_s_m.back();
  if (!path.still) {
    sa.why_not = "not a still segment (the object turned)";
    return sa;
  }
  if (sa.samples < options.min_samples || sa.length_m < options.min_segment_m) {
    sa.why_not = "too short (" + std::to_string(sa.samples) + " samples over " + num(sa.length_m * 1e3) + " mm)";
    return sa;
  }
  std::vector<Vec2> pts, nrm;
  std::vector<RollingStep> steps;
  for (size_t k = 0; k < path.samples.size(); ++k) {
    const ContactObservation& o = obs[path.samples[k]];
    pts.push_back(o.p_O);
    nrm.push_back(o.n_O);
    if (k == 0) continue;
    const ContactObservation& a = obs[path.samples[k - 1]];
    RollingStep st;
    st.dphi_rel_rad = std::remainder(o.tip_angle_O_rad - a.tip_angle_O_rad, 2 * kPi);
    st.dsigma_f_m = -(o.contact_on_tip_m - a.contact_on_tip_m);  // along the CCW tangent
    // the arc between the two contacts: the chord along the mean tangent, lengthened by the
    // turn of the normal (exact on a circle: arc = chord · (Δψ/2) / sin(Δψ/2))
    const double dpsi = std::remainder(std::atan2(o.n_O.y, o.n_O.x) - std::atan2(a.n_O.y, a.n_O.x), 2 * kPi);
    const double stretch = std::abs(dpsi) > 1e-9 ? 0.5 * dpsi / std::sin(0.5 * dpsi) : 1.0;
    const Vec2 n_mean = add(o.n_O, a.n_O);
    const double nm = norm(n_mean);
    st.dsigma_o_m = nm > 0 ? dot(sub(o.p_O, a.p_O), perp(scale(n_mean, 1.0 / nm))) * stretch : kNaN;
    st.tip_curvature_1_m = o.tip_curvature_1_m;
    if (std::isfinite(st.dphi_rel_rad) && std::isfinite(st.dsigma_f_m) && std::isfinite(st.dsigma_o_m))
      steps.push_back(st);
  }
  const ArcFitOptions arc = with_noise(options.arc, obs[path.samples.front()]);
  sa.arc = fit_arc(pts, nrm, arc);
  // rolling: σ_k from the contact-location noise; both contact travels carry it
  RollingFitOptions ro = options.rolling;
  const double kf = obs[path.samples[0]].tip_curvature_1_m;
  const double ko = std::isfinite(sa.arc.curvature_1_m.value) ? std::abs(sa.arc.curvature_1_m.value) : 0.0;
  ro.step_sigma_rad = std::max(1e-5, std::sqrt(2.0) * arc.position_sigma_m * (kf + ko));
  if (steps.size() >= 3) sa.rolling = fit_rolling(steps, ro);
  // the §2.4 limit for this segment, with the noise its residuals show
  const int n = sa.samples;
  const double dof = std::sqrt(2.0 * n / std::max(1.0, 2.0 * n - 3.0));
  const double sp = std::isfinite(sa.arc.summary.position_rms_m) ? sa.arc.summary.position_rms_m * dof
                                                                  : arc.position_sigma_m;
  const double sn = std::isfinite(sa.arc.summary.angle_rms_rad) ? sa.arc.summary.angle_rms_rad * dof : kInf;
  sa.predicted_sigma_1_m = arc_curvature_limit_1_m(n, sa.length_m, sp, sn);
  if (!sa.arc.summary.usable) sa.why_not = "arc fit not usable: " + sa.arc.summary.message;
  else sa.used = true;
  return sa;
}

CircleEstimate combine_segments(std::vector<SegmentArc> segments,
                                const std::vector<std::pair<double, double>>& segment_s_ranges,
                                const std::vector<std::pair<double, double>>& exclude,
                                const CircleOptions& options) {
  CircleEstimate est;
  for (size_t i = 0; i < segments.size(); ++i) {
    SegmentArc& s = segments[i];
    if (!s.used || i >= segment_s_ranges.size()) continue;
    const auto [lo, hi] = segment_s_ranges[i];
    for (const auto& [a, b] : exclude)
      if (hi >= a && lo <= b) {
        s.used = false;
        s.why_not = "reaches into a feature";
      }
  }
  std::vector<std::pair<double, double>> vw;
  for (const SegmentArc& s : segments)
    if (s.used) vw.push_back({s.arc.curvature_1_m.value, 1.0 / std::pow(s.arc.curvature_1_m.sigma, 2)});
  if (vw.empty()) {
    est.segments = std::move(segments);
    est.summary.status = FitStatus::too_few_points;
    est.summary.message = "no usable still segment yet (" + std::to_string(est.segments.size()) + " paths seen)";
    return est;
  }
  const double med = weighted_median(vw);
  // the spread between segments (MAD) guards against fit σ that are too small
  std::vector<double> dev;
  for (const auto& [v, w] : vw) dev.push_back(std::abs(v - med));
  const double mad = 1.4826 * median(dev);
  double sw = 0, swk = 0, swp = 0, chi2 = 0, rw = 0, rwk = 0;
  for (SegmentArc& s : segments) {
    if (!s.used) continue;
    const double k = s.arc.curvature_1_m.value, sg = s.arc.curvature_1_m.sigma;
    if (std::abs(k - med) > options.outlier_sigmas * std::max(sg, mad)) {
      s.used = false;
      s.why_not = "outlier: κ = " + num(k) + " m⁻¹ against the segments' median " + num(med) + " m⁻¹";
      continue;
    }
    const double w = 1.0 / (sg * sg);
    sw += w;
    swk += w * k;
    if (std::isfinite(s.predicted_sigma_1_m) && s.predicted_sigma_1_m > 0) swp += 1.0 / std::pow(s.predicted_sigma_1_m, 2);
    est.arc_length_used_m += s.length_m;
    est.samples_used += s.samples;
    ++est.segments_used;
    if (s.rolling.summary.usable) {
      const double wr = 1.0 / std::pow(s.rolling.curvature_1_m.sigma, 2);
      rw += wr;
      rwk += wr * s.rolling.curvature_1_m.value;
    }
  }
  const double mean = swk / sw;
  for (const SegmentArc& s : segments)
    if (s.used) chi2 += std::pow((s.arc.curvature_1_m.value - mean) / s.arc.curvature_1_m.sigma, 2);
  const double scatter = est.segments_used > 1 ? std::sqrt(chi2 / (est.segments_used - 1)) : 1.0;
  est.curvature_1_m = {mean, std::max(1.0, scatter) / std::sqrt(sw)};
  est.predicted_sigma_1_m = swp > 0 ? 1.0 / std::sqrt(swp) : kNaN;
  if (rw > 0) est.rolling_curvature_1_m = {rwk / rw, 1.0 / std::sqrt(rw)};
  if (mean != 0.0) {
    est.radius_m = {1.0 / std::abs(mean), est.curvature_1_m.sigma / (mean * mean)};
  } else {
    est.radius_m = {kInf, kInf};
  }
  est.summary.num_samples = est.samples_used;
  est.summary.uncertainty_scale = std::max(1.0, scatter);
  est.summary.status = FitStatus::ok;
  est.summary.usable = true;
  est.summary.message = "κ = " + num(mean) + " ± " + num(est.curvature_1_m.sigma, 2) + " m⁻¹ (R = " +
                        num(est.radius_m.value * 1e3) + " mm) from " + std::to_string(est.segments_used) +
                        " still segments, " + num(est.arc_length_used_m * 1e3, 3) + " mm of arc; §2.4 limit " +
                        num(est.predicted_sigma_1_m, 2) + " m⁻¹; between-segment scatter ×" + num(scatter, 2) +
                        (rw > 0 ? "; rolling fit " + num(est.rolling_curvature_1_m.value) + " ± " +
                                      num(est.rolling_curvature_1_m.sigma, 2) + " m⁻¹"
                                : std::string());
  est.segments = std::move(segments);
  return est;
}

CircleEstimate estimate_circle(const std::vector<ContactObservation>& obs, const std::vector<Path>& paths,
                               const std::vector<std::pair<double, double>>& exclude,
                               const CircleOptions& options) {
  std::vector<SegmentArc> segs;
  std::vector<std::pair<double, double>> ranges;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!paths[i].still) continue;
    segs.push_back(fit_segment_arc(obs, paths[i], static_cast<int>(i), options));
    ranges.push_back(host_s_range(obs, paths[i]));
  }
  return combine_segments(std::move(segs), ranges, exclude, options);
}

// ================================================================================ features

namespace {

struct Interval {
  size_t first = 0, last = 0;  // indices into one path's curvature points
  double peak = 0.0;           // largest |excess| / threshold
  int sign = 0;
};

// Corroborating signals of finger `finger` (any finger if < 0) within `angles` (polar, rad) of O:
// tactile two blobs or sharp images, force transients, bridging.
void corroborate(const std::vector<ContactObservation>& obs, int finger, double a0, double a1,
                 DetectedFeature& fe) {
  double sharp[2];
  DynamicBackground typical[2];
  typical_per_finger(obs, sharp, typical);
  // a pivot: consecutive samples of one finger where the normal turns by > 10° while the contact
  // moves < 0.5 mm (a fingertip rolling over a corner)
  const ContactObservation* pivot_start[2] = {nullptr, nullptr};
  for (const ContactObservation& o : obs) {
    if (finger >= 0 && (o.finger & 1) != finger) continue;
    const double a = std::atan2(o.p_O.y, o.p_O.x);
    const int f = o.finger & 1;
    if (std::remainder(a - a0, 2 * kPi) < 0 || std::remainder(a1 - a, 2 * kPi) < 0) {
      pivot_start[f] = nullptr;
      continue;
    }
    if (!bridged(o, 1e-3)) {
      const ContactObservation* p0 = pivot_start[f];
      if (!p0 || norm(sub(o.p_O, p0->p_O)) > 0.5e-3) {
        pivot_start[f] = &o;
      } else if (std::abs(std::remainder(std::atan2(o.n_O.y, o.n_O.x) - std::atan2(p0->n_O.y, p0->n_O.x), 2 * kPi)) >
                 10.0 * kPi / 180.0) {
        fe.evidence_kinematic = true;
      }
    }
    if (o.tactile_peaks >= 2 || (std::isfinite(sharp[f]) && o.tactile_peak_fraction > 1.25 * sharp[f]))
      fe.evidence_tactile = true;
    if (dynamic_evidence(o, typical[f])) fe.evidence_dynamic = true;
    if (o.contact_spread_m > 1e-3) fe.evidence_kinematic = true;
  }
}

// The height detector (see the header).
std::vector<DetectedFeature> detect_by_height(const std::vector<ContactObservation>& obs,
                                              const std::vector<Path>& paths, const FeatureOptions& options) {
  std::vector<DetectedFeature> out;
  std::vector<size_t> use;
  for (const Path& p : paths)
    if (p.explores())
      for (const size_t i : p.samples) use.push_back(i);
  if (use.size() < 10) return out;
  std::vector<double> radii;
  for (const size_t i : use) radii.push_back(norm(obs[i].p_O));
  const double R = median(radii);
  if (!(R > 0)) return out;
  const int n = std::clamp(static_cast<int>(std::lround(2 * kPi * R / options.height_bin_m)), 16, 20000);
  const double bin = 2 * kPi / n;
  auto bin_of = [&](double a) { return std::clamp(static_cast<int>(std::floor((a + kPi) / bin)), 0, n - 1); };
  std::vector<std::vector<double>> in_bin(static_cast<size_t>(n));
  std::vector<std::vector<double>> psi_rel(static_cast<size_t>(n));  // normal angle minus polar angle
  for (const size_t i : use) {
    const ContactObservation& o = obs[i];
    const double a = std::atan2(o.p_O.y, o.p_O.x);
    const int b = bin_of(a);
    in_bin[static_cast<size_t>(b)].push_back(norm(o.p_O));
    psi_rel[static_cast<size_t>(b)].push_back(std::remainder(std::atan2(o.n_O.y, o.n_O.x) - a, 2 * kPi));
  }
  std::vector<double> r(static_cast<size_t>(n), kNaN), rel(static_cast<size_t>(n), kNaN);
  for (int b = 0; b < n; ++b) {
    r[static_cast<size_t>(b)] = median(in_bin[static_cast<size_t>(b)]);
    rel[static_cast<size_t>(b)] = median(psi_rel[static_cast<size_t>(b)]);
  }
  // the surrounding surface: running median over `half` observed bins either side (gaps, e.g.
  // where a fingertip bridged a concave place, are skipped, so that they do not shrink it)
  const int half = std::max(2, static_cast<int>(std::lround(0.5 * options.surrounding_window_m / (R * bin))));
  std::vector<double> e(static_cast<size_t>(n), kNaN);
  std::vector<double> w;
  for (int b = 0; b < n; ++b) {
    if (!std::isfinite(r[static_cast<size_t>(b)])) continue;
    w.assign(1, r[static_cast<size_t>(b)]);
    for (const int step : {-1, 1}) {
      int found = 0;
      for (int d = 1; d < n / 2 && found < half; ++d) {
        const double v = r[static_cast<size_t>((b + step * d + n) % n)];
        if (std::isfinite(v)) {
          w.push_back(v);
          ++found;
        }
      }
    }
    const double bg = median(w);
    if (std::isfinite(bg)) e[static_cast<size_t>(b)] = r[static_cast<size_t>(b)] - bg;
  }
  std::vector<double> absdev;
  for (const double x : e)
    if (std::isfinite(x)) absdev.push_back(std::abs(x));
  const double scatter = 1.4826 * median(absdev);
  const double threshold = std::max(options.min_height_m, options.height_sigmas * (std::isfinite(scatter) ? scatter : 0.0));
  auto flagged = [&](int b) { return std::isfinite(e[static_cast<size_t>(b)]) && std::abs(e[static_cast<size_t>(b)]) > threshold; };
  // groups of flagged bins (gaps of one unobserved or unflagged bin allowed), not wrapping
  for (int b = 0; b < n; ++b) {
    if (!flagged(b)) continue;
    const int sign = e[static_cast<size_t>(b)] > 0 ? 1 : -1;
    int last = b;
    for (int k = b + 1; k < n && k <= last + 2; ++k)
      if (flagged(k) && (e[static_cast<size_t>(k)] > 0 ? 1 : -1) == sign) last = k;
    double peak = 0.0;
    int peak_bin = b;
    for (int k = b; k <= last; ++k)
      if (std::isfinite(e[static_cast<size_t>(k)]) && std::abs(e[static_cast<size_t>(k)]) > std::abs(peak)) {
        peak = e[static_cast<size_t>(k)];
        peak_bin = k;
      }
    // the part above half the height, and the turn of the normal across it
    int lo = peak_bin, hi = peak_bin;
    for (int k = b; k <= last; ++k)
      if (std::isfinite(e[static_cast<size_t>(k)]) && e[static_cast<size_t>(k)] * peak > 0 &&
          std::abs(e[static_cast<size_t>(k)]) >= 0.5 * std::abs(peak)) {
        lo = std::min(lo, k);
        hi = std::max(hi, k);
      }
    auto rel_near = [&](int from, int step) {
      for (int k = from, m = 0; m < half; k += step, ++m) {
        const double v = rel[static_cast<size_t>((k + n) % n)];
        if (std::isfinite(v)) return v;
      }
      return kNaN;
    };
    const double before = rel_near(b - 1, -1), after = rel_near(last + 1, +1);
    double turn_max = 0.0;
    for (int k = b; k <= last; ++k)
      if (std::isfinite(rel[static_cast<size_t>(k)])) turn_max = std::max(turn_max, std::abs(rel[static_cast<size_t>(k)]));
    DetectedFeature fe;
    const double a_c = -kPi + (0.5 * (lo + hi) + 0.5) * bin;
    const double r_c = std::isfinite(r[static_cast<size_t>(peak_bin)]) ? r[static_cast<size_t>(peak_bin)] : R;
    fe.p_O = {r_c * std::cos(a_c), r_c * std::sin(a_c)};
    fe.height_m = peak;
    fe.width_m = (hi - lo + 1) * bin * R;
    fe.turning_rad = turn_max;
    fe.net_turning_rad = std::isfinite(before) && std::isfinite(after) ? std::remainder(after - before, 2 * kPi) : 0.0;
    fe.score = std::abs(peak) / threshold;
    fe.convexity = peak > 0 ? FeatureConvexity::convex : FeatureConvexity::concave;
    // s: from the samples nearest the centre angle
    double best = kInf;
    for (const size_t i : use) {
      const double d = std::abs(std::remainder(std::atan2(obs[i].p_O.y, obs[i].p_O.x) - a_c, 2 * kPi));
      if (d < best && std::isfinite(obs[i].s_m)) {
        best = d;
        fe.s_m = obs[i].s_m;
      }
    }
    fe.s_begin_m = fe.s_m - 0.5 * (last - b + 1) * bin * R;
    fe.s_end_m = fe.s_m + 0.5 * (last - b + 1) * bin * R;
    // corroboration within reach: a round fingertip of radius r_f bridges a step of height h over
    // about sqrt(2 r_f h) beside it (capped for flat tips)
    double r_f = 0.0;
    for (const size_t i : use)
      if (obs[i].tip_curvature_1_m > 0) r_f = std::max(r_f, 1.0 / obs[i].tip_curvature_1_m);
    const double reach = std::clamp(std::sqrt(2.0 * (r_f > 0 ? r_f : 0.025) * std::abs(peak)), options.merge_gap_m, 15e-3);
    const double margin = reach / R;
    corroborate(obs, -1, -kPi + b * bin - margin, -kPi + (last + 1) * bin + margin, fe);
    // narrower than min_width_m (at least two bins) it must show the kinematic signature of a
    // sharp place (bridging, a pivot): one bin standing out is otherwise noise
    if (fe.width_m < std::max(options.min_width_m, 1.5 * bin * R) && !fe.evidence_kinematic) {
      b = last;
      continue;
    }
    if (std::abs(fe.net_turning_rad) > options.corner_turning_rad) {
      fe.kind = FeatureKind::corner;
      fe.convexity = fe.net_turning_rad > 0 ? FeatureConvexity::convex : FeatureConvexity::concave;
    } else if (peak > 0) {
      fe.kind = (fe.evidence_kinematic || turn_max > options.steep_turning_rad) ? FeatureKind::ridge : FeatureKind::bump;
    } else {
      fe.kind = FeatureKind::groove;
    }
    out.push_back(fe);
    b = last;
  }
  return out;
}

}  // namespace

std::vector<DetectedFeature> detect_features(const std::vector<ContactObservation>& obs,
                                             const std::vector<Path>& paths,
                                             const std::vector<CurvaturePoint>& curvature,
                                             const FeatureOptions& options) {
  std::vector<DetectedFeature> found;
  // the surrounding surface: weighted median of κ over the window, over every path
  auto surrounding = [&](double s) {
    std::vector<std::pair<double, double>> vw;
    for (const CurvaturePoint& c : curvature) {
      if (!std::isfinite(c.s_m) || std::abs(c.s_m - s) > 0.5 * options.surrounding_window_m) continue;
      const double sg = std::max(c.curvature_1_m.sigma, 1e-3);
      vw.push_back({c.curvature_1_m.value, 1.0 / (sg * sg)});
    }
    return weighted_median(vw);
  };
  // the per-finger typical tactile sharpness and dynamic signals (the background for evidence)
  double sharp_med[2];
  DynamicBackground typical[2];
  typical_per_finger(obs, sharp_med, typical);
  for (size_t pi = 0; pi < paths.size(); ++pi) {
    const Path& path = paths[pi];
    std::vector<const CurvaturePoint*> pts;
    for (const CurvaturePoint& c : curvature)
      if (c.path == static_cast<int>(pi)) pts.push_back(&c);
    if (pts.empty()) continue;
    std::sort(pts.begin(), pts.end(), [](const CurvaturePoint* a, const CurvaturePoint* b) { return a->path_s_m < b->path_s_m; });
    const double kf = obs[path.samples.front()].tip_curvature_1_m;
    const double tau = kf > 0 ? options.threshold_factor * kf : options.flat_tip_threshold_1_m;
    std::vector<double> excess(pts.size()), bg(pts.size());
    for (size_t k = 0; k < pts.size(); ++k) {
      bg[k] = surrounding(pts[k]->s_m);
      if (!std::isfinite(bg[k])) bg[k] = 0.0;
      excess[k] = pts[k]->curvature_1_m.value - bg[k];
    }
    auto strong = [&](size_t k) {
      return std::abs(excess[k]) > tau && std::abs(excess[k]) > options.significance * pts[k]->curvature_1_m.sigma;
    };
    auto weak = [&](size_t k) { return std::abs(excess[k]) > options.hysteresis * tau; };
    // flagged intervals with hysteresis, merged across short gaps
    std::vector<Interval> iv;
    for (size_t k = 0; k < pts.size(); ++k) {
      if (!strong(k)) continue;
      Interval a{k, k, std::abs(excess[k]) / tau, excess[k] > 0 ? 1 : -1};
      while (a.first > 0 && weak(a.first - 1)) --a.first;
      while (a.last + 1 < pts.size() && (weak(a.last + 1) || strong(a.last + 1))) ++a.last;
      for (size_t j = a.first; j <= a.last; ++j) a.peak = std::max(a.peak, std::abs(excess[j]) / tau);
      if (!iv.empty() && pts[a.first]->path_s_m - pts[iv.back().last]->path_s_m <= options.merge_gap_m) {
        iv.back().last = std::max(iv.back().last, a.last);
        iv.back().peak = std::max(iv.back().peak, a.peak);
      } else {
        iv.push_back(a);
      }
      k = a.last;
    }
    for (const Interval& a : iv) {
      const double ps0 = pts[a.first]->path_s_m, ps1 = pts[a.last]->path_s_m;
      if (ps1 - ps0 < options.min_width_m) continue;
      DetectedFeature fe;
      fe.path = static_cast<int>(pi);
      fe.finger = path.finger;
      fe.score = a.peak;
      fe.evidence_curvature = true;
      fe.s_begin_m = pts[a.first]->s_m;
      fe.s_end_m = pts[a.last]->s_m;
      // the surrounding surface near the interval: an arc through the samples beside it (every
      // path, placed by the host's arc length), to measure height and turning against
      const double s0 = std::min(fe.s_begin_m, fe.s_end_m), s1 = std::max(fe.s_begin_m, fe.s_end_m);
      std::vector<Vec2> bp, bn;
      for (const ContactObservation& o : obs) {
        if (!std::isfinite(o.s_m) || bridged(o, 1e-3)) continue;
        const bool before = o.s_m < s0 - 1e-3 && o.s_m > s0 - options.height_window_m;
        const bool after = o.s_m > s1 + 1e-3 && o.s_m < s1 + options.height_window_m;
        if (before || after) {
          bp.push_back(o.p_O);
          bn.push_back(o.n_O);
        }
      }
      ArcFitOptions ao;
      ao.position_sigma_m = 1e-4;
      ao.max_curvature_sigma_1_m = 1e9;
      const ArcFit base = bp.size() >= 5 ? fit_arc(bp, bn, ao) : ArcFit{};
      const bool have_base = std::isfinite(base.curvature_1_m.value) && base.summary.num_samples > 0;
      double params[3] = {base.normal_angle_rad.value, base.offset_m.value, base.curvature_1_m.value};
      // heights and turning of the path's samples within the interval (and 0.5 mm beyond)
      double h_best = 0.0, turn_max = 0.0;
      std::vector<double> ps_in, h_in, turn_in;
      for (size_t k = 0; k < path.samples.size(); ++k) {
        const double ps = path.path_s_m[k];
        if (ps < ps0 - 0.5e-3 || ps > ps1 + 0.5e-3) continue;
        const ContactObservation& o = obs[path.samples[k]];
        double h = kNaN, turn = kNaN;
        if (have_base) {
          h = arc_distance_m(params, base.reference_point_O, o.p_O);
          const double psi_bg = arc_normal_angle_rad(params, base.reference_point_O, o.p_O);
          turn = std::remainder(std::atan2(o.n_O.y, o.n_O.x) - psi_bg, 2 * kPi);
        }
        ps_in.push_back(ps);
        h_in.push_back(h);
        turn_in.push_back(turn);
        if (std::isfinite(h) && std::abs(h) > std::abs(h_best)) h_best = h;
        if (std::isfinite(turn)) turn_max = std::max(turn_max, std::abs(turn));
      }
      double c_ps = 0.5 * (ps0 + ps1), width = ps1 - ps0;
      if (h_best != 0.0) {  // the part higher than half the height
        double lo = kInf, hi = -kInf;
        for (size_t k = 0; k < ps_in.size(); ++k)
          if (std::isfinite(h_in[k]) && h_in[k] * h_best > 0 && std::abs(h_in[k]) >= 0.5 * std::abs(h_best)) {
            lo = std::min(lo, ps_in[k]);
            hi = std::max(hi, ps_in[k]);
          }
        if (hi >= lo) {
          c_ps = 0.5 * (lo + hi);
          width = hi - lo;
        }
      }
      double net = 0.0;
      if (turn_in.size() >= 2 && std::isfinite(turn_in.front()) && std::isfinite(turn_in.back()))
        net = std::remainder(turn_in.back() - turn_in.front(), 2 * kPi);
      fe.height_m = have_base ? h_best : kNaN;
      fe.width_m = width;
      fe.turning_rad = turn_max;
      fe.net_turning_rad = net;
      fe.s_m = host_s_at(obs, path, c_ps);
      fe.p_O = point_at(obs, path, c_ps);
      const bool convex = have_base ? h_best >= 0 : a.sign > 0;
      fe.convexity = convex ? FeatureConvexity::convex : FeatureConvexity::concave;
      if (std::abs(net) > options.corner_turning_rad) {
        fe.kind = FeatureKind::corner;
        fe.convexity = net > 0 ? FeatureConvexity::convex : FeatureConvexity::concave;
      } else if (convex) {
        fe.kind = turn_max > options.steep_turning_rad ? FeatureKind::ridge : FeatureKind::bump;
      } else {
        fe.kind = FeatureKind::groove;
      }
      // corroboration: this finger's samples around the interval in time
      const double t0 = obs[path.samples.front()].time_s, t1 = obs[path.samples.back()].time_s;
      double t_lo = kInf, t_hi = -kInf;
      for (size_t k = 0; k < path.samples.size(); ++k)
        if (path.path_s_m[k] >= ps0 - 0.5e-3 && path.path_s_m[k] <= ps1 + 0.5e-3) {
          t_lo = std::min(t_lo, obs[path.samples[k]].time_s);
          t_hi = std::max(t_hi, obs[path.samples[k]].time_s);
        }
      if (!(t_hi >= t_lo)) {
        t_lo = t0;
        t_hi = t1;
      }
      for (const ContactObservation& o : obs) {
        if ((o.finger & 1) != path.finger || o.time_s < t_lo - 0.2 || o.time_s > t_hi + 0.2) continue;
        if (o.tactile_peaks >= 2 || (std::isfinite(sharp_med[path.finger]) &&
                                     o.tactile_peak_fraction > 1.25 * sharp_med[path.finger]))
          fe.evidence_tactile = true;
        if (dynamic_evidence(o, typical[path.finger])) fe.evidence_dynamic = true;
        if (o.contact_spread_m > 1e-3) fe.evidence_kinematic = true;
      }
      // a pivot: the normal turns by > 10° while the contact moves < 0.5 mm
      for (size_t k = 0; k + 1 < path.samples.size() && !fe.evidence_kinematic; ++k) {
        if (path.path_s_m[k] < ps0 - 0.5e-3 || path.path_s_m[k] > ps1 + 0.5e-3) continue;
        const ContactObservation& a0 = obs[path.samples[k]];
        for (size_t j = k + 1; j < path.samples.size() && path.path_s_m[j] - path.path_s_m[k] < 0.5e-3; ++j) {
          const ContactObservation& b0 = obs[path.samples[j]];
          const double turn = std::remainder(std::atan2(b0.n_O.y, b0.n_O.x) - std::atan2(a0.n_O.y, a0.n_O.x), 2 * kPi);
          if (std::abs(turn) > 10.0 * kPi / 180.0) {
            fe.evidence_kinematic = true;
            break;
          }
        }
      }
      found.push_back(fe);
    }
  }
  // the height detector's findings come first: they measure the geometry, so a curvature sighting
  // inside one (e.g. the flat top of a ridge, less curved than the ball around it) is part of it
  std::vector<DetectedFeature> merged;
  if (options.height_detector) merged = detect_by_height(obs, paths, options);
  const size_t n_height = merged.size();
  std::sort(found.begin(), found.end(), [](const DetectedFeature& a, const DetectedFeature& b) { return a.s_m < b.s_m; });
  for (const DetectedFeature& f : found) {
    bool joined = false;
    for (size_t gi = 0; gi < merged.size(); ++gi) {
      DetectedFeature& g = merged[gi];
      const double d = norm(sub(g.p_O, f.p_O));
      const bool inside = gi < n_height && d <= 0.5 * g.width_m + options.merge_gap_m;
      if (inside) {
        g.evidence_curvature = true;
        g.score = std::max(g.score, f.score);
        g.turning_rad = std::max(g.turning_rad, f.turning_rad);
        g.evidence_tactile = g.evidence_tactile || f.evidence_tactile;
        g.evidence_dynamic = g.evidence_dynamic || f.evidence_dynamic;
        g.evidence_kinematic = g.evidence_kinematic || f.evidence_kinematic;
        ++g.sightings;
        joined = true;
        break;
      }
      if (gi < n_height || g.convexity != f.convexity || d > options.match_distance_m) continue;
      const double wg = g.score * g.sightings, wf = f.score;
      const double w = wg + wf;
      g.p_O = {(g.p_O.x * wg + f.p_O.x * wf) / w, (g.p_O.y * wg + f.p_O.y * wf) / w};
      g.s_m = (g.s_m * wg + f.s_m * wf) / w;
      if (std::abs(f.height_m) > std::abs(g.height_m) || !std::isfinite(g.height_m)) {
        g.height_m = f.height_m;
        g.width_m = f.width_m;
        g.kind = f.kind;
      }
      g.turning_rad = std::max(g.turning_rad, f.turning_rad);
      g.score = std::max(g.score, f.score);
      g.evidence_tactile = g.evidence_tactile || f.evidence_tactile;
      g.evidence_dynamic = g.evidence_dynamic || f.evidence_dynamic;
      g.evidence_kinematic = g.evidence_kinematic || f.evidence_kinematic;
      g.s_begin_m = std::min(g.s_begin_m, f.s_begin_m);
      g.s_end_m = std::max(g.s_end_m, f.s_end_m);
      ++g.sightings;
      joined = true;
      break;
    }
    if (!joined) merged.push_back(f);
  }
  return merged;
}

// ================================================================================ friction

double friction_residual(double mu, double normal_N, double tangential_N, double sigma_N, double* d_dmu) {
  if (d_dmu) *d_dmu = -normal_N / sigma_N;
  return (std::abs(tangential_N) - mu * normal_N) / sigma_N;
}

FrictionEstimate estimate_friction(const std::vector<ContactObservation>& obs, const FrictionOptions& options) {
  detail::ensure_quiet_logging();
  FrictionEstimate est;
  std::vector<std::string> problems;
  detail::check_positive(options.force_sigma_N, "FrictionOptions::force_sigma_N", problems);
  detail::check_positive(options.max_sigma, "FrictionOptions::max_sigma", problems);
  detail::check_at_least(options.min_samples, 2, "FrictionOptions::min_samples", problems);
  detail::check_loss(options.loss, "FrictionOptions::loss", problems);
  if (!problems.empty()) {
    est.summary.status = FitStatus::invalid_input;
    est.summary.message = detail::join_lines(problems);
    return est;
  }
  std::vector<std::pair<double, double>> nt;  // (normal, |tangential|)
  for (const ContactObservation& o : obs) {
    if (!o.moving || !o.sliding || o.segment < 0) continue;
    if (!(o.normal_N >= options.min_normal_N) || !std::isfinite(o.tangential_N)) continue;
    if (!(std::abs(o.slip_speed_m_s) >= options.min_slip_speed_m_s)) continue;
    nt.push_back({o.normal_N, std::abs(o.tangential_N)});
  }
  est.samples = static_cast<int>(nt.size());
  est.summary.num_samples = est.samples;
  if (est.samples < options.min_samples) {
    est.summary.status = FitStatus::too_few_points;
    est.summary.message = "too few sliding samples: " + std::to_string(est.samples) + ", at least " +
                          std::to_string(options.min_samples) + " needed (FrictionOptions::min_samples)";
    return est;
  }
  std::vector<double> ratios;
  for (const auto& [n, t] : nt) ratios.push_back(t / n);
  double mu = median(ratios);
  ceres::Problem problem;
  ceres::LossFunction* loss = detail::make_loss(options.loss);
  for (const auto& [n, t] : nt)
    problem.AddResidualBlock(new detail::FrictionCost(n, t, options.force_sigma_N), loss, &mu);
  ceres::Solver::Summary summary;
  detail::CeresLogCapture capture;
  ceres::Solve(detail::solver_options(50), &problem, &summary);
  const detail::Covariance cov = detail::covariance_at_solution(problem, {&mu}, true, {"the friction coefficient μ_k"});
  est.mu_k.value = mu;
  est.summary.iterations = detail::iteration_count(summary);
  est.summary.initial_cost = summary.initial_cost;
  est.summary.final_cost = summary.final_cost;
  est.summary.num_parameters = 1;
  est.summary.num_residuals = est.samples;
  if (summary.termination_type != ceres::CONVERGENCE) {
    est.summary.status = FitStatus::not_converged;
    est.summary.message = "not converged: " + summary.message;
    return est;
  }
  if (!cov.ok) {
    est.summary.status = FitStatus::degenerate;
    est.summary.message = cov.message;
    return est;
  }
  est.mu_k.sigma = std::sqrt(cov.matrix(0, 0));
  est.summary.uncertainty_scale = cov.scale;
  if (!(est.mu_k.sigma <= options.max_sigma)) {
    est.summary.status = FitStatus::arc_too_short;
    est.summary.message = "σ(μ_k) = " + num(est.mu_k.sigma, 2) + " > " + num(options.max_sigma, 2) +
                          " (FrictionOptions::max_sigma)";
    return est;
  }
  est.summary.status = FitStatus::ok;
  est.summary.usable = true;
  est.summary.message = "μ_k = " + num(mu, 3) + " ± " + num(est.mu_k.sigma, 2) + " from " +
                        std::to_string(est.samples) + " sliding samples";
  return est;
}

}  // namespace haptex::estimation
