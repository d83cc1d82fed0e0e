// The small 3-D convex hull (exact facets of ≤ 8 points) and the Ferrari–Canny ε: known hulls,
// a brute-force support-function cross-check, degenerate sets, and ε's properties from
// SCIENCE §3.5 [D] (zero at marginal configurations, monotone in μ, invariant to rigid motion).
#include "grasp/epsilon_quality.h"

#include "engine/grasp/grasp_plants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace haptex {
namespace {

using testing::disc_contact;
using testing::disc_pair;
using testing::move_grasp;
using testing::move_point;
using testing::square_adjacent;
using testing::square_opposite;

HullFacets hull_of(const std::vector<Eigen::Vector3d>& p) { return convex_hull_facets(p); }

std::vector<Eigen::Vector3d> cube(double half, Eigen::Vector3d centre) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) {
    p.push_back(centre + half * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  return p;
}

TEST(ConvexHull, CubeHasSixFacets) {
  const HullFacets h = hull_of(cube(0.5, Eigen::Vector3d::Zero()));
  EXPECT_EQ(h.dimension, 3);
  EXPECT_EQ(h.count, 6);  // each face has 4 points (4 triples): counted once
  EXPECT_NEAR(origin_depth_in_hull(h), 0.5, 1e-15);
  for (int i = 0; i < h.count; ++i) {
    EXPECT_NEAR(h.planes[static_cast<size_t>(i)].normal.norm(), 1.0, 1e-15);
    EXPECT_NEAR(h.planes[static_cast<size_t>(i)].offset, 0.5, 1e-15);
  }
  // shifted: the origin is 0.2 inside one face, then outside
  EXPECT_NEAR(origin_depth_in_hull(hull_of(cube(0.5, Eigen::Vector3d(0.3, 0.0, 0.0)))), 0.2, 1e-15);
  EXPECT_LT(origin_depth_in_hull(hull_of(cube(0.5, Eigen::Vector3d(0.0, 0.0, 0.8)))), 0.0);
}

TEST(ConvexHull, PyramidWithCoplanarBase) {
  std::vector<Eigen::Vector3d> p{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}};
  const HullFacets h = hull_of(p);
  EXPECT_EQ(h.dimension, 3);
  EXPECT_EQ(h.count, 5);
  EXPECT_NEAR(origin_depth_in_hull(h), 0.0, 1e-15);  // the origin lies on the base
  // an interior point moved to the origin: distance to the slanted faces is (1 − z)/√2 at z
  for (auto& q : p) q -= Eigen::Vector3d(0.0, 0.0, 0.25);
  EXPECT_NEAR(origin_depth_in_hull(hull_of(p)), std::min(0.25, 0.75 / std::sqrt(2.0)), 1e-14);
}

TEST(ConvexHull, DegenerateSets) {
  // coplanar: a square in z = 0 (with a repeated point)
  const HullFacets flat = hull_of({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {1, 1, 0}});
  EXPECT_EQ(flat.dimension, 2);
  EXPECT_EQ(flat.count, 2);  // the plane, both orientations
  EXPECT_TRUE(std::isinf(origin_depth_in_hull(flat)));
  EXPECT_LT(origin_depth_in_hull(flat), 0.0);
  // collinear, single point, repeated point, empty
  EXPECT_EQ(hull_of({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-3, -3, -3}}).dimension, 1);
  EXPECT_EQ(hull_of({{1, 2, 3}}).dimension, 0);
  EXPECT_EQ(hull_of({{1, 2, 3}, {1, 2, 3}}).dimension, 0);
  EXPECT_EQ(hull_of({}).dimension, 0);
  EXPECT_EQ(hull_of({}).count, 0);
  // too many points
  EXPECT_EQ(hull_of(std::vector<Eigen::Vector3d>(9, Eigen::Vector3d::Zero())).dimension, -1);
  // nearly coplanar beyond the tolerance is full-dimensional
  EXPECT_EQ(hull_of({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 1e-6}}).dimension, 3);
}

