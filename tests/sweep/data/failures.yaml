# One good point and three that fail in different ways (run with HAPTEX_PLUGIN_PATH set to the
# test plugin folder and its crashing/ subfolder): a plugin that throws in step (the run fails cleanly), one that calls
# abort() (the process dies by SIGABRT), and a plugin name that does not exist (invalid at plan).
name: failures
experiment: ../../../experiments/hold_ball.yaml
base_seed: 11
set: {duration_s: 0.2}
axes:
  - key: controller.plugin
    values: [haptex.controller.hold_impedance, haptex.test.step_throws, haptex.test.step_aborts,
             haptex.test.no_such_plugin]
metrics: [steps]
time_limit_s: 60
