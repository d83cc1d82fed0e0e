# A compound object of three parts of every kind.
seed: 7
object:
  name: dumbbell
  shape: compound
  parts:
    - {kind: sphere, radius_m: 0.01, X_OP: {x_m: -0.03, y_m: 0, theta_deg: 0}}
    - kind: cylinder
      radius_m: 0.004
      half_depth_m: 0.01
      X_OP: {x_m: 0, y_m: 0, theta_deg: 90}
    - {kind: box, half_extents_m: [0.008, 0.006], half_depth_m: 0.007, X_OP: {x_m: 0.03, y_m: 0.001, theta_deg: 33.3}}
