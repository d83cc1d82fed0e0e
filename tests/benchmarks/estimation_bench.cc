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
#include "estimation/object_estimators.h"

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

// One estimator update over the paper ball's exploration as the object model hands it over:
// 40 still segments of 3 mm (13 samples each, flat pad, σ_p 50 µm, σ_ψ 0.2°) around the ball.
// Local profile fits on every path, the features, the circle and the friction fit, uncached (the
// plugins cache finished paths, so a running update costs a fraction of this).
static void BM_EstimatorUpdateBall(benchmark::State& state) {
  using namespace haptex::estimation;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<ContactObservation> obs;
  const double R = 0.023;
  for (int seg = 0; seg < 40; ++seg) {
    const double a0 = seg * 2 * haptex::kPi / 40;
    for (int k = 0; k < 13; ++k) {
      const double a = a0 + k * 0.25e-3 / R;
      ContactObservation o;
      o.time_s = static_cast<double>(obs.size()) * 1e-3;
      o.phase = 2;
      o.segment = seg;
      o.moving = true;
      o.p_O = {R * std::cos(a) + 50e-6 * z(rng), R * std::sin(a) + 50e-6 * z(rng)};
      const double psi = a + 0.2 * haptex::kPi / 180 * z(rng);
      o.n_O = {std::cos(psi), std::sin(psi)};
      o.tip_angle_O_rad = psi + haptex::kPi;
      o.s_m = R * a;
      o.position_sigma_m = 50e-6;
      o.normal_sigma_rad = 0.2 * haptex::kPi / 180;
      obs.push_back(o);
    }
  }
  for (auto _ : state) {
    const std::vector<Path> paths = split_paths(obs);
    const std::vector<CurvaturePoint> k = local_curvature(obs, paths, LocalCurvatureOptions{});
    const std::vector<DetectedFeature> f = detect_features(obs, paths, k, FeatureOptions{});
    CircleOptions co;
    co.arc.max_curvature_sigma_1_m = 1e9;
    const CircleEstimate c = estimate_circle(obs, paths, {}, co);
    benchmark::DoNotOptimize(c.curvature_1_m.value);
    benchmark::DoNotOptimize(f.size());
  }
}
BENCHMARK(BM_EstimatorUpdateBall)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
