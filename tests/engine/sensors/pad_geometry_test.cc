// The geometry helpers of haptex/tactile_model.hpp: ray_gap_m against closed-form ray–sphere and
// ray–box distances (from outside, from inside, grazing a wall, missing, with a cutoff), and
// PadRays' flat and round pads (points, normals, arc-length u, pad limits, pose composition).
#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace haptex::tactile {
namespace {

constexpr double kR = 0.023;

double sphere_sdf(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z) - kR; }

// Box |x| <= a, |y| <= b, |z| <= c.
double box_sdf(double x, double y, double z) {
  const double a = 0.002, b = 0.002, c = 0.002;
  const double ex = std::abs(x) - a, ey = std::abs(y) - b, ez = std::abs(z) - c;
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0), oz = std::max(ez, 0.0);
  return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max({ex, ey, ez}), 0.0);
}

TEST(RayGap, MatchesRaySphereIntersectionsFromBothSides) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> off(-0.006, 0.006), depth(-0.0005, 0.0005), ang(-0.3, 0.3);
  int calls = 0;
  auto sdf = [&](double x, double y, double z) {
    ++calls;
    return sphere_sdf(x, y, z);
  };
  for (int i = 0; i < 500; ++i) {
    // a pad point near the ball's left side, the ray pointing roughly at +x
    const double a = ang(rng), nx = std::cos(a), ny = std::sin(a);
    const double py = off(rng), pz = off(rng);
    const double px = -std::sqrt(kR * kR - py * py - pz * pz) + depth(rng);
    const bool inside = sphere_sdf(px, py, pz) < 0.0;
    // expected: outside, the entry ahead; inside, the exit behind (the entry point of the line)
    const double b = px * nx + py * ny, c = px * px + py * py + pz * pz - kR * kR;
    const double expected = -b - std::sqrt(b * b - c);
    const double t = ray_gap_m(sdf, px, py, pz, nx, ny, 0.01);
    EXPECT_NEAR(t, expected, 2e-9) << i << (inside ? " inside" : " outside");
  }
  EXPECT_LT(calls, 500 * 4);
}

TEST(RayGap, GrazingAWallMissingAndTheCutoff) {
  // a ray along +x at height y = 2.1 mm passes 0.1 mm above the box's top face: a miss
  EXPECT_EQ(ray_gap_m(box_sdf, -0.01, 0.0021, 0.0, 1.0, 0.0, 0.02), kInf);
  // along the box's top face from outside at y = 1.9 mm: hits the face x = −2 mm
  EXPECT_NEAR(ray_gap_m(box_sdf, -0.01, 0.0019, 0.0, 1.0, 0.0, 0.02), 0.008, 1e-9);
  // from inside the box back to its face
  EXPECT_NEAR(ray_gap_m(box_sdf, -0.0015, 0.0, 0.0, 1.0, 0.0, 0.02), -0.0005, 1e-9);
  // beyond max_gap: no surface
  EXPECT_EQ(ray_gap_m(box_sdf, -0.01, 0.0, 0.0, 1.0, 0.0, 0.005), kInf);
  // a cutoff below the gap returns a bound in (cutoff, gap]; above it, the exact gap
  for (double cutoff : {0.0, 0.001, 0.004, 0.0079}) {
    const double t = ray_gap_m(box_sdf, -0.01, 0.0, 0.0, 1.0, 0.0, 0.02, cutoff);
    EXPECT_GT(t, cutoff);
    EXPECT_LE(t, 0.008 + 1e-12);
  }
  EXPECT_NEAR(ray_gap_m(box_sdf, -0.01, 0.0, 0.0, 1.0, 0.0, 0.02, 0.009), 0.008, 1e-9);
  // a grazing ray along a wall converges (secant steps), and a tilted one crossing a corner too
  EXPECT_NEAR(ray_gap_m(box_sdf, -0.01, 0.00199, 0.0, 1.0, 0.0, 0.02), 0.008, 1e-9);
  const double a = 0.05;
  const double t = ray_gap_m(box_sdf, -0.01, 0.0015, 0.0, std::cos(a), std::sin(a), 0.02);
  EXPECT_NEAR(box_sdf(-0.01 + t * std::cos(a), 0.0015 + t * std::sin(a), 0.0), 0.0, 1e-9);
}

