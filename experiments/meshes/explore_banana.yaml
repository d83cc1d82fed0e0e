# The YCB banana (scanned mesh, objects/ycb/banana.yaml): long and thin (196 mm), standing on its
# end on the palm and gripped across its 33 mm width, as experiments/paper/thin_bar.yaml, with the
# hand and forces of explore_tomato_soup_can.yaml. The planner's model: a 17 mm circle.
# Real mass (66 g). Expected, as the paper (sec. 4.1) for long thin objects: the exploration ends
# with "no stable grasp within the workspace". Measured: the phase-1 grasp on the curved end is
# below stop_margin_deg at once; phase 2 runs 0.45 s, then neither phase 3's grasp nor the bypass
# target's is stable: terminated after 0.51 s, +3 deg, 2.4 % of the true contour touched.
#
# Hand: the paper's hand scaled 1.5x for objects about 1.5x the paper's ball (links 67.5/52.5/37.5
# mm, 9 mm link radius, pads 20 mm half-width; the right pad a round arc of 37.5 mm, 6 mm thick so
# the arc stays in front of the link end), the paper's 110 deg joint ranges, bases 75 mm either side
# of the palm centre and 50 mm below the palm's top, palm 120 mm wide. Link masses are the paper's
# (gravity-compensated). mu = 1 on every pair.
# Initial joint angles: computed, not tuned: haptex::place_tip_on_contour (engine/src/kinematics/
# placement.h) on the object's true section at X_WO, pad 0.5 mm into the surface and facing it, the
# contact normal nearest 10 deg below horizontal (a lifting grasp) with every joint >= 40 deg inside
# its limits; tests/integration/mesh_exploration_test.cc recomputes them.
name: explore_ycb_banana
description: Three-phase exploration of the YCB banana (scanned mesh, 196 mm long), standing on its end, clockwise.
seed: 1
duration_s: 120.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  palm: {width_m: 0.12}
  left:
    base_W: {x_m: -0.075, y_m: -0.05, theta_deg: 90}
    link_lengths_m: [0.0675, 0.0525, 0.0375]
    link_radius_m: 0.009
    joint_min_deg: [-15, -150, -100]
    joint_max_deg: [95, -40, 10]
    initial_joint_deg: [22.809198166505738, -74.632380220926834, -23.982567836106437]
    tip: {shape: flat, half_width_m: 0.02}
  right:
    base_W: {x_m: 0.075, y_m: -0.05, theta_deg: 90}
    link_lengths_m: [0.0675, 0.0525, 0.0375]
    link_radius_m: 0.009
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-41.228440616805734, 105.91724589887075, 30.314984510737407]
    tip: {shape: round, radius_m: 0.0375, half_width_m: 0.02, thickness_m: 0.006}
object:
  file: ../../objects/ycb/banana.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: 0.0004, y_m: 0.0749, theta_deg: 90.0}
controller:
  plugin: haptex.controller.explore_impedance
  params: {max_squeeze_N: 8}
sensors:
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
exploration:
  enabled: true
  direction: clockwise
  phase1_palm_contact: false
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: sphere, radius_m: 0.017}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
  hold_force_N: 1.5
  internal_force_N: 4.0
  grasp_max_force_N: 10
output:
  timeseries_every_ticks: 10
