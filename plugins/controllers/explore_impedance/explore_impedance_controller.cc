// haptex.controller.explore_impedance — the exploration cycle's impedance controller.
//
// Phase 1, object impedance: a spring-damper on the estimated object pose toward the task's
// target pose (plus the object's weight) gives the object wrench to apply; the grasp matrix of
// the two sensed contacts turns it into contact forces (its minimum-norm solution), and the
// internal squeeze along the line between the contacts is raised until both forces sit inside a
// fraction of the friction cone (exploration_task.hpp distribute_two_contact_wrench). Each
// fingertip applies its contact force through Jᵀ at the contact point and keeps its orientation
// (pure rolling, as the phase is planned). Without palm contact the target lifts the object a
// little off the palm, so the palm's friction does not fight the rotation.
// Phases 2 and 3, fingertip impedance: the moving tip follows the target contact point and tip
// orientation (tangentially stiff), pressing with the task's normal force; the holding tip holds
// its phase-start pose stiffly, pressing with the hold force toward the model centre.
// The start-up ramp blends the Cartesian wrench latched at the end of the previous phase into the
// new one, so mode changes do not jolt the sensors. See README.md.
#include <haptex/exploration_task.hpp>
#include <haptex/finger_kinematics.hpp>
#include <haptex/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace {

namespace kin = haptex::kinematics;
namespace ex = haptex::exploration;

// A pad whose contacts' normals differ by more than this touches a feature beside its contact.
constexpr double kFeatureSpread_rad = 15.0 * 3.14159265358979323846 / 180.0;
// A hop that has not carried the tip hop_length_m along its path by then gives up.
constexpr double kMaxHop_s = 2.0;

class ExploreImpedanceController : public haptex::plugin::Controller {
 public:
  explicit ExploreImpedanceController(const haptex::plugin::Params& p)
      : k_t_(p.number("tangential_stiffness_N_m")),
        k_hold_(p.number("hold_stiffness_N_m")),
        d_(p.number("cartesian_damping_N_s_m")),
        k_r_(p.number("rotational_stiffness_Nm_rad")),
        d_r_(p.number("rotational_damping_Nm_s_rad")),
        d_q_(p.number("joint_damping_Nm_s_rad")),
        k_o_(p.number("object_stiffness_N_m")),
        d_o_(p.number("object_damping_N_s_m")),
        k_otheta_(p.number("object_rotational_stiffness_Nm_rad")),
        d_otheta_(p.number("object_rotational_damping_Nm_s_rad")),
        max_object_torque_Nm_(p.number("max_object_torque_Nm")),
        lift_m_(p.number("lift_m")),
        mu_(p.number("assumed_friction")),
        cone_use_(p.number("friction_cone_use")),
        max_squeeze_N_(p.number("max_squeeze_N")),
        palm_press_N_(p.number("palm_press_N")),
        max_hold_spring_N_(p.number("max_hold_spring_force_N")),
        max_tangential_N_(p.number("max_tangential_force_N")),
        hop_height_m_(p.number("hop_height_m")),
        hop_length_m_(p.number("hop_length_m")),
        blocked_time_s_(p.number("blocked_time_s")),
        gravity_compensation_(p.boolean("gravity_compensation")) {
    channels_.count = 8;
    channels_.names[0] = "left_press_N";
    channels_.names[1] = "right_press_N";
    channels_.names[2] = "left_target_error_m";
    channels_.names[3] = "right_target_error_m";
    channels_.names[4] = "squeeze_N";
    channels_.names[5] = "object_torque_Nm";
    channels_.names[6] = "left_hop";   // 1 while the moving tip hops over a feature
    channels_.names[7] = "right_hop";
  }

  void reset(const haptex_world_view& view) override {
    centre0_ = {view.X_WO.x_m, view.X_WO.y_m};  // only for a plain (task-less) hold
    for (int f = 0; f < 2; ++f) X_WT_hold_[f] = kin::tip_pose_W(view.fingers[f]);
  }

