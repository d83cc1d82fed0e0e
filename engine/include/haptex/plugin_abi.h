/* haptex plugin ABI — the only header a plugin needs (plus the optional C++ adapter plugin.hpp).
 *
 * A plugin is a shared library (CMake MODULE) that exports exactly one C symbol,
 * `haptex_plugin_entry`, returning a table of plugin descriptors. Everything that crosses the
 * boundary is plain C: fixed-size structs of doubles and ints, and function pointers. No C++
 * exceptions, no STL types, no Bullet/Ceres/assimp types ever cross it.
 *
 * Conventions
 *  - SI units everywhere; the unit is in the field name (`_m`, `_rad`, `_N`, `_Nm`, `_s`).
 *  - Frames in names (monogram notation): `p_WC` is the position of C in world frame W;
 *    `n_C_W` is a direction at C expressed in W. The world frame W has x to the right, y up
 *    (away from the palm), z out of the hand plane. All motion happens in the x–y plane.
 *  - Timestamp convention: a world view handed out at tick k describes the state after
 *    physics step k−1 (tick 0 sees the initial state).
 *
 * Versioning: any change of layout in this file bumps HAPTEX_PLUGIN_ABI_VERSION. The host
 * rejects a library whose `abi_version` or `scalar_size` differs from its own.
 */
#ifndef HAPTEX_PLUGIN_ABI_H
#define HAPTEX_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HAPTEX_PLUGIN_ABI_VERSION 8u
#define HAPTEX_PLUGIN_ENTRY_SYMBOL "haptex_plugin_entry"

#define HAPTEX_NUM_FINGERS 2
#define HAPTEX_JOINTS_PER_FINGER 3
#define HAPTEX_MAX_CONTACTS 32
#define HAPTEX_ERROR_MESSAGE_SIZE 512

#if defined(_WIN32)
#define HAPTEX_PLUGIN_EXPORT __declspec(dllexport)
#else
#define HAPTEX_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* ---------------------------------------------------------------- plain geometric types */

typedef struct haptex_vec2 {
  double x;
  double y;
} haptex_vec2;

/* Planar pose X_AB: position of B's origin in A, and rotation of B relative to A about z. */
typedef struct haptex_pose2 {
  double x_m;
  double y_m;
  double theta_rad;
} haptex_pose2;

/* Planar twist: linear velocity of the body origin and angular velocity about z. */
typedef struct haptex_twist2 {
  double vx_m_s;
  double vy_m_s;
  double omega_rad_s;
} haptex_twist2;

/* ---------------------------------------------------------------- world view (read only) */

typedef enum haptex_body_kind {
  HAPTEX_BODY_NONE = 0,
  HAPTEX_BODY_PALM = 1,
  HAPTEX_BODY_OBJECT = 2,
  HAPTEX_BODY_FINGER_LINK = 3
} haptex_body_kind;

typedef enum haptex_finger_id { HAPTEX_FINGER_LEFT = 0, HAPTEX_FINGER_RIGHT = 1 } haptex_finger_id;

typedef enum haptex_tip_shape { HAPTEX_TIP_FLAT = 0, HAPTEX_TIP_ROUND = 1 } haptex_tip_shape;

/* Identifies one body of the scene. For a finger link, `finger` and `link` (0 = proximal,
 * 2 = distal, which carries the fingertip) say which; otherwise both are -1. */
typedef struct haptex_body_ref {
  int32_t kind; /* haptex_body_kind */
  int32_t finger;
  int32_t link;
  int32_t reserved;
} haptex_body_ref;

/* Static description of one finger plus its current joint state.
 * Kinematics: link i points along angle phi_i = base_W.theta_rad + q_0 + ... + q_i (measured
 * from +x of W, counter-clockwise); joint i sits at the start of link i. The fingertip pad sits at
 * the end of the distal link; its contact surface centre is `tip_offset_m` beyond the end of the
 * distal link along the distal link's direction. A round tip's surface is a circular arc of
 * radius `tip_radius_m` whose centre lies on the distal link's axis. */
