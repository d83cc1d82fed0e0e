// haptex.planner.heuristic — the paper's fingertip-orientation heuristic (§3.2): each finger's
// Cartesian workspace is split into four regions (quadrants about the tip position at mid joint
// range), each with a "preferred" fingertip orientation, the one that maximises the local
// configuration space (the largest workspace margin over tip angles at the region's centre). The
// predicted final contact position picks the region; the orientation is interpolated from its
// start value to the region's preferred one (kept where the pad can still touch the surface).
// Phase 1 as every planner: pure rolling, as far as the workspace allows. See README.md.
#include <haptex/exploration_plan.hpp>
#include <haptex/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {
namespace ex = haptex::exploration;
namespace kin = haptex::kinematics;

class HeuristicPlanner : public haptex::plugin::Planner {
 public:
  explicit HeuristicPlanner(const haptex::plugin::Params& p)
      : rate_(p.number("rotation_rate_deg_s") * ex::kPlanPi / 180.0),
        speed_(p.number("contact_speed_m_s")),
        pad_use_(p.number("pad_use")) {}

  void step(const haptex_planner_input& in, haptex_planner_output& out) override {
    out.region = HAPTEX_PLANNER_NO_REGION;
    if (in.phase == HAPTEX_TASK_PHASE1) return ex::plan_phase1(in, rate_, out);
    if (in.moving_finger < 0) return;
    const haptex_finger_state& finger = in.view->fingers[in.moving_finger];
    const double th0 = kin::tip_pose_W(finger).theta_rad;
    const haptex_vec2 c{in.object.X_WO.x_m, in.object.X_WO.y_m};
    const double R = in.object.radius_m;
    // predicted final contact position -> region -> preferred orientation
    const double phi_goal = in.goal_contact_angle_O_rad + in.object.X_WO.theta_rad;
    const haptex_vec2 p_goal{c.x + R * std::cos(phi_goal), c.y + R * std::sin(phi_goal)};
    kin::JointVector q_mid{};
    for (int j = 0; j < 3; ++j) q_mid[j] = 0.5 * (finger.q_min_rad[j] + finger.q_max_rad[j]);
    const haptex_pose2 X_mid = kin::tip_pose_W(finger, q_mid);
    const int region = (p_goal.x >= X_mid.x_m ? 1 : 0) + (p_goal.y >= X_mid.y_m ? 2 : 0);
    const double reach = finger.link_length_m[0] + finger.link_length_m[1] + finger.link_length_m[2];
    const haptex_vec2 centre{X_mid.x_m + ((region & 1) ? 0.25 : -0.25) * reach,
                             X_mid.y_m + ((region & 2) ? 0.25 : -0.25) * reach};
    double preferred = th0, best_margin = -1e9;
    for (int i = 0; i < 72; ++i) {
      const double th = -ex::kPlanPi + i * (2 * ex::kPlanPi / 72);
      const ex::IkSolution ik = ex::solve_tip_pose(finger, {centre.x, centre.y, th});
      if (ik.margin_rad > best_margin) {
        best_margin = ik.margin_rad;
        preferred = th;
      }
    }
    // a round pad touches only within its arc: keep the final angle where the contact stays on it
    double th_final = preferred;
    if (finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0) {
      const double edge = std::asin(std::min(1.0, finger.tip_half_width_m / finger.tip_radius_m));
      const double facing = phi_goal + ex::kPlanPi;  // tip angle with the contact at the pad centre
      const double off = std::remainder(preferred - facing, 2 * ex::kPlanPi);
      th_final = facing + std::clamp(off, -pad_use_ * edge, pad_use_ * edge);
    }
    const double dth = std::remainder(th_final - th0, 2 * ex::kPlanPi);
    ex::plan_moving(in, speed_, [&](double s, double) { return th0 + s * dth; }, out);
    out.region = region;
  }

 private:
  double rate_, speed_, pad_use_;
};

using haptex::plugin::number_param;
const haptex_param_decl kParams[] = {
    number_param("rotation_rate_deg_s", 20.0, 0.1, 360.0, "deg/s", "phase 1: object rotation rate"),
    number_param("contact_speed_m_s", 0.01, 1e-4, 1.0, "m/s", "phases 2/3: speed of the contact over the surface"),
    number_param("pad_use", 0.6, 0.0, 1.0, "",
                 "fraction of a round pad's half arc the final contact may sit off its centre"),
};
const haptex_plugin_descriptor kPlanner = haptex::plugin::describe<HeuristicPlanner>(
    "haptex.planner.heuristic", "0.1.0",
    "the paper's four-region fingertip-orientation heuristic (phases 2/3); phase 1 pure rolling", kParams);
}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kPlanner)
