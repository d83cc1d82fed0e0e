# Imported by haptex import-mesh from ../shared/testdata/meshes/ycb/YcbFoamBrick/textured_simple_reoriented.obj
name: ycb_foam_brick_end_on
shape: mesh
mesh:
  file: "../../../shared/testdata/meshes/ycb/YcbFoamBrick/textured_simple_reoriented.obj"
  scale: 1
  units: m
  collision: "file:../../../shared/testdata/meshes/ycb/YcbFoamBrick/collision_vhacd.obj"
  rotations:
    - {axis: z, angle_deg: -70.3}
    - {axis: y, angle_deg: -90}
  origin: centroid
mass_kg: 0.028
friction_static: 1
friction_kinetic: 1
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
