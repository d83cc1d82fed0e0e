// Inverse kinematics and workspace sampling of a planar 3-link finger.
#include "kinematics/kinematics.h"

#include "core/scene.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace haptex {

namespace kin = haptex::kinematics;

namespace {

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * kPi);  // [−π, π]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

kin::JointVector clamp_to_limits(const haptex_finger_state& f, kin::JointVector q) {
  for (int j = 0; j < kin::kJoints; ++j) q[j] = std::clamp(q[j], f.q_min_rad[j], f.q_max_rad[j]);
  return q;
}

struct Residual {
  Eigen::Vector3d e;        // weighted: (dx, dy, w · dtheta), dtheta = 0 when the angle is free
  double position_m = 0.0;
  double angle_rad = 0.0;
  double cost() const { return e.squaredNorm(); }
};

}  // namespace

TipIkResult solve_tip_ik(const haptex_finger_state& finger, const haptex_pose2& X_WT_target,
                         const TipIkOptions& options) {
  if (options.max_iterations < 1 || options.max_iterations > 1000000)
    throw std::invalid_argument("solve_tip_ik: max_iterations must be in [1, 1e6]");
  if (!(options.initial_damping_m > 0.0) || !(options.position_tolerance_m > 0.0) ||
      !(options.angle_tolerance_rad > 0.0))
    throw std::invalid_argument("solve_tip_ik: damping and tolerances must be > 0");

  const double reach_m =
      finger.link_length_m[0] + finger.link_length_m[1] + finger.link_length_m[2] + finger.tip_offset_m;
  const double w_angle = !options.match_angle               ? 0.0
                         : options.angle_weight_m_per_rad > 0.0 ? options.angle_weight_m_per_rad
                                                                : reach_m;

  auto residual_at = [&](const kin::JointVector& q) {
    const haptex_pose2 X = kin::tip_pose_W(finger, q);
    Residual r;
    const double dx = X_WT_target.x_m - X.x_m;
    const double dy = X_WT_target.y_m - X.y_m;
    const double dth = options.match_angle ? wrap_pi(X_WT_target.theta_rad - X.theta_rad) : 0.0;
    r.e = Eigen::Vector3d(dx, dy, w_angle * dth);
    r.position_m = std::hypot(dx, dy);
    r.angle_rad = dth;
    return r;
  };
  auto reached = [&](const Residual& r) {
    return r.position_m <= options.position_tolerance_m &&
           std::abs(r.angle_rad) <= options.angle_tolerance_rad;
  };

  kin::JointVector q = clamp_to_limits(finger, kin::joint_positions_rad(finger));
  Residual r = residual_at(q);
  double lambda = options.initial_damping_m;
  const double lambda_max = 1e6 * reach_m;
  int it = 0;
  for (; it < options.max_iterations && !reached(r); ++it) {
    const kin::Jacobian3 Jk = kin::tip_jacobian_W(finger, q);
    Eigen::Matrix3d J;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) J(row, col) = Jk[row][col] * (row == 2 ? w_angle : 1.0);

    // damped step over the free joints; a joint on a limit that the step would push out is held
    std::array<bool, 3> free{true, true, true};
    Eigen::Vector3d dq = Eigen::Vector3d::Zero();
    for (int pass = 0; pass < kin::kJoints; ++pass) {
      Eigen::Matrix3d Jf = J;
      for (int j = 0; j < kin::kJoints; ++j)
        if (!free[j]) Jf.col(j).setZero();
      const Eigen::Matrix3d A = Jf.transpose() * Jf + lambda * lambda * Eigen::Matrix3d::Identity();
      dq = A.ldlt().solve(Jf.transpose() * r.e);
      bool changed = false;
      for (int j = 0; j < kin::kJoints; ++j) {
        if (!free[j]) continue;
        const bool at_min = q[j] <= finger.q_min_rad[j] && dq(j) < 0.0;
        const bool at_max = q[j] >= finger.q_max_rad[j] && dq(j) > 0.0;
        if (at_min || at_max) {
          free[j] = false;
          changed = true;
        }
      }
      if (!changed) break;
    }

    kin::JointVector q_try = q;
    for (int j = 0; j < kin::kJoints; ++j) q_try[j] += free[j] ? dq(j) : 0.0;
    q_try = clamp_to_limits(finger, q_try);
    const Residual r_try = residual_at(q_try);
    if (r_try.cost() < r.cost()) {
      q = q_try;
      r = r_try;
      lambda = std::max(lambda / 3.0, 1e-9 * options.initial_damping_m);
    } else {
      lambda *= 4.0;
      if (lambda > lambda_max) break;  // no descent direction left: a local minimum in the limits
    }
  }

  TipIkResult out;
  out.q_rad = q;
  out.X_WT = kin::tip_pose_W(finger, q);
  out.reached = reached(r);
  out.position_error_m = r.position_m;
  out.angle_error_rad = r.angle_rad;
  out.iterations = it;
  for (int j = 0; j < kin::kJoints; ++j)
    out.at_joint_limit = out.at_joint_limit || q[j] == finger.q_min_rad[j] || q[j] == finger.q_max_rad[j];
  return out;
}

std::vector<WorkspaceSample> sample_tip_workspace(const haptex_finger_state& finger, int samples_per_joint) {
  if (samples_per_joint < 1 || samples_per_joint > 1000)
    throw std::invalid_argument("sample_tip_workspace: samples_per_joint must be in [1, 1000] (got " +
                                std::to_string(samples_per_joint) + ")");
  const int n = samples_per_joint;
  auto value = [&](int joint, int k) {
    const double lo = finger.q_min_rad[joint];
    const double hi = finger.q_max_rad[joint];
    if (n == 1) return 0.5 * (lo + hi);
    if (k == n - 1) return hi;  // exactly on the limit
    return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(n - 1);
  };
  std::vector<WorkspaceSample> out;
  out.reserve(static_cast<size_t>(n) * static_cast<size_t>(n) * static_cast<size_t>(n));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        WorkspaceSample s;
        s.q_rad = {value(0, a), value(1, b), value(2, c)};
        s.X_WT = kin::tip_pose_W(finger, s.q_rad);
        out.push_back(s);
      }
  return out;
}

}  // namespace haptex
