# Imported by haptex import-mesh from ../shared/testdata/meshes/ycb/YcbMustardBottle/textured_simple_reoriented.obj
name: ycb_mustard_bottle
shape: mesh
mesh:
  file: "../../../shared/testdata/meshes/ycb/YcbMustardBottle/textured_simple_reoriented.obj"
  scale: 1
  units: m
  # one convex hull per 16 mm slab along the bottle, the pads' slab |z| <= 8 mm one of them: where
  # the pads touch, its surface lies within 0.08 mm of the scan. The shipped collision_vhacd.obj
  # (4 pieces of 13-16 vertices) is up to 2.8 mm off it there, one hull 4 mm (import-mesh reports
  # both), and the bottle sat on a facet of those pieces, at -8.08 deg, whatever the fingers did.
  collision: slabs
mass_kg: 0.603
friction_static: 1
friction_kinetic: 1
X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}
