# Exploration of the YCB mustard bottle (scanned mesh, objects/ycb/mustard_bottle.yaml), lying on
# its side: an 89 x 50 mm oval section. The planner's model: an ellipse of that size, whose pose,
# orientation included, is tracked from the contacts (runner/box_tracker.h); phase 1 rolls it on
# the palm (phase1_palm_contact), the object impedance stiffened for its real mass (603 g).
# Measured: not explored. The first phase 1 (planned -33 deg) rolls the bottle -14.5 deg, onto the
# 8 mm flat its scanned section has at 14 deg on its lower right; the pads then slide instead of
# tipping it over that flat's edge (gravity's moment about it is about 0.12 N m), and the right
# finger's workspace ends the phase at 1.9 s. Each phase 2 that follows starts with that finger at
# its workspace limit and lets the bottle roll back 2-5 deg; two bypasses to phase 1 can plan only
# 1 deg; the run ends "no stable grasp within the workspace" at 3.1 s, -7.3 deg, 2 grasps lost,
# 26 % of the contour touched. Over hold force 1.0/1.5/2.0 N x mass 550/603/650 g
# the first phase 1 rolls it 13.6-16.6 deg in every run and each ends so within 2.2-4.4 s (0-2
# grasps lost, no cycle). With the 34 mm circle model (the can's) phase 1 lifts it off the palm
# only for a moment and turns it 0.9-7.3 deg (median 4.8); counter-clockwise, phase 1 rolls it
# 1.7-28 deg and the next phases roll it back.
#
# Hand: the paper's hand scaled 1.5x for objects about 1.5x the paper's ball (links 67.5/52.5/37.5
# mm, 9 mm link radius, pads 20 mm half-width; the right pad a round arc of 37.5 mm, 6 mm thick so
# the arc stays in front of the link end), the paper's 110 deg joint ranges, bases 75 mm either side
# of the palm centre and 50 mm below the palm's top, palm 120 mm wide. Link masses are the paper's
# (gravity-compensated). mu = 1 on every pair.
# Initial joint angles: computed, not tuned: haptex::place_tip_on_contour (engine/src/kinematics/
# placement.h) on the object's true section at X_WO, pad 0.5 mm into the surface and facing it,
# with every joint >= 40 deg inside its limits: the left contact normal nearest 10 deg below
# horizontal, the right one nearest 15 deg above it (`haptex place --below-deg -15`), so that the
# right finger, which the clockwise roll carries down, starts high (from 10 deg below, phase 1
# rolled the bottle 13 deg at most before that finger's workspace ended it);
# tests/integration/mesh_exploration_test.cc recomputes them.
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
    initial_joint_deg: [-41.291964579234467, 80.531052071603654, 59.956753510798315]
    tip: {shape: round, radius_m: 0.0375, half_width_m: 0.02, thickness_m: 0.006}
object:
  file: ../../objects/ycb/mustard_bottle.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: -0.0054, y_m: 0.0349, theta_deg: 0.0}
controller:
  plugin: haptex.controller.explore_impedance
  params:
    max_squeeze_N: 8
    # the ball's 0.08 N m/rad, 0.002 N m s/rad and 0.02 N m are for 60 g: ten times the mass, ten
    # times the stiffness, and room for gravity's moment about the palm contact (0.07 N m at 14 deg)
    object_rotational_stiffness_Nm_rad: 0.8
    object_rotational_damping_Nm_s_rad: 0.01
    max_object_torque_Nm: 0.3
sensors:
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
exploration:
  enabled: true
  direction: clockwise
  phase1_palm_contact: true
  planner:
    plugin: haptex.planner.heuristic
  # the true contour's extent at X_WO theta 0 (import-mesh: 88.9 x 50.2 mm)
  object_model: {shape: ellipse, size_m: [0.0889, 0.0502]}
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
