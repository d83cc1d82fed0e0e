// Internal planar geometry for the objects module: vector helpers, the cross-section at z = 0 of
// a primitive part (circle or rotated rectangle) with its signed distance and half height, and
// the curve intersections the union boundary and the mass integrator split at. Not installed.
#pragma once

#include "core/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace haptex::objects_internal {

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline Vec2 perp(Vec2 a) { return {-a.y, a.x}; }  // rotated +90°
inline Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return {a.x / n, a.y / n};
}
inline Vec2 polar(double r, double angle_rad) { return {r * std::cos(angle_rad), r * std::sin(angle_rad)}; }

// Angle wrapped to [0, 2π).
inline double wrap_2pi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  if (a >= 2.0 * kPi) a = 0.0;
  return a;
}

// Cross-section of one part at z = 0, in O. Parts are centred on z = 0, so a sphere's section is
// its great circle.
struct PartSection {
  PrimitiveKind kind = PrimitiveKind::sphere;
  Vec2 centre_O{};
  double radius_m = 0.0;           // sphere, cylinder
  Vec2 half_extents_m{};           // box
  Vec2 axis_x_O{1.0, 0.0};         // box local x axis in O
  double half_depth_m = 0.0;       // box, cylinder
  std::array<Vec2, 4> corners_O{};  // box corners, counter-clockwise

  bool is_round() const { return kind != PrimitiveKind::box; }
};

inline PartSection make_section(const PrimitiveConfig& part) {
  PartSection s;
  s.kind = part.kind;
  s.centre_O = {part.X_OP.x_m, part.X_OP.y_m};
  s.radius_m = part.radius_m;
  s.half_extents_m = part.half_extents_m;
  s.half_depth_m = part.half_depth_m;
  s.axis_x_O = {std::cos(part.X_OP.theta_rad), std::sin(part.X_OP.theta_rad)};
  const Vec2 ax = s.axis_x_O;
  const Vec2 ay = perp(ax);
  const double a = s.half_extents_m.x;
  const double b = s.half_extents_m.y;
  s.corners_O = {s.centre_O + (-a) * ax + (-b) * ay, s.centre_O + a * ax + (-b) * ay,
                 s.centre_O + a * ax + b * ay, s.centre_O + (-a) * ax + b * ay};
  return s;
}

// Signed distance from p to the section's boundary (< 0 inside).
inline double signed_distance(const PartSection& s, Vec2 p_O) {
  const Vec2 d = p_O - s.centre_O;
  if (s.is_round()) return norm(d) - s.radius_m;
  const Vec2 q{std::abs(dot(d, s.axis_x_O)), std::abs(dot(d, perp(s.axis_x_O)))};
  const Vec2 e{q.x - s.half_extents_m.x, q.y - s.half_extents_m.y};
  const Vec2 outside{std::max(e.x, 0.0), std::max(e.y, 0.0)};
  return norm(outside) + std::min(std::max(e.x, e.y), 0.0);
}

// Outward unit normal of the section's boundary at (or near) p.
inline Vec2 outward_normal(const PartSection& s, Vec2 p_O) {
  const Vec2 d = p_O - s.centre_O;
  if (s.is_round()) return unit(d);
  const Vec2 ay = perp(s.axis_x_O);
  const double qx = dot(d, s.axis_x_O);
  const double qy = dot(d, ay);
  const double ex = std::abs(qx) - s.half_extents_m.x;
  const double ey = std::abs(qy) - s.half_extents_m.y;
  if (ex > 0.0 && ey > 0.0) {
    return unit(std::copysign(ex, qx) * s.axis_x_O + std::copysign(ey, qy) * ay);
  }
  return ex > ey ? std::copysign(1.0, qx) * s.axis_x_O : std::copysign(1.0, qy) * ay;
}

// Half of the part's extent along z above the point (x, y) of the plane; 0 outside.
inline double half_height(const PartSection& s, Vec2 p_O) {
  const Vec2 d = p_O - s.centre_O;
  switch (s.kind) {
    case PrimitiveKind::sphere: {
      const double h2 = s.radius_m * s.radius_m - dot(d, d);
      return h2 > 0.0 ? std::sqrt(h2) : 0.0;
    }
    case PrimitiveKind::cylinder:
      return dot(d, d) < s.radius_m * s.radius_m ? s.half_depth_m : 0.0;
    case PrimitiveKind::box: {
      const double qx = std::abs(dot(d, s.axis_x_O));
      const double qy = std::abs(dot(d, perp(s.axis_x_O)));
      return (qx < s.half_extents_m.x && qy < s.half_extents_m.y) ? s.half_depth_m : 0.0;
    }
    case PrimitiveKind::convex_hull:  // never reaches the 2-D code (mesh objects have their own)
      return 0.0;
  }
  return 0.0;
}

