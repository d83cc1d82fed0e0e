// What the robot learns from its contact samples: curvature along the surface, features and
// friction (SCIENCE §1, §2.4, §5). Built on the fits of curvature_fit.h; this header speaks project
// types only (no Ceres), so that the estimator plugins (plugins/estimators/) can link this module
// and stay out of Ceres' way: Ceres remains private to engine/src/estimation/.
//
// The input is a time-ordered list of ContactObservation (the plugin ABI's haptex_estimator_sample
// in our types), in the estimated object frame O. A *path* is a run of consecutive samples of one
// finger within one phase: either a still segment (the object held still; its samples share one
// exact object pose, so curvature fitted along it does not depend on the pose estimate) or a
// stretch of rolling while the object turned (its place in O is only as good as the estimate).
// Curvature is fitted along each path, in the path's own arc length (the contact's travel over
// the object), and placed on the host's contour by the samples' arc length.
#pragma once

#include <string>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {

struct ContactObservation {
  double time_s = kNaN;
  int finger = 0;
  int phase = 0;
  int segment = -1;  // >= 0: a still segment
  bool moving = false, holding = false, sliding = false, tactile = false;
  double s_m = kNaN;                   // arc length on the host's contour (NaN: unknown)
  Vec2 p_O{kNaN, kNaN};
  Vec2 n_O{kNaN, kNaN};                // outward unit normal
  double tip_angle_O_rad = kNaN;       // the fingertip frame's angle in O
  double tip_curvature_1_m = 0.0;      // κ_f
  double contact_on_tip_m = kNaN;      // σ_f
  double normal_N = kNaN;
  double tangential_N = kNaN;          // on the object along the CCW tangent
  double slip_speed_m_s = kNaN;
  double tactile_peak_fraction = kNaN;
  double tactile_spread_m = kNaN;
  int tactile_peaks = 0;
  double contact_spread_m = 0.0;
  double force_transient_N = kNaN;
  double skin_accel_m_s2 = kNaN;    // largest |skin acceleration| since the last sample (NaN: no sensor)
  double position_sigma_m = kNaN;   // this sample's noise model (NaN: the options' σ)
  double normal_sigma_rad = kNaN;
};

// One curvature estimate on the surface.
struct CurvaturePoint {
  double s_m = kNaN;          // on the host's contour
  double path_s_m = kNaN;     // along its own path (from the path's first sample)
  Vec2 p_O{kNaN, kNaN};
  Estimate curvature_1_m;
  int path = -1;              // index into the paths of split_paths
  int segment = -1;           // the still segment, -1 while the object turned
  int finger = 0;
};

// A run of consecutive samples of one finger within one phase (indices into the observations).
struct Path {
  int finger = 0;
  int phase = 0;
  int segment = -1;
  bool still = false;    // a still segment: the moving finger over the object held still
  bool rolling = false;  // a holding finger rolling while the object turned (phase 1)
  // Only still and rolling paths explore the surface; the others (a holder's creep, a mover's
  // start-up) are kept for the record but give no curvature.
  bool explores() const { return still || rolling; }
  std::vector<size_t> samples;  // in time order, bridged samples left out (see options)
  std::vector<double> path_s_m; // the contact's travel over the object from the first sample
};

// Splits the observations into paths. A sample whose pad touched at two points further apart
// than `bridge_spread_m` (or whose tactile image has two blobs) is left out: its point is the mean
// of two contacts, off the surface. A new path also starts after a jump of more than `max_gap_m`.
std::vector<Path> split_paths(const std::vector<ContactObservation>& obs, double bridge_spread_m = 1e-3,
                              double max_gap_m = 3e-3);

enum class LocalMethod {
  arc_windows,  // (A) arc fits over windows of window_m along each path
  profile       // (C) curvature-profile fit along each path (robust smoothness prior)
};

struct LocalCurvatureOptions {
  LocalMethod method = LocalMethod::profile;
  double window_m = 3e-3;    // arc windows: the window length; >= 2 * step
  double step_m = 0.5e-3;    // spacing of the estimates (arc windows) or of the nodes (profile)
  int min_samples = 6;       // a path (window) with fewer samples gives no estimate
  // Rolling paths too (off by default): their normals in O are ψ_W − θ̂_O, and θ̂_O comes from the
  // same rolling kinematics with the running curvature estimate, so their curvature mostly
  // repeats that estimate (and the centre estimate's scatter enters their positions).
  bool use_rolling = false;
  double min_path_m = 1e-3;  // shorter paths give no estimate
  ArcFitOptions arc;         // σ_p, σ_ψ (unless the samples carry theirs), loss
  ProfileFitOptions profile;
};

