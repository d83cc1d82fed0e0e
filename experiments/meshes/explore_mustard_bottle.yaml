# Exploration of the YCB mustard bottle (scanned mesh, objects/ycb/mustard_bottle.yaml), lying on
# its side: an 89 x 50 mm oval section. The planner's model: a 34 mm circle (not the truth).
# Real mass (603 g), forces as the can's file.
# Measured: not explored. The first phase 1 (planned -38 deg) turns the bottle only -4.8 deg
# before the holding grasp's margin falls below stop_margin_deg (0.48 s): the fingers lift it off
# the palm only for a moment (their vertical forces reach 5.3 N of its 5.9 N weight at 0.31 s, the
# squeeze at its 8 N cap), and it rocks between -8 and +4 deg. Then 2 cycles of phases 2 and 3,
# 3 bypasses and 5 grasps lost; the later phase 1s do not turn it (0.0, +0.2 deg); "no stable
# grasp within the workspace" at 5.6 s, -1.6 deg, 20 % of the contour touched. Over hold force
# 1.0/1.5/2.0 N x mass 550/603/650 g every run ends so within 0.55-5.6 s (-1.3 to -20.6 deg, 0-3
# cycles). (With the scan's V-HACD pieces as collision the bottle sat on one of their facets at
# -8.08 deg in every run and was never turned; objects/ycb/mustard_bottle.yaml now uses slabs.)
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
name: explore_ycb_mustard_bottle
description: Three-phase exploration of the YCB mustard bottle (scanned mesh, 89 x 50 mm oval section), clockwise.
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
    initial_joint_deg: [52.777330363706113, -108.59266263296671, -30.563148077119113]
    tip: {shape: flat, half_width_m: 0.02}
  right:
    base_W: {x_m: 0.075, y_m: -0.05, theta_deg: 90}
    link_lengths_m: [0.0675, 0.0525, 0.0375]
    link_radius_m: 0.009
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-54.786642016649914, 109.69522402795303, 31.313518112106376]
    tip: {shape: round, radius_m: 0.0375, half_width_m: 0.02, thickness_m: 0.006}
object:
  file: ../../objects/ycb/mustard_bottle.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: -0.0054, y_m: 0.0349, theta_deg: 0.0}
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
  object_model: {shape: sphere, radius_m: 0.034}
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
