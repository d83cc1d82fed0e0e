// Friction margin under gravity (the LP, SCIENCE §3.3 [D]) on closed-form plants: the ball held
// by two horizontal antipodal contacts, the block on an incline, and Nguyen's two-contact cases
// without external load. Every answer's forces are checked for equilibrium and the cone.
#include "grasp/friction_margin.h"

#include "grasp/dense_simplex.h"
#include "engine/grasp/grasp_plants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace haptex {
namespace {

using testing::disc_contact;
using testing::disc_pair;
using testing::square_opposite;

// The forces found balance w_ext, stay in the cones of μ_req and inside the bounds.
void expect_valid_forces(const std::vector<GraspContact>& c, const ObjectWrench& w,
                         const FrictionMarginOptions& o, const FrictionMargin& r) {
  ASSERT_EQ(r.num_contacts, static_cast<int>(c.size()));
  const GraspMatrix G = grasp_matrix(c, o.p_WR_m, o.rho_m);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1> f(2 * static_cast<Eigen::Index>(c.size()));
  double scale = std::max({1e-3, std::abs(w.f_W_N.x), std::abs(w.f_W_N.y)});
  for (size_t i = 0; i < c.size(); ++i) {
    const ContactForce2& fi = r.forces[i];
    f(static_cast<Eigen::Index>(2 * i)) = fi.f_n_N;
    f(static_cast<Eigen::Index>(2 * i + 1)) = fi.f_t_N;
    scale = std::max(scale, std::abs(fi.f_n_N));
    EXPECT_GE(fi.f_n_N, o.f_min_N - 1e-9 * scale);
    EXPECT_LE(fi.f_n_N, o.f_max_N + 1e-9 * scale);
    // the cone used: half-angle atan μ_i eroded by the margin (see friction_margin.h)
    const double mu_i = std::tan(std::clamp(std::atan(c[i].mu) - r.margin_rad, 0.0, kPi / 2.0));
    EXPECT_LE(std::abs(fi.f_t_N), mu_i * fi.f_n_N + 1e-9 * scale);
  }
  const Eigen::Vector3d residual = G * f + Eigen::Vector3d(w.f_W_N.x, w.f_W_N.y, w.tau_R_Nm / o.rho_m);
  EXPECT_LT(residual.norm(), 1e-9 * scale);
}

// Ball of weight W held by two horizontal antipodal contacts pressing with exactly N each
// (f_min = f_max = N). Left contact at (−R, 0): n = (1, 0), t = (0, 1); right contact at (R, 0):
// n = (−1, 0), t = (0, −1). Vertical balance: f_t,L − f_t,R = W. Torque about the centre:
// −R f_t,L − R f_t,R = 0, so f_t,R = −f_t,L and f_t,L = W/2. Each contact carries |f_t| = W/2
// on f_n = N: μ_req = W / (2N), margin = atan μ − atan(W / 2N).
TEST(FrictionMargin, BallHeldByTwoHorizontalContactsNeedsWOver2N) {
  const double r_m = 0.023;
  const std::vector<GraspContact> c{disc_contact({0, 0}, r_m, kPi, 1.0),
                                    disc_contact({0, 0}, r_m, 0.0, 1.0)};
  for (const double weight_N : {0.05, 0.1, 0.3, 0.6, 0.9}) {
    const double normal_N = 0.3;
    FrictionMarginOptions o;
    o.f_min_N = o.f_max_N = normal_N;
    o.rho_m = r_m;
    const ObjectWrench w = gravity_wrench(weight_N / 9.81, {0.0, -9.81}, {0, 0}, o.p_WR_m);
    EXPECT_NEAR(w.f_W_N.y, -weight_N, 1e-15);
    const FrictionMargin r = friction_margin(c, w, o);
    ASSERT_TRUE(r.valid) << r.message;
    const double expected = weight_N / (2.0 * normal_N);
    EXPECT_NEAR(r.mu_required, expected, 1e-10) << "W " << weight_N;
    EXPECT_NEAR(r.margin_rad, std::atan(1.0) - std::atan(expected), 1e-10);
    EXPECT_EQ(r.feasible, expected <= 1.0);
    EXPECT_NEAR(r.forces[0].f_n_N, normal_N, 1e-9);
    EXPECT_NEAR(r.forces[0].f_t_N, weight_N / 2.0, 1e-8);
    EXPECT_NEAR(r.forces[1].f_t_N, -weight_N / 2.0, 1e-8);
    expect_valid_forces(c, w, o, r);
    // friction use of those forces at the real μ = 1
    EXPECT_NEAR(friction_use(c[0], r.forces[0].f_n_N, r.forces[0].f_t_N), expected, 1e-8);
  }
}

TEST(FrictionMargin, UpperForceBoundLetsTheGraspSqueezeHarder) {
  // normal force free in [N, 2N]: the grasp squeezes at 2N and needs W / (4N)
  const double r_m = 0.023;
  const std::vector<GraspContact> c{disc_contact({0, 0}, r_m, kPi, 1.0),
                                    disc_contact({0, 0}, r_m, 0.0, 1.0)};
  FrictionMarginOptions o;
  o.f_min_N = 0.3;
  o.f_max_N = 0.6;
  const ObjectWrench w{{0.0, -0.4}, 0.0};
  const FrictionMargin r = friction_margin(c, w, o);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.mu_required, 0.4 / (4.0 * 0.3), 1e-8);
  EXPECT_NEAR(r.forces[0].f_n_N, 0.6, 1e-8);
  expect_valid_forces(c, w, o, r);
}

