// Analytic contact oracles of SCIENCE.md §4.2 [D]: Hertz a, δ, p₀ against the table for the
// paper's ball and tips, and the Winkler foundation's closed forms (sphere F = π k_w R δ²,
// a = sqrt(2Rδ), p(r) = k_w(δ − r²/2R); cylinder F′ = (4/3) k_w sqrt(2R) δ^{3/2}), both as
// formulas and as what ArrayModel's pressure solve produces on its sub-grid.
#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace haptex::tactile {
namespace {

constexpr double kBall_m = 0.023;
constexpr double kRoundTip_m = 0.025;
constexpr double kForce_N = 0.3;

// The §4.2 table: rubber skin ν = 0.5 on a rigid plastic ball, F = 0.3 N. Each value is checked to
// half a unit of its last printed digit.
TEST(Hertz, SphereMatchesTheScienceTable) {
  struct Row {
    double tip_radius_m, E_Pa, a_m, delta_m, p0_Pa;
  };
  const Row rows[] = {
      {kRoundTip_m, 1e6, 1.26e-3, 0.133e-3, 89.6e3},
      {kRoundTip_m, 0.3e6, 1.89e-3, 0.298e-3, 40.2e3},
      {kInf, 1e6, 1.57e-3, 0.107e-3, 58.0e3},
      {kInf, 0.3e6, 2.35e-3, 0.240e-3, 26.0e3},
  };
  for (const Row& r : rows) {
    const double R_star = effective_radius_m(r.tip_radius_m, kBall_m);
    const double E_star = effective_modulus_Pa(r.E_Pa, 0.5, kInf, 0.3);
    const HertzContact c = hertz_sphere(kForce_N, R_star, E_star);
    EXPECT_NEAR(c.radius_m, r.a_m, 0.005e-3) << r.tip_radius_m << " " << r.E_Pa;
    EXPECT_NEAR(c.approach_m, r.delta_m, 0.0005e-3) << r.tip_radius_m << " " << r.E_Pa;
    EXPECT_NEAR(c.peak_pressure_Pa, r.p0_Pa, 0.1e3) << r.tip_radius_m << " " << r.E_Pa;
  }
}

TEST(Hertz, PressureIntegratesToTheLoadAndRadiiCombine) {
  EXPECT_NEAR(effective_radius_m(kRoundTip_m, kBall_m), 1.0 / (1.0 / 0.025 + 1.0 / 0.023), 1e-15);
  EXPECT_EQ(effective_radius_m(kInf, kBall_m), kBall_m);
  EXPECT_EQ(effective_radius_m(kInf, kInf), kInf);
  EXPECT_NEAR(effective_radius_m(0.03, -0.05), 0.075, 1e-12);  // convex in a concave seat
  const HertzContact c = hertz_sphere(kForce_N, kBall_m, 1.0e6 / 0.75);
  double F = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * c.radius_m / n;
    F += hertz_sphere_pressure_Pa(c, r) * 2.0 * kPi * r * c.radius_m / n;
  }
  EXPECT_NEAR(F, kForce_N, 1e-6);
  EXPECT_EQ(hertz_sphere_pressure_Pa(c, 1.01 * c.radius_m), 0.0);
  // line contact [K]: ∫ p₀ sqrt(1 − x²/a²) dx = π a p₀ / 2 = F′
  const HertzLineContact l = hertz_cylinder(100.0, 0.01, 1e6);
  EXPECT_NEAR(0.5 * kPi * l.half_width_m * l.peak_pressure_Pa, 100.0, 1e-9);
}

TEST(Winkler, ClosedFormsAreConsistent) {
  const double k = 1.5e9, R = kBall_m;
  const double delta = winkler_sphere_approach_m(k, R, kForce_N);
  EXPECT_NEAR(winkler_sphere_force_N(k, R, delta), kForce_N, 1e-15);
  const double a = winkler_sphere_radius_m(R, delta);
  EXPECT_NEAR(winkler_sphere_pressure_Pa(k, R, delta, a), 0.0, 1e-6);
  // ∫ k (δ − r²/2R) 2πr dr over [0, a] = π k R δ²
  double F = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * a / n;
    F += winkler_sphere_pressure_Pa(k, R, delta, r) * 2.0 * kPi * r * a / n;
  }
  EXPECT_NEAR(F, kForce_N, 1e-7);
  // the documented default: the Winkler radius is the §4.2 Hertz radius for the flat tip (1 MPa)
  EXPECT_NEAR(a, 1.57e-3, 0.02e-3);
  EXPECT_NEAR(winkler_stiffness_Pa_m(1e6, 0.3, 1e-3), 1e6 * 0.7 / (1.3 * 0.4) / 1e-3, 1e-3);
}

