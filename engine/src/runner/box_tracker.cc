#include "runner/box_tracker.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptex {

namespace {

// One Gauss-Newton step: adds the weak prior toward the update's starting pose (c0, theta0) to the
// normal equations, solves them and moves the pose. False when the iteration is done (the step is
// negligible or not finite).
bool prior_and_step(const BoxTrackerConfig& config, Eigen::Matrix3d JtJ, Eigen::Vector3d Jtr, Vec2 c0,
                    double theta0, Vec2& centre, double& theta) {
  const double wp = config.prior_position_weight, wa = config.prior_angle_weight_m;
  JtJ(0, 0) += wp * wp;
  JtJ(1, 1) += wp * wp;
  JtJ(2, 2) += wa * wa;
  Jtr(0) += wp * wp * (centre.x - c0.x);
  Jtr(1) += wp * wp * (centre.y - c0.y);
  Jtr(2) += wa * wa * (theta - theta0);
  const Eigen::Vector3d step = -JtJ.ldlt().solve(Jtr);
  if (!step.allFinite()) return false;
  centre.x += step(0);
  centre.y += step(1);
  theta += step(2);
  return !(step.head<2>().norm() < 1e-9 && std::abs(step(2)) < 1e-9);
}

// Huber weight of a residual of size |r| (1 inside the scale, scale/|r| beyond).
double huber_weight(double r_abs, double scale) { return r_abs <= scale ? 1.0 : scale / r_abs; }

// Gauss–Newton on (centre, theta) with the weak prior: each iteration zeroes the normal
// equations and the sum of squares, lets add(JtJ, Jtr, sum_sq) add every point's residuals at the
// current pose, and steps; it stops early when the step vanishes (or is not finite). Returns the
// last iteration's sum of squares.
template <class AddResiduals>
double gauss_newton(const BoxTrackerConfig& config, Vec2& centre, double& theta, AddResiduals&& add) {
  const Vec2 c0 = centre;
  const double theta0 = theta;
  double sum_sq = 0.0;
  for (int it = 0; it < config.iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    sum_sq = 0.0;
    add(JtJ, Jtr, sum_sq);
    if (!prior_and_step(config, JtJ, Jtr, c0, theta0, centre, theta)) break;
  }
  return sum_sq;
}

}  // namespace

void BoxTracker::reset(Vec2 centre_W_m, double theta_W_rad) {
  centre_ = centre_W_m;
  theta_ = theta_W_rad;
  rms_m_ = 0.0;
}

double BoxTracker::signed_distance_m(Vec2 p_W, Vec2 c_W, double theta_rad, Vec2 h, Vec2* gradient_W) {
  const double cs = std::cos(theta_rad), sn = std::sin(theta_rad);
  const double dx = p_W.x - c_W.x, dy = p_W.y - c_W.y;
  // the point in the rectangle's frame
  const double qx = cs * dx + sn * dy, qy = -sn * dx + cs * dy;
  const double ex = std::abs(qx) - h.x, ey = std::abs(qy) - h.y;
  double d, gx, gy;  // distance and gradient in the rectangle's frame
  if (ex > 0.0 || ey > 0.0) {  // outside: distance to the nearest boundary point
    const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
    d = std::hypot(ox, oy);
    gx = d > 0.0 ? std::copysign(ox / d, qx) : 0.0;
    gy = d > 0.0 ? std::copysign(oy / d, qy) : 0.0;
  } else if (ex > ey) {  // inside, nearest the x faces
    d = ex;
    gx = std::copysign(1.0, qx);
    gy = 0.0;
  } else {
    d = ey;
    gx = 0.0;
    gy = std::copysign(1.0, qy);
  }
  if (gradient_W) *gradient_W = {cs * gx - sn * gy, sn * gx + cs * gy};
  return d;
}

Vec2 BoxTracker::lowest_corner_W(Vec2 c_W, double theta_rad, Vec2 h, double side, TrackedShape shape) {
  if (shape == TrackedShape::ellipse) return ellipse_point_with_normal_W({0.0, -1.0}, c_W, theta_rad, h);
  const double cs = std::cos(theta_rad), sn = std::sin(theta_rad);
  std::array<Vec2, 4> v;
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const double x = (k & 1) ? h.x : -h.x, y = (k & 2) ? h.y : -h.y;
    v[static_cast<size_t>(k)] = {c_W.x + cs * x - sn * y, c_W.y + sn * x + cs * y};
    lowest = std::min(lowest, v[static_cast<size_t>(k)].y);
  }
  // of the corners within kLevel_m of the lowest, the one furthest toward `side`
  constexpr double kLevel_m = 1e-3;
  Vec2 best{};
  bool have = false;
  for (const Vec2& p : v)
    if (p.y <= lowest + kLevel_m && (!have || side * (p.x - best.x) > 0.0)) {
      best = p;
      have = true;
    }
  return best;
}

double BoxTracker::support_height_m(double theta_rad, Vec2 h, TrackedShape shape) {
  if (shape == TrackedShape::ellipse) return std::hypot(h.x * std::sin(theta_rad), h.y * std::cos(theta_rad));
  return h.x * std::abs(std::sin(theta_rad)) + h.y * std::abs(std::cos(theta_rad));
}

