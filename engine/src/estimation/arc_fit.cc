// (A) Arc fit in the gauge-free (θ₀, e, κ) form, and the algebraic Kåsa fit.
#include <algorithm>
#include <cmath>

#include "estimation/cost_functions.h"
#include "estimation/curvature_fit.h"
#include "estimation/residuals.h"
#include "estimation/solver_support.h"

namespace haptex::estimation {
namespace {

using detail::num;

struct PrincipalAxes {
  Vec2 centroid{0.0, 0.0};
  Vec2 major{1.0, 0.0};  // unit, along the largest spread
  Vec2 minor{0.0, 1.0};  // perp(major)
  double span_m = 0.0;   // range of the projections on `major`
};

PrincipalAxes principal_axes(const std::vector<Vec2>& pts) {
  PrincipalAxes ax;
  const double n = static_cast<double>(pts.size());
  for (const Vec2& p : pts) {
    ax.centroid.x += p.x / n;
    ax.centroid.y += p.y / n;
  }
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const Vec2& p : pts) {
    const double dx = p.x - ax.centroid.x;
    const double dy = p.y - ax.centroid.y;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  // major-axis angle of the 2×2 scatter matrix
  const double phi = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  ax.major = {std::cos(phi), std::sin(phi)};
  ax.minor = {-ax.major.y, ax.major.x};
  double lo = 0.0, hi = 0.0;
  for (const Vec2& p : pts) {
    const double u = (p.x - ax.centroid.x) * ax.major.x + (p.y - ax.centroid.y) * ax.major.y;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  ax.span_m = hi - lo;
  return ax;
}

double sum_squared_distance(const double params[3], Vec2 ref, const std::vector<Vec2>& pts) {
  double sum = 0.0;
  for (const Vec2& p : pts) {
    const double d = arc_distance_m(params, ref, p);
    sum += d * d;
  }
  return sum;
}

// Circle (centre, R) as gauge-free parameters about `ref` with n₀ toward the centre (κ > 0).
bool circle_to_params(Vec2 centre, double radius_m, Vec2 ref, double out[3]) {
  const double dx = centre.x - ref.x;
  const double dy = centre.y - ref.y;
  const double d = std::hypot(dx, dy);
  if (!(d > 0.0) || !(radius_m > 0.0) || !std::isfinite(d) || !std::isfinite(radius_m)) {
    return false;
  }
  out[0] = std::atan2(dy, dx);
  out[1] = d - radius_m;
  out[2] = 1.0 / radius_m;
  return true;
}

// The same arc with the opposite orientation: (θ₀ + π, −e, −κ).
void flip_orientation(double params[3]) {
  params[0] = wrap_angle_rad(params[0] + kPi);
  params[1] = -params[1];
  params[2] = -params[2];
}

// Parabola v = c0 + c1 u + c2 u² in the principal frame about the centroid: a stable starting
// point for short arcs and lines (κ ≈ 2 c2, n₀ ≈ minor axis).
bool parabola_start(const std::vector<Vec2>& pts, const PrincipalAxes& ax, double out[3]) {
  const Eigen::Index n = static_cast<Eigen::Index>(pts.size());
  const double scale = std::max(ax.span_m, 1e-300);
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2& p = pts[static_cast<size_t>(i)];
    const double dx = p.x - ax.centroid.x;
    const double dy = p.y - ax.centroid.y;
    const double u = (dx * ax.major.x + dy * ax.major.y) / scale;
    a(i, 0) = 1.0;
    a(i, 1) = u;
    a(i, 2) = u * u;
    b(i) = (dx * ax.minor.x + dy * ax.minor.y) / scale;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) return false;
  const Eigen::Vector3d c = qr.solve(b);
  const double c1 = c(1);
  out[0] = std::atan2(ax.minor.y, ax.minor.x) + std::atan(c1);
  out[1] = c(0) * scale;
  out[2] = 2.0 * c(2) / scale / std::pow(1.0 + c1 * c1, 1.5);
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}

struct Orientation {
  bool oriented = false;
  std::string source;    // "normals", "hint", or "" (assumed convex)
  bool flipped = false;  // the parameters were replaced by (θ₀ + π, −e, −κ)
};

// Chooses between the two equivalent representations of the arc.
Orientation orient(double params[3], Vec2 ref, const std::vector<Vec2>& pts,
                   const std::vector<double>& psi, Vec2 hint) {
  Orientation o;
  bool flip = false;
  if (!psi.empty()) {
    double agreement = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      agreement += std::cos(psi[i] - arc_normal_angle_rad(params, ref, pts[i]));
    }
    flip = agreement < 0.0;
    o = {true, "normals", false};
  } else if (detail::finite(hint) && (hint.x != 0.0 || hint.y != 0.0)) {
    // the outward normal at p₀ is −n₀
    flip = std::cos(params[0]) * hint.x + std::sin(params[0]) * hint.y > 0.0;
    o = {true, "hint", false};
  } else {
    flip = params[2] < 0.0;
  }
  if (flip) flip_orientation(params);
  o.flipped = flip;
  return o;
}

ArcFit fail(ArcFit fit, FitStatus status, std::string message) {
  fit.summary.status = status;
  fit.summary.usable = false;
  fit.summary.message = std::move(message);
  return fit;
}

}  // namespace

