// Object descriptions turned into what the physics needs (convex primitive parts, mass
// properties) and into the ground truth used for scoring (the cross-section contour where the
// object meets the hand plane z = 0, its curvature along arc length, and its features).
// Pure geometry: no Bullet, no YAML.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace haptex {

// A convex part of the object for collision, in the object frame O. A compound object (ball with
// a ridge, say) has several; the world unites them in one rigid body.
struct ObjectGeometry {
  std::vector<PrimitiveConfig> parts;
  double mass_kg = 0.0;
  double inertia_zz_kg_m2 = 0.0;  // about the object origin, which is the centre of mass
  double bounding_radius_m = 0.0; // max distance of any surface point from the origin
};

// A feature of the true contour (a corner, or the root/top of a ridge or groove).
struct TrueFeature {
  enum class Type { convex, concave };
  Type type = Type::convex;
  double arc_length_m = 0.0;  // position along the contour from sample 0
  Vec2 p_O{};                 // position in the object frame
  double turning_angle_rad = 0.0;  // signed turn of the tangent at the feature (> 0 convex)
  double width_m = 0.0;            // extent along the contour (0 for a sharp corner)
  std::string label;               // "ridge_top_left", "corner", ...
};

// The contour is closed, counter-clockwise, sampled uniformly in arc length. Curvature is
// positive where the boundary is convex. At a sharp corner the curvature is a delta; the
// samples there carry turning_angle / sample spacing, and the corner is listed in `features`.
struct TrueContour {
  std::vector<Vec2> points_O;
  std::vector<Vec2> normals_O;  // outward unit normals
  std::vector<double> arc_length_m;
  std::vector<double> curvature_1_m;
  std::vector<TrueFeature> features;
  double perimeter_m = 0.0;
  double sample_spacing_m = 0.0;
};

// @throws ConfigError when the description is geometrically impossible (for example a ridge
// wider than the ball).
ObjectGeometry build_object_geometry(const ObjectConfig& object);

// Cross-section at z = 0, sampled every `spacing_m` (default 0.1 mm).
TrueContour true_contour(const ObjectConfig& object, double spacing_m = 1e-4);

}  // namespace haptex
