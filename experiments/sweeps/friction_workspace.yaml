# Friction x workspace: how the hold of the paper's ball depends on the object's friction and on
# how far the fingers' joints may travel. For now this sweeps the hold experiment; it moves to the
# exploration experiment (experiments/paper/ball_ridge.yaml) when that lands, where the joint
# range limits how far the fingertips can roll and slide around the object.
#
#   haptex sweep plan experiments/sweeps/friction_workspace.yaml --out sweeps/friction_workspace
#   haptex sweep run sweeps/friction_workspace            # or: haptex sweep submit ... --slurm
#   haptex sweep merge sweeps/friction_workspace          # -> sweeps/friction_workspace/summary.csv
name: friction_workspace
description: Held ball, object friction (static = kinetic) x finger joint range.
experiment: ../hold_ball.yaml
base_seed: 1
repeats: 1
axes:
  # Two tips at 0.3 N carry the 0.29 N weight only with mu >= ~0.5: the low values show the slip.
  - keys: [object.friction_static, object.friction_kinetic]
    values: [[0.3, 0.3], [0.5, 0.5], [0.7, 0.7], [1.0, 1.0]]
  # Joint range: the paper's 110 deg per joint, then narrower ranges (the lower limits of the left
  # finger and the upper limits of the right one, mirror images, moved toward the grasp).
  - keys: [hand.left.joint_min_deg, hand.right.joint_max_deg]
    values:
      - [[-15, -140, -100], [15, 140, 100]]
      - [[0, -115, -75], [0, 115, 75]]
      - [[10, -95, -55], [-10, 95, 55]]
metrics: [hold.force_balance_rel_error, object_max_drift_m, object_rotation_deg,
          joint_limit_min_margin_rad, time_at_joint_limits_s, time_with_link_contacts_s]
time_limit_s: 600
