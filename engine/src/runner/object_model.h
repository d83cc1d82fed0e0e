// What the robot learns about the object during an exploration trial: the object model.
//
// The exploration runner hands ObjectModelBuilder one TickSample per tick (after the physics
// step). The builder keeps a contact sample every `sample_spacing_m` of contact travel, places it
// in its estimate of the object frame O, reconstructs the contour, and at the end of every phase
// runs the estimator plugin (kind estimator: curvature along the surface, features, friction).
// Its running estimate feeds the planner (model_for_planner); at the end it writes
// object_model.json and scores the model against the ground truth (truth only there).
//
// The object frame O_est. The hand never sees the true pose; the builder keeps its own estimate:
//  - rotation: integrated from the rolling kinematics of the contacts that hold the object
//    (SCIENCE §2.2–2.3): per contact Δθ_O = Δθ_pad + (κ_f + κ̂_o) Δu, u the contact's place on
//    the pad (for the palm, a fixed flat pad, u = −x) and κ̂_o the running curvature estimate near
//    the contact (the initial model's until there is one). The best kind present is used: flat
//    pads (κ_f = 0, no amplification of errors: §2.3 "a flat tip is best"), else the palm, else
//    the runner's increment, else round pads. A contact is left out while it slides: a friction
//    use |f_t| / μ̂ f_n between 0.95 and 1.05, μ̂ being the builder's own kinetic friction
//    estimate once usable (the planner's μ before), and for 20 ms after (stick-slip alternates
//    sliding and sticking ticks); and while it lies within 3 mm of a feature the estimate found
//    (there the object is not the circle the formula assumes). Measured: the paper ball, 3–6° of
//    drift over one revolution (robustness ensemble); the ridge run, 0.25° after 20 s (it was 29°
//    while a flat holder sliding at μk = 0.8 < 0.9 · the planner's μ = 1 went unnoticed). It still
//    fails where the ridge rolls round under the palm or the exploration goes back and forth over
//    it (the ridge run's end: 9°; the robustness ensemble: 10–21°), the ball pivoting on its ridge
//    on the palm.
//  - position: the runner's centre estimate, except while the palm holds, when it comes from the
//    palm alone once the object is known to be round (the palm's normal is exact; a holding pad
//    resting on a ridge's flank put the centre 3–5 mm off), else from the palm and the holding
//    fingers (c = p − R̂ n), contacts on a found feature left out; R̂ the estimated radius;
//    low-passed (20 ms).
// Still segments: while the palm and a finger hold the object (phases 2 and 3 after their
// start-up), the moving finger's samples share one object pose, so curvature fitted along them
// is independent of any pose estimate. A segment ends when the object has turned by more than
// 0.5° (the moving finger can push it).
// The remaining drift is reported by the scores, which are given both in O_est as it is and after
// the best rigid alignment to the truth.
//
// object_model.json (schema "haptex.object_model/1"; every length in m, curvature in 1/m):
//   {"schema": "haptex.object_model/1",
//    "frame": "O_est: ...", "estimator": {"name", "version", "usable", "message"},
//    "contour_O": [[x, y], ...],          reconstructed contour, CCW, in O_est (0.5° bins of the
//                                          polar angle about O's origin; unobserved bins absent)
//    "contour_s_m": [s, ...],             arc length of each contour point
//    "perimeter_m": P | null,             length of the closed contour (null if not closed)
//    "coverage": fraction of the polar bins observed,
//    "curvature": [{"s_m", "kappa_1_m", "sigma_1_m", "p_O": [x, y], "segment", "finger"}, ...],
//    "radius": {"radius_m", "sigma_m", "curvature_1_m", "sigma_1_m", "predicted_sigma_1_m",
//               "arc_used_m", "samples_used", "usable"},
//    "features": [{"type": "ridge"|"groove"|"bump"|"corner", "convexity": "convex"|"concave",
//                  "s_m", "p_O": [x, y], "height_m", "width_m", "turning_deg", "score",
//                  "evidence": ["curvature", "tactile", "dynamic", "kinematic"]}, ...],
//    "friction": {"mu_k", "sigma", "samples", "usable"},
//    "samples": {"kept", "still_segments", "sliding", "tactile"}}
// `s` has the origin and direction of the true contour (objects.h, TrueContour): CCW, from where
// the +x ray of O leaves the contour, but measured on the reconstructed contour in O_est.
//
// Cost: add_tick does a few dozen flops and, every sample_spacing_m of travel, appends one sample
// to storage reserved at construction; the estimator runs only at phase ends.
#pragma once

#include <haptex/plugin_abi.h>

#include "core/scene.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace haptex {

