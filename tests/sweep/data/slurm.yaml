# Six short points for the real single-node Slurm test (3 array tasks of 2 points each).
name: slurm_grid
experiment: ../../../experiments/hold_ball.yaml
base_seed: 21
set: {duration_s: 0.2, output.timeseries_every_ticks: 10}
axes:
  - {key: controller.params.normal_force_N, values: [0.25, 0.3, 0.35]}
  - keys: [object.friction_static, object.friction_kinetic]
    values: [[0.8, 0.8], [1.2, 1.0]]
metrics: [hold.force_balance_rel_error, object_max_drift_m, steps]
time_limit_s: 60
