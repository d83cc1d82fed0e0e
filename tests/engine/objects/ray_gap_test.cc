// ObjectDistanceField::ray_gap_m, the exact ray query the tactile array uses: the same root as the
// tactile model's marching on the signed distance (within its 1e-9 m tolerance) for rays from
// outside and inside, at every height, on every primitive kind, compounds, rotated parts and a
// meshed convex hull; closed-form answers for the sphere; misses and max_gap_m.
#include "objects/objects.h"

#include "geometry/mesh.h"

#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace haptex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

PrimitiveConfig part(PrimitiveKind kind, Pose2 X_OP) {
  PrimitiveConfig p;
  p.kind = kind;
  p.X_OP = X_OP;
  return p;
}

// The exact answer t is the first surface along the ray: the signed distance vanishes at p + t n,
// and every point strictly between p and p + t n lies on p's side of the surface.
void expect_first_surface(const ObjectDistanceField& field, double x, double y, double z, double nx, double ny,
                          double t, const std::string& what) {
  EXPECT_NEAR(field.signed_distance_m(x + t * nx, y + t * ny, z), 0.0, 1e-9) << what;
  const double side = field.signed_distance_m(x, y, z) > 0.0 ? 1.0 : -1.0;
  for (int k = 1; k < 64; ++k) {
    const double s = t * k / 64.0;
    EXPECT_GE(side * field.signed_distance_m(x + s * nx, y + s * ny, z), -1e-12) << what << " at " << s << " of " << t;
  }
}

// Random horizontal rays from points within 4 mm of the object's surface (inside and out), at
// heights |z| <= z_max_m: the exact query is the first surface along each ray, and the same root
// as the tactile model's marching (tactile::ray_gap_m) wherever marching converges on it. Marching
// does not converge on rays that creep along a wall (from outside it then reports a miss; from
// inside, where it returns its last point, it underestimates the depth), and its secant steps can
// jump past a thin stretch of the other side: those the exact query answers, and the counts are
// printed.
void expect_ray_gaps_match_marching(const ObjectDistanceField& field, double extent_m, double z_max_m,
                                    const std::string& what) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto sdf = [&field](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
  int hits_outside = 0, hits_inside = 0, misses = 0, creeping = 0, skipped = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = extent_m * unit(gen), y = extent_m * unit(gen), z = z_max_m * unit(gen);
    const double f = field.signed_distance_m(x, y, z);
    if (!(std::abs(f) < 0.004) || std::abs(f) < 1e-9) continue;  // pad points lie near the surface
    const double a = M_PI * (unit(gen) + 1.0);
    const double nx = std::cos(a), ny = std::sin(a);
    const double exact = field.ray_gap_m(x, y, z, nx, ny, 0.01);
    const double marched = tactile::ray_gap_m(sdf, x, y, z, nx, ny, 0.01);
    if (std::isinf(exact)) {
      EXPECT_GT(f, 0.0) << what << ": a ray from inside always leaves";
      EXPECT_TRUE(std::isinf(marched)) << what << " marched " << marched;
      ++misses;
      continue;
    }
    expect_first_surface(field, x, y, z, nx, ny, exact, what);
    const bool converged = std::isfinite(marched) && std::abs(sdf(x + marched * nx, y + marched * ny, z)) < 1e-9;
    if (!converged) {
      ++creeping;
      continue;
    }
    // the same root: marching stops within 1e-9 m of the surface in distance, which along a
    // glancing ray is 1e-9 / sin(incidence) in t; a different root is millimetres away. Marching's
    // secant steps can jump over a thin stretch on the other side of the surface (between the
    // ridge's wall and the ball, say) and converge on a later root: then the exact root must
    // really be crossed there (just beyond it the ray is on the other side).
    if (std::abs(exact - marched) > 1e-6) {
      const double beyond = exact + (exact > 0.0 ? 1e-6 : -1e-6);
      EXPECT_LT((f > 0.0 ? 1.0 : -1.0) * field.signed_distance_m(x + beyond * nx, y + beyond * ny, z), 0.0)
          << what << " at (" << x << ", " << y << ", " << z << ") dir " << a << ": exact " << exact << ", marched "
          << marched;
      EXPECT_GT(std::abs(marched), std::abs(exact)) << what;  // marching went past it, not short
      ++skipped;
      continue;
    }
    (f > 0.0 ? hits_outside : hits_inside) += 1;
  }
  EXPECT_GT(hits_outside, 200) << what;
  EXPECT_GT(hits_inside, 200) << what;
  EXPECT_GT(misses, 10) << what;  // some rays from outside pass the object
  std::printf("%s: %d hits from outside, %d from inside, %d misses; marching did not converge on %d rays and "
              "jumped past the first surface on %d\n",
              what.c_str(), hits_outside, hits_inside, misses, creeping, skipped);
}

