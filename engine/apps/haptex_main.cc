// haptex: the command-line front end.
//   haptex run EXP.yaml [--out DIR] [--seed N] [--set key.path=value]...
//   haptex validate EXP.yaml [--set key.path=value]...
//   haptex plugins
// Exit codes: 0 ok; 1 the run failed; 2 usage error; 3 invalid experiment or config;
// 4 missing or unloadable input (file, mesh, plugin); 130 interrupted.
#include "core/build_info.h"
#include "core/errors.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"
#include "runner/trial.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace haptex;

std::string default_run_directory(const ExperimentConfig& config) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &local);
  const std::string base = "runs/" + config.name + "-" + stamp + "-s" + std::to_string(config.seed);
  std::string candidate = base;
  for (int n = 2; std::filesystem::exists(candidate); ++n) candidate = base + "-" + std::to_string(n);
  return candidate;
}

void on_signal(int) { request_interrupt(); }

int cmd_run(const std::string& path, const std::vector<std::string>& sets,
            std::optional<uint64_t> seed, std::string out_dir) {
  ExperimentConfig config = load_experiment(path, sets);
  if (seed) config.seed = *seed;
  const PluginRegistry registry = PluginRegistry::discover(PluginSearchPath::standard());
  if (out_dir.empty()) out_dir = default_run_directory(config);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "haptex run: %s (seed %llu) -> %s\n", config.name.c_str(),
               static_cast<unsigned long long>(config.seed), out_dir.c_str());
  TrialOptions options;
  options.run_directory = out_dir;
  options.print_progress = isatty(STDERR_FILENO) != 0;
  const TrialSummary summary = run_trial(config, registry, options);
  std::fprintf(stderr, "haptex run: %s after %.3f s simulated in %.2f s wall (%s)\n",
               summary.status.c_str(), summary.sim_time_s, summary.wall_time_s,
               summary.termination_reason.c_str());
  std::printf("%s\n", out_dir.c_str());
  if (summary.status == "interrupted") return kExitInterrupted;
  return summary.status == "failed" ? kExitRunsFailed : kExitOk;
}

int cmd_validate(const std::string& path, const std::vector<std::string>& sets) {
  ExperimentConfig config = load_experiment(path, sets);
  const PluginRegistry registry = PluginRegistry::discover(PluginSearchPath::standard());
  const DiscoveredPlugin& plugin = registry.require(config.controller, HAPTEX_KIND_CONTROLLER);
  const ResolvedParams params = ResolvedParams::resolve(*plugin.descriptor, config.controller);
  for (const auto& [name, text] : params.as_text())
    if (!config.controller.params.count(name)) config.controller.params[name] = RawParam{text, true, {}};
  std::cout << resolved_yaml(config, {{"haptex_version", haptex_version()}});
  std::fprintf(stderr, "haptex validate: %s is valid\n", path.c_str());
  return kExitOk;
}

std::string format_bound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

int cmd_plugins() {
  const PluginSearchPath path = PluginSearchPath::standard();
  const PluginRegistry registry = PluginRegistry::discover(path);
  std::printf("search path: %s\n\n", path.str().c_str());
  for (const DiscoveredPlugin& p : registry.plugins()) {
    const haptex_plugin_descriptor& d = *p.descriptor;
    std::printf("%-10s %s %s\n  %s\n  library: %s\n", plugin_kind_name(d.kind), d.name, d.version,
                d.description ? d.description : "", p.library_path.c_str());
    for (uint32_t i = 0; i < d.num_params; ++i) {
      const haptex_param_decl& q = d.params[i];
      std::string def = q.type == HAPTEX_PARAM_STRING ? std::string("\"") + (q.default_string ? q.default_string : "") + "\""
                        : q.type == HAPTEX_PARAM_BOOL ? (q.default_number != 0 ? "true" : "false")
                                                      : format_bound(q.default_number);
      std::printf("    %-24s default %-10s range [%s, %s] %s  %s\n", q.name, def.c_str(),
                  format_bound(q.min_value).c_str(), format_bound(q.max_value).c_str(),
                  q.unit ? q.unit : "", q.description ? q.description : "");
    }
    std::printf("\n");
  }
  for (const PluginLoadProblem& problem : registry.problems())
    std::printf("problem: %s: %s\n", problem.library_path.c_str(), problem.reason.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"haptex — a simulator for robotic haptic exploration with rolling and sliding"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("haptex ") + haptex::haptex_version());

  std::string experiment_path, out_dir;
  std::vector<std::string> sets;
  std::optional<uint64_t> seed;

  CLI::App* run = app.add_subcommand("run", "run one exploration trial and write a run directory");
  run->add_option("experiment", experiment_path, "experiment file (YAML)")->required();
  run->add_option("--out", out_dir, "run directory (default runs/<name>-<time>-s<seed>)");
  run->add_option("--seed", seed, "override the experiment's seed");
  run->add_option("--set", sets, "override a key: --set key.path=value (repeatable)");

  CLI::App* validate = app.add_subcommand("validate", "check an experiment and print the fully resolved config");
  validate->add_option("experiment", experiment_path, "experiment file (YAML)")->required();
  validate->add_option("--set", sets, "override a key: --set key.path=value (repeatable)");

  app.add_subcommand("plugins", "list discovered plugins with their parameters");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : haptex::kExitUsage;
  }

  try {
    if (run->parsed()) return cmd_run(experiment_path, sets, seed, out_dir);
    if (validate->parsed()) return cmd_validate(experiment_path, sets);
    return cmd_plugins();
  } catch (const haptex::HaptexError& e) {
    std::fprintf(stderr, "haptex: error:\n%s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptex: internal error: %s\n", e.what());
    return haptex::kExitRunsFailed;
  }
}
