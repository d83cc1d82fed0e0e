// signed_distance_m / ObjectDistanceField: exact values for each primitive (sphere; box faces,
// edges and corners; cylinder sides, ends and rims), the ridge ball's ridge, the zero level set
// against the exact true contour, and the properties a sphere tracer relies on (right sign
// everywhere, 1-Lipschitz, exact outside).
#include "objects/objects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace haptex {
namespace {

constexpr double kR = 0.023;
constexpr double kH = 0.003;
constexpr double kW = 0.004;
constexpr double kTol = 1e-12;

ObjectGeometry one_part(const PrimitiveConfig& p) {
  ObjectGeometry g;
  g.parts.push_back(p);
  return g;
}

PrimitiveConfig sphere_part(double r, Vec2 c) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::sphere;
  p.radius_m = r;
  p.X_OP = {c.x, c.y, 0.0};
  return p;
}

PrimitiveConfig box_part(Vec2 half, double half_depth, Pose2 X_OP) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::box;
  p.half_extents_m = half;
  p.half_depth_m = half_depth;
  p.X_OP = X_OP;
  return p;
}

PrimitiveConfig cylinder_part(double r, double half_depth, Vec2 c) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::cylinder;
  p.radius_m = r;
  p.half_depth_m = half_depth;
  p.X_OP = {c.x, c.y, 0.0};
  return p;
}

ObjectConfig ridge_ball(double angle_deg) {
  ObjectConfig o;
  o.shape = ObjectShape::sphere;
  o.radius_m = kR;
  SurfaceFeatureConfig f;
  f.angle_deg = angle_deg;
  f.height_m = kH;
  f.width_m = kW;
  o.features.push_back(f);
  return o;
}

// p_O of a point given in the part frame of pose X_OP.
Vec2 to_O(const Pose2& X_OP, double x_P, double y_P) {
  const double c = std::cos(X_OP.theta_rad), s = std::sin(X_OP.theta_rad);
  return {X_OP.x_m + c * x_P - s * y_P, X_OP.y_m + s * x_P + c * y_P};
}

TEST(SignedDistance, SphereIsDistanceToCentreMinusRadius) {
  const Vec2 c{0.01, -0.02};
  const ObjectGeometry g = one_part(sphere_part(0.005, c));
  EXPECT_NEAR(signed_distance_m(g, c.x, c.y, 0.0), -0.005, kTol);
  EXPECT_NEAR(signed_distance_m(g, c.x + 0.008, c.y, 0.0), 0.003, kTol);
  EXPECT_NEAR(signed_distance_m(g, c.x, c.y, 0.005), 0.0, kTol);   // pole, off the plane
  EXPECT_NEAR(signed_distance_m(g, c.x + 0.003, c.y + 0.004, 0.012), std::sqrt(0.000169) - 0.005, kTol);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (int i = 0; i < 200; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const double expected = std::sqrt((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) + z * z) - 0.005;
    EXPECT_NEAR(signed_distance_m(g, x, y, z), expected, kTol);
  }
}

TEST(SignedDistance, RotatedBoxFacesEdgesAndCorners) {
  const double a = 0.02, b = 0.01, h = 0.015;
  const Pose2 X_OP{0.001, 0.002, 0.3};
  const ObjectGeometry g = one_part(box_part({a, b}, h, X_OP));
  auto sd = [&](double x_P, double y_P, double z) {
    const Vec2 p = to_O(X_OP, x_P, y_P);
    return signed_distance_m(g, p.x, p.y, z);
  };
  // faces: plain distance along the face normal
  EXPECT_NEAR(sd(a + 0.004, 0.003, 0.001), 0.004, kTol);
  EXPECT_NEAR(sd(-0.005, -b - 0.002, -0.01), 0.002, kTol);
  EXPECT_NEAR(sd(0.0, 0.0, h + 0.007), 0.007, kTol);
  // an edge (3-4-5 triangle in the plane) and a corner in 3-D (1-2-2 -> 3 mm)
  EXPECT_NEAR(sd(a + 0.003, b + 0.004, 0.0), 0.005, kTol);
  EXPECT_NEAR(sd(-a - 0.001, b + 0.002, -h - 0.002), 0.003, kTol);
  // on the surface, and inside: minus the distance to the nearest face
  EXPECT_NEAR(sd(a, 0.0, 0.0), 0.0, kTol);
  EXPECT_NEAR(sd(a - 0.001, 0.0, 0.0), -0.001, kTol);
  EXPECT_NEAR(sd(0.0, 0.0, 0.0), -b, kTol);
  EXPECT_NEAR(sd(0.0, 0.0, h - 0.0005), -0.0005, kTol);
}

