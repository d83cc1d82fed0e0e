# Exploration of the YCB foam brick (scanned mesh) end-on: objects/ycb/foam_brick_end_on.yaml turns
# the scan so that its long (78 mm) axis is normal to the hand plane, and the hand meets its
# square section (53.1 x 52.5 mm, rounded edges). That is the paper's square (§4.1, Fig. 3;
# experiments/paper/square.yaml) at 1.33x its size, so this is square.yaml scaled by 1.35: the
# paper's hand with every length x1.35 (bases, links, link radius, pads, palm) and the same initial
# joint angles, which put both pads on the section's side faces as the paper's put them on the
# square's. The brick's real mass (28 g; the square's 30 g) and the square's forces. The planner's
# model: a box of the section's size (as `haptex import-mesh` reports it; the runner tracks its pose
# from the contacts on its faces, engine/src/runner/box_tracker.h).
# Measured (README, "Scanned meshes"): as the paper reports for the square. The first phase 1
# pivots the brick onto its palm corner; on that corner there is no stable grasp for phase 3, so
# phase 2 bypasses it (transition 4) and the cycle recovers; after the third bypass "no stable
# grasp within the workspace" at 5.4 s, -29.5 deg, no grasp lost.
# experiments/meshes/explore_foam_brick_side.yaml holds the brick as the scan lies (a 73 x 91 mm
# section 20 deg off its faces): not explored.
name: explore_ycb_foam_brick
description: Three-phase exploration of the YCB foam brick end-on (scanned mesh, 53 x 53 mm square section), clockwise.
seed: 1
duration_s: 60.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  palm: {width_m: 0.108, thickness_m: 0.0135}
  left:
    base_W: {x_m: -0.06075, y_m: -0.027, theta_deg: 90}
    link_lengths_m: [0.06075, 0.04725, 0.03375]
    link_radius_m: 0.0081
    joint_min_deg: [-15, -150, -100]
    joint_max_deg: [95, -40, 10]
    initial_joint_deg: [50.38932261254749, -112.61536321047629, -27.773959402071203]
    tip: {shape: flat, half_width_m: 0.0135, thickness_m: 0.0054}
  right:
    base_W: {x_m: 0.06075, y_m: -0.027, theta_deg: 90}
    link_lengths_m: [0.06075, 0.04725, 0.03375]
    link_radius_m: 0.0081
    joint_min_deg: [-95, 40, -10]
    joint_max_deg: [15, 150, 100]
    initial_joint_deg: [-50.38932261254749, 112.61536321047629, 27.773959402071203]
    tip: {shape: round, radius_m: 0.03375, half_width_m: 0.0135, thickness_m: 0.0054}
object:
  file: ../../objects/ycb/foam_brick_end_on.yaml
  # the section's centre above x = 0, resting on the palm (lowest point 0.2 mm above it)
  X_WO: {x_m: 0.0007, y_m: 0.0270, theta_deg: 0.0}
controller:
  plugin: haptex.controller.explore_impedance
sensors:
  - plugin: haptex.sensor.fingertip_force
    params: {fingers: both, noise_N: 0.02}
exploration:
  enabled: true
  direction: clockwise
  planner:
    plugin: haptex.planner.heuristic
  object_model: {shape: box, size_m: [0.0531, 0.0525]}
  startup_duration_s: 0.25
  phase_time_limit_s: 8.0
  start_margin_deg: 10
  stop_margin_deg: 5
  stop_after_rotation_deg: 360
  normal_force_N: 0.3
output:
  timeseries_every_ticks: 10
