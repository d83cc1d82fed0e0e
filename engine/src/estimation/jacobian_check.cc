#include "estimation/jacobian_check.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "estimation/cost_functions.h"
#include "estimation/solver_support.h"

namespace haptex::estimation {
namespace {

// Probes one cost function at `parameters` and folds the result into `report`.
void probe(const ceres::CostFunction& cost, const std::vector<const double*>& parameters,
           double relative_precision, const std::string& label, JacobianCheckReport& report) {
  // GradientChecker differentiates with Ridders' method, whose first step is at least
  // ridders_relative_initial_step_size in absolute terms (default 1e-2). In SI units that is
  // 10 mm for a position or offset, far outside the residuals' linear range at this scale,
  // so start at 1e-4 (0.1 mm) instead; Ridders then shrinks the step and extrapolates.
  ceres::NumericDiffOptions numeric;
  numeric.ridders_relative_initial_step_size = 1e-4;
  const std::vector<const ceres::Manifold*>* euclidean = nullptr;  // all blocks Euclidean
  const ceres::GradientChecker checker(&cost, euclidean, numeric);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(parameters.data(), relative_precision, &results);
  ++report.cost_functions_checked;
  const double err = results.maximum_relative_error;
  report.max_relative_error =
      std::isnan(report.max_relative_error) ? err : std::max(report.max_relative_error, err);
  if (!ok) {
    report.ok = false;
    report.log += label + ": " + results.error_log + "\n";
  }
}

JacobianCheckReport start_report() {
  detail::ensure_quiet_logging();
  JacobianCheckReport r;
  r.ok = true;
  return r;
}

}  // namespace

JacobianCheckReport check_arc_jacobians(const std::vector<Vec2>& points_O,
                                        const std::vector<Vec2>& normals_O, Vec2 reference_O,
                                        const std::array<double, 3>& params,
                                        const ArcFitOptions& options,
                                        double relative_precision) {
  JacobianCheckReport report = start_report();
  // the fit's scaling: S = RMS distance of the points from the reference point
  double rms = 0.0;
  for (const Vec2& p : points_O) {
    rms += (p.x - reference_O.x) * (p.x - reference_O.x) +
           (p.y - reference_O.y) * (p.y - reference_O.y);
  }
  const detail::ArcScaling scaling{
      points_O.empty() ? 1.0 : std::sqrt(rms / static_cast<double>(points_O.size()))};
  const std::array<double, 3> scaled{params[0], params[1] / scaling.scale_m,
                                     params[2] * scaling.scale_m};
  const std::vector<const double*> blocks{scaled.data()};
  for (size_t i = 0; i < points_O.size(); ++i) {
    const detail::ArcPositionCost pos(reference_O, points_O[i], options.position_sigma_m,
                                      scaling);
    probe(pos, blocks, relative_precision, "arc position " + std::to_string(i), report);
    if (i < normals_O.size()) {
      const detail::ArcNormalCost nrm(reference_O, points_O[i],
                                      std::atan2(normals_O[i].y, normals_O[i].x),
                                      options.normal_sigma_rad, scaling);
      probe(nrm, blocks, relative_precision, "arc normal " + std::to_string(i), report);
    }
  }
  return report;
}

JacobianCheckReport check_rolling_jacobians(const std::vector<RollingStep>& steps,
                                            double object_curvature_1_m,
                                            const RollingFitOptions& options,
                                            double relative_precision) {
  JacobianCheckReport report = start_report();
  const std::vector<const double*> blocks{&object_curvature_1_m};
  for (size_t k = 0; k < steps.size(); ++k) {
    const double sigma =
        std::isnan(steps[k].sigma_rad) ? options.step_sigma_rad : steps[k].sigma_rad;
    const detail::RollingCost cost(steps[k], sigma);
    probe(cost, blocks, relative_precision, "rolling step " + std::to_string(k), report);
  }
  return report;
}

JacobianCheckReport check_profile_jacobians(const std::vector<ProfileSample>& samples,
                                            const ProfileGrid& grid,
                                            const std::array<double, 3>& pose,
                                            const std::vector<double>& kappa,
                                            const ProfileFitOptions& options,
                                            double relative_precision) {
  JacobianCheckReport report = start_report();
  if (static_cast<int>(kappa.size()) != grid.num_nodes || grid.num_nodes < 2) {
    report.ok = false;
    report.log = "kappa: expected grid.num_nodes = " + std::to_string(grid.num_nodes) +
                 " (>= 2) values, got " + std::to_string(kappa.size());
    return report;
  }
  using Kind = detail::ProfileSampleCost::Kind;
  const auto cache = std::make_shared<detail::ProfileCache>(grid);  // as in the fit
  for (size_t i = 0; i < samples.size(); ++i) {
    const ProfileSample& s = samples[i];
    std::vector<const double*> blocks{pose.data()};
    for (int k = 0; k <= grid.last_node(s.arc_length_m); ++k) {
      blocks.push_back(&kappa[static_cast<size_t>(k)]);
    }
    const detail::ProfileSampleCost pos(Kind::position, cache, grid, s.arc_length_m, s.p_O, 0.0,
                                        options.position_sigma_m);
    probe(pos, blocks, relative_precision, "profile position " + std::to_string(i), report);
    // the cached evaluation must agree with the public, uncached model
    double r[2];
    pos.Evaluate(blocks.data(), r, nullptr);
    const ProfilePoint direct = profile_point(grid, pose.data(), kappa.data(), s.arc_length_m);
    const double expect[2] = {(direct.p_O.x - s.p_O.x) / options.position_sigma_m,
                              (direct.p_O.y - s.p_O.y) / options.position_sigma_m};
    for (int c = 0; c < 2; ++c) {
      if (!(std::abs(r[c] - expect[c]) <= 1e-12 * (1.0 + std::abs(expect[c])))) {
        report.ok = false;
        report.log += "profile position " + std::to_string(i) +
                      ": cached residual differs from profile_point\n";
      }
    }
    if (detail::finite(s.normal_O)) {
      const detail::ProfileSampleCost nrm(Kind::normal, cache, grid, s.arc_length_m, s.p_O,
                                          std::atan2(s.normal_O.y, s.normal_O.x),
                                          options.normal_sigma_rad);
      probe(nrm, blocks, relative_precision, "profile normal " + std::to_string(i), report);
    }
  }
  const detail::SmoothnessCost prior(options.smoothness_lambda_m2 / grid.node_spacing_m);
  for (size_t j = 0; j + 1 < kappa.size(); ++j) {
    probe(prior, {&kappa[j], &kappa[j + 1]}, relative_precision,
          "smoothness " + std::to_string(j), report);
  }
  return report;
}

}  // namespace haptex::estimation
