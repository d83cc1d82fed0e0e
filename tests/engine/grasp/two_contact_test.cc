// Nguyen's two-contact force closure, the grasp matrix and the friction use, against the analytic
// cases of SCIENCE §3.5 [D].
#include "grasp/grasp_stability.h"

#include "engine/grasp/grasp_plants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace haptex {
namespace {

using testing::disc_pair;
using testing::move_grasp;
using testing::square_adjacent;
using testing::square_opposite;

TwoContactClosure closure(const std::vector<GraspContact>& c) {
  return two_contact_force_closure(c[0], c[1]);
}

// Disc, central angle Δ: β = (π − Δ)/2, closure ⇔ Δ > π − 2 atan μ, μ_req = cot(Δ/2).
TEST(TwoContactClosure, DiscCentralAngleSweep) {
  for (const double mu : {0.2, 0.5, 1.0, 2.0}) {
    const double threshold_rad = kPi - 2.0 * std::atan(mu);
    for (int deg = 5; deg <= 180; deg += 5) {
      const double delta_rad = deg_to_rad(deg);
      const TwoContactClosure r = closure(disc_pair(delta_rad, mu));
      ASSERT_TRUE(r.valid) << r.message;
      const double beta_rad = (kPi - delta_rad) / 2.0;
      EXPECT_NEAR(r.beta_rad[0], beta_rad, 1e-12);
      EXPECT_NEAR(r.beta_rad[1], beta_rad, 1e-12);
      EXPECT_NEAR(r.margin_rad, std::atan(mu) - beta_rad, 1e-12);
      EXPECT_NEAR(r.mu_required, 1.0 / std::tan(delta_rad / 2.0), 1e-12);
      if (std::abs(delta_rad - threshold_rad) > 1e-9) {
        EXPECT_EQ(r.force_closure, delta_rad > threshold_rad) << "mu " << mu << " delta " << deg;
      }
    }
  }
}

TEST(TwoContactClosure, DiscAt120DegreesNeeds0577AndHas15DegreesMargin) {
  const TwoContactClosure r = closure(disc_pair(deg_to_rad(120.0), 1.0));
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.force_closure);
  EXPECT_NEAR(r.mu_required, 1.0 / std::sqrt(3.0), 1e-12);  // 0.577
  EXPECT_NEAR(rad_to_deg(r.margin_rad), 15.0, 1e-10);
}

TEST(TwoContactClosure, AntipodalDiscHas45DegreesMargin) {
  const TwoContactClosure r = closure(disc_pair(kPi, 1.0));
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.force_closure);
  EXPECT_NEAR(rad_to_deg(r.margin_rad), 45.0, 1e-10);
  EXPECT_NEAR(r.mu_required, 0.0, 1e-12);
}

TEST(TwoContactClosure, MarginalDiscIsNotClosure) {
  // Δ = π − 2 atan μ exactly: the segment lies on the cone edges
  for (const double mu : {0.5, 1.0, 1.7}) {
    const TwoContactClosure r = closure(disc_pair(kPi - 2.0 * std::atan(mu), mu));
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.margin_rad, 0.0, 1e-12);
    EXPECT_FALSE(r.force_closure);
    EXPECT_NEAR(r.mu_required, mu, 1e-12);
  }
}

// Square of side L, opposite faces, offset e: β = atan(e/L), closure ⇔ e < μ L.
TEST(TwoContactClosure, SquareOppositeFacesClosureIffOffsetBelowMuL) {
  const double side_m = 0.04;
  for (const double mu : {0.3, 0.6, 1.0}) {
    for (int i = 0; i <= 40; ++i) {
      const double e_m = 2.0 * mu * side_m * i / 40.0;
      if (std::abs(e_m - mu * side_m) < 1e-12) continue;  // the marginal case is below
      // put the offset anywhere along the faces (both inside [−L/2, L/2] only when e ≤ L; the
      // test of the idealised faces does not need that)
      const TwoContactClosure r = closure(square_opposite(side_m, 0.3 * e_m, -0.7 * e_m, mu));
      ASSERT_TRUE(r.valid);
      EXPECT_NEAR(r.beta_rad[0], std::atan(e_m / side_m), 1e-12);
      EXPECT_NEAR(r.mu_required, e_m / side_m, 1e-12);
      EXPECT_EQ(r.force_closure, e_m < mu * side_m) << "mu " << mu << " e " << e_m;
    }
    const TwoContactClosure marginal = closure(square_opposite(side_m, 0.0, mu * side_m, mu));
    EXPECT_FALSE(marginal.force_closure);
    EXPECT_NEAR(marginal.margin_rad, 0.0, 1e-12);
  }
}

