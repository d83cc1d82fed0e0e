// (C) Curvature-profile fit: piecewise-linear κ(s) on an arc-length grid plus the initial pose.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "estimation/cost_functions.h"
#include "estimation/curvature_fit.h"
#include "estimation/residuals.h"
#include "estimation/solver_support.h"

namespace haptex::estimation {
namespace {

using detail::num;

ProfileFit fail(ProfileFit fit, FitStatus status, std::string message) {
  fit.summary.status = status;
  fit.summary.usable = false;
  fit.summary.message = std::move(message);
  return fit;
}

struct Sample {
  double s = 0.0;
  Vec2 p;
  bool has_normal = false;
  double psi = 0.0;  // outward normal angle
};

// Tangent angle at every sample: from its normal (θ = ψ + π/2) or, without one, from the chord
// between the samples about `chord_half_m` before and after it; unwrapped along s.
std::vector<double> sample_tangent_angles(const std::vector<Sample>& samples,
                                          double chord_half_m) {
  const size_t n = samples.size();
  std::vector<double> theta(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (samples[i].has_normal) {
      theta[i] = samples[i].psi + 0.5 * kPi;
      continue;
    }
    size_t lo = i, hi = i;
    while (lo > 0 && samples[i].s - samples[lo].s < chord_half_m) --lo;
    while (hi + 1 < n && samples[hi].s - samples[i].s < chord_half_m) ++hi;
    if (lo == hi) {  // isolated sample: use its direct neighbours
      lo = i > 0 ? i - 1 : i;
      hi = i + 1 < n ? i + 1 : i;
    }
    theta[i] = std::atan2(samples[hi].p.y - samples[lo].p.y, samples[hi].p.x - samples[lo].p.x);
  }
  for (size_t i = 1; i < n; ++i) {
    theta[i] += 2.0 * kPi * std::round((theta[i - 1] - theta[i]) / (2.0 * kPi));
  }
  return theta;
}

// Local linear regression θ ≈ a + b (s − s_j) about each node: a starting κ_j = b.
std::vector<double> initial_curvature(const std::vector<Sample>& samples,
                                      const std::vector<double>& theta, const ProfileGrid& grid,
                                      double window_half_m) {
  std::vector<double> kappa(static_cast<size_t>(grid.num_nodes), 0.0);
  std::vector<size_t> order(samples.size());
  for (int j = 0; j < grid.num_nodes; ++j) {
    const double sj = grid.start_arc_length_m + j * grid.node_spacing_m;
    std::vector<size_t> use;
    for (size_t i = 0; i < samples.size(); ++i) {
      if (std::abs(samples[i].s - sj) <= window_half_m) use.push_back(i);
    }
    if (use.size() < 3) {
      std::iota(order.begin(), order.end(), size_t{0});
      std::partial_sort(order.begin(), order.begin() + 3, order.end(), [&](size_t a, size_t b) {
        return std::abs(samples[a].s - sj) < std::abs(samples[b].s - sj);
      });
      use.assign(order.begin(), order.begin() + 3);
    }
    double s1 = 0.0, t1 = 0.0;
    for (size_t i : use) {
      s1 += samples[i].s - sj;
      t1 += theta[i];
    }
    const double cnt = static_cast<double>(use.size());
    s1 /= cnt;
    t1 /= cnt;
    double sxx = 0.0, sxy = 0.0;
    for (size_t i : use) {
      const double ds = samples[i].s - sj - s1;
      sxx += ds * ds;
      sxy += ds * (theta[i] - t1);
    }
    kappa[static_cast<size_t>(j)] = sxx > 0.0 ? sxy / sxx : 0.0;
  }
  return kappa;
}

// Rigid 2-D alignment (Kabsch) of the model curve started at the origin to the data: the pose.
void initial_pose(const std::vector<Sample>& samples, const ProfileGrid& grid,
                  const std::vector<double>& kappa, double pose[3]) {
  const double origin[3] = {0.0, 0.0, 0.0};
  std::vector<Vec2> model(samples.size());
  Vec2 mc{0.0, 0.0}, pc{0.0, 0.0};
  const double n = static_cast<double>(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    model[i] = profile_point(grid, origin, kappa.data(), samples[i].s).p_O;
    mc.x += model[i].x / n;
    mc.y += model[i].y / n;
    pc.x += samples[i].p.x / n;
    pc.y += samples[i].p.y / n;
  }
  double sc = 0.0, ss = 0.0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Vec2 a{model[i].x - mc.x, model[i].y - mc.y};
    const Vec2 b{samples[i].p.x - pc.x, samples[i].p.y - pc.y};
    sc += a.x * b.x + a.y * b.y;
    ss += a.x * b.y - a.y * b.x;
  }
  const double phi = std::atan2(ss, sc);
  const double c = std::cos(phi), s = std::sin(phi);
  pose[0] = pc.x - (c * mc.x - s * mc.y);
  pose[1] = pc.y - (s * mc.x + c * mc.y);
  pose[2] = phi;
}

}  // namespace

