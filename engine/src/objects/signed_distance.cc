// Exact signed distance to the union of an object's convex primitive parts (see objects.h).
#include "objects/objects.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace haptex {

namespace {

// Signed distance of a point given in the part's own frame P to that part (`hull`: the part's
// convex hull, for convex_hull parts; nullptr leaves such a part out, +inf).
double part_signed_distance_m(const PrimitiveConfig& part, const ConvexHullShape* hull, double x_P, double y_P,
                              double z) {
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
      if (hull != nullptr) return hull->signed_distance_m(x_P, y_P, z);
      break;
  }
  return std::numeric_limits<double>::infinity();
}

// The point in the part frame, p_P = R(-theta) (p_O - p_OP), from the rotation's cos and sin.
double part_distance_in_O(const PrimitiveConfig& part, const ConvexHullShape* hull, double c, double s,
                          double x_O, double y_O, double z_O) {
  const double dx = x_O - part.X_OP.x_m;
  const double dy = y_O - part.X_OP.y_m;
  return part_signed_distance_m(part, hull, c * dx + s * dy, -s * dx + c * dy, z_O);
}

ConvexHullShape part_hull(const PrimitiveConfig& part, size_t i) {
  try {
    return convex_hull_shape(part.points_O);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("object part " + std::to_string(i) + ": " + e.what());
  }
}

const ConvexHullShape* hull_of(const ObjectGeometry& g, size_t i) {
  if (g.parts[i].kind != PrimitiveKind::convex_hull || i >= g.hulls.size() || g.hulls[i].empty()) return nullptr;
  return &g.hulls[i];
}

}  // namespace

void add_hull_shapes(ObjectGeometry& geometry) {
  geometry.hulls.resize(geometry.parts.size());
  for (size_t i = 0; i < geometry.parts.size(); ++i)
    if (geometry.parts[i].kind == PrimitiveKind::convex_hull && geometry.hulls[i].empty())
      geometry.hulls[i] = part_hull(geometry.parts[i], i);
}

double signed_distance_m(const ObjectGeometry& geometry, double x_O, double y_O, double z_O) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < geometry.parts.size(); ++i) {
    const PrimitiveConfig& part = geometry.parts[i];
    const double theta = part.X_OP.theta_rad;
    const double c = theta == 0.0 ? 1.0 : std::cos(theta);
    const double s = theta == 0.0 ? 0.0 : std::sin(theta);
    d = std::min(d, part_distance_in_O(part, hull_of(geometry, i), c, s, x_O, y_O, z_O));
  }
  return d;
}

ObjectDistanceField::ObjectDistanceField(const ObjectGeometry& geometry) {
  parts_.reserve(geometry.parts.size());
  for (size_t i = 0; i < geometry.parts.size(); ++i) {
    const PrimitiveConfig& part = geometry.parts[i];
    const double theta = part.X_OP.theta_rad;
    Part p{part, theta == 0.0 ? 1.0 : std::cos(theta), theta == 0.0 ? 0.0 : std::sin(theta), -1};
    p.config.points_O.clear();  // (the hull below holds what the distance needs)
    if (const ConvexHullShape* h = hull_of(geometry, i)) {
      hulls_.push_back(*h);
      p.hull = static_cast<int>(hulls_.size()) - 1;
    } else if (part.kind == PrimitiveKind::convex_hull) {
      hulls_.push_back(part_hull(part, i));
      p.hull = static_cast<int>(hulls_.size()) - 1;
    }
    parts_.push_back(std::move(p));
  }
}

double ObjectDistanceField::signed_distance_m(double x_O, double y_O, double z_O) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Part& p : parts_)
    d = std::min(d, part_distance_in_O(p.config, p.hull >= 0 ? &hulls_[static_cast<size_t>(p.hull)] : nullptr,
                                       p.cos_theta, p.sin_theta, x_O, y_O, z_O));
  return d;
}

