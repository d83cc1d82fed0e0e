// The paper's scenes against the raw physics limit, in one run (issue 7). Run it through
// tools/bench (Release build), or directly:
//
//   build-perf/bin/bench_trial [--quick] [google-benchmark flags]
//
// It measures, in one process, with Google Benchmark's repetitions interleaved at random (so load
// from other processes on the machine falls on every item alike):
//   RawBulletStep/{tuned,naive}  Bullet alone stepping the hold scene's world as World builds it
//                                (World::step_bullet_only), replaying the commands the trial's
//                                controller gave, so the same contacts; naive =
//                                WorldOptions::naive().
//   WorldStep                    World::step (raw step + contact bookkeeping + view + checks).
//   Trial/<ticks>/{log,nolog}    whole trials of hold_ball_tactile (two 8×8 tactile arrays, force
//                                sensors, controller, timeseries/tactile/event logs) through
//                                run_trial; the per-tick cost is the difference of two lengths,
//                                (T(N) − T(1)) / (N − 1), which removes set-up and summary.
//   TactileSensor/...            the tactile plugin alone (both fingertips), both sensors, the
//                                force plugin alone, and both with their tactile.npy records
//                                written, on a held-ball view (the same work per sensor in each);
//                                and the dynamic skin sensors alone (haptex.sensor.dynamic).
//   TimeseriesRow                one timeseries.csv row of the hold trial's width.
//   ArcFit50                     one 50-point arc fit (engine/src/estimation).
//   GraspMargin                  one friction margin as the exploration computes it (cold).
//   GraspMarginWarm              the same along a slowly moving grasp, warm-started as the
//                                exploration does (FrictionMarginWarmStart).
//   WorldConstruction            building and destroying the hold world.
//   Exploration/{ridge,ball}     whole paper explorations (ball_ridge.yaml when it exists, else
//                                ball.yaml; and ball.yaml); real-time factor = simulated / wall
//                                time (also from CPU time).
// Then it prints the ratios of the medians, and the peak resident memory of `haptex run` child
// processes (getrusage of the child: the real program, plugin loading and output included).
#include "core/rng.h"
#include "estimation/curvature_fit.h"
#include "grasp/friction_margin.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"
#include "runner/output_files.h"
#include "runner/sensor_set.h"
#include "runner/trial.h"
#include "world/world.h"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

extern char** environ;

