// Statistical test of the arc fit: Monte Carlo std(κ̂) against the SCIENCE §2.4(A) prediction
//   std(κ̂) ≈ 2σ_p / sqrt(N m₄),  m₄ = var(x²) ≈ L⁴/180  ⇒  std(κ̂) ≈ sqrt(720/N) σ_p / L²,
// for N points on a circle of radius R = 23 mm with isotropic Gaussian position noise σ_p.
//
// Design: the points are evenly spaced in arc length over L. That is the design behind the
// SCIENCE table (its MC column, 2.22 and 4.03 m⁻¹, matches the first-order covariance of this
// design, 2.12 and 4.01 m⁻¹). The parabola formula assumes a short arc; L = 40 mm is 100° of the
// 23 mm ball, where it overestimates by ~11 %. (Spacing the points evenly along a 40 mm chord,
// 121° of arc, instead gives 1.54 m⁻¹: 35 % below the formula.) So the test asserts both: the
// SCIENCE formula within 15 %, and the exact first-order covariance of the design, computed here
// from JᵀJ in the centre/radius parameters independently of the library, within 6 %.
// Fixed seed; 1000 trials per case (standard error of a std estimate ≈ 2.2 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

struct McCase {
  int n_points;
  double arc_length_m;  // L
  double sigma_m;
};

constexpr double kRadius = 0.023;

double design_angle(const McCase& c, int i) {
  return (-0.5 * c.arc_length_m + c.arc_length_m * i / (c.n_points - 1)) / kRadius;
}

// First-order std(κ̂) of the geometric fit for this design: σ_p² (JᵀJ)⁻¹ in (c_x, c_y, R) with
// ∂d_i/∂c = −u_i, ∂d_i/∂R = −1, then σ_κ = σ_R / R².
double linearised_std(const McCase& c) {
  double m[3][3] = {};
  for (int i = 0; i < c.n_points; ++i) {
    const double a = design_angle(c, i);
    const double row[3] = {-std::sin(a), std::cos(a), -1.0};
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) m[r][k] += row[r] * row[k];
    }
  }
  // (2,2) entry of the inverse = cofactor / determinant
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const double inv22 = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return std::sqrt(inv22) * c.sigma_m / (kRadius * kRadius);
}

struct McResult {
  double mean_kappa = 0.0;
  double std_kappa = 0.0;
  double mean_reported_sigma = 0.0;
  int unusable = 0;
};

McResult run(const McCase& c, int trials, std::uint64_t seed, const ArcFitOptions& options) {
  const double radius = kRadius;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, c.sigma_m);
  std::vector<Vec2> pts(static_cast<size_t>(c.n_points));
  double sum = 0.0, sum_sq = 0.0, sum_sigma = 0.0;
  McResult out;
  int used = 0;
  for (int t = 0; t < trials; ++t) {
    for (int i = 0; i < c.n_points; ++i) {
      const double a = design_angle(c, i);  // centre (0, R), bottom of the circle at a = 0
      pts[static_cast<size_t>(i)] = {radius * std::sin(a) + noise(rng),
                                     radius - radius * std::cos(a) + noise(rng)};
    }
    const ArcFit fit = fit_arc(pts, options);
    if (!fit.summary.usable) {
      ++out.unusable;
      continue;
    }
    ++used;
    sum += fit.curvature_1_m.value;
    sum_sq += fit.curvature_1_m.value * fit.curvature_1_m.value;
    sum_sigma += fit.curvature_1_m.sigma;
  }
  out.mean_kappa = sum / used;
  out.std_kappa = std::sqrt((sum_sq - used * out.mean_kappa * out.mean_kappa) / (used - 1));
  out.mean_reported_sigma = sum_sigma / used;
  return out;
}

double predicted_std(const McCase& c) {
  return std::sqrt(720.0 / c.n_points) * c.sigma_m / (c.arc_length_m * c.arc_length_m);
}

class MonteCarlo : public ::testing::TestWithParam<McCase> {};

TEST_P(MonteCarlo, StdOfCurvatureMatchesPrediction) {
  const McCase c = GetParam();
  ArcFitOptions options;
  options.position_sigma_m = c.sigma_m;
  options.loss.kind = LossKind::none;  // the prediction is for plain least squares
  options.max_curvature_sigma_1_m = 1e3;
  constexpr int kTrials = 1000;
  const McResult r = run(c, kTrials, 0x5eed0001u + static_cast<unsigned>(c.n_points), options);
  const double formula = predicted_std(c);
  const double linear = linearised_std(c);
  std::printf("N = %d, L = %.0f mm, sigma_p = %.1f mm: MC std(kappa) = %.3f 1/m; SCIENCE formula "
              "%.3f (ratio %.3f); first-order for the design %.3f (ratio %.3f); mean reported "
              "sigma %.3f; mean kappa %.2f (true %.2f)\n",
              c.n_points, c.arc_length_m * 1e3, c.sigma_m * 1e3, r.std_kappa, formula,
              r.std_kappa / formula, linear, r.std_kappa / linear, r.mean_reported_sigma,
              r.mean_kappa, 1.0 / kRadius);
  RecordProperty("mc_std_kappa_1_m", std::to_string(r.std_kappa));
  RecordProperty("formula_std_kappa_1_m", std::to_string(formula));
  EXPECT_EQ(r.unusable, 0);
  EXPECT_NEAR(r.std_kappa / formula, 1.0, 0.15);
  EXPECT_NEAR(r.std_kappa / linear, 1.0, 0.06);
  // the per-fit uncertainty tells the truth too
  EXPECT_NEAR(r.mean_reported_sigma / r.std_kappa, 1.0, 0.08);
  // unbiased within a few standard errors of the mean
  EXPECT_NEAR(r.mean_kappa, 1.0 / kRadius, 4.0 * r.std_kappa / std::sqrt(double{kTrials}));
}

INSTANTIATE_TEST_SUITE_P(Science, MonteCarlo,
                         ::testing::Values(McCase{50, 0.040, 1e-3}, McCase{20, 0.020, 0.3e-3}));

}  // namespace
}  // namespace haptex::estimation
