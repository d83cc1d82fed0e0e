# The paper's plastic ball: 4.6 cm diameter, no features. Mass 30 g is our assumption (the paper
# does not give it). Used by experiments/hold_ball.yaml and experiments/paper/ball.yaml.
name: ball
shape: sphere
radius_m: 0.023
mass_kg: 0.03
friction_static: 1.0
friction_kinetic: 1.0
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
