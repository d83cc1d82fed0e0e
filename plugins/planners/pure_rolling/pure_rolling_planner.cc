// haptex.planner.pure_rolling — phases 2/3 with the fingertip orientation of pure rolling: a round
// tip turns by Δφ (1 + R/r) while its contact goes Δφ around the model (the coin-rotation rule);
// a flat pad's orientation follows the surface. Phase 1 as every planner: pure rolling, as far as
// the workspace allows. See README.md.
#include <haptex/exploration_plan.hpp>
#include <haptex/plugin.hpp>

namespace {
namespace ex = haptex::exploration;

class PureRollingPlanner : public haptex::plugin::Planner {
 public:
  explicit PureRollingPlanner(const haptex::plugin::Params& p)
      : rate_(p.number("rotation_rate_deg_s") * ex::kPlanPi / 180.0), speed_(p.number("contact_speed_m_s")) {}
  void step(const haptex_planner_input& in, haptex_planner_output& out) override {
    out.region = HAPTEX_PLANNER_NO_REGION;
    if (in.phase == HAPTEX_TASK_PHASE1) return ex::plan_phase1(in, rate_, out);
    if (in.moving_finger < 0) return;
    const haptex_finger_state& finger = in.view->fingers[in.moving_finger];
    const double th0 = ex::kin::tip_pose_W(finger).theta_rad;
    const double phi0 = in.start_contact_angle_O_rad + in.object.X_WO.theta_rad;
    const double k = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0
                         ? 1.0 + in.object.radius_m / finger.tip_radius_m
                         : 1.0;
    ex::plan_moving(in, speed_, [&](double, double phi) { return th0 + k * (phi - phi0); }, out);
  }

 private:
  double rate_, speed_;
};

using haptex::plugin::number_param;
const haptex_param_decl kParams[] = {
    number_param("rotation_rate_deg_s", 20.0, 0.1, 360.0, "deg/s", "phase 1: object rotation rate"),
    number_param("contact_speed_m_s", 0.01, 1e-4, 1.0, "m/s", "phases 2/3: speed of the contact over the surface"),
};
const haptex_plugin_descriptor kPlanner = haptex::plugin::describe<PureRollingPlanner>(
    "haptex.planner.pure_rolling", "0.1.0", "fingertip orientation of pure rolling in phases 2 and 3", kParams);
}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kPlanner)
