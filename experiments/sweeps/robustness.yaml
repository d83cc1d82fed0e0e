# Robustness: does an outcome survive small changes of the set-up? The paper's ball and the ball
# with the ridge, each under changes of the holding finger's force and the ball's mass (a chaotic
# system can turn one run's success into luck). 2 experiments x 3 x 3 = 18 points, about 1 min
# on one core.
#
#   haptex sweep plan experiments/sweeps/robustness.yaml --out sweeps/robustness
#   haptex sweep run sweeps/robustness
#   haptex sweep merge sweeps/robustness          # -> summary.csv and sweep.html
name: robustness
description: Paper ball and ball with a ridge under small changes of hold force and mass.
experiment: ../paper/ball.yaml
base_seed: 1
repeats: 1
axes:
  # the object (and the experiment's name): the plain ball, the ball with the ridge (mu_k 0.8,
  # its flat pad re-centring at 40 mm/s as in paper/ball_ridge.yaml)
  - keys: [object.file, object.friction_kinetic, exploration.pad_recentre_speed_m_s, name]
    values: [["../../objects/ball.yaml", 1.0, 0.0, paper_ball],
             ["../../objects/ball_ridge.yaml", 0.8, 0.04, paper_ball_ridge]]
  - {key: exploration.hold_force_N, values: [0.5, 0.6, 0.7]}
  - {key: object.mass_kg, values: [0.055, 0.06, 0.065]}
metrics: [object_rotation_deg, coverage.either, cycles, bypass_count, grasp_lost_events,
          exploration_terminated, sim_time_s]
time_limit_s: 600