AlgebraicCircle kasa_circle_fit(const std::vector<Vec2>& points_O) {
  AlgebraicCircle out;
  const Eigen::Index n = static_cast<Eigen::Index>(points_O.size());
  if (n < 3) return out;
  Vec2 m{0.0, 0.0};
  for (const Vec2& p : points_O) {
    if (!detail::finite(p)) return out;
    m.x += p.x / static_cast<double>(n);
    m.y += p.y / static_cast<double>(n);
  }
  double scale = 0.0;
  for (const Vec2& p : points_O) scale += (p.x - m.x) * (p.x - m.x) + (p.y - m.y) * (p.y - m.y);
  scale = std::sqrt(scale / static_cast<double>(n));
  if (!(scale > 0.0)) return out;
  // x² + y² + D x + E y + F = 0 in centred, scaled coordinates
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = (points_O[static_cast<size_t>(i)].x - m.x) / scale;
    const double y = (points_O[static_cast<size_t>(i)].y - m.y) / scale;
    a(i, 0) = x;
    a(i, 1) = y;
    a(i, 2) = 1.0;
    b(i) = -(x * x + y * y);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-12);
  if (qr.rank() < 3) return out;  // collinear
  const Eigen::Vector3d c = qr.solve(b);
  const double cx = -0.5 * c(0);
  const double cy = -0.5 * c(1);
  const double r2 = cx * cx + cy * cy - c(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return out;
  out.ok = true;
  out.centre_O = {m.x + scale * cx, m.y + scale * cy};
  out.radius_m = scale * std::sqrt(r2);
  return out;
}

ArcFit fit_arc(const std::vector<Vec2>& points_O, const ArcFitOptions& options) {
  return fit_arc(points_O, {}, options);
}