// Block of weight W on an incline of angle θ, resting on its two bottom corners (square block,
// side 2a, so it tips only for tan θ > 1). With the incline direction u = (cos θ, sin θ) and
// the inward (upward) normal n = (−sin θ, cos θ), gravity splits into W cos θ into the incline
// and W sin θ down it: the block holds iff tan θ ≤ μ, and μ_req = tan θ exactly.
TEST(FrictionMargin, BlockOnInclineSlipsExactlyWhenTanThetaExceedsMu) {
  const double mu = 0.5;
  const double a_m = 0.01;
  const double weight_N = 0.3;
  for (const double theta_deg : {0.0, 5.0, 15.0, 25.0, 26.5, 26.6, 30.0, 40.0}) {
    const double th = deg_to_rad(theta_deg);
    const Vec2 u{std::cos(th), std::sin(th)};
    const Vec2 n{-std::sin(th), std::cos(th)};
    const std::vector<GraspContact> c{GraspContact{{-a_m * u.x, -a_m * u.y}, n, mu},
                                      GraspContact{{a_m * u.x, a_m * u.y}, n, mu}};
    FrictionMarginOptions o;
    o.p_WR_m = Vec2{a_m * n.x, a_m * n.y};  // the centre of mass
    o.rho_m = a_m;
    const ObjectWrench w = gravity_wrench(weight_N / 9.81, {0.0, -9.81}, o.p_WR_m, o.p_WR_m);
    const FrictionMargin r = friction_margin(c, w, o);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.feasible, std::tan(th) <= mu) << "theta " << theta_deg;
    EXPECT_NEAR(r.mu_required, std::tan(th), 1e-10) << "theta " << theta_deg;
    EXPECT_NEAR(r.margin_rad, std::atan(mu) - th, 1e-10);
    expect_valid_forces(c, w, o, r);
    // at μ_req every loaded contact uses exactly the friction μ_req of its cone
    const double total_fn = r.forces[0].f_n_N + r.forces[1].f_n_N;
    EXPECT_NEAR(total_fn, weight_N * std::cos(th), 1e-9);
    const double use = std::fmax(friction_use(c[0], r.forces[0].f_n_N, r.forces[0].f_t_N),
                                friction_use(c[1], r.forces[1].f_n_N, r.forces[1].f_t_N));
    if (theta_deg > 0.0) {
      EXPECT_NEAR(use, std::tan(th) / mu, 1e-7);
    }
  }
}

