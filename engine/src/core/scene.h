// Typed description of a scene: the world settings, the planar hand and the object.
//
// These structs are the contract between the experiment loader (which fills them from YAML),
// the world (which builds Bullet bodies from them) and the object module (which derives the
// ground truth). Defaults are the paper's hand (Okamura, Turner & Cutkosky 1997) as we model it.
// Every physical field carries its unit in its name. No third-party types here.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace haptex {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// Planar pose X_AB of frame B in frame A.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

struct WorldConfig {
  double time_step_s = 1e-3;   // one tick = one control period; (0, 0.01]
  int substeps = 1;            // internal Bullet steps per tick; [1, 64]
  Vec2 gravity_m_s2{0.0, -9.81};  // in the hand plane; default toward the palm (−y)
  int solver_iterations = 10;  // Bullet constraint-solver iterations; [1, 1000]
};

// Extent of every fingertip pad along z (out of the hand plane), centred on z = 0. The pads touch
// an object anywhere in the slab |z| <= kFingertipPadDepth_m / 2, so the ground-truth contour of
// an object that is not a prism (a scanned mesh) is the outline of that slab, not only the
// section at z = 0.
inline constexpr double kFingertipPadDepth_m = 0.016;

enum class TipShape { flat, round };

struct TipConfig {
  TipShape shape = TipShape::flat;
  double radius_m = 0.025;        // arc radius of a round tip; ignored for flat; [0.002, 0.2]
  double half_width_m = 0.010;    // half width of the pad across the distal link; (0, 0.05]
  double thickness_m = 0.004;     // pad depth along the link at its centre; (0, 0.03]
  double stiffness_N_m = 1000.0;  // soft-contact normal stiffness of the pad skin; (0, 1e7]
  double damping_N_s_m = 5.0;     // soft-contact damping; [0, 1e4]
  double friction = 1.0;          // static Coulomb coefficient μs of the pad (pair: product); [0, 10]
  double friction_kinetic = 1.0;  // kinetic μk of the pad; [0, friction]; not given: = friction
};

struct FingerConfig {
  Pose2 base_W;  // joint 0 position and zero-angle direction (theta measured from +x)
  std::array<double, 3> link_lengths_m{0.045, 0.035, 0.025};  // (0, 0.3] each
  std::array<double, 3> link_masses_kg{0.015, 0.010, 0.008};  // (0, 1] each
  double link_radius_m = 0.006;                               // capsule radius; (0, 0.05]
  std::array<double, 3> joint_min_deg{-100.0, -100.0, -100.0};
  std::array<double, 3> joint_max_deg{10.0, 10.0, 10.0};  // range per joint (0, 180]
  std::array<double, 3> initial_joint_deg{0.0, 0.0, 0.0}; // must lie inside the limits
  double joint_damping_Nm_s_rad = 0.0;                    // viscous joint damping; [0, 10]
  double link_friction = 1.0;                             // friction of the link capsules (μs = μk)
  TipConfig tip;
};

struct PalmConfig {
  bool enabled = true;
  double width_m = 0.08;      // along x, centred at x = 0; (0, 1]
  double thickness_m = 0.01;  // (0, 0.1]
  double top_y_m = 0.0;       // y of the palm's contact surface
  double friction = 1.0;          // static μs; [0, 10]
  double friction_kinetic = 1.0;  // kinetic μk; [0, friction]; not given: = friction
};

struct HandConfig {
  PalmConfig palm;
  FingerConfig left;   // default: flat tip, bases on the palm's left edge, curling to +x
  FingerConfig right;  // default: round tip of 25 mm radius, mirrored
};

// A primitive part of an object, in the object frame O (z out of the hand plane).
// convex_hull: the convex hull of `points_O` (object frame O, 3-D; not centred on z = 0 in
// general). Produced from mesh objects (ObjectShape::mesh); the world builds a btConvexHullShape.
enum class PrimitiveKind { sphere, cylinder, box, convex_hull };

struct PrimitiveConfig {
  PrimitiveKind kind = PrimitiveKind::sphere;
  double radius_m = 0.0;               // sphere / cylinder radius
  Vec2 half_extents_m{0.0, 0.0};       // box half sizes in the plane
  double half_depth_m = 0.0;           // half size along z (box, cylinder)
  Pose2 X_OP;                          // part pose in the object frame
  std::vector<Vec3> points_O;          // convex_hull only: the points, in the part frame P
                                       // (X_OP applied in the plane, like the other kinds)
};