  void step(const haptex_controller_input& input, haptex_commands& out) override {
    const haptex_world_view& view = *input.view;
    const haptex_task* task = input.task;
    if (task && ex::latch_phase(latch_, *task, view)) {
      for (int f = 0; f < 2; ++f) {
        for (int i = 0; i < 3; ++i) latched_[f][i] = last_[f][i];
        hop_[f] = Hop{};
      }
    }
    h_s_ = last_time_s_ >= 0 && view.time_s > last_time_s_ ? view.time_s - last_time_s_ : 0.0;
    last_time_s_ = view.time_s;
    const double w_ramp = task ? std::clamp(task->ramp_weight, 0.0, 1.0) : 1.0;
    double wrench[2][3] = {};
    if (task && task->phase == HAPTEX_TASK_PHASE1)
      phase1_wrenches(view, *task, wrench);
    else
      fingertip_wrenches(view, task, wrench);

    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      const kin::Jacobian3 J = kin::tip_jacobian_W(finger);
      double w[3];
      for (int i = 0; i < 3; ++i) {
        w[i] = (1.0 - w_ramp) * latched_[f][i] + w_ramp * wrench[f][i];
        last_[f][i] = w[i];
      }
      const kin::JointVector tau = kin::joint_torques_for_wrench_Nm(J, w[0], w[1], w[2]);
      const kin::JointVector g = gravity_compensation_
                                     ? kin::gravity_compensation_torques_Nm(finger, view.gravity_W_m_s2)
                                     : kin::JointVector{};
      for (int j = 0; j < 3; ++j) out.joint_torque_Nm[f][j] = tau[j] + g[j] - d_q_ * finger.qd_rad_s[j];
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  // Tip twist (vx, vy, ωz) from the joint rates.
  static void tip_twist(const haptex_finger_state& finger, double V[3]) {
    const kin::Jacobian3 J = kin::tip_jacobian_W(finger);
    for (int r = 0; r < 3; ++r) {
      V[r] = 0;
      for (int j = 0; j < 3; ++j) V[r] += J[r][j] * finger.qd_rad_s[j];
    }
  }

  // Phase 1: object impedance through the grasp matrix of the two sensed contacts.
  void phase1_wrenches(const haptex_world_view& view, const haptex_task& task, double wrench[2][3]) {
    const haptex_object_estimate& o = task.object;
    const haptex_vec2 c{o.X_WO.x_m, o.X_WO.y_m};
    haptex_vec2 c_target{task.X_WO_target.x_m, task.X_WO_target.y_m};
    if (!task.palm_contact) c_target.y += lift_m_;  // off the palm: its friction would brake the turn
    ex::PlanarWrench w_O;
    // Before the first phase starts (index 0) the grasp is being made: squeeze only.
    const bool acquiring = task.phase_index == 0;
    w_O.f_W_N.x = k_o_ * (c_target.x - c.x) + d_o_ * (task.V_WO_target.vx_m_s - o.V_WO.vx_m_s);
    w_O.f_W_N.y = k_o_ * (c_target.y - c.y) + d_o_ * (task.V_WO_target.vy_m_s - o.V_WO.vy_m_s);
    if (acquiring) w_O.f_W_N = {0.0, 0.0};
    if (o.mass_kg > 0 && !acquiring) {  // carry the object's weight
      w_O.f_W_N.x -= o.mass_kg * view.gravity_W_m_s2.x;
      w_O.f_W_N.y -= o.mass_kg * view.gravity_W_m_s2.y;
    }
    if (task.palm_contact) w_O.f_W_N.y -= palm_press_N_;  // keep it on the palm
    // the object's turn since the phase began, from the fingertips' own motion under the rolling
    // the phase is planned with (exact finger kinematics; no integration of noisy rates)
    double V_tip[2][3];
    for (int f = 0; f < 2; ++f) tip_twist(view.fingers[f], V_tip[f]);
    ex::RollingTurn turn = ex::rolling_turn_since_latch(view, latch_, task, V_tip);
    // a model whose orientation the contacts show (a box): its measured turn, not the rolling one
    // (a flat face does not roll on a flat pad)
    const bool measured = o.orientation_measured != 0;
    if (measured) {
      turn.dtheta_rad = ex::wrap_pi(o.X_WO.theta_rad - latch_.theta_O0_rad);
      turn.omega_rad_s = o.V_WO.omega_rad_s;
    }
    const double dtheta_target = task.X_WO_target.theta_rad - latch_.theta_O0_rad;
    w_O.tau_Nm = k_otheta_ * (dtheta_target - turn.dtheta_rad) +
                 d_otheta_ * (task.V_WO_target.omega_rad_s - turn.omega_rad_s);
    w_O.tau_Nm = acquiring ? 0.0 : std::clamp(w_O.tau_Nm, -max_object_torque_Nm_, max_object_torque_Nm_);

    haptex_vec2 p[2], n_in[2];
    for (int f = 0; f < 2; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      if (task.tip_in_contact[f]) {
        p[f] = task.p_WC_tip[f];
        n_in[f] = {-task.n_C_W_tip[f].x, -task.n_C_W_tip[f].y};
      } else {  // not touching: aim from where the tip is toward the model centre
        n_in[f] = ex::inward_direction(finger, c);
        p[f] = {c.x - o.radius_m * n_in[f].x, c.y - o.radius_m * n_in[f].y};
      }
    }
    // A box on the palm turns about the corner it stands on: the palm holds that corner (its
    // reaction has no moment about it), so the fingers apply only the torque about the corner,
    // against gravity's, and a push that keeps the corner loaded; no centre impedance (the corner
    // fixes where the centre goes).
    haptex_vec2 reference = c;
    if (task.palm_pivot_valid && task.palm_contact && !acquiring) {
      reference = task.p_W_palm_pivot;
      const double gx = view.gravity_W_m_s2.x, gy = view.gravity_W_m_s2.y;
      const double rx = c.x - reference.x, ry = c.y - reference.y;
      const double tau_gravity = o.mass_kg * (rx * gy - ry * gx);
      w_O.f_W_N = {0.0, -palm_press_N_};
      w_O.tau_Nm -= tau_gravity;
    }
    const ex::TwoContactForces forces = ex::distribute_two_contact_wrench(
        reference, w_O, p, n_in, task.internal_force_N, cone_use_ * mu_, max_squeeze_N_);
    channels_.values[4] = forces.squeeze_N;
    channels_.values[5] = w_O.tau_Nm;

    for (int f = 0; f < 2; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      const haptex_pose2 X_WT = kin::tip_pose_W(finger);
      double V[3];
      tip_twist(finger, V);
      // Friction answers a tangential command at once, the soft pad's normal force only as the
      // finger closes in: keep the tangential part inside the cone of the normal force measured
      // now, so a squeeze that is still building up does not make the tip slip.
      haptex_vec2 f_C = forces.f_W_N[f];
      {
        const double nx = n_in[f].x, ny = n_in[f].y, tx = -ny, ty = nx;
        const double fn = f_C.x * nx + f_C.y * ny;
        const double ft_max = cone_use_ * mu_ * ex::measured_tip_normal_N(view, f);
        const double ft = std::clamp(f_C.x * tx + f_C.y * ty, -ft_max, ft_max);
        f_C = {fn * nx + ft * tx, fn * ny + ft * ty};
      }
      // the contact force acts at p, the Jacobian is the tip's: add its moment about the tip point
      const double m_contact = (p[f].x - X_WT.x_m) * f_C.y - (p[f].y - X_WT.y_m) * f_C.x;
      // pure rolling as planned: the tip keeps the orientation it had when the phase began; on a
      // model with measured orientation (a box) the tips turn with the faces they touch instead (a
      // flat pad cannot roll on a face, and a round one would roll off its arc)
      const double follow_rad = measured ? turn.dtheta_rad : 0.0;
      const double m_orient = k_r_ * ex::wrap_pi(latch_.X_WT0[f].theta_rad + follow_rad - X_WT.theta_rad) - d_r_ * V[2];
      wrench[f][0] = f_C.x;
      wrench[f][1] = f_C.y;
      wrench[f][2] = m_contact + m_orient;
      channels_.values[f] = f_C.x * n_in[f].x + f_C.y * n_in[f].y;
      channels_.values[2 + f] = std::hypot(c_target.x - c.x, c_target.y - c.y);
    }
  }

  // Phases 2/3 (and plain holds): the moving tip follows its target, the holding tip holds.
  void fingertip_wrenches(const haptex_world_view& view, const haptex_task* task, double wrench[2][3]) {
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const haptex_finger_state& finger = view.fingers[f];
      const haptex_pose2 X_WT = kin::tip_pose_W(finger);
      double V[3];
      tip_twist(finger, V);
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
      const bool holding = task && task->phase != HAPTEX_TASK_PHASE1 && task->finger_holds[f];
      if (holding && task->palm_holds) {
        // The object comes down onto the palm (phase 1 may have lifted it), over the start-up:
        // both fingers' targets go down with the model centre's target (the runner puts it at
        // the resting height): the object translates down without turning
        const double sink = std::max(0.0, latch_.c0_W.y - task->X_WO_target.y_m) * std::clamp(task->ramp_weight, 0.0, 1.0);
        target.X_WT_des.y_m -= sink;
      }
      const double ex_m = target.X_WT_des.x_m - X_WT.x_m, ey_m = target.X_WT_des.y_m - X_WT.y_m;
      double fx, fy;
      if (holding) {
        // The holding tip presses with the hold force along the holder–palm grasp's internal
        // force direction: the chord from the holding contact to the palm contact, inside both
        // friction cones when that grasp is stable, so it presses the object onto the palm
        // without turning it (toward the model centre when the palm does not hold); its part
        // across the object's normal balances most of the moving finger's push.
        double px = nx, py = ny;
        double perp_N = 0.0;  // across the chord, for a box standing on a corner (below)
        if (task->palm_holds && task->tip_in_contact[f]) {
          // the palm's support: below the model centre, or the corner a box stands on
          const bool corner = task->palm_pivot_valid && task->palm_pivot_tilted;
          const haptex_vec2 support = corner ? task->p_W_palm_pivot
                                             : haptex_vec2{task->object.X_WO.x_m, view.palm_top_y_m};
          const double cx = support.x - task->p_WC_tip[f].x;
          const double cy = support.y - task->p_WC_tip[f].y;
          const double d = std::hypot(cx, cy);
          if (d > 1e-6) {
            px = cx / d;
            py = cy / d;
            // A box on its corner falls back onto its face unless the holder balances gravity's
            // moment about that corner (a push along the chord has none): the force across the
            // chord that does, tau_g / |chord| along z x chord.
            // The moving finger's push (measured at its pad) turns it about that corner too.
            if (corner) {
              const double rx = task->object.X_WO.x_m - support.x, ry = task->object.X_WO.y_m - support.y;
              const double tau_gravity =
                  task->object.mass_kg * (rx * view.gravity_W_m_s2.y - ry * view.gravity_W_m_s2.x);
              const double tau_push = task->moving_finger >= 0 ? pad_moment_about(view, task->moving_finger, support) : 0.0;
              perp_N = (tau_gravity + tau_push) / d;
            }
          }
        }
        // Along the surface normal the tip is force-controlled (it follows the object when the
        // moving finger pushes it about); along the surface tangent it is a stiff spring at its
        // phase-start pose, taking the moving finger's drag as friction.
        const double spring = std::clamp(k_hold_ * (ex_m * tx + ey_m * ty), -max_hold_spring_N_, max_hold_spring_N_);
        fx = target.press_N * px - perp_N * py + spring * tx - d_ * V[0];
        fy = target.press_N * py + perp_N * px + spring * ty - d_ * V[1];
      } else {
        // tangential stiffness only: the normal direction is force-controlled
        const double e_t = ex_m * tx + ey_m * ty;
        const double ft = std::clamp(k_t_ * e_t, -max_tangential_N_, max_tangential_N_);
        double press = target.press_N;
        if (task && task->phase != HAPTEX_TASK_PHASE1 && task->moving_finger == f && hop_height_m_ > 0)
          press = feature_crossing_press(view, f, X_WT, V, target, e_t, tx, ty);
        fx = press * nx + ft * tx - d_ * V[0];
        fy = press * ny + ft * ty - d_ * V[1];
      }
      const double mz = k_r_ * ex::wrap_pi(target.X_WT_des.theta_rad - X_WT.theta_rad) - d_r_ * V[2];
      wrench[f][0] = fx;
      wrench[f][1] = fy;
      wrench[f][2] = mz;
      channels_.values[f] = target.press_N;
      channels_.values[2 + f] = std::hypot(ex_m, ey_m);
    }
    channels_.values[4] = 0.0;
    channels_.values[5] = 0.0;
    for (int f = 0; f < 2; ++f) channels_.values[6 + f] = hop_[f].active ? 1.0 : 0.0;
  }

