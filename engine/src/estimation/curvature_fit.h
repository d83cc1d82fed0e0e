// Curvature estimators: least-squares fits of object curvature from contact data (SCIENCE §2.4).
//
//   (A) fit_arc                 local circle / arc fit of contact points (and optionally normals),
//                               in the gauge-free Karimäki/Chernov form, stable as κ → 0;
//   (B) fit_rolling_closed_form rolling-kinematics fit κ_f Δσ_f + κ_o Δσ_o = Δφ_rel, closed form;
//       fit_rolling             the same residual solved with a robust loss;
//   (C) fit_curvature_profile   piecewise-linear κ(s) along arc length, integrated forward from an
//                               initial pose, with a robust smoothness prior (features = peaks).
//
// Every fit returns a result with a FitSummary: whether the answer is usable and, when it is not,
// a message that says why (too few points, arc too short for the noise, not converged, degenerate
// geometry, invalid input). No fit throws and none returns a bare number; every estimate comes
// with its standard uncertainty (Estimate::sigma).
//
// This module is the only one that uses Ceres. This header speaks project types only (no Ceres,
// glog or Eigen), so plugins and tests compile without them. The first fit in a process makes
// glog quiet (no stderr output below FATAL, no log files; what Ceres says goes into the fit's
// message instead) unless the application initialised glog itself. An application that wants
// its own glog set-up must therefore call google::InitGoogleLogging before its first fit (glog
// aborts on a second initialisation). Fits are reentrant and may run on several threads.
//
// Conventions (SCIENCE intro, objects.h): SI units; the contour runs counter-clockwise with the
// material on its left; curvature is positive where the boundary is convex; normals are the
// object's outward normals (any length > 0). Points may be given in any fixed frame; we call it
// O (the object frame), and every output is expressed in the same frame.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/scene.h"

namespace haptex::estimation {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A value with its standard (1σ) uncertainty, in the unit of the field that holds it.
struct Estimate {
  double value = kNaN;
  double sigma = kNaN;  // NaN when it could not be computed (e.g. degenerate geometry)
};

// Why a fit ended. Only `ok` is usable.
enum class FitStatus {
  ok,              // converged, geometry well determined, uncertainty within the configured limit
  invalid_input,   // sizes disagree, NaN/inf in the data, or an option out of range
  too_few_points,  // fewer samples than the fit needs (see the options' min_* fields)
  arc_too_short,   // the data do not span enough arc for the noise (curvature σ above the limit)
  not_converged,   // the solver hit its iteration limit or failed
  degenerate,      // the parameters are not determined by the data (e.g. coincident points,
                   // no motion on the object); the message names the cause
};

// "ok", "invalid_input", ... (for messages and logs).
const char* fit_status_name(FitStatus status);

// What every fit reports besides its estimates. Whenever the solver ran, the estimates are
// filled in even if the fit is not usable (e.g. an arc too short for the noise reports κ with
// its large σ); the usable flag, not NaN-ness, says whether to trust them.
struct FitSummary {
  FitStatus status = FitStatus::invalid_input;
  bool usable = false;
  std::string message = "fit not run";  // always set: a one-line account, or why not usable
  int iterations = 0;                   // solver iterations (0 for closed forms)
  int num_samples = 0;                  // data samples (points, steps) used
  int num_residuals = 0;                // scalar residuals, prior terms included
  int num_parameters = 0;
  double initial_cost = kNaN;  // ½ Σ ρ(r²) of the whitened residuals at the initial guess
  double final_cost = kNaN;    // same at the solution
  double residual_rms = kNaN;  // RMS of the whitened data residuals (≈ 1 when the σ are right)
  double position_rms_m = kNaN;  // RMS position residual of the data (arc: distance to the arc)
  double angle_rms_rad = kNaN;   // RMS angle residual: normal angles (arc, profile; NaN when no
                                 // normals were fitted) or κ_f Δσ_f + κ_o Δσ_o − Δφ (rolling)
  double uncertainty_scale = kNaN;  // factor applied to the nominal σ: sqrt(Σr̃²/(m − p)) or 1
};

// Robust loss applied to whitened residuals (residual / σ), so `scale` is in units of σ.
enum class LossKind { none, huber, cauchy };
struct RobustLoss {
  LossKind kind = LossKind::huber;
  double scale = 2.0;  // > 0; the residual size where the loss leaves its quadratic zone (in σ)
};

// ---------------------------------------------------------------------------------------------
// (A) Arc fit.
//
// Parameters (θ₀, e, κ) around the data centroid m (see reference_point_O): n₀ = (cos θ₀,
// sin θ₀) is the inward normal (toward the centre when κ > 0) at p₀ = m + e n₀, the arc point
// nearest m. The centre is p₀ + n₀/κ. Residual per point (SCIENCE §2.4(A)), with q = p_i − p₀:
//   r_i = (κ|q|² − 2 q·n₀) / (1 + sqrt(1 + κ²|q|² − 2κ q·n₀)) / σ_p,
// the signed distance to the arc (> 0 on the outward side), equal to the line distance at κ = 0.
// Optional normal residual wrap(ψ_i − ψ̂_i)/σ_ψ, with the predicted outward normal ∝ κq − n₀
// (SCIENCE writes n₀ − κq, which is the inward normal for this n₀).
// Starting point: the best (least Σd²) of the Kåsa circle, a parabola in the principal frame and
// the principal line, so that short arcs and lines start well too. The solver works on the
// scaled parameters (θ₀, e/S, κS), S = RMS distance of the points from m.
//
// The sign of κ: with normals (or an outward hint) it follows the conventions above (concave
// arcs give κ < 0). With points only it is not observable; the fit then reports κ ≥ 0 (the
// centre on the material side) and sets `oriented = false`.
struct ArcFitOptions {
  double position_sigma_m = 1e-3;    // σ_p of each point; > 0
  double normal_sigma_rad = 0.017453292519943295;  // σ_ψ of each normal (1°); > 0
  bool use_normals = true;           // fit the normals when they are given
  RobustLoss loss;                   // on every residual (default Huber at 2σ)
  Vec2 outward_hint_O{kNaN, kNaN};   // optional: a direction pointing out of the material near
                                     // the points; orients κ when no normals are given
  int min_points = 5;                // >= 4 (3 parameters + 1 for the residual variance)
  double max_curvature_sigma_1_m = 20.0;  // σ(κ) above this makes the fit unusable
                                          // ("arc too short for the noise"); > 0 [A]
  bool scale_uncertainty_by_residuals = true;  // covariance × reduced χ² (else nominal σ only)
  int max_iterations = 100;          // Levenberg–Marquardt iterations; >= 1
};

struct ArcFit {
  FitSummary summary;
  Estimate curvature_1_m;          // κ: 1/m, > 0 convex
  Estimate radius_m;               // 1/|κ|; value +inf (sigma +inf) when κ = 0
  Vec2 centre_O{kNaN, kNaN};       // p₀ + n₀/κ; both coordinates ±inf when κ = 0
  Vec2 centre_sigma_m{kNaN, kNaN};  // standard uncertainty of centre_O.x and .y (inf if κ = 0)
  std::array<double, 4> centre_covariance_m2{kNaN, kNaN, kNaN, kNaN};  // row-major 2×2
  bool oriented = false;  // the sign of κ came from normals or the hint (else assumed convex)

