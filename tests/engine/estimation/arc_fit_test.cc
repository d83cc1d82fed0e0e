// (A) arc fit: analytic cases, orientation, robustness, and every "not usable" path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

constexpr double kR = 0.023;  // the 1997 ball

// Points on the circle (centre, radius) at angles a0 .. a1 (rad), n of them, with isotropic
// Gaussian noise; outward normals of a convex object (from the centre) if `normals` is given.
std::vector<Vec2> arc_points(Vec2 centre, double radius, double a0, double a1, int n,
                             double sigma = 0.0, std::uint64_t seed = 1,
                             std::vector<Vec2>* normals = nullptr, double normal_sigma = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    pts.push_back({centre.x + radius * std::cos(a) + sigma * noise(rng),
                   centre.y + radius * std::sin(a) + sigma * noise(rng)});
    if (normals) {
      const double an = a + normal_sigma * noise(rng);
      normals->push_back({std::cos(an), std::sin(an)});
    }
  }
  return pts;
}

TEST(ArcFit, ExactArcGivesExactCurvatureAndCentre) {
  const Vec2 c{0.003, -0.002};
  const std::vector<Vec2> pts = arc_points(c, kR, 0.2, 1.25, 30);
  const ArcFit fit = fit_arc(pts);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_EQ(fit.summary.status, FitStatus::ok);
  EXPECT_NEAR(fit.curvature_1_m.value * kR, 1.0, 1e-9);
  EXPECT_NEAR(fit.radius_m.value, kR, 1e-11);
  EXPECT_NEAR(fit.centre_O.x, c.x, 1e-11);
  EXPECT_NEAR(fit.centre_O.y, c.y, 1e-11);
  EXPECT_LT(fit.summary.position_rms_m, 1e-12);
  EXPECT_TRUE(std::isfinite(fit.curvature_1_m.sigma));
  EXPECT_GT(fit.summary.iterations, 0);
  EXPECT_EQ(fit.summary.num_samples, 30);
  EXPECT_EQ(fit.summary.num_residuals, 30);
  EXPECT_EQ(fit.summary.num_parameters, 3);
  EXPECT_NE(fit.summary.message.find("converged"), std::string::npos);
}

TEST(ArcFit, StraightLineGivesZeroCurvatureWithFiniteUncertainty) {
  // exact line: κ = 0, radius ∞, centre at infinity, nominal σ(κ) ≈ sqrt(720/N) σ_p / L²
  std::vector<Vec2> line;
  const int n = 41;
  const double length = 0.040;
  for (int i = 0; i < n; ++i) {
    const double u = -0.5 * length + length * i / (n - 1);
    line.push_back({0.01 + 0.6 * u, -0.02 + 0.8 * u});
  }
  ArcFitOptions nominal;
  nominal.scale_uncertainty_by_residuals = false;
  const ArcFit exact = fit_arc(line, nominal);
  ASSERT_TRUE(exact.summary.usable) << exact.summary.message;
  EXPECT_NEAR(exact.curvature_1_m.value, 0.0, 1e-9);
  EXPECT_TRUE(std::isfinite(exact.curvature_1_m.sigma));
  EXPECT_NEAR(exact.curvature_1_m.sigma, std::sqrt(720.0 / n) * 1e-3 / (length * length),
              0.1 * exact.curvature_1_m.sigma);
  if (exact.curvature_1_m.value == 0.0) {
    EXPECT_EQ(exact.radius_m.value, kInf);
    EXPECT_TRUE(std::isinf(exact.centre_O.x) || std::isinf(exact.centre_O.y));
  }

  // noisy line: κ within 3σ of 0, σ finite, the message says why it is fine
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5e-3);
  std::vector<Vec2> noisy;
  for (const Vec2& p : line) noisy.push_back({p.x + noise(rng), p.y + noise(rng)});
  ArcFitOptions o;
  o.position_sigma_m = 0.5e-3;
  const ArcFit fit = fit_arc(noisy, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_TRUE(std::isfinite(fit.curvature_1_m.sigma));
  EXPECT_GT(fit.curvature_1_m.sigma, 0.0);
  EXPECT_LT(std::abs(fit.curvature_1_m.value), 3.0 * fit.curvature_1_m.sigma);
  EXPECT_GT(fit.radius_m.value, 0.2);
}

