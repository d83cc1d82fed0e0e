# experiments/paper/square.yaml with the 180 deg joint ranges of its header comment.
# The paper's simulated square (§4.1, Fig. 3): a 40 mm block on the palm, explored clockwise with
# the same hand, controller and planner as experiments/paper/ball.yaml. The planner's model is a
# sphere (radius 22 mm): it does not know about the corners. The paper reports that rotating
# about a sharp corner drives a finger to its workspace limit before a stable grasp for the next
# phase exists, and that the cycle sometimes recovers by a bypass (transition 4). Compare the
# 180° joint ranges with --set (experiments/paper/square_180deg.yaml has them; README, "The exploration cycle"):
#   --set hand.left.joint_min_deg=[-50,-175,-135] --set hand.left.joint_max_deg=[130,5,45]
#   --set hand.right.joint_min_deg=[-130,-5,-45] --set hand.right.joint_max_deg=[50,175,135]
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
  object_model: {shape: sphere, radius_m: 0.022}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
output:
  timeseries_every_ticks: 10
