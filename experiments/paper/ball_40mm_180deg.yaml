# experiments/paper/ball_40mm.yaml with 180° joint ranges (each joint's 110° range widened by 35°
# at both ends, as experiments/paper/square_180deg.yaml), from the same initial joints.
# Measured: one full revolution (−364°) in 108 s, 42 phase 1s, no bypass, no grasp lost; the
# 110° twin ends after 6.6 s at −14° for want of a stable grasp within the workspace.
name: paper_ball_40mm_180deg
description: Three-phase exploration of a 40 mm ball with 180 deg joint ranges, clockwise.
seed: 1
duration_s: 120.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  left:
    base_W: {x_m: -0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-50, -175, -135]
    joint_max_deg: [130, 5, 45]
    initial_joint_deg: [57.428736462505718, -81.967226536369978, -62.167953839840436]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-130, -5, -45]
    joint_max_deg: [50, 175, 135]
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