  // The gauge-free parameters themselves.
  Vec2 reference_point_O{kNaN, kNaN};  // m: the data centroid; for near-full circles (centroid
                                       // within R/2 of the centre, where θ₀ would be
                                       // ill-determined) the data point nearest the centroid
  Estimate normal_angle_rad;        // θ₀ in (−π, π]: direction of the inward normal n₀ at p₀
  Estimate offset_m;                // e: p₀ = m + e n₀
  Vec2 nearest_point_O{kNaN, kNaN};  // p₀
  // Covariance of (θ₀, e, κ), row-major 3×3, units rad, m, 1/m.
  std::array<double, 9> covariance{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
};

// @pre nothing: bad input gives a summary with status invalid_input (no exception).
// `normals_O` is empty (points only) or one outward normal per point (need not be unit length).
ArcFit fit_arc(const std::vector<Vec2>& points_O, const std::vector<Vec2>& normals_O,
               const ArcFitOptions& options = {});
ArcFit fit_arc(const std::vector<Vec2>& points_O, const ArcFitOptions& options = {});

// The algebraic Kåsa fit: linear least squares on x² + y² + Dx + Ey + F = 0 (in centred and
// scaled coordinates). Biased toward small circles on short noisy arcs; fit_arc uses it only as
// one of its starting points. `ok` is false for fewer than 3 points or collinear points.
struct AlgebraicCircle {
  bool ok = false;
  Vec2 centre_O{kNaN, kNaN};
  double radius_m = kNaN;
};
AlgebraicCircle kasa_circle_fit(const std::vector<Vec2>& points_O);

// ---------------------------------------------------------------------------------------------
// (B) Rolling-kinematics fit (SCIENCE §2.3–2.4(B)). One step k of finger motion over the object:
//   r_k = (κ_f Δσ_f,k + κ_o Δσ_o,k − Δφ_rel,k) / σ_k,   linear in κ_o, so
//   κ̂_o = Σ w Δσ_o (Δφ − κ_f Δσ_f) / Σ w Δσ_o²,   w = 1/σ_k².
// Δσ_f and Δσ_o are arc lengths travelled by the contact on the finger and on the object, in
// the same direction (the common tangent); Δφ_rel is the rotation of the object relative to the
// finger (the finger's own rotation when the object is held still).
struct RollingStep {
  double dphi_rel_rad = kNaN;       // Δφ_rel
  double dsigma_f_m = kNaN;         // Δσ_f
  double dsigma_o_m = kNaN;         // Δσ_o
  double tip_curvature_1_m = kNaN;  // κ_f: 1/r_f for a round tip, 0 for a flat one
  double sigma_rad = kNaN;          // σ_k of this step's residual; NaN: options.step_sigma_rad
};

struct RollingFitOptions {
  double step_sigma_rad = 0.01;   // default σ_k; > 0 [A]
  RobustLoss loss;                // fit_rolling only (the closed form is plain least squares)
  int min_steps = 3;              // >= 2
  double min_object_travel_m = 1e-4;  // sqrt(Σ Δσ_o²) below this: degenerate (no motion on the
                                      // object, or a corner where κ_o → ∞); >= 0
  double max_curvature_sigma_1_m = 20.0;  // σ(κ_o) above this: unusable; > 0 [A]
  bool scale_uncertainty_by_residuals = true;
  double initial_curvature_1_m = kNaN;  // fit_rolling's start; NaN: the closed form
  int max_iterations = 50;
};

struct RollingFit {
  FitSummary summary;
  Estimate curvature_1_m;  // κ_o
};

RollingFit fit_rolling_closed_form(const std::vector<RollingStep>& steps,
                                   const RollingFitOptions& options = {});
RollingFit fit_rolling(const std::vector<RollingStep>& steps,
                       const RollingFitOptions& options = {});

// ---------------------------------------------------------------------------------------------
// (C) Curvature-profile fit along arc length (SCIENCE §2.4(C)).
//
// Model: nodes s_j = s_0 + j Δs spanning the samples' arc lengths, κ(s) piecewise linear
// between the nodes, tangent angle θ(s) = θ₀ + ∫κ ds (exact, piecewise quadratic) and position
// p(s) = p₀ + ∫(cos θ, sin θ) ds (3-point Gauss–Legendre per segment). The outward normal is the
// tangent turned by −90°: ψ(s) = θ(s) − π/2. Residuals: (p(s_i) − p_i)/σ_p for each sample (its
// arc length gives the association), wrap(ψ_i − ψ(s_i))/σ_ψ when it has a normal, and the
// smoothness prior λ (κ_{j+1} − κ_j)/Δs under a robust loss, so that features show as sparse
// peaks instead of being smeared.
struct ProfileSample {
  double arc_length_m = kNaN;       // s of the sample along the contour (CCW)
  Vec2 p_O{kNaN, kNaN};             // measured contact point
  Vec2 normal_O{kNaN, kNaN};        // measured outward normal; NaN components: none
};

struct ProfileFitOptions {
  double node_spacing_m = 1e-3;     // requested Δs (the grid uses span/round(span/Δs)); > 0
  double position_sigma_m = 1e-3;   // σ_p; > 0
  double normal_sigma_rad = 0.017453292519943295;  // σ_ψ (1°); > 0
  bool use_normals = true;
  RobustLoss data_loss;             // on the point and normal residuals (Huber at 2σ)
  double smoothness_lambda_m2 = 1e-4;  // λ: prior residual λ Δκ/Δs; > 0 [A]. With Δs = 1 mm a
                                       // node-to-node step of 10 m⁻¹ costs one σ.
  RobustLoss smoothness_loss{LossKind::huber, 1.0};  // Huber: total-variation-like beyond 1
  int min_samples = 5;
  int max_nodes = 2000;             // refuse larger grids (invalid_input)
  double max_curvature_sigma_1_m = kInf;  // median node σ(κ) above this: unusable
  bool scale_uncertainty_by_residuals = true;
  int max_iterations = 200;
};

// Per-node uncertainty: the Gauss–Newton posterior σ of κ_j with the smoothness prior included
// (the diagonal of (JᵀJ)⁻¹ over data and prior). It covers the smoothing bias the prior may
// introduce, so on a profile that really is smooth the scatter of κ̂_j between repeated
// measurements is smaller (about 0.6 σ for the defaults on a straight edge with 0.5° normals).
struct ProfileFit {
  FitSummary summary;
  double node_spacing_m = kNaN;              // actual Δs
  std::vector<double> node_arc_length_m;     // s_j
  std::vector<Estimate> curvature_1_m;       // κ_j with per-node uncertainty (see above)
  std::vector<Vec2> node_points_O;           // fitted p(s_j)
  std::vector<double> node_tangent_angle_rad;  // fitted θ(s_j)
  Estimate start_x_m, start_y_m;             // p₀ = p(s_0)
  Estimate start_tangent_angle_rad;          // θ₀ = θ(s_0)

  // κ at arc length s by linear interpolation of the nodes (clamped to the grid); NaN if empty.
  double curvature_at(double arc_length_m) const;
};

// Samples may come in any order (they are sorted by arc length).
ProfileFit fit_curvature_profile(const std::vector<ProfileSample>& samples,
                                 const ProfileFitOptions& options = {});

}  // namespace haptex::estimation