ArcFit fit_arc(const std::vector<Vec2>& points_O, const std::vector<Vec2>& normals_O,
               const ArcFitOptions& options) {
  detail::ensure_quiet_logging();
  ArcFit fit;
  const int n = static_cast<int>(points_O.size());
  fit.summary.num_samples = n;
  fit.summary.num_parameters = 3;

  // ---- options and input ----
  std::vector<std::string> problems;
  detail::check_positive(options.position_sigma_m, "ArcFitOptions::position_sigma_m", problems);
  detail::check_positive(options.normal_sigma_rad, "ArcFitOptions::normal_sigma_rad", problems);
  detail::check_positive(options.max_curvature_sigma_1_m,
                         "ArcFitOptions::max_curvature_sigma_1_m", problems);
  detail::check_at_least(options.min_points, 4, "ArcFitOptions::min_points", problems);
  detail::check_at_least(options.max_iterations, 1, "ArcFitOptions::max_iterations", problems);
  detail::check_loss(options.loss, "ArcFitOptions::loss", problems);
  if (!normals_O.empty() && normals_O.size() != points_O.size()) {
    problems.push_back("normals_O: expected 0 or " + std::to_string(n) +
                       " normals (one per point), got " + std::to_string(normals_O.size()));
  }
  for (int i = 0; i < n && problems.empty(); ++i) {
    if (!detail::finite(points_O[static_cast<size_t>(i)])) {
      problems.push_back("points_O[" + std::to_string(i) + "] is not finite");
    }
  }
  for (size_t i = 0; i < normals_O.size() && problems.empty(); ++i) {
    const Vec2& v = normals_O[i];
    if (!detail::finite(v) || (v.x == 0.0 && v.y == 0.0)) {
      problems.push_back("normals_O[" + std::to_string(i) + "] is not a finite nonzero vector");
    }
  }
  if (!problems.empty()) return fail(fit, FitStatus::invalid_input, detail::join_lines(problems));
  if (n < options.min_points) {
    return fail(fit, FitStatus::too_few_points,
                "too few points: " + std::to_string(n) + " given, the arc fit needs at least " +
                    std::to_string(options.min_points) + " (ArcFitOptions::min_points)");
  }

  const bool use_normals = options.use_normals && !normals_O.empty();
  std::vector<double> psi;
  if (!normals_O.empty()) {
    psi.reserve(normals_O.size());
    for (const Vec2& v : normals_O) psi.push_back(std::atan2(v.y, v.x));
  }

  const PrincipalAxes ax = principal_axes(points_O);
  fit.reference_point_O = ax.centroid;
  if (!(ax.span_m > 0.0)) {
    return fail(fit, FitStatus::degenerate,
                "degenerate geometry: all " + std::to_string(n) + " points coincide");
  }
  if (!use_normals && ax.span_m < 2.0 * options.position_sigma_m) {
    return fail(fit, FitStatus::arc_too_short,
                "arc too short for the noise: the points span " + num(ax.span_m * 1e3) +
                    " mm, less than 2 σ_p = " + num(2e3 * options.position_sigma_m) + " mm");
  }

  // ---- starting point: the best of Kåsa, a parabola and the principal line ----
  Vec2 ref = ax.centroid;
  double start[3] = {std::atan2(ax.minor.y, ax.minor.x), 0.0, 0.0};  // the line
  double best_cost = sum_squared_distance(start, ref, points_O);
  std::string start_name = "line";
  double candidate[3];
  if (parabola_start(points_O, ax, candidate)) {
    const double c = sum_squared_distance(candidate, ref, points_O);
    if (c < best_cost) {
      best_cost = c;
      std::copy(candidate, candidate + 3, start);
      start_name = "parabola";
    }
  }
  const AlgebraicCircle kasa = kasa_circle_fit(points_O);
  if (kasa.ok && circle_to_params(kasa.centre_O, kasa.radius_m, ref, candidate)) {
    const double c = sum_squared_distance(candidate, ref, points_O);
    if (c < best_cost) {
      best_cost = c;
      std::copy(candidate, candidate + 3, start);
      start_name = "Kåsa";
    }
  }
  // Near-full circles put the centroid near the centre, where θ₀ is ill-determined: refer the
  // parameters to the data point nearest the centroid instead (|1 + κe| = centre distance · |κ|).
  if (std::abs(1.0 + start[2] * start[1]) < 0.5) {
    const Vec2 centre{ref.x + (start[1] + 1.0 / start[2]) * std::cos(start[0]),
                      ref.y + (start[1] + 1.0 / start[2]) * std::sin(start[0])};
    const double radius = 1.0 / std::abs(start[2]);
    size_t nearest = 0;
    double best_d = kInf;
    for (size_t i = 0; i < points_O.size(); ++i) {
      const double d = std::hypot(points_O[i].x - ref.x, points_O[i].y - ref.y);
      if (d < best_d) {
        best_d = d;
        nearest = i;
      }
    }
    ref = points_O[nearest];
    if (!circle_to_params(centre, radius, ref, start)) {
      return fail(fit, FitStatus::degenerate,
                  "degenerate geometry: a data point lies at the centre of the starting circle");
    }
  }
  fit.reference_point_O = ref;
  Orientation orientation = orient(start, ref, points_O, psi, options.outward_hint_O);

  // ---- solve, in the scaled parameters {θ₀, e/S, κ S} ----
  double rms_size = 0.0;
  for (const Vec2& p : points_O) {
    rms_size += ((p.x - ref.x) * (p.x - ref.x) + (p.y - ref.y) * (p.y - ref.y)) / n;
  }
  const detail::ArcScaling scaling{std::sqrt(rms_size)};  // > 0: the points do not coincide
  const double size_m = scaling.scale_m;
  double scaled[3] = {start[0], start[1] / size_m, start[2] * size_m};
  ceres::Problem problem;
  ceres::LossFunction* loss = detail::make_loss(options.loss);
  for (int i = 0; i < n; ++i) {
    problem.AddResidualBlock(new detail::ArcPositionCost(ref, points_O[static_cast<size_t>(i)],
                                                         options.position_sigma_m, scaling),
                             loss, scaled);
  }
  if (use_normals) {
    for (int i = 0; i < n; ++i) {
      problem.AddResidualBlock(
          new detail::ArcNormalCost(ref, points_O[static_cast<size_t>(i)],
                                    psi[static_cast<size_t>(i)], options.normal_sigma_rad,
                                    scaling),
          loss, scaled);
    }
  }
  ceres::Solver::Summary solver_summary;
  detail::CeresLogCapture capture;
  ceres::Solve(detail::solver_options(options.max_iterations), &problem, &solver_summary);
  detail::Covariance cov = detail::covariance_at_solution(
      problem, {scaled}, options.scale_uncertainty_by_residuals,
      {"the normal angle θ₀", "the offset e", "the curvature κ"});
  double params[3];
  scaling.to_physical(scaled, params);
  if (cov.ok) {  // back to physical units: C = D C_scaled D, D = diag(1, S, 1/S)
    const Eigen::Vector3d d(1.0, size_m, 1.0 / size_m);
    cov.matrix = d.asDiagonal() * cov.matrix * d.asDiagonal();
  }
  if (!use_normals) {
    orientation = orient(params, ref, points_O, psi, options.outward_hint_O);
    if (cov.ok && orientation.flipped) {  // (θ₀ + π, −e, −κ): J = diag(1, −1, −1)
      const Eigen::Vector3d f(1.0, -1.0, -1.0);
      cov.matrix = f.asDiagonal() * cov.matrix * f.asDiagonal();
    }
  }

  // ---- results (filled whenever the solver ran) ----
  params[0] = wrap_angle_rad(params[0]);
  FitSummary& sum = fit.summary;
  sum.iterations = detail::iteration_count(solver_summary);
  sum.num_residuals = use_normals ? 2 * n : n;
  sum.initial_cost = solver_summary.initial_cost;
  sum.final_cost = solver_summary.final_cost;
  double pos_sq = 0.0, normal_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = arc_distance_m(params, ref, points_O[static_cast<size_t>(i)]);
    pos_sq += d * d;
    if (use_normals) {
      const double r = wrap_angle_rad(psi[static_cast<size_t>(i)] -
                                      arc_normal_angle_rad(params, ref,
                                                           points_O[static_cast<size_t>(i)]));
      normal_sq += r * r;
    }
  }
  sum.position_rms_m = std::sqrt(pos_sq / n);
  const double whitened_sq =
      pos_sq / (options.position_sigma_m * options.position_sigma_m) +
      (use_normals ? normal_sq / (options.normal_sigma_rad * options.normal_sigma_rad) : 0.0);
  sum.residual_rms = std::sqrt(whitened_sq / sum.num_residuals);
  if (use_normals) sum.angle_rms_rad = std::sqrt(normal_sq / n);

  const double theta0 = params[0], e = params[1], kappa = params[2];
  const Vec2 n0{std::cos(theta0), std::sin(theta0)};
  const Vec2 n0p{-n0.y, n0.x};
  fit.oriented = orientation.oriented;
  fit.normal_angle_rad.value = theta0;
  fit.offset_m.value = e;
  fit.curvature_1_m.value = kappa;
  fit.nearest_point_O = {ref.x + e * n0.x, ref.y + e * n0.y};
  if (kappa != 0.0) {
    fit.radius_m.value = 1.0 / std::abs(kappa);
    fit.centre_O = {fit.nearest_point_O.x + n0.x / kappa, fit.nearest_point_O.y + n0.y / kappa};
  } else {
    fit.radius_m.value = kInf;
    fit.centre_O = {std::copysign(kInf, n0.x), std::copysign(kInf, n0.y)};
  }
  if (cov.ok) {
    sum.uncertainty_scale = cov.scale;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) fit.covariance[static_cast<size_t>(3 * r + c)] = cov.matrix(r, c);
    }
    fit.normal_angle_rad.sigma = std::sqrt(cov.matrix(0, 0));
    fit.offset_m.sigma = std::sqrt(cov.matrix(1, 1));
    fit.curvature_1_m.sigma = std::sqrt(cov.matrix(2, 2));
    if (kappa != 0.0) {
      fit.radius_m.sigma = fit.curvature_1_m.sigma / (kappa * kappa);
      // c = m + (e + 1/κ) n₀: ∂c/∂θ₀ = (e + 1/κ) n₀', ∂c/∂e = n₀, ∂c/∂κ = −n₀/κ²
      Eigen::Matrix<double, 2, 3> jc;
      jc << (e + 1.0 / kappa) * n0p.x, n0.x, -n0.x / (kappa * kappa),
          (e + 1.0 / kappa) * n0p.y, n0.y, -n0.y / (kappa * kappa);
      const Eigen::Matrix2d cc = jc * cov.matrix * jc.transpose();
      fit.centre_covariance_m2 = {cc(0, 0), cc(0, 1), cc(1, 0), cc(1, 1)};
      fit.centre_sigma_m = {std::sqrt(cc(0, 0)), std::sqrt(cc(1, 1))};
    } else {
      fit.radius_m.sigma = kInf;
      fit.centre_sigma_m = {kInf, kInf};
      fit.centre_covariance_m2 = {kInf, kInf, kInf, kInf};
    }
  }

  // ---- verdict ----
  const std::string solver_note =
      capture.text().empty() ? std::string() : " [" + capture.text() + "]";
  if (solver_summary.termination_type != ceres::CONVERGENCE) {
    return fail(fit, FitStatus::not_converged,
                "not converged after " + std::to_string(sum.iterations) +
                    " iterations (ArcFitOptions::max_iterations = " +
                    std::to_string(options.max_iterations) + "): " + solver_summary.message +
                    solver_note);
  }
  if (!cov.ok) return fail(fit, FitStatus::degenerate, cov.message + solver_note);
  if (!(fit.curvature_1_m.sigma <= options.max_curvature_sigma_1_m)) {
    // positions only: σ(κ) ≈ sqrt(720/N) σ_p / L² (SCIENCE §2.4(A)) gives the span needed
    const double needed_m = std::sqrt(std::sqrt(720.0 / n) * options.position_sigma_m /
                                      options.max_curvature_sigma_1_m);
    return fail(fit, FitStatus::arc_too_short,
                "arc too short for the noise: σ(κ) = " + num(fit.curvature_1_m.sigma, 3) +
                    " m⁻¹ > " + num(options.max_curvature_sigma_1_m, 3) +
                    " m⁻¹ (ArcFitOptions::max_curvature_sigma_1_m); the points span " +
                    num(ax.span_m * 1e3, 3) + " mm" +
                    (use_normals ? std::string()
                                 : ", about " + num(needed_m * 1e3, 3) +
                                       " mm would be needed with " + std::to_string(n) +
                                       " points at σ_p = " +
                                       num(options.position_sigma_m * 1e3, 3) + " mm") +
                    solver_note);
  }
  sum.status = FitStatus::ok;
  sum.usable = true;
  sum.message = "converged in " + std::to_string(sum.iterations) + " iterations from the " +
                start_name + " start: κ = " + num(kappa) + " ± " +
                num(fit.curvature_1_m.sigma, 3) + " m⁻¹ (R = " +
                (kappa != 0.0 ? num(1e3 / std::abs(kappa)) + " mm" : std::string("inf")) +
                "), position RMS " + num(sum.position_rms_m * 1e3, 3) + " mm" +
                (orientation.oriented ? ", oriented by the " + orientation.source
                                      : ", sign not observable (convex assumed)") +
                solver_note;
  return fit;
}

}  // namespace haptex::estimation
