# Every key of the experiment format, each with a value different from its default.
name: every_key.v2-test
description: "All keys: set."
seed: 18446744073709551615
duration_s: 12.5
world:
  time_step_s: 0.0005
  substeps: 4
  gravity_m_s2: [0.5, -9.7]
  solver_iterations: 50
hand:
  palm: {enabled: false, width_m: 0.09, thickness_m: 0.02, top_y_m: -0.001, friction: 0.7,
         friction_kinetic: 0.55}
  left:
    base_W: {x_m: -0.051, y_m: 0.002, theta_deg: 88.5}
    link_lengths_m: [0.046, 0.036, 0.026]
    link_masses_kg: [0.016, 0.011, 0.009]
    link_radius_m: 0.007
    joint_min_deg: [-16, -141, -101]
    joint_max_deg: [94, -29, 11]
    initial_joint_deg: [30.25, -80.5, -40.125]
    joint_damping_Nm_s_rad: 0.01
    link_friction: 0.9
    tip:
      shape: round
      radius_m: 0.03
      half_width_m: 0.011
      thickness_m: 0.005
      stiffness_N_m: 2000
      damping_N_s_m: 6
      friction: 0.8
      friction_kinetic: 0.65
  right:
    base_W: {x_m: 0.052, y_m: 0.003, theta_deg: 91.5}
    link_lengths_m: [0.047, 0.037, 0.027]
    link_masses_kg: [0.017, 0.012, 0.0095]
    link_radius_m: 0.0065
    joint_min_deg: [-96, 31, -11]
    joint_max_deg: [16, 141, 101]
    initial_joint_deg: [-30.5, 80.25, 40.75]
    joint_damping_Nm_s_rad: 0.02
    link_friction: 0.85
    tip:
      shape: flat
      radius_m: 0.024
      half_width_m: 0.012
      thickness_m: 0.006
      stiffness_N_m: 3000
      damping_N_s_m: 7
      friction: 0.75
      friction_kinetic: 0.7
object:
  name: ridged_disc
  shape: disc
  radius_m: 0.021
  size_m: [0.05, 0.06]
  depth_m: 0.025
  features:
    - {kind: groove, angle_deg: 45, height_m: 0.002, width_m: 0.003}
    - {kind: ridge, angle_deg: -120.5, height_m: 0.0025, width_m: 0.0035}
  parts: []
  mass_kg: 0.04
  friction_static: 0.9
  friction_kinetic: 0.6
  collision_margin_m: 0.0004
  X_WO: {x_m: 0.001, y_m: 0.061, theta_deg: 12.5}
controller:
  plugin: haptex.controller.test_all_keys
  params:
    normal_force_N: 0.35
    mode: "slow"
    gains: [1, 2]
output:
  timeseries_every_ticks: 10
provenance:
  haptex_version: 0.0.0
