// (B) rolling-kinematics fit: SCIENCE §2.2 analytic cases, closed form vs robust Ceres solve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

constexpr double kR = 0.023;   // ball
constexpr double kRf = 0.025;  // round tip

// One step of the planar roll–slide kinematics (SCIENCE §2.2) with relative rotation ω dt and
// sliding v_s dt: Δσ_f = (Δφ + κ_o Δs)/(κ_f + κ_o), Δσ_o = (Δφ − κ_f Δs)/(κ_f + κ_o).
RollingStep kinematic_step(double kappa_f, double kappa_o, double dphi, double dslide) {
  RollingStep s;
  s.dphi_rel_rad = dphi;
  s.tip_curvature_1_m = kappa_f;
  s.dsigma_f_m = (dphi + kappa_o * dslide) / (kappa_f + kappa_o);
  s.dsigma_o_m = (dphi - kappa_f * dslide) / (kappa_f + kappa_o);
  return s;
}

TEST(RollingFit, FlatTipOnBallIsRdTheta) {
  // Δφ = 0.1 rad → Δσ_f = Δσ_o = R Δφ = 2.300 mm (SCIENCE §2.2 test 1)
  const RollingStep s = kinematic_step(0.0, 1.0 / kR, 0.1, 0.0);
  EXPECT_NEAR(s.dsigma_o_m, 2.3e-3, 1e-15);
  const std::vector<RollingStep> steps(4, s);
  const RollingFit fit = fit_rolling_closed_form(steps);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_NEAR(fit.curvature_1_m.value * kR, 1.0, 1e-12);
  EXPECT_EQ(fit.summary.iterations, 0);
}

TEST(RollingFit, RoundTipOnBall) {
  // Δσ = Δφ r_f R/(r_f + R) = 1.198 mm (SCIENCE §2.2 test 2)
  const RollingStep s = kinematic_step(1.0 / kRf, 1.0 / kR, 0.1, 0.0);
  EXPECT_NEAR(s.dsigma_f_m, 0.1 * kRf * kR / (kRf + kR), 1e-15);
  EXPECT_NEAR(s.dsigma_f_m, 1.198e-3, 1e-6);
  const RollingFit fit = fit_rolling_closed_form({s, s, s});
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_NEAR(fit.curvature_1_m.value * kR, 1.0, 1e-12);
}

TEST(RollingFit, SlidingAndConcaveObjects) {
  // rolling with sliding, on a convex ball and on a concave arc of R = 50 mm (κ_f + κ_o > 0)
  for (double kappa_o : {1.0 / kR, -1.0 / 0.050, 0.0}) {
    std::vector<RollingStep> steps;
    for (int k = 0; k < 10; ++k) {
      steps.push_back(kinematic_step(1.0 / kRf, kappa_o, 0.02 + 0.005 * k, 1e-4 * (k - 4)));
    }
    const RollingFit closed = fit_rolling_closed_form(steps);
    ASSERT_TRUE(closed.summary.usable) << closed.summary.message;
    EXPECT_NEAR(closed.curvature_1_m.value, kappa_o, 1e-9);
    RollingFitOptions o;
    o.initial_curvature_1_m = 0.0;  // start the solver away from the answer
    const RollingFit robust = fit_rolling(steps, o);
    ASSERT_TRUE(robust.summary.usable) << robust.summary.message;
    EXPECT_NEAR(robust.curvature_1_m.value, closed.curvature_1_m.value, 1e-9);
  }
}

TEST(RollingFit, ClosedFormAndCeresAgreeOnCleanDataAndUncertainty) {
  std::vector<RollingStep> steps;
  for (int k = 0; k < 20; ++k) {
    steps.push_back(kinematic_step(0.0, 1.0 / kR, 0.01 * (1 + k % 3), 0.0));
  }
  RollingFitOptions o;
  o.scale_uncertainty_by_residuals = false;
  o.initial_curvature_1_m = 0.0;
  const RollingFit closed = fit_rolling_closed_form(steps, o);
  const RollingFit robust = fit_rolling(steps, o);
  ASSERT_TRUE(closed.summary.usable) << closed.summary.message;
  ASSERT_TRUE(robust.summary.usable) << robust.summary.message;
  EXPECT_NEAR(robust.curvature_1_m.value, closed.curvature_1_m.value, 1e-10);
  EXPECT_NEAR(robust.curvature_1_m.sigma, closed.curvature_1_m.sigma,
              1e-9 * closed.curvature_1_m.sigma);
  // nominal σ(κ) = σ_k / sqrt(Σ Δσ_o²)
  double sxx = 0.0;
  for (const RollingStep& s : steps) sxx += s.dsigma_o_m * s.dsigma_o_m;
  EXPECT_NEAR(closed.curvature_1_m.sigma, o.step_sigma_rad / std::sqrt(sxx), 1e-12);
  EXPECT_GE(robust.summary.iterations, 1);
}