typedef struct haptex_finger_state {
  haptex_pose2 X_WB;                                /* finger base (joint 0) in world */
  double link_length_m[HAPTEX_JOINTS_PER_FINGER];   /* joint-to-joint, distal: joint to link end */
  double link_mass_kg[HAPTEX_JOINTS_PER_FINGER];
  double link_com_m[HAPTEX_JOINTS_PER_FINGER];      /* COM distance from the link's joint */
  double q_min_rad[HAPTEX_JOINTS_PER_FINGER];
  double q_max_rad[HAPTEX_JOINTS_PER_FINGER];
  double q_rad[HAPTEX_JOINTS_PER_FINGER];
  double qd_rad_s[HAPTEX_JOINTS_PER_FINGER];
  double tau_applied_Nm[HAPTEX_JOINTS_PER_FINGER]; /* torque applied during the last step */
  int32_t tip_shape;                                /* haptex_tip_shape */
  int32_t reserved;
  double tip_radius_m;                              /* round tip arc radius; 0 for flat */
  double tip_offset_m;                              /* link end to tip surface centre */
  double tip_half_width_m;                          /* half width of the tip pad across the link */
  haptex_pose2 X_WT;                                /* tip frame: origin at the tip surface centre,
                                                       x along the distal link (outward normal) */
} haptex_finger_state;

/* One contact point as Bullet resolved it during the last step.
 * `n_W` is the unit contact normal pointing from body_b into body_a; the force on body_a is
 * normal_force_N * n_W + tangential_force_N * t_W, where t_W = (-n_W.y, n_W.x). The force on
 * body_b is the opposite. */
typedef struct haptex_contact {
  haptex_body_ref body_a;
  haptex_body_ref body_b;
  haptex_vec2 p_W_on_a; /* contact point on the surface of body_a, in W */
  haptex_vec2 p_W_on_b;
  double z_W_m;         /* out-of-plane coordinate of the contact point (diagnostic) */
  haptex_vec2 n_W;
  double normal_force_N;     /* >= 0, averaged over the tick's substeps */
  double tangential_force_N; /* signed, along t_W, averaged over the tick's substeps */
  double penetration_m;      /* > 0 means the surfaces overlap */
} haptex_contact;

typedef struct haptex_world_view {
  uint32_t struct_size; /* sizeof(haptex_world_view) as the host compiled it */
  uint32_t reserved;
  uint64_t tick;
  double time_s;
  double time_step_s;
  haptex_vec2 gravity_W_m_s2;
  haptex_finger_state fingers[HAPTEX_NUM_FINGERS];
  /* Ground-truth object state. Controllers that should not see the truth must not read it;
   * planners get an estimate through their own input instead. */
  haptex_pose2 X_WO;
  haptex_twist2 V_WO;
  double object_mass_kg;
  double object_inertia_zz_kg_m2;
  double palm_top_y_m; /* the palm's contact surface is the line y = palm_top_y_m */
  /* Out-of-plane state of the object, for checking the planar lock: its z position and the
   * angle between its z axis and the world's z axis. Both stay 0 in a correct world. */
  double object_z_m;
  double object_tilt_rad;
  int32_t num_contacts;
  int32_t contacts_truncated; /* 1 when more contacts existed than HAPTEX_MAX_CONTACTS */
  haptex_contact contacts[HAPTEX_MAX_CONTACTS];
} haptex_world_view;

/* ---------------------------------------------------------------- commands */

typedef struct haptex_commands {
  /* Joint torques for the next step, written (not accumulated) by the controller. */
  double joint_torque_Nm[HAPTEX_NUM_FINGERS][HAPTEX_JOINTS_PER_FINGER];
} haptex_commands;

/* ---------------------------------------------------------------- randomness */

/* The trial's seeded random stream. Plugins draw only from this; never from a global. */
typedef struct haptex_rng {
  void* context;
  uint64_t (*next_u64)(void* context);
  double (*uniform01)(void* context); /* [0, 1) */
  double (*normal)(void* context);    /* standard normal */
  /* `count` standard normal draws into out[0..count), the same values as `count` calls of
   * normal() (one call through the table instead of one per draw). Plugins fall back to normal()
   * when a host leaves it NULL. */
  void (*normal_fill)(void* context, double* out, int32_t count);
} haptex_rng;

