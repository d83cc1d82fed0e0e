// Object descriptions → convex parts, mass properties and the sampled true contour.
#include "objects/objects.h"

#include "core/errors.h"
#include "objects/geometry2d.h"
#include "objects/mesh_object.h"
#include "objects/union_boundary.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace haptex {

using namespace objects_internal;

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

// Half-angle, seen from the centre, that a ridge of this width occupies outside the round body:
// its roots lie on the circle at tangential offset ±w/2, i.e. at polar angle ±asin(w / 2R).
double ridge_half_angle_rad(double radius_m, double width_m) {
  return std::asin(0.5 * width_m / radius_m);
}

// Every problem found in the description, one per line, "key.path: what; what is allowed".
std::vector<std::string> validate(const ObjectConfig& o) {
  if (o.shape == ObjectShape::mesh) {
    std::vector<std::string> problems = validate_mesh(o);
    if (!o.features.empty()) problems.push_back("object.features: surface features need a sphere or a disc; this object is a mesh");
    if (!o.parts.empty()) problems.push_back("object.parts: only a compound object has parts");
    return problems;
  }
  std::vector<std::string> problems;
  const bool round = o.shape == ObjectShape::sphere || o.shape == ObjectShape::disc;
  if (!positive(o.mass_kg)) problems.push_back("object.mass_kg: must be > 0 (got " + num(o.mass_kg) + ")");
  if (round && !positive(o.radius_m))
    problems.push_back("object.radius_m: must be > 0 (got " + num(o.radius_m) + ")");
  if (o.shape == ObjectShape::disc || o.shape == ObjectShape::box || o.shape == ObjectShape::bar) {
    if (!positive(o.depth_m)) problems.push_back("object.depth_m: must be > 0 (got " + num(o.depth_m) + ")");
  }
  if (o.shape == ObjectShape::box || o.shape == ObjectShape::bar) {
    if (!positive(o.size_m.x) || !positive(o.size_m.y))
      problems.push_back("object.size_m: both sizes must be > 0 (got " + num(o.size_m.x) + ", " +
                         num(o.size_m.y) + ")");
  }
  if (!round && !o.features.empty())
    problems.push_back("object.features: surface features need a sphere or a disc; this object is not round");
  if (o.shape != ObjectShape::compound && !o.parts.empty())
    problems.push_back("object.parts: only a compound object has parts");
  if (o.shape == ObjectShape::compound) {
    if (o.parts.empty()) problems.push_back("object.parts: a compound object needs at least one part");
    for (size_t i = 0; i < o.parts.size(); ++i) {
      const PrimitiveConfig& p = o.parts[i];
      const std::string key = "object.parts[" + std::to_string(i) + "]";
      const bool pose_ok =
          std::isfinite(p.X_OP.x_m) && std::isfinite(p.X_OP.y_m) && std::isfinite(p.X_OP.theta_rad);
      if (!pose_ok) problems.push_back(key + ".X_OP: must be finite");
      switch (p.kind) {
        case PrimitiveKind::sphere:
          if (!positive(p.radius_m)) problems.push_back(key + ".radius_m: must be > 0 (got " + num(p.radius_m) + ")");
          break;
        case PrimitiveKind::cylinder:
          if (!positive(p.radius_m)) problems.push_back(key + ".radius_m: must be > 0 (got " + num(p.radius_m) + ")");
          if (!positive(p.half_depth_m))
            problems.push_back(key + ".half_depth_m: must be > 0 (got " + num(p.half_depth_m) + ")");
          break;
        case PrimitiveKind::box:
          if (!positive(p.half_extents_m.x) || !positive(p.half_extents_m.y))
            problems.push_back(key + ".half_extents_m: both must be > 0 (got " + num(p.half_extents_m.x) +
                               ", " + num(p.half_extents_m.y) + ")");
          if (!positive(p.half_depth_m))
            problems.push_back(key + ".half_depth_m: must be > 0 (got " + num(p.half_depth_m) + ")");
          break;
        case PrimitiveKind::convex_hull:
          problems.push_back(key + ".kind: convex_hull parts come from mesh objects (shape: mesh); "
                                   "not supported in a compound yet");
          break;
      }
    }
  }
  if (round && positive(o.radius_m)) {
    const double r = o.radius_m;
    for (size_t i = 0; i < o.features.size(); ++i) {
      const SurfaceFeatureConfig& f = o.features[i];
      const std::string key = "object.features[" + std::to_string(i) + "]";
      if (f.kind == FeatureKind::groove) {
        problems.push_back(key + ".kind: grooves need mesh geometry, not yet supported "
                                 "(a groove cannot be built from convex parts added to a convex body)");
        continue;
      }
      if (!std::isfinite(f.angle_deg)) problems.push_back(key + ".angle_deg: must be finite");
      if (!positive(f.height_m) || f.height_m >= r)
        problems.push_back(key + ".height_m: must be in (0, radius_m = " + num(r) + ") m (got " +
                           num(f.height_m) + ")");
      if (!positive(f.width_m) || f.width_m >= r)
        problems.push_back(key + ".width_m: must be in (0, radius_m = " + num(r) + ") m (got " +
                           num(f.width_m) + ")");
    }
    // ridges must stay apart outside the body: ridge k spans ±asin(w_k / 2R) about its angle
    for (size_t i = 0; i < o.features.size(); ++i) {
      for (size_t j = i + 1; j < o.features.size(); ++j) {
        const SurfaceFeatureConfig& a = o.features[i];
        const SurfaceFeatureConfig& b = o.features[j];
        if (a.kind != FeatureKind::ridge || b.kind != FeatureKind::ridge) continue;
        if (!(a.width_m > 0.0 && a.width_m < r && b.width_m > 0.0 && b.width_m < r)) continue;
        const double sep = std::abs(std::remainder(deg_to_rad(a.angle_deg - b.angle_deg), 2.0 * kPi));
        const double need = ridge_half_angle_rad(r, a.width_m) + ridge_half_angle_rad(r, b.width_m);
        if (!(sep > need))
          problems.push_back("object.features[" + std::to_string(i) + "], [" + std::to_string(j) +
                             "]: the ridges overlap (" + num(rad_to_deg(sep)) + " deg apart, need more than " +
                             num(rad_to_deg(need)) + " deg)");
      }
    }
  }
  return problems;
}

