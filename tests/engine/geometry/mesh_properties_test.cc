// Mass properties, checks and plane sections of meshed primitives against analytic values.
#include "geometry/mesh.h"

#include "engine/geometry/mesh_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace haptex {
namespace {

using test::translated;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(MeshMass, BoxIsExact) {
  const double a = 0.04, b = 0.02, c = 0.03;  // full sizes
  TriangleMesh m = translated(make_box_mesh(a / 2, b / 2, c / 2), 0.01, -0.02, 0.005);
  const MeshMassProperties mp = mesh_mass_properties(m);
  EXPECT_NEAR(mp.volume_m3, a * b * c, 1e-15);
  EXPECT_NEAR(mp.com_m.x, 0.01, 1e-15);
  EXPECT_NEAR(mp.com_m.y, -0.02, 1e-15);
  EXPECT_NEAR(mp.com_m.z, 0.005, 1e-15);
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, (a * a + b * b) / 12.0), 1e-12);
}

TEST(MeshMass, FlippedMeshGivesTheSameSolid) {
  TriangleMesh m = make_box_mesh(0.01, 0.02, 0.03);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const MeshMassProperties mp = mesh_mass_properties(m);
  EXPECT_NEAR(mp.volume_m3, 0.02 * 0.04 * 0.06, 1e-15);
  EXPECT_LT(inspect_mesh(m).signed_volume_m3, 0.0);
}

TEST(MeshMass, IcosphereConvergesToTheSphere) {
  const double r = 0.023;
  double last_err = 1.0;
  for (int sub : {3, 4, 5}) {
    const MeshMassProperties mp = mesh_mass_properties(make_icosphere(r, sub));
    const double ev = rel(mp.volume_m3, 4.0 / 3.0 * kPi * r * r * r);
    const double ei = rel(mp.inertia_zz_per_kg_m2, 0.4 * r * r);
    RecordProperty("icosphere_sub" + std::to_string(sub) + "_volume_err", std::to_string(ev));
    RecordProperty("icosphere_sub" + std::to_string(sub) + "_izz_err", std::to_string(ei));
    EXPECT_LT(ev, last_err);
    last_err = ev;
    EXPECT_LT(std::abs(mp.com_m.x) + std::abs(mp.com_m.y) + std::abs(mp.com_m.z), 1e-15);
  }
  const MeshMassProperties mp = mesh_mass_properties(make_icosphere(r, 5));
  EXPECT_LT(rel(mp.volume_m3, 4.0 / 3.0 * kPi * r * r * r), 1e-3);
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, 0.4 * r * r), 2e-3);
}

TEST(MeshMass, CylinderMatchesItsPrismAndTheCylinder) {
  const double r = 0.033, h = 0.05;
  const int n = 256;
  const MeshMassProperties mp = mesh_mass_properties(make_cylinder_mesh(r, h, n));
  // exact for the regular n-gon prism
  const double area = 0.5 * n * r * r * std::sin(2.0 * kPi / n);
  EXPECT_LT(rel(mp.volume_m3, area * 2 * h), 1e-12);
  const double izz_polygon = r * r / 6.0 * (1.0 + 2.0 * std::cos(kPi / n) * std::cos(kPi / n));
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, izz_polygon), 1e-12);
  // and close to the round cylinder
  EXPECT_LT(rel(mp.volume_m3, kPi * r * r * 2 * h), 2e-4);
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, 0.5 * r * r), 2e-4);
}

TEST(MeshMass, ZeroVolumeIsRefused) {
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_THROW(mesh_mass_properties(flat), std::invalid_argument);
}

TEST(MeshInspect, ClosedOpenAndFlipped) {
  TriangleMesh box = make_box_mesh(0.01, 0.01, 0.01);
  MeshReport r = inspect_mesh(box);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.consistent_orientation);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_GT(r.signed_volume_m3, 0.0);
  EXPECT_DOUBLE_EQ(r.max_size_m(), 0.02);

  TriangleMesh open = box;
  open.triangles.pop_back();
  r = inspect_mesh(open);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 3u);

  TriangleMesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  std::swap(flipped.triangles[1][1], flipped.triangles[1][2]);  // the whole -z face
  r = inspect_mesh(flipped);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.consistent_orientation);
  EXPECT_EQ(r.inconsistent_edges, 4u);

  TriangleMesh degenerate = box;
  degenerate.triangles.push_back({0, 0, 1});
  EXPECT_EQ(inspect_mesh(degenerate).degenerate_triangles, 1u);
}

