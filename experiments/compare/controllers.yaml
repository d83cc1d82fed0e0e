# Compare controller plugins on the same held ball and the same seeds: the plugin choice is an
# axis like any other, and every plugin runs every repeat. Only one controller plugin ships so
# far (haptex.controller.hold_impedance), so it is listed once; add the names of new controllers
# (`haptex plugins` lists them) to `values` as they arrive. A plugin given here drops the base
# experiment's controller.params (they belong to the base's plugin), so each runs with its own
# defaults. (The hold trial draws no random numbers yet, so its repeats agree exactly; they start
# to differ once sensor noise arrives.) Metrics that depend on wall time (wall_time_s,
# real_time_factor) are left out: summary.csv is meant to be the same bytes on every run;
# timing.csv has the wall times.
#
#   haptex sweep plan experiments/compare/controllers.yaml --out sweeps/controllers
#   haptex sweep run sweeps/controllers && haptex sweep merge sweeps/controllers
name: compare_controllers
description: Controller plugins side by side on the held ball, three seeds each.
experiment: ../hold_ball.yaml
base_seed: 1
repeats: 3
axes:
  - key: controller.plugin
    values: [haptex.controller.hold_impedance]
metrics: [hold.force_balance_rel_error, hold.tip_normal_force_N.left.mean,
          hold.tip_normal_force_N.right.mean, object_max_drift_m, object_rotation_deg]
time_limit_s: 600