// Square, adjacent faces: β₁ + β₂ = π/2, so max β ≥ π/4: never closure for μ < 1, marginal at
// μ = 1 when the two contacts are equally far from the shared corner.
TEST(TwoContactClosure, SquareAdjacentFacesNeverClosureBelowMuOne) {
  const double side_m = 0.04;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> along(-side_m / 2.0 + 1e-4, side_m / 2.0 - 1e-4);
  for (int trial = 0; trial < 500; ++trial) {
    const double y_left_m = along(rng);
    const double x_bottom_m = along(rng);
    for (const double mu : {0.1, 0.5, 0.9, 0.999999, 1.0}) {
      const TwoContactClosure r = closure(square_adjacent(side_m, y_left_m, x_bottom_m, mu));
      ASSERT_TRUE(r.valid);
      EXPECT_NEAR(r.beta_rad[0] + r.beta_rad[1], kPi / 2.0, 1e-12);
      EXPECT_FALSE(r.force_closure) << "mu " << mu;
      EXPECT_LE(r.margin_rad, std::atan(mu) - kPi / 4.0 + 1e-12);
    }
  }
  // equal distances from the corner at μ = 1: exactly marginal
  const TwoContactClosure marginal = closure(square_adjacent(side_m, -0.005, -0.005, 1.0));
  EXPECT_NEAR(marginal.margin_rad, 0.0, 1e-12);
  EXPECT_FALSE(marginal.force_closure);
  EXPECT_NEAR(marginal.mu_required, 1.0, 1e-12);
}

TEST(TwoContactClosure, FingerAndPalm) {
  // ball of radius R on the palm (y = 0), finger pressing straight down on top: antipodal
  const double r_m = 0.023;
  const GraspContact palm{{0.0, 0.0}, {0.0, 1.0}, 1.0};
  const GraspContact finger{{0.0, 2.0 * r_m}, {0.0, -1.0}, 1.0};
  const TwoContactClosure r = two_contact_force_closure(finger, palm);
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.force_closure);
  EXPECT_NEAR(rad_to_deg(r.margin_rad), 45.0, 1e-10);
  // a frictionless palm: the finger must press exactly along the segment, so the margin is 0
  const GraspContact slippery_palm{{0.0, 0.0}, {0.0, 1.0}, 0.0};
  const TwoContactClosure r0 = two_contact_force_closure(finger, slippery_palm);
  EXPECT_NEAR(r0.margin_rad, 0.0, 1e-12);
  EXPECT_FALSE(r0.force_closure);
}

TEST(TwoContactClosure, UnequalCoefficientsUseTheTighterCone) {
  auto c = disc_pair(deg_to_rad(120.0), 1.0);
  c[1].mu = 0.7;
  const TwoContactClosure r = closure(c);
  EXPECT_NEAR(r.margin_rad, std::atan(0.7) - deg_to_rad(30.0), 1e-12);
}

TEST(TwoContactClosure, RequiredFrictionIsInfiniteWhenTheNormalPointsAway) {
  // normals pointing away from each other's contact: β > 90°
  const GraspContact a{{0.0, 0.0}, {-1.0, 0.0}, 1.0};
  const GraspContact b{{0.01, 0.0}, {1.0, 0.0}, 1.0};
  const TwoContactClosure r = two_contact_force_closure(a, b);
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(std::isinf(r.mu_required));
  EXPECT_FALSE(r.force_closure);
  EXPECT_LT(r.margin_rad, 0.0);
}

TEST(TwoContactClosure, InvariantToRigidMotion) {
  const auto base = disc_pair(deg_to_rad(130.0), 0.8);
  const TwoContactClosure r0 = closure(base);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> shift(-0.2, 0.2);
  for (int i = 0; i < 50; ++i) {
    const TwoContactClosure r = closure(move_grasp(base, angle(rng), {shift(rng), shift(rng)}));
    EXPECT_NEAR(r.margin_rad, r0.margin_rad, 1e-12);
  }
}

TEST(TwoContactClosure, RejectsBadInput) {
  const GraspContact a{{0.0, 0.0}, {1.0, 0.0}, 1.0};
  EXPECT_FALSE(two_contact_force_closure(a, a).valid);  // coincident
  GraspContact b{{0.01, 0.0}, {-2.0, 0.0}, 1.0};
  const TwoContactClosure r = two_contact_force_closure(a, b);
  EXPECT_FALSE(r.valid);
  EXPECT_STRNE(r.message, "");
  EXPECT_TRUE(std::isnan(r.margin_rad));
  b.n_C_W = {-1.0, 0.0};
  b.mu = -0.1;
  EXPECT_FALSE(two_contact_force_closure(a, b).valid);
}

