# The paper's Fig. 4 object: the 4.6 cm ball with a ridge about 3 mm high and 4 mm wide.
# The ridge is a box part fused to the sphere (a compound body); the ground truth lists its two
# convex top corners and two concave roots. Kinetic friction below static so sliding can
# stick and slip (SCIENCE.md §5.1 suggests μk = 0.8).
name: ball_ridge
shape: sphere
radius_m: 0.023
features:
  - {kind: ridge, angle_deg: 90.0, height_m: 0.003, width_m: 0.004}
mass_kg: 0.03
friction_static: 1.0
friction_kinetic: 0.8
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
