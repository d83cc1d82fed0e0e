# The paper's Fig. 4 exploration (Okamura, Turner & Cutkosky 1997, §4.2): the 4.6 cm plastic ball
# with a ridge about 3 mm high and 4 mm wide, turned clockwise by the three-phase cycle while the
# fingertips slide over it. The ridge starts on top of the ball (angle 90°); turning clockwise
# brings it to the right fingertip (angle 0°), so the right array slides over it.
#
# Hand and exploration settings: as experiments/paper/ball.yaml (see the notes there). The
# planner's model is a featureless sphere of about the ball's diameter, as in the paper.
# Friction: μs = 1.0 on every body; the ball's kinetic coefficient is 0.8 (SCIENCE.md §5.1), so a
# sliding fingertip can stick and slip (pad–ball μk = 1.0 × 0.8; the palm–ball pair too).
# Sensors: an 8×8 tactile array on each fingertip (tactile.npy) and the strain-gauge fingertip
# force sensors (0.02 N noise, 200 Hz), whose channels go to timeseries.csv.
name: paper_ball_ridge
description: Three-phase exploration of the ball with a ridge (Fig. 4), clockwise, one revolution, with tactile arrays and force sensors.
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