namespace {

// The stretch [t_in, t_out] of the ray q + t·d (q in the part frame P, d = (dx, dy, 0) unit) that
// lies inside the part; false when the ray misses it (or only touches it).
inline bool part_ray_interval(const PrimitiveConfig& part, const ConvexHullShape* hull, double qx, double qy, double qz,
                       double dx, double dy, double& t_in, double& t_out) {
  switch (part.kind) {
    case PrimitiveKind::sphere:
    case PrimitiveKind::cylinder: {
      // |q + t d|² = R², with q's z counted for a sphere (the ray stays at height qz)
      if (part.kind == PrimitiveKind::cylinder && std::abs(qz) > part.half_depth_m) return false;
      const double z2 = part.kind == PrimitiveKind::sphere ? qz * qz : 0.0;
      const double b = qx * dx + qy * dy;
      const double c = qx * qx + qy * qy + z2 - part.radius_m * part.radius_m;
      const double disc = b * b - c;
      if (!(disc > 0.0)) return false;
      const double root = std::sqrt(disc);
      t_in = -b - root;
      t_out = -b + root;
      return true;
    }
    case PrimitiveKind::box: {
      if (std::abs(qz) > part.half_depth_m) return false;
      t_in = -std::numeric_limits<double>::infinity();
      t_out = std::numeric_limits<double>::infinity();
      const double q[2] = {qx, qy}, d[2] = {dx, dy}, e[2] = {part.half_extents_m.x, part.half_extents_m.y};
      for (int k = 0; k < 2; ++k) {
        if (d[k] == 0.0) {
          if (std::abs(q[k]) > e[k]) return false;
          continue;
        }
        double a = (-e[k] - q[k]) / d[k], b = (e[k] - q[k]) / d[k];
        if (a > b) std::swap(a, b);
        t_in = std::max(t_in, a);
        t_out = std::min(t_out, b);
      }
      return t_in < t_out;
    }
    case PrimitiveKind::convex_hull: {
      if (hull == nullptr || hull->empty()) return false;
      t_in = -std::numeric_limits<double>::infinity();
      t_out = std::numeric_limits<double>::infinity();
      for (size_t f = 0; f < hull->offset.size(); ++f) {
        // n·(q + t d) − offset ≤ 0 inside
        const double a = hull->nx[f] * qx + hull->ny[f] * qy + hull->nz[f] * qz - hull->offset[f];
        const double b = hull->nx[f] * dx + hull->ny[f] * dy;
        if (b == 0.0) {
          if (a > 0.0) return false;
          continue;
        }
        const double t = -a / b;
        if (b > 0.0)
          t_out = std::min(t_out, t);
        else
          t_in = std::max(t_in, t);
        if (!(t_in < t_out)) return false;
      }
      return t_in < t_out;
    }
  }
  return false;
}

}  // namespace

double ObjectDistanceField::ray_gap_m(double x_O, double y_O, double z_O, double nx_O, double ny_O,
                                      double max_gap_m) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // part k's stretch of the ray, in the part frame: p_P = R(−θ)(p_O − p_OP), d_P = R(−θ) d_O
  auto interval = [this, x_O, y_O, z_O, nx_O, ny_O](const Part& p, double& t_in, double& t_out) {
    const double rx = x_O - p.config.X_OP.x_m, ry = y_O - p.config.X_OP.y_m;
    const ConvexHullShape* hull = p.hull >= 0 ? &hulls_[static_cast<size_t>(p.hull)] : nullptr;
    if (p.config.kind == PrimitiveKind::sphere || p.config.kind == PrimitiveKind::cylinder)  // (round about z)
      return part_ray_interval(p.config, hull, rx, ry, z_O, nx_O, ny_O, t_in, t_out);
    const double c = p.cos_theta, s = p.sin_theta;
    return part_ray_interval(p.config, hull, c * rx + s * ry, -s * rx + c * ry, z_O, c * nx_O + s * ny_O,
                             -s * nx_O + c * ny_O, t_in, t_out);
  };
  double first_entry = kInf;  // nearest entry ahead (t > 0) into any part
  double start = 0.0;         // inside: where the union's stretch through p begins (≤ 0)
  bool inside = false;
  for (const Part& p : parts_) {
    double a, b;
    if (!interval(p, a, b)) continue;
    if (a > 0.0) {
      first_entry = std::min(first_entry, a);
    } else if (b >= 0.0) {
      inside = true;
      start = std::min(start, a);
    }
  }
  if (!inside) return first_entry > max_gap_m ? kInf : first_entry;
  if (parts_.size() == 1) return start;
  // going back from p: a part whose stretch overlaps the one found so far extends it (the union
  // of overlapping stretches is one), until none does (rare: a pad point inside a compound)
  for (bool grown = true; grown;) {
    grown = false;
    for (const Part& p : parts_) {
      double a, b;
      if (interval(p, a, b) && a < start && b >= start) {
        start = a;
        grown = true;
      }
    }
  }
  return start;
}

}  // namespace haptex