ArrayConfig fine_config(int subsamples) {
  ArrayConfig c;
  c.subsamples = subsamples;
  c.noise_Pa = 0.0;
  return c;
}

// Paraboloid gap of a sphere of radius R centred over (u0, v0), with an arbitrary datum.
struct ParaboloidGap {
  const ArrayModel* model;
  double R_m, u0_m, v0_m, datum_m;
  double operator()(int iu, int iv) const {
    const double du = model->grid_u_m(iu) - u0_m, dv = model->grid_v_m(iv) - v0_m;
    return datum_m + (du * du + dv * dv) / (2.0 * R_m);
  }
};

TEST(Winkler, ArrayModelSolvesTheSphereOracle) {
  for (int n : {4, 8, 16}) {
    ArrayModel model(fine_config(n));
    const double datum = -3e-4;  // the gap at the sphere's apex (a corner of four cells)
    const ParaboloidGap gap{&model, kBall_m, 0.0, 0.0, datum};
    const GridPoint seed = model.nearest_cell(0.0, 0.0);
    const ContactSolution s = model.solve(gap, kForce_N, &seed, 1);
    ASSERT_EQ(s.status, ContactSolution::Status::ok);
    EXPECT_NEAR(s.force_N, kForce_N, 1e-12 * kForce_N);
    const double k = model.config().winkler_stiffness_Pa_m;
    const double delta = winkler_sphere_approach_m(k, kBall_m, kForce_N);
    const double h = model.grid_spacing_m();
    // the sub-grid sum is a midpoint rule of the exact integral (1 % at 4 cells per pitch)
    const double approach = s.approach_m - datum;
    EXPECT_NEAR(approach, delta, 0.01 * delta) << "subsamples " << n;
    if (n >= 8) {
      EXPECT_NEAR(approach, delta, 0.003 * delta) << "subsamples " << n;
    }
    // the deepest cells sit h/2 off the apex in u and in v
    EXPECT_NEAR(s.indentation_m, approach - h * h / (4.0 * kBall_m), 1e-15);
    // the loaded cells fill the disc r < a = sqrt(2Rδ) (to within a cell), with p = k(δ − r²/2R)
    const double a = winkler_sphere_radius_m(kBall_m, approach);
    double r_max = 0.0;
    for (int i = 0; i < model.num_loaded_cells(); ++i) {
      const GridPoint p = model.loaded_cell(i);
      const double r = std::hypot(model.grid_u_m(p.iu), model.grid_v_m(p.iv));
      r_max = std::max(r_max, r);
      EXPECT_NEAR(model.loaded_pressure_Pa(i), winkler_sphere_pressure_Pa(k, kBall_m, approach, r), 1e-6 * k * delta);
    }
    EXPECT_LE(r_max, a);
    EXPECT_GT(r_max, a - 1.5 * h);
  }
}

TEST(Winkler, ArrayModelSolvesTheCylinderOracle) {
  // A cylinder of radius R along u, loaded over a length L of the pad: g = v²/2R for |u| < L/2.
  ArrayModel model(fine_config(16));
  const double L = 0.008, R = 0.01;
  auto gap = [&](int iu, int iv) {
    const double u = model.grid_u_m(iu), v = model.grid_v_m(iv);
    return std::abs(u) < 0.5 * L ? v * v / (2.0 * R) : kInf;
  };
  const GridPoint seed = model.nearest_cell(0.0, 0.0);
  const ContactSolution s = model.solve(gap, kForce_N, &seed, 1);
  ASSERT_EQ(s.status, ContactSolution::Status::ok);
  // the number of loaded columns times h is the loaded length
  int columns = 0;
  for (int iu = 0; iu < model.grid_cols(); ++iu) columns += std::abs(model.grid_u_m(iu)) < 0.5 * L ? 1 : 0;
  const double length = columns * model.grid_spacing_m();
  const double k = model.config().winkler_stiffness_Pa_m;
  const double expected = winkler_cylinder_force_per_length_N_m(k, R, s.approach_m) * length;
  EXPECT_NEAR(expected, kForce_N, 0.005 * kForce_N);
}

}  // namespace
}  // namespace haptex::tactile
