// Exact convex hull facets of ≤ 8 points by triple enumeration, and the Ferrari–Canny ε.
#include "grasp/epsilon_quality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace haptex {
namespace {

// distance tolerance of the hull, relative to the size of the point set
constexpr double kRelativeHullTolerance = 1e-10;
// two unit facet normals closer than this are the same facet
constexpr double kSameNormalTolerance = 1e-8;

bool same_plane(const HullPlane& a, const HullPlane& b, double tolerance) {
  return (a.normal - b.normal).norm() <= kSameNormalTolerance &&
         std::abs(a.offset - b.offset) <= tolerance;
}

void add_plane(HullFacets& hull, const HullPlane& plane) {
  for (int i = 0; i < hull.count; ++i) {
    if (same_plane(hull.planes[static_cast<size_t>(i)], plane, hull.tolerance)) return;
  }
  if (hull.count < static_cast<int>(hull.planes.size())) {
    hull.planes[static_cast<size_t>(hull.count++)] = plane;
  }
}

}  // namespace

HullFacets convex_hull_facets(std::span<const Eigen::Vector3d> points) {
  HullFacets hull;
  if (points.size() > static_cast<size_t>(kMaxHullPoints)) {
    hull.dimension = -1;
    return hull;
  }
  const int n = static_cast<int>(points.size());
  if (n == 0) return hull;

  // tolerance from the size of the set
  double scale = 0.0;
  for (const auto& p : points) scale = std::max(scale, p.norm());
  hull.tolerance = kRelativeHullTolerance * scale;
  const double tol = hull.tolerance;

  // dimension ≥ 1 when two points differ
  for (int i = 0; i < n && hull.dimension == 0; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if ((points[static_cast<size_t>(j)] - points[static_cast<size_t>(i)]).norm() > tol) {
        hull.dimension = 1;
        break;
      }
    }
  }

  // every non-collinear triple spans a plane; keep the ones with all points on one side
  bool any_off_plane = false;
  bool any_plane = false;
  HullPlane set_plane;  // the plane of a coplanar set (dimension 2)
  int supporting = 0;
  std::array<HullPlane, 56> candidates{};
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const Eigen::Vector3d& pi = points[static_cast<size_t>(i)];
        const Eigen::Vector3d& pj = points[static_cast<size_t>(j)];
        const Eigen::Vector3d& pk = points[static_cast<size_t>(k)];
        const Eigen::Vector3d normal = (pj - pi).cross(pk - pi);
        const double longest =
            std::max({(pj - pi).norm(), (pk - pi).norm(), (pk - pj).norm()});
        // skip collinear triples: the smallest triangle height must exceed the tolerance
        if (!(normal.norm() > tol * longest) || longest <= tol) continue;
        const Eigen::Vector3d a = normal.normalized();
        const double b = a.dot(pi);
        double d_min = 0.0;
        double d_max = 0.0;
        for (int l = 0; l < n; ++l) {
          const double d = a.dot(points[static_cast<size_t>(l)]) - b;
          d_min = std::min(d_min, d);
          d_max = std::max(d_max, d);
        }
        any_plane = true;
        if (d_max > tol || d_min < -tol) any_off_plane = true;
        if (d_max <= tol && d_min >= -tol) {
          set_plane = HullPlane{a, b};
          continue;  // all points on this plane: only meaningful for a coplanar set
        }
        if (d_max <= tol) {
          candidates[static_cast<size_t>(supporting++)] = HullPlane{a, b};
        } else if (d_min >= -tol) {
          candidates[static_cast<size_t>(supporting++)] = HullPlane{-a, -b};
        }
      }
    }
  }

  if (any_off_plane) {
    hull.dimension = 3;
    for (int s = 0; s < supporting; ++s) add_plane(hull, candidates[static_cast<size_t>(s)]);
  } else if (any_plane) {
    hull.dimension = 2;
    add_plane(hull, set_plane);
    add_plane(hull, HullPlane{-set_plane.normal, -set_plane.offset});
  }
  return hull;
}

double origin_depth_in_hull(const HullFacets& hull) {
  if (hull.dimension < 3 || hull.count == 0) return -std::numeric_limits<double>::infinity();
  double depth = std::numeric_limits<double>::infinity();
  for (int i = 0; i < hull.count; ++i) {
    depth = std::min(depth, hull.planes[static_cast<size_t>(i)].offset);
  }
  return depth;
}

EdgeWrenches edge_wrenches(std::span<const GraspContact> contacts, Vec2 p_WR_m, double rho_m) {
  if (contacts.size() > static_cast<size_t>(kMaxGraspContacts) || !(rho_m > 0.0)) {
    std::fprintf(stderr, "%s:%d: check failed: edge_wrenches needs <= %d contacts and rho_m > 0\n",
                 __FILE__, __LINE__, kMaxGraspContacts);
    std::abort();
  }
  EdgeWrenches out;
  for (const GraspContact& c : contacts) {
    const Vec2 t = contact_tangent_W(c);
    const double rx = c.p_WC_m.x - p_WR_m.x;
    const double ry = c.p_WC_m.y - p_WR_m.y;
    for (const double sign : {1.0, -1.0}) {
      // one cone edge: unit normal force plus ±μ tangential force
      const double fx = c.n_C_W.x + sign * c.mu * t.x;
      const double fy = c.n_C_W.y + sign * c.mu * t.y;
      out.w[static_cast<size_t>(out.count++)] = Eigen::Vector3d(fx, fy, (rx * fy - ry * fx) / rho_m);
    }
  }
  return out;
}

EpsilonQuality ferrari_canny_epsilon(std::span<const GraspContact> contacts, Vec2 p_WR_m,
                                     double rho_m) {
  EpsilonQuality out;
  // validate without aborting: this runs inside the tick loop
  if (contacts.empty() || contacts.size() > static_cast<size_t>(kMaxGraspContacts)) {
    out.message = "expected 1 to kMaxGraspContacts (4) contacts";
    return out;
  }
  if (!(rho_m > 0.0) || !std::isfinite(rho_m)) {
    out.message = "characteristic length rho_m must be finite and > 0";
    return out;
  }
  for (const GraspContact& c : contacts) {
    const double norm = std::hypot(c.n_C_W.x, c.n_C_W.y);
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6) {
      out.message = "contact normal is not a finite unit vector";
      return out;
    }
    if (!(c.mu >= 0.0) || !std::isfinite(c.mu) || !std::isfinite(c.p_WC_m.x) ||
        !std::isfinite(c.p_WC_m.y)) {
      out.message = "contact point or friction coefficient is not finite (or mu < 0)";
      return out;
    }
  }

  // hull of the edge wrenches, then the depth of the origin in it
  const EdgeWrenches edges = edge_wrenches(contacts, p_WR_m, rho_m);
  const HullFacets hull =
      convex_hull_facets(std::span<const Eigen::Vector3d>(edges.w.data(), static_cast<size_t>(edges.count)));
  const double depth = origin_depth_in_hull(hull);
  out.valid = true;
  out.hull_dimension = hull.dimension;
  out.facet_count = hull.count;
  out.force_closure = depth > hull.tolerance;
  out.epsilon = out.force_closure ? depth : 0.0;
  return out;
}

}  // namespace haptex