TEST(MeshWeld, SplitVerticesAreJoined) {
  TriangleMesh box = make_box_mesh(0.01, 0.01, 0.01);
  TriangleMesh split;  // every triangle with its own three vertices, as an STL has them
  for (const auto& t : box.triangles) {
    const uint32_t b = static_cast<uint32_t>(split.vertices.size());
    for (uint32_t k : t) split.vertices.push_back(box.vertices[k]);
    split.triangles.push_back({b, b + 1, b + 2});
  }
  EXPECT_FALSE(inspect_mesh(split).closed);
  const TriangleMesh welded = weld_vertices(split);
  EXPECT_EQ(welded.vertices.size(), 8u);
  EXPECT_TRUE(inspect_mesh(welded).closed);
}

struct SliceStats {
  double mean_radius = 0, max_radius_err = 0, mean_curvature = 0, max_curvature_err = 0;
};

SliceStats slice_stats(const TriangleMesh& m, double r, double z = 0.0) {
  const MeshSection s = slice_mesh(m, z);
  EXPECT_EQ(s.loops.size(), 1u);
  EXPECT_EQ(s.open_chains, 0u);
  EXPECT_GT(polygon_area(s.loops.at(0)), 0.0);
  const SampledLoop c = resample_loop(s.loops.at(0), 1e-4);
  SliceStats st;
  const double rz = std::sqrt(r * r - z * z);
  for (size_t i = 0; i < c.points.size(); ++i) {
    const double rho = std::hypot(c.points[i].x, c.points[i].y);
    st.mean_radius += rho / static_cast<double>(c.points.size());
    st.max_radius_err = std::max(st.max_radius_err, std::abs(rho - rz));
    st.mean_curvature += c.curvature_1_m[i] / static_cast<double>(c.points.size());
    st.max_curvature_err = std::max(st.max_curvature_err, std::abs(c.curvature_1_m[i] - 1.0 / rz) * rz);
    // outward normal close to radial
    EXPECT_GT(c.normals[i].x * c.points[i].x / rho + c.normals[i].y * c.points[i].y / rho, 0.99);
  }
  // sample 0 on the +x axis
  EXPECT_NEAR(c.points[0].y, 0.0, 1e-12);
  EXPECT_GT(c.points[0].x, 0.0);
  return st;
}

TEST(MeshSlice, SphereSectionHasTheRadiusAndCurvature) {
  const double r = 0.023;
  const SliceStats st = slice_stats(make_icosphere(r, 5), r);
  RecordProperty("sphere_mean_radius_err_m", std::to_string(st.mean_radius - r));
  RecordProperty("sphere_max_radius_err_m", std::to_string(st.max_radius_err));
  RecordProperty("sphere_mean_curvature_rel_err", std::to_string(st.mean_curvature * r - 1.0));
  RecordProperty("sphere_max_curvature_rel_err", std::to_string(st.max_curvature_err));
  EXPECT_LT(std::abs(st.mean_radius - r), 0.002 * r);
  EXPECT_LT(st.max_radius_err, 0.004 * r);
  EXPECT_LT(std::abs(st.mean_curvature * r - 1.0), 0.01);
  EXPECT_LT(st.max_curvature_err, 0.1);
}

TEST(MeshSlice, SphereSectionOffTheEquator) {
  const double r = 0.023;
  const SliceStats st = slice_stats(make_icosphere(r, 5), r, 0.01);
  const double rz = std::sqrt(r * r - 0.01 * 0.01);
  EXPECT_LT(std::abs(st.mean_radius - rz), 0.004 * rz);
  EXPECT_LT(std::abs(st.mean_curvature * rz - 1.0), 0.02);
}

TEST(MeshSlice, CylinderSectionHasTheRadiusAndCurvature) {
  const double r = 0.033;
  const SliceStats st = slice_stats(make_cylinder_mesh(r, 0.05, 256), r);
  RecordProperty("cylinder_max_radius_err_m", std::to_string(st.max_radius_err));
  RecordProperty("cylinder_max_curvature_rel_err", std::to_string(st.max_curvature_err));
  EXPECT_LT(st.max_radius_err, 1e-4 * r);
  EXPECT_LT(st.max_curvature_err, 0.01);
}

