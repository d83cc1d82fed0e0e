// Internal: the exact outer boundary of the union of the parts' cross-sections at z = 0, as a
// counter-clockwise sequence of straight segments and convex circular arcs. Not installed.
#pragma once

#include "core/scene.h"
#include "objects/geometry2d.h"

#include <vector>

namespace haptex::objects_internal {

// One piece of boundary: a segment a → b, or a counter-clockwise arc of `radius` about `centre`
// from angle `start_angle` through `sweep` (> 0) radians. `part` is the index of the part whose
// boundary it lies on.
struct BoundaryPiece {
  bool is_arc = false;
  Vec2 a{};
  Vec2 b{};
  Vec2 centre{};
  double radius = 0.0;
  double start_angle = 0.0;
  double sweep = 0.0;
  int part = -1;

  double length() const { return is_arc ? radius * sweep : norm(b - a); }
  double curvature() const { return is_arc ? 1.0 / radius : 0.0; }
  Vec2 point_at(double l) const {
    if (is_arc) return centre + polar(radius, start_angle + l / radius);
    const double len = length();
    return a + (len > 0.0 ? l / len : 0.0) * (b - a);
  }
  Vec2 tangent_at(double l) const {
    if (is_arc) return perp(polar(1.0, start_angle + l / radius));
    return unit(b - a);
  }
  // outward normal: the boundary runs counter-clockwise, so it is the tangent turned −90°
  Vec2 normal_at(double l) const {
    const Vec2 t = tangent_at(l);
    return {t.y, -t.x};
  }
  // the two pieces [0, l) and [l, length)
  BoundaryPiece head(double l) const;
  BoundaryPiece tail(double l) const;
};

// The outer boundary of the union of the parts' sections, counter-clockwise, with consecutive
// collinear segments and consecutive arcs of the same circle merged. Interior holes (if the
// parts enclose a cavity) are not part of it.
// @throws ConfigError if the sections do not form one connected region (touching at a single
// point does not count as connected).
std::vector<BoundaryPiece> union_boundary(const std::vector<PrimitiveConfig>& parts);

// Signed turn (−π, π] of the tangent from the end of `before` to the start of `after`.
double turning_angle(const BoundaryPiece& before, const BoundaryPiece& after);

}  // namespace haptex::objects_internal