TEST(PadRays, FlatAndRoundPadPointsAndNormals) {
  const std::vector<double> u = {-0.012, -0.004, 0.0, 0.003, 0.0101};
  const std::vector<double> v = {-0.009, 0.0, 0.005};
  PadRays rays(u, v);
  // tip frame T in O: at (0.01, 0.02), turned by 0.3 rad
  const Pose2d X_OT{0.01, 0.02, 0.3};
  const double c = std::cos(0.3), s = std::sin(0.3);
  // a "signed distance" that records where it is asked: the plane through the query point
  // orthogonal to the ray, so the march returns at once with t = 0
  double qx = 0.0, qy = 0.0, qz = 0.0;
  auto probe = [&](double x, double y, double z) {
    qx = x;
    qy = y;
    qz = z;
    return 0.0;
  };
  rays.set_shape(false, 0.0, 0.01, 0.008);
  rays.set_pose(X_OT);
  EXPECT_EQ(rays.gap_m(probe, 0, 1, 0.01), kInf);  // |u| = 12 mm beyond the 10 mm half width
  EXPECT_EQ(rays.gap_m(probe, 1, 0, 0.01), kInf);  // |v| = 9 mm beyond the 8 mm half depth
  EXPECT_EQ(rays.gap_m(probe, 3, 2, 0.01), 0.0);
  EXPECT_NEAR(qx, 0.01 - s * 0.003, 1e-15);  // (0, u) in T
  EXPECT_NEAR(qy, 0.02 + c * 0.003, 1e-15);
  EXPECT_EQ(qz, 0.005);
  EXPECT_NEAR(rays.u_of_point_T(0.0, 0.003), 0.003, 1e-15);

  const double R = 0.025;
  rays.set_shape(true, R, 0.01, 0.008);
  rays.set_pose(X_OT);
  EXPECT_EQ(rays.gap_m(probe, 3, 1, 0.01), 0.0);
  const double phi = 0.003 / R;
  const double x_T = -R + R * std::cos(phi), y_T = R * std::sin(phi);
  EXPECT_NEAR(qx, 0.01 + c * x_T - s * y_T, 1e-15);
  EXPECT_NEAR(qy, 0.02 + s * x_T + c * y_T, 1e-15);
  EXPECT_NEAR(rays.u_of_point_T(x_T, y_T), 0.003, 1e-15);
  // the round pad ends at arc length R asin(half_width / R) = 10.28 mm: u = 10.1 mm is on it
  EXPECT_EQ(rays.gap_m(probe, 4, 1, 0.01), 0.0);
  // the normal is radial: a plane sdf along the ray measures it
  auto plane = [&](double x, double y, double) {
    const double nx = std::cos(0.3 + phi), ny = std::sin(0.3 + phi);
    return 0.001 - ((x - (0.01 + c * x_T - s * y_T)) * nx + (y - (0.02 + s * x_T + c * y_T)) * ny);
  };
  EXPECT_NEAR(rays.gap_m(plane, 3, 1, 0.01), 0.001, 1e-12);
}

TEST(PadRays, RelativePoseComposes) {
  const Pose2d X_WO{0.1, -0.2, 0.7}, X_WT{0.13, -0.18, 2.0};
  const Pose2d X_OT = relative_pose(X_WO, X_WT);
  // X_WO · X_OT = X_WT
  const double c = std::cos(X_WO.theta_rad), s = std::sin(X_WO.theta_rad);
  EXPECT_NEAR(X_WO.x_m + c * X_OT.x_m - s * X_OT.y_m, X_WT.x_m, 1e-15);
  EXPECT_NEAR(X_WO.y_m + s * X_OT.x_m + c * X_OT.y_m, X_WT.y_m, 1e-15);
  EXPECT_NEAR(X_WO.theta_rad + X_OT.theta_rad, X_WT.theta_rad, 1e-15);
}

}  // namespace
}  // namespace haptex::tactile