double ProfileFit::curvature_at(double arc_length_m) const {
  const size_t n = curvature_1_m.size();
  if (n == 0 || node_arc_length_m.size() != n) return kNaN;
  if (n == 1) return curvature_1_m[0].value;
  const double t = (arc_length_m - node_arc_length_m[0]) / node_spacing_m;
  if (!(t > 0.0)) return curvature_1_m[0].value;
  if (t >= static_cast<double>(n - 1)) return curvature_1_m[n - 1].value;
  const size_t j = static_cast<size_t>(std::floor(t));
  const double f = t - static_cast<double>(j);
  return (1.0 - f) * curvature_1_m[j].value + f * curvature_1_m[j + 1].value;
}

ProfileFit fit_curvature_profile(const std::vector<ProfileSample>& samples_in,
                                 const ProfileFitOptions& options) {
  detail::ensure_quiet_logging();
  ProfileFit fit;
  fit.summary.num_samples = static_cast<int>(samples_in.size());

  // ---- options and input ----
  std::vector<std::string> problems;
  detail::check_positive(options.node_spacing_m, "ProfileFitOptions::node_spacing_m", problems);
  detail::check_positive(options.position_sigma_m, "ProfileFitOptions::position_sigma_m",
                         problems);
  detail::check_positive(options.normal_sigma_rad, "ProfileFitOptions::normal_sigma_rad",
                         problems);
  detail::check_positive(options.smoothness_lambda_m2, "ProfileFitOptions::smoothness_lambda_m2",
                         problems);
  detail::check_positive(options.max_curvature_sigma_1_m,
                         "ProfileFitOptions::max_curvature_sigma_1_m", problems);
  detail::check_at_least(options.min_samples, 3, "ProfileFitOptions::min_samples", problems);
  detail::check_at_least(options.max_nodes, 2, "ProfileFitOptions::max_nodes", problems);
  detail::check_at_least(options.max_iterations, 1, "ProfileFitOptions::max_iterations",
                         problems);
  detail::check_loss(options.data_loss, "ProfileFitOptions::data_loss", problems);
  detail::check_loss(options.smoothness_loss, "ProfileFitOptions::smoothness_loss", problems);
  std::vector<Sample> samples;
  samples.reserve(samples_in.size());
  for (size_t i = 0; i < samples_in.size() && problems.empty(); ++i) {
    const ProfileSample& in = samples_in[i];
    if (!std::isfinite(in.arc_length_m) || !detail::finite(in.p_O)) {
      problems.push_back("samples[" + std::to_string(i) +
                         "]: arc_length_m and p_O must be finite");
      continue;
    }
    Sample s;
    s.s = in.arc_length_m;
    s.p = in.p_O;
    if (!std::isnan(in.normal_O.x) && !std::isnan(in.normal_O.y)) {
      if (!detail::finite(in.normal_O) || (in.normal_O.x == 0.0 && in.normal_O.y == 0.0)) {
        problems.push_back("samples[" + std::to_string(i) +
                           "].normal_O is not a finite nonzero vector (NaN means none)");
        continue;
      }
      s.has_normal = true;
      s.psi = std::atan2(in.normal_O.y, in.normal_O.x);
    }
    samples.push_back(s);
  }
  if (!problems.empty()) return fail(fit, FitStatus::invalid_input, detail::join_lines(problems));
  const int n_samples = static_cast<int>(samples.size());
  if (n_samples < options.min_samples) {
    return fail(fit, FitStatus::too_few_points,
                "too few samples: " + std::to_string(n_samples) + " given, at least " +
                    std::to_string(options.min_samples) +
                    " needed (ProfileFitOptions::min_samples)");
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [](const Sample& a, const Sample& b) { return a.s < b.s; });
  const double span = samples.back().s - samples.front().s;
  if (!(span > 0.0)) {
    return fail(fit, FitStatus::degenerate,
                "degenerate: all samples have the same arc length (" +
                    num(samples.front().s * 1e3) + " mm)");
  }
  const long segments_l = std::max(1L, std::lround(span / options.node_spacing_m));
  if (segments_l + 1 > options.max_nodes) {
    return fail(fit, FitStatus::invalid_input,
                "the grid would have " + std::to_string(segments_l + 1) + " nodes (span " +
                    num(span * 1e3) + " mm at Δs = " + num(options.node_spacing_m * 1e3) +
                    " mm), more than ProfileFitOptions::max_nodes = " +
                    std::to_string(options.max_nodes));
  }
  const int segments = static_cast<int>(segments_l);
  ProfileGrid grid;
  grid.start_arc_length_m = samples.front().s;
  grid.node_spacing_m = span / segments;
  grid.num_nodes = segments + 1;
  const int n_nodes = grid.num_nodes;
  const bool use_normals = options.use_normals;
  int n_normals = 0;
  for (const Sample& s : samples) n_normals += (use_normals && s.has_normal) ? 1 : 0;

  // ---- starting point ----
  const double ds = grid.node_spacing_m;
  const double chord_half = std::max(2.0 * ds, 5.0 * options.position_sigma_m);
  const std::vector<double> theta0 = sample_tangent_angles(samples, chord_half);
  const double window_half =
      std::max({2.0 * ds, 2e-3, n_normals > 0 ? 0.0 : 5.0 * options.position_sigma_m});
  std::vector<double> kappa = initial_curvature(samples, theta0, grid, window_half);
  double pose[3];
  initial_pose(samples, grid, kappa, pose);

  // ---- problem ----
  ceres::Problem problem;
  ceres::LossFunction* data_loss = detail::make_loss(options.data_loss);
  ceres::LossFunction* smooth_loss = detail::make_loss(options.smoothness_loss);
  std::vector<double*> blocks;
  const auto cache = std::make_shared<detail::ProfileCache>(grid);
  for (const Sample& s : samples) {
    const int last = grid.last_node(s.s);
    blocks.assign(1, pose);
    for (int k = 0; k <= last; ++k) blocks.push_back(&kappa[static_cast<size_t>(k)]);
    problem.AddResidualBlock(
        new detail::ProfileSampleCost(detail::ProfileSampleCost::Kind::position, cache, grid,
                                      s.s, s.p, 0.0, options.position_sigma_m),
        data_loss, blocks);
    if (use_normals && s.has_normal) {
      problem.AddResidualBlock(
          new detail::ProfileSampleCost(detail::ProfileSampleCost::Kind::normal, cache, grid,
                                        s.s, s.p, s.psi, options.normal_sigma_rad),
          data_loss, blocks);
    }
  }
  const double prior_weight = options.smoothness_lambda_m2 / ds;
  for (int j = 0; j + 1 < n_nodes; ++j) {
    problem.AddResidualBlock(new detail::SmoothnessCost(prior_weight), smooth_loss,
                             &kappa[static_cast<size_t>(j)], &kappa[static_cast<size_t>(j) + 1]);
  }

  ceres::Solver::Summary solver_summary;
  detail::CeresLogCapture capture;
  // normal equations: the Jacobian is a dense lower triangle (each sample depends on every node
  // before it), and forming JᵀJ costs half of a QR at this size (~100 nodes)
  ceres::Solve(detail::solver_options(options.max_iterations, ceres::DENSE_NORMAL_CHOLESKY),
               &problem, &solver_summary);

  std::vector<double*> all_blocks{pose};
  std::vector<std::string> names{"the start x₀", "the start y₀", "the start angle θ₀"};
  for (int j = 0; j < n_nodes; ++j) {
    all_blocks.push_back(&kappa[static_cast<size_t>(j)]);
    names.push_back("κ at s = " + num((grid.start_arc_length_m + j * ds) * 1e3) + " mm");
  }
  const detail::Covariance cov = detail::covariance_at_solution(
      problem, all_blocks, options.scale_uncertainty_by_residuals, names);

  // ---- results ----
  FitSummary& sum = fit.summary;
  sum.iterations = detail::iteration_count(solver_summary);
  sum.num_parameters = 3 + n_nodes;
  sum.num_residuals = 2 * n_samples + n_normals + (n_nodes - 1);
  sum.initial_cost = solver_summary.initial_cost;
  sum.final_cost = solver_summary.final_cost;
  fit.node_spacing_m = ds;
  for (int j = 0; j < n_nodes; ++j) {
    const double sj = grid.start_arc_length_m + j * ds;
    const ProfilePoint pt = profile_point(grid, pose, kappa.data(), sj);
    fit.node_arc_length_m.push_back(sj);
    fit.node_points_O.push_back(pt.p_O);
    fit.node_tangent_angle_rad.push_back(pt.tangent_angle_rad);
    Estimate k{kappa[static_cast<size_t>(j)], kNaN};
    if (cov.ok) k.sigma = std::sqrt(cov.matrix(3 + j, 3 + j));
    fit.curvature_1_m.push_back(k);
  }
  fit.start_x_m.value = pose[0];
  fit.start_y_m.value = pose[1];
  fit.start_tangent_angle_rad.value = pose[2];
  if (cov.ok) {
    sum.uncertainty_scale = cov.scale;
    fit.start_x_m.sigma = std::sqrt(cov.matrix(0, 0));
    fit.start_y_m.sigma = std::sqrt(cov.matrix(1, 1));
    fit.start_tangent_angle_rad.sigma = std::sqrt(cov.matrix(2, 2));
  }
  double pos_sq = 0.0, ang_sq = 0.0;
  for (const Sample& s : samples) {
    const ProfilePoint pt = profile_point(grid, pose, kappa.data(), s.s);
    pos_sq += (pt.p_O.x - s.p.x) * (pt.p_O.x - s.p.x) + (pt.p_O.y - s.p.y) * (pt.p_O.y - s.p.y);
    if (use_normals && s.has_normal) {
      const double r = wrap_angle_rad(s.psi - (pt.tangent_angle_rad - 0.5 * kPi));
      ang_sq += r * r;
    }
  }
  sum.position_rms_m = std::sqrt(pos_sq / n_samples);
  if (n_normals > 0) sum.angle_rms_rad = std::sqrt(ang_sq / n_normals);
  const double whitened =
      pos_sq / (options.position_sigma_m * options.position_sigma_m) +
      ang_sq / (options.normal_sigma_rad * options.normal_sigma_rad);
  sum.residual_rms = std::sqrt(whitened / (2 * n_samples + n_normals));

  // ---- verdict ----
  const std::string solver_note =
      capture.text().empty() ? std::string() : " [" + capture.text() + "]";
  if (solver_summary.termination_type != ceres::CONVERGENCE) {
    return fail(fit, FitStatus::not_converged,
                "not converged after " + std::to_string(sum.iterations) +
                    " iterations (ProfileFitOptions::max_iterations = " +
                    std::to_string(options.max_iterations) + "): " + solver_summary.message +
                    solver_note);
  }
  if (!cov.ok) return fail(fit, FitStatus::degenerate, cov.message + solver_note);
  std::vector<double> sigmas;
  double kmin = kInf, kmax = -kInf;
  for (const Estimate& k : fit.curvature_1_m) {
    sigmas.push_back(k.sigma);
    kmin = std::min(kmin, k.value);
    kmax = std::max(kmax, k.value);
  }
  std::nth_element(sigmas.begin(), sigmas.begin() + static_cast<long>(sigmas.size() / 2),
                   sigmas.end());
  const double median_sigma = sigmas[sigmas.size() / 2];
  if (!(median_sigma <= options.max_curvature_sigma_1_m)) {
    return fail(fit, FitStatus::arc_too_short,
                "data too sparse or noisy for the grid: median node σ(κ) = " +
                    num(median_sigma, 3) + " m⁻¹ > " + num(options.max_curvature_sigma_1_m, 3) +
                    " m⁻¹ (ProfileFitOptions::max_curvature_sigma_1_m)" + solver_note);
  }
  sum.status = FitStatus::ok;
  sum.usable = true;
  sum.message = "converged in " + std::to_string(sum.iterations) + " iterations: " +
                std::to_string(n_nodes) + " nodes at Δs = " + num(ds * 1e3, 3) +
                " mm, κ in [" + num(kmin, 3) + ", " + num(kmax, 3) +
                "] m⁻¹, median node σ(κ) = " + num(median_sigma, 3) + " m⁻¹, position RMS " +
                num(sum.position_rms_m * 1e3, 3) + " mm" + solver_note;
  return fit;
}

}  // namespace haptex::estimation
