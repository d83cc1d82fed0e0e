# Friction x workspace: how far the paper's exploration of the ball gets, as a function of the
# friction between the fingertips and the ball and of how far the fingers' joints may travel.
# Each point is the full experiments/paper/ball.yaml run (until one revolution, at most 120 s
# simulated, about 8 s on one core when it completes).
#
#   haptex sweep plan experiments/sweeps/friction_workspace.yaml --out sweeps/friction_workspace
#   haptex sweep run sweeps/friction_workspace            # or: haptex sweep submit ... --slurm
#   haptex sweep merge sweeps/friction_workspace          # -> summary.csv and sweep.html
name: friction_workspace
description: Paper ball exploration, fingertip friction (static = kinetic) x finger joint range.
experiment: ../paper/ball.yaml
base_seed: 1
repeats: 1
axes:
  # the fingertips' friction (both pads; the planner and the controller assume mu = 1 regardless)
  - keys: [hand.left.tip.friction, hand.left.tip.friction_kinetic, hand.right.tip.friction, hand.right.tip.friction_kinetic]
    values: [[0.5, 0.5, 0.5, 0.5], [0.7, 0.7, 0.7, 0.7], [1.0, 1.0, 1.0, 1.0]]
  # Joint range: the paper's 110 deg per joint, then narrower ranges (the lower limits of the left
  # finger and the upper limits of the right one, mirror images, moved toward the grasp).
  - keys: [hand.left.joint_min_deg, hand.right.joint_max_deg]
    values:
      - [[-15, -150, -100], [15, 150, 100]]
      - [[0, -130, -80], [0, 130, 80]]
      - [[10, -115, -70], [-10, 115, 70]]
metrics: [object_rotation_deg, coverage.either, cycles, bypass_count, grasp_lost_events,
          exploration_terminated, sim_time_s]
time_limit_s: 600
