// Checks of the fits' Ceres cost functions against finite differences (ceres::GradientChecker),
// run on the very cost objects the fits build: whitening and Jacobian layout included. For tests
// and for debugging new residuals. Project types only; no Ceres here.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/scene.h"
#include "estimation/curvature_fit.h"
#include "estimation/residuals.h"

namespace haptex::estimation {

struct JacobianCheckReport {
  bool ok = false;                   // every probe within relative_precision
  int cost_functions_checked = 0;
  double max_relative_error = kNaN;  // the worst over all probes (Ceres' measure)
  std::string log;                   // Ceres' error log of the failing probes, if any
};

// Arc residuals (position, and normal when normals_O is not empty) of every point at `params`
// {θ₀, e, κ} about `reference_O`, whitened with options' σ, in the fit's internal scaling
// {θ₀, e/S, κ S} with S the RMS distance of the points from reference_O.
JacobianCheckReport check_arc_jacobians(const std::vector<Vec2>& points_O,
                                        const std::vector<Vec2>& normals_O, Vec2 reference_O,
                                        const std::array<double, 3>& params,
                                        const ArcFitOptions& options = {},
                                        double relative_precision = 1e-6);

// Rolling residual of every step at κ_o.
JacobianCheckReport check_rolling_jacobians(const std::vector<RollingStep>& steps,
                                            double object_curvature_1_m,
                                            const RollingFitOptions& options = {},
                                            double relative_precision = 1e-6);

// Profile residuals (position, and normal where a sample has one) and the smoothness prior at
// `pose` {x₀, y₀, θ₀} and node curvatures `kappa` (grid.num_nodes values).
JacobianCheckReport check_profile_jacobians(const std::vector<ProfileSample>& samples,
                                            const ProfileGrid& grid,
                                            const std::array<double, 3>& pose,
                                            const std::vector<double>& kappa,
                                            const ProfileFitOptions& options = {},
                                            double relative_precision = 1e-6);

}  // namespace haptex::estimation