  // Moment about `point` (N m, +z) of the forces finger f's pad applies to the object now.
  static double pad_moment_about(const haptex_world_view& view, int f, haptex_vec2 point) {
    double tau = 0.0;
    for (int i = 0; i < view.num_contacts; ++i) {
      const haptex_contact& c = view.contacts[i];
      if (!ex::is_pad_contact(c, f)) continue;
      const bool object_is_a = c.body_a.kind == HAPTEX_BODY_OBJECT;
      const double sign = object_is_a ? 1.0 : -1.0;  // n_W points from b into a
      const double nx = c.n_W.x, ny = c.n_W.y, tx = -ny, ty = nx;
      const double fx = sign * (c.normal_force_N * nx + c.tangential_force_N * tx);
      const double fy = sign * (c.normal_force_N * ny + c.tangential_force_N * ty);
      const haptex_vec2 p = object_is_a ? c.p_W_on_a : c.p_W_on_b;
      tau += (p.x - point.x) * fy - (p.y - point.y) * fx;
    }
    return tau;
  }

  // Feature crossing. A fingertip pressed along the model's normal cannot slide over a ridge
  // whose flank is steeper than 90° minus the friction angle (the flank's friction cone holds
  // the push: a 3 mm × 4 mm ridge at μ = 0.8 jams it), and pushing harder only drags the
  // object round. So, when the moving tip is blocked — its tangential spring saturated while it
  // makes no progress for blocked_time_s — it hops: the normal direction becomes a spring to
  // hop_height_m off the surface where it was blocked, until the tip has gone hop_length_m
  // further along its path; then it presses down again with the normal force.
  struct Hop {
    double blocked_s = 0.0;
    bool active = false;
    double elapsed_s = 0.0;
    haptex_vec2 p_W_start{};   // tip position where the hop began
    double direction = 1.0;    // along t = (−n_y, n_x): the way the path goes
  };
  double feature_crossing_press(const haptex_world_view& view, int f, const haptex_pose2& X_WT, const double V[3],
                                const ex::TipTarget& target, double e_t, double tx, double ty) {
    Hop& hop = hop_[f];
    const double nx = target.d_in_W.x, ny = target.d_in_W.y;
    if (!hop.active) {
      const double v_t = V[0] * tx + V[1] * ty;
      const bool saturated = std::abs(k_t_ * e_t) >= 0.95 * max_tangential_N_;
      const bool stalled = std::abs(v_t) < 1e-3 && ex::measured_tip_normal_N(view, f) > 0.0;
      // the pad touches the object in two places whose normals differ (a feature beside the
      // contact, as a tactile array sees it): pushing on would push the feature
      const bool on_feature = ex::pad_contact_normal_spread_rad(view, f) > kFeatureSpread_rad;
      hop.blocked_s = (saturated && stalled) || on_feature ? hop.blocked_s + h_s_ : 0.0;
      if (hop.blocked_s < blocked_time_s_) return target.press_N;
      hop.active = true;
      hop.elapsed_s = 0.0;
      hop.p_W_start = {X_WT.x_m, X_WT.y_m};
      hop.direction = e_t >= 0 ? 1.0 : -1.0;
    }
    hop.elapsed_s += h_s_;
    const double dx = X_WT.x_m - hop.p_W_start.x, dy = X_WT.y_m - hop.p_W_start.y;
    const double along = hop.direction * (dx * tx + dy * ty);
    if (along >= hop_length_m_ || hop.elapsed_s > kMaxHop_s) {  // over it (or it never got there)
      hop = Hop{};
      return target.press_N;
    }
    const double outward_m = -(dx * nx + dy * ny);
    // spring toward hop_height_m outward (a negative press pulls the tip off the surface)
    return std::clamp(k_t_ * (outward_m - hop_height_m_), -1.0, target.press_N);
  }

