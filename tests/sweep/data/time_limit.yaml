# A point that runs far longer than the sweep's per-point limit, beside one that does not.
name: time_limit
experiment: ../../../experiments/hold_ball.yaml
base_seed: 5
set: {output.timeseries_every_ticks: 1000}
axes:
  - {key: duration_s, values: [0.2, 600]}
metrics: [steps]
time_limit_s: 1
