# Stick-slip against sliding speed: the paper's ball with a kinetic coefficient below the static
# one (mu_s 1.0, mu_k 0.8, as the ball with the ridge has), explored for 30 s at nine speeds of
# the moving contact over the surface, under three holding forces. The sliding pad's drive (the
# controller's 300 N/m tangential spring with 0.5 N s/m of damping, a tip of 5-20 g, 0.3 N
# normal force) sticks and slips only below a critical speed: the closed form of the damped slip
# puts it at 16-18 mm/s (tests/engine/world/stick_slip_friction_test.cc checks the friction
# model against it). The metrics count the world's true stick-slip onsets per pad and the
# detector's events. 9 x 3 = 27 points, about 30 s on two cores.
#
#   haptex sweep plan experiments/sweeps/stick_slip_speed.yaml --out sweeps/stick_slip_speed
#   haptex sweep run sweeps/stick_slip_speed
#   haptex sweep merge sweeps/stick_slip_speed      # -> summary.csv and sweep.html
#   haptex report sweeps/stick_slip_speed --metric stick_slip_truth.left.stick_slip_onsets \
#       --x exploration.planner.params.contact_speed_m_s
name: stick_slip_speed
description: Ball with mu_k 0.8, true stick-slip onsets and detected events against the contact's sliding speed.
experiment: ../paper/ball.yaml
base_seed: 1
repeats: 1
set: {duration_s: 30.0, object.friction_kinetic: 0.8}
axes:
  - key: exploration.planner.params.contact_speed_m_s
    values: [0.005, 0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02, 0.025, 0.03]
  - {key: exploration.hold_force_N, values: [0.5, 0.6, 0.7]}
metrics: [stick_slip_truth.left.stick_slip_onsets, stick_slip_truth.right.stick_slip_onsets,
          stick_slip_events.left, stick_slip_events.right, cycles, object_rotation_deg,
          grasp_lost_events, sim_time_s]
time_limit_s: 600
