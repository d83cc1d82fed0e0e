#include "world/round_pad_shape.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace haptex::world_detail {

namespace {
constexpr int kWindow = 3;     // arc points either side of the direction's arc angle
constexpr int kEndWindow = 2;  // arc points at each end
// Below this ratio |d_plane| / |d| rounding may decide between many arc points: full scan.
constexpr double kMinPlaneFraction = 1e-6;
}  // namespace

RoundPadShape::RoundPadShape(std::vector<btVector3> points, int arc_segments, double half_angle_rad,
                             double margin)
    : points_(std::move(points)), segments_(arc_segments), half_angle_(half_angle_rad) {
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  setMargin(margin);
  recalcLocalAabb();  // through the full scan below: the hull's own AABB
}

btVector3 RoundPadShape::support_by_full_scan(const btVector3& vec) const {
  btScalar best = 0.0;
  const long i = vec.maxDot(points_.data(), static_cast<long>(points_.size()), best);
  return points_[static_cast<size_t>(i < 0 ? 0 : i)];  // -1 only for a NaN direction (as Bullet)
}

btVector3 RoundPadShape::localGetSupportingVertexWithoutMargin(const btVector3& vec) const {
  const double plane2 = vec.x() * vec.x() + vec.y() * vec.y();
  const double all2 = plane2 + vec.z() * vec.z();
  if (!std::isfinite(all2) || !(plane2 > kMinPlaneFraction * kMinPlaneFraction * all2)) {
    return support_by_full_scan(vec);
  }
  // Arc index nearest to the direction's angle about the arc centre (clamped to the arc).
  const double step = 2.0 * half_angle_ / segments_;
  const double k_real = (std::atan2(vec.y(), vec.x()) + half_angle_) / step;
  const int k_opt = static_cast<int>(std::lround(std::clamp(k_real, 0.0, static_cast<double>(segments_))));
  // Candidate index ranges of arc points, in increasing order, merged where they overlap.
  std::pair<int, int> ranges[3] = {{0, kEndWindow},
                                   {std::max(0, k_opt - kWindow), std::min(segments_, k_opt + kWindow)},
                                   {segments_ - kEndWindow, segments_}};
  btScalar best = -SIMD_INFINITY;
  long best_index = -1;
  auto consider = [&](long i) {  // the same dot product and tie rule as btVector3::maxDot
    const btScalar dot = points_[static_cast<size_t>(i)].dot(vec);
    if (dot > best) {
      best = dot;
      best_index = i;
    }
  };
  int next = 0;  // first arc index not yet considered
  for (const auto& [lo, hi] : ranges) {
    for (int k = std::max(lo, next); k <= hi; ++k) {
      consider(2L * k);
      consider(2L * k + 1);
    }
    next = std::max(next, hi + 1);
  }
  for (long i = 2L * (segments_ + 1); i < static_cast<long>(points_.size()); ++i) consider(i);
  return points_[static_cast<size_t>(best_index < 0 ? 0 : best_index)];
}

void RoundPadShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* vectors,
                                                                      btVector3* support_out,
                                                                      int num_vectors) const {
  for (int j = 0; j < num_vectors; ++j) {  // construction only (the AABB): the full scan
    btScalar best = 0.0;
    const long i = vectors[j].maxDot(points_.data(), static_cast<long>(points_.size()), best);
    support_out[j] = points_[static_cast<size_t>(i < 0 ? 0 : i)];
    support_out[j][3] = best;
  }
}

void RoundPadShape::calculateLocalInertia(btScalar mass, btVector3& inertia) const {
  // As btPolyhedralConvexShape: the box of the AABB (not used: link inertias are set directly).
  btVector3 lo, hi;
  btTransform identity;
  identity.setIdentity();
  getAabb(identity, lo, hi);
  const btVector3 e = hi - lo;
  inertia.setValue(mass / 12.0 * (e.y() * e.y() + e.z() * e.z()), mass / 12.0 * (e.x() * e.x() + e.z() * e.z()),
                   mass / 12.0 * (e.x() * e.x() + e.y() * e.y()));
}

}  // namespace haptex::world_detail