namespace haptex {
namespace {

constexpr long kTrialTicks = 2000;     // trial length for the per-tick difference
constexpr long kReplayTicks = 2000;    // raw stepping: the same ticks as the trial
constexpr uint64_t kControllerStream = 1;  // as runner/trial.cc

std::string source_path(const std::string& rel) { return std::string(HAPTEX_SOURCE_DIR) + "/" + rel; }

std::string exploration_experiment() {
  const std::string ridge = source_path("experiments/paper/ball_ridge.yaml");
  return std::filesystem::exists(ridge) ? ridge : source_path("experiments/paper/ball.yaml");
}

struct Setup {
  std::unique_ptr<PluginRegistry> registry;
  ExperimentConfig hold;         // hold_ball_tactile
  ExperimentConfig exploration[2];  // [0] ball_ridge.yaml (else ball.yaml), [1] ball.yaml
  std::vector<haptex_commands> commands[2];  // [0] tuned, [1] WorldOptions::naive()
  haptex_world_view held_view{};              // a view with both pads on the ball
  std::string run_dir;
  bool replay_identical[2] = {false, false};
  WorldStepStats stats[2];
  bool quick = false;
  std::string exploration_status[2];
};

Setup& setup() {
  static Setup s;
  return s;
}

// The commands the trial's controller gives, tick by tick (trial.cc: controller reset on the
// initial view, then controller → step; sensors have their own streams and do not feed it).
std::vector<haptex_commands> record_commands(const ExperimentConfig& c, const WorldOptions& o,
                                             long ticks, haptex_world_view* last_view,
                                             WorldStepStats* stats) {
  const DiscoveredPlugin& plugin = setup().registry->require(c.controller, HAPTEX_KIND_CONTROLLER);
  const ResolvedParams params = ResolvedParams::resolve(*plugin.descriptor, c.controller);
  World world(c.scene, o);
  Rng trial_rng(c.seed);
  Rng controller_rng = trial_rng.fork(kControllerStream);
  PluginInstance controller = PluginInstance::create(plugin, params);
  if (!controller.reset(world.view()).empty()) throw std::runtime_error("controller reset failed");
  haptex_controller_input input{};
  input.view = &world.view();
  input.rng = controller_rng.c_handle();
  std::vector<haptex_commands> out;
  out.reserve(static_cast<size_t>(ticks));
  for (long k = 0; k < ticks; ++k) {
    haptex_commands cmd{};
    if (!controller.step(&input, &cmd).empty()) throw std::runtime_error("controller step failed");
    out.push_back(cmd);
    const StepReport r = world.step(cmd);
    if (!r.ok) throw std::runtime_error(r.reason);
  }
  if (last_view) *last_view = world.view();
  if (stats) *stats = world.last_step_stats();
  return out;
}

bool same_state(const haptex_world_view& a, const haptex_world_view& b) {
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f)
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j)
      if (a.fingers[f].q_rad[j] != b.fingers[f].q_rad[j] || a.fingers[f].qd_rad_s[j] != b.fingers[f].qd_rad_s[j])
        return false;
  return a.X_WO.x_m == b.X_WO.x_m && a.X_WO.y_m == b.X_WO.y_m && a.X_WO.theta_rad == b.X_WO.theta_rad &&
         a.V_WO.vx_m_s == b.V_WO.vx_m_s && a.V_WO.omega_rad_s == b.V_WO.omega_rad_s;
}