TEST(FrictionMargin, MatchesNguyenWithoutExternalLoad) {
  FrictionMarginOptions o;
  o.f_min_N = 0.3;  // squeeze: the internal force must exist
  for (const double mu : {0.5, 1.0}) {
    for (int deg = 60; deg <= 180; deg += 15) {
      const auto c = disc_pair(deg_to_rad(deg), mu);
      const FrictionMargin r = friction_margin(c, ObjectWrench{}, o);
      const TwoContactClosure n = two_contact_force_closure(c[0], c[1]);
      ASSERT_TRUE(r.valid);
      EXPECT_NEAR(r.mu_required, n.mu_required, 1e-10) << "delta " << deg;
      EXPECT_NEAR(r.margin_rad, n.margin_rad, 1e-10);
      if (std::abs(n.margin_rad) > 1e-9) {  // at Δ = π − 2 atan μ both are marginal
        EXPECT_EQ(r.feasible, n.margin_rad > 0.0);
      }
    }
  }
  // Δ = 120°: μ_req = 0.577, margin 15°
  const FrictionMargin r120 = friction_margin(disc_pair(deg_to_rad(120.0), 1.0), ObjectWrench{}, o);
  EXPECT_NEAR(r120.mu_required, 1.0 / std::sqrt(3.0), 1e-8);
  EXPECT_NEAR(rad_to_deg(r120.margin_rad), 15.0, 1e-6);
  // square, opposite faces: μ_req = e / L
  const double side_m = 0.04;
  const auto sq = square_opposite(side_m, 0.004, -0.008, 1.0);
  EXPECT_NEAR(friction_margin(sq, ObjectWrench{}, o).mu_required, 0.012 / side_m, 1e-8);
}

TEST(FrictionMargin, ResultingMuRequiredIsTheMinimalFeasibleFriction) {
  // equal coefficients: margin = atan μ − atan μ_req, and the grasp is just feasible at μ_req
  const double r_m = 0.023;
  const Vec2 centre{0.0, r_m};
  // two fingers just above the equator and one on top: the normals all point down, so holding
  // the weight needs friction
  const std::vector<GraspContact> c{disc_contact(centre, r_m, deg_to_rad(170.0), 0.8),
                                    disc_contact(centre, r_m, deg_to_rad(15.0), 0.8),
                                    disc_contact(centre, r_m, deg_to_rad(100.0), 0.8)};
  FrictionMarginOptions o;
  o.f_min_N = 0.05;
  o.f_max_N = 0.5;
  o.p_WR_m = centre;
  const ObjectWrench w = gravity_wrench(0.03, {0.0, -9.81}, centre, centre);
  const FrictionMargin r = friction_margin(c, w, o);
  ASSERT_TRUE(r.valid);
  ASSERT_TRUE(r.feasible);
  EXPECT_GT(r.mu_required, 0.1);
  EXPECT_NEAR(r.margin_rad, std::atan(0.8) - std::atan(r.mu_required), 1e-12);
  // the same answer from any starting coefficient, feasible or not
  for (const double mu : {0.1, 0.5, 3.0}) {
    auto other = c;
    for (auto& ci : other) ci.mu = mu;
    EXPECT_NEAR(friction_margin(other, w, o).mu_required, r.mu_required, 1e-10);
  }
  expect_valid_forces(c, w, o, r);
  auto tighter = c;
  for (auto& ci : tighter) ci.mu = r.mu_required * (1.0 - 1e-6);
  EXPECT_FALSE(friction_margin(tighter, w, o).feasible);
  auto looser = c;
  for (auto& ci : looser) ci.mu = r.mu_required * (1.0 + 1e-6);
  EXPECT_TRUE(friction_margin(looser, w, o).feasible);
}

TEST(FrictionMargin, BallOnThePalmNeedsNoFriction) {
  const GraspContact palm{{0.0, 0.0}, {0.0, 1.0}, 1.0};
  const FrictionMargin r = friction_margin(std::vector<GraspContact>{palm},
                                           ObjectWrench{{0.0, -0.3}, 0.0}, FrictionMarginOptions{});
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.mu_required, 0.0);
  EXPECT_NEAR(r.margin_rad, kPi / 4.0, 1e-15);
  EXPECT_NEAR(r.forces[0].f_n_N, 0.3, 1e-12);
}