TEST(SignedDistance, CylinderSidesEndsAndRims) {
  const double r = 0.01, h = 0.005;
  const Vec2 c{-0.004, 0.003};
  const ObjectGeometry g = one_part(cylinder_part(r, h, c));
  auto sd = [&](double x, double y, double z) { return signed_distance_m(g, c.x + x, c.y + y, z); };
  EXPECT_NEAR(sd(0.003, 0.0, h + 0.002), 0.002, kTol);         // above the flat end
  EXPECT_NEAR(sd(0.0, -0.004, -h - 0.001), 0.001, kTol);       // below the other end
  EXPECT_NEAR(sd(r + 0.003, 0.0, h + 0.004), 0.005, kTol);     // beyond the rim (3-4-5)
  EXPECT_NEAR(sd(0.0, r + 0.002, 0.001), 0.002, kTol);         // beside the side
  EXPECT_NEAR(sd(0.6 * r, 0.8 * r, 0.0), 0.0, kTol);           // on the side
  EXPECT_NEAR(sd(0.0, 0.0, 0.0), -h, kTol);                    // centre: nearer the ends
  EXPECT_NEAR(sd(0.0, 0.0, h - 0.001), -0.001, kTol);
  EXPECT_NEAR(sd(r - 0.0005, 0.0, 0.0), -0.0005, kTol);
}

TEST(SignedDistance, RidgeBallRidgeTopSidesAndBody) {
  const ObjectGeometry g = build_object_geometry(ridge_ball(90.0));  // ridge along +y
  ASSERT_EQ(g.parts.size(), 2u);
  // above the ridge's top face (y = R + H), inside its 4 mm x 4 mm footprint
  EXPECT_NEAR(signed_distance_m(g, 0.0, kR + kH + 0.001, 0.0), 0.001, kTol);
  EXPECT_NEAR(signed_distance_m(g, 0.0015, kR + kH + 0.0005, -0.0015), 0.0005, kTol);
  EXPECT_NEAR(signed_distance_m(g, 0.0, kR + kH, 0.0), 0.0, kTol);
  // beside a side wall (x = w/2): 1 mm from the wall, 1.68 mm from the ball
  EXPECT_NEAR(signed_distance_m(g, 0.5 * kW + 0.001, kR + 0.0015, 0.0), 0.001, kTol);
  // beyond the ridge's z faces (z = ±w/2 on a sphere), over its top
  EXPECT_NEAR(signed_distance_m(g, 0.0, kR + 0.0025, 0.5 * kW + 0.001), 0.001, kTol);
  // beyond the top edge: 3-4-5 from the edge (x = w/2, y = R + H)
  EXPECT_NEAR(signed_distance_m(g, 0.5 * kW + 0.003, kR + kH + 0.004, 0.0), 0.005, kTol);
  // away from the ridge, the ball alone
  EXPECT_NEAR(signed_distance_m(g, 0.0, -kR - 0.002, 0.0), 0.002, kTol);
  EXPECT_NEAR(signed_distance_m(g, kR + 0.001, 0.0, 0.0), 0.001, kTol);
  // inside where body and ridge overlap: the deeper of the two parts' depths, here the ridge
  // box's inner face (the true depth below the union's surface is larger: a bound, as documented)
  const PrimitiveConfig& box = g.parts[1];
  const double y = kR - 0.0005;
  const double inner_face = box.X_OP.y_m - box.half_extents_m.x;  // the box's radial axis is y here
  const double inside = signed_distance_m(g, 0.0, y, 0.0);
  EXPECT_LT(inside, 0.0);
  EXPECT_NEAR(inside, std::min(-0.0005, -(y - inner_face)), kTol);
  EXPECT_LT(inside, -0.0005);  // deeper than the ball alone says
}

