// Residual Jacobians against finite differences: our own central differences on the residual
// models of residuals.h, and ceres::GradientChecker on the fits' cost functions (jacobian_check.h,
// which probes the whitened cost objects themselves). Also the profile model's exactness on
// constant curvature.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "estimation/curvature_fit.h"
#include "estimation/jacobian_check.h"
#include "estimation/residuals.h"

namespace haptex::estimation {
namespace {

// Central difference of f at x along coordinate k with step h. `angle` wraps the difference.
double central(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x,
               size_t k, double h, bool angle = false) {
  const double x0 = x[k];
  x[k] = x0 + h;
  const double fp = f(x);
  x[k] = x0 - h;
  const double fm = f(x);
  const double diff = angle ? wrap_angle_rad(fp - fm) : fp - fm;
  return diff / (2.0 * h);
}

// |analytic − numeric| <= tol · (|numeric| + floor)
void expect_close(double analytic, double numeric, double floor, const std::string& what) {
  EXPECT_NEAR(analytic, numeric, 1e-6 * (std::abs(numeric) + floor)) << what;
}

struct ArcCase {
  std::array<double, 3> params;  // θ₀, e, κ
};

TEST(ResidualJacobians, ArcDistanceAndNormalMatchCentralDifferences) {
  const Vec2 ref{0.004, -0.003};
  const std::vector<ArcCase> cases = {
      {{0.3, -1e-3, 43.5}},  // the ball
      {{2.0, 5e-4, 0.0}},    // exactly straight
      {{-1.0, 0.0, -20.0}},  // concave
      {{1.2, 2e-4, 1e-7}},   // nearly straight
      {{-2.9, -3e-3, 400.0}},  // a tight ridge edge
  };
  const std::vector<Vec2> points = {{0.004, -0.003}, {0.015, 0.002}, {-0.01, 0.006},
                                    {0.0, -0.02},    {0.006, -0.004}};
  const std::array<double, 3> steps = {1e-6, 1e-9, 1e-4};  // θ₀ (rad), e (m), κ (1/m)
  const std::array<double, 3> floors = {1e-3, 1.0, 1e-5};  // typical size of each column
  for (const ArcCase& c : cases) {
    for (const Vec2& p : points) {
      double jac_d[3], jac_n[3];
      arc_distance_m(c.params.data(), ref, p, jac_d);
      arc_normal_angle_rad(c.params.data(), ref, p, jac_n);
      const std::vector<double> x(c.params.begin(), c.params.end());
      auto dist = [&](const std::vector<double>& v) { return arc_distance_m(v.data(), ref, p); };
      auto normal = [&](const std::vector<double>& v) {
        return arc_normal_angle_rad(v.data(), ref, p);
      };
      for (size_t k = 0; k < 3; ++k) {
        const std::string what = "κ = " + std::to_string(c.params[2]) + ", p = (" +
                                 std::to_string(p.x) + ", " + std::to_string(p.y) + "), k = " +
                                 std::to_string(k);
        expect_close(jac_d[k], central(dist, x, k, steps[k]), floors[k], "distance " + what);
        expect_close(jac_n[k], central(normal, x, k, steps[k], true), floors[k] * 100.0,
                     "normal " + what);
      }
    }
  }
}

TEST(ResidualJacobians, ArcDistanceIsTheGeometricDistance) {
  // against |p − c| − R computed directly, for both signs of κ, and the line limit
  const Vec2 ref{0.0, 0.0};
  const double params[3] = {0.7, -2e-3, 50.0};
  const Vec2 n0{std::cos(0.7), std::sin(0.7)};
  const Vec2 centre{(-2e-3 + 1.0 / 50.0) * n0.x, (-2e-3 + 1.0 / 50.0) * n0.y};
  for (const Vec2& p : std::vector<Vec2>{{0.01, 0.0}, {-0.02, 0.03}, {0.0, -0.01}}) {
    const double direct = std::hypot(p.x - centre.x, p.y - centre.y) - 0.02;
    EXPECT_NEAR(arc_distance_m(params, ref, p), direct, 1e-15);
    const double flipped[3] = {0.7 + kPi, 2e-3, -50.0};  // same arc, opposite orientation
    EXPECT_NEAR(arc_distance_m(flipped, ref, p), -direct, 1e-15);
    const double line[3] = {0.7, -2e-3, 0.0};
    EXPECT_NEAR(arc_distance_m(line, ref, p), -(p.x * n0.x + p.y * n0.y - (-2e-3)), 1e-15);
  }
}

TEST(ResidualJacobians, RollingResidual) {
  const RollingStep s{0.1, 1.2e-3, 1.1e-3, 40.0, kNaN};
  double d = 0.0;
  const double r = rolling_residual_rad(43.0, s, &d);
  EXPECT_DOUBLE_EQ(r, 40.0 * 1.2e-3 + 43.0 * 1.1e-3 - 0.1);
  EXPECT_DOUBLE_EQ(d, 1.1e-3);
}

TEST(ResidualJacobians, ProfilePointMatchesCentralDifferences) {
  ProfileGrid grid;
  grid.start_arc_length_m = 0.01;
  grid.node_spacing_m = 1e-3;
  grid.num_nodes = 12;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 300.0);
  std::vector<double> kappa(12);
  for (double& k : kappa) k = u(rng);
  kappa[6] = 1500.0;  // a corner-like peak: 1.5 rad of turn in one cell
  const double pose[3] = {0.002, -0.001, 0.4};
  const std::vector<double> where = {0.01, 0.0104, 0.013, 0.0155, 0.0169999, 0.017,
                                     0.0205, 0.021, 0.0225, 0.0095};  // incl. outside the grid
  for (double s : where) {
    const int last = grid.last_node(s);
    std::vector<double> dp_dpose(6), dth_dpose(3), dp_dk(2 * static_cast<size_t>(last + 1)),
        dth_dk(static_cast<size_t>(last + 1));
    profile_point(grid, pose, kappa.data(), s, dp_dpose.data(), dth_dpose.data(), dp_dk.data(),
                  dth_dk.data());
    // parameters: x₀, y₀, θ₀, κ_0 .. κ_11
    std::vector<double> x = {pose[0], pose[1], pose[2]};
    x.insert(x.end(), kappa.begin(), kappa.end());
    auto eval = [&](const std::vector<double>& v) {
      return profile_point(grid, v.data(), v.data() + 3, s);
    };
    auto px = [&](const std::vector<double>& v) { return eval(v).p_O.x; };
    auto py = [&](const std::vector<double>& v) { return eval(v).p_O.y; };
    auto th = [&](const std::vector<double>& v) { return eval(v).tangent_angle_rad; };
    for (size_t k = 0; k < x.size(); ++k) {
      const bool is_kappa = k >= 3;
      const double h = is_kappa ? 1e-3 : (k == 2 ? 1e-7 : 1e-9);
      const double a_x = is_kappa ? (k - 3 <= static_cast<size_t>(last) ? dp_dk[2 * (k - 3)] : 0.0)
                                  : dp_dpose[k];
      const double a_y = is_kappa
                             ? (k - 3 <= static_cast<size_t>(last) ? dp_dk[2 * (k - 3) + 1] : 0.0)
                             : dp_dpose[3 + k];
      const double a_t = is_kappa ? (k - 3 <= static_cast<size_t>(last) ? dth_dk[k - 3] : 0.0)
                                  : dth_dpose[k];
      const double floor_p = is_kappa ? 1e-6 : 1e-2;  // |∂p/∂κ| ~ Δs · distance
      const double floor_t = is_kappa ? 1e-4 : 1.0;
      const std::string what = "s = " + std::to_string(s) + ", parameter " + std::to_string(k);
      expect_close(a_x, central(px, x, k, h), floor_p, "x " + what);
      expect_close(a_y, central(py, x, k, h), floor_p, "y " + what);
      expect_close(a_t, central(th, x, k, h), floor_t, "theta " + what);
    }
  }
}

TEST(ProfileModel, ConstantCurvatureIsAnExactCircleAndZeroAStraightLine) {
  ProfileGrid grid;
  grid.start_arc_length_m = 0.0;
  grid.node_spacing_m = 1e-3;
  grid.num_nodes = 146;  // 145 mm: one turn of the 23 mm ball
  const double kappa0 = 1.0 / 0.023;
  std::vector<double> kappa(146, kappa0);
  const double pose[3] = {0.0, -0.023, 0.0};  // bottom of a circle about the origin, CCW
  for (double s = 0.0; s <= 0.145; s += 0.0037) {
    const ProfilePoint pt = profile_point(grid, pose, kappa.data(), s);
    EXPECT_NEAR(std::hypot(pt.p_O.x, pt.p_O.y), 0.023, 1e-12) << "s = " << s;
    EXPECT_NEAR(pt.tangent_angle_rad, kappa0 * s, 1e-12);
  }
  std::fill(kappa.begin(), kappa.end(), 0.0);
  const ProfilePoint end = profile_point(grid, pose, kappa.data(), 0.1);
  EXPECT_NEAR(end.p_O.x, 0.1, 1e-15);
  EXPECT_NEAR(end.p_O.y, -0.023, 1e-15);
}

// ---- ceres::GradientChecker on the cost functions the fits build ----

TEST(CostFunctionJacobians, ArcCostsPassGradientChecker) {
  std::vector<Vec2> pts, normals;
  for (int i = 0; i < 8; ++i) {
    const double a = -0.8 + 0.2 * i;
    // generic positions: structural zeros (q along n₀) make GradientChecker's relative
    // error meaningless, 1e-19 against 1e-16 of round-off
    pts.push_back({0.023 * std::cos(a) + 1e-4 * (i % 3), 0.023 * std::sin(a) + 7e-5 * i});
    normals.push_back({std::cos(a + 0.01 * i), std::sin(a + 0.01 * i)});
  }
  for (const std::array<double, 3>& params :
       {std::array<double, 3>{kPi + 0.1, -2e-3, 43.0}, std::array<double, 3>{3.0, 1e-3, 0.0},
        std::array<double, 3>{-3.0, 0.0, -30.0}}) {
    const JacobianCheckReport r = check_arc_jacobians(pts, normals, {0.02, 0.0}, params);
    EXPECT_TRUE(r.ok) << r.log;
    EXPECT_EQ(r.cost_functions_checked, 16);
    EXPECT_LT(r.max_relative_error, 1e-6);
  }
}

TEST(CostFunctionJacobians, RollingCostPassesGradientChecker) {
  const std::vector<RollingStep> steps = {{0.1, 1.2e-3, 1.1e-3, 40.0, kNaN},
                                          {0.05, -1e-3, 2e-3, 0.0, 1e-3}};
  const JacobianCheckReport r = check_rolling_jacobians(steps, 43.0);
  EXPECT_TRUE(r.ok) << r.log;
  EXPECT_EQ(r.cost_functions_checked, 2);
}

TEST(CostFunctionJacobians, ProfileCostsPassGradientChecker) {
  ProfileGrid grid;
  grid.start_arc_length_m = 0.0;
  grid.node_spacing_m = 1e-3;
  grid.num_nodes = 9;
  std::vector<double> kappa = {40.0, 45.0, 38.0, 600.0, 50.0, -30.0, 42.0, 43.0, 44.0};
  std::vector<ProfileSample> samples;
  for (double s : {0.0, 0.0013, 0.0031, 0.0045, 0.006, 0.008}) {
    ProfileSample ps;
    ps.arc_length_m = s;
    ps.p_O = {s, 0.001};
    ps.normal_O = {0.1, -1.0};
    samples.push_back(ps);
  }
  samples[2].normal_O = {kNaN, kNaN};  // position only
  const JacobianCheckReport r =
      check_profile_jacobians(samples, grid, {0.001, -0.002, 0.3}, kappa);
  EXPECT_TRUE(r.ok) << r.log;
  EXPECT_EQ(r.cost_functions_checked, 6 + 5 + 8);
  EXPECT_LT(r.max_relative_error, 1e-5);
  // a wrong κ count is reported, not crashed on
  EXPECT_FALSE(check_profile_jacobians(samples, grid, {0.0, 0.0, 0.0}, {1.0, 2.0}).ok);
}

}  // namespace
}  // namespace haptex::estimation