void prepare(bool quick) {
  Setup& s = setup();
  s.quick = quick;
  s.registry = std::make_unique<PluginRegistry>(PluginRegistry::discover(PluginSearchPath::standard()));
  s.hold = load_experiment(source_path("experiments/hold_ball_tactile.yaml"));
  s.exploration[0] = load_experiment(exploration_experiment());
  s.exploration[1] = load_experiment(source_path("experiments/paper/ball.yaml"));
  for (ExperimentConfig& e : s.exploration)
    if (quick) e.duration_s = std::min(e.duration_s, 20.0);
  for (int naive = 0; naive < 2; ++naive) {
    const WorldOptions o = naive ? WorldOptions::naive() : WorldOptions{};
    haptex_world_view recorded{};
    s.commands[naive] = record_commands(s.hold, o, kReplayTicks, &recorded, &s.stats[naive]);
    if (!naive) s.held_view = recorded;
    World replay(s.hold.scene, o);
    for (const haptex_commands& c : s.commands[naive]) replay.step_bullet_only(c);
    replay.sync_view();
    s.replay_identical[naive] = same_state(replay.view(), recorded);
  }
  s.run_dir = (std::filesystem::temp_directory_path() / ("haptex_bench_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(s.run_dir);
}

// ---- benchmarks ------------------------------------------------------------------------------

void BM_RawBulletStep(benchmark::State& state, bool naive) {
  const std::vector<haptex_commands>& cmds = setup().commands[naive];
  const WorldOptions o = naive ? WorldOptions::naive() : WorldOptions{};
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<World>(setup().hold.scene, o);
    state.ResumeTiming();
    for (const haptex_commands& c : cmds) world->step_bullet_only(c);
    state.PauseTiming();
    world.reset();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(cmds.size()));
}

void BM_WorldStep(benchmark::State& state) {
  const std::vector<haptex_commands>& cmds = setup().commands[0];
  for (auto _ : state) {
    state.PauseTiming();
    auto world = std::make_unique<World>(setup().hold.scene);
    state.ResumeTiming();
    for (const haptex_commands& c : cmds) benchmark::DoNotOptimize(world->step(c).ok);
    state.PauseTiming();
    world.reset();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(cmds.size()));
}

void BM_Trial(benchmark::State& state, long ticks, bool log) {
  ExperimentConfig c = setup().hold;
  c.duration_s = static_cast<double>(ticks) * c.scene.world.time_step_s;
  TrialOptions options;
  if (log) options.run_directory = setup().run_dir + "/trial";
  for (auto _ : state) {
    const TrialSummary r = run_trial(c, *setup().registry, options);
    if (r.status != "completed") state.SkipWithError(r.termination_reason.c_str());
  }
  state.SetItemsProcessed(state.iterations() * ticks);
}

// The hold trial's sensors ([tactile_array, fingertip_force]) on the held view, through the same
// SensorSet as a trial: `which` 0 = the tactile arrays alone, 1 = both sensors, 2 = the force
// sensors alone. The three items do the same work per sensor (the same view, plugins, shape query
// and streams); "tactile alone" measuring more than "tactile + force" is load from other
// processes (medians of 3 on a shared 2-core machine), not extra work: in instructions
// (callgrind) the force sensors add about 3 % to the tactile tick.
// `log`: with the tactile log open (tactile.npy), so each call also writes the two frames.
void BM_TactileSensor(benchmark::State& state, int which, bool log) {
  ExperimentConfig c = setup().hold;
  if (which == 0) c.sensors.resize(1);
  if (which == 2) c.sensors.erase(c.sensors.begin());
  if (which == 3) {  // the dynamic skin sensors alone (not part of the 0.25 R target)
    c.sensors.clear();
    PluginChoice dynamic;
    dynamic.name = "haptex.sensor.dynamic";
    dynamic.key_path = "sensors[0]";
    c.sensors.push_back(dynamic);
  }
  Rng rng(c.seed);
  SensorSet sensors(c, *setup().registry, rng);
  if (log) {
    std::filesystem::create_directories(setup().run_dir + "/sensors");
    sensors.open_tactile_log(setup().run_dir + "/sensors");
  }
  if (!sensors.reset(setup().held_view).empty()) state.SkipWithError("sensor reset failed");
  for (auto _ : state) benchmark::DoNotOptimize(sensors.sense(setup().held_view).empty());
  sensors.close();
}

// One timeseries.csv row of the hold trial's width (its 61 columns and the sensors' channels),
// with the held view's numbers: shortest round-trip formatting and the buffered write.
void BM_TimeseriesRow(benchmark::State& state) {
  const haptex_world_view& v = setup().held_view;
  std::vector<double> row;
  for (int i = 0; row.size() < 75; ++i) {
    const haptex_finger_state& f = v.fingers[i % 2];
    row.insert(row.end(), {v.time_s, v.X_WO.x_m, v.V_WO.vx_m_s, f.q_rad[i % 3], f.qd_rad_s[i % 3], f.tau_applied_Nm[i % 3]});
  }
  // 256 rows whose nonzero numbers all differ (a real trial's change from tick to tick), so the
  // writer's cache of repeated values (CsvWriter) gets no more hits than zeros give it
  constexpr size_t kRows = 256;
  std::vector<double> rows(kRows * row.size());
  for (size_t k = 0; k < kRows; ++k)
    for (size_t i = 0; i < row.size(); ++i) rows[k * row.size() + i] = row[i] * (1.0 + 1e-12 * static_cast<double>(k + 1));
  std::vector<std::string> columns(row.size(), "c");
  CsvWriter w;
  w.open(setup().run_dir + "/row.csv", columns);
  size_t k = 0;
  for (auto _ : state) {
    w.write_row(rows.data() + k * row.size());
    k = (k + 1) % kRows;
  }
  w.close();
}

// One friction-margin evaluation as the exploration makes it (two fingertips on the 23 mm ball
// against gravity, the bisection tolerance exploration.cc uses); it makes three per tick.
void BM_GraspMargin(benchmark::State& state) {
  const double r = 0.023, mu = 1.0;
  const Vec2 c{0.0, 0.05};
  const GraspContact contacts[2] = {GraspContact{{c.x - r, c.y}, {1.0, 0.0}, mu},
                                    GraspContact{{c.x + r, c.y}, {-1.0, 0.0}, mu}};
  const ObjectWrench w = gravity_wrench(0.03, {0.0, -9.81}, c, c);
  FrictionMarginOptions o;
  o.f_max_N = 2.0;
  o.p_WR_m = c;
  o.rho_m = r;
  o.tolerance_rad = 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(friction_margin(contacts, w, o).margin_rad);
}

// The same margin as the exploration evaluates it in a phase: with a warm start
// (FrictionMarginWarmStart), the grasp moving a little between calls (the contacts walk 2 µm
// and the object's weight turns 0.01° per call, back and forth over 200 calls).
void BM_GraspMarginWarm(benchmark::State& state) {
  const double r = 0.023, mu = 1.0;
  const Vec2 c{0.0, 0.05};
  FrictionMarginWarmStart warm;
  FrictionMarginOptions o;
  o.f_max_N = 2.0;
  o.p_WR_m = c;
  o.rho_m = r;
  o.tolerance_rad = 1e-6;
  o.warm_start = &warm;
  long k = 0;
  for (auto _ : state) {
    const double s = static_cast<double>(k < 100 ? k : 200 - k);
    k = (k + 1) % 200;
    const double a = deg_to_rad(0.01 * s);
    const GraspContact contacts[2] = {GraspContact{{c.x - r, c.y + 2e-6 * s}, {1.0, 0.0}, mu},
                                      GraspContact{{c.x + r, c.y - 2e-6 * s}, {-1.0, 0.0}, mu}};
    const ObjectWrench w = gravity_wrench(0.03, {9.81 * std::sin(a), -9.81 * std::cos(a)}, c, c);
    benchmark::DoNotOptimize(friction_margin(contacts, w, o).margin_rad);
  }
}

void make_arc(int n, double arc_rad, double sigma, std::vector<Vec2>& pts) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  constexpr double kR = 0.023;
  for (int i = 0; i < n; ++i) {
    const double a = -0.5 * arc_rad + arc_rad * i / (n - 1);
    pts.push_back({kR * std::cos(a) + sigma * noise(rng), kR * std::sin(a) + sigma * noise(rng)});
  }
}