/* ---------------------------------------------------------------- per-kind step I/O */

/* ---------------------------------------------------------------- exploration task */

/* The planner's object model (exploration.object_model.shape). */
typedef enum haptex_model_shape {
  HAPTEX_MODEL_CIRCLE = 0,  /* radius_m */
  HAPTEX_MODEL_BOX = 1,     /* half sizes box_half_extents_m */
  HAPTEX_MODEL_ELLIPSE = 2  /* semi-axes box_half_extents_m */
} haptex_model_shape;

/* The planner's model of the object (for the paper: a sphere of about the right diameter, no
 * features), placed where the hand's own sensing puts it: the centre from the measured contacts
 * and the model radius, the orientation integrated from the contact motion (pure rolling). It is
 * NOT the ground truth of the world view. */
typedef struct haptex_object_estimate {
  haptex_pose2 X_WO;     /* estimated centre and orientation */
  haptex_twist2 V_WO;    /* estimated twist (from the holding fingers' contact velocities) */
  double radius_m;       /* the model's radius */
  double mass_kg;        /* the model's mass (for gravity compensation); 0 if unknown */
  int32_t valid;         /* 1 when at least one contact placed the centre this tick */
  /* 1 when X_WO.theta_rad and V_WO.omega_rad_s are measured from the contacts (a box or an
   * ellipse model, whose faces or curvature show its orientation); 0 for a circle, whose
   * orientation is only integrated from the holding fingers' motion. */
  int32_t orientation_measured;
  /* A box model's half size along its own x and y axes, an ellipse model's semi-axes along them
   * (X_WO.theta_rad is its orientation); 0, 0 for a circle of radius_m. */
  haptex_vec2 box_half_extents_m;
  int32_t model_shape; /* haptex_model_shape: which of the three box_half_extents_m describes */
  int32_t reserved;
} haptex_object_estimate;

typedef enum haptex_task_phase {
  HAPTEX_TASK_NONE = 0,   /* terminated: hold still */
  HAPTEX_TASK_PHASE1 = 1, /* both fingers rotate the object (object impedance) */
  HAPTEX_TASK_PHASE2 = 2, /* left finger + palm hold; the right finger rolls/slides */
  HAPTEX_TASK_PHASE3 = 3  /* right finger + palm hold; the left finger rolls/slides */
} haptex_task_phase;

/* What the phase machine and planner ask of the controller this tick (exploration trials only).
 * Targets are in W unless the name says otherwise. */
