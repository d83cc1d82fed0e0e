# Hold the YCB banana (66 g; long and thin (196 mm): held across its middle) between the two fingertips with the
# hold_impedance controller. The object file references the shared scanned mesh
# (../../../shared/testdata/meshes/ycb/, relative to objects/ycb/). X_WO puts the centre of mass
# of the mesh at (0, 60 mm); the finger bases are moved out to x = +-50 mm so the pads
# start clear of the object and close on it.
name: hold_ycb_banana
description: The paper's hand, commanded to press 0.6 N per fingertip, does not hold the YCB banana (scanned mesh) still - it turns by up to 28 deg, slides along the pads, and at times neither pad touches it.
seed: 1
duration_s: 2.0
world:
  time_step_s: 0.001
  substeps: 1
hand:
  palm: {width_m: 0.12}
  left:
    base_W: {x_m: -0.05, y_m: 0.0, theta_deg: 90}
  right:
    base_W: {x_m: 0.05, y_m: 0.0, theta_deg: 90}
object:
  file: ../../objects/ycb/banana.yaml
  X_WO: {x_m: -0.02131, y_m: 0.06109, theta_deg: 0.0}
controller:
  plugin: haptex.controller.hold_impedance
  params:
    normal_force_N: 0.6