struct BuiltParts {
  std::vector<PrimitiveConfig> parts;
  std::vector<int> part_feature;  // per part: index into features, or -1
};

// @pre validate(o) is empty.
BuiltParts build_parts(const ObjectConfig& o) {
  BuiltParts out;
  auto add = [&](const PrimitiveConfig& p, int feature) {
    out.parts.push_back(p);
    out.part_feature.push_back(feature);
  };
  switch (o.shape) {
    case ObjectShape::sphere:
    case ObjectShape::disc: {
      const bool sphere = o.shape == ObjectShape::sphere;
      PrimitiveConfig body;
      body.kind = sphere ? PrimitiveKind::sphere : PrimitiveKind::cylinder;
      body.radius_m = o.radius_m;
      body.half_depth_m = sphere ? 0.0 : 0.5 * o.depth_m;
      add(body, -1);
      const double r = o.radius_m;
      for (size_t i = 0; i < o.features.size(); ++i) {
        const SurfaceFeatureConfig& f = o.features[i];
        const double half_w = 0.5 * f.width_m;
        const double half_z = sphere ? half_w : 0.5 * o.depth_m;
        // inner face: deep enough that the inner corners (±w/2 across, ±half_z along z for a
        // sphere, whose section shrinks off the plane; a cylinder's does not) lie strictly inside
        const double corner_z = sphere ? half_z : 0.0;
        const double r_corners = std::sqrt(r * r - half_w * half_w - corner_z * corner_z);
        const double r_inner = r_corners - 0.25 * f.width_m;
        const double r_outer = r + f.height_m;
        const double angle = deg_to_rad(f.angle_deg);
        PrimitiveConfig box;
        box.kind = PrimitiveKind::box;
        box.half_extents_m = {0.5 * (r_outer - r_inner), half_w};  // x radial, y tangential
        box.half_depth_m = half_z;
        const double r_centre = 0.5 * (r_outer + r_inner);
        box.X_OP = Pose2{r_centre * std::cos(angle), r_centre * std::sin(angle), angle};
        add(box, static_cast<int>(i));
      }
      break;
    }
    case ObjectShape::box:
    case ObjectShape::bar: {
      PrimitiveConfig box;
      box.kind = PrimitiveKind::box;
      box.half_extents_m = {0.5 * o.size_m.x, 0.5 * o.size_m.y};
      box.half_depth_m = 0.5 * o.depth_m;
      add(box, -1);
      break;
    }
    case ObjectShape::compound:
      for (const PrimitiveConfig& p : o.parts) add(p, -1);
      break;
    case ObjectShape::mesh:  // built by build_mesh_geometry
      break;
  }
  return out;
}

