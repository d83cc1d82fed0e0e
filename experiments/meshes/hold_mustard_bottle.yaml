# Hold the YCB mustard bottle (603 g: needs >= 3 N per finger at mu = 1) between the two fingertips with the
# hold_impedance controller. The object file references the shared scanned mesh
# (../../../shared/testdata/meshes/ycb/, relative to objects/ycb/). X_WO puts the centre of mass
# of the mesh at (0, 60 mm); the finger bases are moved out to x = +-60 mm so the pads
# start clear of the object and close on it.
name: hold_ycb_mustard_bottle
description: The paper's hand, commanded to press 4.5 N per fingertip, cannot hold the 603 g YCB mustard bottle (scanned mesh) - it slides out of the grasp and lands on the palm within 0.12 s.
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
  file: ../../objects/ycb/mustard_bottle.yaml
  X_WO: {x_m: -0.00527, y_m: 0.06780, theta_deg: 0.0}
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 4.5
