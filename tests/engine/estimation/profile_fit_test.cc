// (C) curvature-profile fit: the ball (constant κ), a convex corner (a sparse peak), a line,
// and the "not usable" paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

constexpr double kR = 0.023;

// Samples of the ball's contour, CCW from the bottom, every `spacing` over `length`, with
// isotropic position noise and normal-angle noise.
std::vector<ProfileSample> ball_samples(double length, double spacing, double sigma_p,
                                        double sigma_psi, std::uint64_t seed,
                                        bool normals = true) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<ProfileSample> out;
  for (double s = 0.0; s <= length + 1e-12; s += spacing) {
    const double a = -0.5 * kPi + s / kR;  // polar angle; outward normal = (cos a, sin a)
    ProfileSample ps;
    ps.arc_length_m = s;
    ps.p_O = {kR * std::cos(a) + sigma_p * noise(rng), kR * std::sin(a) + sigma_p * noise(rng)};
    if (normals) {
      const double an = a + sigma_psi * noise(rng);
      ps.normal_O = {std::cos(an), std::sin(an)};
    }
    out.push_back(ps);
  }
  return out;
}

TEST(ProfileFit, BallHasConstantCurvature) {
  // the whole 145 mm perimeter of the 23 mm ball, a sample per mm, tactile-like noise
  const double perimeter = 2.0 * kPi * kR;
  const std::vector<ProfileSample> samples =
      ball_samples(perimeter - 1e-3, 1e-3, 0.2e-3, 0.017453292519943295, 21);
  ProfileFitOptions o;
  o.position_sigma_m = 0.2e-3;
  const ProfileFit fit = fit_curvature_profile(samples, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  ASSERT_EQ(fit.curvature_1_m.size(), fit.node_arc_length_m.size());
  EXPECT_NEAR(fit.node_spacing_m, 1e-3, 0.02e-3);
  EXPECT_GT(fit.curvature_1_m.size(), 140u);
  double mean = 0.0;
  int outside = 0;
  for (const Estimate& k : fit.curvature_1_m) {
    mean += k.value / static_cast<double>(fit.curvature_1_m.size());
    ASSERT_TRUE(std::isfinite(k.sigma));
    ASSERT_GT(k.sigma, 0.0);
    if (std::abs(k.value - 1.0 / kR) > 3.0 * k.sigma) ++outside;
  }
  EXPECT_NEAR(mean, 1.0 / kR, 0.5);
  EXPECT_LE(outside, 3) << "nodes outside 3σ of the truth";
  // the fitted curve closes on itself (one full turn) and the start pose is right
  const double span = samples.back().arc_length_m - samples.front().arc_length_m;
  EXPECT_NEAR(fit.node_tangent_angle_rad.back() - fit.node_tangent_angle_rad.front(), span / kR,
              0.03);
  EXPECT_NEAR(fit.start_x_m.value, 0.0, 4.0 * fit.start_x_m.sigma + 1e-5);
  EXPECT_NEAR(fit.start_y_m.value, -kR, 4.0 * fit.start_y_m.sigma + 1e-5);
  EXPECT_NEAR(fit.summary.position_rms_m, 0.2e-3 * std::sqrt(2.0), 0.1e-3);
  EXPECT_NEAR(fit.curvature_at(0.05), fit.curvature_1_m[50].value, 1.0);
}

TEST(ProfileFit, PositionsOnlyStillFindTheBall) {
  const std::vector<ProfileSample> samples = ball_samples(0.06, 0.5e-3, 0.05e-3, 0.0, 4, false);
  ProfileFitOptions o;
  o.position_sigma_m = 0.05e-3;
  const ProfileFit fit = fit_curvature_profile(samples, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_TRUE(std::isnan(fit.summary.angle_rms_rad));
  double mean = 0.0;
  for (const Estimate& k : fit.curvature_1_m) mean += k.value;
  mean /= static_cast<double>(fit.curvature_1_m.size());
  EXPECT_NEAR(mean, 1.0 / kR, 1.0);
}

TEST(ProfileFit, ConvexCornerIsASparsePeak) {
  // an edge along +x, a 90° convex corner at x = 20 mm, an edge along +y (CCW, material on the
  // left): κ = 0 except a turn of π/2 at s = 20 mm
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double sigma_p = 0.05e-3, sigma_psi = 0.5 * 0.017453292519943295;
  std::vector<ProfileSample> samples;
  for (double s = 0.25e-3; s < 0.040; s += 0.5e-3) {
    ProfileSample ps;
    ps.arc_length_m = s;
    const bool first = s < 0.020;
    const Vec2 p = first ? Vec2{s, 0.0} : Vec2{0.020, s - 0.020};
    const double psi = (first ? -0.5 * kPi : 0.0) + sigma_psi * noise(rng);
    ps.p_O = {p.x + sigma_p * noise(rng), p.y + sigma_p * noise(rng)};
    ps.normal_O = {std::cos(psi), std::sin(psi)};
    samples.push_back(ps);
  }
  ProfileFitOptions o;
  o.position_sigma_m = sigma_p;
  o.normal_sigma_rad = sigma_psi;
  const ProfileFit fit = fit_curvature_profile(samples, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  const auto peak = std::max_element(
      fit.curvature_1_m.begin(), fit.curvature_1_m.end(),
      [](const Estimate& a, const Estimate& b) { return a.value < b.value; });
  const size_t j = static_cast<size_t>(peak - fit.curvature_1_m.begin());
  EXPECT_NEAR(fit.node_arc_length_m[j], 0.020, 1.0e-3);
  EXPECT_GT(peak->value, 500.0);  // far above the feature threshold 1/r_f = 40 m⁻¹
  // the peak carries the whole turn: ∫κ ds over ±3 mm ≈ π/2
  double turn = 0.0;
  for (size_t k = 0; k + 1 < fit.curvature_1_m.size(); ++k) {
    const double mid = 0.5 * (fit.node_arc_length_m[k] + fit.node_arc_length_m[k + 1]);
    if (std::abs(mid - 0.020) < 3e-3) {
      turn += 0.5 * (fit.curvature_1_m[k].value + fit.curvature_1_m[k + 1].value) *
              fit.node_spacing_m;
    }
  }
  EXPECT_NEAR(turn, 0.5 * kPi, 0.05);
  // and it is sparse: away from the corner the edges stay flat, within 3σ of 0 with σ below
  // 1/(2 r_f) (the end nodes, constrained from one side only, have the largest σ)
  for (size_t k = 0; k < fit.curvature_1_m.size(); ++k) {
    if (std::abs(fit.node_arc_length_m[k] - 0.020) > 3e-3) {
      EXPECT_LT(std::abs(fit.curvature_1_m[k].value), 3.0 * fit.curvature_1_m[k].sigma)
          << "s = " << fit.node_arc_length_m[k];
      EXPECT_LT(fit.curvature_1_m[k].sigma, 20.0);
    }
  }
}

TEST(ProfileFit, StraightEdgeIsFlatWithFiniteUncertainty) {
  std::vector<ProfileSample> samples;
  for (int i = 0; i < 30; ++i) {
    ProfileSample ps;
    ps.arc_length_m = 1e-3 * i;
    ps.p_O = {0.6e-3 * i, 0.8e-3 * i};
    ps.normal_O = {0.8, -0.6};
    samples.push_back(ps);
  }
  ProfileFitOptions o;
  o.scale_uncertainty_by_residuals = false;
  const ProfileFit fit = fit_curvature_profile(samples, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  for (const Estimate& k : fit.curvature_1_m) {
    EXPECT_NEAR(k.value, 0.0, 1e-6);
    EXPECT_TRUE(std::isfinite(k.sigma));
    EXPECT_GT(k.sigma, 0.0);
  }
  EXPECT_NEAR(fit.start_tangent_angle_rad.value, std::atan2(0.8, 0.6), 1e-9);
}

TEST(ProfileFit, SampleOrderDoesNotMatter) {
  std::vector<ProfileSample> samples = ball_samples(0.02, 1e-3, 0.1e-3, 0.02, 6);
  const ProfileFit a = fit_curvature_profile(samples);
  std::reverse(samples.begin(), samples.end());
  std::swap(samples[3], samples[9]);
  const ProfileFit b = fit_curvature_profile(samples);
  ASSERT_TRUE(a.summary.usable) << a.summary.message;
  ASSERT_EQ(a.curvature_1_m.size(), b.curvature_1_m.size());
  for (size_t k = 0; k < a.curvature_1_m.size(); ++k) {
    EXPECT_NEAR(a.curvature_1_m[k].value, b.curvature_1_m[k].value, 1e-6);
  }
}

TEST(ProfileFit, CurvatureAtInterpolatesAndClamps) {
  ProfileFit fit;
  fit.node_spacing_m = 1e-3;
  fit.node_arc_length_m = {0.0, 1e-3, 2e-3};
  fit.curvature_1_m = {{10.0, 1.0}, {20.0, 1.0}, {40.0, 1.0}};
  EXPECT_DOUBLE_EQ(fit.curvature_at(0.5e-3), 15.0);
  EXPECT_DOUBLE_EQ(fit.curvature_at(1.5e-3), 30.0);
  EXPECT_DOUBLE_EQ(fit.curvature_at(-1.0), 10.0);
  EXPECT_DOUBLE_EQ(fit.curvature_at(1.0), 40.0);
  EXPECT_TRUE(std::isnan(ProfileFit{}.curvature_at(0.0)));
}

TEST(ProfileFitStatus, UnusablePathsSayWhy) {
  std::vector<ProfileSample> samples = ball_samples(0.02, 1e-3, 0.0, 0.0, 1);
  // too few
  ProfileFit fit = fit_curvature_profile({samples.begin(), samples.begin() + 3});
  EXPECT_EQ(fit.summary.status, FitStatus::too_few_points);
  EXPECT_NE(fit.summary.message.find("at least 5"), std::string::npos) << fit.summary.message;
  // all at one arc length
  std::vector<ProfileSample> same = samples;
  for (ProfileSample& s : same) s.arc_length_m = 0.01;
  fit = fit_curvature_profile(same);
  EXPECT_EQ(fit.summary.status, FitStatus::degenerate);
  EXPECT_NE(fit.summary.message.find("same arc length"), std::string::npos);
  // NaN position
  std::vector<ProfileSample> bad = samples;
  bad[4].p_O.y = kNaN;
  fit = fit_curvature_profile(bad);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("samples[4]"), std::string::npos) << fit.summary.message;
  // a zero normal (NaN means "none"; zero is a mistake)
  bad = samples;
  bad[2].normal_O = {0.0, 0.0};
  EXPECT_EQ(fit_curvature_profile(bad).summary.status, FitStatus::invalid_input);
  // grid too large
  ProfileFitOptions o;
  o.node_spacing_m = 1e-6;
  fit = fit_curvature_profile(samples, o);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("max_nodes"), std::string::npos) << fit.summary.message;
  // bad option
  o = {};
  o.smoothness_lambda_m2 = 0.0;
  fit = fit_curvature_profile(samples, o);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("smoothness_lambda_m2 = 0; violated constraint"),
            std::string::npos)
      << fit.summary.message;
  // an uncertainty limit the data cannot meet
  o = {};
  o.max_curvature_sigma_1_m = 1e-3;
  fit = fit_curvature_profile(ball_samples(0.02, 1e-3, 1e-3, 0.02, 2), o);
  EXPECT_EQ(fit.summary.status, FitStatus::arc_too_short) << fit.summary.message;
  EXPECT_FALSE(fit.curvature_1_m.empty());  // the estimate is still reported
  // the iteration limit
  o = {};
  o.max_iterations = 1;
  fit = fit_curvature_profile(ball_samples(0.03, 1e-3, 0.3e-3, 0.02, 2), o);
  EXPECT_EQ(fit.summary.status, FitStatus::not_converged) << fit.summary.message;
}

TEST(ProfileFit, CeresStaysQuiet) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  fit_curvature_profile(ball_samples(0.03, 1e-3, 0.3e-3, 0.02, 2));
  ProfileFitOptions o;
  o.max_iterations = 1;
  fit_curvature_profile(ball_samples(0.03, 1e-3, 0.3e-3, 0.02, 2), o);
  fit_rolling({{0.05, 1e-3, 0.0, 40.0, kNaN}, {0.05, 1e-3, 0.0, 40.0, kNaN},
               {0.05, 1e-3, 0.0, 40.0, kNaN}});
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace haptex::estimation