TEST(FrictionMargin, NoFrictionSufficesWhenTheBoundsCannotBalance) {
  // a ball pushed down on the palm cannot be pulled up by its own weight: need f_n = −W
  const GraspContact palm{{0.0, 0.0}, {0.0, 1.0}, 1.0};
  const FrictionMargin r = friction_margin(std::vector<GraspContact>{palm},
                                           ObjectWrench{{0.0, 0.3}, 0.0}, FrictionMarginOptions{});
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(std::isinf(r.mu_required));
  EXPECT_TRUE(std::isinf(r.margin_rad));
  EXPECT_LT(r.margin_rad, 0.0);
  EXPECT_TRUE(std::isnan(r.forces[0].f_n_N));
}

TEST(FrictionMargin, RandomGraspsGiveValidForces) {
  std::mt19937 rng(31337);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> mu(0.2, 1.5);
  const double r_m = 0.023;
  const Vec2 centre{0.0, r_m};
  int feasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int k = 2 + trial % 3;
    std::vector<GraspContact> c;
    for (int i = 0; i < k; ++i) c.push_back(disc_contact(centre, r_m, angle(rng), mu(rng)));
    FrictionMarginOptions o;
    o.f_min_N = 0.02;
    o.f_max_N = 1.0;
    o.p_WR_m = centre;
    const ObjectWrench w = gravity_wrench(0.02, {0.0, -9.81}, centre, centre);
    const FrictionMargin r = friction_margin(c, w, o);
    ASSERT_TRUE(r.valid);
    if (!std::isfinite(r.mu_required)) continue;
    feasible += r.feasible ? 1 : 0;
    expect_valid_forces(c, w, o, r);
  }
  EXPECT_GT(feasible, 20);
}

TEST(FrictionMargin, RejectsBadInput) {
  const auto c = disc_pair(kPi, 1.0);
  FrictionMarginOptions o;
  o.f_min_N = 1.0;
  o.f_max_N = 0.5;
  EXPECT_FALSE(friction_margin(c, ObjectWrench{}, o).valid);
  o = FrictionMarginOptions{};
  o.rho_m = 0.0;
  EXPECT_FALSE(friction_margin(c, ObjectWrench{}, o).valid);
  EXPECT_FALSE(friction_margin(std::vector<GraspContact>{}, ObjectWrench{}).valid);
  const FrictionMargin r = friction_margin(c, ObjectWrench{{std::nan(""), 0.0}, 0.0});
  EXPECT_FALSE(r.valid);
  EXPECT_STRNE(r.message, "");
}

TEST(DenseSimplex, FindsAFeasiblePointOrReportsNone) {
  // x1 + x2 = 1, x1 − x2 = 0.5  →  x = (0.75, 0.25)
  SimplexMatrix A(2, 2);
  A << 1, 1, 1, -1;
  SimplexRhs b(2);
  b << 1, 0.5;
  SimplexSolution x;
  SimplexResult r = find_nonnegative_solution(A, b, &x);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(x(0), 0.75, 1e-14);
  EXPECT_NEAR(x(1), 0.25, 1e-14);
  // x1 − x2 = 2 with x1 + x2 = 1 needs x2 < 0
  b << 1, 2;
  r = find_nonnegative_solution(A, b, &x);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR(r.infeasibility, 1.0, 1e-12);  // best: x = (1, 0), residual 1 in row 2
  // redundant rows are fine
  SimplexMatrix R(3, 2);
  R << 1, 1, 2, 2, 1, 0;
  SimplexRhs c(3);
  c << 1, 2, 0.3;
  EXPECT_TRUE(find_nonnegative_solution(R, c, &x).feasible);
  EXPECT_NEAR(x(0), 0.3, 1e-14);
  EXPECT_NEAR(x(1), 0.7, 1e-14);
}

}  // namespace
}  // namespace haptex