// Curvature along every exploring path that is long enough, in order of the host's arc length.
std::vector<CurvaturePoint> local_curvature(const std::vector<ContactObservation>& obs,
                                            const std::vector<Path>& paths,
                                            const LocalCurvatureOptions& options);

// Places curvature points of `path` (path_s_m set) on the host's contour again: s_m and p_O from
// the path's samples as they are now (the host's arc lengths move as its contour grows).
void place_on_contour(const std::vector<ContactObservation>& obs, const Path& path, int path_index,
                      std::vector<CurvaturePoint>& points);

// The object as one circle: the robust inverse-variance mean of one arc fit per still segment
// (only still segments: they are free of pose errors), with segments that hold a feature left out.
struct SegmentArc {
  int path = -1;
  int segment = -1;
  int finger = 0;
  int samples = 0;
  double length_m = 0.0;           // the contact's travel over the object
  ArcFit arc;                      // points and normals of the whole segment
  RollingFit rolling;              // finger rotation versus contact travel (cross-check)
  double predicted_sigma_1_m = kNaN;  // SCIENCE §2.4 limit for this segment (see below)
  bool used = false;               // in the mean
  std::string why_not;             // when not used
};

struct CircleEstimate {
  FitSummary summary;
  Estimate curvature_1_m;
  Estimate radius_m;
  double predicted_sigma_1_m = kNaN;  // combined §2.4 limit of the segments used
  double arc_length_used_m = 0.0;
  int samples_used = 0;
  int segments_used = 0;
  Estimate rolling_curvature_1_m;     // the same from the rolling fits (cross-check)
  std::vector<SegmentArc> segments;
};

struct CircleOptions {
  ArcFitOptions arc;
  RollingFitOptions rolling;
  double min_segment_m = 1.5e-3;  // shorter still segments are not used
  int min_samples = 6;
  double outlier_sigmas = 4.0;    // segments further than this from the weighted median are dropped
};

// The §2.4 statistical limit of an arc fit of N points spread uniformly over an arc of length L
// with position noise σ_p and normal-angle noise σ_ψ: positions alone sqrt(720/N) σ_p / L²,
// normals alone σ_ψ sqrt(12/N) / L, combined as independent information (1/σ² added).
// Either σ may be +inf (that information absent).
double arc_curvature_limit_1_m(int num_points, double arc_length_m, double sigma_p_m, double sigma_psi_rad);

// One still segment's arc and rolling fits (a path that is not still gives why_not and no fit).
SegmentArc fit_segment_arc(const std::vector<ContactObservation>& obs, const Path& path, int path_index,
                           const CircleOptions& options);

// The robust mean over segments fitted by fit_segment_arc. `exclude` lists arc-length intervals
// [first, second] (features): segments that reach into one are left out. `s_range` of each
// segment (its samples' host arc lengths) decides that.
CircleEstimate combine_segments(std::vector<SegmentArc> segments,
                                const std::vector<std::pair<double, double>>& segment_s_ranges,
                                const std::vector<std::pair<double, double>>& exclude,
                                const CircleOptions& options);

// Both steps over every path.
CircleEstimate estimate_circle(const std::vector<ContactObservation>& obs, const std::vector<Path>& paths,
                               const std::vector<std::pair<double, double>>& exclude,
                               const CircleOptions& options);

// The host arc-length range [min, max] of a path's samples (NaN, NaN when none has one).
std::pair<double, double> host_s_range(const std::vector<ContactObservation>& obs, const Path& path);

// ---- features (SCIENCE §1.2)

enum class FeatureConvexity { convex, concave };
enum class FeatureKind { bump, ridge, groove, corner };