TEST(GraspHysteresis, DefaultsAndNaN) {
  const GraspHysteresis h;
  EXPECT_NEAR(rad_to_deg(h.start_margin_rad), 10.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(h.stop_margin_rad), 5.0, 1e-12);
  EXPECT_TRUE(h.accepts(deg_to_rad(10.0)));
  EXPECT_FALSE(h.accepts(deg_to_rad(9.0)));
  EXPECT_FALSE(h.lost(deg_to_rad(5.0)));
  EXPECT_TRUE(h.lost(deg_to_rad(4.9)));
  EXPECT_FALSE(h.accepts(std::nan("")));
  EXPECT_FALSE(h.lost(std::nan("")));
}

// G f is the wrench of the contact forces: Σ f_i and Σ (r_i × f_i)_z / ρ.
TEST(GraspMatrix, ColumnsGiveTheContactWrench) {
  const std::vector<GraspContact> c{{{0.01, 0.02}, {0.6, -0.8}, 1.0},
                                    {{-0.03, 0.005}, {0.0, 1.0}, 0.5},
                                    {{0.02, -0.01}, {-1.0, 0.0}, 0.5}};
  const Vec2 p_WR_m{0.004, -0.002};
  const double rho_m = 0.025;
  const GraspMatrix G = grasp_matrix(c, p_WR_m, rho_m);
  ASSERT_EQ(G.rows(), 3);
  ASSERT_EQ(G.cols(), 6);
  Eigen::Matrix<double, 6, 1> f;
  f << 0.3, 0.1, 0.2, -0.05, 0.4, 0.02;
  double fx = 0.0, fy = 0.0, tau = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    const Vec2 t = contact_tangent_W(c[i]);
    const double fn = f(static_cast<Eigen::Index>(2 * i));
    const double ft = f(static_cast<Eigen::Index>(2 * i + 1));
    const double gx = fn * c[i].n_C_W.x + ft * t.x;
    const double gy = fn * c[i].n_C_W.y + ft * t.y;
    fx += gx;
    fy += gy;
    tau += (c[i].p_WC_m.x - p_WR_m.x) * gy - (c[i].p_WC_m.y - p_WR_m.y) * gx;
  }
  const Eigen::Vector3d w = G * f;
  EXPECT_NEAR(w(0), fx, 1e-15);
  EXPECT_NEAR(w(1), fy, 1e-15);
  EXPECT_NEAR(w(2), tau / rho_m, 1e-14);
  // the tangent is the inward normal turned +90°
  const Vec2 t0 = contact_tangent_W(c[0]);
  EXPECT_DOUBLE_EQ(t0.x, 0.8);
  EXPECT_DOUBLE_EQ(t0.y, 0.6);
}

TEST(FrictionUse, RatioAndEdgeCases) {
  const GraspContact c{{0.0, 0.0}, {0.0, 1.0}, 0.5};
  EXPECT_DOUBLE_EQ(friction_use(c, 0.4, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(friction_use(c, 0.4, -0.2), 1.0);
  EXPECT_TRUE(std::isnan(friction_use(c, 0.0, 0.1)));
  EXPECT_TRUE(std::isnan(friction_use(c, -0.1, 0.0)));
  EXPECT_TRUE(std::isnan(friction_use(c, std::nan(""), 0.0)));
  const GraspContact frictionless{{0.0, 0.0}, {0.0, 1.0}, 0.0};
  EXPECT_EQ(friction_use(frictionless, 0.3, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(friction_use(frictionless, 0.3, 0.01)));
  // measured forces in W, split on the contact frame
  const ContactForce2 f = decompose_contact_force(c, Vec2{-0.1, 0.4});  // t = (−1, 0)
  EXPECT_DOUBLE_EQ(f.f_n_N, 0.4);
  EXPECT_DOUBLE_EQ(f.f_t_N, 0.1);
  const std::vector<GraspContact> grasp{c, c};
  const std::vector<ContactForce2> forces{f, ContactForce2{0.0, 0.0}};
  EXPECT_DOUBLE_EQ(max_friction_use(grasp, forces), 0.5);  // the unloaded contact is skipped
  EXPECT_TRUE(std::isnan(max_friction_use(grasp, std::vector<ContactForce2>{f})));
}

}  // namespace
}  // namespace haptex
