# Six short held-ball points (friction zipped static/kinetic x normal force) for the pool-versus-
# shards test. 0.2 s of simulated time each.
name: grid
experiment: ../../../experiments/hold_ball.yaml
base_seed: 7
set: {duration_s: 0.2, output.timeseries_every_ticks: 10}
axes:
  - keys: [object.friction_static, object.friction_kinetic]
    values: [[0.5, 0.5], [1.0, 1.0]]
  - {key: controller.params.normal_force_N, values: [0.2, 0.25, 0.3]}
metrics: [hold.force_balance_rel_error, object_max_drift_m, steps, controller.name, hold.tip_normal_force_N.left.mean]
time_limit_s: 60
