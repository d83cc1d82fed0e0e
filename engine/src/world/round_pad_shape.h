// The round fingertip pad as a Bullet convex shape: the convex hull of the same points a
// btConvexHullShape of the pad would hold (an arc of `arc_segments` facets at z = ±zi, then four
// back corners), with the same margin, AABB and support points, found without scanning every
// point. Private to engine/src/world/ (it includes Bullet).
//
// Why: GJK asks a convex shape for support points about 18 times per pad contact per step, and
// btConvexHullShape answers each by a dot product with all 262 points (measured: 23 % of the raw
// Bullet step of the held ball). The pad's points lie on one arc, so the best arc point is next to
// the arc angle of the direction; this class evaluates only a few neighbours there, at the arc's
// ends (for directions pointing back, the arc's maximum is at an end) and the corners.
//
// Exactness: the support point is the one btVector3::maxDot would pick over all points (the first
// maximum of the same dot products, computed the same way), so GJK, contacts and the whole
// simulation are bit for bit those of the hull. The window is wide enough for that whenever the
// in-plane part of the direction is not negligible: away from the arc angle the dot product falls
// by at least rho·|d_plane|·(1 − cos 2Δa), about 2e-6 |d_plane| at 25 mm and 128 facets, far above
// the rounding of the dot products (~1e-17 |d|). Directions with |d_plane| < 1e-6 |d| (nearly along
// z, where rounding decides between many equal candidates), and non-finite ones, use the full scan.
// tests/engine/world/world_setup_test.cc checks this against the full scan.
#pragma once

#include "world/bullet_includes.h"

#include <vector>

namespace haptex::world_detail {

class RoundPadShape : public btConvexInternalAabbCachingShape {
 public:
  // `points` in the order described above: for k = 0..arc_segments, (arc point k, z = +zi), then
  // (arc point k, z = −zi); then the four back corners. Arc point k sits at angle
  // a_k = −half_angle_rad + 2·half_angle_rad·k/arc_segments about the arc's centre on the x axis.
  RoundPadShape(std::vector<btVector3> points, int arc_segments, double half_angle_rad, double margin);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& vec) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* vectors,
                                                         btVector3* support_out,
                                                         int num_vectors) const override;
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override;
  const char* getName() const override { return "HaptexRoundPad"; }
  int getNumPreferredPenetrationDirections() const override { return 0; }
  void getPreferredPenetrationDirection(int, btVector3& v) const override { v.setValue(0, 0, 0); }

  // The support point by the full scan (btConvexHullShape's own answer), for tests.
  btVector3 support_by_full_scan(const btVector3& vec) const;
  const std::vector<btVector3>& points() const { return points_; }

 private:
  std::vector<btVector3> points_;
  int segments_;
  double half_angle_;
};

}  // namespace haptex::world_detail
