// Object descriptions turned into what the physics needs (convex primitive parts, mass
// properties) and into the ground truth used for scoring (the cross-section contour where the
// object meets the hand plane z = 0, its curvature along arc length, and its features; for a
// mesh, which is no prism, the outline of the slab the fingertip pads span, |z| <= 8 mm).
// Pure geometry: no Bullet, no YAML.
//
// Frames. O is the object frame of ObjectConfig::X_WO: for a sphere or disc (with or without
// ridges) its origin is the centre of the round body, for a box or bar the centre of the box, for
// a compound the frame the parts are given in. O is NOT moved to the centre of mass: the parts,
// the contour and the features are all expressed in O, and ObjectGeometry::com_O says where the
// centre of mass lies in O (exactly the origin for the symmetric primitives, slightly off it for a
// ball with a ridge). The world must give the rigid body its centre of mass at com_O (for Bullet:
// shift the compound's children by −com_O and place the body at X_WO · translate(com_O)), and it
// must still report X_WO, the pose of O, not the pose of the centre of mass.
#pragma once

#include "core/scene.h"

#include <array>
#include <string>
#include <vector>

namespace haptex {

// A convex polyhedron with its exact signed distance: the convex hull of a convex_hull part's
// points (convex_hull_shape()), as face planes (outward unit normals n, n·x = offset on the face)
// and triangles. signed_distance_m() is exact everywhere: inside, the largest n·x − offset (the
// nearest face plane); outside, the distance to the nearest face triangle (only faces the point
// is above are tried, and those whose plane distance or bounding sphere already rules them out
// are skipped). O(faces) per query.
struct ConvexHullShape {
  std::vector<double> nx, ny, nz, offset;          // per face
  std::vector<std::array<Vec3, 3>> triangles;      // per face, counter-clockwise from outside
  std::vector<Vec3> centres;                       // per face: bounding sphere
  std::vector<double> radii;
  bool empty() const { return offset.empty(); }
  double signed_distance_m(double x, double y, double z) const;  // +inf when empty
};

// The convex hull of `points` (at least 4, spanning a volume). @throws std::invalid_argument for
// fewer points, non-finite ones, or points with no volume. Coplanar and duplicate points are fine.
ConvexHullShape convex_hull_shape(const std::vector<Vec3>& points);

// A convex part of the object for collision, in the object frame O. A compound object (ball with
// a ridge, say) has several; the world unites them in one rigid body.
//
// A ridge on a sphere or disc is a box part: radial extent from inside the round body (deep
// enough that all of the box's inner corners, in 3-D, lie strictly inside it) to radius_m +
// height_m, tangential size width_m, and half depth along z of depth_m / 2 on a disc (the ridge
// runs across the whole disc) or width_m / 2 on a sphere (a ridge of square footprint).
struct ObjectGeometry {
  std::vector<PrimitiveConfig> parts;  // parts[0] is the round body when features are present,
                                       // then one box per feature, in the order of `features`
  double mass_kg = 0.0;                // total mass (ObjectConfig::mass_kg)
  Vec2 com_O{};                        // centre of mass in O (uniform density over the union)
  double inertia_zz_kg_m2 = 0.0;       // about the z axis through com_O
  double bounding_radius_m = 0.0;      // max distance of any surface point (3-D) from O's origin
  double volume_m3 = 0.0;              // volume of the union of the parts
  // Per part (parallel to `parts`, or empty): the hull of a convex_hull part (its points in the
  // part frame), empty for the other kinds. Not filled by build_object_geometry (the hull of a
  // scanned mesh's ~8000 vertices takes 7–110 ms, and the world does not need it): call
  // add_hull_shapes(); ObjectDistanceField builds its own.
  std::vector<ConvexHullShape> hulls;
};

// Fills geometry.hulls for its convex_hull parts. @throws std::invalid_argument naming the part
// when a part's points bound no volume.
void add_hull_shapes(ObjectGeometry& geometry);

// Mass properties of a union of parts, all centred on the plane z = 0 (uniform density).
struct MassProperties {
  double volume_m3 = 0.0;
  Vec2 com_O{};
  double inertia_zz_per_kg_m2 = 0.0;  // I_zz about com_O divided by the mass (radius of gyration²)
};

// Numeric volume integration of the union of `parts` with uniform density. The union's extent
// along z over a point (x, y) is [−H, H] with H the largest half height of the parts there, so the
// integral is a 2-D one; it is split along x and y at every part boundary and every curve where
// the largest part changes, and each smooth piece is integrated with a cosine-mapped
// Gauss–Legendre rule of `order` points (which also absorbs the square-root behaviour at a
// sphere's rim). Converges spectrally: on a sphere order 8 gives 3e-5 relative and order 16
// rounding level; on the ball with the paper's ridge order 48 (the default, ~3 ms) agrees with
// orders 64 and 96 to ~1e-14 relative in volume and inertia.
// @pre parts non-empty, every dimension > 0, order >= 2.
MassProperties integrate_mass_properties(const std::vector<PrimitiveConfig>& parts, int order = 48);

// A feature of the true contour (a corner, or the root/top of a ridge or groove).
struct TrueFeature {
  enum class Type { convex, concave };
  Type type = Type::convex;
  double arc_length_m = 0.0;  // position along the contour from sample 0
  Vec2 p_O{};                 // position in the object frame
  double turning_angle_rad = 0.0;  // signed turn of the tangent at the feature (> 0 convex)
  double width_m = 0.0;            // extent along the contour (0 for a sharp corner)
  // Labels: "corner" for a corner of a box or compound; on a ridge, in the order the contour meets
  // them, "ridge_root_cw", "ridge_top_cw", "ridge_top_ccw", "ridge_root_ccw" (cw = the side at the
  // smaller polar angle, ccw = the larger).
  std::string label;
  int source_feature = -1;            // index into ObjectConfig::features, -1 if none
  double source_feature_width_m = 0.0;  // width_m of that surface feature (ridge width), else 0
};

// One exact piece of the contour: a straight segment or a counter-clockwise circular arc (the
// union of convex parts has only convex arcs; its concave places are corners between pieces).
struct ContourPiece {
  enum class Kind { segment, arc };
  Kind kind = Kind::segment;
  double start_arc_length_m = 0.0;  // along the contour, same origin as the samples
  double length_m = 0.0;
  Vec2 start_O{};
  Vec2 end_O{};
  Vec2 centre_O{};                  // arc only
  double radius_m = 0.0;            // arc only
  double start_angle_rad = 0.0;     // arc only: polar angle of start_O about centre_O
  double curvature_1_m = 0.0;       // 1 / radius_m on an arc, 0 on a segment
};

// The contour is closed, counter-clockwise, sampled uniformly in arc length. Curvature is
// positive where the boundary is convex. At a sharp corner the curvature is a delta; the
// samples there carry turning_angle / sample spacing, and the corner is listed in `features`.
//
// Sampling: N = round(perimeter / spacing_m) samples, sample_spacing_m = perimeter / N (within half
// a sample of the request). Sample 0 is where the ray from O's origin along +x leaves the contour
// (the outermost crossing), or, if the ray misses, the first piece end counter-clockwise after
// angle 0. curvature_1_m[i] is the mean curvature over the sample's cell [s_i − Δs/2, s_i + Δs/2):
// exactly 1/R inside arcs and 0 inside straight edges; a corner inside the cell adds
// turning_angle / Δs. So Σ curvature_1_m[i] · Δs = 2π exactly (up to rounding) for any shape.
// The normal at a sample that falls exactly on a corner is the one of the piece after it.
struct TrueContour {
  std::vector<Vec2> points_O;
  std::vector<Vec2> normals_O;  // outward unit normals
  std::vector<double> arc_length_m;
  std::vector<double> curvature_1_m;
  std::vector<TrueFeature> features;  // every sharp corner, in order of arc length
  std::vector<ContourPiece> pieces;   // the exact boundary, in order of arc length
  double perimeter_m = 0.0;           // exact (sum of the pieces' analytic lengths)
  double sample_spacing_m = 0.0;
};

// @throws ConfigError when the description is geometrically impossible (for example a ridge
// wider than the ball), when it asks for something not supported yet (a groove), or when a
// compound's parts do not form one connected cross-section.
ObjectGeometry build_object_geometry(const ObjectConfig& object);

// Cross-section at z = 0, sampled every `spacing_m` (default 0.1 mm). For a mesh: the outer
// outline of the union of its sections over |z| <= kFingertipPadDepth_m / 2 (core/scene.h),
// where the pads can touch it; for the primitives, which are prisms or spheres centred on z = 0,
// the two are the same.
// @throws ConfigError as build_object_geometry; std::invalid_argument if spacing_m <= 0 or gives
// more than 10^8 samples.
TrueContour true_contour(const ObjectConfig& object, double spacing_m = 1e-4);

// The same samples placed in the world at the object's pose object.X_WO: points and outward
// unit normals in W.
void true_contour_W(const ObjectConfig& object, double spacing_m, std::vector<Vec2>& points_W,
                    std::vector<Vec2>& normals_W);

// Signed distance (m) from the point (x_O, y_O, z_O), given in the object frame O (z out of the
// hand plane), to the surface of the union of geometry.parts: negative inside, positive outside.
// Each part is exact: a sphere (centre at its X_OP position, z = 0), a cylinder with axis z
// (radius_m, |z| <= half_depth_m) and a box (half_extents_m in the part's rotated x–y axes,
// |z| <= half_depth_m), every part centred on z = 0 with its planar pose X_OP. The union takes the
// minimum over the parts, which is
//  - exact outside the object (the distance to a union of sets is the minimum of the distances),
//  - exact on the surface (zero there) and of the right sign everywhere,
//  - only a bound inside: its magnitude is the depth below the surface of the part that reaches
//    deepest, which can be less than the true depth below the union's surface where parts
//    overlap (the value is >= the true signed distance; it is still 1-Lipschitz, so sphere
//    tracing on it never steps across the surface from either side).
// Implemented in signed_distance.cc. Pure, allocation free, safe to call from the tick loop.
// A convex-hull part (mesh objects) is the exact convex hull of its points, taken from
// geometry.hulls[i] (add_hull_shapes()); a hull part without one is left out of the minimum
// (+inf). With no parts at all it is +inf.
double signed_distance_m(const ObjectGeometry& geometry, double x_O, double y_O, double z_O);

// The same function with each part's rotation precomputed (no trigonometry per query): what a
// shape query called thousands of times per tick should hold. Copies the parts it needs, and
// builds the convex hull of every convex_hull part that geometry.hulls does not hold (@throws
// std::invalid_argument as add_hull_shapes).
class ObjectDistanceField {
 public:
  explicit ObjectDistanceField(const ObjectGeometry& geometry);
  // Identical to signed_distance_m(geometry, x_O, y_O, z_O) up to rounding (with the hulls added).
  double signed_distance_m(double x_O, double y_O, double z_O) const;
  // Exact gap (m) along the horizontal ray p + t·(nx, ny, 0) from p = (x_O, y_O, z_O), n a unit
  // vector in O: the first surface met going along +n from a point outside (t > 0), or going back
  // along −n from a point inside (t < 0: the start of the stretch of the ray, through p, that
  // lies inside the union); +inf when the ray from outside meets nothing within max_gap_m. The
  // same root as haptex::tactile::ray_gap_m's marching on signed_distance_m, without marching:
  // each part's stretch of the ray in closed form (sphere and cylinder: a quadratic; box and
  // convex hull: the slabs of their faces), then the union's. Allocation free.
  double ray_gap_m(double x_O, double y_O, double z_O, double nx_O, double ny_O, double max_gap_m) const;

 private:
  struct Part {
    PrimitiveConfig config;
    double cos_theta = 1.0;
    double sin_theta = 0.0;
    int hull = -1;  // index into hulls_, convex_hull parts only (an index: copies stay valid)
  };
  std::vector<ConvexHullShape> hulls_;
  std::vector<Part> parts_;
};

}  // namespace haptex