void BM_ArcFit50(benchmark::State& state) {  // as bench_estimation's BM_ArcFit50
  std::vector<Vec2> pts;
  make_arc(50, 0.5 * kPi, 0.5e-3, pts);
  estimation::ArcFitOptions o;
  o.position_sigma_m = 0.5e-3;
  for (auto _ : state) benchmark::DoNotOptimize(estimation::fit_arc(pts, o).curvature_1_m.value);
}

void BM_WorldConstruction(benchmark::State& state) {
  for (auto _ : state) {
    World w(setup().hold.scene);
    benchmark::DoNotOptimize(w.view().tick);
  }
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_Exploration(benchmark::State& state, int which) {
  TrialOptions options;
  options.run_directory = setup().run_dir + "/exploration";
  double sim_s = 0.0, wall_s = 0.0, cpu_s = 0.0;
  long steps = 0;
  std::string status;
  for (auto _ : state) {
    const double cpu0 = process_cpu_s();
    const TrialSummary r = run_trial(setup().exploration[which], *setup().registry, options);
    cpu_s += process_cpu_s() - cpu0;
    if (r.status == "failed") state.SkipWithError(r.termination_reason.c_str());
    sim_s += r.sim_time_s;
    wall_s += r.wall_time_s;
    steps += r.steps;
    status = r.status + " (" + r.termination_reason + ")";
  }
  setup().exploration_status[which] = status;
  state.counters["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
  state.counters["cpu_real_time_factor"] = cpu_s > 0 ? sim_s / cpu_s : 0.0;
  state.counters["sim_s"] = sim_s / static_cast<double>(state.iterations());
  state.counters["us_per_tick"] = steps > 0 ? 1e6 * cpu_s / static_cast<double>(steps) : 0.0;
  state.SetItemsProcessed(steps);
}

// ---- the ratio table -------------------------------------------------------------------------

// Keeps every run and passes it on to the console.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      // CPU time of the benchmark thread: less disturbed than wall time by the other processes
      // sharing the machine (all items here are single-threaded).
      const double per_iteration_s = r.GetAdjustedCPUTime() * time_unit_s(r.time_unit);
      const std::string& key = r.run_name.function_name;  // the registered name
      samples_[key].push_back(per_iteration_s);
      for (const auto& [name, counter] : r.counters) counters_[key + ":" + name].push_back(counter.value);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Median over the repetitions of one benchmark's time per iteration [s]; NaN if it did not run.
  double median_s(const std::string& name) const { return median(samples_, name); }
  double median_counter(const std::string& name, const std::string& counter) const {
    return median(counters_, name + ":" + counter);
  }
  size_t repetitions(const std::string& name) const {
    auto it = samples_.find(name);
    return it == samples_.end() ? 0 : it->second.size();
  }

 private:
  static double time_unit_s(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond: return 1e-9;
      case benchmark::kMicrosecond: return 1e-6;
      case benchmark::kMillisecond: return 1e-3;
      case benchmark::kSecond: return 1.0;
    }
    return 1e-9;
  }
  static double median(const std::map<std::string, std::vector<double>>& m, const std::string& key) {
    auto it = m.find(key);
    if (it == m.end() || it->second.empty()) return std::nan("");
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  std::map<std::string, std::vector<double>> samples_, counters_;
};

struct ChildUsage {
  int exit_code = -1;
  long max_rss_kB = 0;
};

// Runs `haptex run EXP --out DIR` as a child and reads its peak resident set from wait4().
ChildUsage run_child(const std::string& experiment, const std::string& out) {
  const std::string exe = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
  std::vector<std::string> args = {exe, "run", experiment, "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ChildUsage u;
  if (posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ) != 0) return u;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) == pid) {
    u.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    u.max_rss_kB = ru.ru_maxrss;  // kilobytes on Linux
  }
  return u;
}

