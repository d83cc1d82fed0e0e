# The long, thin object the paper says its cycle "usually cannot handle" (§4.1): a 120 × 12 mm
# bar standing on its end on the palm, gripped across its 12 mm width by the same hand,
# controller and planner as experiments/paper/ball.yaml. Expected: the exploration ends with
# "no stable grasp within the workspace".
name: paper_thin_bar
description: Three-phase exploration of a long thin bar (120 x 12 mm) standing on the palm.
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
    initial_joint_deg: [30.51399672289793, -101.79530695466536, -18.718689768232565]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-30.51399672289793, 101.79530695466536, 18.718689768232565]
object:
  file: ../../objects/thin_bar.yaml
  X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 90.0}
controller:
  plugin: haptex.controller.explore_impedance
exploration:
  enabled: true
  direction: clockwise
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: sphere, radius_m: 0.02}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
output:
  timeseries_every_ticks: 10