typedef struct haptex_task {
  uint32_t struct_size; /* sizeof(haptex_task) as the host compiled it */
  int32_t phase;        /* haptex_task_phase */
  uint64_t phase_index; /* increments at every phase start (a new phase, even of the same id) */
  int32_t finger_holds[HAPTEX_NUM_FINGERS]; /* 1: this finger is part of the holding grasp */
  int32_t moving_finger;                    /* finger that rolls/slides; -1 in phase 1 */
  int32_t palm_holds;                       /* the palm is part of the holding grasp */
  int32_t palm_contact;                     /* keep the object on the palm (phase 1 option) */
  int32_t reserved;
  /* Start-up ramp, 0 -> 1 over the start-up segment: command = (1 - w) * (the previous phase's end
   * values) + w * (this phase's values). The controller latches its end values itself. */
  double ramp_weight;
  double time_in_phase_s;
  /* Phase 1: the object's target pose (model frame) and twist, and the internal grasp force
   * (squeeze along the line between the two fingertip contacts). */
  haptex_pose2 X_WO_target;
  haptex_twist2 V_WO_target;
  double internal_force_N;
  /* Phases 2 and 3: the moving finger's target contact point on the model surface, the
   * outward surface normal there, its target tip orientation (angle of the tip frame's x axis in
   * W), and the normal force it presses with. */
  haptex_vec2 p_WC_target;
  haptex_vec2 n_C_W_target; /* outward unit normal of the model surface at p_WC_target */
  double contact_angle_O_rad; /* the same target as an angle on the model, in the object frame */
  double tip_theta_W_target_rad;
  /* A flat pad's target contact sits this far from the pad centre along the pad's y axis (the
   * runner takes it from the phase-start offset to 0, re-centring the pad on the contact). */
  double pad_offset_m;
  double normal_force_N;
  /* Phases 2 and 3: how hard the holding finger presses the object (toward the model centre). */
  double hold_force_N;
  haptex_object_estimate object;
  /* The fingertip contacts as the hand senses them this tick (tactile/force sensing, not the
   * ground truth): in contact (debounced), contact point on the object, outward object normal. */
  int32_t tip_in_contact[HAPTEX_NUM_FINGERS];
  haptex_vec2 p_WC_tip[HAPTEX_NUM_FINGERS];
  haptex_vec2 n_C_W_tip[HAPTEX_NUM_FINGERS];
  /* A box model resting on the palm (object.orientation_measured): the corner it stands on, in W
   * (in phase 1 the one it pivots about, fixed for the phase; in phases 2 and 3 the lowest one
   * now), and whether the box is tilted onto it (0: it lies on a face, and the palm's support is
   * below the centre). palm_pivot_valid is 0 for a circle model. */
  haptex_vec2 p_W_palm_pivot;
  int32_t palm_pivot_valid;
  int32_t palm_pivot_tilted;
} haptex_task;

/* Controller: world view in, joint torques out. `task` is NULL in plain trials (holding), and
 * points to the current exploration task in exploration trials. */
typedef struct haptex_controller_input {
  const haptex_world_view* view;
  haptex_rng rng;
  const haptex_task* task;
} haptex_controller_input;

/* Planner: called once at the start of every exploration phase, from the object model. */
#define HAPTEX_PLANNER_NO_REGION (-1)
typedef struct haptex_planner_input {
  const haptex_world_view* view; /* for the fingers' kinematics; planners must not read X_WO */
  haptex_rng rng;
  int32_t phase;          /* haptex_task_phase being planned */
  int32_t moving_finger;  /* -1 in phase 1 */
  int32_t direction;      /* 0 clockwise, 1 counter-clockwise */
  int32_t reserved;
  haptex_object_estimate object; /* the model, placed by the measurements */
  double mu;              /* friction coefficient the planner assumes */
  /* Measured fingertip contacts (from the contact sensing): point and outward object normal. */
  int32_t tip_in_contact[HAPTEX_NUM_FINGERS];
  haptex_vec2 p_WC_tip[HAPTEX_NUM_FINGERS];
  haptex_vec2 n_C_W_tip[HAPTEX_NUM_FINGERS];
  /* Phases 2 and 3: the contact angle (object frame, rad, CCW) the moving finger starts from and
   * the one the exploration wants it to reach (the rule of the cycle, from the model). */
  double start_contact_angle_O_rad;
  double goal_contact_angle_O_rad;
  double max_object_rotation_rad; /* phase 1: at most this much rotation (magnitude) */
  /* Phase 1 with a box model on the palm: the corner it will pivot about (W); the fingertips are
   * carried round it with the faces they touch instead of rolling. palm_pivot_valid 0: a circle. */
  haptex_vec2 p_W_palm_pivot;
  int32_t palm_pivot_valid;
  int32_t reserved2;
} haptex_planner_input;

typedef struct haptex_planner_output {
  /* Phase 1: planned object rotation (signed, rad; negative = clockwise) and its rate. */
  double object_rotation_rad;
  double object_rotation_rate_rad_s;
  /* Phases 2 and 3: the moving finger's final contact angle on the model (object frame) and its
   * tip orientation at the start and at the end (the host interpolates between them along the
   * contact path), and the contact's speed over the surface. */
  double final_contact_angle_O_rad;
  double tip_theta_start_W_rad;
  double tip_theta_final_W_rad;
  double contact_speed_m_s;
  int32_t region; /* heuristic workspace region chosen (0..3), HAPTEX_PLANNER_NO_REGION if none */
  int32_t reserved;
} haptex_planner_output;