TEST(RayGap, SphereHasTheClosedFormAnswers) {
  ObjectGeometry g;
  PrimitiveConfig s = part(PrimitiveKind::sphere, {0.001, -0.002, 0.0});
  s.radius_m = 0.02;
  g.parts.push_back(s);
  const ObjectDistanceField field(g);
  // from 5 mm outside straight at the centre: 5 mm
  EXPECT_NEAR(field.ray_gap_m(0.001 - 0.025, -0.002, 0.0, 1.0, 0.0, 0.01), 0.005, 1e-15);
  // inside at 17 mm from the centre on +x, n = +x: back along −x the surface is 37 mm away
  EXPECT_NEAR(field.ray_gap_m(0.001 + 0.017, -0.002, 0.0, 1.0, 0.0, 0.01), -0.037, 1e-15);
  // inside, n = −x (pointing at the centre): back along +x the surface is 3 mm away
  EXPECT_NEAR(field.ray_gap_m(0.001 + 0.017, -0.002, 0.0, -1.0, 0.0, 0.01), -0.003, 1e-15);
  // a chord at height z = 12 mm: the section's radius is 16 mm
  EXPECT_NEAR(field.ray_gap_m(0.001 - 0.02, -0.002, 0.012, 1.0, 0.0, 0.01), 0.004, 1e-15);
  // passing beside it, and beyond max_gap_m
  EXPECT_TRUE(std::isinf(field.ray_gap_m(0.001 - 0.03, 0.03, 0.0, 1.0, 0.0, 0.1)));
  EXPECT_TRUE(std::isinf(field.ray_gap_m(0.001 - 0.025, -0.002, 0.0, 1.0, 0.0, 0.004)));
  // pointing away
  EXPECT_TRUE(std::isinf(field.ray_gap_m(0.001 - 0.025, -0.002, 0.0, -1.0, 0.0, 0.01)));
}

TEST(RayGap, EveryPrimitiveAndCompoundMatchesMarching) {
  {
    ObjectGeometry g;
    PrimitiveConfig b = part(PrimitiveKind::box, {0.002, 0.001, 0.4});
    b.half_extents_m = {0.02, 0.012};
    b.half_depth_m = 0.006;
    g.parts.push_back(b);
    expect_ray_gaps_match_marching(ObjectDistanceField(g), 0.03, 0.008, "rotated box");
  }
  {
    ObjectGeometry g;
    PrimitiveConfig c = part(PrimitiveKind::cylinder, {-0.001, 0.0, 0.0});
    c.radius_m = 0.018;
    c.half_depth_m = 0.005;
    g.parts.push_back(c);
    expect_ray_gaps_match_marching(ObjectDistanceField(g), 0.025, 0.008, "cylinder");
  }
  {
    // the ridge ball as the object library builds it: a sphere and a box ridge overlapping it
    ObjectConfig o;
    o.shape = ObjectShape::sphere;
    o.radius_m = 0.023;
    SurfaceFeatureConfig f;
    f.angle_deg = 90.0;
    f.height_m = 0.003;
    f.width_m = 0.004;
    o.features.push_back(f);
    const ObjectGeometry g = build_object_geometry(o);
    ASSERT_GE(g.parts.size(), 2u);
    expect_ray_gaps_match_marching(ObjectDistanceField(g), 0.03, 0.008, "ridge ball");
  }
  {
    // overlapping parts whose stretches join: a bar of three boxes in a row, rotated
    ObjectGeometry g;
    for (int k = -1; k <= 1; ++k) {
      const double c = std::cos(0.3), s = std::sin(0.3);
      PrimitiveConfig b = part(PrimitiveKind::box, {0.015 * k * c, 0.015 * k * s, 0.3});
      b.half_extents_m = {0.009, 0.006};
      b.half_depth_m = 0.006;
      g.parts.push_back(b);
    }
    expect_ray_gaps_match_marching(ObjectDistanceField(g), 0.035, 0.008, "three overlapping boxes");
  }
}

TEST(RayGap, MeshHullMatchesMarching) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("haptex_raygap_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "ball.obj").string();
  std::ofstream(file) << to_obj({make_icosphere(0.02, 2)});
  ObjectConfig o;
  o.name = "meshed_ball";
  o.shape = ObjectShape::mesh;
  o.mesh.file = file;
  o.mass_kg = 0.03;
  const ObjectGeometry g = build_object_geometry(o);
  std::filesystem::remove_all(dir);
  expect_ray_gaps_match_marching(ObjectDistanceField(g), 0.025, 0.008, "icosphere hull");
}

}  // namespace
}  // namespace haptex
