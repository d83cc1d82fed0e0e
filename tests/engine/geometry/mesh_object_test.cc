// Mesh objects end to end: ObjectConfig{shape: mesh} -> ObjectGeometry (convex parts, mass
// properties), the true contour from the section, and a concave object resting in the world.
#include "objects/objects.h"

#include "core/errors.h"
#include "engine/geometry/mesh_test_util.h"
#include "engine/world/world_test_scenes.h"
#include "geometry/mesh.h"
#include "world/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace haptex {
namespace {

using test::extrude;
using test::ScratchDir;
using test::translated;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// An L: a 40 x 10 mm foot along x and a 10 x 30 mm post on its left end, 20 mm deep (|z| <= 10 mm).
const std::vector<Vec2> kL = {{-0.02, -0.02}, {0.02, -0.02}, {0.02, -0.01}, {-0.01, -0.01},
                              {-0.01, 0.02},  {-0.02, 0.02}};
constexpr double kHz = 0.01;

// The L as one closed mesh (fanned from its reflex corner) and as two convex pieces.
struct LFiles {
  std::string visual;
  std::string pieces;
};
LFiles write_l(const ScratchDir& dir) {
  const TriangleMesh foot = make_box_mesh(0.02, 0.005, kHz);
  const TriangleMesh post = make_box_mesh(0.005, 0.015, kHz);
  return {dir.write("l.obj", to_obj({extrude(kL, kHz, 3)})),
          dir.write("l_pieces.obj", to_obj({translated(foot, 0.0, -0.015, 0.0), translated(post, -0.015, 0.005, 0.0)}))};
}

ObjectConfig mesh_object(const std::string& file) {
  ObjectConfig o;
  o.name = "mesh";
  o.shape = ObjectShape::mesh;
  o.mesh.file = file;
  o.mass_kg = 0.05;
  return o;
}

TEST(MeshObject, SphereMassPropertiesAndContour) {
  ScratchDir dir("sphere_obj");
  ObjectConfig o = mesh_object(dir.write("s.obj", to_obj({make_icosphere(23.0, 5)})));
  o.mesh.units = MeshUnits::mm;
  const ObjectGeometry g = build_object_geometry(o);
  const double r = 0.023;
  ASSERT_EQ(g.parts.size(), 1u);
  EXPECT_EQ(g.parts[0].kind, PrimitiveKind::convex_hull);
  EXPECT_NEAR(g.volume_m3 / (4.0 / 3.0 * kPi * r * r * r), 1.0, 1e-3);
  EXPECT_NEAR(g.inertia_zz_kg_m2 / (0.4 * 0.05 * r * r), 1.0, 2e-3);
  EXPECT_NEAR(g.com_O.x, 0.0, 1e-9);
  EXPECT_NEAR(g.bounding_radius_m, r, 1e-6);
  const TrueContour c = true_contour(o);
  EXPECT_NEAR(c.perimeter_m / (2 * kPi * r), 1.0, 1e-3);
  EXPECT_NEAR(c.sample_spacing_m, 1e-4, 1e-6);
  for (size_t i = 0; i < c.points_O.size(); ++i) {
    EXPECT_NEAR(std::hypot(c.points_O[i].x, c.points_O[i].y), r, 1e-4);
    EXPECT_NEAR(c.curvature_1_m[i] * r, 1.0, 0.03) << i;
  }
  EXPECT_TRUE(c.features.empty());
  double len = 0.0;
  for (const ContourPiece& p : c.pieces) len += p.length_m;
  EXPECT_NEAR(len, c.perimeter_m, 1e-12);
}

// A mesh that is no prism: the pads (16 mm deep, centred on z = 0) touch a sphere whose centre
// lies 5 mm above the hand plane on its equator, so the true contour is the 20 mm circle, not
// the section at z = 0 (sqrt(20^2 - 5^2) = 19.36 mm). A sphere 12 mm up reaches the slab's top,
// z = 8 mm: sqrt(20^2 - 4^2) = 19.60 mm.
TEST(MeshObject, TheContourOfAMeshIsTheOutlineOfThePadsSlab) {
  ScratchDir dir("slab_obj");
  for (const double z_centre_mm : {5.0, 12.0}) {
    SCOPED_TRACE(z_centre_mm);
    ObjectConfig o = mesh_object(dir.write("s.obj", to_obj({translated(make_icosphere(20.0, 5), 0, 0, z_centre_mm)})));
    o.mesh.units = MeshUnits::mm;
    const double slab_top_mm = 0.5 * kFingertipPadDepth_m * 1e3;
    const double r_mm = z_centre_mm <= slab_top_mm
                            ? 20.0
                            : std::sqrt(20.0 * 20.0 - (z_centre_mm - slab_top_mm) * (z_centre_mm - slab_top_mm));
    const TrueContour c = true_contour(o);
    EXPECT_NEAR(c.perimeter_m / (2 * kPi * r_mm * 1e-3), 1.0, 2e-3);
    for (size_t i = 0; i < c.points_O.size(); ++i)
      ASSERT_NEAR(std::hypot(c.points_O[i].x, c.points_O[i].y) * 1e3, r_mm, 0.06) << i;
  }
  // a prism: the outline is its section (the extruded L, |z| <= 10 mm)
  const TrueContour l = true_contour(mesh_object(write_l(dir).visual));
  EXPECT_NEAR(l.perimeter_m, 0.16, 1e-9);  // an L's perimeter is its 40 x 40 mm bounding box's
}

// A mesh's true contour marks its corners as features, found from the geometry: a meshed box has
// its four convex corners, the extruded L its five convex and one concave (at its vertices), and a
// meshed sphere none (its curvature, 1/23 mm, is far below a corner's).
TEST(MeshObject, TheTrueContourOfAMeshHasItsCorners) {
  ScratchDir dir("corners_obj");
  const TrueContour box = true_contour(mesh_object(dir.write("box.obj", to_obj({make_box_mesh(0.01, 0.02, 0.01)}))));
  ASSERT_EQ(box.features.size(), 4u);
  for (const TrueFeature& f : box.features) {
    EXPECT_EQ(f.type, TrueFeature::Type::convex);
    EXPECT_EQ(f.label, "corner");
    EXPECT_NEAR(std::abs(f.p_O.x), 0.01, 3e-4) << f.p_O.x << ", " << f.p_O.y;
    EXPECT_NEAR(std::abs(f.p_O.y), 0.02, 3e-4) << f.p_O.x << ", " << f.p_O.y;
    EXPECT_NEAR(f.turning_angle_rad, kPi / 2, 0.3);  // (the 4 mm curvature window's tails are below the threshold)
  }
  for (size_t i = 1; i < box.features.size(); ++i) EXPECT_LT(box.features[i - 1].arc_length_m, box.features[i].arc_length_m);
  const TrueContour l = true_contour(mesh_object(write_l(dir).visual));
  ASSERT_EQ(l.features.size(), 6u);
  int concave = 0;
  for (const TrueFeature& f : l.features) {
    double nearest = 1.0;
    for (const Vec2& v : kL) nearest = std::min(nearest, std::hypot(v.x - f.p_O.x, v.y - f.p_O.y));
    EXPECT_LT(nearest, 3e-4) << f.p_O.x << ", " << f.p_O.y;
    if (f.type == TrueFeature::Type::concave) {
      ++concave;
      EXPECT_NEAR(f.p_O.x, -0.01, 3e-4);  // the reflex corner (-10, -10) mm
      EXPECT_NEAR(f.p_O.y, -0.01, 3e-4);
    }
  }
  EXPECT_EQ(concave, 1);
  EXPECT_TRUE(true_contour(mesh_object(dir.write("s.obj", to_obj({make_icosphere(0.023, 4)})))).features.empty());
}

TEST(MeshObject, LShapeDecompositionFromAFile) {
  ScratchDir dir("l_obj");
  const LFiles f = write_l(dir);
  ObjectConfig o = mesh_object(f.visual);
  o.mesh.collision = MeshCollision::file;
  o.mesh.collision_file = f.pieces;
  const ObjectGeometry g = build_object_geometry(o);
  ASSERT_EQ(g.parts.size(), 2u);
  // area 400 + 300 mm², 20 mm deep
  EXPECT_NEAR(g.volume_m3 / (700e-6 * 0.02), 1.0, 1e-6);  // assimp reads floats
  const double cx = (400 * 0.0 + 300 * -0.015) / 700, cy = (400 * -0.015 + 300 * 0.005) / 700;
  EXPECT_NEAR(g.com_O.x, cx, 1e-8);
  EXPECT_NEAR(g.com_O.y, cy, 1e-8);
  // parallel axes: each box about its centre plus its offset from the COM
  const double rho = g.mass_kg / 700e-6;
  auto box = [&](double w, double h, double x, double y) {
    const double m = rho * w * h;
    return m * (w * w + h * h) / 12.0 + m * ((x - cx) * (x - cx) + (y - cy) * (y - cy));
  };
  EXPECT_NEAR(g.inertia_zz_kg_m2 / (box(0.04, 0.01, 0.0, -0.015) + box(0.01, 0.03, -0.015, 0.005)), 1.0, 1e-6);
  const TrueContour c = true_contour(o);
  EXPECT_NEAR(c.perimeter_m, 0.16, 1e-7);
  // the contour goes round the L, with the concave corner inside it: curvature < 0 near (-0.01, -0.01)
  double k_reflex = 0.0;
  for (size_t i = 0; i < c.points_O.size(); ++i)
    if (std::hypot(c.points_O[i].x + 0.01, c.points_O[i].y + 0.01) < 2e-4) k_reflex = std::min(k_reflex, c.curvature_1_m[i]);
  EXPECT_LT(k_reflex, -100.0);
  // decomposition from the file itself (its two objects) gives the same parts
  ObjectConfig d = mesh_object(f.pieces);
  d.mesh.collision = MeshCollision::decomposition;
  EXPECT_EQ(build_object_geometry(d).parts.size(), 2u);
}

// The concave L through haptex::world: dropped 0.5 mm onto the palm, foot down, it settles with
// its foot's underside on the palm (the hull is inset by the margin, which Bullet adds back) and
// does not tip (its centre of mass is above the foot). A single hull would also rest on its foot,
// so check that the post's inner corner is open: a hull would fill it.
TEST(MeshObject, ConcaveLRestsOnThePalm) {
  ScratchDir dir("l_world");
  const LFiles f = write_l(dir);
  SceneConfig s = test::scene_with_fingers_away();
  s.object = mesh_object(f.visual);
  s.object.mesh.collision = MeshCollision::file;
  s.object.mesh.collision_file = f.pieces;
  s.object.X_WO = Pose2{0.0, s.hand.palm.top_y_m + 0.02 + 0.0005, 0.0};
  World w(s);
  EXPECT_NEAR(w.view().object_inertia_zz_kg_m2, build_object_geometry(s.object).inertia_zz_kg_m2, 1e-15);
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  const haptex_world_view& v = w.view();
  RecordProperty("rest_height_error_m", test::sci(v.X_WO.y_m - (s.hand.palm.top_y_m + 0.02)));
  EXPECT_NEAR(v.X_WO.y_m, s.hand.palm.top_y_m + 0.02, 1e-4);
  EXPECT_NEAR(v.X_WO.theta_rad, 0.0, 1e-3);
  EXPECT_NEAR(v.V_WO.vx_m_s, 0.0, 1e-3);
  EXPECT_NEAR(v.V_WO.vy_m_s, 0.0, 1e-3);
}

// A spool: radius 20 mm over |z| < 20 mm (the pads' slab inside it), 30 mm rims out to |z| = 50 mm.
// One hull bridges the waist (its section at z = 0 is the rims' 30 mm circle); collision: slabs
// gives one hull per slab, [-50, -40, -24, -8, 8, 24, 40, 50] mm, so where the pads touch the
// collision surface is the 20 mm waist the true contour has. (A slab's hull still bridges a step
// inside it: the slab from 8 to 24 mm is a cone from the waist to the rim.)
TEST(MeshObject, SlabsFollowAWaistThatOneHullBridges) {
  ScratchDir dir("spool");
  const std::vector<Vec2> profile_zr = {{-0.05, 0.03}, {-0.02, 0.03}, {-0.02, 0.02},
                                        {0.02, 0.02},  {0.02, 0.03},  {0.05, 0.03}};
  ObjectConfig o = mesh_object(dir.write("spool.obj", to_obj({test::revolve(profile_zr, 96)})));
  const TrueContour c = true_contour(o);
  double r_max = 0.0;
  for (const Vec2& p : c.points_O) r_max = std::max(r_max, std::hypot(p.x, p.y));
  EXPECT_NEAR(r_max, 0.02, 1e-6);

  const ObjectGeometry hull = build_object_geometry(o);
  o.mesh.collision = MeshCollision::slabs;
  const ObjectGeometry slabs = build_object_geometry(o);
  EXPECT_EQ(hull.parts.size(), 1u);
  ASSERT_EQ(slabs.parts.size(), 7u);
  // the mass properties are the visual mesh's either way
  EXPECT_EQ(slabs.inertia_zz_kg_m2, hull.inertia_zz_kg_m2);
  const ObjectDistanceField hull_field(hull), slab_field(slabs);
  // 96 segments: a chord lies r (1 - cos(pi / 96)) = 11 um inside the circle
  // (within |z| <= 4 mm, (25 mm, z) is nearer the waist than the next slab's cone, see below)
  for (double z : {-0.004, 0.0, 0.004}) {
    EXPECT_NEAR(slab_field.signed_distance_m(0.02, 0.0, z), 0.0, 2e-5) << z;
    EXPECT_NEAR(slab_field.signed_distance_m(0.025, 0.0, z), 0.005, 2e-5) << z;
    EXPECT_NEAR(hull_field.signed_distance_m(0.025, 0.0, z), -0.005, 2e-5) << z;
  }
  // at the slab's face the next slab's cone begins: (25 mm, 8 mm) lies 5 * 12 / sqrt(10^2 + 12^2)
  // = 3.84 mm from the line from (r, z) = (20, 8) to (30, 20) mm
  EXPECT_NEAR(slab_field.signed_distance_m(0.025, 0.0, 0.008), 0.005 * 12.0 / std::hypot(10.0, 12.0), 5e-5);
  // beyond it the rims are there: inside a rim at z = 30 mm, radius 25 mm
  EXPECT_LT(slab_field.signed_distance_m(0.025, 0.0, 0.03), 0.0);
}

TEST(MeshObject, ConvexHullSphereRestsOnThePalm) {
  ScratchDir dir("sphere_world");
  SceneConfig s = test::scene_with_fingers_away();
  s.object = mesh_object(dir.write("s.obj", to_obj({make_icosphere(0.023, 4)})));
  s.object.X_WO = Pose2{0.0, s.hand.palm.top_y_m + 0.023 + 0.0005, 0.0};
  World w(s);
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(w.step(test::zero_commands()).ok);
  // the icosphere's lowest point lies a little above -r (vertices on the sphere, faces inside)
  double lowest = 0.0;
  for (const Vec3& p : make_icosphere(0.023, 4).vertices) lowest = std::min(lowest, p.y);
  RecordProperty("rest_height_error_m", test::sci(w.view().X_WO.y_m - (s.hand.palm.top_y_m - lowest)));
  EXPECT_NEAR(w.view().X_WO.y_m, s.hand.palm.top_y_m - lowest, 2e-4);
}

// The rotations turn the file's coordinates about fixed axes in the order given (quarter turns
// exactly); the origin rule moves the turned mesh.
TEST(MeshPlacement, TurnsInOrderAboutFixedAxesThenMovesTheOrigin) {
  TriangleMesh box = translated(make_box_mesh(0.01, 0.02, 0.03), 0.005, -0.004, 0.02);
  const Vec3 e_x{1.0, 0.0, 0.0};
  // z by 90° takes x to y, then x by 90° takes y to z; the other order leaves x, then takes it to y
  const Vec3 zx = mesh_placement(box, {{Axis3::z, 90.0}, {Axis3::x, 90.0}}, MeshOrigin::file).apply(e_x);
  EXPECT_EQ(zx.x, 0.0);
  EXPECT_EQ(zx.y, 0.0);
  EXPECT_EQ(zx.z, 1.0);
  const Vec3 xz = mesh_placement(box, {{Axis3::x, 90.0}, {Axis3::z, 90.0}}, MeshOrigin::file).apply(e_x);
  EXPECT_EQ(xz.x, 0.0);
  EXPECT_EQ(xz.y, 1.0);
  EXPECT_EQ(xz.z, 0.0);
  const Vec3 y270 = mesh_placement(box, {{Axis3::y, -270.0}}, MeshOrigin::file).apply(e_x);  // = y by 90°
  EXPECT_EQ(y270.x, 0.0);
  EXPECT_EQ(y270.z, -1.0);
  const Vec3 z30 = mesh_placement(box, {{Axis3::z, 30.0}}, MeshOrigin::file).apply(e_x);
  EXPECT_NEAR(z30.x, std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(z30.y, 0.5, 1e-15);
  // origins: the box's centre, by volume and by bounds (here the same point)
  for (const MeshOrigin origin : {MeshOrigin::centroid, MeshOrigin::bounds_centre}) {
    const MeshPlacement X = mesh_placement(box, {{Axis3::y, 90.0}}, origin);
    const Vec3 centre = X.apply({0.005, -0.004, 0.02});
    EXPECT_NEAR(centre.x, 0.0, 1e-15);
    EXPECT_NEAR(centre.y, 0.0, 1e-15);
    EXPECT_NEAR(centre.z, 0.0, 1e-15);
  }
  // an L: its bounding box centre is (0, 0), its centroid is not (foot 400 mm^2 at y = -15 mm,
  // post 300 mm^2 at (-15, 5) mm: (-45/7, -45/7) mm)
  const TriangleMesh l = extrude(kL, kHz, 3);
  const MeshPlacement by_bounds = mesh_placement(l, {}, MeshOrigin::bounds_centre);
  EXPECT_NEAR(by_bounds.p_OM_m.x, 0.0, 1e-15);
  const MeshPlacement by_volume = mesh_placement(l, {}, MeshOrigin::centroid);
  EXPECT_NEAR(by_volume.p_OM_m.x, 45.0 / 7.0 * 1e-3, 1e-12);
  EXPECT_NEAR(by_volume.p_OM_m.y, 45.0 / 7.0 * 1e-3, 1e-12);
}

// The principal axes of a box turned at random are its edges, sorted by length; the turns
// import-mesh suggests put its longest edge along z, its shortest along y and the third along x.
TEST(MeshPrincipalAxes, TurnAnyBoxOntoItsEdgesLongestAlongZ) {
  const TriangleMesh box = make_box_mesh(0.01, 0.02, 0.035);  // 20 x 40 x 70 mm
  const std::vector<std::vector<MeshRotation>> turns = {
      {}, {{Axis3::z, 90.0}}, {{Axis3::z, 30.0}, {Axis3::y, 20.0}, {Axis3::x, -40.0}},
      {{Axis3::x, 90.0}, {Axis3::z, 17.0}}, {{Axis3::y, -63.0}, {Axis3::x, 128.0}, {Axis3::z, -151.0}}};
  for (const auto& turn : turns) {
    SCOPED_TRACE(::testing::PrintToString(turn.size()) + " turns");
    LoadedMesh m{"", translated(box, 0.004, -0.003, 0.002), {}, {}};
    place_mesh(m, mesh_placement(m.mesh, turn, MeshOrigin::file));
    const MeshPrincipalAxes pa = mesh_principal_axes(m.mesh);
    EXPECT_NEAR(pa.extent_m[0], 0.02, 1e-12);
    EXPECT_NEAR(pa.extent_m[1], 0.04, 1e-12);
    EXPECT_NEAR(pa.extent_m[2], 0.07, 1e-12);
    place_mesh(m, mesh_placement(m.mesh, pa.rotations, MeshOrigin::centroid));
    const MeshReport r = inspect_mesh(m.mesh);
    EXPECT_NEAR(r.max_m.x - r.min_m.x, 0.04, 1e-12);
    EXPECT_NEAR(r.max_m.y - r.min_m.y, 0.02, 1e-12);
    EXPECT_NEAR(r.max_m.z - r.min_m.z, 0.07, 1e-12);
    EXPECT_NEAR(r.max_m.z + r.min_m.z, 0.0, 1e-12);  // centred by the origin rule
  }
  // axes of equal extent are interchangeable: a sphere, and a cylinder along z however it is
  // turned about its axis, need no turn (not an arbitrary one)
  EXPECT_TRUE(mesh_principal_axes(make_icosphere(0.02, 3)).rotations.empty());
  for (const double about_z : {0.0, 37.0}) {
    LoadedMesh c{"", make_cylinder_mesh(0.03, 0.05, 64), {}, {}};
    place_mesh(c, mesh_placement(c.mesh, {{Axis3::z, about_z}}, MeshOrigin::file));
    EXPECT_TRUE(mesh_principal_axes(c.mesh).rotations.empty()) << about_z;
  }
  // already so: no turn; a quarter turn about z away: one turn of 90°
  EXPECT_TRUE(mesh_principal_axes(make_box_mesh(0.02, 0.01, 0.035)).rotations.empty());
  const MeshPrincipalAxes quarter = mesh_principal_axes(make_box_mesh(0.01, 0.02, 0.035));
  ASSERT_EQ(quarter.rotations.size(), 1u);
  EXPECT_EQ(quarter.rotations[0].axis, Axis3::z);
  EXPECT_NEAR(std::abs(quarter.rotations[0].angle_deg), 90.0, 1e-9);
}

// An object file's rotations and origin reach everything built from the mesh: mass properties,
// collision pieces (also from a collision file) and the true contour. A 20 x 40 x 60 mm box, off
// the file's origin, stood on its side (y by 90°: x and z swap) has the 60 x 40 mm section in the
// hand plane and I_zz = m (30² + 20²) mm² / 3 about its centre.
TEST(MeshObject, RotationsAndOriginPlaceTheFileInTheObjectFrame) {
  // (to the file's precision: assimp reads OBJ coordinates as float, 1e-9 m here)
  ScratchDir dir("placed_obj");
  const TriangleMesh box = translated(make_box_mesh(0.01, 0.02, 0.03), 0.005, -0.004, 0.02);
  ObjectConfig o = mesh_object(dir.write("box.obj", to_obj({box})));
  o.mesh.collision = MeshCollision::file;
  o.mesh.collision_file = dir.write("box_pieces.obj", to_obj({box}));
  o.mesh.rotations = {{Axis3::y, 90.0}};
  o.mesh.origin = MeshOrigin::centroid;
  const ObjectGeometry g = build_object_geometry(o);
  EXPECT_NEAR(g.com_O.x, 0.0, 1e-9);
  EXPECT_NEAR(g.com_O.y, 0.0, 1e-9);
  EXPECT_NEAR(g.inertia_zz_kg_m2 / (o.mass_kg * (0.03 * 0.03 + 0.02 * 0.02) / 3.0), 1.0, 1e-7);
  ASSERT_EQ(g.parts.size(), 1u);
  for (const Vec3& p : g.parts[0].points_O) {
    EXPECT_NEAR(std::abs(p.x), 0.03, 1e-9);
    EXPECT_NEAR(std::abs(p.y), 0.02, 1e-9);
    EXPECT_NEAR(std::abs(p.z), 0.01, 1e-9);
  }
  const TrueContour c = true_contour(o);
  EXPECT_NEAR(c.perimeter_m, 0.2, 1e-8);
  for (const Vec2& p : c.points_O) {
    EXPECT_LE(std::abs(p.x), 0.03 + 1e-9);
    EXPECT_LE(std::abs(p.y), 0.02 + 1e-9);
  }
  // the file's origin kept: the centre stays where the turn takes it, (0.02, -0.004, -0.005)
  o.mesh.origin = MeshOrigin::file;
  const ObjectGeometry kept = build_object_geometry(o);
  EXPECT_NEAR(kept.com_O.x, 0.02, 1e-9);
  EXPECT_NEAR(kept.com_O.y, -0.004, 1e-9);
  // no volume, no centroid: an error naming the file and the key
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  ObjectConfig f = mesh_object(dir.write("flat.obj", to_obj({flat})));
  f.mesh.origin = MeshOrigin::centroid;
  try {
    (void)build_object_geometry(f);
    FAIL() << "a centroid of no volume was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(f.mesh.file + ": the centroid origin: the mesh encloses no volume"));
  }
}

TEST(MeshObject, UnusableMeshesNameTheFile) {
  ScratchDir dir("bad_obj");
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  const std::string p = dir.write("flat.obj", to_obj({flat}));
  try {
    (void)build_object_geometry(mesh_object(p));
    FAIL() << "a zero-volume mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(p + ": the mesh encloses no volume"));
  }
  // a solid entirely above the pads' slab (|z| <= 8 mm)
  const std::string q = dir.write("high.obj", to_obj({translated(make_box_mesh(0.01, 0.01, 0.01), 0, 0, 0.05)}));
  try {
    (void)true_contour(mesh_object(q));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(q + ": the mesh has no closed cross-section within the fingertips' slab |z| <= 8 mm"));
  }
  EXPECT_THROW((void)build_object_geometry(mesh_object(dir.str() + "/missing.obj")), InputError);
}

}  // namespace
}  // namespace haptex
