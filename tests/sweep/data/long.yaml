# Six points of 20 s simulated time (about a second of wall time each) so that a test can kill
# the sweep while points are running.
name: long
experiment: ../../../experiments/hold_ball.yaml
base_seed: 3
set: {duration_s: 20, output.timeseries_every_ticks: 100}
axes:
  - key: controller.params.normal_force_N
    linspace: {from: 0.25, to: 0.35, count: 6}
metrics: [object_max_drift_m]
time_limit_s: 120
