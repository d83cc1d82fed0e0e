// build_object_geometry: parts, analytic mass properties of the primitives, the ridge ball's
// centre of mass and inertia (against an independent semi-analytic integral), and rejection of
// impossible or unsupported descriptions.
#include "objects/objects.h"

#include "core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace haptex {
namespace {

constexpr double kR = 0.023;
constexpr double kH = 0.003;
constexpr double kW = 0.004;

ObjectConfig ridge_ball(double angle_deg, FeatureKind kind = FeatureKind::ridge) {
  ObjectConfig o;
  o.shape = ObjectShape::sphere;
  o.radius_m = kR;
  o.mass_kg = 0.03;
  SurfaceFeatureConfig f;
  f.kind = kind;
  f.angle_deg = angle_deg;
  f.height_m = kH;
  f.width_m = kW;
  o.features.push_back(f);
  return o;
}

std::string config_error_text(const ObjectConfig& o) {
  try {
    build_object_geometry(o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ObjectGeometry, SphereIsOneSpherePartWithAnalyticInertia) {
  ObjectConfig o;
  o.shape = ObjectShape::sphere;
  o.radius_m = kR;
  o.mass_kg = 0.03;
  const ObjectGeometry g = build_object_geometry(o);
  ASSERT_EQ(g.parts.size(), 1u);
  EXPECT_EQ(g.parts[0].kind, PrimitiveKind::sphere);
  EXPECT_EQ(g.parts[0].radius_m, kR);
  EXPECT_EQ(g.mass_kg, 0.03);
  EXPECT_EQ(g.com_O.x, 0.0);
  EXPECT_EQ(g.com_O.y, 0.0);
  EXPECT_DOUBLE_EQ(g.inertia_zz_kg_m2, 0.4 * 0.03 * kR * kR);
  EXPECT_DOUBLE_EQ(g.bounding_radius_m, kR);
  EXPECT_DOUBLE_EQ(g.volume_m3, 4.0 / 3.0 * kPi * kR * kR * kR);
}

TEST(ObjectGeometry, DiscIsACylinderPart) {
  ObjectConfig o;
  o.shape = ObjectShape::disc;
  o.radius_m = 0.04;
  o.depth_m = 0.01;
  o.mass_kg = 0.2;
  const ObjectGeometry g = build_object_geometry(o);
  ASSERT_EQ(g.parts.size(), 1u);
  EXPECT_EQ(g.parts[0].kind, PrimitiveKind::cylinder);
  EXPECT_EQ(g.parts[0].half_depth_m, 0.005);
  EXPECT_DOUBLE_EQ(g.inertia_zz_kg_m2, 0.5 * 0.2 * 0.04 * 0.04);
  EXPECT_DOUBLE_EQ(g.bounding_radius_m, std::hypot(0.04, 0.005));
}

TEST(ObjectGeometry, BoxAndBarAreBoxParts) {
  for (ObjectShape shape : {ObjectShape::box, ObjectShape::bar}) {
    ObjectConfig o;
    o.shape = shape;
    o.size_m = {0.06, 0.02};
    o.depth_m = 0.03;
    o.mass_kg = 0.1;
    const ObjectGeometry g = build_object_geometry(o);
    ASSERT_EQ(g.parts.size(), 1u);
    EXPECT_EQ(g.parts[0].kind, PrimitiveKind::box);
    EXPECT_EQ(g.parts[0].half_extents_m.x, 0.03);
    EXPECT_EQ(g.parts[0].half_extents_m.y, 0.01);
    EXPECT_EQ(g.parts[0].half_depth_m, 0.015);
    EXPECT_DOUBLE_EQ(g.inertia_zz_kg_m2, 0.1 * (0.06 * 0.06 + 0.02 * 0.02) / 12.0);
    EXPECT_DOUBLE_EQ(g.bounding_radius_m, std::sqrt(0.03 * 0.03 + 0.01 * 0.01 + 0.015 * 0.015));
  }
}

// Independent oracle for the ridge ball: in the ridge frame (u radial, t across, z), the part of
// the box outside the sphere is, over each (t, z), the radial interval [sqrt(R² − t² − z²), R + h]
// (the box's inner face is inside the sphere). Its u-integrals are analytic; the (t, z) integrand
// is smooth, so composite Simpson converges fast.
struct RidgeExtra {
  double volume = 0.0;    // ∫ dV
  double moment_u = 0.0;  // ∫ u dV
  double inertia = 0.0;   // ∫ (u² + t²) dV
};

RidgeExtra ridge_extra(double half_t, double half_z) {
  const int n = 400;  // even
  RidgeExtra e;
  const double ht = 2 * half_t / n;
  const double hz = 2 * half_z / n;
  const double u1 = kR + kH;
  for (int i = 0; i <= n; ++i) {
    const double t = -half_t + ht * i;
    const double wt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    for (int j = 0; j <= n; ++j) {
      const double z = -half_z + hz * j;
      const double wz = (j == 0 || j == n) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      const double u0 = std::sqrt(kR * kR - t * t - z * z);
      const double w = wt * wz * ht * hz / 9.0;
      e.volume += w * (u1 - u0);
      e.moment_u += w * 0.5 * (u1 * u1 - u0 * u0);
      e.inertia += w * ((u1 * u1 * u1 - u0 * u0 * u0) / 3.0 + t * t * (u1 - u0));
    }
  }
  return e;
}

TEST(ObjectGeometry, RidgeBallPartsAndCentreOfMass) {
  const double angle = 30.0;
  const ObjectGeometry g = build_object_geometry(ridge_ball(angle));
  ASSERT_EQ(g.parts.size(), 2u);
  EXPECT_EQ(g.parts[0].kind, PrimitiveKind::sphere);
  const PrimitiveConfig& ridge = g.parts[1];
  EXPECT_EQ(ridge.kind, PrimitiveKind::box);
  EXPECT_DOUBLE_EQ(ridge.half_extents_m.y, kW / 2);
  EXPECT_DOUBLE_EQ(ridge.half_depth_m, kW / 2);
  EXPECT_DOUBLE_EQ(ridge.X_OP.theta_rad, deg_to_rad(angle));
  // outer face at R + h; all eight corners of the inner face strictly inside the sphere
  const double r_centre = std::hypot(ridge.X_OP.x_m, ridge.X_OP.y_m);
  EXPECT_NEAR(r_centre + ridge.half_extents_m.x, kR + kH, 1e-15);
  const double r_in = r_centre - ridge.half_extents_m.x;
  EXPECT_LT(std::sqrt(r_in * r_in + kW * kW / 4 + ridge.half_depth_m * ridge.half_depth_m), kR);
  EXPECT_GT(r_in, 0.0);

  const RidgeExtra e = ridge_extra(kW / 2, ridge.half_depth_m);
  const double v_sphere = 4.0 / 3.0 * kPi * kR * kR * kR;
  const double v = v_sphere + e.volume;
  const double com_u = e.moment_u / v;
  EXPECT_NEAR(g.volume_m3, v, 1e-12 * v);
  EXPECT_NEAR(g.com_O.x, com_u * std::cos(deg_to_rad(angle)), 1e-12);
  EXPECT_NEAR(g.com_O.y, com_u * std::sin(deg_to_rad(angle)), 1e-12);
  EXPECT_GT(com_u, 1e-5);  // the shift is small but real: ~23 µm for the paper's ridge
  EXPECT_LT(com_u, 1e-4);
  const double i_per_rho = 0.4 * kR * kR * v_sphere + e.inertia - v * com_u * com_u;
  const double inertia = 0.03 * i_per_rho / v;
  EXPECT_NEAR(g.inertia_zz_kg_m2, inertia, 1e-9 * inertia);
  EXPECT_NEAR(g.bounding_radius_m, std::sqrt((kR + kH) * (kR + kH) + kW * kW / 4 + kW * kW / 4), 1e-15);
}

TEST(ObjectGeometry, RidgeDiscRunsAcrossTheDisc) {
  ObjectConfig o = ridge_ball(90.0);
  o.shape = ObjectShape::disc;
  o.depth_m = 0.01;
  const ObjectGeometry g = build_object_geometry(o);
  ASSERT_EQ(g.parts.size(), 2u);
  EXPECT_EQ(g.parts[0].kind, PrimitiveKind::cylinder);
  EXPECT_EQ(g.parts[1].half_depth_m, 0.005);
  // extra volume is a prism: w × depth × (R + h − area-weighted circle height), COM along +y
  EXPECT_NEAR(g.com_O.x, 0.0, 1e-15);
  EXPECT_GT(g.com_O.y, 0.0);
  const double segment_area = kR * kR * std::asin(kW / (2 * kR)) - (kW / 2) * std::sqrt(kR * kR - kW * kW / 4);
  const double extra_area = kW * (kR + kH - std::sqrt(kR * kR - kW * kW / 4)) - segment_area;
  EXPECT_NEAR(g.volume_m3, (kPi * kR * kR + extra_area) * 0.01, 1e-12 * g.volume_m3);
}

TEST(ObjectGeometry, CompoundUsesTheGivenParts) {
  ObjectConfig o;
  o.shape = ObjectShape::compound;
  PrimitiveConfig a;
  a.kind = PrimitiveKind::box;
  a.half_extents_m = {0.02, 0.01};
  a.half_depth_m = 0.01;
  a.X_OP = {0.01, 0.005, 0.0};
  o.parts = {a};
  o.mass_kg = 0.5;
  const ObjectGeometry g = build_object_geometry(o);
  ASSERT_EQ(g.parts.size(), 1u);
  // one offset box: COM at its centre, inertia about the COM as for a centred box
  EXPECT_NEAR(g.com_O.x, 0.01, 1e-14);
  EXPECT_NEAR(g.com_O.y, 0.005, 1e-14);
  EXPECT_NEAR(g.inertia_zz_kg_m2, 0.5 * (0.04 * 0.04 + 0.02 * 0.02) / 12.0, 1e-12 * g.inertia_zz_kg_m2);
}

TEST(ObjectGeometry, GrooveIsRejectedWithAClearMessage) {
  const ObjectConfig o = ridge_ball(90.0, FeatureKind::groove);
  EXPECT_THROW(build_object_geometry(o), ConfigError);
  EXPECT_THROW(true_contour(o), ConfigError);
  const std::string text = config_error_text(o);
  EXPECT_NE(text.find("object.features[0].kind"), std::string::npos) << text;
  EXPECT_NE(text.find("grooves need mesh geometry, not yet supported"), std::string::npos) << text;
}

TEST(ObjectGeometry, ImpossibleDescriptionsAreRejected) {
  ObjectConfig wide = ridge_ball(90.0);
  wide.features[0].width_m = 0.03;  // wider than the ball's radius
  EXPECT_NE(config_error_text(wide).find("object.features[0].width_m"), std::string::npos);

  ObjectConfig tall = ridge_ball(90.0);
  tall.features[0].height_m = 0.0;
  EXPECT_NE(config_error_text(tall).find("object.features[0].height_m"), std::string::npos);

  ObjectConfig overlapping = ridge_ball(90.0);
  overlapping.features.push_back(overlapping.features[0]);
  overlapping.features[1].angle_deg = 95.0;  // 5° apart; each ridge spans ±asin(2/23) = ±5°
  EXPECT_NE(config_error_text(overlapping).find("overlap"), std::string::npos);

  ObjectConfig square;
  square.shape = ObjectShape::box;
  square.features = ridge_ball(0.0).features;
  EXPECT_NE(config_error_text(square).find("object.features"), std::string::npos);

  ObjectConfig no_radius;
  no_radius.radius_m = -1.0;
  no_radius.mass_kg = 0.0;
  const std::string both = config_error_text(no_radius);
  EXPECT_NE(both.find("object.radius_m"), std::string::npos);
  EXPECT_NE(both.find("object.mass_kg"), std::string::npos);  // every problem, not just the first

  ObjectConfig empty_compound;
  empty_compound.shape = ObjectShape::compound;
  EXPECT_NE(config_error_text(empty_compound).find("object.parts"), std::string::npos);
}

}  // namespace
}  // namespace haptex
