// ArrayModel images against SCIENCE.md §4.5/§4.7 [D]: force conservation (Σ image·A_e = F_n) and
// symmetry for a centred contact, sub-0.1 mm centroids before noise, the centroid-bias table for
// the 8-element line (box elements of full pitch, Flamant kernel), the contact search against a
// brute-force solve, and the measurement chain (gain, noise, saturation, quantisation).
#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace haptex::tactile {
namespace {

constexpr double kBall_m = 0.023;
constexpr double kForce_N = 0.3;

ArrayConfig noise_free(int subsamples = 4, double depth_m = 0.001) {
  ArrayConfig c;
  c.subsamples = subsamples;
  c.skin_depth_m = depth_m;
  c.noise_Pa = 0.0;
  return c;
}

struct ParaboloidGap {
  const ArrayModel* model;
  double R_m, u0_m, v0_m, datum_m;
  double operator()(int iu, int iv) const {
    const double du = model->grid_u_m(iu) - u0_m, dv = model->grid_v_m(iv) - v0_m;
    return datum_m + (du * du + dv * dv) / (2.0 * R_m);
  }
};

std::vector<double> sphere_image(ArrayModel& model, double u0, double v0, double force_N = kForce_N) {
  const ParaboloidGap gap{&model, kBall_m, u0, v0, -2e-4};
  const GridPoint seed = model.nearest_cell(u0, v0);
  const ContactSolution s = model.solve(gap, force_N, &seed, 1);
  EXPECT_EQ(s.status, ContactSolution::Status::ok);
  std::vector<double> image(static_cast<size_t>(model.elements()));
  model.render(image.data());
  return image;
}

TEST(ArrayImage, CentredContactConservesForceForSkinDepthsUpToThePitch) {
  for (int n : {2, 4, 8}) {
    for (double d : {0.25e-3, 0.5e-3, 1e-3, 2e-3}) {
      ArrayModel model(noise_free(n, d));
      const std::vector<double> image = sphere_image(model, 0.0, 0.0);
      double sum = 0.0;
      for (double p : image) sum += p * model.element_area_m2();
      EXPECT_NEAR(sum, kForce_N, 0.01 * kForce_N) << "subsamples " << n << " d " << d;
      EXPECT_NEAR(model.image_force_N(image.data()), sum, 1e-15);
      if (d <= 1e-3) {
        // the whole kernel reach stays on the array: conservation is exact
        EXPECT_NEAR(sum, kForce_N, 1e-10) << "subsamples " << n << " d " << d;
      }
    }
  }
}

TEST(ArrayImage, CentredContactGivesASymmetricImageWithCentroidZero) {
  ArrayModel model(noise_free(8));
  const std::vector<double> img = sphere_image(model, 0.0, 0.0);
  const int n = model.rows();
  double peak = 0.0;
  for (double p : img) peak = std::max(peak, p);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double p = img[static_cast<size_t>(r * n + c)];
      EXPECT_NEAR(p, img[static_cast<size_t>((n - 1 - r) * n + c)], 1e-12 * peak);
      EXPECT_NEAR(p, img[static_cast<size_t>(r * n + (n - 1 - c))], 1e-12 * peak);
      EXPECT_NEAR(p, img[static_cast<size_t>(c * n + r)], 1e-12 * peak);
    }
  }
  const Centroid c = model.centroid(img.data());
  EXPECT_NEAR(c.u_m, 0.0, 1e-15);
  EXPECT_NEAR(c.v_m, 0.0, 1e-15);
  const Centroid p = model.peak_fit(img.data());
  EXPECT_NEAR(p.u_m, 0.0, 1e-15);
  // the four central elements carry the peak
  EXPECT_NEAR(img[static_cast<size_t>(3 * n + 3)], peak, 1e-12 * peak);
}

