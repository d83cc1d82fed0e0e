# A disc (cylinder with its axis out of the hand plane) of the ball's radius.
name: disc
shape: disc
radius_m: 0.023
depth_m: 0.02
mass_kg: 0.03
friction_static: 1.0
friction_kinetic: 1.0
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
