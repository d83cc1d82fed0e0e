#include "runner/trial.h"

#include "core/build_info.h"
#include "core/errors.h"
#include "core/rng.h"
#include "objects/objects.h"
#include "runner/exploration.h"
#include "runner/output_files.h"
#include "runner/run_stats.h"
#include "runner/sensor_set.h"
#include "runner/tick.h"
#include "world/world.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace haptex {

namespace {

std::atomic<bool> g_interrupt{false};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A joint closer than this to a limit counts as "at the limit" for the time-at-limit metric.
constexpr double kAtLimitTolerance_rad = 0.5 * kPi / 180.0;
// Random stream ids: each consumer gets its own stream derived from the trial seed.
constexpr uint64_t kControllerStream = 1;

const char* kFingerNames[HAPTEX_NUM_FINGERS] = {"left", "right"};

// Forces on the object, split by who applies them, from one tick's contacts.
struct ContactTotals {
  double tip_normal_N[HAPTEX_NUM_FINGERS] = {0, 0};
  double tip_tangential_N[HAPTEX_NUM_FINGERS] = {0, 0};
  int link_contacts[HAPTEX_NUM_FINGERS] = {0, 0};  // object contacts on non-distal links
  double palm_normal_N = 0;
  double palm_tangential_N = 0;
  haptex_vec2 force_on_object_W{0, 0};
};

ContactTotals sum_contacts(const haptex_world_view& view) {
  ContactTotals totals;
  for (int i = 0; i < view.num_contacts; ++i) {
    const haptex_contact& c = view.contacts[i];
    const bool object_is_a = c.body_a.kind == HAPTEX_BODY_OBJECT;
    const bool object_is_b = c.body_b.kind == HAPTEX_BODY_OBJECT;
    if (!object_is_a && !object_is_b) continue;
    const haptex_body_ref& other = object_is_a ? c.body_b : c.body_a;
    // Force on body a is N n + T t with t = (-n.y, n.x); the force on b is its opposite.
    const double sign = object_is_a ? 1.0 : -1.0;
    const double fx = c.normal_force_N * c.n_W.x + c.tangential_force_N * -c.n_W.y;
    const double fy = c.normal_force_N * c.n_W.y + c.tangential_force_N * c.n_W.x;
    totals.force_on_object_W.x += sign * fx;
    totals.force_on_object_W.y += sign * fy;
    if (other.kind == HAPTEX_BODY_FINGER_LINK && other.finger >= 0 && other.finger < 2) {
      if (other.link == HAPTEX_JOINTS_PER_FINGER - 1) {
        totals.tip_normal_N[other.finger] += c.normal_force_N;
        totals.tip_tangential_N[other.finger] += sign * c.tangential_force_N;
      } else {
        totals.link_contacts[other.finger] += 1;
      }
    } else if (other.kind == HAPTEX_BODY_PALM) {
      totals.palm_normal_N += c.normal_force_N;
      totals.palm_tangential_N += sign * c.tangential_force_N;
    }
  }
  return totals;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}


}  // namespace

void request_interrupt() { g_interrupt.store(true); }
bool interrupt_requested() { return g_interrupt.load(); }