/* Exact shape query on the object's true geometry, provided by the host to sensors (the tactile
 * model computes its image from geometry, not from Bullet's few contact points). */
typedef struct haptex_shape_query {
  void* context;
  /* Signed distance (m) from a point given in the object frame O to the object's true surface:
   * negative inside, positive outside. z is out of the hand plane (z = 0 is the plane). */
  double (*signed_distance_m)(void* context, double x_O_m, double y_O_m, double z_O_m);
  /* Exact gap (m) along the horizontal ray from (x, y, z) in the direction (nx, ny, 0) (a unit
   * vector in O): the first surface met going along +n from a point outside (> 0), or going back
   * along −n from a point inside (< 0); +inf when nothing is met within max_gap_m from outside.
   * The root tactile_model.hpp's ray_gap_m finds by marching on signed_distance_m, in closed form
   * (one call instead of about three). NULL: not provided; march on signed_distance_m. */
  double (*ray_gap_m)(void* context, double x_O_m, double y_O_m, double z_O_m, double nx_O, double ny_O,
                      double max_gap_m);
} haptex_shape_query;

/* Sensor: world view + shape query in, measurements out (channels and tactile frames). */
typedef struct haptex_sensor_input {
  const haptex_world_view* view;
  haptex_rng rng;
  haptex_shape_query object_shape;
} haptex_sensor_input;

#define HAPTEX_MAX_TACTILE_ELEMENTS 256

/* One tactile image of one fingertip. Element (r, c) is at index r * cols + c. The array's own
 * frame A lies on the pad surface: its origin at the pad centre (the tip frame T's origin), its
 * u axis across the pad along the tip frame's y (in the hand plane), its v axis along z. Column c
 * sits at u = (c - (cols - 1) / 2) * pitch_m, row r at v = (r - (rows - 1) / 2) * pitch_m. */
typedef struct haptex_tactile_frame {
  int32_t finger;   /* haptex_finger_id */
  int32_t rows;
  int32_t cols;
  int32_t in_contact; /* 1 when the noise-free image has any load */
  double pitch_m;
  double pressure_Pa[HAPTEX_MAX_TACTILE_ELEMENTS];      /* measured: gain, noise, saturation, quantisation */
  double pressure_true_Pa[HAPTEX_MAX_TACTILE_ELEMENTS]; /* noise-free ground truth */
  double centroid_u_m;      /* contact location estimated from the measured image (NaN if none) */
  double centroid_v_m;
  double true_contact_u_m;  /* ground truth contact location in A (NaN if none) */
  double total_force_N;     /* integral of the measured image */
} haptex_tactile_frame;

typedef struct haptex_sensor_output {
  int32_t num_tactile;  /* frames written (0..HAPTEX_NUM_FINGERS) */
  int32_t reserved;
  haptex_tactile_frame tactile[HAPTEX_NUM_FINGERS];
} haptex_sensor_output;

/* A plugin may publish named scalar channels (written to timeseries.csv by the host).
 * Names must be stable between create and destroy; the host reads `values` after every step. */
#define HAPTEX_MAX_CHANNELS 32
typedef struct haptex_channels {
  int32_t count;
  int32_t reserved;
  const char* names[HAPTEX_MAX_CHANNELS]; /* "name_unit", e.g. "tip_force_left_N" */
  double values[HAPTEX_MAX_CHANNELS];
} haptex_channels;

/* ---------------------------------------------------------------- estimators */

/* An estimator turns the contact samples the host's object model keeps into what the robot
 * learns about the object: curvature along the surface, features, friction. It is called at the
 * end of every phase (HAPTEX_ESTIMATE_UPDATE, for the planner) and once at the end of the trial
 * (HAPTEX_ESTIMATE_FINAL, for object_model.json), never every tick.
 *
 * Every position and direction is in the ESTIMATED object frame O: the hand's own estimate of
 * the object pose, from its sensing, never the ground truth.
 *
 * Segments. Samples with the same `segment` (>= 0) were taken by one moving finger while the
 * object was held still (phases 2 and 3 after their start-up), so they share one object pose
 * exactly: a fit within one segment does not depend on the pose estimate, which drifts. Samples
 * taken while the object turned (phase 1) carry segment -1; their place in O is only as good as
 * the pose estimate. */
