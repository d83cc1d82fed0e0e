// Tactile scoring against the exact object; see tactile_scoring.h.
#include "runner/tactile_scoring.h"

#include <haptex/tactile_model.hpp>

#include <algorithm>
#include <cmath>

namespace haptex {

namespace tac = haptex::tactile;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

PadContactTruth true_pad_contact(const ObjectDistanceField& field, const haptex_finger_state& finger,
                                 const haptex_pose2& X_WO, double resolution_m, double max_gap_m) {
  PadContactScorer scorer;
  return scorer(field, finger, X_WO, resolution_m, max_gap_m);
}

PadContactTruth PadContactScorer::operator()(const ObjectDistanceField& field, const haptex_finger_state& finger,
                                             const haptex_pose2& X_WO, double resolution_m, double max_gap_m) {
  PadContactTruth out;
  const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0.0;
  const double R = finger.tip_radius_m, hw = finger.tip_half_width_m;
  if (!(hw > 0.0) || !(resolution_m > 0.0)) return out;
  if (!shaped_ || round_ != round || radius_m_ != R || half_width_m_ != hw || resolution_m_ != resolution_m) {
    shaped_ = true;
    round_ = round;
    radius_m_ = R;
    half_width_m_ = hw;
    resolution_m_ = resolution_m;
    u_max_m_ = round ? R * std::asin(std::min(1.0, hw / R)) : hw;
    const int count = std::max(3, static_cast<int>(std::floor(2.0 * u_max_m_ / resolution_m)) + 1);
    grid_u_.resize(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) grid_u_[static_cast<size_t>(i)] = -u_max_m_ + 2.0 * u_max_m_ * i / (count - 1);
    gaps_.resize(static_cast<size_t>(count));
    rays_ = tac::PadRays(grid_u_, std::vector<double>{0.0});
    rays_.set_shape(round, R, hw, tac::kInf);
  }
  const double u_max = u_max_m_;
  const std::vector<double>& grid_u = grid_u_;
  const int n = static_cast<int>(grid_u.size());
  tac::PadRays& rays = rays_;
  const tac::Pose2d X_OT = tac::relative_pose({X_WO.x_m, X_WO.y_m, X_WO.theta_rad},
                                              {finger.X_WT.x_m, finger.X_WT.y_m, finger.X_WT.theta_rad});
  rays.set_pose(X_OT);
  // the pad is nowhere near: skip the scan (the distance from its centre bounds every ray's gap)
  if (field.signed_distance_m(X_OT.x_m, X_OT.y_m, 0.0) > u_max + max_gap_m) return out;
  auto sdf = [&field](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
  // each ray's gap from the field's exact ray query (one call; marching took about three, and
  // crept along walls)
  auto ray_gap = [&field, max_gap_m](double px, double py, double pz, double nx, double ny) {
    return field.ray_gap_m(px, py, pz, nx, ny, max_gap_m);
  };

  double w_sum = 0.0, wu_sum = 0.0, deepest = -tac::kInf;
  int first_in = -1, last_in = -1, best = -1;

  // The overlap first. Only rays that start inside the object (g < 0) contribute to it, so the
  // others need no march: a ray whose pad point lies at distance f0 > 0 outside proves, because
  // the distance is 1-Lipschitz, that every pad point within f0 of it is outside too, and pad
  // points u_j − u_i apart are at most that far apart (a chord of the round pad is shorter than
  // its arc), so those rays are skipped. The overlapping rays are the same, in the same order,
  // with the same gaps as in the full scan below, so the sums are the same bits.
  for (int i = 0; i < n;) {
    const double f0 = rays.surface_distance_m(sdf, i, 0);
    if (f0 > 0.0 && f0 < tac::kInf) {
      // (a relative and an absolute margin: the pad points carry rounding errors of ~1e-17 m)
      const double reach = f0 * (1.0 - 1e-9) - 1e-12;
      const double u_i = grid_u[static_cast<size_t>(i)];
      do {
        ++i;
      } while (i < n && grid_u[static_cast<size_t>(i)] - u_i < reach);
      continue;
    }
    const double g = rays.gap_by_query_m(ray_gap, i, 0);
    if (g < 0.0) {
      w_sum += -g;
      wu_sum += -g * grid_u[static_cast<size_t>(i)];
      deepest = std::max(deepest, -g);
      if (first_in < 0) first_in = i;
      last_in = i;
    }
    ++i;
  }
  if (w_sum > 0.0) {
    out.in_contact = true;
    out.penetrating = true;
    out.u_m = wu_sum / w_sum;
    out.max_penetration_m = deepest;
    out.overlap_length_m = grid_u[static_cast<size_t>(last_in)] - grid_u[static_cast<size_t>(first_in)];
    return out;
  }

  // no overlap (no ray starts inside the object, as the pass above proved): every ray, for the
  // closest point
  std::vector<double>& gaps = gaps_;
  for (int i = 0; i < n; ++i) {
    const double g = rays.gap_by_query_m(ray_gap, i, 0);
    gaps[static_cast<size_t>(i)] = g;
    if (!std::isfinite(g)) continue;
    if (best < 0 || g < gaps[static_cast<size_t>(best)]) best = i;
  }
  if (best < 0) return out;
  out.in_contact = true;
  // no overlap: the closest point, refined by a parabola through the smallest gap's neighbours
  double u = grid_u[static_cast<size_t>(best)];
  if (best > 0 && best < n - 1 && std::isfinite(gaps[static_cast<size_t>(best - 1)]) &&
      std::isfinite(gaps[static_cast<size_t>(best + 1)])) {
    const double a = gaps[static_cast<size_t>(best - 1)], b = gaps[static_cast<size_t>(best)],
                 c = gaps[static_cast<size_t>(best + 1)];
    const double den = a - 2.0 * b + c;
    if (den > 0.0) u += std::clamp(0.5 * (a - c) / den, -0.5, 0.5) * (grid_u[1] - grid_u[0]);
  }
  out.u_m = u;
  out.max_penetration_m = -gaps[static_cast<size_t>(best)];
  return out;
}

void TactileLocalisationScore::add(double centroid_u_m, const PadContactTruth& truth) {
  if (!truth.in_contact || !std::isfinite(truth.u_m)) return;
  ++frames_;
  if (!std::isfinite(centroid_u_m)) {
    ++missed_;
    return;
  }
  errors_mm_.push_back(std::abs(centroid_u_m - truth.u_m) * 1e3);
}

TactileLocalisationScore::Summary TactileLocalisationScore::summary() const {
  Summary s;
  s.frames = frames_;
  s.missed = missed_;
  s.located = static_cast<long>(errors_mm_.size());
  if (errors_mm_.empty()) return s;
  std::vector<double> sorted = errors_mm_;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0, sum2 = 0.0;
  for (const double e : sorted) {  // sorted: the sums do not depend on the order frames came in
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(sorted.size());
  s.mean_mm = sum / n;
  s.rms_mm = std::sqrt(sum2 / n);
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * n));  // nearest rank, 1-based
  s.p95_mm = sorted[std::max<size_t>(rank, 1) - 1];
  s.max_mm = sorted.back();
  return s;
}

nlohmann::json TactileLocalisationScore::json() const {
  const Summary s = summary();
  return {{"frames", s.frames},
          {"located", s.located},
          {"missed", s.missed},
          {"mean_mm", number_or_null(s.mean_mm)},
          {"rms_mm", number_or_null(s.rms_mm)},
          {"p95_mm", number_or_null(s.p95_mm)},
          {"max_mm", number_or_null(s.max_mm)}};
}

ImageSharpness image_sharpness(const double* image_Pa, int rows, int cols, double pitch_m,
                               double threshold_fraction) {
  ImageSharpness out;
  if (image_Pa == nullptr || rows <= 0 || cols <= 0) return out;
  const int ne = rows * cols;
  double peak = -tac::kInf, positive = 0.0;
  for (int i = 0; i < ne; ++i) {
    peak = std::max(peak, image_Pa[i]);
    if (image_Pa[i] > 0.0) positive += image_Pa[i];
  }
  if (!(peak > 0.0)) return out;
  out.peak_Pa = peak;
  out.peak_fraction = peak / positive;
  const double floor = threshold_fraction * peak;
  double raw = 0.0, sw = 0.0, su = 0.0, sv = 0.0;
  int count = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double p = image_Pa[r * cols + c];
      if (!(p > floor)) continue;  // the peak always passes: threshold_fraction < 1
      const double w = p - floor;
      const double u = (c - 0.5 * (cols - 1)) * pitch_m, v = (r - 0.5 * (rows - 1)) * pitch_m;
      ++count;
      raw += p;
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  out.contact_elements = count;
  out.mean_Pa = raw / count;
  out.peak_to_mean = peak / out.mean_Pa;
  const double mu = su / sw, mv = sv / sw;
  double cuu = 0.0, cvv = 0.0, cuv = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double p = image_Pa[r * cols + c];
      if (!(p > floor)) continue;
      const double w = p - floor;
      const double du = (c - 0.5 * (cols - 1)) * pitch_m - mu, dv = (r - 0.5 * (rows - 1)) * pitch_m - mv;
      cuu += w * du * du;
      cvv += w * dv * dv;
      cuv += w * du * dv;
    }
  }
  cuu /= sw;
  cvv /= sw;
  cuv /= sw;
  out.sigma_u_m = std::sqrt(cuu);
  out.sigma_v_m = std::sqrt(cvv);
  // eigenvalues of [[cuu, cuv], [cuv, cvv]]
  const double mean = 0.5 * (cuu + cvv), half = std::hypot(0.5 * (cuu - cvv), cuv);
  out.sigma_major_m = std::sqrt(mean + half);
  out.sigma_minor_m = std::sqrt(std::max(0.0, mean - half));
  out.elongation = out.sigma_minor_m > 0.0 ? out.sigma_major_m / out.sigma_minor_m : tac::kInf;
  if (out.sigma_major_m == 0.0) out.elongation = 1.0;  // a single point
  return out;
}

}  // namespace haptex
