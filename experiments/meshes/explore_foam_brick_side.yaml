# Exploration of the YCB foam brick as the scan lies (scanned mesh, objects/ycb/foam_brick.yaml):
# its 52 x 78 mm face in the hand plane, turned 20 deg off its faces (a 73 x 91 mm box-like
# section), with the cycle of experiments/paper/ball.yaml. The brick end-on, which is explored:
# explore_foam_brick.yaml. The planner's model: a 35 mm circle.
# Real mass (28 g): the ball's forces (internal 0.6 N, hold 0.6 N, moving finger 0.3 N).
# Measured: not explored. The flat faces pivot on the pads (as on experiments/paper/square.yaml) and
# the light brick is pushed out of the grasp in the first cycle; ends "no stable grasp within the
# workspace" after 0.12 s (phase 1 loses the grasp at once, the bypass into phase 3 loses it too;
# +25 deg). (With the can's 4 N squeeze it is thrown out in 0.4 s.)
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
name: explore_ycb_foam_brick_side
description: Three-phase exploration of the YCB foam brick lying as scanned (scanned mesh, 73 x 91 mm box-like section), clockwise.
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
    initial_joint_deg: [47.00017804081709, -109.87794881091986, -30.490919125724631]
    tip: {shape: flat, half_width_m: 0.02}
  right:
    base_W: {x_m: 0.075, y_m: -0.05, theta_deg: 90}
    link_lengths_m: [0.0675, 0.0525, 0.0375]
    link_radius_m: 0.009
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-31.831668403311305, 76.523715078777656, 26.423906614557477]
    tip: {shape: round, radius_m: 0.0375, half_width_m: 0.02, thickness_m: 0.006}
object:
  file: ../../objects/ycb/foam_brick.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: 0.01, y_m: 0.0458, theta_deg: 0.0}
controller:
  plugin: haptex.controller.explore_impedance
  params: {max_squeeze_N: 3}
sensors:
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
exploration:
  enabled: true
  direction: clockwise
  phase1_palm_contact: false
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: sphere, radius_m: 0.035}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
  hold_force_N: 0.6
  internal_force_N: 0.6
  grasp_max_force_N: 3
output:
  timeseries_every_ticks: 10
