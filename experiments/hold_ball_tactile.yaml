# The held ball with the fingertip sensors: an 8×8 tactile array and a strain-gauge force sensor
# on each fingertip. Writes tactile.npy (one image per tick per fingertip, measured and
# noise-free) and the sensors' channels in timeseries.csv (sensor0_… tactile, sensor1_… force).
name: hold_ball_tactile
description: The paper's hand holds the ball at 0.3 N; both fingertips sense it.
seed: 1
duration_s: 1.0
object:
  file: ../objects/ball.yaml
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 0.3
sensors:
  - plugin: haptex.sensor.tactile_array
  - plugin: haptex.sensor.fingertip_force
