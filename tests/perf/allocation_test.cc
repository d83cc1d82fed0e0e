// The steady-state tick allocates nothing (issue 7). This executable replaces the C allocator
// (malloc, calloc, realloc, the aligned variants; operator new and Bullet's btAlignedAlloc go
// through them) with counting versions, then:
//  * runs the held ball with both fingertip sensors the way a trial does — the real world, the
//    hold controller and the sensor plugins through PluginInstance / SensorSet, the timeseries,
//    tactile and event writers — warms up, and counts every allocation over 1000 ticks: 0;
//  * runs whole trials (run_trial) of the same experiment for 500 and 1500 ticks and compares the
//    allocation counts: the 1000 extra ticks add none.
// On failure it prints where the first allocations came from (backtraces; build with debug info
// and use addr2line for lines). HAPTEX_ALLOC_EXPERIMENT=path.yaml additionally reports the
// allocations per tick of whole trials of that experiment (e.g. an exploration) without judging.
#include "core/rng.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"
#include "runner/output_files.h"
#include "runner/sensor_set.h"
#include "runner/trial.h"
#include "world/world.h"

#include <gtest/gtest.h>

#include <execinfo.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

// ---- the counting allocator ------------------------------------------------------------------

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {

constexpr int kMaxSites = 512;  // distinct call stacks kept
constexpr int kMaxFrames = 24;

std::atomic<bool> g_armed{false};
std::atomic<long> g_count{0};
std::atomic<long> g_skip_sites{0};  // keep backtraces only after this many allocations
thread_local bool t_inside = false;  // backtrace() itself may allocate
struct Site {
  void* frames[kMaxFrames];
  int depth;
  long count;
};
Site g_sites[kMaxSites];
std::atomic<int> g_num_sites{0};

void note_allocation() {
  if (!g_armed.load(std::memory_order_relaxed) || t_inside) return;
  const long count = g_count.fetch_add(1, std::memory_order_relaxed) + 1;
  if (count <= g_skip_sites.load(std::memory_order_relaxed)) return;
  t_inside = true;  // group the allocations by call stack (tests are single-threaded)
  void* frames[kMaxFrames];
  const int depth = backtrace(frames, kMaxFrames);
  const int n = g_num_sites.load(std::memory_order_relaxed);
  bool found = false;
  for (int i = 0; i < n && !found; ++i) {
    Site& site = g_sites[i];
    if (site.depth == depth && std::equal(frames, frames + depth, site.frames)) {
      ++site.count;
      found = true;
    }
  }
  if (!found && n < kMaxSites) {
    std::copy(frames, frames + depth, g_sites[n].frames);
    g_sites[n].depth = depth;
    g_sites[n].count = 1;
    g_num_sites.store(n + 1, std::memory_order_relaxed);
  }
  t_inside = false;
}

}  // namespace

