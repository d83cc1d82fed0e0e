// Ferrari–Canny ε (Q1) for planar grasps of up to kMaxGraspContacts contacts (SCIENCE §3.3), and
// the small exact 3-D convex hull it rests on.
//
// A planar friction cone has exactly two edges, n ± μ t, so the 2k edge wrenches
//   w_i± = [n_i ± μ_i t_i;  (r_i × (n_i ± μ_i t_i))_z / ρ],   r_i = p_WC_i − p_WR,
// describe the grasp without approximation (each edge has unit normal component). ε is the
// distance from the origin of wrench space to the boundary of the convex hull of these ≤ 8
// points, and 0 when the origin is not strictly inside (no force closure).
//
// Properties (tested): ε = 0 at marginal configurations; ε is non-decreasing in μ (the μ edges lie
// on the segment between the μ' > μ edges, so the hull only grows); ε is invariant to a rigid
// motion of the whole grasp when the reference point moves with it (rotation acts orthogonally on
// the force part and leaves the torque unchanged). It does depend on ρ and on the reference point.
#pragma once

#include "grasp/grasp_stability.h"

#include <Eigen/Core>

#include <array>
#include <span>

namespace haptex {

// The most points convex_hull_facets takes (the edge wrenches of kMaxGraspContacts contacts).
inline constexpr int kMaxHullPoints = 2 * kMaxGraspContacts;

// A supporting plane of a point set: every point x satisfies normal · x ≤ offset (within the
// tolerance), with |normal| = 1 and at least three non-collinear points on the plane.
struct HullPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double offset = 0.0;
};

// The facet planes of the convex hull of ≤ kMaxHullPoints points in R³.
struct HullFacets {
  // Affine dimension of the point set: 0 (one point or all equal), 1 (collinear), 2 (coplanar),
  // 3 (full). Decided with the same tolerance as the facet test.
  int dimension = 0;
  int count = 0;  // planes[0 .. count) are distinct
  // For dimension 3: the facet planes (a facet with more than three points appears once). For
  // dimension 2: the one plane of the set in both orientations. For dimension < 2: none.
  std::array<HullPlane, 56> planes{};  // C(8, 3) = 56 triples bound the number of facets
  double tolerance = 0.0;              // distance tolerance used, 1e-10 × the largest |x|
};

// Enumerates point triples and keeps every plane through three non-collinear points that has
// all points on one side (within the tolerance): exactly the facet planes, robust to coplanar
// subsets and to wholly coplanar or collinear sets.
// @pre points.size() ≤ kMaxHullPoints (larger inputs give dimension = −1 and no planes).
HullFacets convex_hull_facets(std::span<const Eigen::Vector3d> points);

// Signed depth of the origin in the hull: min over facets of offset (> 0 strictly inside,
// ≤ 0 on or outside). −∞ when the hull has an empty interior (dimension < 3).
double origin_depth_in_hull(const HullFacets& hull);

// The edge wrenches of a grasp (2 per contact, order i+, i−), torque divided by ρ.
struct EdgeWrenches {
  int count = 0;
  std::array<Eigen::Vector3d, kMaxHullPoints> w{};
};

// @pre contacts.size() ≤ kMaxGraspContacts, rho_m > 0 (aborts otherwise).
EdgeWrenches edge_wrenches(std::span<const GraspContact> contacts, Vec2 p_WR_m, double rho_m);

struct EpsilonQuality {
  bool valid = false;        // false: bad input (message says which); epsilon is then NaN
  const char* message = "";  // static text, empty when valid
  bool force_closure = false;  // origin strictly inside the hull of the edge wrenches
  // ε ≥ 0: radius of the largest origin-centred ball inside the hull, in N per newton of total
  // normal force (the unit of the edge wrenches). 0 without force closure.
  double epsilon = std::numeric_limits<double>::quiet_NaN();
  int hull_dimension = 0;
  int facet_count = 0;
};

// Ferrari–Canny ε for 1 ≤ k ≤ kMaxGraspContacts contacts with torques about p_WR_m divided by
// rho_m (m; > 0; the object radius, say). Never throws, never allocates: a contact count out of
// range, a non-unit normal, a negative μ or ρ ≤ 0 give valid = false.
EpsilonQuality ferrari_canny_epsilon(std::span<const GraspContact> contacts, Vec2 p_WR_m,
                                     double rho_m);

}  // namespace haptex
