# The paper's simulated square (§4.1, Fig. 3): a 40 mm, 30 g block on the palm, explored clockwise
# with the hand, controller and planner of experiments/paper/ball.yaml, 110 deg joints. The
# planner's model is a 40 mm box (the paper's simulation knew the square's shape): the runner
# tracks its pose, orientation included, from the contacts on its faces
# (engine/src/runner/box_tracker.h); phase 1 pivots it about its palm corner on the side it turns
# to, the fingertips carried round that corner with the faces they touch; the holding finger of
# phases 2 and 3 balances gravity's and the moving finger's moment about the corner the square
# stands on; and a holding grasp must hold the square without the moving finger's push.
# What the paper reports, and this run shows: rotating about a sharp corner drives a finger to its
# workspace limit before a stable grasp for the next phase exists, and the cycle recovers by
# skipping that phase (transition 4; summary.json "bypasses"). Measured (README, "The exploration
# cycle"): the first phase 1 tips the square 25.6 deg onto its corner; no stable grasp for phase 3
# exists with the square on its corner (the right finger's face runs through that corner: its
# push can only tip the square back), so every phase 2 bypasses phase 3; the next phase 1s turn it
# on by 0.9 and 0.6 deg while the left finger runs into its joint limits; after the third bypass
# "no stable grasp within the workspace" at 4.7 s, -27.3 deg, no grasp lost.
# square_180deg.yaml (180 deg joints) gets further.
name: paper_square
description: Three-phase exploration of the 40 mm square (the paper's Fig. 3 object), 110 deg joints.
seed: 1
duration_s: 60.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  left:
    base_W: {x_m: -0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-15, -150, -100]
    joint_max_deg: [95, -40, 10]
    initial_joint_deg: [50.38932261254749, -112.61536321047629, -27.773959402071203]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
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