#define HAPTEX_SAMPLE_MOVING 1u   /* the finger was exploring (rolling/sliding over the object) */
#define HAPTEX_SAMPLE_HOLDING 2u  /* the finger was part of the holding grasp */
#define HAPTEX_SAMPLE_STILL 4u    /* the object was held still (then segment >= 0) */
#define HAPTEX_SAMPLE_SLIDING 8u  /* the finger's material point slid over the object at C */
#define HAPTEX_SAMPLE_TACTILE 16u /* the contact point came from a tactile array; tactile_* set */

typedef struct haptex_estimator_sample {
  double time_s;
  int32_t finger;  /* haptex_finger_id */
  int32_t phase;   /* haptex_task_phase */
  int32_t segment; /* >= 0: a still segment (see above); -1: none */
  uint32_t flags;  /* HAPTEX_SAMPLE_* */
  double arc_length_m;       /* s along the host's reconstructed contour (CCW, from where the +x
                                ray of O leaves it), as far as it is known; NaN when not */
  haptex_vec2 p_OC;          /* measured contact point */
  haptex_vec2 n_C_O;         /* measured outward object normal (unit) */
  haptex_pose2 X_OT;         /* the fingertip frame T (pad centre, x along the distal link) */
  double tip_curvature_1_m;  /* κ_f: 1/r_f for a round pad, 0 for a flat one */
  double contact_on_tip_m;   /* σ_f: the contact's place on the pad, arc length from the pad
                                centre along the pad's y axis (what a tactile array measures) */
  double normal_force_N;     /* >= 0: the finger pressing on the object */
  double tangential_force_N; /* on the object, along t = (-n.y, n.x), the contour's CCW tangent */
  double slip_speed_m_s;     /* the finger's material point at C relative to the object, along t;
                                NaN when not known (the object turning) */
  double tactile_peak_fraction; /* sharpness: peak element / image sum; NaN without tactile */
  double tactile_spread_m;      /* RMS width of the image along the pad; NaN without tactile */
  int32_t tactile_peaks;        /* separated maxima along the pad (2: two blobs); 0 without */
  int32_t reserved;
  double contact_spread_m;   /* largest distance between the pad's simultaneous contact points
                                (a pad bridging a concave place touches at two points) */
  double force_transient_N;  /* largest tick-to-tick change of the tangential force since the
                                previous sample of this finger (slips, edges); NaN: unknown */
  double skin_accel_m_s2;    /* largest |skin acceleration| the pad's dynamic skin sensor
                                (haptex.sensor.dynamic) measured since the previous sample of this
                                finger (edges passing under it, slips); NaN: no such sensor */
  double position_sigma_m;   /* the host's noise model of this sample's p_OC (1σ) ... */
  double normal_sigma_rad;   /* ... and of its normal's angle (1σ); they depend on the sensing
                                (tactile or contact point, flat or round pad) */
} haptex_estimator_sample;

typedef enum haptex_estimate_request {
  HAPTEX_ESTIMATE_UPDATE = 0, /* a running update at a phase end (for the planner) */
  HAPTEX_ESTIMATE_FINAL = 1   /* the end of the trial: the object model that is written */
} haptex_estimate_request;

typedef struct haptex_estimator_input {
  uint32_t struct_size; /* sizeof(haptex_estimator_input) as the host compiled it */
  int32_t request;      /* haptex_estimate_request */
  const haptex_estimator_sample* samples; /* every sample so far, in time order */
  uint32_t num_samples;
  uint32_t reserved;
  double contour_perimeter_m; /* of the host's reconstructed contour; NaN when not closed */
  double position_sigma_m;    /* the host's default noise model (each sample carries its own) */
  double normal_sigma_rad;
  double initial_radius_m;    /* the planner's initial model: a circle of this radius */
  haptex_rng rng;
} haptex_estimator_input;