TrialSummary run_trial(const ExperimentConfig& config, const PluginRegistry& registry,
                       const TrialOptions& options) {
  if (config.exploration.enabled) return run_exploration_trial(config, registry, options);
  const auto wall_start = std::chrono::steady_clock::now();

  // ---- set-up (may throw) -------------------------------------------------------------
  const DiscoveredPlugin& controller_plugin =
      registry.require(config.controller, HAPTEX_KIND_CONTROLLER);
  const ResolvedParams controller_params =
      ResolvedParams::resolve(*controller_plugin.descriptor, config.controller);

  const bool write = !options.run_directory.empty();
  const std::string dir = options.run_directory;
  if (write) make_directories(dir);

  {  // the resolved config goes first, so even a run that fails to start is interpretable
    std::map<std::string, std::string> provenance = {
        {"haptex_version", haptex_version()},
        {"compiler", compiler_id()},
        {"build", build_type()},
        {"cpu", cpu_model()},
        {"controller_plugin_version", controller_plugin.descriptor->version},
        {"controller_plugin_library", controller_plugin.library_path},
    };
    ExperimentConfig resolved = config;
    add_declared_params(resolved, [&](const PluginChoice& c, haptex_plugin_kind k) {
      return ResolvedParams::resolve(*registry.require(c, k).descriptor, c).as_text();
    });
    if (write) write_file_atomically(dir + "/config.resolved.yaml", resolved_yaml(resolved, provenance));
  }

  World world(config.scene);
  Rng trial_rng(config.seed);
  Rng controller_rng = trial_rng.fork(kControllerStream);
  PluginInstance controller = PluginInstance::create(controller_plugin, controller_params);
  SensorSet sensors(config, registry, trial_rng);
  if (write) sensors.open_tactile_log(dir);

  EventLog events;
  CsvWriter timeseries;
  if (write) events.open(dir + "/events.jsonl");

  // ---- columns ---------------------------------------------------------------------------
  std::vector<std::string> columns = {
      "time_s",          "tick",           "object_x_m",         "object_y_m",
      "object_theta_rad", "object_vx_m_s",  "object_vy_m_s",      "object_omega_rad_s",
      "object_z_m",      "object_tilt_rad"};
  for (const char* f : kFingerNames) {
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
      columns.push_back(std::string(f) + "_q" + std::to_string(j) + "_rad");
      columns.push_back(std::string(f) + "_qd" + std::to_string(j) + "_rad_s");
      columns.push_back(std::string(f) + "_tau" + std::to_string(j) + "_Nm");
    }
    for (const char* suffix : {"_tip_x_m", "_tip_y_m", "_tip_theta_rad", "_tip_normal_force_N",
                               "_tip_tangential_force_N", "_link_contacts"})
      columns.push_back(std::string(f) + suffix);
  }
  for (const char* c : {"palm_normal_force_N", "palm_tangential_force_N",
                        "object_contact_force_x_N", "object_contact_force_y_N", "num_contacts"})
    columns.push_back(c);

  std::string reset_error = controller.reset(world.view());
  if (reset_error.empty()) reset_error = sensors.reset(world.view());
  // Step 1 of tick 0: sensors read the initial state.
  if (reset_error.empty()) reset_error = sensors.sense(world.view());
  const size_t first_sensor_column = columns.size();
  for (const std::string& c : sensors.channel_columns()) columns.push_back(c);
  const haptex_channels* channels = controller.channels();
  const int num_channels = channels ? std::clamp<int>(channels->count, 0, HAPTEX_MAX_CHANNELS) : 0;
  for (int i = 0; i < num_channels; ++i)
    columns.push_back(std::string("controller_") +
                      (channels->names[i] ? channels->names[i] : ("channel" + std::to_string(i))));
  if (write) timeseries.open(dir + "/timeseries.csv", columns);
  std::vector<double> row(columns.size(), kNaN);

  events.write(event_json(world.view(), "trial_start",
                          {{"seed", config.seed},
                           {"experiment", config.name},
                           {"controller", config.controller.name}}));

  // ---- the loop (nothing below throws) ------------------------------------------------------
  const double h = config.scene.world.time_step_s;
  const long total_ticks = std::max(1L, std::lround(config.duration_s / h));
  const long settle_from_tick = total_ticks / 2;  // metrics over the second half: settled hold
  const haptex_world_view& view = world.view();
  const double weight_N = view.object_mass_kg *
                          std::hypot(view.gravity_W_m_s2.x, view.gravity_W_m_s2.y);
  const haptex_pose2 X_WO_initial = view.X_WO;

  std::string status = "completed";
  std::string reason = "duration reached";
  Stat tip_normal[2], tip_tangential[2], balance_x, balance_y, palm_normal;
  double max_drift_m = 0, max_abs_z_m = 0, max_tilt_rad = 0, max_limit_violation_rad = 0;
  double min_limit_margin_rad = std::numeric_limits<double>::infinity();
  long ticks_at_limit = 0, ticks_with_link_contacts = 0;
  bool tip_in_contact[2] = {false, false};

  haptex_commands commands{};
  haptex_controller_input input{};
  input.view = &view;
  input.rng = controller_rng.c_handle();

  long tick = 0;
  if (!reset_error.empty()) {
    status = "failed";
    reason = reset_error;
  }
  for (; status == "completed" && tick < total_ticks; ++tick) {
    if (interrupt_requested()) {
      status = "interrupted";
      reason = "interrupted by signal";
      break;
    }
    // no phase logic in this trial type: controller, physics, then the sensors on its new state
    std::string tick_error = control_step_and_sense(controller, input, commands, world, sensors);
    if (!tick_error.empty()) {
      status = "failed";
      reason = std::move(tick_error);
      break;
    }

    // ---- measurements of this tick, for the log and the summary
    const ContactTotals totals = sum_contacts(view);
    for (int f = 0; f < 2; ++f) {
      const bool touching = totals.tip_normal_N[f] > 0.0;
      if (touching != tip_in_contact[f]) {
        tip_in_contact[f] = touching;
        events.write(event_json(view, touching ? "tip_contact_made" : "tip_contact_lost",
                                {{"finger", kFingerNames[f]}}));
      }
    }
    const double drift = std::hypot(view.X_WO.x_m - X_WO_initial.x_m, view.X_WO.y_m - X_WO_initial.y_m);
    max_drift_m = std::max(max_drift_m, drift);
    max_abs_z_m = std::max(max_abs_z_m, std::abs(view.object_z_m));
    max_tilt_rad = std::max(max_tilt_rad, std::abs(view.object_tilt_rad));
    bool at_limit = false;
    for (const haptex_finger_state& finger : view.fingers) {
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
        const double margin = std::min(finger.q_rad[j] - finger.q_min_rad[j], finger.q_max_rad[j] - finger.q_rad[j]);
        min_limit_margin_rad = std::min(min_limit_margin_rad, margin);
        max_limit_violation_rad = std::max(max_limit_violation_rad, -margin);
        at_limit = at_limit || margin < kAtLimitTolerance_rad;
      }
    }
    ticks_at_limit += at_limit ? 1 : 0;
    ticks_with_link_contacts += (totals.link_contacts[0] + totals.link_contacts[1]) > 0 ? 1 : 0;
    if (tick >= settle_from_tick) {
      for (int f = 0; f < 2; ++f) {
        tip_normal[f].add(totals.tip_normal_N[f]);
        tip_tangential[f].add(totals.tip_tangential_N[f]);
      }
      palm_normal.add(totals.palm_normal_N);
      balance_x.add(totals.force_on_object_W.x + view.object_mass_kg * view.gravity_W_m_s2.x);
      balance_y.add(totals.force_on_object_W.y + view.object_mass_kg * view.gravity_W_m_s2.y);
    }

    if (timeseries.enabled() && tick % config.output.timeseries_every_ticks == 0) {
      size_t k = 0;
      row[k++] = view.time_s;
      row[k++] = static_cast<double>(view.tick);
      row[k++] = view.X_WO.x_m;
      row[k++] = view.X_WO.y_m;
      row[k++] = view.X_WO.theta_rad;
      row[k++] = view.V_WO.vx_m_s;
      row[k++] = view.V_WO.vy_m_s;
      row[k++] = view.V_WO.omega_rad_s;
      row[k++] = view.object_z_m;
      row[k++] = view.object_tilt_rad;
      for (int f = 0; f < 2; ++f) {
        const haptex_finger_state& finger = view.fingers[f];
        for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
          row[k++] = finger.q_rad[j];
          row[k++] = finger.qd_rad_s[j];
          row[k++] = finger.tau_applied_Nm[j];
        }
        row[k++] = finger.X_WT.x_m;
        row[k++] = finger.X_WT.y_m;
        row[k++] = finger.X_WT.theta_rad;
        row[k++] = totals.tip_normal_N[f];
        row[k++] = totals.tip_tangential_N[f];
        row[k++] = totals.link_contacts[f];
      }
      row[k++] = totals.palm_normal_N;
      row[k++] = totals.palm_tangential_N;
      row[k++] = totals.force_on_object_W.x;
      row[k++] = totals.force_on_object_W.y;
      row[k++] = view.num_contacts;
      k = first_sensor_column;  // sensor channels, then the controller's
      sensors.channel_values(row.data() + k);
      k += sensors.channel_columns().size();
      for (int i = 0; i < num_channels; ++i) row[k++] = channels->values[i];
      timeseries.write_row(row.data());
    }
    if (options.print_progress && tick % 1000 == 999) {
      std::fprintf(stderr, "\r  t = %.1f / %.1f s", view.time_s, config.duration_s);
      std::fflush(stderr);
    }
  }
  if (options.print_progress) std::fprintf(stderr, "\n");

  timeseries.close();
  sensors.close();
  events.write(event_json(view, "trial_end", {{"status", status}, {"reason", reason}}));
  events.close();

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // ---- summary ------------------------------------------------------------------------------
  nlohmann::json summary;
  summary["status"] = status;
  summary["termination_reason"] = reason;
  summary["experiment"] = config.name;
  summary["seed"] = config.seed;
  summary["sim_time_s"] = view.time_s;
  summary["wall_time_s"] = wall_s;
  summary["steps"] = tick;
  summary["real_time_factor"] = wall_s > 0 ? nlohmann::json(view.time_s / wall_s) : nlohmann::json(nullptr);
  summary["controller"] = {{"name", config.controller.name},
                           {"version", controller_plugin.descriptor->version}};
  // This trial type runs no phase machine: zero phases, bypasses and cycles is the truth.
  summary["phase_counts"] = nlohmann::json::object();
  summary["bypass_count"] = 0;
  summary["cycles"] = 0;
  summary["object_rotation_deg"] = rad_to_deg(view.X_WO.theta_rad - X_WO_initial.theta_rad);
  summary["not_computed"] = {"coverage", "curvature_error", "features", "grasp_margin"};

  nlohmann::json hold;
  hold["window"] = {{"from_s", static_cast<double>(settle_from_tick) * h}, {"to_s", view.time_s}};
  for (int f = 0; f < 2; ++f) {
    hold["tip_normal_force_N"][kFingerNames[f]] = tip_normal[f].json();
    hold["tip_tangential_force_N"][kFingerNames[f]] = tip_tangential[f].json();
  }
  hold["palm_normal_force_N"] = palm_normal.json();
  hold["weight_N"] = weight_N;
  // Residual of the mean contact force against the weight: |mean(F_contacts) + m g| / (m |g|).
  hold["force_balance_rel_error"] =
      balance_x.count && weight_N > 0
          ? nlohmann::json(std::hypot(balance_x.mean(), balance_y.mean()) / weight_N)
          : nlohmann::json(nullptr);
  summary["hold"] = hold;
  summary["object_max_drift_m"] = max_drift_m;
  summary["object_max_abs_z_m"] = max_abs_z_m;
  summary["object_max_tilt_rad"] = max_tilt_rad;
  summary["joint_limit_min_margin_rad"] = std::isfinite(min_limit_margin_rad) ? nlohmann::json(min_limit_margin_rad) : nlohmann::json(nullptr);
  summary["joint_limit_max_violation_rad"] = max_limit_violation_rad;
  summary["time_at_joint_limits_s"] = static_cast<double>(ticks_at_limit) * h;
  summary["time_with_link_contacts_s"] = static_cast<double>(ticks_with_link_contacts) * h;

  TrialSummary result;
  result.status = status;
  result.termination_reason = reason;
  result.seed = config.seed;
  result.sim_time_s = view.time_s;
  result.wall_time_s = wall_s;
  result.steps = tick;
  result.summary_json = summary.dump(2) + "\n";
  if (write) write_file_atomically(dir + "/summary.json", result.summary_json);
  return result;
}

}  // namespace haptex
