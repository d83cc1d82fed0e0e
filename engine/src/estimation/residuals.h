// The residual models behind the curvature fits, with their analytic Jacobians.
//
// These are the exact functions the Ceres cost functions of curvature_fit.h evaluate (before
// whitening by σ and before the robust loss). They are public so that tests can check the
// Jacobians against finite differences and so that other code can evaluate a fitted model
// (e.g. the profile curve between nodes). Project types only; no Ceres here.
#pragma once

#include "core/scene.h"
#include "estimation/curvature_fit.h"

namespace haptex::estimation {

// Wraps an angle to (−π, π].
double wrap_angle_rad(double angle_rad);

// ---- (A) arc, parameters {θ₀, e, κ} (see ArcFit) -----------------------------------------------

// Signed distance (m) from p_O to the arc, > 0 on the outward side (away from the centre when
// κ > 0); the distance to the line through p₀ with normal n₀ when κ = 0. If `jacobian` is not
// null it receives the 3 partial derivatives with respect to (θ₀, e, κ).
double arc_distance_m(const double params[3], Vec2 centroid_O, Vec2 p_O,
                      double* jacobian = nullptr);

// Angle (rad) of the predicted outward normal at the projection of p_O onto the arc, i.e. of
// κq − n₀ with q = p_O − p₀. Jacobian as above. Undefined (NaN-free but arbitrary) when p_O is
// the centre.
double arc_normal_angle_rad(const double params[3], Vec2 centroid_O, Vec2 p_O,
                            double* jacobian = nullptr);

// ---- (B) rolling -------------------------------------------------------------------------------

// κ_f Δσ_f + κ_o Δσ_o − Δφ_rel (rad), unwhitened; d/dκ_o = Δσ_o.
double rolling_residual_rad(double object_curvature_1_m, const RollingStep& step,
                            double* d_dkappa = nullptr);

// ---- (C) curvature profile ---------------------------------------------------------------------

// Nodes s_j = start_arc_length_m + j · node_spacing_m, j = 0 .. num_nodes − 1 (num_nodes >= 2).
struct ProfileGrid {
  double start_arc_length_m = 0.0;
  double node_spacing_m = 1e-3;
  int num_nodes = 0;

  // Segment m ∈ [0, num_nodes − 2] that holds s (clamped: outside the grid the end segments are
  // extended, with κ extrapolated linearly).
  int segment(double arc_length_m) const;
  // The last node whose κ influences the curve at s: segment(s) + 1.
  int last_node(double arc_length_m) const { return segment(arc_length_m) + 1; }
};

struct ProfilePoint {
  Vec2 p_O{kNaN, kNaN};
  double tangent_angle_rad = kNaN;  // θ(s); the outward normal is θ(s) − π/2
};

// Evaluates the profile model at arc length s for the pose {x₀, y₀, θ₀} (the curve at s_0) and
// the node curvatures `kappa` (at least last_node(s) + 1 values are read). Optional outputs:
//   dp_dpose       6 values, row-major 2×3: rows (x, y), columns (x₀, y₀, θ₀);
//   dtheta_dpose   3 values;
//   dp_dkappa      2 · (last_node(s) + 1) values: (∂x/∂κ_k, ∂y/∂κ_k) for k = 0 .. last_node(s);
//   dtheta_dkappa  last_node(s) + 1 values.
// Nodes after last_node(s) do not influence the point. Cost O(last_node(s)); its scratch space
// grows once per thread, so repeated calls do not allocate.
ProfilePoint profile_point(const ProfileGrid& grid, const double pose[3], const double* kappa,
                           double arc_length_m, double* dp_dpose = nullptr,
                           double* dtheta_dpose = nullptr, double* dp_dkappa = nullptr,
                           double* dtheta_dkappa = nullptr);

}  // namespace haptex::estimation
