# Hold the YCB foam brick (28 g; box-like, 75 x 90 mm section) between the two fingertips with the
# hold_impedance controller. The object file references the shared scanned mesh
# (../../../shared/testdata/meshes/ycb/, relative to objects/ycb/). X_WO puts the centre of mass
# of the mesh at (0, 60 mm); the finger bases are moved out to x = +-60 mm so the pads
# start clear of the object and close on it.
name: hold_ycb_foam_brick
description: The paper's hand holds the YCB foam brick (scanned mesh) at 0.3 N per fingertip.
seed: 1
duration_s: 2.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  palm: {width_m: 0.14}
  left:
    base_W: {x_m: -0.06, y_m: 0.0, theta_deg: 90}
  right:
    base_W: {x_m: 0.06, y_m: 0.0, theta_deg: 90}
object:
  file: ../../objects/ycb/foam_brick.yaml
  X_WO: {x_m: 0.00997, y_m: 0.06246, theta_deg: 0.0}
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 0.3