TEST(ArcFit, NormalsFixTheSignConvexAndConcave) {
  const Vec2 c{0.0, 0.0};
  std::vector<Vec2> normals;
  const std::vector<Vec2> pts = arc_points(c, kR, -0.6, 0.6, 25, 0.0, 1, &normals);
  // convex: outward normals point away from the centre
  const ArcFit convex = fit_arc(pts, normals);
  ASSERT_TRUE(convex.summary.usable) << convex.summary.message;
  EXPECT_TRUE(convex.oriented);
  EXPECT_NEAR(convex.curvature_1_m.value * kR, 1.0, 1e-9);
  EXPECT_LT(convex.summary.angle_rms_rad, 1e-9);
  // concave (a groove): the material is on the centre's side no more, normals point inward
  std::vector<Vec2> inward;
  for (const Vec2& v : normals) inward.push_back({-v.x, -v.y});
  const ArcFit concave = fit_arc(pts, inward);
  ASSERT_TRUE(concave.summary.usable) << concave.summary.message;
  EXPECT_TRUE(concave.oriented);
  EXPECT_NEAR(concave.curvature_1_m.value * kR, -1.0, 1e-9);
  EXPECT_NEAR(concave.centre_O.x, 0.0, 1e-11);  // the same circle
  EXPECT_NEAR(concave.centre_O.y, 0.0, 1e-11);
  EXPECT_NEAR(concave.radius_m.value, kR, 1e-11);
}