// Brute force: for the origin inside, the distance to the boundary is min over unit u of the
// support function h(u) = max_i u·p_i, attained at a facet normal. Sampled directions can only
// overestimate it.
TEST(ConvexHull, MatchesSupportFunctionOnRandomSets) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> directions;
  const int n_dir = 40000;
  for (int i = 0; i < n_dir; ++i) {  // Fibonacci sphere
    const double z = 1.0 - 2.0 * (i + 0.5) / n_dir;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = i * kPi * (3.0 - std::sqrt(5.0));
    directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  int inside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 5;
    std::vector<Eigen::Vector3d> p;
    for (int i = 0; i < n; ++i) p.emplace_back(gauss(rng), gauss(rng), gauss(rng));
    const HullFacets h = hull_of(p);
    ASSERT_EQ(h.dimension, 3);
    // every point satisfies every facet, and every facet touches ≥ 3 points
    for (int f = 0; f < h.count; ++f) {
      const HullPlane& plane = h.planes[static_cast<size_t>(f)];
      int touching = 0;
      for (const auto& q : p) {
        EXPECT_LE(plane.normal.dot(q), plane.offset + 1e-12);
        if (std::abs(plane.normal.dot(q) - plane.offset) < 1e-9) ++touching;
      }
      EXPECT_GE(touching, 3);
    }
    const double depth = origin_depth_in_hull(h);
    if (depth <= 0.0) continue;
    ++inside;
    double sampled = std::numeric_limits<double>::infinity();
    for (const auto& u : directions) {
      double support = -std::numeric_limits<double>::infinity();
      for (const auto& q : p) support = std::max(support, u.dot(q));
      sampled = std::min(sampled, support);
    }
    EXPECT_LE(depth, sampled + 1e-12);
    EXPECT_GE(depth, sampled - 0.02 * (1.0 + sampled));  // angular sampling ~0.02 rad
  }
  EXPECT_GT(inside, 10);  // the check did run on sets containing the origin
}

EpsilonQuality eps(const std::vector<GraspContact>& c, double rho_m = 0.023,
                   Vec2 p_WR_m = {0.0, 0.0}) {
  return ferrari_canny_epsilon(c, p_WR_m, rho_m);
}

// Antipodal disc, torques about the centre with ρ = R. The edge wrenches are
// (1, ±μ, ∓μ) and (−1, ∓μ, ∓μ) (contact at (−R, 0) with n = +x and at (R, 0) with n = −x), a
// tetrahedron whose four faces all lie at distance μ / √(μ² + 2) from the origin; e.g. face
// {(1,μ,−μ), (1,−μ,μ), (−1,−μ,−μ)} has normal (4μ², −4μ, −4μ) and offset 4μ².
TEST(FerrariCanny, AntipodalDiscClosedForm) {
  const double r_m = 0.023;
  for (const double mu : {0.1, 0.5, 1.0, 2.0}) {
    const std::vector<GraspContact> c{disc_contact({0, 0}, r_m, kPi, mu),
                                      disc_contact({0, 0}, r_m, 0.0, mu)};
    const EpsilonQuality q = eps(c, r_m);
    ASSERT_TRUE(q.valid) << q.message;
    EXPECT_TRUE(q.force_closure);
    EXPECT_EQ(q.hull_dimension, 3);
    EXPECT_EQ(q.facet_count, 4);
    EXPECT_NEAR(q.epsilon, mu / std::sqrt(mu * mu + 2.0), 1e-12);
  }
}

TEST(FerrariCanny, AgreesWithNguyenOnTheDisc) {
  for (const double mu : {0.3, 1.0}) {
    const double threshold_rad = kPi - 2.0 * std::atan(mu);
    for (int deg = 10; deg <= 180; deg += 5) {
      const double delta_rad = deg_to_rad(deg);
      if (std::abs(delta_rad - threshold_rad) < 1e-9) continue;
      const EpsilonQuality q = eps(disc_pair(delta_rad, mu));
      ASSERT_TRUE(q.valid);
      EXPECT_EQ(q.force_closure, delta_rad > threshold_rad) << "mu " << mu << " delta " << deg;
      EXPECT_EQ(q.epsilon > 0.0, q.force_closure);
    }
  }
}

TEST(FerrariCanny, ZeroAtMarginalConfigurations) {
  // disc at Δ = π − 2 atan μ
  for (const double mu : {0.5, 1.0, 1.5}) {
    const EpsilonQuality q = eps(disc_pair(kPi - 2.0 * std::atan(mu), mu));
    ASSERT_TRUE(q.valid);
    EXPECT_FALSE(q.force_closure);
    EXPECT_EQ(q.epsilon, 0.0);
  }
  // square, opposite faces, e = μ L
  const double side_m = 0.04;
  const EpsilonQuality opposite = eps(square_opposite(side_m, 0.005, 0.005 - 0.6 * side_m, 0.6), 0.02);
  EXPECT_FALSE(opposite.force_closure);
  EXPECT_EQ(opposite.epsilon, 0.0);
  // square, adjacent faces at μ = 1, equally far from the corner
  const EpsilonQuality adjacent = eps(square_adjacent(side_m, -0.004, -0.004, 1.0), 0.02);
  EXPECT_FALSE(adjacent.force_closure);
  EXPECT_EQ(adjacent.epsilon, 0.0);
  // and just inside the closure region ε becomes positive
  EXPECT_GT(eps(square_opposite(side_m, 0.005, 0.005 - 0.59 * side_m, 0.6), 0.02).epsilon, 0.0);
}

