# Joint range against object size (issue "exploration cycle"; the paper's discussion: finger
# workspaces were the most serious limitation). The paper ball's experiment with a ball of 40 mm
# radius (100 g) instead of 23 mm, on the same hand with the paper's 110° joint ranges. Its twin
# experiments/paper/ball_40mm_180deg.yaml differs only in the joint ranges (180°) and starts from
# the same joint angles.
# Measured (this file): phase 1 can plan less rotation each cycle (−11°, −5°, −1°, −1°) as the
# fingers run out of range, the holding grasp is lost in every phase 3, and the run ends after
# 6.6 s at −14° for want of a stable grasp within the workspace. With 180° joints: one full
# revolution (−364°) in 108 s, no grasp lost. The same over mass 80/100/120 g × hold force
# 0.5/0.7 N: 110° ends at 6.4–6.7 s (−13° to −15°), 180° turns −126° to −135° in 40 s
# (tests/integration/exploration_test.cc, Exploration.JointRangeLimitsTheLargerBall).
# For balls of 23–36 mm both ranges complete the revolution: there the workspace does not bind.
# Initial joints: haptex place experiments/paper/ball_40mm.yaml (pads 0.5 mm into the ball,
# normals 7° from 10° below horizontal), kept for the 180° twin.
name: paper_ball_40mm
description: Three-phase exploration of a 40 mm ball with the paper hand (110 deg joints), clockwise.
seed: 1
duration_s: 120.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  left:
    base_W: {x_m: -0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-15, -150, -100]
    joint_max_deg: [95, -40, 10]
    initial_joint_deg: [57.428736462505718, -81.967226536369978, -62.167953839840436]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-57.233698570420842, 81.606186459918291, 62.477154114879106]
object:
  file: ../../objects/ball.yaml
  radius_m: 0.04
  mass_kg: 0.1
  X_WO: {x_m: 0.0, y_m: 0.04, theta_deg: 0.0}
controller:
  plugin: haptex.controller.explore_impedance
sensors:
  - plugin: haptex.sensor.tactile_array
    params: {fingers: both}
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
exploration:
  enabled: true
  direction: clockwise
  phase1_palm_contact: false   # lift the ball a little while turning it (the palm would brake it)
  planner:
    plugin: haptex.planner.heuristic
  estimator:
    plugin: haptex.estimator.profile_fit
  object_model: {shape: sphere, radius_m: 0.04}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
  hold_force_N: 0.6            # holder–palm squeeze: keeps the ball on the palm against the mover
output:
  timeseries_every_ticks: 10