TEST(ArcFit, HintOrientsAPointsOnlyFit) {
  const std::vector<Vec2> pts = arc_points({0.0, 0.0}, kR, 1.0, 2.0, 20);
  ArcFitOptions o;
  o.outward_hint_O = {0.0, -1.0};  // material above the arc: concave seen from below
  const ArcFit fit = fit_arc(pts, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_TRUE(fit.oriented);
  EXPECT_NEAR(fit.curvature_1_m.value * kR, -1.0, 1e-9);
  o.outward_hint_O = {0.0, 1.0};
  EXPECT_NEAR(fit_arc(pts, o).curvature_1_m.value * kR, 1.0, 1e-9);
  const ArcFit unhinted = fit_arc(pts);
  EXPECT_FALSE(unhinted.oriented);
  EXPECT_GT(unhinted.curvature_1_m.value, 0.0);
  EXPECT_NE(unhinted.summary.message.find("convex assumed"), std::string::npos);
}

TEST(ArcFit, NormalsShrinkTheUncertaintyAsPredicted) {
  // SCIENCE §2.4(A): with normals, std(κ̂) ≈ σ_ψ sqrt(12/N) / L = 0.68 m⁻¹ for σ_ψ = 1°, N = 20,
  // L = 20 mm, against ≈ 14 m⁻¹ from 1 mm positions alone
  const double half = 0.5 * 0.020 / kR;
  std::vector<Vec2> normals;
  const std::vector<Vec2> pts =
      arc_points({0.0, 0.0}, kR, -half, half, 20, 1e-3, 3, &normals, 0.017453292519943295);
  ArcFitOptions o;
  o.scale_uncertainty_by_residuals = false;  // compare the nominal σ with the formula
  const ArcFit with = fit_arc(pts, normals, o);
  ASSERT_TRUE(with.summary.usable) << with.summary.message;
  const double predicted = 0.017453292519943295 * std::sqrt(12.0 / 20.0) / 0.020;
  EXPECT_NEAR(with.curvature_1_m.sigma, predicted, 0.25 * predicted);
  EXPECT_NEAR(with.curvature_1_m.value, 1.0 / kR, 4.0 * predicted);
  o.max_curvature_sigma_1_m = 100.0;
  const ArcFit without = fit_arc(pts, o);
  ASSERT_TRUE(without.summary.usable) << without.summary.message;
  EXPECT_GT(without.curvature_1_m.sigma, 10.0 * with.curvature_1_m.sigma);
}

TEST(ArcFit, RobustLossResistsOutliers) {
  std::vector<Vec2> pts = arc_points({0.0, 0.0}, kR, -0.9, 0.9, 40, 0.1e-3, 11);
  // three gross outliers (a ridge under the finger, say), 4 mm outside the arc
  for (int i : {10, 11, 12}) {
    const double a = -0.9 + 1.8 * i / 39.0;
    pts[static_cast<size_t>(i)] = {(kR + 4e-3) * std::cos(a), (kR + 4e-3) * std::sin(a)};
  }
  ArcFitOptions o;
  o.position_sigma_m = 0.1e-3;
  o.loss.kind = LossKind::none;
  const double err_plain = std::abs(fit_arc(pts, o).curvature_1_m.value - 1.0 / kR);
  o.loss = {LossKind::huber, 2.0};
  const ArcFit huber = fit_arc(pts, o);
  o.loss = {LossKind::cauchy, 2.0};
  const ArcFit cauchy = fit_arc(pts, o);
  ASSERT_TRUE(huber.summary.usable) << huber.summary.message;
  ASSERT_TRUE(cauchy.summary.usable) << cauchy.summary.message;
  const double err_huber = std::abs(huber.curvature_1_m.value - 1.0 / kR);
  const double err_cauchy = std::abs(cauchy.curvature_1_m.value - 1.0 / kR);
  // σ(κ) ≈ 0.2 m⁻¹ here: least squares is dragged ~6σ by the outliers, the robust fits are not
  EXPECT_GT(err_plain, 1.0);
  EXPECT_LT(err_huber, 0.3 * err_plain);
  EXPECT_LT(err_cauchy, 0.3 * err_plain);
}

TEST(ArcFit, FullCircleUsesADataPointAsReference) {
  const std::vector<Vec2> pts = arc_points({0.01, 0.02}, kR, 0.0, 2.0 * kPi * 35.0 / 36.0, 36,
                                           0.2e-3, 5);
  ArcFitOptions o;
  o.position_sigma_m = 0.2e-3;
  const ArcFit fit = fit_arc(pts, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_NEAR(fit.curvature_1_m.value, 1.0 / kR, 4.0 * fit.curvature_1_m.sigma);
  EXPECT_NEAR(fit.centre_O.x, 0.01, 4.0 * fit.centre_sigma_m.x);
  EXPECT_NEAR(fit.centre_O.y, 0.02, 4.0 * fit.centre_sigma_m.y);
  bool is_data_point = false;
  for (const Vec2& p : pts) {
    is_data_point = is_data_point ||
                    (p.x == fit.reference_point_O.x && p.y == fit.reference_point_O.y);
  }
  EXPECT_TRUE(is_data_point);
}

TEST(ArcFit, UncertaintiesAreConsistent) {
  const std::vector<Vec2> pts = arc_points({0.0, 0.0}, kR, -0.7, 0.7, 30, 0.3e-3, 9);
  ArcFitOptions o;
  o.position_sigma_m = 0.3e-3;
  const ArcFit fit = fit_arc(pts, o);
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  const double k = fit.curvature_1_m.value;
  EXPECT_NEAR(fit.radius_m.sigma, fit.curvature_1_m.sigma / (k * k), 1e-15);
  EXPECT_DOUBLE_EQ(fit.covariance[8], fit.curvature_1_m.sigma * fit.curvature_1_m.sigma);
  EXPECT_DOUBLE_EQ(fit.covariance[1], fit.covariance[3]);
  EXPECT_DOUBLE_EQ(fit.covariance[2], fit.covariance[6]);
  EXPECT_DOUBLE_EQ(fit.centre_covariance_m2[1], fit.centre_covariance_m2[2]);
  EXPECT_GT(fit.centre_sigma_m.x, 0.0);
  // whitened residual RMS ≈ 1 when σ_p is right; the scale factor says the same
  EXPECT_NEAR(fit.summary.residual_rms, 1.0, 0.35);
  EXPECT_NEAR(fit.summary.uncertainty_scale, 1.0, 0.35);
}

TEST(ArcFit, KasaFit) {
  const std::vector<Vec2> pts = arc_points({-0.01, 0.04}, kR, 0.3, 1.9, 12);
  const AlgebraicCircle c = kasa_circle_fit(pts);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.centre_O.x, -0.01, 1e-12);
  EXPECT_NEAR(c.centre_O.y, 0.04, 1e-12);
  EXPECT_NEAR(c.radius_m, kR, 1e-12);
  EXPECT_FALSE(kasa_circle_fit({{0.0, 0.0}, {1e-3, 1e-3}, {2e-3, 2e-3}, {3e-3, 3e-3}}).ok);
  EXPECT_FALSE(kasa_circle_fit({{0.0, 0.0}, {1e-3, 0.0}}).ok);
}

// ---- every way a fit can be unusable, each with a message that says why ----

TEST(ArcFitStatus, TooFewPoints) {
  const ArcFit fit = fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 1.0, 4));
  EXPECT_FALSE(fit.summary.usable);
  EXPECT_EQ(fit.summary.status, FitStatus::too_few_points);
  EXPECT_NE(fit.summary.message.find("at least 5"), std::string::npos) << fit.summary.message;
  EXPECT_TRUE(std::isnan(fit.curvature_1_m.value));
}

