// Exact signed distance to the union of an object's convex primitive parts (see objects.h).
#include "objects/objects.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptex {

namespace {

// Signed distance of a point given in the part's own frame P to that part.
double part_signed_distance_m(const PrimitiveConfig& part, double x_P, double y_P, double z) {
  switch (part.kind) {
    case PrimitiveKind::sphere:
      return std::sqrt(x_P * x_P + y_P * y_P + z * z) - part.radius_m;
    case PrimitiveKind::cylinder: {
      // a 2-D box distance in (radial, axial): the rectangle [0, r] x [-h, h] swept about z
      const double er = std::hypot(x_P, y_P) - part.radius_m;
      const double ez = std::abs(z) - part.half_depth_m;
      const double outside = std::hypot(std::max(er, 0.0), std::max(ez, 0.0));
      return outside + std::min(std::max(er, ez), 0.0);
    }
    case PrimitiveKind::box: {
      const double ex = std::abs(x_P) - part.half_extents_m.x;
      const double ey = std::abs(y_P) - part.half_extents_m.y;
      const double ez = std::abs(z) - part.half_depth_m;
      const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0), oz = std::max(ez, 0.0);
      const double outside = std::sqrt(ox * ox + oy * oy + oz * oz);
      return outside + std::min(std::max({ex, ey, ez}), 0.0);
    }
    case PrimitiveKind::convex_hull:
      // Not supported yet (mesh objects): the hull's faces are not kept in the part, only its
      // points. +inf leaves the part out of the union's minimum.
      break;
  }
  return std::numeric_limits<double>::infinity();
}

// The point in the part frame, p_P = R(-theta) (p_O - p_OP), from the rotation's cos and sin.
double part_distance_in_O(const PrimitiveConfig& part, double c, double s, double x_O, double y_O,
                          double z_O) {
  const double dx = x_O - part.X_OP.x_m;
  const double dy = y_O - part.X_OP.y_m;
  return part_signed_distance_m(part, c * dx + s * dy, -s * dx + c * dy, z_O);
}

}  // namespace

double signed_distance_m(const ObjectGeometry& geometry, double x_O, double y_O, double z_O) {
  double d = std::numeric_limits<double>::infinity();
  for (const PrimitiveConfig& part : geometry.parts) {
    const double theta = part.X_OP.theta_rad;
    const double c = theta == 0.0 ? 1.0 : std::cos(theta);
    const double s = theta == 0.0 ? 0.0 : std::sin(theta);
    d = std::min(d, part_distance_in_O(part, c, s, x_O, y_O, z_O));
  }
  return d;
}

ObjectDistanceField::ObjectDistanceField(const ObjectGeometry& geometry) {
  parts_.reserve(geometry.parts.size());
  for (const PrimitiveConfig& part : geometry.parts) {
    const double theta = part.X_OP.theta_rad;
    parts_.push_back({part, theta == 0.0 ? 1.0 : std::cos(theta), theta == 0.0 ? 0.0 : std::sin(theta)});
  }
}

double ObjectDistanceField::signed_distance_m(double x_O, double y_O, double z_O) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Part& p : parts_)
    d = std::min(d, part_distance_in_O(p.config, p.cos_theta, p.sin_theta, x_O, y_O, z_O));
  return d;
}

}  // namespace haptex