namespace haptex {
namespace {

// The exploration warm-starts each grasp's bisection from the previous call's bracket
// (FrictionMarginWarmStart). Along random walks of 2- and 3-contact grasps on the 23 mm ball (two
// tips; a tip and the palm with a pushing finger) at the exploration's tolerance, warm-started
// answers equal the cold ones bit for bit: margin, μ_req, feasibility and every force. Both use
// the secant prediction (FrictionMarginOptions::predict); both equal the plain bisection too,
// which solves more LPs.
TEST(FrictionMarginWarmStart, GivesTheColdAnswerBitForBitAlongMovingGrasps) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> step(0.0, 1.0);
  const double r = 0.023;
  const Vec2 c{0.0, 0.05};
  double a0 = 0.0, a1 = kPi, push = 0.3, tilt = 0.0;
  FrictionMarginWarmStart warm[2];
  int differing = 0, differing_from_plain = 0, used = 0;
  double plain_lps = 0.0, predicted_lps = 0.0;
  for (int i = 0; i < 2000; ++i) {
    a0 += 0.002 * step(rng);
    a1 += 0.002 * step(rng);
    push = std::clamp(push + 0.01 * step(rng), 0.0, 1.0);
    tilt += 0.001 * step(rng);
    const int kind = (i / 50) % 2;  // stretches of one grasp, then the other
    auto on_ball = [&](double a) {
      return GraspContact{{c.x + r * std::cos(a), c.y + r * std::sin(a)}, {-std::cos(a), -std::sin(a)}, 1.0};
    };
    std::vector<GraspContact> cs{on_ball(a0)};
    if (kind == 0) cs.push_back(on_ball(a1));
    else cs.push_back(GraspContact{{c.x + 0.001 * std::sin(tilt), c.y - r}, {0.0, 1.0}, 1.0});
    ObjectWrench w = gravity_wrench(0.06, {9.81 * std::sin(tilt), -9.81 * std::cos(tilt)}, c, c);
    if (kind == 1) {
      const Vec2 f{-push * std::cos(a1 - kPi), -push * std::sin(a1 - kPi)};
      w.f_W_N = Vec2{w.f_W_N.x + f.x, w.f_W_N.y + f.y};
      w.tau_R_Nm += r * std::cos(a1) * f.y - r * std::sin(a1) * f.x;
    }
    FrictionMarginOptions o;
    o.f_max_N = 2.0;
    o.p_WR_m = c;
    o.rho_m = r;
    o.tolerance_rad = 1e-6;  // as the exploration runner
    FrictionMarginOptions plain_options = o;
    plain_options.predict = false;
    const FrictionMargin plain = friction_margin(cs, w, plain_options);
    const FrictionMargin cold = friction_margin(cs, w, o);
    used += warm[kind].valid ? 1 : 0;
    o.warm_start = &warm[kind];
    const FrictionMargin hot = friction_margin(cs, w, o);
    auto same_answer = [](const FrictionMargin& a, const FrictionMargin& b) {
      bool same = std::memcmp(&a.margin_rad, &b.margin_rad, sizeof(double)) == 0 &&
                  std::memcmp(&a.mu_required, &b.mu_required, sizeof(double)) == 0 && a.feasible == b.feasible &&
                  a.valid == b.valid && a.forces.size() == b.forces.size();
      for (size_t k = 0; same && k < a.forces.size(); ++k)
        same = std::memcmp(&a.forces[k], &b.forces[k], sizeof(ContactForce2)) == 0;
      return same;
    };
    differing += same_answer(cold, hot) ? 0 : 1;
    differing_from_plain += same_answer(cold, plain) ? 0 : 1;
    plain_lps += plain.lp_solves;
    predicted_lps += cold.lp_solves;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(differing_from_plain, 0);
  EXPECT_GT(used, 1950) << "the warm start was not used";
  std::printf("LPs per margin: plain bisection %.1f, with the prediction %.1f\n", plain_lps / 2000.0,
              predicted_lps / 2000.0);
  EXPECT_LT(predicted_lps, 0.8 * plain_lps);
}

}  // namespace
}  // namespace haptex