// One fingertip in one tick, as the hand senses it.
struct TickFinger {
  bool in_contact = false;  // the runner's debounced contact flag
  bool touching = false;    // touching the object this tick
  Vec2 p_WC_W{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Vec2 n_out_W{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double normal_N = std::numeric_limits<double>::quiet_NaN();      // pressing on the object, >= 0
  double tangential_N = std::numeric_limits<double>::quiet_NaN();  // on the object along
                                                                   // t = (−n.y, n.x) (CCW)
  bool is_moving = false;   // the task's moving finger (phases 2/3)
  bool is_holding = false;  // part of the holding grasp
  haptex_pose2 X_WT{};      // the tip frame (pad centre, x along the distal link)
  int tip_shape = HAPTEX_TIP_FLAT;
  double tip_radius_m = 0.0;
  double tip_half_width_m = 0.0;
  Vec2 v_WCf_W{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  // ^ velocity of the finger's material point at C (from the joint velocities)
  // Tactile array on this pad (optional): the measured contact location and image shape.
  bool has_tactile = false;
  double tactile_u_m = std::numeric_limits<double>::quiet_NaN();  // centroid along the pad (A's u)
  double tactile_peak_fraction = std::numeric_limits<double>::quiet_NaN();
  double tactile_spread_m = std::numeric_limits<double>::quiet_NaN();
  int tactile_peaks = 0;
  // Largest distance between two of this pad's simultaneous contact points with the object whose
  // normals differ by more than 10°: a pad bridging a concave place touches two surfaces, and the
  // sensed point (their force-weighted mean) is off the object. 0 for one contact patch.
  double contact_spread_m = 0.0;
  // Dynamic skin sensor on this pad (optional): its measured skin acceleration this tick.
  double skin_accel_m_s2 = std::numeric_limits<double>::quiet_NaN();
};

// One tick, after the physics step.
struct TickSample {
  double time_s = std::numeric_limits<double>::quiet_NaN();
  uint64_t tick = 0;
  int phase = HAPTEX_TASK_NONE;  // haptex_task_phase of the step just taken
  uint64_t phase_index = 0;      // increments at every phase start
  double ramp_weight = 1.0;      // < 1 during the phase's start-up
  bool palm_holds = false;
  std::array<TickFinger, 2> fingers{};
  bool palm_touching = false;    // the object touches the palm this tick
  Vec2 p_WC_palm_W{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double palm_normal_N = std::numeric_limits<double>::quiet_NaN();      // palm on the object, +y
  double palm_tangential_N = std::numeric_limits<double>::quiet_NaN();  // palm on the object, +x
  haptex_pose2 X_WO_est{};       // the runner's object estimate (never the truth)
  bool estimate_valid = false;
};

// Fills a TickSample from what the exploration runner has after the physics step: the world view
// (finger kinematics only; its X_WO is NOT read), the task of the step just taken (phase, roles,
// ramp, the object estimate, the debounced contact flags), and the hand's sensing of the new
// state: whether each fingertip touches, its contact point and outward normal, the total force
// of the fingertip on the object (W), and the palm contact and force. Tactile frames are optional
// (nullptr: none).
TickSample make_tick_sample(const haptex_world_view& view, const haptex_task& task,
                            const std::array<bool, 2>& touching,
                            const std::array<Vec2, 2>& p_WC_W,
                            const std::array<Vec2, 2>& n_out_W,
                            const std::array<Vec2, 2>& f_tip_on_object_W,
                            bool palm_touching, Vec2 p_WC_palm_W, Vec2 f_palm_on_object_W,
                            const haptex_tactile_frame* tactile_left = nullptr,
                            const haptex_tactile_frame* tactile_right = nullptr);

// The tactile frame of finger `finger` in a sensor's output, or nullptr.
const haptex_tactile_frame* tactile_frame_of(const haptex_sensor_output& output, int finger);

// Separated maxima of a tactile image along the pad (u), on the column sums of the measured
// image: a column is a peak when it exceeds both neighbours and `threshold_fraction` of the
// largest column, and two peaks count separately only if the profile between them dips below
// `dip_fraction` of the smaller one. 0 for an empty image.
int tactile_peak_count(const haptex_tactile_frame& frame, double threshold_fraction = 0.2,
                       double dip_fraction = 0.7);

struct ObjectModelOptions {
  double sample_spacing_m = 2.5e-4;   // keep a sample every this much contact travel; > 0
  double min_normal_force_N = 0.05;   // contacts pressing less are not sampled; >= 0
  double slip_speed_min_m_s = 1e-3;   // sliding above this speed (friction samples); > 0
  bool use_tactile = true;            // take the contact from the tactile centroid when present
  // The tactile centroid lies on the undeformed pad, which the object indents by F_n / k (the
  // pad's contact stiffness, a property of the hand): move the point out by that much. Measured
  // on the paper ball: without it the radius comes out 1.7 % small (0.4 mm).
  bool correct_pad_indentation = true;
  // The noise model handed to the estimator with every sample [A]. Positions: Bullet's contact
  // points lie within 25 µm (1σ) of the true surface on the paper ball, the tactile centroid
  // within 20 µm (its README). Normals: a flat pad's is its orientation (joint angles, exact
  // here). A round pad's normal, from Bullet or from the contact's place on the arc, scatters
  // 2.3° about the ball's true normal with a 1.5° bias (measured on the paper ball), so it is
  // given little weight.
  double position_sigma_m = 5e-5;
  // While the object turns, a sample's place in O also carries the centre estimate's scatter
  // (0.2–0.4 mm on the paper ball before the builder's 20 ms low-pass, about 0.1 mm after).
  double turning_position_sigma_m = 2e-4;
  double centre_filter_s = 0.02;      // time constant of that low-pass; >= 0
  double normal_sigma_flat_rad = deg_to_rad(0.2);
  double normal_sigma_round_rad = deg_to_rad(3.0);
  double contour_bin_deg = 0.5;       // polar bins of the reconstructed contour; (0, 10]
  size_t reserve_samples = 1u << 15;  // storage reserved at construction
};

// The model the planner should use at the start of a phase.
struct PlannerModel {
  bool from_data = false;   // false: the initial model (not enough data yet, or not usable)
  double radius_m = std::numeric_limits<double>::quiet_NaN();  // circle radius to assume
  double radius_sigma_m = std::numeric_limits<double>::quiet_NaN();
  double curvature_1_m = std::numeric_limits<double>::quiet_NaN();  // at the query (else global)
  double curvature_sigma_1_m = std::numeric_limits<double>::quiet_NaN();
  // Where the query lies on the reconstructed surface, in O_est: the distance from O's origin and
  // the outward normal's angle; NaN when that part of the contour has not been observed.
  double support_distance_m = std::numeric_limits<double>::quiet_NaN();
  double normal_angle_O_rad = std::numeric_limits<double>::quiet_NaN();
  std::string message;
};

class ObjectModelBuilder {
 public:
  // `estimator` (a plugin of kind estimator, owned by the caller, must outlive the builder) may be
  // null: then only the contour and friction-free parts are built and the model says so.
  // @throws ConfigError when `estimator` is not an estimator or the options are invalid.
  ObjectModelBuilder(const ExperimentConfig& config, PluginInstance* estimator,
                     ObjectModelOptions options = {});
  ~ObjectModelBuilder();
  ObjectModelBuilder(const ObjectModelBuilder&) = delete;
  ObjectModelBuilder& operator=(const ObjectModelBuilder&) = delete;

  // One tick. Runs the estimator (HAPTEX_ESTIMATE_UPDATE) when a phase ended. Never throws;
  // returns "" or the estimator's failure ("plugin 'name' failed in step: ...").
  std::string add_tick(const TickSample& tick);
  // The final estimate (HAPTEX_ESTIMATE_FINAL). Call once after the last tick; "" or the failure.
  std::string finish();

  // The running estimate: the circle radius the planner should assume (the initial model's until
  // the estimator's curvature is usable). The overload also describes the surface near a planned
  // contact, given as a world point (e.g. the model's centre + R · the goal direction).
  PlannerModel model_for_planner() const;
  PlannerModel model_for_planner(Vec2 p_W_query) const;

  // object_model.json (schema above).
  nlohmann::json object_model_json() const;

  // Scores against the truth (truth used only here): the model mapped into the true object frame
  // with the final poses (T = X_WO_true_now⁻¹ · X_WO_b, X_WO_b being the builder's own frame, whose
  // difference from the runner's final estimate X_WO_est_now is reported too), and again after
  // the best rigid alignment of the contour to the truth. See README "Estimation and the object
  // model" for every field.
  nlohmann::json scores(const ObjectConfig& truth, const haptex_pose2& X_WO_true_now,
                        const haptex_pose2& X_WO_est_now) const;

  // Scoring only, never read by the estimation: the true object pose, kept every 10 ms so that
  // scores() can also place each feature with the poses of the moment it was first reported
  // ("at_first_sighting"), apart from the frame's later drift. Optional; cheap (call every tick).
  void record_truth_for_scoring(double time_s, const haptex_pose2& X_WO_true);

  // The builder's current object frame in W (the frame of object_model.json).
  haptex_pose2 frame_W() const;
  size_t num_samples() const;
  const std::vector<haptex_estimator_sample>& samples() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace haptex