extern "C" {
void* malloc(size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(size_t count, size_t n) {
  note_allocation();
  return __libc_calloc(count, n);
}
void* realloc(void* p, size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
void* memalign(size_t alignment, size_t n) {
  note_allocation();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  note_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  note_allocation();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace haptex {
namespace {

// Counts the allocations made while alive (and keeps the backtraces of the first few).
class Counting {
 public:
  explicit Counting(long skip_sites = 0) {
    g_skip_sites.store(skip_sites);
    g_num_sites.store(0);
    g_count.store(0);
    g_armed.store(true);
  }
  ~Counting() { g_armed.store(false); }
  long stop() {
    g_armed.store(false);
    return g_count.load();
  }
};

void print_sites() {
  const int n = g_num_sites.load();
  std::vector<const Site*> sites;
  for (int i = 0; i < n; ++i) sites.push_back(&g_sites[i]);
  std::sort(sites.begin(), sites.end(), [](const Site* a, const Site* b) { return a->count > b->count; });
  for (const Site* site : sites) {
    std::fprintf(stderr, "---- %ld allocation(s) from:\n", site->count);
    backtrace_symbols_fd(site->frames, site->depth, STDERR_FILENO);
  }
}

std::string source_path(const std::string& rel) { return std::string(HAPTEX_SOURCE_DIR) + "/" + rel; }

std::string temp_dir(const std::string& tag) {
  const auto p = std::filesystem::temp_directory_path() / ("haptex_alloc_" + std::to_string(::getpid()) + "_" + tag);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

const PluginRegistry& registry() {
  static const PluginRegistry r = PluginRegistry::discover(PluginSearchPath::standard());
  return r;
}

class Allocations : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    void* frames[4];
    backtrace(frames, 4);  // loads libgcc's unwinder now, not while counting
  }
};

// The held-ball tick, as runner/trial.cc runs it: controller → world step → sensors (tactile
// frames written) → timeseries row. Events are written only when a contact is made or lost,
// which does not happen in a steady hold.
TEST_F(Allocations, SteadyStateHoldTickWithSensorsAndLogsAllocatesNothing) {
  const ExperimentConfig config = load_experiment(source_path("experiments/hold_ball_tactile.yaml"));
  ASSERT_EQ(config.sensors.size(), 2u);
  const std::string dir = temp_dir("tick");
  const DiscoveredPlugin& plugin = registry().require(config.controller, HAPTEX_KIND_CONTROLLER);
  const ResolvedParams params = ResolvedParams::resolve(*plugin.descriptor, config.controller);

  World world(config.scene);
  Rng trial_rng(config.seed);
  Rng controller_rng = trial_rng.fork(1);
  PluginInstance controller = PluginInstance::create(plugin, params);
  SensorSet sensors(config, registry(), trial_rng);
  sensors.open_tactile_log(dir);
  EventLog events;
  events.open(dir + "/events.jsonl");
  const haptex_world_view& view = world.view();
  ASSERT_EQ(controller.reset(view), "");
  ASSERT_EQ(sensors.reset(view), "");
  ASSERT_EQ(sensors.sense(view), "");
  std::vector<std::string> columns = {"time_s", "tick"};
  for (int i = 0; i < 60; ++i) columns.push_back("c" + std::to_string(i));  // as many as trial.cc
  const size_t first_sensor_column = columns.size();
  for (const std::string& c : sensors.channel_columns()) columns.push_back(c);
  CsvWriter timeseries;
  timeseries.open(dir + "/timeseries.csv", columns);
  std::vector<double> row(columns.size(), 0.0);

  haptex_controller_input input{};
  input.view = &view;
  input.rng = controller_rng.c_handle();
  auto tick = [&]() {
    haptex_commands commands{};
    const std::string step_error = controller.step(&input, &commands);
    const StepReport report = world.step(commands);
    const std::string sense_error = sensors.sense(view);
    row[0] = view.time_s;
    row[1] = static_cast<double>(view.tick);
    for (int f = 0; f < 2; ++f)
      for (int j = 0; j < 3; ++j) row[2 + 3 * f + j] = view.fingers[f].q_rad[j];
    sensors.channel_values(row.data() + first_sensor_column);
    timeseries.write_row(row.data());
    return step_error.empty() && report.ok && sense_error.empty();
  };
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(tick()) << "warm-up tick " << k;
  long allocations = 0;
  bool ok = true;
  {
    Counting counting;
    for (int k = 0; k < 1000; ++k) ok = tick() && ok;
    allocations = counting.stop();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0) << "allocations in 1000 steady-state ticks (first sites on stderr)";
  if (allocations != 0) print_sites();
  RecordProperty("allocations_per_1000_ticks", static_cast<int>(allocations));
  timeseries.close();
  sensors.close();
  events.close();
  std::filesystem::remove_all(dir);
}

// Allocations of a whole trial of `ticks` ticks, writing its run directory.
long trial_allocations(ExperimentConfig config, long ticks, const std::string& dir, long skip_sites = 0) {
  config.duration_s = static_cast<double>(ticks) * config.scene.world.time_step_s;
  TrialOptions options;
  options.run_directory = dir;
  Counting counting(skip_sites);
  const TrialSummary s = run_trial(config, registry(), options);
  const long n = counting.stop();
  EXPECT_NE(s.status, "failed") << s.termination_reason;
  return n;
}

// The whole trial loop of runner/trial.cc: 1000 more ticks cost no allocation.
TEST_F(Allocations, HoldTrialLoopAllocatesNothingPerTick) {
  const ExperimentConfig config = load_experiment(source_path("experiments/hold_ball_tactile.yaml"));
  const std::string dir = temp_dir("trial");
  trial_allocations(config, 500, dir);  // warms up what the first trial of a process sets up
  const long short_run = trial_allocations(config, 500, dir);
  // Backtraces from the long trial's allocation number short_run + 1 on: past the set-up and the
  // short trial's ticks, so in the loop if the loop allocates.
  const long long_run = trial_allocations(config, 1500, dir, short_run);
  std::printf("[ allocations ] hold_ball_tactile trial: %ld (500 ticks), %ld (1500 ticks)\n", short_run, long_run);
  EXPECT_EQ(long_run - short_run, 0) << "allocations in 1000 ticks of runner/trial.cc's loop";
  if (long_run != short_run) print_sites();
  std::filesystem::remove_all(dir);
}

// A report, not a check: the allocations per tick of whole trials of HAPTEX_ALLOC_EXPERIMENT.
TEST_F(Allocations, ReportForExperimentFromEnvironment) {
  const char* path = std::getenv("HAPTEX_ALLOC_EXPERIMENT");
  if (path == nullptr) GTEST_SKIP() << "set HAPTEX_ALLOC_EXPERIMENT=experiment.yaml";
  const ExperimentConfig config = load_experiment(path);
  const std::string dir = temp_dir("report");
  const long ticks_a = 2000, ticks_b = 4000;
  trial_allocations(config, 200, dir);
  const long a = trial_allocations(config, ticks_a, dir);
  const long b = trial_allocations(config, ticks_b, dir, a);
  print_sites();
  std::printf("[ allocations ] %s: %ld (%ld ticks), %ld (%ld ticks): %.3f per tick\n", path, a, ticks_a, b,
              ticks_b, static_cast<double>(b - a) / static_cast<double>(ticks_b - ticks_a));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace haptex
