// (B) Rolling-kinematics fit: closed form and robust Ceres solve of κ_f Δσ_f + κ_o Δσ_o = Δφ.
#include <cmath>

#include "estimation/cost_functions.h"
#include "estimation/curvature_fit.h"
#include "estimation/residuals.h"
#include "estimation/solver_support.h"

namespace haptex::estimation {
namespace {

using detail::num;

RollingFit fail(RollingFit fit, FitStatus status, std::string message) {
  fit.summary.status = status;
  fit.summary.usable = false;
  fit.summary.message = std::move(message);
  return fit;
}

double step_sigma(const RollingStep& step, const RollingFitOptions& options) {
  return std::isnan(step.sigma_rad) ? options.step_sigma_rad : step.sigma_rad;
}

// Shared checks of both variants. Returns false (and fills `fit`) when the fit cannot run.
bool check_steps(const std::vector<RollingStep>& steps, const RollingFitOptions& options,
                 RollingFit& fit) {
  fit.summary.num_samples = static_cast<int>(steps.size());
  fit.summary.num_parameters = 1;
  std::vector<std::string> problems;
  detail::check_positive(options.step_sigma_rad, "RollingFitOptions::step_sigma_rad", problems);
  detail::check_positive(options.max_curvature_sigma_1_m,
                         "RollingFitOptions::max_curvature_sigma_1_m", problems);
  detail::check_at_least(options.min_steps, 2, "RollingFitOptions::min_steps", problems);
  detail::check_at_least(options.max_iterations, 1, "RollingFitOptions::max_iterations", problems);
  detail::check_loss(options.loss, "RollingFitOptions::loss", problems);
  if (!(options.min_object_travel_m >= 0.0)) {
    problems.push_back("RollingFitOptions::min_object_travel_m = " +
                       num(options.min_object_travel_m) +
                       "; violated constraint min_object_travel_m >= 0");
  }
  for (size_t k = 0; k < steps.size() && problems.empty(); ++k) {
    const RollingStep& s = steps[k];
    if (!std::isfinite(s.dphi_rel_rad) || !std::isfinite(s.dsigma_f_m) ||
        !std::isfinite(s.dsigma_o_m) || !std::isfinite(s.tip_curvature_1_m)) {
      problems.push_back("steps[" + std::to_string(k) + "] has a field that is not finite");
    } else if (!std::isnan(s.sigma_rad) && !(s.sigma_rad > 0.0 && std::isfinite(s.sigma_rad))) {
      problems.push_back("steps[" + std::to_string(k) + "].sigma_rad = " + num(s.sigma_rad) +
                         "; violated constraint sigma_rad > 0 (or NaN for the default)");
    }
  }
  if (!problems.empty()) {
    fit = fail(fit, FitStatus::invalid_input, detail::join_lines(problems));
    return false;
  }
  if (static_cast<int>(steps.size()) < options.min_steps) {
    fit = fail(fit, FitStatus::too_few_points,
               "too few steps: " + std::to_string(steps.size()) + " given, at least " +
                   std::to_string(options.min_steps) + " needed (RollingFitOptions::min_steps)");
    return false;
  }
  double travel_sq = 0.0;
  for (const RollingStep& s : steps) travel_sq += s.dsigma_o_m * s.dsigma_o_m;
  if (!(std::sqrt(travel_sq) > options.min_object_travel_m)) {
    fit = fail(fit, FitStatus::degenerate,
               "degenerate: the contact hardly moved on the object (sqrt(Σ Δσ_o²) = " +
                   num(std::sqrt(travel_sq) * 1e3, 3) + " mm <= " +
                   num(options.min_object_travel_m * 1e3, 3) +
                   " mm, RollingFitOptions::min_object_travel_m): κ_o is unbounded (a corner?) or "
                   "there was no motion");
    return false;
  }
  return true;
}

// RMS figures and the σ verdict shared by both variants.
void finish(const std::vector<RollingStep>& steps, const RollingFitOptions& options,
            const std::string& how, RollingFit& fit) {
  double sq = 0.0, wsq = 0.0;
  for (const RollingStep& s : steps) {
    const double r = rolling_residual_rad(fit.curvature_1_m.value, s);
    const double sigma = step_sigma(s, options);
    sq += r * r;
    wsq += r * r / (sigma * sigma);
  }
  const double n = static_cast<double>(steps.size());
  fit.summary.num_residuals = static_cast<int>(steps.size());
  fit.summary.residual_rms = std::sqrt(wsq / n);
  fit.summary.angle_rms_rad = std::sqrt(sq / n);  // the residual is an angle mismatch
  if (!(fit.curvature_1_m.sigma <= options.max_curvature_sigma_1_m)) {
    fit = fail(fit, FitStatus::arc_too_short,
               "steps too short for the noise: σ(κ_o) = " + num(fit.curvature_1_m.sigma, 3) +
                   " m⁻¹ > " + num(options.max_curvature_sigma_1_m, 3) +
                   " m⁻¹ (RollingFitOptions::max_curvature_sigma_1_m)");
    return;
  }
  fit.summary.status = FitStatus::ok;
  fit.summary.usable = true;
  fit.summary.message = how + ": κ_o = " + num(fit.curvature_1_m.value) + " ± " +
                        num(fit.curvature_1_m.sigma, 3) + " m⁻¹ from " +
                        std::to_string(steps.size()) + " steps, residual RMS " +
                        num(fit.summary.angle_rms_rad, 3) + " rad";
}

}  // namespace

RollingFit fit_rolling_closed_form(const std::vector<RollingStep>& steps,
                                   const RollingFitOptions& options) {
  RollingFit fit;
  if (!check_steps(steps, options, fit)) return fit;
  // weighted least squares in one unknown: κ̂ = Σ w x y / Σ w x², x = Δσ_o, y = Δφ − κ_f Δσ_f
  double sxx = 0.0, sxy = 0.0;
  for (const RollingStep& s : steps) {
    const double w = 1.0 / (step_sigma(s, options) * step_sigma(s, options));
    sxx += w * s.dsigma_o_m * s.dsigma_o_m;
    sxy += w * s.dsigma_o_m * (s.dphi_rel_rad - s.tip_curvature_1_m * s.dsigma_f_m);
  }
  const double kappa = sxy / sxx;
  double chi2 = 0.0;
  for (const RollingStep& s : steps) {
    const double r = rolling_residual_rad(kappa, s) / step_sigma(s, options);
    chi2 += r * r;
  }
  const double dof = static_cast<double>(steps.size()) - 1.0;
  const double scale = options.scale_uncertainty_by_residuals ? std::sqrt(chi2 / dof) : 1.0;
  fit.curvature_1_m = {kappa, scale / std::sqrt(sxx)};
  fit.summary.uncertainty_scale = scale;
  fit.summary.initial_cost = fit.summary.final_cost = 0.5 * chi2;
  finish(steps, options, "closed form", fit);
  return fit;
}

RollingFit fit_rolling(const std::vector<RollingStep>& steps, const RollingFitOptions& options) {
  detail::ensure_quiet_logging();
  RollingFit fit;
  if (!check_steps(steps, options, fit)) return fit;
  double kappa = options.initial_curvature_1_m;
  if (!std::isfinite(kappa)) kappa = fit_rolling_closed_form(steps, options).curvature_1_m.value;

  ceres::Problem problem;
  ceres::LossFunction* loss = detail::make_loss(options.loss);
  for (const RollingStep& s : steps) {
    problem.AddResidualBlock(new detail::RollingCost(s, step_sigma(s, options)), loss, &kappa);
  }
  ceres::Solver::Summary solver_summary;
  detail::CeresLogCapture capture;
  ceres::Solve(detail::solver_options(options.max_iterations), &problem, &solver_summary);
  const detail::Covariance cov = detail::covariance_at_solution(
      problem, {&kappa}, options.scale_uncertainty_by_residuals, {"the curvature κ_o"});

  fit.curvature_1_m.value = kappa;
  fit.summary.iterations = detail::iteration_count(solver_summary);
  fit.summary.initial_cost = solver_summary.initial_cost;
  fit.summary.final_cost = solver_summary.final_cost;
  const std::string solver_note =
      capture.text().empty() ? std::string() : " [" + capture.text() + "]";
  if (solver_summary.termination_type != ceres::CONVERGENCE) {
    return fail(fit, FitStatus::not_converged,
                "not converged after " + std::to_string(fit.summary.iterations) +
                    " iterations: " + solver_summary.message + solver_note);
  }
  if (!cov.ok) return fail(fit, FitStatus::degenerate, cov.message + solver_note);
  fit.curvature_1_m.sigma = std::sqrt(cov.matrix(0, 0));
  fit.summary.uncertainty_scale = cov.scale;
  finish(steps, options,
         "robust fit converged in " + std::to_string(fit.summary.iterations) + " iterations",
         fit);
  if (fit.summary.usable) fit.summary.message += solver_note;
  return fit;
}

}  // namespace haptex::estimation
