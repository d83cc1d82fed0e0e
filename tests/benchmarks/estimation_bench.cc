// Benchmarks of the curvature estimators (engine/src/estimation).
//
//   ./bench_estimation --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
//
// and read the _median rows. BM_ArcFit50 is the reference case of SCIENCE / the Ceres notes
// (one arc fit of 50 points, Problem construction included): ~40–110 µs expected on the 2-core
// VMs. Inputs are built once outside the timed loop, from a fixed seed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

constexpr double kR = 0.023;

// n points over `arc_rad` of the 23 mm ball, isotropic noise sigma, outward normals with 1° noise.
void make_arc(int n, double arc_rad, double sigma, std::vector<Vec2>& pts,
              std::vector<Vec2>& normals) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  pts.clear();
  normals.clear();
  for (int i = 0; i < n; ++i) {
    const double a = -0.5 * arc_rad + arc_rad * i / (n - 1);
    pts.push_back({kR * std::cos(a) + sigma * noise(rng), kR * std::sin(a) + sigma * noise(rng)});
    const double an = a + 0.017453292519943295 * noise(rng);
    normals.push_back({std::cos(an), std::sin(an)});
  }
}

// 50 points on a 90° arc with 0.5 mm noise (the Ceres-notes setup), positions only.
void BM_ArcFit50(benchmark::State& state) {
  std::vector<Vec2> pts, normals;
  make_arc(50, 0.5 * kPi, 0.5e-3, pts, normals);
  ArcFitOptions o;
  o.position_sigma_m = 0.5e-3;
  int iterations = 0;
  for (auto _ : state) {
    const ArcFit fit = fit_arc(pts, o);
    benchmark::DoNotOptimize(fit.curvature_1_m.value);
    iterations = fit.summary.iterations;
    if (!fit.summary.usable) state.SkipWithError(fit.summary.message.c_str());
  }
  state.counters["lm_iterations"] = iterations;
}
BENCHMARK(BM_ArcFit50)->Unit(benchmark::kMicrosecond);

// The same without the robust loss: the exact setup of the Ceres notes (§4), whose 64–110 µs
// for a 90° arc were measured with a plain least-squares fit. The Huber loss above converges
// linearly (IRLS-like), so it takes a few more iterations.
void BM_ArcFit50PlainLeastSquares(benchmark::State& state) {
  std::vector<Vec2> pts, normals;
  make_arc(50, 0.5 * kPi, 0.5e-3, pts, normals);
  ArcFitOptions o;
  o.position_sigma_m = 0.5e-3;
  o.loss.kind = LossKind::none;
  int iterations = 0;
  for (auto _ : state) {
    const ArcFit fit = fit_arc(pts, o);
    benchmark::DoNotOptimize(fit.curvature_1_m.value);
    iterations = fit.summary.iterations;
  }
  state.counters["lm_iterations"] = iterations;
}
BENCHMARK(BM_ArcFit50PlainLeastSquares)->Unit(benchmark::kMicrosecond);

// The same with the 50 normals as extra residuals.
void BM_ArcFit50WithNormals(benchmark::State& state) {
  std::vector<Vec2> pts, normals;
  make_arc(50, 0.5 * kPi, 0.5e-3, pts, normals);
  ArcFitOptions o;
  o.position_sigma_m = 0.5e-3;
  int iterations = 0;
  for (auto _ : state) {
    const ArcFit fit = fit_arc(pts, normals, o);
    benchmark::DoNotOptimize(fit.curvature_1_m.value);
    iterations = fit.summary.iterations;
    if (!fit.summary.usable) state.SkipWithError(fit.summary.message.c_str());
  }
  state.counters["lm_iterations"] = iterations;
}
BENCHMARK(BM_ArcFit50WithNormals)->Unit(benchmark::kMicrosecond);

// Rolling fit of 50 steps: closed form and the robust Ceres solve.
std::vector<RollingStep> rolling_steps() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::vector<RollingStep> steps;
  const double kf = 40.0, ko = 1.0 / kR;
  for (int k = 0; k < 50; ++k) {
    const double dphi = 0.02;
    steps.push_back({dphi + noise(rng), dphi / (kf + ko), dphi / (kf + ko), kf, kNaN});
  }
  return steps;
}

void BM_RollingClosedForm50(benchmark::State& state) {
  const std::vector<RollingStep> steps = rolling_steps();
  for (auto _ : state) benchmark::DoNotOptimize(fit_rolling_closed_form(steps).curvature_1_m.value);
}
BENCHMARK(BM_RollingClosedForm50)->Unit(benchmark::kMicrosecond);

void BM_RollingCeres50(benchmark::State& state) {
  const std::vector<RollingStep> steps = rolling_steps();
  for (auto _ : state) benchmark::DoNotOptimize(fit_rolling(steps).curvature_1_m.value);
}
BENCHMARK(BM_RollingCeres50)->Unit(benchmark::kMicrosecond);

// Profile fit over 40 mm of the ball: 41 samples with normals, 41 nodes at 1 mm.
void BM_ProfileFit40mm(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<ProfileSample> samples;
  for (int i = 0; i <= 40; ++i) {
    const double s = 1e-3 * i;
    const double a = -0.5 * kPi + s / kR;
    ProfileSample ps;
    ps.arc_length_m = s;
    ps.p_O = {kR * std::cos(a) + 0.2e-3 * noise(rng), kR * std::sin(a) + 0.2e-3 * noise(rng)};
    const double an = a + 0.017453292519943295 * noise(rng);
    ps.normal_O = {std::cos(an), std::sin(an)};
    samples.push_back(ps);
  }
  ProfileFitOptions o;
  o.position_sigma_m = 0.2e-3;
  for (auto _ : state) {
    const ProfileFit fit = fit_curvature_profile(samples, o);
    benchmark::DoNotOptimize(fit.curvature_1_m.data());
    if (!fit.summary.usable) state.SkipWithError(fit.summary.message.c_str());
  }
}
BENCHMARK(BM_ProfileFit40mm)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace haptex::estimation

BENCHMARK_MAIN();