TEST(ArcFitStatus, CoincidentPointsAreDegenerate) {
  const ArcFit fit = fit_arc(std::vector<Vec2>(6, Vec2{0.01, 0.02}));
  EXPECT_EQ(fit.summary.status, FitStatus::degenerate);
  EXPECT_NE(fit.summary.message.find("coincide"), std::string::npos) << fit.summary.message;
}

TEST(ArcFitStatus, TwoDistinctLocationsAreDegenerate) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 6; ++i) pts.push_back(i % 2 ? Vec2{0.0, 0.0} : Vec2{0.01, 0.0});
  const ArcFit fit = fit_arc(pts);
  EXPECT_FALSE(fit.summary.usable);
  EXPECT_EQ(fit.summary.status, FitStatus::degenerate) << fit.summary.message;
  EXPECT_NE(fit.summary.message.find("degenerate"), std::string::npos) << fit.summary.message;
}

TEST(ArcFitStatus, InvalidInputAndOptions) {
  std::vector<Vec2> pts = arc_points({0.0, 0.0}, kR, 0.0, 1.0, 10);
  pts[3].x = kNaN;
  ArcFit fit = fit_arc(pts);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("points_O[3]"), std::string::npos) << fit.summary.message;

  pts = arc_points({0.0, 0.0}, kR, 0.0, 1.0, 10);
  fit = fit_arc(pts, std::vector<Vec2>(3, Vec2{1.0, 0.0}));
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("expected 0 or 10"), std::string::npos)
      << fit.summary.message;

  std::vector<Vec2> zero(10, Vec2{1.0, 0.0});
  zero[4] = {0.0, 0.0};
  EXPECT_EQ(fit_arc(pts, zero).summary.status, FitStatus::invalid_input);

  ArcFitOptions o;
  o.position_sigma_m = -1.0;
  o.loss.scale = 0.0;
  fit = fit_arc(pts, o);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_input);
  EXPECT_NE(fit.summary.message.find("ArcFitOptions::position_sigma_m = -1; violated constraint"),
            std::string::npos)
      << fit.summary.message;
  EXPECT_NE(fit.summary.message.find("ArcFitOptions::loss.scale"), std::string::npos)
      << fit.summary.message;
}