TEST(ArrayImage, OffCentreSphereContactsLocaliseToBetterThanATenthOfAMillimetre) {
  // SCIENCE §4.5: p = 2 mm, d ≈ 1 mm, a centred contact localises to ≲ 0.1 mm before noise.
  for (int n : {3, 4, 8}) {
    ArrayModel model(noise_free(n));
    double worst = 0.0;
    for (double u0 = -2e-3; u0 <= 2.0001e-3; u0 += 0.05e-3) {
      for (double v0 : {0.0, 0.37e-3}) {
        const std::vector<double> img = sphere_image(model, u0, v0);
        const Centroid c = model.centroid(img.data());
        worst = std::max({worst, std::abs(c.u_m - u0), std::abs(c.v_m - v0)});
      }
    }
    EXPECT_LT(worst, 0.06e-3) << "subsamples " << n;
    std::printf("[ centroid ] subsamples %d: worst noise-free error over |u0| <= 2 mm: %.1f um\n", n, worst * 1e6);
  }
}

// The search starts from the last solve's indentation (scaled to the new force). That must change
// only the work: along a sliding, loading and unloading contact, a jump to another shape and a
// lost contact, every warm solve gives what a model with no history gives, to round-off; and a
// contact that stays put needs fewer gap evaluations than from cold.
TEST(ArrayImage, WarmStartFromTheLastSolveChangesOnlyTheWork) {
  ArrayModel warm(noise_free(3));
  struct Step {
    double u0_m, force_N, R_m;
  };
  const Step steps[] = {{0.0, 0.3, kBall_m},    {0.0, 0.3, kBall_m},   {0.2e-3, 0.35, kBall_m},
                        {0.5e-3, 0.6, kBall_m}, {0.6e-3, 0.05, kBall_m}, {0.6e-3, 0.0, kBall_m},
                        {-1e-3, 0.3, kBall_m},  {-1e-3, 0.3, 0.004},    {-1e-3, 0.3, 0.2}};
  for (const Step& st : steps) {
    SCOPED_TRACE("u0 " + std::to_string(st.u0_m) + " F " + std::to_string(st.force_N) + " R " + std::to_string(st.R_m));
    ArrayModel cold(noise_free(3));
    const ParaboloidGap gap_warm{&warm, st.R_m, st.u0_m, 0.0, -2e-4};
    const ParaboloidGap gap_cold{&cold, st.R_m, st.u0_m, 0.0, -2e-4};
    const GridPoint seed = warm.nearest_cell(st.u0_m, 0.0);
    const ContactSolution a = warm.solve(gap_warm, st.force_N, &seed, 1);
    const ContactSolution b = cold.solve(gap_cold, st.force_N, &seed, 1);
    ASSERT_EQ(a.status, b.status);
    if (b.status != ContactSolution::Status::ok) continue;
    EXPECT_NEAR(a.approach_m, b.approach_m, 1e-12 * std::abs(b.approach_m) + 1e-18);
    EXPECT_EQ(a.loaded_cells, b.loaded_cells);
    EXPECT_NEAR(a.force_N, st.force_N, 1e-12);
    std::vector<double> ia(64), ib(64);
    warm.render(ia.data());
    cold.render(ib.data());
    for (int i = 0; i < 64; ++i) EXPECT_NEAR(ia[static_cast<size_t>(i)], ib[static_cast<size_t>(i)], 1e-6);
  }
  // the same contact again: the search need not grow past the loaded cells' neighbours
  ArrayModel cold(noise_free(3));
  const ParaboloidGap gap_warm{&warm, kBall_m, 0.3e-3, 0.0, -2e-4};
  const ParaboloidGap gap_cold{&cold, kBall_m, 0.3e-3, 0.0, -2e-4};
  const GridPoint seed = warm.nearest_cell(0.3e-3, 0.0);
  warm.solve(gap_warm, kForce_N, &seed, 1);
  const ContactSolution again = warm.solve(gap_warm, kForce_N, &seed, 1);
  const ContactSolution first = cold.solve(gap_cold, kForce_N, &seed, 1);
  EXPECT_LT(again.evaluated_cells, 0.8 * first.evaluated_cells)
      << again.evaluated_cells << " warm vs " << first.evaluated_cells << " cold";
}