// A feature added on the surface of a round object (sphere or disc).
enum class FeatureKind { ridge, groove };

struct SurfaceFeatureConfig {
  FeatureKind kind = FeatureKind::ridge;
  double angle_deg = 90.0;   // where on the perimeter, measured in O from +x, CCW
  double height_m = 0.003;   // ridge height above the surface (groove: depth); (0, radius)
  double width_m = 0.004;    // tangential width; (0, radius)
};

enum class ObjectShape { sphere, disc, box, bar, compound, mesh };

// Mesh geometry (ObjectShape::mesh), read by the geometry module (assimp). The object frame O is
// the file's frame M after `rotations` and `origin` (both the identity by default): O's z = 0
// plane is the hand plane.
enum class MeshUnits { m, cm, mm };
// A turn of the file's coordinates about one of the fixed axes x, y, z (right-handed, degrees).
enum class Axis3 { x, y, z };
struct MeshRotation {
  Axis3 axis = Axis3::z;
  double angle_deg = 0.0;  // [-360, 360]
};
// Where O's origin lies after the rotations: file: the file's origin (rotated); centroid: the
// centroid of the closed mesh's volume (the centre of mass at uniform density); bounds_centre: the
// centre of its axis-aligned bounding box in O's axes.
enum class MeshOrigin { file, centroid, bounds_centre };
// hull: one convex hull of the whole mesh (for convex objects); decomposition: one convex hull per
// object/group/mesh of the file itself (a file that is already a convex decomposition); file: one
// convex hull per object/group of `collision_file` (e.g. a V-HACD collision_vhacd.obj); slabs:
// the mesh cut by planes normal to z (the hand plane's normal) and one convex hull per slab, the
// slab |z| <= kFingertipPadDepth_m / 2 where the pads touch being one of them (for an object
// that is convex in every section but not along z, such as a bottle: where the pads touch, the
// collision surface is then the outline the ground truth is taken from, exactly where that
// outline is convex).
enum class MeshCollision { hull, decomposition, file, slabs };

struct MeshConfig {
  std::string file;                 // the mesh; resolved by the loader (relative to the object file)
  double scale = 1.0;               // multiplies the file's coordinates (after `units`); (0, 1e3]
  MeshUnits units = MeshUnits::m;   // the file's unit (mm: coordinates ×0.001)
  MeshCollision collision = MeshCollision::hull;
  std::string collision_file;       // collision: file only (written `collision: file:<path>`)
  // Applied in order, after scale, to the mesh and to its collision file alike: p_O = R_n..R_1 p_M
  // (fixed axes), then translated so that `origin` lies at O's origin.
  std::vector<MeshRotation> rotations;
  MeshOrigin origin = MeshOrigin::file;
  double scale_to_m() const {
    const double unit = units == MeshUnits::mm ? 1e-3 : units == MeshUnits::cm ? 1e-2 : 1.0;
    return scale * unit;
  }
};

struct ObjectConfig {
  std::string name = "ball";
  ObjectShape shape = ObjectShape::sphere;
  double radius_m = 0.023;            // sphere, disc
  Vec2 size_m{0.04, 0.04};            // box / bar full size in the plane (x, y)
  double depth_m = 0.03;              // extent along z for disc, box, bar
  std::vector<SurfaceFeatureConfig> features;  // sphere / disc only
  std::vector<PrimitiveConfig> parts;          // compound only
  MeshConfig mesh;                             // mesh only
  double mass_kg = 0.03;              // (0, 10]
  double friction_static = 1.0;       // μs; [0, 10]
  double friction_kinetic = 1.0;      // μk; [0, friction_static]; not given: = friction_static
  double collision_margin_m = 0.0005; // Bullet margin; [0, 0.005]
  Pose2 X_WO{0.0, 0.06, 0.0};          // initial pose in the hand plane
};

// The paper's hand with our default geometry (left: flat tip; right: round r = 25 mm).
HandConfig default_hand();

struct SceneConfig {
  WorldConfig world;
  HandConfig hand = default_hand();
  ObjectConfig object;
};

}  // namespace haptex
