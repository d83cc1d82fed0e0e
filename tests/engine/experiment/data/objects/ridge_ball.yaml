# A ball with one ridge, for the loader tests.
name: ridge_ball
shape: sphere
radius_m: 0.025
features:
  - {kind: ridge, angle_deg: 90.0, height_m: 0.003, width_m: 0.004}
mass_kg: 0.03
friction_static: 1.0
friction_kinetic: 0.8
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
