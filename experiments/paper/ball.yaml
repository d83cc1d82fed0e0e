# The paper's exploration of the 4.6 cm plastic ball (Okamura, Turner & Cutkosky 1997, §3–4):
# the three-phase cycle, clockwise, until the ball has turned at least one full revolution.
# The planner's model is a featureless sphere of about the ball's diameter (not the truth).
#
# Hand (ours; the paper gives no dimensions): the paper's links (45/35/25 mm) and 110° joint
# ranges, bases 45 mm either side of the palm centre and 20 mm below the palm's top, so the ball
# resting on the palm (gravity points into the palm) sits in the middle of both workspaces.
# Left: flat pad; right: round 25 mm pad. μ = 1 on every pair.
# Sensors, as the paper's fingertips: an 8×8 tactile array on each (tactile.npy; the object model
# takes the contact from its centroid) and the strain-gauge fingertip force sensors (0.02 N noise).
# The hand learns the object's shape and friction from touch (object_model.json), and plans with
# the radius it estimated once that is usable (exploration.plan_with_estimate).
name: paper_ball
description: Three-phase exploration of the 23 mm ball, clockwise, one revolution.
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
  file: ../../objects/ball.yaml
  # A solid plastic ball (PMMA, 1.18 g/cm^3): 60 g. The paper gives no mass. Measured: a 30 g
  # (hollow) ball is lifted off the palm in phase 2 by the sliding finger's drag — its moment about
  # the holding contact (about mu*N*2R) beats the weight's (about 0.9*R*m*g) — and the run ends
  # after 3.3 s; 45 g turns 266 deg before it ends; 50 g and more turn the full revolution.
  mass_kg: 0.06
  X_WO: {x_m: 0.0, y_m: 0.023, theta_deg: 0.0}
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
  object_model: {shape: sphere, radius_m: 0.023}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
  hold_force_N: 0.6            # holder–palm squeeze: keeps the ball on the palm against the mover
output:
  timeseries_every_ticks: 10
