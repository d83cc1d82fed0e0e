// `haptex sweep plan | run | merge | submit`: the command-line side of engine/src/sweep/.
//   haptex sweep plan SWEEP.yaml --out DIR
//   haptex sweep run DIR [--jobs N] [--shard i/N] [--retry-failed] [--progress auto|line|log|quiet]
//   haptex sweep merge DIR
//   haptex sweep submit DIR --slurm [--write-only] [--array-limit N] [--points-per-task K]
//                       [--cpus-per-task C] [--max-running M] [--partition P] [--time T]
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace haptex {

class SweepCommands {
 public:
  // Registers the `sweep` subcommand and its subcommands on `app`.
  explicit SweepCommands(CLI::App& app);
  ~SweepCommands();
  SweepCommands(const SweepCommands&) = delete;
  SweepCommands& operator=(const SweepCommands&) = delete;

  bool parsed() const;  // `sweep` was on the command line
  // Runs the parsed sweep subcommand; returns the exit code. May throw HaptexError.
  int run() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace haptex
