name: bad
shape: sphere
radius_m: 0.02
mass_kg: 20
frction_static: 1.0
