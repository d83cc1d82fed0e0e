// haptex.controller.explore_impedance — the exploration cycle's impedance controller.
// Phase 1: object impedance — both fingertips follow the pure-rolling targets of the planned
// object rotation (tangentially stiff), squeeze with the internal grasp force along the line to
// the model centre, and share a centre-keeping force (the translational part of G⁺ for two
// opposed contacts is an even split). Phases 2 and 3: fingertip impedance — the moving tip
// follows the target contact point and tip orientation, pressing with the task's normal force;
// the holding tip stays put pressing with the hold force. The start-up ramp blends the Cartesian
// wrench latched at the end of the previous phase into the new one. See README.md.
#include <haptex/exploration_task.hpp>
#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

namespace kin = haptex::kinematics;
namespace ex = haptex::exploration;

class ExploreImpedanceController : public haptex::plugin::Controller {
 public:
  explicit ExploreImpedanceController(const haptex::plugin::Params& p)
      : k_t_(p.number("tangential_stiffness_N_m")),
        d_(p.number("cartesian_damping_N_s_m")),
        k_r_(p.number("rotational_stiffness_Nm_rad")),
        d_r_(p.number("rotational_damping_Nm_s_rad")),
        d_q_(p.number("joint_damping_Nm_s_rad")),
        k_c_(p.number("centre_stiffness_N_m")),
        palm_press_N_(p.number("palm_press_N")),
        max_tangential_N_(p.number("max_tangential_force_N")),
        gravity_compensation_(p.boolean("gravity_compensation")),
        hold_stiffness_scale_(p.number("hold_stiffness_scale")) {
    channels_.count = 4;
    channels_.names[0] = "left_press_N";
    channels_.names[1] = "right_press_N";
    channels_.names[2] = "left_target_error_m";
    channels_.names[3] = "right_target_error_m";
  }

  void reset(const haptex_world_view& view) override {
    centre0_ = {view.X_WO.x_m, view.X_WO.y_m};  // only for a plain (task-less) hold
    for (int f = 0; f < 2; ++f) X_WT_hold_[f] = kin::tip_pose_W(view.fingers[f]);
  }

