// Exact signed distance to convex-hull parts (mesh objects; ConvexHullShape in objects.h):
//  - the hull of a box's corners (plus face, edge and interior points and duplicates) has the
//    box's exact distance, faces, edges and corners, inside and outside;
//  - outside, the pruned search equals the minimum over every face triangle (brute force);
//  - a meshed sphere (icosphere) lies between the sphere and the sphere shrunk to its inradius,
//    so d_sphere <= d_hull <= d_sphere + (R − inradius), and the gap closes as the mesh refines;
//  - a mesh object built from an OBJ file (build_object_geometry) carries the hull, and both
//    signed_distance_m and ObjectDistanceField see it; a tactile ray on it finds the surface.
#include "objects/objects.h"

#include "geometry/mesh.h"

#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace haptex {
namespace {

double box_sdf(double hx, double hy, double hz, double x, double y, double z) {
  const double ex = std::abs(x) - hx, ey = std::abs(y) - hy, ez = std::abs(z) - hz;
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0), oz = std::max(ez, 0.0);
  return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max({ex, ey, ez}), 0.0);
}

TEST(ConvexHullDistance, BoxHullHasTheBoxsExactDistance) {
  const double hx = 0.02, hy = 0.01, hz = 0.015;
  std::vector<Vec3> points = make_box_mesh(hx, hy, hz).vertices;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) points.push_back({hx * unit(rng), hy * unit(rng), hz * unit(rng)});  // inside
  for (int i = 0; i < 50; ++i) points.push_back({hx, hy * unit(rng), hz * unit(rng)});   // on a face
  for (int i = 0; i < 20; ++i) points.push_back({hx * unit(rng), -hy, hz});               // on an edge
  points.push_back(points[0]);                                                            // duplicates
  points.push_back(points[3]);
  const ConvexHullShape hull = convex_hull_shape(points);
  EXPECT_GE(hull.offset.size(), 12u);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.06 * unit(rng), y = 0.05 * unit(rng), z = 0.05 * unit(rng);
    worst = std::max(worst, std::abs(hull.signed_distance_m(x, y, z) - box_sdf(hx, hy, hz, x, y, z)));
  }
  EXPECT_LT(worst, 1e-15);
  // corners, edges, faces exactly
  EXPECT_NEAR(hull.signed_distance_m(hx + 0.003, hy + 0.004, 0.0), 0.005, 1e-16);
  EXPECT_NEAR(hull.signed_distance_m(hx + 0.001, hy + 0.002, hz + 0.002), 0.003, 1e-16);
  EXPECT_NEAR(hull.signed_distance_m(0.0, 0.0, 0.0), -hy, 1e-16);
}

TEST(ConvexHullDistance, PrunedSearchEqualsBruteForceOverEveryFace) {
  const TriangleMesh sphere = make_icosphere(0.023, 2);
  const ConvexHullShape hull = convex_hull_shape(sphere.vertices);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> radius(0.0231, 0.06);
  for (int i = 0; i < 400; ++i) {
    double x = g(rng), y = g(rng), z = g(rng);
    const double s = radius(rng) / std::sqrt(x * x + y * y + z * z);
    x *= s;
    y *= s;
    z *= s;
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : hull.triangles) {
      // a dense sample of each triangle bounds its distance from above; the exact value is its min
      for (int a = 0; a <= 24; ++a) {
        for (int b = 0; a + b <= 24; ++b) {
          const double u = a / 24.0, v = b / 24.0, w = 1.0 - u - v;
          const double px = u * t[0].x + v * t[1].x + w * t[2].x, py = u * t[0].y + v * t[1].y + w * t[2].y,
                       pz = u * t[0].z + v * t[1].z + w * t[2].z;
          brute = std::min(brute, std::sqrt((x - px) * (x - px) + (y - py) * (y - py) + (z - pz) * (z - pz)));
        }
      }
    }
    const double d = hull.signed_distance_m(x, y, z);
    ASSERT_LE(d, brute + 1e-15) << i;  // never above a point of the surface
    // within the sampling's resolution of it (largest triangle edge 4.5 mm / 24)
    ASSERT_GE(d, brute - 2e-4) << i;
  }
}