double BoxTracker::tilt_from_face_rad(double theta_rad) {
  return std::remainder(theta_rad, 0.5 * 3.14159265358979323846);
}

double BoxTracker::support_m(Vec2 n, double theta_rad, Vec2 h, double* d_dtheta) {
  const double cs = std::cos(theta_rad), sn = std::sin(theta_rad);
  const double nu = n.x * cs + n.y * sn;   // along the rectangle's x axis u
  const double nv = -n.x * sn + n.y * cs;  // along its y axis v
  // du/dtheta = v, dv/dtheta = -u
  if (d_dtheta) *d_dtheta = h.x * std::copysign(1.0, nu) * nv - h.y * std::copysign(1.0, nv) * nu;
  return h.x * std::abs(nu) + h.y * std::abs(nv);
}

Vec2 BoxTracker::ellipse_point_with_normal_W(Vec2 n_W, Vec2 c_W, double theta_rad, Vec2 h) {
  const double cs = std::cos(theta_rad), sn = std::sin(theta_rad);
  const double mx = cs * n_W.x + sn * n_W.y, my = -sn * n_W.x + cs * n_W.y;  // n in the ellipse's frame
  const double s = std::hypot(h.x * mx, h.y * my);
  const double qx = h.x * h.x * mx / s, qy = h.y * h.y * my / s;
  return {c_W.x + cs * qx - sn * qy, c_W.y + sn * qx + cs * qy};
}

bool BoxTracker::update_ellipse(const Vec2* points_W_m, const Vec2* normals_out_W, int n) {
  const Vec2 h = config_.half_extents_m;
  constexpr double kDtheta_rad = 1e-6;  // central difference of the point's turn
  const double sum_sq = gauss_newton(config_, centre_, theta_, [&](Eigen::Matrix3d& JtJ, Eigen::Vector3d& Jtr, double& ss) {
    for (int i = 0; i < n; ++i) {
      // the contact is the ellipse's point whose outward normal is the contact's: both
      // components of the difference (along the normal: the distance; along the tangent: where
      // on the ellipse, which the turn moves to first order)
      const Vec2 q = ellipse_point_with_normal_W(normals_out_W[i], centre_, theta_, h);
      const Vec2 qp = ellipse_point_with_normal_W(normals_out_W[i], centre_, theta_ + kDtheta_rad, h);
      const Vec2 qm = ellipse_point_with_normal_W(normals_out_W[i], centre_, theta_ - kDtheta_rad, h);
      const Eigen::Vector2d r(points_W_m[i].x - q.x, points_W_m[i].y - q.y);
      Eigen::Matrix<double, 2, 3> J;
      J << -1.0, 0.0, -(qp.x - qm.x) / (2.0 * kDtheta_rad), 0.0, -1.0, -(qp.y - qm.y) / (2.0 * kDtheta_rad);
      const double d = r.norm();
      const double w = huber_weight(d, config_.huber_m);
      JtJ += w * J.transpose() * J;
      Jtr += w * J.transpose() * r;
      ss += d * d;
    }
  });
  rms_m_ = std::sqrt(sum_sq / n);
  return true;
}

bool BoxTracker::update(const Vec2* points_W_m, const Vec2* normals_out_W, int n) {
  n = std::min(n, kMaxPoints);
  if (n <= 0) return false;
  if (config_.shape == TrackedShape::ellipse) return update_ellipse(points_W_m, normals_out_W, n);
  const Vec2 h = config_.half_extents_m;
  const double sum_sq = gauss_newton(config_, centre_, theta_, [&](Eigen::Matrix3d& JtJ, Eigen::Vector3d& Jtr, double& ss) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p = points_W_m[i];
      Vec2 g{};
      const double d = signed_distance_m(p, centre_, theta_, h, &g);
      ss += d * d;
      // d depends on the pose through q = R(-theta) (p - c): dd/dc = -g_W; dd/dtheta = g_W . (z x (p - c))
      // with the sign of a rotation of the rectangle: turning it by +dtheta moves the point by
      // -dtheta about c in the rectangle's frame
      const double rx = p.x - centre_.x, ry = p.y - centre_.y;
      const Eigen::Vector3d J(-g.x, -g.y, -(g.x * -ry + g.y * rx));
      const double w = huber_weight(std::abs(d), config_.huber_m);
      JtJ += w * J * J.transpose();
      Jtr += w * J * d;
      // the contact's tangent line supports the rectangle: n . (p - c) = support(n)
      const Vec2 nrm = normals_out_W[i];
      double ds_dtheta = 0.0;
      const double s = (nrm.x * rx + nrm.y * ry) - support_m(nrm, theta_, h, &ds_dtheta);
      const Eigen::Vector3d Js(-nrm.x, -nrm.y, -ds_dtheta);
      const double ws = huber_weight(std::abs(s), config_.huber_m);
      JtJ += ws * Js * Js.transpose();
      Jtr += ws * Js * s;
      ss += s * s;
    }
  });
  rms_m_ = std::sqrt(sum_sq / (2 * n));
  return true;
}

}  // namespace haptex