TEST(ArrayImage, SearchFromSeedsMatchesTheBruteForceSolve) {
  ArrayModel model(noise_free(4));
  ArrayModel reference(noise_free(4));
  // one sphere, and a ridge-like pair of patches (two parallel bars 4 mm apart, one seed each)
  auto two_bars = [&](const ArrayModel& m) {
    return [&m](int iu, int iv) {
      const double u = m.grid_u_m(iu), v = m.grid_v_m(iv);
      const double a = std::abs(u - 2e-3), b = std::abs(u + 2e-3);
      return std::min(a, b) * 0.05 + 10.0 * v * v - 1e-4;  // joined only beyond 100 um
    };
  };
  const ParaboloidGap sphere{&model, kBall_m, 0.6e-3, -1.1e-3, -3e-4};
  const ParaboloidGap sphere_ref{&reference, kBall_m, 0.6e-3, -1.1e-3, -3e-4};
  const GridPoint seed = model.nearest_cell(0.0, 0.0);  // not at the minimum: descends to it
  const ContactSolution a = model.solve(sphere, kForce_N, &seed, 1);
  const ContactSolution b = reference.solve_everywhere(sphere_ref, kForce_N);
  EXPECT_NEAR(a.approach_m, b.approach_m, 1e-15);
  EXPECT_EQ(a.loaded_cells, b.loaded_cells);
  EXPECT_LT(a.evaluated_cells, b.evaluated_cells / 5);
  std::vector<double> ia(64), ib(64);
  model.render(ia.data());
  reference.render(ib.data());
  for (int i = 0; i < 64; ++i) EXPECT_NEAR(ia[static_cast<size_t>(i)], ib[static_cast<size_t>(i)], 1e-9);

  const GridPoint seeds[2] = {model.nearest_cell(2e-3, 0.0), model.nearest_cell(-2e-3, 0.0)};
  const ContactSolution c = model.solve(two_bars(model), kForce_N, seeds, 2);
  const ContactSolution d = reference.solve_everywhere(two_bars(reference), kForce_N);
  EXPECT_NEAR(c.approach_m, d.approach_m, 1e-15);
  EXPECT_EQ(c.loaded_cells, d.loaded_cells);
  // with one seed the other patch is not found (documented): all the force goes to one bar
  const ContactSolution e = model.solve(two_bars(model), kForce_N, seeds, 1);
  EXPECT_GT(e.approach_m, d.approach_m);
  EXPECT_LT(e.indentation_m, 1e-4);
  for (int i = 0; i < model.num_loaded_cells(); ++i) EXPECT_GT(model.grid_u_m(model.loaded_cell(i).iu), 0.0);
}

TEST(ArrayImage, NoSurfaceOrNoLoadGivesAZeroImage) {
  ArrayModel model(noise_free(4));
  auto nothing = [](int, int) { return kInf; };
  const GridPoint seed{10, 10};
  EXPECT_EQ(model.solve(nothing, kForce_N, &seed, 1).status, ContactSolution::Status::no_surface);
  std::vector<double> img(64, 1.0);
  model.render(img.data());
  for (double p : img) EXPECT_EQ(p, 0.0);
  const ParaboloidGap gap{&model, kBall_m, 0.0, 0.0, 0.0};
  EXPECT_EQ(model.solve(gap, 0.0, &seed, 1).status, ContactSolution::Status::no_load);
  const Centroid c = model.centroid(img.data());
  EXPECT_TRUE(std::isnan(c.u_m));
}

TEST(ArrayImage, QuantisationSaturationAndGain) {
  ArrayConfig c = noise_free(4);
  c.saturation_Pa = 1000.0;
  c.bits = 4;  // LSB = 1000 / 8 = 125 Pa, codes −8..7
  c.gain = 2.0;
  ArrayModel model(c);
  EXPECT_DOUBLE_EQ(model.lsb_Pa(), 125.0);
  std::vector<double> in(64, 0.0), out(64, -1.0);
  in[0] = 10.0;     // 20 Pa after gain -> 0
  in[1] = 40.0;     // 80 Pa -> 125
  in[2] = 300.0;    // 600 Pa -> 625
  in[3] = 1e6;      // saturates at the top code 875
  in[4] = -1e6;     // and at the bottom code −1000
  in[5] = 0.5 * 187.5;  // 187.5 Pa = 1.5 codes: ties to even -> 250
  in[6] = 0.5 * 312.5;  // 2.5 codes -> 250 as well
  auto never = []() -> double {
    ADD_FAILURE() << "normal() drawn without noise";
    return 0.0;
  };
  model.measure(in.data(), out.data(), never);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 125.0);
  EXPECT_EQ(out[2], 625.0);
  EXPECT_EQ(out[3], 875.0);
  EXPECT_EQ(out[4], -1000.0);
  EXPECT_EQ(out[5], 250.0);
  EXPECT_EQ(out[6], 250.0);
  for (int i = 7; i < 64; ++i) EXPECT_EQ(out[static_cast<size_t>(i)], 0.0);
  for (double v : out) EXPECT_EQ(std::fmod(v, 125.0), 0.0);
  // the force read back divides the gain out
  std::vector<double> flat(64, 250.0);
  EXPECT_NEAR(model.image_force_N(flat.data()), 64 * 125.0 * model.element_area_m2(), 1e-15);
}

