// Benchmarks of the sensor models (haptex/tactile_model.hpp) and of the built sensor plugins.
//
//   ./bench_sensors --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
//
// and read the _median rows. Budget (the "Sensing" issue): two 8×8 arrays plus the force sensors
// at 1 kHz should cost at most 25 % of a ~14 µs physics step, i.e. ≲ 1.7 µs per array per tick.
//  - BM_TactileImage/<subsamples>: one image of a 23 mm ball on the flat pad (0.3 N), the way the
//    plugin makes it: rays from the pad, sphere tracing on the signed distance through a C
//    function pointer (as the host's haptex_shape_query), Winkler solve, skin + elements, noise
//    (64 draws from the host's haptex::Rng), quantisation, centroid and shape. Counters: gap
//    evaluations and loaded cells per image.
//  - BM_TactileImageRidge: the same on the ridge ball's exact distance field (ObjectDistanceField),
//    the pad straddling the ridge's edge.
//  - BM_TactilePluginStep / BM_FingertipForcePluginStep: one host step of the plugins (both
//    fingers: two arrays, two force sensors), loaded with dlopen from HAPTEX_PLUGIN_DIR; the
//    tactile one with the exact ray query the host provides, and (…Marching) without it.
// Measured (CPU time, medians of 9, 2-core VM shared with other builds, load ≈ 3–5), defaults:
//   BM_TactileImage/3 2.7 µs (noise-free 1.9 µs; the 64 host normal() draws are ~0.8 µs),
//   /2 2.0 µs, /4 3.6 µs, /8 10 µs; BM_TactileImageRidge/3 4.1 µs;
//   BM_TactilePluginStep 5.4 µs (two arrays); BM_FingertipForcePluginStep 0.18 µs.
// valgrind instruction counts per image (load independent): /3 31 k, /4 43 k, /2 22 k.
// After the render/measure/estimate changes of the "Sensing" issue (padded two-lane render rows,
// the 64 draws taken before the arithmetic, branch-free compression sums, lazily computed pad
// rays, one-pass estimates; images bit-identical): the same image in one process alternating
// batches with the previous header, load ≈ 4–6 on the 2-core VM: ball 0.91–0.95×, ridge
// 0.92–0.93×, noise-free 0.93–0.96× of the previous time (e.g. 5.56 -> 5.05 µs at that load;
// 2.6–2.7 µs unloaded for /3). The 64 host normal() draws (~0.65–1.0 µs alone, ~1.5 µs inside
// the image at load) and ~118 dependent signed-distance calls of the ~44 ray marches dominate;
// ≤ 1.7 µs per array needs a cheaper normal generator in the host (core/rng) or fewer rays.
// (valgrind counts memset's rep-stosb per byte: the instruction count went up by ~1 k while the
// time went down.)
// Session 7 (ziggurat normals taken in one normal_fill call, the host's exact ray query):
// BM_TactilePluginStep 2.30 µs for both arrays (…Marching, without the query, 3.60 µs; before the
// ziggurat 4.63 µs), BM_TactileImage/3 2.07 µs (its per-draw normal() and marching as before).
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <haptex/plugin_abi.h>
#include <haptex/tactile_model.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/rng.h"
#include "objects/objects.h"