BuiltParts checked_parts(const ObjectConfig& o) {
  std::vector<std::string> problems = validate(o);
  if (!problems.empty()) throw ConfigError(problems);
  return build_parts(o);
}

double bounding_radius_3d(const std::vector<PrimitiveConfig>& parts) {
  double r = 0.0;
  for (const PrimitiveConfig& p : parts) {
    const PartSection s = make_section(p);
    switch (p.kind) {
      case PrimitiveKind::sphere:
        r = std::max(r, norm(s.centre_O) + p.radius_m);
        break;
      case PrimitiveKind::cylinder:
        r = std::max(r, std::hypot(norm(s.centre_O) + p.radius_m, p.half_depth_m));
        break;
      case PrimitiveKind::box:
        for (Vec2 c : s.corners_O) r = std::max(r, std::hypot(norm(c), p.half_depth_m));
        break;
      case PrimitiveKind::convex_hull:
        for (const Vec3& q : p.points_O)
          r = std::max(r, std::hypot(norm(s.centre_O) + std::hypot(q.x, q.y), q.z));
        break;
    }
  }
  return r;
}

}  // namespace

ObjectGeometry build_object_geometry(const ObjectConfig& object) {
  if (object.shape == ObjectShape::mesh) {
    (void)checked_parts(object);
    return build_mesh_geometry(object);
  }
  const BuiltParts built = checked_parts(object);
  ObjectGeometry g;
  g.parts = built.parts;
  g.mass_kg = object.mass_kg;
  g.bounding_radius_m = bounding_radius_3d(g.parts);
  const double m = object.mass_kg;
  const bool plain = object.features.empty();
  if (object.shape == ObjectShape::sphere && plain) {
    const double r = object.radius_m;
    g.volume_m3 = 4.0 / 3.0 * kPi * r * r * r;
    g.inertia_zz_kg_m2 = 0.4 * m * r * r;
  } else if (object.shape == ObjectShape::disc && plain) {
    const double r = object.radius_m;
    g.volume_m3 = kPi * r * r * object.depth_m;
    g.inertia_zz_kg_m2 = 0.5 * m * r * r;
  } else if (object.shape == ObjectShape::box || object.shape == ObjectShape::bar) {
    const double a = object.size_m.x;
    const double b = object.size_m.y;
    g.volume_m3 = a * b * object.depth_m;
    g.inertia_zz_kg_m2 = m * (a * a + b * b) / 12.0;
  } else {
    (void)union_boundary(g.parts);  // throws if the parts do not form one connected body
    const MassProperties mp = integrate_mass_properties(g.parts);
    g.volume_m3 = mp.volume_m3;
    g.com_O = mp.com_O;
    g.inertia_zz_kg_m2 = m * mp.inertia_zz_per_kg_m2;
  }
  return g;
}

