# The paper's Fig. 4 exploration (experiments/paper/ball_ridge.yaml, the same in every other
# respect) with the dynamic skin sensors its discussion proposes for small features (Okamura,
# Turner & Cutkosky 1997 §5): a stress-rate film and a skin accelerometer at the centre of each
# pad (haptex.sensor.dynamic, plugins/sensors/dynamic/README.md). The added sensor is last in the
# list, so the tactile and force sensors draw the same noise as in ball_ridge.yaml, and the physics
# is the same: the run matches ball_ridge.yaml tick for tick.
name: paper_ball_ridge_dynamic
description: The Fig. 4 exploration of the ball with a ridge, with tactile arrays, force sensors and the dynamic skin sensors (stress rate, skin acceleration).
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
    initial_joint_deg: [43.20082117330186, -90.8513125780594, -57.34950859524242]
  right:
    base_W: {x_m: 0.045, y_m: -0.02, theta_deg: 90}
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-43.20082117330186, 90.8513125780594, 57.34950859524246]
object:
  file: ../../objects/ball_ridge.yaml
  mass_kg: 0.06   # solid plastic, as experiments/paper/ball.yaml (a 30 g ball is lifted off the palm)
  X_WO: {x_m: 0.0, y_m: 0.023, theta_deg: 0.0}
  friction_static: 1.0
  friction_kinetic: 0.8
controller:
  plugin: haptex.controller.explore_impedance
sensors:
  - plugin: haptex.sensor.tactile_array
    params: {fingers: both}
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
  - plugin: haptex.sensor.dynamic
    params: {fingers: both}
exploration:
  enabled: true
  direction: clockwise
  phase1_palm_contact: false   # lift the ball a little while turning it (the palm would brake it)
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: sphere, radius_m: 0.023}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
  hold_force_N: 0.6            # holder–palm squeeze: keeps the ball on the palm against the mover
  # The flat pad re-centres itself on its contact at 40 mm/s, above the critical speed (about
  # 16 mm/s): at the 10 mm/s contact speed those slides stick and slip all over the smooth ball
  # (README, "The ridge, as in Fig. 4").
  pad_recentre_speed_m_s: 0.04
output:
  timeseries_every_ticks: 10
