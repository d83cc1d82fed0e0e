// haptex.planner.constant_orientation — phases 2/3 keep the fingertip orientation constant (the
// sliding extreme of §3.2: a round tip slides over the surface without turning). Phase 1 as every
// planner: pure rolling, as far as the workspace allows. See README.md.
#include <haptex/exploration_plan.hpp>
#include <haptex/plugin.hpp>

namespace {
namespace ex = haptex::exploration;

class ConstantOrientationPlanner : public haptex::plugin::Planner {
 public:
  explicit ConstantOrientationPlanner(const haptex::plugin::Params& p)
      : rate_(p.number("rotation_rate_deg_s") * ex::kPlanPi / 180.0), speed_(p.number("contact_speed_m_s")) {}
  void step(const haptex_planner_input& in, haptex_planner_output& out) override {
    out.region = HAPTEX_PLANNER_NO_REGION;
    if (in.phase == HAPTEX_TASK_PHASE1) return ex::plan_phase1(in, rate_, out);
    if (in.moving_finger < 0) return;
    const double th0 = ex::kin::tip_pose_W(in.view->fingers[in.moving_finger]).theta_rad;
    ex::plan_moving(in, speed_, [&](double, double) { return th0; }, out);
  }

 private:
  double rate_, speed_;
};

using haptex::plugin::number_param;
const haptex_param_decl kParams[] = {
    number_param("rotation_rate_deg_s", 20.0, 0.1, 360.0, "deg/s", "phase 1: object rotation rate"),
    number_param("contact_speed_m_s", 0.01, 1e-4, 1.0, "m/s", "phases 2/3: speed of the contact over the surface"),
};
const haptex_plugin_descriptor kPlanner = haptex::plugin::describe<ConstantOrientationPlanner>(
    "haptex.planner.constant_orientation", "0.1.0", "constant fingertip orientation in phases 2 and 3", kParams);
}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kPlanner)