// ---------------------------------------------------------------- intersections
// Each returns the intersection points (possibly one for a tangency). `tol_m` is the distance
// below which two curves count as touching.

struct Circle2 {
  Vec2 centre;
  double radius;
};
struct Segment2 {
  Vec2 a;
  Vec2 b;
};

inline std::vector<Vec2> intersect(const Circle2& c1, const Circle2& c2, double tol_m) {
  const Vec2 d = c2.centre - c1.centre;
  const double dist = norm(d);
  if (dist < tol_m) return {};  // concentric: equal circles coincide, others never meet
  if (dist > c1.radius + c2.radius + tol_m) return {};
  if (dist < std::abs(c1.radius - c2.radius) - tol_m) return {};
  const Vec2 u = (1.0 / dist) * d;
  const double a = (dist * dist + c1.radius * c1.radius - c2.radius * c2.radius) / (2.0 * dist);
  const double h2 = c1.radius * c1.radius - a * a;
  const Vec2 mid = c1.centre + a * u;
  if (h2 <= tol_m * tol_m) return {mid};
  const double h = std::sqrt(h2);
  return {mid + h * perp(u), mid + (-h) * perp(u)};
}

inline std::vector<Vec2> intersect(const Segment2& s, const Circle2& c, double tol_m) {
  const Vec2 d = s.b - s.a;
  const double len2 = dot(d, d);
  const Vec2 f = s.a - c.centre;
  const double t_closest = -dot(f, d) / len2;
  const Vec2 closest = f + t_closest * d;
  const double dist = norm(closest);
  if (dist > c.radius + tol_m) return {};
  const double len = std::sqrt(len2);
  const double t_tol = tol_m / len;
  std::vector<Vec2> out;
  auto add = [&](double t) {
    if (t >= -t_tol && t <= 1.0 + t_tol) out.push_back(s.a + std::clamp(t, 0.0, 1.0) * d);
  };
  if (dist > c.radius - tol_m) {
    add(t_closest);
  } else {
    const double dt = std::sqrt(c.radius * c.radius - dist * dist) / len;
    add(t_closest - dt);
    add(t_closest + dt);
  }
  return out;
}

inline std::vector<Vec2> intersect(const Segment2& s1, const Segment2& s2, double tol_m) {
  const Vec2 d1 = s1.b - s1.a;
  const Vec2 d2 = s2.b - s2.a;
  const double l1 = norm(d1);
  const double l2 = norm(d2);
  const double den = cross(d1, d2);
  std::vector<Vec2> out;
  if (std::abs(den) > 1e-12 * l1 * l2) {
    const Vec2 r = s2.a - s1.a;
    const double t = cross(r, d2) / den;
    const double u = cross(r, d1) / den;
    const double t_tol = tol_m / l1;
    const double u_tol = tol_m / l2;
    if (t >= -t_tol && t <= 1.0 + t_tol && u >= -u_tol && u <= 1.0 + u_tol)
      out.push_back(s1.a + std::clamp(t, 0.0, 1.0) * d1);
    return out;
  }
  // parallel: only collinear overlaps matter; report the endpoints of each lying on the other
  if (std::abs(cross(d1, s2.a - s1.a)) / l1 > tol_m) return out;
  auto on = [&](const Segment2& s, Vec2 p) {
    const Vec2 d = s.b - s.a;
    const double t = dot(p - s.a, d) / dot(d, d);
    const double t_tol = tol_m / norm(d);
    return t >= -t_tol && t <= 1.0 + t_tol;
  };
  for (Vec2 p : {s2.a, s2.b})
    if (on(s1, p)) out.push_back(p);
  for (Vec2 p : {s1.a, s1.b})
    if (on(s2, p)) out.push_back(p);
  return out;
}

}  // namespace haptex::objects_internal
