# Hold the paper's ball between the two fingertips for a few seconds.
# The left finger has the flat tip, the right one the round 25 mm tip (the paper's hand). Each
# finger presses toward the ball with a Cartesian impedance through the Jacobian transpose plus
# gravity compensation, at the paper's normal force of 0.3 N; friction (μ = 1) carries the weight.
name: hold_ball
description: The paper's hand holds the 4.6 cm ball at 0.3 N per fingertip.
seed: 1
duration_s: 3.0
world:
  time_step_s: 0.001
  substeps: 1
object:
  file: ../objects/ball.yaml
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 0.3