#define HAPTEX_MAX_CURVATURE_SAMPLES 2048
#define HAPTEX_MAX_FEATURES 64

typedef struct haptex_curvature_sample {
  double arc_length_m;  /* s along the host's contour */
  haptex_vec2 p_O;      /* the place on the object */
  double curvature_1_m; /* κ (> 0 convex) */
  double sigma_1_m;     /* its standard uncertainty */
  int32_t segment;      /* the still segment it came from; -1 if pooled */
  int32_t finger;
} haptex_curvature_sample;

typedef enum haptex_feature_convexity {
  HAPTEX_FEATURE_CONVEX = 1, /* κ above the surrounding surface by more than c / r_f */
  HAPTEX_FEATURE_CONCAVE = 2 /* κ below the surrounding surface by more than c / r_f */
} haptex_feature_convexity;

typedef enum haptex_feature_kind {
  HAPTEX_FEATURE_BUMP = 1,   /* a convex excursion without concave roots */
  HAPTEX_FEATURE_RIDGE = 2,  /* a convex feature with concave roots either side */
  HAPTEX_FEATURE_GROOVE = 3, /* a concave feature with convex edges either side */
  HAPTEX_FEATURE_CORNER = 4  /* a single sharp turn of the tangent */
} haptex_feature_kind;

/* Evidence that supports a feature (bits). */
#define HAPTEX_EVIDENCE_CURVATURE 1u /* the curvature profile crosses the threshold */
#define HAPTEX_EVIDENCE_TACTILE 2u   /* sharper image, or two blobs, than on the surrounding surface */
#define HAPTEX_EVIDENCE_DYNAMIC 4u   /* force transient while sliding over it */
#define HAPTEX_EVIDENCE_KINEMATIC 8u /* the normal turns while the contact point stays (pivot) */

typedef struct haptex_feature {
  int32_t kind;      /* haptex_feature_kind */
  int32_t convexity; /* haptex_feature_convexity */
  uint32_t evidence; /* HAPTEX_EVIDENCE_* */
  int32_t reserved;
  double arc_length_m; /* centre of the feature along the host's contour */
  haptex_vec2 p_O;     /* centre of the feature on the object */
  double width_m;      /* extent along the contour */
  double height_m;     /* out of the surrounding surface (> 0 convex, < 0 concave); NaN if not
                          estimated */
  double turning_rad;  /* the largest turn of the tangent inside it, surrounding surface removed */
  double score;        /* detector-specific strength, >= 1 at its threshold */
} haptex_feature;

typedef struct haptex_estimator_output {
  int32_t usable;          /* 1: the curvature estimate below may replace the initial model */
  int32_t num_curvature;   /* entries of `curvature` written (0..HAPTEX_MAX_CURVATURE_SAMPLES) */
  int32_t num_features;    /* entries of `features` written (0..HAPTEX_MAX_FEATURES) */
  int32_t friction_usable; /* 1: mu_k is usable */
  /* The object seen as one circle (what the planners' model is): the mean curvature of the
   * surface away from features, its uncertainty, and the SCIENCE §2.4 statistical limit for the
   * samples, noise and arc actually used. */
  double curvature_1_m;
  double curvature_sigma_1_m;
  double curvature_predicted_sigma_1_m;
  double radius_m; /* 1/curvature_1_m */
  double radius_sigma_m;
  double arc_length_used_m; /* arc explored by the samples behind curvature_1_m */
  int32_t samples_used;
  int32_t friction_samples; /* sliding samples behind mu_k */
  double mu_k;              /* kinetic friction: tangential / normal force while sliding */
  double mu_k_sigma;
  haptex_curvature_sample curvature[HAPTEX_MAX_CURVATURE_SAMPLES]; /* in order of arc length */
  haptex_feature features[HAPTEX_MAX_FEATURES];                    /* in order of arc length */
  char message[HAPTEX_ERROR_MESSAGE_SIZE]; /* one line: what was estimated, or why not usable */
} haptex_estimator_output;

