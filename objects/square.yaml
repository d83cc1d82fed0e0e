# A square block of 40 mm side (the paper's Fig. 3 simulation object), extruded 30 mm in z.
name: square
shape: box
size_m: [0.04, 0.04]
depth_m: 0.03
mass_kg: 0.03
friction_static: 1.0
friction_kinetic: 1.0
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