namespace {

// Where the ray from the origin along +x leaves the boundary: piece index and length along it.
// Falls back to the first piece start counter-clockwise after angle 0 when the ray misses.
std::pair<size_t, double> find_start(const std::vector<BoundaryPiece>& loop) {
  double best_x = -1.0;
  size_t best_k = 0;
  double best_l = 0.0;
  auto offer = [&](double x, size_t k, double l) {
    if (x > 0.0 && x > best_x) {
      best_x = x;
      best_k = k;
      best_l = l;
    }
  };
  for (size_t k = 0; k < loop.size(); ++k) {
    const BoundaryPiece& p = loop[k];
    if (p.is_arc) {
      const double h2 = p.radius * p.radius - p.centre.y * p.centre.y;
      if (h2 < 0.0) continue;
      for (double sign : {-1.0, 1.0}) {
        const double x = p.centre.x + sign * std::sqrt(h2);
        const double along = wrap_2pi(std::atan2(-p.centre.y, x - p.centre.x) - p.start_angle);
        if (along <= p.sweep) offer(x, k, along * p.radius);
      }
    } else {
      const Vec2 d = p.b - p.a;
      if (d.y != 0.0) {
        const double t = -p.a.y / d.y;
        if (t >= 0.0 && t <= 1.0) offer(p.a.x + t * d.x, k, t * p.length());
      } else if (p.a.y == 0.0) {
        offer(std::max(p.a.x, p.b.x), k, p.a.x > p.b.x ? 0.0 : p.length());
      }
    }
  }
  if (best_x > 0.0) return {best_k, best_l};
  double best_angle = 10.0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const double angle = wrap_2pi(std::atan2(loop[k].a.y, loop[k].a.x));
    if (angle < best_angle) {
      best_angle = angle;
      best_k = k;
    }
  }
  return {best_k, 0.0};
}

}  // namespace

void true_contour_W(const ObjectConfig& object, double spacing_m, std::vector<Vec2>& points_W,
                    std::vector<Vec2>& normals_W) {
  const TrueContour contour = true_contour(object, spacing_m);
  const double c = std::cos(object.X_WO.theta_rad), s = std::sin(object.X_WO.theta_rad);
  points_W.clear();
  normals_W.clear();
  for (std::size_t i = 0; i < contour.points_O.size(); ++i) {
    const Vec2 q = contour.points_O[i], m = contour.normals_O[i];
    points_W.push_back({object.X_WO.x_m + c * q.x - s * q.y, object.X_WO.y_m + s * q.x + c * q.y});
    normals_W.push_back({c * m.x - s * m.y, s * m.x + c * m.y});
  }
}