TEST(RollingFit, NoisyStepsAgreeWithinTheirUncertainty) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> dphi_noise(0.0, 2e-3);
  std::vector<RollingStep> steps;
  for (int k = 0; k < 30; ++k) {
    RollingStep s = kinematic_step(1.0 / kRf, 1.0 / kR, 0.05, 0.0);
    s.dphi_rel_rad += dphi_noise(rng);
    s.sigma_rad = 2e-3;
    steps.push_back(s);
  }
  const RollingFit closed = fit_rolling_closed_form(steps);
  const RollingFit robust = fit_rolling(steps);
  ASSERT_TRUE(closed.summary.usable) << closed.summary.message;
  ASSERT_TRUE(robust.summary.usable) << robust.summary.message;
  EXPECT_NEAR(closed.curvature_1_m.value, 1.0 / kR, 4.0 * closed.curvature_1_m.sigma);
  EXPECT_NEAR(robust.curvature_1_m.value, closed.curvature_1_m.value,
              0.5 * closed.curvature_1_m.sigma);
  EXPECT_NEAR(closed.summary.residual_rms, 1.0, 0.4);  // per-step σ used for whitening
}

TEST(RollingFit, RobustLossRejectsAnOutlierStep) {
  std::vector<RollingStep> steps;
  for (int k = 0; k < 15; ++k) steps.push_back(kinematic_step(0.0, 1.0 / kR, 0.03, 0.0));
  steps[7].dphi_rel_rad += 0.05;  // a slip the kinematics did not see
  RollingFitOptions o;
  o.step_sigma_rad = 1e-3;
  const RollingFit closed = fit_rolling_closed_form(steps, o);
  const RollingFit robust = fit_rolling(steps, o);
  ASSERT_TRUE(robust.summary.usable) << robust.summary.message;
  EXPECT_GT(std::abs(closed.curvature_1_m.value - 1.0 / kR), 1.0);
  EXPECT_LT(std::abs(robust.curvature_1_m.value - 1.0 / kR),
            0.2 * std::abs(closed.curvature_1_m.value - 1.0 / kR));
}

TEST(RollingFitStatus, CornerOrNoMotionIsDegenerate) {
  // rolling over a corner: the contact stays put on the object (Δσ_o = 0), κ_o → ∞
  std::vector<RollingStep> steps(5);
  for (RollingStep& s : steps) s = {0.05, 1e-3, 0.0, 1.0 / kRf};
  for (const RollingFit& fit : {fit_rolling_closed_form(steps), fit_rolling(steps)}) {
    EXPECT_FALSE(fit.summary.usable);
    EXPECT_EQ(fit.summary.status, FitStatus::degenerate);
    EXPECT_NE(fit.summary.message.find("corner"), std::string::npos) << fit.summary.message;
  }
}

TEST(RollingFitStatus, TooFewStepsInvalidInputAndShortSteps) {
  const RollingStep good = kinematic_step(0.0, 1.0 / kR, 0.1, 0.0);
  RollingFit fit = fit_rolling_closed_form({good, good});
  EXPECT_EQ(fit.summary.status, FitStatus::too_few_points);
  EXPECT_NE(fit.summary.message.find("at least 3"), std::string::npos) << fit.summary.message;

  RollingStep bad = good;
  bad.dsigma_f_m = kNaN;
  fit = fit_rolling({good, bad, good});
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("steps[1]"), std::string::npos) << fit.summary.message;

  bad = good;
  bad.sigma_rad = -1.0;
  EXPECT_EQ(fit_rolling_closed_form({good, bad, good}).summary.status, FitStatus::invalid_input);

  RollingFitOptions o;
  o.loss.kind = LossKind::cauchy;
  o.loss.scale = -2.0;
  EXPECT_EQ(fit_rolling({good, good, good}, o).summary.status, FitStatus::invalid_input);

  // tiny steps under large noise: σ(κ) far above the limit
  std::vector<RollingStep> tiny;
  for (int k = 0; k < 5; ++k) {
    RollingStep s = kinematic_step(0.0, 1.0 / kR, 0.005, 0.0);
    s.dphi_rel_rad += (k % 2 ? 1.0 : -1.0) * 0.01;
    tiny.push_back(s);
  }
  o = {};
  o.min_object_travel_m = 0.0;
  fit = fit_rolling_closed_form(tiny, o);
  EXPECT_EQ(fit.summary.status, FitStatus::arc_too_short) << fit.summary.message;
  EXPECT_NE(fit.summary.message.find("too short for the noise"), std::string::npos);
}

}  // namespace
}  // namespace haptex::estimation
