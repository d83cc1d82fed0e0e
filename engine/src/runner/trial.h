// One trial: a fresh world + plugin instances + the trial's seeded random stream.
//
// The tick, always in this order (the timestamp convention: the view handed out at tick k
// describes the state after physics step k−1; tick 0 sees the initial state):
//   1. sensors read the world through its const view            (no sensor plugins yet)
//   2. phase logic and planner consume the measurements         (not part of this trial type yet)
//   3. the controller writes joint torques into the command buffer
//   4. the world applies the commands and takes exactly one physics step (of `substeps` internal
//      steps); time advances by one tick.
// Nothing inside the loop throws: a failing plugin or a diverging world ends the trial with
// status "failed" and a reason, and everything computed up to then is written.
#pragma once

#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace haptex {

struct TrialOptions {
  std::string run_directory;  // where to write; created if missing. Empty: write nothing.
  bool print_progress = false;
};

struct TrialSummary {
  std::string status = "failed";  // completed | terminated | failed | interrupted
  std::string termination_reason;
  uint64_t seed = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long steps = 0;
  std::string summary_json;  // the summary.json text as written
};

// Runs the experiment to its duration (or until it fails). Set-up errors (bad plugin parameters,
// a plugin that cannot be created, a scene Bullet cannot build) throw HaptexError subclasses
// before the first tick; afterwards nothing throws.
TrialSummary run_trial(const ExperimentConfig& config, const PluginRegistry& registry,
                       const TrialOptions& options);

// Set by SIGINT/SIGTERM handlers; the loop stops at the next tick and writes what it has.
void request_interrupt();
bool interrupt_requested();

}  // namespace haptex
