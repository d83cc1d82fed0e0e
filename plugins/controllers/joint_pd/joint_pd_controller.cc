// haptex.controller.joint_pd — the joint-space baseline of the exploration cycle: the same
// fingertip targets as the impedance controller (exploration_task.hpp tip_target: pure rolling in
// phase 1, the planned contact path in phases 2/3, holders stay), pushed into the object by
// press / k_contact along the pressing direction so that the soft pad carries about the wanted
// normal force, turned into joint targets by exact inverse kinematics (exploration_plan.hpp) and
// tracked by a joint PD with gravity compensation. No force feedback and no grasp matrix: it shows
// what the impedance controller buys.
#include <haptex/exploration_plan.hpp>
#include <haptex/exploration_task.hpp>
#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

namespace kin = haptex::kinematics;
namespace ex = haptex::exploration;

class JointPdController : public haptex::plugin::Controller {
 public:
  explicit JointPdController(const haptex::plugin::Params& p)
      : kp_(p.number("joint_stiffness_Nm_rad")),
        kd_(p.number("joint_damping_Nm_s_rad")),
        k_contact_(p.number("contact_stiffness_N_m")),
        max_step_rad_(p.number("max_target_step_deg") * ex::kPlanPi / 180.0),
        gravity_compensation_(p.boolean("gravity_compensation")) {
    channels_.count = 2;
    channels_.names[0] = "left_ik_margin_deg";
    channels_.names[1] = "right_ik_margin_deg";
  }

  void reset(const haptex_world_view& view) override {
    centre0_ = {view.X_WO.x_m, view.X_WO.y_m};  // only for a plain (task-less) hold
    for (int f = 0; f < 2; ++f) {
      X_WT_hold_[f] = kin::tip_pose_W(view.fingers[f]);
      q_target_[f] = kin::joint_positions_rad(view.fingers[f]);
    }
  }

  void step(const haptex_controller_input& input, haptex_commands& out) override {
    const haptex_world_view& view = *input.view;
    const haptex_task* task = input.task;
    if (task) ex::latch_phase(latch_, *task, view);
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      ex::TipTarget target;
      if (task) {
        target = ex::tip_target(view, *task, latch_, f);
      } else {
        target.X_WT_des = X_WT_hold_[f];
        target.d_in_W = ex::inward_direction(finger, centre0_);
        target.press_N = 0.3;
      }
      // The press comes from two springs in series, the pad's (k_contact) and the joint PD's own
      // stiffness seen at the tip along the pressing direction d (compliance dᵀ J K⁻¹ Jᵀ d with
      // K = kp I, usually the softer one): the target sits press · (1/k_contact + that) deeper.
      const kin::Jacobian3 J = kin::tip_jacobian_W(finger);
      double pd_compliance_m_N = 0.0;
      for (int j = 0; j < 3; ++j) {
        const double jd = J[0][j] * target.d_in_W.x + J[1][j] * target.d_in_W.y;
        pd_compliance_m_N += kp_ > 0 ? jd * jd / kp_ : 0.0;
      }
      const double depth_m = target.press_N * ((k_contact_ > 0 ? 1.0 / k_contact_ : 0.0) + pd_compliance_m_N);
      haptex_pose2 X = target.X_WT_des;
      X.x_m += depth_m * target.d_in_W.x;
      X.y_m += depth_m * target.d_in_W.y;
      const ex::IkSolution ik = ex::solve_tip_pose(finger, X);
      channels_.values[f] = ik.margin_rad * 180.0 / ex::kPlanPi;
      if (ik.margin_rad > -1e8) {
        // out of reach or outside the limits: the nearest joint values inside the limits
        for (int j = 0; j < 3; ++j) {
          const double q = std::clamp(ik.q_rad[j], finger.q_min_rad[j], finger.q_max_rad[j]);
          // limit the target's jump per tick: a new phase's target may be far away
          q_target_[f][j] += std::clamp(q - q_target_[f][j], -max_step_rad_, max_step_rad_);
        }
      }
      const kin::JointVector g = gravity_compensation_
                                     ? kin::gravity_compensation_torques_Nm(finger, view.gravity_W_m_s2)
                                     : kin::JointVector{};
      for (int j = 0; j < 3; ++j)
        out.joint_torque_Nm[f][j] =
            kp_ * (q_target_[f][j] - finger.q_rad[j]) - kd_ * finger.qd_rad_s[j] + g[j];
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  double kp_, kd_, k_contact_, max_step_rad_;
  bool gravity_compensation_;
  ex::PhaseLatch latch_{};
  kin::JointVector q_target_[2]{};
  haptex_vec2 centre0_{};
  haptex_pose2 X_WT_hold_[2] = {};
  haptex_channels channels_{};
};

using haptex::plugin::bool_param;
using haptex::plugin::number_param;

const haptex_param_decl kParams[] = {
    number_param("joint_stiffness_Nm_rad", 0.3, 0.0, 100.0, "N*m/rad", "proportional gain of every joint"),
    number_param("joint_damping_Nm_s_rad", 0.003, 0.0, 10.0, "N*m*s/rad", "derivative gain of every joint"),
    number_param("contact_stiffness_N_m", 1000.0, 1.0, 1e7, "N/m",
                 "the pad stiffness the press depth is computed with (the scene's tip stiffness)"),
    number_param("max_target_step_deg", 0.2, 0.001, 10.0, "deg", "largest change of a joint target per tick"),
    bool_param("gravity_compensation", true, "compensate the finger's own link weights"),
};

const haptex_plugin_descriptor kJointPd = haptex::plugin::describe<JointPdController>(
    "haptex.controller.joint_pd", "0.2.0",
    "exploration baseline: inverse kinematics of the fingertip targets + joint PD (no force feedback)",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kJointPd)