/* ---------------------------------------------------------------- parameters */

typedef enum haptex_param_type {
  HAPTEX_PARAM_NUMBER = 0, /* double */
  HAPTEX_PARAM_INTEGER = 1,
  HAPTEX_PARAM_BOOL = 2,
  HAPTEX_PARAM_STRING = 3
} haptex_param_type;

/* A declared parameter. The host checks values against type and [min_value, max_value]
 * before create; unknown parameter names are rejected with a "did you mean". */
typedef struct haptex_param_decl {
  const char* name;
  int32_t type; /* haptex_param_type */
  int32_t reserved;
  double default_number;      /* default for NUMBER, INTEGER, BOOL (0/1) */
  const char* default_string; /* default for STRING, else NULL */
  double min_value;           /* inclusive; -INFINITY when unbounded */
  double max_value;
  const char* unit;           /* "N", "N/m", "rad", "" … */
  const char* description;
} haptex_param_decl;

/* A resolved parameter value handed to create (one per declared parameter, in declaration
 * order, defaults filled in). */
typedef struct haptex_param_value {
  const char* name;
  double number;
  const char* string; /* NULL unless type is STRING */
} haptex_param_value;

/* ---------------------------------------------------------------- errors */

typedef enum haptex_status_code { HAPTEX_OK = 0, HAPTEX_ERROR = 1 } haptex_status_code;

typedef struct haptex_error {
  char message[HAPTEX_ERROR_MESSAGE_SIZE];
} haptex_error;

/* ---------------------------------------------------------------- descriptors */

typedef enum haptex_plugin_kind {
  HAPTEX_KIND_CONTROLLER = 1,
  HAPTEX_KIND_PLANNER = 2,
  HAPTEX_KIND_SENSOR = 3,
  HAPTEX_KIND_ESTIMATOR = 4
} haptex_plugin_kind;

typedef struct haptex_plugin_descriptor {
  uint32_t abi_version; /* HAPTEX_PLUGIN_ABI_VERSION the plugin was built with */
  uint32_t scalar_size; /* sizeof(double) as the plugin saw it */
  int32_t kind;         /* haptex_plugin_kind */
  int32_t reserved;
  const char* name;        /* unique dotted name, e.g. "haptex.controller.hold_impedance" */
  const char* version;     /* semantic version of the plugin, e.g. "1.0.0" */
  const char* description; /* one line */
  const haptex_param_decl* params;
  uint32_t num_params;
  uint32_t reserved2;

  /* Creates an instance. `values` has one entry per declared parameter. Returns NULL and
   * fills `error` on failure. */
  void* (*create)(const haptex_param_value* values, uint32_t num_values, haptex_error* error);
  void (*destroy)(void* instance);
  /* Called once before the first step of a trial. */
  int32_t (*reset)(void* instance, const haptex_world_view* initial_view, haptex_error* error);
  /* One tick. `input` and `output` depend on the kind: a controller gets
   * (const haptex_controller_input*, haptex_commands*); a sensor gets
   * (const haptex_sensor_input*, haptex_sensor_output*); a planner gets
   * (const haptex_planner_input*, haptex_planner_output*); an estimator gets
   * (const haptex_estimator_input*, haptex_estimator_output*), called at phase ends and at the
   * end of the trial rather than every tick. Returns HAPTEX_OK or HAPTEX_ERROR. */
  int32_t (*step)(void* instance, const void* input, void* output, haptex_error* error);
  /* Optional (may be NULL): the named scalar channels the instance publishes. */
  const haptex_channels* (*channels)(void* instance);
} haptex_plugin_descriptor;

typedef struct haptex_plugin_library {
  uint32_t abi_version;
  uint32_t scalar_size;
  uint32_t num_descriptors;
  uint32_t reserved;
  const haptex_plugin_descriptor* const* descriptors;
} haptex_plugin_library;

typedef const haptex_plugin_library* (*haptex_plugin_entry_fn)(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* HAPTEX_PLUGIN_ABI_H */
