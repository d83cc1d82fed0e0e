# Compare controller plugins on the paper's ball exploration: the plugin choice is an axis like
# any other. haptex.controller.explore_impedance (object impedance through the grasp matrix) against
# the joint-space baseline haptex.controller.joint_pd (inverse kinematics + joint PD). A plugin
# given here drops the base experiment's controller.params (they belong to the base's plugin), so
# each runs with its own defaults. The run draws no random numbers (no sensors), so one repeat
# says it all. Metrics that depend on wall time are left out: summary.csv is meant to be the same
# bytes on every run; timing.csv has the wall times.
#
#   haptex sweep plan experiments/compare/controllers.yaml --out sweeps/controllers
#   haptex sweep run sweeps/controllers && haptex sweep merge sweeps/controllers
name: compare_controllers
description: Controller plugins side by side on the paper's ball exploration.
experiment: ../paper/ball.yaml
base_seed: 1
repeats: 1
axes:
  - key: controller.plugin
    values: [haptex.controller.explore_impedance, haptex.controller.joint_pd]
metrics: [object_rotation_deg, coverage.either, cycles, phase_counts.phase2, bypass_count,
          grasp_lost_events, exploration_terminated, sim_time_s]
time_limit_s: 600
