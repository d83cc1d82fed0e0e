# Robustness of the end-on foam brick's exploration (experiments/meshes/explore_foam_brick.yaml,
# the paper square scaled 1.35x): the holding finger's force and the brick's mass around the
# shipped 0.3 N and 28 g. 3 x 3 = 9 points, about 10 s on one core. Measured (README, "Exploring
# the YCB scans"): every point ends "no stable grasp within the workspace" at -26.1 to -30.6 deg
# after 3-5 bypasses of phase 3, 0-1 grasps lost.
#
#   haptex sweep plan experiments/sweeps/foam_brick_robustness.yaml --out sweeps/foam_brick
#   haptex sweep run sweeps/foam_brick
#   haptex sweep merge sweeps/foam_brick          # -> summary.csv and sweep.html
name: foam_brick_robustness
description: The end-on foam brick's exploration under small changes of hold force and mass.
experiment: ../meshes/explore_foam_brick.yaml
base_seed: 1
repeats: 1
axes:
  - {key: exploration.hold_force_N, values: [0.2, 0.3, 0.4]}
  - {key: object.mass_kg, values: [0.025, 0.028, 0.031]}
metrics: [object_rotation_deg, bypass_count, bypasses.recovered, grasp_lost_events, cycles,
          coverage.either, sim_time_s]
time_limit_s: 600