// The icosphere's vertices lie on the sphere, so its hull is inside the sphere and contains the
// sphere of radius `inradius` (the smallest face-plane distance from the centre).
TEST(ConvexHullDistance, MeshedSphereIsWithinItsSagittaOfTheAnalyticDistance) {
  const double R = 0.023;
  double previous_gap = 1.0;
  for (const int subdivisions : {2, 3, 4}) {
    const ConvexHullShape hull = convex_hull_shape(make_icosphere(R, subdivisions).vertices);
    double inradius = R;
    for (const double o : hull.offset) inradius = std::min(inradius, o);
    const double sagitta = R - inradius;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> radius(0.0, 2.0 * R);
    double worst_low = 0.0, worst_high = 0.0;
    for (int i = 0; i < 5000; ++i) {
      double x = g(rng), y = g(rng), z = g(rng);
      const double r = radius(rng), s = r / std::sqrt(x * x + y * y + z * z);
      const double d = hull.signed_distance_m(x * s, y * s, z * s);
      worst_low = std::max(worst_low, (r - R) - d);
      worst_high = std::max(worst_high, d - (r - R) - sagitta);
    }
    std::printf("[ icosphere %d ] %zu faces, sagitta %.2e m, below sphere %.1e m, above bound %.1e m\n",
                subdivisions, hull.offset.size(), sagitta, worst_low, worst_high);
    EXPECT_EQ(hull.offset.size(), 20u * (1u << (2 * subdivisions)));
    EXPECT_LE(worst_low, 1e-15);   // d_hull >= d_sphere
    EXPECT_LE(worst_high, 1e-15);  // d_hull <= d_sphere + sagitta
    EXPECT_LT(sagitta, 0.3 * previous_gap);  // refining by 2 cuts the sagitta by about 4
    previous_gap = sagitta;
  }
}

TEST(ConvexHullDistance, DegenerateInputIsRefused) {
  EXPECT_THROW(convex_hull_shape({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(convex_hull_shape({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}}),
               std::invalid_argument);  // coplanar
  EXPECT_THROW(convex_hull_shape({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}), std::invalid_argument);
}

TEST(ConvexHullDistance, MeshObjectCarriesItsHullIntoBothDistances) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("haptex_hull_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "ball.obj").string();
  const double R = 0.023;
  std::ofstream(file) << to_obj({make_icosphere(R, 3)});
  ObjectConfig o;
  o.name = "meshed_ball";
  o.shape = ObjectShape::mesh;
  o.mesh.file = file;
  o.mass_kg = 0.03;
  ObjectGeometry g = build_object_geometry(o);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(g.parts.size(), 1u);
  EXPECT_TRUE(g.hulls.empty());  // built on request only
  EXPECT_TRUE(std::isinf(signed_distance_m(g, 0.0, 0.0, 0.0)));
  const ObjectDistanceField field(g);  // builds its own
  add_hull_shapes(g);
  ASSERT_EQ(g.hulls.size(), 1u);
  ASSERT_FALSE(g.hulls[0].empty());
  const ObjectDistanceField copy = field;  // copies keep their own hulls
  double inradius = R;
  for (const double off : g.hulls[0].offset) inradius = std::min(inradius, off);
  for (const Vec3 p : {Vec3{0.03, 0.0, 0.0}, Vec3{0.0, -0.01, 0.002}, Vec3{-0.02, 0.015, -0.004}}) {
    const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    const double d = signed_distance_m(g, p.x, p.y, p.z);
    // assimp reads coordinates in single precision: vertices off the sphere by up to ~R·6e-8
    EXPECT_GE(d, r - R - 5e-9) << d - (r - R);
    EXPECT_LE(d, r - inradius + 5e-9) << d - (r - inradius);
    EXPECT_EQ(field.signed_distance_m(p.x, p.y, p.z), d) << g.parts[0].X_OP.x_m << " " << g.parts[0].X_OP.y_m;
    EXPECT_EQ(copy.signed_distance_m(p.x, p.y, p.z), d);
  }
  // a pad ray from 1 mm outside toward the centre meets the mesh within its sagitta of the sphere
  auto sdf = [&field](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
  const double gap = tactile::ray_gap_m(sdf, -(R + 0.001), 0.0004, 0.0, 1.0, 0.0, 0.01);
  const double sphere_gap = (R + 0.001) - std::sqrt(R * R - 0.0004 * 0.0004);
  EXPECT_GE(gap, sphere_gap - 5e-9);
  EXPECT_LE(gap, sphere_gap + (R - inradius) * 1.01 + 5e-9);
}

}  // namespace
}  // namespace haptex
