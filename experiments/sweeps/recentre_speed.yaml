# Where the flat pad sticks and slips: the paper's ball with mu_s 1.0, mu_k 0.8 (the ridge ball's
# coefficients), explored for 30 s with the moving contact going round at three speeds while the
# flat pad re-centres itself on its contact at five speeds (0: at the contact speed, the
# default). Re-centring slides the pad under a contact that stays put; its drive (the
# controller's 300 N/m tangential spring, 0.5 N s/m, 0.3 N normal force) sticks and slips below a
# critical speed of about 16-18 mm/s (experiments/sweeps/stick_slip_speed.yaml, README "The ridge,
# as in Fig. 4"). 3 x 5 = 15 points, about 10 s on two cores.
#
#   haptex sweep plan experiments/sweeps/recentre_speed.yaml --out sweeps/recentre_speed
#   haptex sweep run sweeps/recentre_speed
#   haptex sweep merge sweeps/recentre_speed        # -> summary.csv and sweep.html
#   haptex report sweeps/recentre_speed --metric stick_slip_truth.left.stick_slip_onsets \
#       --x exploration.pad_recentre_speed_m_s
name: recentre_speed
description: Ball with mu_k 0.8, the flat pad's true stick-slip onsets against its re-centring speed and the contact speed.
experiment: ../paper/ball.yaml
base_seed: 1
repeats: 1
set: {duration_s: 30.0, object.friction_kinetic: 0.8}
axes:
  - key: exploration.planner.params.contact_speed_m_s
    values: [0.005, 0.01, 0.015]
  - key: exploration.pad_recentre_speed_m_s
    values: [0.0, 0.02, 0.03, 0.04, 0.06]
metrics: [stick_slip_truth.left.stick_slip_onsets, stick_slip_truth.right.stick_slip_onsets,
          stick_slip_events.left, stick_slip_events.right, cycles, object_rotation_deg,
          grasp_lost_events, sim_time_s]
time_limit_s: 600
