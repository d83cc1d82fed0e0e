# A long thin bar (120 mm × 12 mm), the kind of object the paper says its cycle cannot handle.
name: thin_bar
shape: bar
size_m: [0.12, 0.012]
depth_m: 0.02
mass_kg: 0.02
friction_static: 1.0
friction_kinetic: 1.0
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
