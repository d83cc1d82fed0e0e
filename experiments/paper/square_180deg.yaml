# experiments/paper/square.yaml with the 180 deg joint ranges (the paper's discussion: more range
# would let the fingers handle more shapes). The same square, box model, hand and start.
# Measured (README, "The exploration cycle"): the first phase 1 tips the square 27.8 deg, four
# bypasses of phase 3 (three recovered), -32.1 deg at 5.9 s, then "no stable grasp within the
# workspace" — further than the 110 deg joints' -27.3 deg at 4.7 s (over hold force 0.2/0.3/0.4 N x
# mass 25/30/35 g: -31.8 to -32.3 deg against -27.3 to -27.4 deg).
name: paper_square_180deg
description: "The paper square with 180 deg joint ranges (the paper's discussion expects more range to get further)."
seed: 1
duration_s: 60.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  left:
    base_W: {x_m: -0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-50, -175, -135]
    joint_max_deg: [130, 5, 45]
    initial_joint_deg: [50.38932261254749, -112.61536321047629, -27.773959402071203]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-130, -5, -45]
    joint_max_deg: [50, 175, 135]
    initial_joint_deg: [-50.38932261254749, 112.61536321047629, 27.773959402071203]
object:
  file: ../../objects/square.yaml
  X_WO: {x_m: 0.0, y_m: 0.02, theta_deg: 0.0}
controller:
  plugin: haptex.controller.explore_impedance
exploration:
  enabled: true
  direction: clockwise
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: box, size_m: [0.04, 0.04]}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
output:
  timeseries_every_ticks: 10
