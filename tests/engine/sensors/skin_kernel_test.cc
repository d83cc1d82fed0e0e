// Skin kernels of SCIENCE.md §4.3 [D]: both continuous kernels integrate to one, the discrete
// kernel is normalised on its grid, the 2-D transfer function is (1 + kd) e^{−kd}, and two loads
// are resolvable (a dip between them before element sampling) only beyond 2d/√5 (line loads)
// and 2d/√6 = 0.816 d (point loads).
#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace haptex::tactile {
namespace {

constexpr double kD = 0.001;

TEST(SkinKernel, ContinuousKernelsIntegrateToOne) {
  // Flamant: numeric over [−X, X] plus the analytic tails
  const double X = 20.0 * kD;
  const int n = 400000;
  double line = 0.0;
  for (int i = 0; i < n; ++i) line += flamant_kernel_1_m(-X + (i + 0.5) * 2.0 * X / n, kD) * 2.0 * X / n;
  line += 2.0 * (1.0 - flamant_cumulative(X, kD));
  EXPECT_NEAR(line, 1.0, 1e-6);
  EXPECT_NEAR(flamant_cumulative(-X, kD) + flamant_cumulative(X, kD), 1.0, 1e-15);
  // Boussinesq: numeric radial integral plus the analytic tail
  const double R = 20.0 * kD;
  double disc = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * R / n;
    disc += boussinesq_kernel_1_m2(r, kD) * 2.0 * kPi * r * R / n;
  }
  EXPECT_NEAR(disc, boussinesq_fraction_within(R, kD), 1e-8);
  EXPECT_NEAR(disc + (1.0 - boussinesq_fraction_within(R, kD)), 1.0, 1e-6);
  // the documented truncation: 1.4 % of the mass lies beyond 4 d
  EXPECT_NEAR(1.0 - boussinesq_fraction_within(4.0 * kD, kD), std::pow(17.0, -1.5), 1e-15);
}

TEST(SkinKernel, DiscreteKernelIsNormalisedOnItsGrid) {
  for (int n : {2, 4, 8}) {
    for (double radius : {0.0, 0.003, 0.006}) {
      ArrayConfig c;
      c.subsamples = n;
      c.kernel_radius_m = radius;
      const ArrayModel model(c);
      const double h = model.grid_spacing_m();
      const int k = model.kernel_radius_cells();
      double sum = 0.0;
      for (int dv = -k; dv <= k; ++dv)
        for (int du = -k; du <= k; ++du) sum += model.kernel_1_m2(du, dv) * h * h;
      EXPECT_NEAR(sum, 1.0, 1e-12) << n << " " << radius;
      EXPECT_EQ(model.kernel_1_m2(k + 1, 0), 0.0);
      EXPECT_EQ(model.kernel_1_m2(k, k), 0.0);  // the square's corner lies outside the disc
      // before scaling, the kept cells hold the continuous mass within the radius (to the
      // cell-averaging error of a square-edged disc)
      const double R = model.kernel_radius_m();
      EXPECT_NEAR(model.kernel_mass_before_normalisation(), boussinesq_fraction_within(R, kD),
                  0.02 * (1.0 - boussinesq_fraction_within(R, kD)) + 2e-3)
          << n << " " << radius;
      // symmetric under reflections and the diagonal swap
      EXPECT_DOUBLE_EQ(model.kernel_1_m2(2, 1), model.kernel_1_m2(-2, 1));
      EXPECT_DOUBLE_EQ(model.kernel_1_m2(2, 1), model.kernel_1_m2(1, -2));
    }
  }
}

TEST(SkinKernel, FlamantTransferFunctionAttenuatesSinusoids) {
  // ∫ K₂(x) cos(kx) dx = K̂(k); the SCIENCE table: 0.910, 0.736, 0.406 at kd = 0.5, 1, 2
  const double table[][2] = {{0.5, 0.910}, {1.0, 0.736}, {2.0, 0.406}};
  for (const auto& row : table) {
    const double k = row[0] / kD;
    const double X = 2000.0 * kD;
    const int n = 4000000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = -X + (i + 0.5) * 2.0 * X / n;
      sum += flamant_kernel_1_m(x, kD) * std::cos(k * x) * 2.0 * X / n;
    }
    EXPECT_NEAR(sum, flamant_transfer(k, kD), 2e-6) << row[0];
    EXPECT_NEAR(flamant_transfer(k, kD), row[1], 0.0005) << row[0];
  }
}

// Field of two equal loads at ±s/2 along a line: is there a dip at the midpoint?
template <class Kernel>
bool dip_between(Kernel&& kernel, double s) {
  auto field = [&](double x) { return kernel(std::abs(x - 0.5 * s)) + kernel(std::abs(x + 0.5 * s)); };
  const double e = 1e-4 * kD;
  return field(0.0) < field(e);  // a minimum at the midpoint (the field is even)
}

TEST(SkinKernel, TwoLoadsResolveOnlyBeyondTheSparrowLimit) {
  auto k2 = [](double x) { return flamant_kernel_1_m(x, kD); };
  auto k3 = [](double r) { return boussinesq_kernel_1_m2(r, kD); };
  EXPECT_NEAR(two_line_load_resolution_m(kD), 0.894 * kD, 0.0005 * kD);
  EXPECT_NEAR(two_point_load_resolution_m(kD), 0.816 * kD, 0.0005 * kD);
  for (double f : {0.98, 1.02}) {
    EXPECT_EQ(dip_between(k2, f * two_line_load_resolution_m(kD)), f > 1.0) << f;
    EXPECT_EQ(dip_between(k3, f * two_point_load_resolution_m(kD)), f > 1.0) << f;
  }
}

TEST(SkinKernel, ArrayModelStressFieldResolvesTwoPointLoadsBeyond0816d) {
  // the model's own sub-surface field (discrete kernel, before element sampling), d = 2 mm on a
  // sub-grid of h = d/20: two unit loads at ±m cells, separation s = 2 m h
  ArrayConfig c;
  c.skin_depth_m = 0.002;
  c.subsamples = 20;
  ArrayModel model(c);
  const double d = c.skin_depth_m, h = model.grid_spacing_m();
  const int iu0 = model.grid_cols() / 2, iv0 = model.grid_rows() / 2;
  for (int m : {6, 7, 9, 10}) {
    model.clear();
    model.add_cell_load(iu0 - m, iv0, 1.0);
    model.add_cell_load(iu0 + m, iv0, 1.0);
    const double s = 2.0 * m * h;
    const bool dip = model.stress_at_Pa(iu0, iv0) < model.stress_at_Pa(iu0 + 1, iv0);
    EXPECT_EQ(dip, s > two_point_load_resolution_m(d)) << "s/d = " << s / d;
  }
}

}  // namespace
}  // namespace haptex::tactile
