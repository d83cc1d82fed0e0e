# Hold the YCB tomato soup can (349 g, 66 mm diameter: needs >= 1.7 N per finger at mu = 1) between the two fingertips with the
# hold_impedance controller. The object file references the shared scanned mesh
# (../../../shared/testdata/meshes/ycb/, relative to objects/ycb/). X_WO puts the centre of mass
# of the mesh at (0, 60 mm); the finger bases are moved out to x = +-60 mm so the pads
# start clear of the object and close on it.
name: hold_ycb_tomato_soup_can
description: The paper's hand holds the YCB tomato soup can (scanned mesh) at 2.5 N per fingertip.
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
  file: ../../objects/ycb/tomato_soup_can.yaml
  X_WO: {x_m: -0.00458, y_m: 0.05219, theta_deg: 0.0}
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 2.5