namespace {

namespace tac = haptex::tactile;

constexpr double kBall_m = 0.023;
constexpr double kForce_N = 0.3;

struct Ball {
  double radius_m = kBall_m;
  static double sdf(void* c, double x, double y, double z) {
    return std::sqrt(x * x + y * y + z * z) - static_cast<Ball*>(c)->radius_m;
  }
  // the exact ray query (haptex_shape_query::ray_gap_m), as the host's ObjectDistanceField gives it
  static double ray_gap(void* c, double x, double y, double z, double nx, double ny, double max_gap_m) {
    const double R = static_cast<Ball*>(c)->radius_m;
    const double b = x * nx + y * ny, q = x * x + y * y + z * z - R * R, disc = b * b - q;
    if (q > 0.0) {
      if (!(disc > 0.0) || -b - std::sqrt(disc) < 0.0) return tac::kInf;
      const double t = -b - std::sqrt(disc);
      return t > max_gap_m ? tac::kInf : t;
    }
    return -b - std::sqrt(disc);
  }
};

struct Field {
  const haptex::ObjectDistanceField* field;
  static double sdf(void* c, double x, double y, double z) {
    return static_cast<Field*>(c)->field->signed_distance_m(x, y, z);
  }
};

// One image per iteration: the plugin's per-fingertip work.
void run_images(benchmark::State& state, const tac::ArrayConfig& config, haptex_shape_query q, tac::Pose2d X_OT,
                double seed_u_m) {
  tac::ArrayModel model(config);
  tac::PadRays rays(model.grid_u(), model.grid_v());
  rays.set_shape(false, 0.0, 0.01, 0.008);
  haptex::Rng rng(42);  // the host's trial stream (xoshiro256**, Marsaglia polar normals)
  haptex_rng stream = rng.c_handle();
  std::vector<double> truth(64), measured(64);
  tac::ContactSolution s;
  double sink = 0.0;
  for (auto _ : state) {
    rays.set_pose(X_OT);
    auto sdf = [&q](double x, double y, double z) { return q.signed_distance_m(q.context, x, y, z); };
    auto gap = [&](int iu, int iv, double cutoff_m) { return rays.gap_m(sdf, iu, iv, 0.01, cutoff_m); };
    const tac::GridPoint seed = model.nearest_cell(seed_u_m, 0.0);
    s = model.solve(gap, kForce_N, &seed, 1);
    model.render(truth.data());
    model.measure(truth.data(), measured.data(), [&stream] { return stream.normal(stream.context); });
    const tac::Centroid c = model.centroid(measured.data());
    const tac::ImageShape sh = model.shape(measured.data());
    sink += c.u_m + sh.peak_fraction + model.image_force_N(measured.data());
    benchmark::DoNotOptimize(sink);
  }
  state.counters["gap_evaluations"] = s.evaluated_cells;
  state.counters["loaded_cells"] = s.loaded_cells;
}

void BM_TactileImage(benchmark::State& state) {
  tac::ArrayConfig c;
  c.subsamples = static_cast<int>(state.range(0));
  c.noise_Pa = 200.0;
  Ball ball;
  // the pad 0.3 mm into the ball's left side, facing +x, contact 0.4 mm off the pad centre
  const tac::Pose2d X_OT{-kBall_m + 3e-4, -0.4e-3, 0.0};
  run_images(state, c, haptex_shape_query{&ball, &Ball::sdf, nullptr}, X_OT, 0.4e-3);
}
BENCHMARK(BM_TactileImage)->Arg(2)->Arg(3)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_TactileImageNoiseFree(benchmark::State& state) {
  tac::ArrayConfig c;
  c.subsamples = static_cast<int>(state.range(0));
  c.noise_Pa = 0.0;
  Ball ball;
  const tac::Pose2d X_OT{-kBall_m + 3e-4, -0.4e-3, 0.0};
  run_images(state, c, haptex_shape_query{&ball, &Ball::sdf, nullptr}, X_OT, 0.4e-3);
}
BENCHMARK(BM_TactileImageNoiseFree)->Arg(3)->Unit(benchmark::kMicrosecond);

void BM_TactileImageRidge(benchmark::State& state) {
  haptex::ObjectConfig o;
  o.shape = haptex::ObjectShape::sphere;
  o.radius_m = kBall_m;
  haptex::SurfaceFeatureConfig f;
  f.angle_deg = 180.0;  // ridge on the ball's left side, facing the pad
  o.features.push_back(f);
  const haptex::ObjectGeometry g = haptex::build_object_geometry(o);
  const haptex::ObjectDistanceField field(g);
  Field ctx{&field};
  tac::ArrayConfig c;
  c.subsamples = static_cast<int>(state.range(0));
  c.noise_Pa = 200.0;
  // the pad flat on the ridge top (x = −R − H), shifted so that the ridge's edge is under it
  const tac::Pose2d X_OT{-kBall_m - 0.003 + 1e-4, -1.5e-3, 0.0};
  run_images(state, c, haptex_shape_query{&ctx, &Field::sdf, nullptr}, X_OT, 0.0);
}
BENCHMARK(BM_TactileImageRidge)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------- plugins through dlopen

// Both pads pressed on the ball (left flat, right round 25 mm), one contact each.
haptex_world_view scene() {
  haptex_world_view v{};
  v.struct_size = sizeof v;
  v.time_step_s = 1e-3;
  v.X_WO = {0.0, 0.06, 0.0};
  const double pen = 3e-4;
  v.fingers[0].tip_shape = HAPTEX_TIP_FLAT;
  v.fingers[0].tip_half_width_m = 0.01;
  v.fingers[0].X_WT = {-kBall_m + pen, 0.06, 0.0};
  v.fingers[1].tip_shape = HAPTEX_TIP_ROUND;
  v.fingers[1].tip_radius_m = 0.025;
  v.fingers[1].tip_half_width_m = 0.01;
  v.fingers[1].X_WT = {kBall_m - pen, 0.06, 3.14159265358979323846};
  for (int f = 0; f < 2; ++f) {
    haptex_contact& c = v.contacts[v.num_contacts++];
    c.body_a = {HAPTEX_BODY_OBJECT, -1, -1, 0};
    c.body_b = {HAPTEX_BODY_FINGER_LINK, f, 2, 0};
    c.p_W_on_b = {v.fingers[f].X_WT.x_m, 0.06};
    c.p_W_on_a = c.p_W_on_b;
    c.n_W = {f == 0 ? 1.0 : -1.0, 0.0};
    c.normal_force_N = kForce_N;
    c.tangential_force_N = 0.05;
  }
  return v;
}

void run_plugin(benchmark::State& state, const char* file, const char* name, bool ray_query = true) {
  const std::string path = std::string(HAPTEX_PLUGIN_DIR) + "/" + file;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    state.SkipWithError(dlerror());
    return;
  }
  auto entry = reinterpret_cast<haptex_plugin_entry_fn>(dlsym(handle, HAPTEX_PLUGIN_ENTRY_SYMBOL));
  const haptex_plugin_library* lib = entry ? entry() : nullptr;
  const haptex_plugin_descriptor* d = nullptr;
  for (uint32_t i = 0; lib && i < lib->num_descriptors; ++i)
    if (std::strcmp(lib->descriptors[i]->name, name) == 0) d = lib->descriptors[i];
  if (!d) {
    state.SkipWithError("plugin not found");
    dlclose(handle);
    return;
  }
  std::vector<haptex_param_value> values;
  for (uint32_t i = 0; i < d->num_params; ++i)
    values.push_back({d->params[i].name, d->params[i].default_number, d->params[i].default_string});
  haptex_error error{};
  void* instance = d->create(values.data(), static_cast<uint32_t>(values.size()), &error);
  if (!instance) {
    state.SkipWithError(error.message);
    dlclose(handle);
    return;
  }
  haptex_world_view view = scene();
  Ball ball;
  haptex::Rng rng(7);
  const haptex_sensor_input in{&view, rng.c_handle(),
                               haptex_shape_query{&ball, &Ball::sdf, ray_query ? &Ball::ray_gap : nullptr}};
  d->reset(instance, &view, &error);
  auto* out = new haptex_sensor_output{};
  for (auto _ : state) {
    if (d->step(instance, &in, out, &error) != HAPTEX_OK) {
      state.SkipWithError(error.message);
      break;
    }
    benchmark::DoNotOptimize(out->tactile[0].centroid_u_m);
  }
  delete out;
  d->destroy(instance);
  dlclose(handle);
}

void BM_TactilePluginStep(benchmark::State& state) {
  run_plugin(state, "tactile_array.so", "haptex.sensor.tactile_array");
}
BENCHMARK(BM_TactilePluginStep)->Unit(benchmark::kMicrosecond);

// the same without the host's exact ray query: the plugin marches on the signed distance
void BM_TactilePluginStepMarching(benchmark::State& state) {
  run_plugin(state, "tactile_array.so", "haptex.sensor.tactile_array", false);
}
BENCHMARK(BM_TactilePluginStepMarching)->Unit(benchmark::kMicrosecond);

void BM_FingertipForcePluginStep(benchmark::State& state) {
  run_plugin(state, "fingertip_force.so", "haptex.sensor.fingertip_force");
}
BENCHMARK(BM_FingertipForcePluginStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