struct DetectedFeature {
  FeatureKind kind = FeatureKind::bump;
  FeatureConvexity convexity = FeatureConvexity::convex;
  bool evidence_curvature = false, evidence_tactile = false, evidence_dynamic = false,
       evidence_kinematic = false;
  double s_m = kNaN;            // centre along the host's contour
  double s_begin_m = kNaN, s_end_m = kNaN;  // the interval that was flagged
  Vec2 p_O{kNaN, kNaN};         // centre on the object (a sample on it)
  double width_m = kNaN;        // extent of the part higher than half the height
  double height_m = kNaN;       // out of the surrounding surface, signed
  double turning_rad = kNaN;    // largest turn of the tangent inside it (surrounding surface removed)
  double net_turning_rad = kNaN;  // turn across it (a corner turns; a ridge returns)
  double score = kNaN;          // peak |κ − κ_surrounding| / threshold
  int path = -1;
  int finger = 0;
  int sightings = 1;            // paths that saw it
};

struct FeatureOptions {
  double threshold_factor = 1.0;         // c of SCIENCE §1.2: |κ − κ_surrounding| > c / r_f
  double flat_tip_threshold_1_m = 40.0;  // c / r_f for a flat tip (r_f = ∞) [A]
  double significance = 3.0;             // and above this many σ of the estimate
  double surrounding_window_m = 20e-3;   // the surrounding surface: weighted median of κ over it
  double hysteresis = 0.5;               // an interval extends while the excess is above this
                                         // fraction of the threshold
  double merge_gap_m = 3e-3;             // flagged intervals closer than this are one feature
  double min_width_m = 0.0;              // shorter intervals are dropped (0: keep)
  double corner_turning_rad = 0.5;       // |net turning| above this: a corner
  double steep_turning_rad = 0.5;        // convex with inner turning above this: a ridge
  double match_distance_m = 3e-3;        // sightings closer than this are one feature
  double height_window_m = 8e-3;         // surrounding samples each side for the height
  // The height detector (on the contact points): polar bins of height_bin_m about O's origin, the
  // surrounding surface their running median over surrounding_window_m, a feature where the
  // contour stands out of it by more than max(min_height_m, height_sigmas · the robust scatter).
  bool height_detector = true;
  double height_bin_m = 0.5e-3;
  double min_height_m = 0.8e-3;      // well above the pads' indentation and the contour's scatter [A]
  double height_sigmas = 6.0;
};

// Two detectors, whose findings are merged:
//  - curvature (SCIENCE §1.2 algorithm 1): on each path's curvature profile, where κ departs from
//    the surrounding surface's by more than c / r_f (the path's fingertip) and by `significance` σ;
//    measured on the samples (height above an arc fitted to the samples beside it, width at half
//    height, turning);
//  - height (the contact points' own geometry, for places a fingertip cannot follow and only
//    touches at a corner or bridges): where the contour stands out of its running median.
// Each is corroborated with tactile (two blobs, sharper images), dynamic (force transients, or
// skin-acceleration bursts when the pad has a dynamic skin sensor) and
// kinematic (bridging at two points, pivots) signals nearby; sightings of one feature merge.
std::vector<DetectedFeature> detect_features(const std::vector<ContactObservation>& obs,
                                             const std::vector<Path>& paths,
                                             const std::vector<CurvaturePoint>& curvature,
                                             const FeatureOptions& options);

// ---- friction (SCIENCE §5): tangential over normal force while sliding

struct FrictionOptions {
  double min_normal_N = 0.05;
  double min_slip_speed_m_s = 1e-3;
  double force_sigma_N = 0.02;  // σ of each force reading; > 0
  // Cauchy: stick phases and transients sit well inside the cone and must not pull the estimate
  RobustLoss loss{LossKind::cauchy, 2.0};
  int min_samples = 10;
  double max_sigma = 0.2;       // σ(μ) above this: unusable
};

struct FrictionEstimate {
  FitSummary summary;
  Estimate mu_k;
  int samples = 0;
};

// Fits |f_t| = μ_k f_n over the sliding samples (moving finger, object still, |slip| above the
// threshold), robustly (stick phases and transients are outliers).
FrictionEstimate estimate_friction(const std::vector<ContactObservation>& obs, const FrictionOptions& options);

// The residual of one sliding sample, (|f_t| − μ f_n) / σ, and d/dμ (for the Jacobian tests).
double friction_residual(double mu, double normal_N, double tangential_N, double sigma_N,
                         double* d_dmu = nullptr);

}  // namespace haptex::estimation