std::string cpu_model() {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  char line[512];
  std::string model = "unknown";
  while (f && std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "model name", 10) == 0) {
      const char* colon = std::strchr(line, ':');
      if (colon) model = std::string(colon + 2, std::strcspn(colon + 2, "\n"));
      break;
    }
  }
  if (f) std::fclose(f);
  return model;
}

void print_table(const CollectingReporter& rep) {
  const Setup& s = setup();
  const double n_replay = static_cast<double>(kReplayTicks);
  const double raw_tuned_s = rep.median_s("BM_RawBulletStep/tuned") / n_replay;
  const double raw_naive_s = rep.median_s("BM_RawBulletStep/naive") / n_replay;
  const double world_step_s = rep.median_s("BM_WorldStep") / n_replay;
  const double trial_n = rep.median_s("BM_Trial/" + std::to_string(kTrialTicks) + "/log");
  const double trial_1 = rep.median_s("BM_Trial/1/log");
  const double trial_tick_s = (trial_n - trial_1) / static_cast<double>(kTrialTicks - 1);
  const double nolog_n = rep.median_s("BM_Trial/" + std::to_string(kTrialTicks) + "/nolog");
  const double nolog_1 = rep.median_s("BM_Trial/1/nolog");
  const double nolog_tick_s = (nolog_n - nolog_1) / static_cast<double>(kTrialTicks - 1);
  const double tactile_s = rep.median_s("BM_TactileSensor/tactile");
  const double sensors_s = rep.median_s("BM_TactileSensor/tactile+force");
  const double sensors_log_s = rep.median_s("BM_TactileSensor/tactile+force+log");
  const double force_s = rep.median_s("BM_TactileSensor/force");
  const double dynamic_s = rep.median_s("BM_TactileSensor/dynamic");
  const double row_s = rep.median_s("BM_TimeseriesRow");
  const double margin_s = rep.median_s("BM_GraspMargin");
  const double margin_warm_s = rep.median_s("BM_GraspMarginWarm");
  const double fit_s = rep.median_s("BM_ArcFit50");
  const double build_s = rep.median_s("BM_WorldConstruction");


  auto us = [](double s_) { return s_ * 1e6; };
  std::printf("\n== haptex bench: ratios of medians measured in this run ==\n");
  std::printf("machine: %s, %ld cores online; build %s; %zu repetitions per item (interleaved)\n",
              cpu_model().c_str(), sysconf(_SC_NPROCESSORS_ONLN),
#ifdef NDEBUG
              "optimised (NDEBUG)",
#else
              "with assertions",
#endif
              rep.repetitions("BM_RawBulletStep/tuned"));
  std::printf("hold scene: %s, %ld ticks of %.3g s\n", s.hold.name.c_str(), kReplayTicks,
              s.hold.scene.world.time_step_s);
  std::printf("times are CPU time of the benchmark thread (wall time on a loaded machine counts other processes)\n");
  for (int naive = 0; naive < 2; ++naive) {
    const WorldStepStats& st = s.stats[naive];
    std::printf("Bullet %s: %d broadphase pairs, %d narrowphase, %d manifolds, %d contact points, solver rows: %d link contact, "
                "%d rigid contact, %d joint limit (%d limit constraints); replay bit-identical: %s\n",
                naive ? "naive" : "tuned", st.broadphase_pairs, st.narrowphase_pairs, st.manifolds, st.contact_points,
                st.multibody_contact_rows, st.rigid_contact_rows, st.limit_rows, st.limit_constraints,
                s.replay_identical[naive] ? "yes" : "NO");
  }
  std::printf("\n%-58s %12s %10s\n", "item", "median", "ratio");
  std::printf("%-58s %9.2f us %10s\n", "raw Bullet step, tuned world (R)", us(raw_tuned_s), "1.00 R");
  std::printf("%-58s %9.2f us %8.2f R\n", "raw Bullet step, naive world", us(raw_naive_s), raw_naive_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "World::step (raw + contacts, view, checks)", us(world_step_s), world_step_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R   <- target <= 1.25\n", "full trial tick: 2 tactile 8x8 + force + controller + logs",
              us(trial_tick_s), trial_tick_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "  the same without writing files", us(nolog_tick_s), nolog_tick_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "tactile sensor alone (both fingertips, one tick)", us(tactile_s), tactile_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "force sensors alone (both fingertips, one tick)", us(force_s), force_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R   <- target <= 0.25\n", "tactile + force sensors (one tick)", us(sensors_s),
              sensors_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "  + writing their 2 tactile.npy records (2.2 kB)", us(sensors_log_s - sensors_s),
              (sensors_log_s - sensors_s) / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "dynamic skin sensors alone (both fingertips, one tick)", us(dynamic_s),
              dynamic_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "one timeseries.csv row (75 numbers)", us(row_s), row_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "one grasp friction margin (exploration: 3 per tick)", us(margin_s),
              margin_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R   (warm = cold bit for bit: tests/engine/grasp, FrictionMarginWarmStart)\n",
              "  the same, warm-started along a slowly moving grasp", us(margin_warm_s), margin_warm_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "one 50-point arc fit", us(fit_s), fit_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "world construction + destruction", us(build_s), build_s / raw_tuned_s);
  std::printf("%-58s %9.2f us %8.2f R\n", "trial set-up + summary (T(1))", us(trial_1), trial_1 / raw_tuned_s);
  for (int which = 0; which < 2; ++which) {
    const std::string name = which ? "BM_Exploration/ball" : "BM_Exploration/ridge";
    const double rtf = rep.median_counter(name, "real_time_factor");
    const double cpu_rtf = rep.median_counter(name, "cpu_real_time_factor");
    const double tick_s = 1e-6 * rep.median_counter(name, "us_per_tick");
    std::printf("exploration %s: %.1f s simulated, %s\n", s.exploration[which].name.c_str(),
                rep.median_counter(name, "sim_s"), s.exploration_status[which].c_str());
    std::printf("%-58s %9.2f us %8.2f R   (CPU time per tick)\n", "  exploration tick, whole trial", us(tick_s),
                tick_s / raw_tuned_s);
    std::printf("%-58s %9.1f x   real time%s\n", "  real-time factor (sim / wall, whole trial)", rtf,
                which ? "" : "  <- target >= 50");
    std::printf("%-58s %9.1f x   real time\n", "  real-time factor from the process's CPU time", cpu_rtf);
  }
  std::printf("%-58s %9.1f x   real time\n", "raw Bullet step, as real-time factor (h / R)",
              s.hold.scene.world.time_step_s / raw_tuned_s);

  std::printf("\npeak resident memory of `haptex run` (child process, getrusage):\n");
  for (const std::string& exp : {source_path("experiments/hold_ball_tactile.yaml"), exploration_experiment(),
                                 source_path("experiments/paper/ball.yaml")}) {
    const std::string out = s.run_dir + "/rss_" + std::filesystem::path(exp).stem().string();
    const ChildUsage u = run_child(exp, out);
    std::printf("  %-52s %8.1f MB  (exit %d)  <- target < 100 MB\n",
                std::filesystem::path(exp).filename().c_str(), static_cast<double>(u.max_rss_kB) / 1024.0,
                u.exit_code);
  }
}

}  // namespace
}  // namespace haptex