TEST(ArcFitStatus, ArcTooShortForTheNoise) {
  // 1 mm of arc under 1 mm noise: refused before solving
  ArcFit fit = fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 0.04, 10, 1e-3, 2));
  EXPECT_EQ(fit.summary.status, FitStatus::arc_too_short);
  EXPECT_NE(fit.summary.message.find("arc too short for the noise"), std::string::npos);
  // 10 mm of arc, 10 points, 1 mm noise: σ(κ) ≈ 85 m⁻¹ after the fit, above the 20 m⁻¹ limit
  fit = fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 0.010 / kR, 10, 1e-3, 2));
  EXPECT_FALSE(fit.summary.usable);
  EXPECT_EQ(fit.summary.status, FitStatus::arc_too_short) << fit.summary.message;
  EXPECT_NE(fit.summary.message.find("mm would be needed"), std::string::npos)
      << fit.summary.message;
  EXPECT_GT(fit.curvature_1_m.sigma, 20.0);  // the estimate is still reported
  EXPECT_TRUE(std::isfinite(fit.curvature_1_m.value));
}

TEST(ArcFitStatus, IterationLimitIsNotConverged) {
  ArcFitOptions o;
  o.max_iterations = 1;
  o.position_sigma_m = 0.5e-3;
  const ArcFit fit = fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 1.0, 30, 0.5e-3, 4), o);
  EXPECT_FALSE(fit.summary.usable);
  EXPECT_EQ(fit.summary.status, FitStatus::not_converged) << fit.summary.message;
  EXPECT_NE(fit.summary.message.find("not converged"), std::string::npos);
}

TEST(ArcFit, StatusNames) {
  EXPECT_STREQ(fit_status_name(FitStatus::ok), "ok");
  EXPECT_STREQ(fit_status_name(FitStatus::arc_too_short), "arc_too_short");
  EXPECT_STREQ(fit_status_name(FitStatus::not_converged), "not_converged");
}

TEST(ArcFit, ConcurrentFitsGiveTheSequentialAnswers) {
  std::vector<std::vector<Vec2>> sets;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    sets.push_back(arc_points({0.0, 0.0}, kR, 0.0, 1.2, 30, 0.3e-3, seed));
  }
  ArcFitOptions o;
  o.position_sigma_m = 0.3e-3;
  std::vector<double> sequential;
  for (const auto& pts : sets) sequential.push_back(fit_arc(pts, o).curvature_1_m.value);
  std::vector<double> a(sets.size()), b(sets.size());
  std::thread t1([&] {
    for (size_t i = 0; i < sets.size(); ++i) a[i] = fit_arc(sets[i], o).curvature_1_m.value;
  });
  std::thread t2([&] {
    for (size_t i = sets.size(); i-- > 0;) b[i] = fit_arc(sets[i], o).curvature_1_m.value;
  });
  t1.join();
  t2.join();
  for (size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(a[i], sequential[i]);
    EXPECT_EQ(b[i], sequential[i]);
  }
}

TEST(ArcFit, CeresStaysQuiet) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 1.0, 30, 0.5e-3, 4));
  fit_arc(std::vector<Vec2>(6, Vec2{0.01, 0.02}));
  std::vector<Vec2> pts;
  for (int i = 0; i < 6; ++i) pts.push_back(i % 2 ? Vec2{0.0, 0.0} : Vec2{0.01, 0.0});
  fit_arc(pts);
  ArcFitOptions o;
  o.max_iterations = 1;
  fit_arc(arc_points({0.0, 0.0}, kR, 0.0, 1.0, 30, 0.5e-3, 4), o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace haptex::estimation