TrueContour true_contour(const ObjectConfig& object, double spacing_m) {
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m))
    throw std::invalid_argument("true_contour: spacing_m must be > 0 (got " + num(spacing_m) + ")");
  if (object.shape == ObjectShape::mesh) {
    (void)checked_parts(object);
    if (spacing_m < 1e-6) throw std::invalid_argument("true_contour: spacing_m below 1 um for a mesh");
    return mesh_true_contour(object, spacing_m);
  }
  const BuiltParts built = checked_parts(object);
  std::vector<BoundaryPiece> loop = union_boundary(built.parts);

  // rotate the loop so that it starts where the +x ray leaves it, splitting the piece there
  {
    auto [k, l] = find_start(loop);
    const double tol = 1e-12 * loop[k].length();
    std::vector<BoundaryPiece> rotated;
    if (l >= loop[k].length() - tol) {
      k = (k + 1) % loop.size();
      l = 0.0;
    }
    if (l > tol) rotated.push_back(loop[k].tail(l));
    else rotated.push_back(loop[k]);
    for (size_t i = 1; i < loop.size(); ++i) rotated.push_back(loop[(k + i) % loop.size()]);
    if (l > tol) rotated.push_back(loop[k].head(l));
    loop = std::move(rotated);
  }

  TrueContour c;
  const size_t n_pieces = loop.size();
  std::vector<double> starts(n_pieces);
  std::vector<double> turns(n_pieces);  // turn at the start of each piece
  double s = 0.0;
  for (size_t k = 0; k < n_pieces; ++k) {
    starts[k] = s;
    s += loop[k].length();
    turns[k] = turning_angle(loop[(k + n_pieces - 1) % n_pieces], loop[k]);
  }
  const double perimeter = s;
  c.perimeter_m = perimeter;

  for (size_t k = 0; k < n_pieces; ++k) {
    const BoundaryPiece& p = loop[k];
    ContourPiece out;
    out.kind = p.is_arc ? ContourPiece::Kind::arc : ContourPiece::Kind::segment;
    out.start_arc_length_m = starts[k];
    out.length_m = p.length();
    out.start_O = p.a;
    out.end_O = p.b;
    out.centre_O = p.is_arc ? p.centre : Vec2{};
    out.radius_m = p.is_arc ? p.radius : 0.0;
    out.start_angle_rad = p.is_arc ? wrap_2pi(p.start_angle) : 0.0;
    out.curvature_1_m = p.curvature();
    c.pieces.push_back(out);
  }

  // corners, labelled by the parts they join
  constexpr double kCornerTol = 1e-9;  // rad; smaller turns are tangent-continuous joins
  for (size_t k = 0; k < n_pieces; ++k) {
    if (std::abs(turns[k]) <= kCornerTol) continue;
    const BoundaryPiece& before = loop[(k + n_pieces - 1) % n_pieces];
    const BoundaryPiece& after = loop[k];
    TrueFeature f;
    f.type = turns[k] > 0.0 ? TrueFeature::Type::convex : TrueFeature::Type::concave;
    f.arc_length_m = starts[k];
    f.p_O = after.a;
    f.turning_angle_rad = turns[k];
    f.label = "corner";
    const int fb = built.part_feature[static_cast<size_t>(before.part)];
    const int fa = built.part_feature[static_cast<size_t>(after.part)];
    int feature = -1;
    if (fb < 0 && fa >= 0) {
      feature = fa;
      f.label = "ridge_root_cw";  // entering the ridge, counter-clockwise
    } else if (fb >= 0 && fa < 0) {
      feature = fb;
      f.label = "ridge_root_ccw";
    } else if (fb >= 0 && fb == fa) {
      feature = fa;
      const Vec2 axis = polar(1.0, deg_to_rad(object.features[static_cast<size_t>(fa)].angle_deg));
      f.label = cross(axis, f.p_O) < 0.0 ? "ridge_top_cw" : "ridge_top_ccw";
    }
    if (feature >= 0) {
      f.source_feature = feature;
      f.source_feature_width_m = object.features[static_cast<size_t>(feature)].width_m;
    }
    c.features.push_back(f);
  }

  // uniform samples; curvature is the cell mean of κ, corners included as deltas
  const double n_real = std::round(perimeter / spacing_m);
  if (n_real > 1e8)
    throw std::invalid_argument("true_contour: spacing_m = " + num(spacing_m) + " gives more than 1e8 samples");
  const size_t n = static_cast<size_t>(std::max(1.0, n_real));
  const double ds = perimeter / static_cast<double>(n);
  c.sample_spacing_m = ds;

  auto piece_at = [&](double u) {  // index of the piece containing u ∈ [0, perimeter)
    const auto it = std::upper_bound(starts.begin(), starts.end(), u);
    return static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - starts.begin()) - 1));
  };
  // ∫ κ ds over [a, b) with 0 <= a <= b <= perimeter, corners at piece starts included
  auto kappa_integral = [&](double a, double b) {
    double sum = 0.0;
    for (size_t k = piece_at(a); k < n_pieces && starts[k] < b; ++k) {
      const double lo = std::max(a, starts[k]);
      const double hi = std::min(b, starts[k] + loop[k].length());
      if (hi > lo) sum += loop[k].curvature() * (hi - lo);
      if (starts[k] >= a && std::abs(turns[k]) > kCornerTol) sum += turns[k];
    }
    return sum;
  };

  c.points_O.reserve(n);
  c.normals_O.reserve(n);
  c.arc_length_m.reserve(n);
  c.curvature_1_m.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double u = ds * static_cast<double>(i);
    const size_t k = piece_at(u);
    const double l = std::clamp(u - starts[k], 0.0, loop[k].length());
    c.arc_length_m.push_back(u);
    c.points_O.push_back(loop[k].point_at(l));
    c.normals_O.push_back(loop[k].normal_at(l));
    const double a = u - 0.5 * ds;
    const double b = u + 0.5 * ds;
    double integral = 0.0;
    if (a < 0.0) {
      integral = kappa_integral(a + perimeter, perimeter) + kappa_integral(0.0, b);
    } else if (b > perimeter) {
      integral = kappa_integral(a, perimeter) + kappa_integral(0.0, b - perimeter);
    } else {
      integral = kappa_integral(a, b);
    }
    c.curvature_1_m.push_back(integral / ds);
  }
  return c;
}

}  // namespace haptex