TEST(ArrayImage, NoiseIsZeroMeanWithTheRequestedSigmaAndUnbiasedAfterTaring) {
  ArrayConfig c = noise_free(4);
  c.noise_Pa = 200.0;
  ArrayModel model(c);
  std::mt19937_64 rng(1234);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> zero(64, 0.0), out(64);
  double sum = 0.0, sum2 = 0.0, force = 0.0;
  const int frames = 2000;
  for (int f = 0; f < frames; ++f) {
    model.measure(zero.data(), out.data(), [&] { return normal(rng); });
    for (double v : out) {
      sum += v;
      sum2 += v * v;
    }
    force += model.image_force_N(out.data());
  }
  const double count = 64.0 * frames;
  EXPECT_NEAR(sum / count, 0.0, 3.0);  // σ/sqrt(N) = 0.56 Pa
  EXPECT_NEAR(std::sqrt(sum2 / count), std::sqrt(200.0 * 200.0 + model.lsb_Pa() * model.lsb_Pa() / 12.0), 4.0);
  EXPECT_NEAR(force / frames, 0.0, 5e-4);
  // an unloaded noisy image reports no contact
  EXPECT_TRUE(std::isnan(model.centroid(out.data()).u_m));
}

TEST(ArrayImage, PeakFitRecoversAParabola) {
  ArrayModel model(noise_free(4));
  std::vector<double> img(64, 0.0);
  const double u_true = model.element_u_m(4) + 0.3 * model.config().pitch_m;
  for (int c = 3; c <= 5; ++c) {
    const double x = (model.element_u_m(c) - u_true) / model.config().pitch_m;
    img[static_cast<size_t>(2 * 8 + c)] = 1000.0 * (1.0 - 0.2 * x * x);
  }
  const Centroid p = model.peak_fit(img.data());
  EXPECT_NEAR(p.u_m, u_true, 1e-15);
  EXPECT_NEAR(p.v_m, model.element_v_m(2), 1e-15);  // no neighbours along v: the element itself
}

TEST(ArrayImage, ShapeMeasuresSeparateASharpFromABroadLoad) {
  ArrayModel model(noise_free(4));
  std::vector<double> sharp(64, 0.0), broad(64, 100.0);
  sharp[27] = 1000.0;
  const ImageShape s = model.shape(sharp.data());
  EXPECT_DOUBLE_EQ(s.peak_fraction, 1.0);
  EXPECT_NEAR(s.spread_u_m, 0.0, 1e-9);  // sqrt of a rounding-level difference of moments
  const ImageShape b = model.shape(broad.data());
  EXPECT_DOUBLE_EQ(b.peak_fraction, 1.0 / 64.0);
  EXPECT_NEAR(b.spread_u_m, 0.002 * std::sqrt(63.0 / 12.0), 1e-15);  // uniform on 8 points
}

TEST(ArrayImage, ValidateNamesTheViolatedConstraint) {
  ArrayConfig c;
  c.element_fill = 1.5;
  EXPECT_EQ(validate(c), "ArrayConfig::element_fill = 1.5; violated constraint 0 < element_fill <= 1");
  EXPECT_THROW(ArrayModel{c}, std::invalid_argument);
  c = ArrayConfig{};
  c.subsamples = 0;
  EXPECT_NE(validate(c).find("subsamples"), std::string::npos);
  EXPECT_EQ(validate(ArrayConfig{}), "");
}

