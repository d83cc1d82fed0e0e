# Imported by haptex import-mesh from ../shared/testdata/meshes/ycb/YcbBanana/textured_simple_reoriented.obj
name: ycb_banana
shape: mesh
mesh:
  file: "../../../shared/testdata/meshes/ycb/YcbBanana/textured_simple_reoriented.obj"
  scale: 1
  units: m
  collision: "file:../../../shared/testdata/meshes/ycb/YcbBanana/collision_vhacd.obj"
mass_kg: 0.066
friction_static: 1
friction_kinetic: 1
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
