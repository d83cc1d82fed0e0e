# Exploration of the YCB tomato soup can (scanned mesh, objects/ycb/tomato_soup_can.yaml): the
# three-phase cycle, clockwise, as experiments/paper/ball.yaml. The can stands on its end: its
# section with the hand plane is a 66 mm circle. The planner's model is a 33 mm circle (not the
# truth). Real mass (349 g): phase 1 lifts it (phase1_palm_contact: false, the palm's friction
# would brake the turn), so the squeeze must carry 3.4 N at friction_cone_use 0.6 (>= 2.9 N per
# finger): internal_force_N 4, max_squeeze_N 8, and the margin LP's force bound 10 N.
# Measured (1 ms steps): 5 cycles in 17 s (6 phase 1, 6 phase 2, 5 phase 3), coverage 85 % of the
# true contour; the can turns to -169 deg, then at 16.9 s both pads lose it in a phase 2 and the
# run ends "no stable grasp within the workspace".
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
name: explore_ycb_tomato_soup_can
description: Three-phase exploration of the YCB tomato soup can (scanned mesh, 66 mm), clockwise.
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
    initial_joint_deg: [40.526232665239881, -99.38352893071179, -30.575196596290681]
    tip: {shape: flat, half_width_m: 0.02}
  right:
    base_W: {x_m: 0.075, y_m: -0.05, theta_deg: 90}
    link_lengths_m: [0.0675, 0.0525, 0.0375]
    link_radius_m: 0.009
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-41.963817688047698, 99.385550077106359, 30.283699057360362]
    tip: {shape: round, radius_m: 0.0375, half_width_m: 0.02, thickness_m: 0.006}
object:
  file: ../../objects/ycb/tomato_soup_can.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: -0.0047, y_m: 0.0238, theta_deg: 0.0}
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
  object_model: {shape: sphere, radius_m: 0.033}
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