TEST(FerrariCanny, SquareAdjacentFacesNeverClosureBelowMuOne) {
  const double side_m = 0.04;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> along(-0.019, 0.019);
  for (int i = 0; i < 200; ++i) {
    const EpsilonQuality q = eps(square_adjacent(side_m, along(rng), along(rng), 0.95), 0.02);
    ASSERT_TRUE(q.valid);
    EXPECT_EQ(q.epsilon, 0.0);
  }
}

// Grasps for the property tests: two fingers on a disc, and two fingers plus the palm.
std::vector<std::vector<GraspContact>> property_grasps() {
  const double r_m = 0.023;
  const Vec2 c{0.0, r_m};  // ball resting on the palm y = 0
  std::vector<std::vector<GraspContact>> g;
  g.push_back(disc_pair(deg_to_rad(150.0), 1.0));
  g.push_back({disc_contact(c, r_m, deg_to_rad(160.0), 1.0),
               disc_contact(c, r_m, deg_to_rad(35.0), 1.0),
               disc_contact(c, r_m, deg_to_rad(270.0), 1.0)});
  g.push_back({disc_contact(c, r_m, deg_to_rad(200.0), 1.0),
               disc_contact(c, r_m, deg_to_rad(-20.0), 1.0),
               disc_contact(c, r_m, deg_to_rad(265.0), 1.0),
               disc_contact(c, r_m, deg_to_rad(275.0), 1.0)});
  // box on the palm (two corner contacts) held by two fingers on its sides
  g.push_back({GraspContact{{-0.02, 0.012}, {1.0, 0.0}, 1.0},
               GraspContact{{0.02, 0.03}, {-1.0, 0.0}, 1.0},
               GraspContact{{-0.02, 0.0}, {0.0, 1.0}, 1.0},
               GraspContact{{0.02, 0.0}, {0.0, 1.0}, 1.0}});
  return g;
}

TEST(FerrariCanny, MonotoneNonDecreasingInMu) {
  for (const auto& grasp : property_grasps()) {
    double previous = 0.0;
    for (int i = 0; i <= 300; ++i) {
      auto g = grasp;
      for (auto& c : g) c.mu = 0.01 * i;
      const EpsilonQuality q = eps(g, 0.023, {0.0, 0.023});
      ASSERT_TRUE(q.valid);
      EXPECT_GE(q.epsilon, previous - 1e-12) << "mu " << 0.01 * i;
      previous = q.epsilon;
    }
    EXPECT_GT(previous, 0.0);
  }
}

TEST(FerrariCanny, InvariantToRigidMotionOfTheWholeGrasp) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> shift(-0.3, 0.3);
  const Vec2 p_WR_m{0.0, 0.023};
  for (const auto& grasp : property_grasps()) {
    const EpsilonQuality q0 = eps(grasp, 0.023, p_WR_m);
    ASSERT_TRUE(q0.force_closure);
    for (int i = 0; i < 30; ++i) {
      const double a = angle(rng);
      const Vec2 d{shift(rng), shift(rng)};
      const EpsilonQuality q = eps(move_grasp(grasp, a, d), 0.023, move_point(p_WR_m, a, d));
      EXPECT_NEAR(q.epsilon, q0.epsilon, 1e-12);
      EXPECT_EQ(q.facet_count, q0.facet_count);
    }
  }
}

TEST(FerrariCanny, RejectsBadInput) {
  EXPECT_FALSE(eps({}).valid);
  std::vector<GraspContact> five(5, GraspContact{});
  EXPECT_FALSE(eps(five).valid);
  const auto pair = disc_pair(kPi, 1.0);
  EXPECT_FALSE(ferrari_canny_epsilon(pair, {0, 0}, 0.0).valid);
  auto bad = pair;
  bad[0].n_C_W = {0.0, 0.0};
  const EpsilonQuality q = eps(bad);
  EXPECT_FALSE(q.valid);
  EXPECT_STRNE(q.message, "");
  EXPECT_TRUE(std::isnan(q.epsilon));
  // a single contact is valid input but never force closure
  const EpsilonQuality one = eps({pair[0]});
  EXPECT_TRUE(one.valid);
  EXPECT_EQ(one.epsilon, 0.0);
}

}  // namespace
}  // namespace haptex