int main(int argc, char** argv) {
  using namespace haptex;
  bool quick = false;
  std::vector<char*> args;
  bool has_repetitions = false, has_interleaving = false;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
      continue;
    }
    has_repetitions = has_repetitions || std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0;
    has_interleaving = has_interleaving || std::strncmp(argv[i], "--benchmark_enable_random_interleaving", 38) == 0;
    args.push_back(argv[i]);
  }
  static char reps[] = "--benchmark_repetitions=7";
  static char reps_quick[] = "--benchmark_repetitions=3";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  if (!has_repetitions) args.push_back(quick ? reps_quick : reps);
  if (!has_interleaving) args.push_back(interleave);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);

  try {
    prepare(quick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_trial: set-up failed: %s\n", e.what());
    return 1;
  }
  using benchmark::kMicrosecond;
  using benchmark::kMillisecond;
  benchmark::RegisterBenchmark("BM_RawBulletStep/tuned", BM_RawBulletStep, false)->Unit(kMillisecond);
  benchmark::RegisterBenchmark("BM_RawBulletStep/naive", BM_RawBulletStep, true)->Unit(kMillisecond);
  benchmark::RegisterBenchmark("BM_WorldStep", BM_WorldStep)->Unit(kMillisecond);
  for (long ticks : {1L, kTrialTicks}) {
    for (int log = 1; log >= 0; --log) {
      const std::string name = "BM_Trial/" + std::to_string(ticks) + (log ? "/log" : "/nolog");
      benchmark::RegisterBenchmark(name.c_str(), BM_Trial, ticks, log != 0)->Unit(kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("BM_TactileSensor/tactile", BM_TactileSensor, 0, false)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_TactileSensor/tactile+force", BM_TactileSensor, 1, false)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_TactileSensor/force", BM_TactileSensor, 2, false)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_TactileSensor/dynamic", BM_TactileSensor, 3, false)->Unit(kMicrosecond);
  // bounded iterations: every call appends 2.2 kB to tactile.npy
  benchmark::RegisterBenchmark("BM_TactileSensor/tactile+force+log", BM_TactileSensor, 1, true)
      ->Iterations(5000)
      ->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_TimeseriesRow", BM_TimeseriesRow)->Iterations(20000)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_GraspMargin", BM_GraspMargin)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_GraspMarginWarm", BM_GraspMarginWarm)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_ArcFit50", BM_ArcFit50)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_WorldConstruction", BM_WorldConstruction)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("BM_Exploration/ridge", BM_Exploration, 0)->Iterations(1)->Unit(kMillisecond);
  benchmark::RegisterBenchmark("BM_Exploration/ball", BM_Exploration, 1)->Iterations(1)->Unit(kMillisecond);

  benchmark::Initialize(&n, args.data());
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_table(reporter);
  std::filesystem::remove_all(setup().run_dir);
  benchmark::Shutdown();
  return 0;
}