// ---------------------------------------------------------------- the §4.5 line case

// Centroid (in pitches) of a point load at x0 (pitches) on an 8-element line of box elements of
// full pitch under the Flamant kernel, all elements, no threshold.
double line_centroid(double x0, double d_over_p) {
  double values[8], positions[8];
  for (int i = 0; i < 8; ++i) {
    positions[i] = i - 3.5;
    values[i] = flamant_box_fraction(positions[i] - 0.5 - x0, positions[i] + 0.5 - x0, d_over_p);
  }
  return thresholded_centroid(values, positions, 8, 0.0);
}

TEST(CentroidBias, PointLoadTableWithinTenPercent) {
  // SCIENCE §4.5, max |error|/p over sub-pitch load positions. The table's values are matched by
  // positions within a quarter pitch of the array centre, x0 ∈ [0, p/4]: beyond d/p ≈ 1 the error
  // grows linearly with x0 (edge truncation) and [0, p/2] would double them. The d/p = 1 entry
  // (0.00083) is compared to the table's rounding, ±0.0005.
  const double table[][2] = {{0.05, 0.385}, {0.1, 0.316}, {0.25, 0.174}, {0.5, 0.057}, {0.75, 0.014},
                             {1.0, 0.001},  {1.5, 0.013}, {2.0, 0.027},  {3.0, 0.062}};
  for (const auto& row : table) {
    double worst = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double x0 = 0.25 * k / 1000.0;
      worst = std::max(worst, std::abs(line_centroid(x0, row[0]) - x0));
    }
    EXPECT_NEAR(worst, row[1], std::max(0.1 * row[1], 0.0005)) << "d/p = " << row[0];
  }
  // captured force fractions 0.994, 0.981, 0.960 at d/p = 1, 1.5, 2 (centred load)
  const double captured[][2] = {{1.0, 0.994}, {1.5, 0.981}, {2.0, 0.960}};
  for (const auto& row : captured)
    EXPECT_NEAR(flamant_box_fraction(-4.0, 4.0, row[0]), row[1], 0.0015) << row[0];
}

TEST(CentroidBias, NearTheEdgeTheErrorIsBiasedInward) {
  // d/p = 1: −0.02p at 1p from the centre, −0.06p at 2p, −0.18p at 3p, −0.36p at 3.5p
  const double table[][2] = {{1.0, -0.02}, {2.0, -0.06}, {3.0, -0.18}, {3.5, -0.36}};
  for (const auto& row : table)
    EXPECT_NEAR(line_centroid(row[0], 1.0) - row[0], row[1], 0.1 * std::abs(row[1])) << row[0];
}

TEST(CentroidBias, HertzLoadAtHalfPitchDepth) {
  // a Hertz line load p(x) = p₀ sqrt(1 − x²/a²) at d/p = 0.5: 0.041, 0.010, 0.005 for a/p = 0.25,
  // 0.5, 1.0 (the a/p = 1.5 entry, 0.002, matches positions over half a pitch, not checked)
  const double table[][2] = {{0.25, 0.041}, {0.5, 0.010}, {1.0, 0.005}};
  for (const auto& row : table) {
    const double a = row[0];
    double worst = 0.0;
    for (int k = 0; k <= 50; ++k) {
      const double x0 = 0.25 * k / 50.0;
      double values[8] = {}, positions[8];
      for (int i = 0; i < 8; ++i) positions[i] = i - 3.5;
      const int m = 200;  // Gauss–Chebyshev (2nd kind) nodes carry the sqrt weight exactly
      for (int j = 0; j < m; ++j) {
        const double th = kPi * (j + 0.5) / m, s = -std::cos(th), w = std::sin(th) * std::sin(th);
        for (int i = 0; i < 8; ++i)
          values[i] += w * flamant_box_fraction(positions[i] - 0.5 - x0 - s * a, positions[i] + 0.5 - x0 - s * a, 0.5);
      }
      worst = std::max(worst, std::abs(thresholded_centroid(values, positions, 8, 0.0) - x0));
    }
    EXPECT_NEAR(worst, row[1], 0.1 * row[1]) << "a/p = " << a;
  }
}

}  // namespace
}  // namespace haptex::tactile