TEST(SignedDistance, ZeroOnTheExactTrueContour) {
  for (double angle : {90.0, 30.0, -135.0}) {
    const ObjectConfig o = ridge_ball(angle);
    const ObjectGeometry g = build_object_geometry(o);
    const TrueContour c = true_contour(o, 2e-4);
    for (const Vec2& p : c.points_O) ASSERT_NEAR(signed_distance_m(g, p.x, p.y, 0.0), 0.0, 1e-12);
  }
}

TEST(SignedDistance, SignLipschitzAndPreparedFieldAgree) {
  const ObjectGeometry g = build_object_geometry(ridge_ball(60.0));
  const ObjectDistanceField field(g);
  // membership by the parts' own definitions, independent of the distance formulas
  auto inside = [&](double x, double y, double z) {
    for (const PrimitiveConfig& p : g.parts) {
      const double c = std::cos(p.X_OP.theta_rad), s = std::sin(p.X_OP.theta_rad);
      const double dx = x - p.X_OP.x_m, dy = y - p.X_OP.y_m;
      const double xp = c * dx + s * dy, yp = -s * dx + c * dy;
      if (p.kind == PrimitiveKind::sphere && xp * xp + yp * yp + z * z < p.radius_m * p.radius_m) return true;
      if (p.kind == PrimitiveKind::box && std::abs(xp) < p.half_extents_m.x &&
          std::abs(yp) < p.half_extents_m.y && std::abs(z) < p.half_depth_m)
        return true;
    }
    return false;
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (int i = 0; i < 5000; ++i) {
    const double x = u(rng), y = u(rng), z = 0.3 * u(rng);
    const double d = signed_distance_m(g, x, y, z);
    EXPECT_EQ(d < 0.0, inside(x, y, z)) << x << " " << y << " " << z;
    EXPECT_NEAR(field.signed_distance_m(x, y, z), d, 1e-15);
    const double x2 = x + 0.1 * u(rng), y2 = y + 0.1 * u(rng), z2 = z + 0.1 * u(rng);
    const double dist = std::sqrt((x2 - x) * (x2 - x) + (y2 - y) * (y2 - y) + (z2 - z) * (z2 - z));
    EXPECT_LE(std::abs(signed_distance_m(g, x2, y2, z2) - d), dist + 1e-15);
  }
}

TEST(SignedDistance, OutsideEqualsBruteForceDistanceToTheContourInThePlane) {
  // In the plane z = 0 every part's section is its extreme section (parts are centred on
  // z = 0), so outside the object the 3-D distance is the 2-D distance to the cross-section.
  const ObjectConfig o = ridge_ball(90.0);
  const ObjectGeometry g = build_object_geometry(o);
  const TrueContour c = true_contour(o, 1e-5);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.035, 0.035);
  int checked = 0;
  while (checked < 40) {
    const double x = u(rng), y = u(rng);
    const double d = signed_distance_m(g, x, y, 0.0);
    if (d <= 0.0) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& p : c.points_O) best = std::min(best, std::hypot(p.x - x, p.y - y));
    EXPECT_NEAR(d, best, 1e-5) << x << " " << y;  // the sampling spacing bounds the brute force
    EXPECT_LE(d, best + 1e-15);
    ++checked;
  }
}

TEST(SignedDistance, NoPartsIsInfinitelyFar) {
  EXPECT_EQ(signed_distance_m(ObjectGeometry{}, 0.0, 0.0, 0.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace haptex