// Slab planes: the pads' slab |z| <= 8 mm, then 16 mm slabs outward, the ends at the mesh's own
// extent; an end slab thinner than a quarter of the thickness joins its neighbour.
TEST(MeshSlabs, PlanesCentreOnThePadsSlabAndStepOutward) {
  const std::vector<double> a = slab_planes(-0.05, 0.05, 0.008, 0.016);
  const std::vector<double> want = {-0.05, -0.04, -0.024, -0.008, 0.008, 0.024, 0.04, 0.05};
  ASSERT_EQ(a.size(), want.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], want[i], 1e-15) << i;
  // 0.043 - 0.040 = 3 mm < 4 mm: the last slab runs 24 to 43 mm
  const std::vector<double> b = slab_planes(-0.05, 0.043, 0.008, 0.016);
  EXPECT_NEAR(b[b.size() - 2], 0.024, 1e-15);
  EXPECT_EQ(b.back(), 0.043);
  // a mesh wholly above the hand plane: the same grid from its end
  const std::vector<double> c = slab_planes(0.01, 0.05, 0.008, 0.016);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 0.01);
  EXPECT_NEAR(c[1], 0.024, 1e-15);
  EXPECT_NEAR(c[2], 0.04, 1e-15);
  EXPECT_EQ(c[3], 0.05);
  EXPECT_THROW(slab_planes(0.0, 0.01, 0.008, 0.0), std::invalid_argument);
}

// A slab's points: the edge crossings on its planes (a box taller than the slab has no vertex in
// it) span exactly the box's section at each plane.
TEST(MeshSlabs, PointsOfASlabThroughABoxAreItsSectionOnBothPlanes) {
  const std::vector<Vec3> pts = slab_points(make_box_mesh(0.02, 0.01, 0.03), -0.008, 0.008);
  ASSERT_FALSE(pts.empty());
  double x_max = 0, y_max = 0;
  int corners = 0;
  for (const Vec3& p : pts) {
    EXPECT_NEAR(std::abs(p.z), 0.008, 1e-15);
    EXPECT_LE(std::abs(p.x), 0.02 + 1e-15);
    EXPECT_LE(std::abs(p.y), 0.01 + 1e-15);
    x_max = std::max(x_max, std::abs(p.x));
    y_max = std::max(y_max, std::abs(p.y));
    if (std::abs(std::abs(p.x) - 0.02) < 1e-15 && std::abs(std::abs(p.y) - 0.01) < 1e-15) ++corners;
  }
  EXPECT_GE(corners, 8);  // the four vertical edges, on both planes
  // a slab that holds the top's 4 vertices keeps them (with the crossings at z = 25 mm); one
  // beyond the mesh has no points
  int top = 0;
  for (const Vec3& p : slab_points(make_box_mesh(0.02, 0.01, 0.03), 0.025, 0.04)) top += p.z == 0.03 ? 1 : 0;
  EXPECT_EQ(top, 4);
  EXPECT_TRUE(slab_points(make_box_mesh(0.02, 0.01, 0.03), 0.04, 0.05).empty());
}

TEST(MeshSlice, BoxSectionIsFlatWithFourCorners) {
  const SampledLoop c = resample_loop(slice_mesh(make_box_mesh(0.02, 0.01, 0.01)).loops.at(0), 1e-4);
  EXPECT_NEAR(c.perimeter_m, 0.12, 1e-12);
  // Σ κ Δs = 2π only in the limit of the fit; the flat middles read exactly 0
  size_t flat = 0;
  for (size_t i = 0; i < c.points.size(); ++i) {
    const bool far_from_corner = std::abs(std::abs(c.points[i].x) - 0.02) > 0.003 &&
                                 std::abs(std::abs(c.points[i].y) - 0.01) > 0.003;
    (void)far_from_corner;
    const bool mid_edge = (std::abs(c.points[i].x) < 0.015 || std::abs(c.points[i].y) < 0.006);
    if (mid_edge) {
      ++flat;
      EXPECT_EQ(c.curvature_1_m[i], 0.0) << i;
    }
  }
  EXPECT_GT(flat, 600u);
}

}  // namespace
}  // namespace haptex