  void step(const haptex_controller_input& input, haptex_commands& out) override {
    const haptex_world_view& view = *input.view;
    const haptex_task* task = input.task;
    if (task && ex::latch_phase(latch_, *task, view)) {
      for (int f = 0; f < 2; ++f)
        for (int i = 0; i < 3; ++i) latched_[f][i] = last_[f][i];
    }
    const double w_ramp = task ? std::clamp(task->ramp_weight, 0.0, 1.0) : 1.0;
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      const haptex_pose2 X_WT = kin::tip_pose_W(finger);
      const kin::Jacobian3 J = kin::tip_jacobian_W(finger);
      double V[3] = {0, 0, 0};
      for (int r = 0; r < 3; ++r)
        for (int j = 0; j < 3; ++j) V[r] += J[r][j] * finger.qd_rad_s[j];

      ex::TipTarget target;
      if (task) {
        target = ex::tip_target(view, *task, latch_, f);
      } else {
        target.X_WT_des = X_WT_hold_[f];
        target.d_in_W = ex::inward_direction(finger, centre0_);
        target.press_N = 0.3;
      }
      const double nx = target.d_in_W.x, ny = target.d_in_W.y;
      const double tx = -ny, ty = nx;
      const double ex_m = target.X_WT_des.x_m - X_WT.x_m, ey_m = target.X_WT_des.y_m - X_WT.y_m;
      // tangential stiffness only: the normal direction is force-controlled
      // a holding tip is stiffer: it must keep the object from rolling under the moving finger
      const bool holding = task && task->phase != HAPTEX_TASK_PHASE1 && task->finger_holds[f];
      double ft = (holding ? hold_stiffness_scale_ : 1.0) * k_t_ * (ex_m * tx + ey_m * ty);
      ft = std::clamp(ft, -max_tangential_N_, max_tangential_N_);
      double fx = target.press_N * nx + ft * tx - d_ * V[0];
      double fy = target.press_N * ny + ft * ty - d_ * V[1];
      if (task && task->phase == HAPTEX_TASK_PHASE1) {
        // keep the object centre where the phase began (each finger half of the correction)
        fx += 0.5 * k_c_ * (task->X_WO_target.x_m - task->object.X_WO.x_m);
        fy += 0.5 * k_c_ * (task->X_WO_target.y_m - task->object.X_WO.y_m);
        if (task->palm_contact) fy -= 0.5 * palm_press_N_;
      }
      if (task && task->phase != HAPTEX_TASK_PHASE1 && task->finger_holds[f] && task->palm_holds)
        fy -= palm_press_N_;  // hold the object down onto the palm
      const double mz = k_r_ * ex::wrap_pi(target.X_WT_des.theta_rad - X_WT.theta_rad) - d_r_ * V[2];

      const double w_new[3] = {fx, fy, mz};
      double w[3];
      for (int i = 0; i < 3; ++i) {
        w[i] = (1.0 - w_ramp) * latched_[f][i] + w_ramp * w_new[i];
        last_[f][i] = w[i];
      }
      const kin::JointVector tau = kin::joint_torques_for_wrench_Nm(J, w[0], w[1], w[2]);
      const kin::JointVector g = gravity_compensation_
                                     ? kin::gravity_compensation_torques_Nm(finger, view.gravity_W_m_s2)
                                     : kin::JointVector{};
      for (int j = 0; j < 3; ++j)
        out.joint_torque_Nm[f][j] = tau[j] + g[j] - d_q_ * finger.qd_rad_s[j];
      channels_.values[f] = target.press_N;
      channels_.values[2 + f] = std::hypot(ex_m, ey_m);
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  double k_t_, d_, k_r_, d_r_, d_q_, k_c_, palm_press_N_, max_tangential_N_;
  bool gravity_compensation_;
  double hold_stiffness_scale_;
  ex::PhaseLatch latch_{};
  double latched_[2][3] = {};
  double last_[2][3] = {};
  haptex_vec2 centre0_{};
  haptex_pose2 X_WT_hold_[2] = {};
  haptex_channels channels_{};
};

using haptex::plugin::bool_param;
using haptex::plugin::number_param;

const haptex_param_decl kParams[] = {
    number_param("tangential_stiffness_N_m", 200.0, 0.0, 1e5, "N/m",
                 "pulls the tip along the surface toward its target (normal direction is force-controlled)"),
    number_param("cartesian_damping_N_s_m", 0.5, 0.0, 100.0, "N*s/m", "damping of the tip's linear velocity"),
    number_param("rotational_stiffness_Nm_rad", 0.05, 0.0, 10.0, "N*m/rad", "pulls the tip angle to its target"),
    number_param("rotational_damping_Nm_s_rad", 0.001, 0.0, 1.0, "N*m*s/rad", "damping of the tip's angular velocity"),
    number_param("joint_damping_Nm_s_rad", 0.0005, 0.0, 1.0, "N*m*s/rad", "viscous damping at every joint"),
    number_param("centre_stiffness_N_m", 200.0, 0.0, 1e4, "N/m",
                 "phase 1: keeps the model centre at the phase's start position"),
    number_param("palm_press_N", 0.2, 0.0, 5.0, "N", "extra push of the holding finger(s) toward the palm"),
    number_param("max_tangential_force_N", 0.5, 0.0, 10.0, "N", "saturation of the tangential stiffness force"),
    bool_param("gravity_compensation", true, "compensate the finger's own link weights"),
    number_param("hold_stiffness_scale", 3.0, 0.0, 100.0, "",
                 "phases 2/3: the holding tip's tangential stiffness as a multiple of tangential_stiffness_N_m"),
};

const haptex_plugin_descriptor kExploreImpedance = haptex::plugin::describe<ExploreImpedanceController>(
    "haptex.controller.explore_impedance", "0.1.0",
    "exploration cycle: object impedance in phase 1, fingertip impedance in phases 2 and 3", kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kExploreImpedance)
