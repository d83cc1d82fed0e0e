// haptex.controller.hold_impedance — holds the object between the fingertips with a Cartesian
// impedance through the Jacobian transpose plus gravity compensation. See README.md beside this
// file for the control law and the parameters.
#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

namespace kin = haptex::kinematics;

class HoldImpedanceController : public haptex::plugin::Controller {
 public:
  explicit HoldImpedanceController(const haptex::plugin::Params& p)
      : normal_force_N_(p.number("normal_force_N")),
        tangential_stiffness_N_m_(p.number("tangential_stiffness_N_m")),
        cartesian_damping_N_s_m_(p.number("cartesian_damping_N_s_m")),
        rotational_stiffness_Nm_rad_(p.number("rotational_stiffness_Nm_rad")),
        rotational_damping_Nm_s_rad_(p.number("rotational_damping_Nm_s_rad")),
        joint_damping_Nm_s_rad_(p.number("joint_damping_Nm_s_rad")),
        gravity_compensation_(p.boolean("gravity_compensation")),
        force_ramp_s_(p.number("force_ramp_s")) {
    channels_.count = 2;
    channels_.names[0] = "left_commanded_normal_force_N";
    channels_.names[1] = "right_commanded_normal_force_N";
    channels_.values[0] = channels_.values[1] = std::nan("");
  }

  void reset(const haptex_world_view& view) override {
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      X_WT0_[f] = kin::tip_pose_W(view.fingers[f]);
      // The grip direction is fixed at the start: toward the object's initial centre. (Aiming at
      // the current centre would tilt the push downward as the object sags and feed the sag.)
      double ux = view.X_WO.x_m - X_WT0_[f].x_m, uy = view.X_WO.y_m - X_WT0_[f].y_m;
      const double distance = std::hypot(ux, uy);
      grip_direction_W_[f][0] = distance > 1e-12 ? ux / distance : 1.0;
      grip_direction_W_[f][1] = distance > 1e-12 ? uy / distance : 0.0;
    }
  }

  void step(const haptex_controller_input& input, haptex_commands& out) override {
    const haptex_world_view& view = *input.view;
    const double ramp = force_ramp_s_ > 0 ? std::clamp(view.time_s / force_ramp_s_, 0.0, 1.0) : 1.0;
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      const haptex_pose2 X_WT = kin::tip_pose_W(finger);
      const kin::Jacobian3 J = kin::tip_jacobian_W(finger);
      // Tip twist V_WT = J q̇: (vx, vy, omega).
      double V_WT[3] = {0, 0, 0};
      for (int r = 0; r < 3; ++r)
        for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) V_WT[r] += J[r][j] * finger.qd_rad_s[j];

      // Grip direction u (fixed at reset) and t across it.
      const double ux = grip_direction_W_[f][0], uy = grip_direction_W_[f][1];
      const double tx = -uy, ty = ux;
      const double commanded_N = ramp * normal_force_N_;
      const double offset_t_m = (X_WT0_[f].x_m - X_WT.x_m) * tx + (X_WT0_[f].y_m - X_WT.y_m) * ty;
      const double fx = commanded_N * ux + tangential_stiffness_N_m_ * offset_t_m * tx -
                        cartesian_damping_N_s_m_ * V_WT[0];
      const double fy = commanded_N * uy + tangential_stiffness_N_m_ * offset_t_m * ty -
                        cartesian_damping_N_s_m_ * V_WT[1];
      const double mz = rotational_stiffness_Nm_rad_ * (X_WT0_[f].theta_rad - X_WT.theta_rad) -
                        rotational_damping_Nm_s_rad_ * V_WT[2];

      const kin::JointVector tau_impedance_Nm = kin::joint_torques_for_wrench_Nm(J, fx, fy, mz);
      const kin::JointVector tau_gravity_Nm =
          gravity_compensation_ ? kin::gravity_compensation_torques_Nm(finger, view.gravity_W_m_s2)
                                : kin::JointVector{};
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
        out.joint_torque_Nm[f][j] = tau_impedance_Nm[j] + tau_gravity_Nm[j] -
                                    joint_damping_Nm_s_rad_ * finger.qd_rad_s[j];
      }
      channels_.values[f] = commanded_N;
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  double normal_force_N_;
  double tangential_stiffness_N_m_;
  double cartesian_damping_N_s_m_;
  double rotational_stiffness_Nm_rad_;
  double rotational_damping_Nm_s_rad_;
  double joint_damping_Nm_s_rad_;
  bool gravity_compensation_;
  double force_ramp_s_;
  haptex_pose2 X_WT0_[HAPTEX_NUM_FINGERS] = {};
  double grip_direction_W_[HAPTEX_NUM_FINGERS][2] = {};
  haptex_channels channels_{};
};

using haptex::plugin::bool_param;
using haptex::plugin::number_param;

const haptex_param_decl kParams[] = {
    number_param("normal_force_N", 0.3, 0.0, 5.0, "N", "force each fingertip presses toward the object"),
    number_param("tangential_stiffness_N_m", 300.0, 0.0, 1e5, "N/m",
                 "holds the tip at its start position across the grip direction"),
    number_param("cartesian_damping_N_s_m", 0.5, 0.0, 100.0, "N*s/m", "damping of the tip's linear velocity"),
    number_param("rotational_stiffness_Nm_rad", 0.1, 0.0, 10.0, "N*m/rad", "holds the tip's orientation"),
    number_param("rotational_damping_Nm_s_rad", 0.001, 0.0, 1.0, "N*m*s/rad",
                 "damping of the tip's angular velocity"),
    number_param("joint_damping_Nm_s_rad", 0.0005, 0.0, 1.0, "N*m*s/rad", "viscous damping at every joint"),
    bool_param("gravity_compensation", true, "compensate the finger's own link weights"),
    number_param("force_ramp_s", 0.0, 0.0, 10.0, "s",
                 "ramp the commanded force up from 0 over this time (0: full force at once)"),
};

const haptex_plugin_descriptor kHoldImpedance = haptex::plugin::describe<HoldImpedanceController>(
    "haptex.controller.hold_impedance", "1.0.0",
    "holds the object between the fingertips: Cartesian impedance via J^T + gravity compensation",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kHoldImpedance)