  double k_t_, k_hold_, d_, k_r_, d_r_, d_q_;
  double k_o_, d_o_, k_otheta_, d_otheta_, max_object_torque_Nm_, lift_m_;
  double mu_, cone_use_, max_squeeze_N_, palm_press_N_, max_hold_spring_N_, max_tangential_N_;
  double hop_height_m_, hop_length_m_, blocked_time_s_;
  bool gravity_compensation_;
  Hop hop_[2] = {};
  double h_s_ = 0.0, last_time_s_ = -1.0;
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
    number_param("tangential_stiffness_N_m", 300.0, 0.0, 1e5, "N/m",
                 "phases 2/3: pulls the moving tip along the surface toward its target (the normal "
                 "direction is force-controlled)"),
    number_param("hold_stiffness_N_m", 1000.0, 0.0, 1e5, "N/m",
                 "phases 2/3: keeps the holding tip where the phase found it (tangentially)"),
    number_param("cartesian_damping_N_s_m", 0.5, 0.0, 100.0, "N*s/m", "damping of the tip's linear velocity"),
    number_param("rotational_stiffness_Nm_rad", 0.05, 0.0, 10.0, "N*m/rad", "pulls the tip angle to its target"),
    number_param("rotational_damping_Nm_s_rad", 0.001, 0.0, 1.0, "N*m*s/rad", "damping of the tip's angular velocity"),
    number_param("joint_damping_Nm_s_rad", 0.0005, 0.0, 1.0, "N*m*s/rad", "viscous damping at every joint"),
    number_param("object_stiffness_N_m", 300.0, 0.0, 1e4, "N/m",
                 "phase 1: object impedance, pulls the estimated centre to its target"),
    number_param("object_damping_N_s_m", 1.0, 0.0, 100.0, "N*s/m", "phase 1: damping of the estimated centre velocity"),
    number_param("object_rotational_stiffness_Nm_rad", 0.08, 0.0, 10.0, "N*m/rad",
                 "phase 1: object impedance, turns the estimated orientation toward its target"),
    number_param("object_rotational_damping_Nm_s_rad", 0.002, 0.0, 1.0, "N*m*s/rad",
                 "phase 1: damping of the estimated object rotation rate"),
    number_param("max_object_torque_Nm", 0.02, 0.0, 1.0, "N*m", "phase 1: saturation of the object torque"),
    number_param("lift_m", 0.0015, 0.0, 0.02, "m",
                 "phase 1 without palm contact: how far the grasp lifts the object off the palm"),
    number_param("assumed_friction", 1.0, 0.0, 10.0, "", "fingertip friction coefficient the force distribution assumes"),
    number_param("friction_cone_use", 0.6, 0.05, 1.0, "",
                 "phase 1: contact forces are kept within this fraction of the friction cone"),
    number_param("max_squeeze_N", 3.0, 0.0, 20.0, "N", "phase 1: upper bound of the internal grasp force"),
    number_param("palm_press_N", 0.2, 0.0, 5.0, "N", "phase 1 with palm contact: push of the grasp onto the palm"),
    number_param("max_hold_spring_force_N", 2.0, 0.0, 20.0, "N",
                 "phases 2/3: saturation of the holding tip's position spring"),
    number_param("max_tangential_force_N", 0.5, 0.0, 10.0, "N", "saturation of the tangential stiffness force"),
    number_param("hop_height_m", 0.004, 0.0, 0.02, "m",
                 "phases 2/3: a blocked moving tip lifts this far off the surface to cross the feature "
                 "(0: never)"),
    number_param("hop_length_m", 0.006, 0.0, 0.05, "m", "phases 2/3: how far along its path a hop carries the tip"),
    number_param("blocked_time_s", 0.1, 0.0, 10.0, "s",
                 "phases 2/3: the moving tip counts as blocked after this long saturated and stalled"),
    bool_param("gravity_compensation", true, "compensate the finger's own link weights"),
};

const haptex_plugin_descriptor kExploreImpedance = haptex::plugin::describe<ExploreImpedanceController>(
    "haptex.controller.explore_impedance", "0.3.0",
    "exploration cycle: object impedance through the grasp matrix in phase 1, fingertip impedance in "
    "phases 2 and 3",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kExploreImpedance)
