// `sweep run`: the local process pool.
//
// Each point of the shard that is not done yet runs as a child process
//   <haptex> run <experiment> --out DIR/points/<id>.tmp-<pid> --seed <seed> --set k=v ...
// with at most `jobs` children at a time. When a child ends, its point.json (status from its
// summary.json, or "failed" with the reason: crash by signal, exit code, time limit exceeded,
// invalid config) is written into the temporary folder, which is then renamed to points/<id>.
// A point is worked on only under its lock; points already done are skipped, temporary folders
// of killed runs are removed and their points run again. One failing point never stops the sweep.
//
// SIGINT/SIGTERM: stop launching, pass the signal on to the running children, give them
// `kill_grace_s` to stop, then SIGKILL; interrupted points are discarded (they run again on
// resume). A second signal kills the children at once.
#pragma once

#include "sweep/shard.h"

#include <cstddef>
#include <string>

namespace haptex::sweep {

enum class Progress {
  automatic,  // a single updating line when stderr is a terminal, else `log`
  line,       // the updating line
  log,        // a plain line every `log_interval_s`
  quiet,      // only failures and the final line
};

struct RunOptions {
  int jobs = 0;  // 0: the number of usable CPUs
  Shard shard;
  std::string executable = "/proc/self/exe";  // the haptex binary children run
  bool retry_failed = false;                  // run failed points of the shard again
  Progress progress = Progress::automatic;
  double log_interval_s = 10.0;
  double kill_grace_s = 5.0;  // between SIGTERM/SIGINT and SIGKILL (interrupt, time limit)
};

struct RunReport {
  size_t in_shard = 0;      // points of this shard
  size_t already_done = 0;  // skipped: finished before this run (or by another process meanwhile)
  size_t busy = 0;          // skipped: another process holds the point's lock
  size_t ran = 0;           // finished by this run
  size_t ok = 0;            // of the shard's finished points: completed or terminated
  size_t failed = 0;        // of the shard's finished points: failed
  size_t discarded = 0;     // interrupted by the signal, to be run again
  bool interrupted = false;
  double wall_time_s = 0.0;
  int exit_code() const;  // 130 interrupted; 1 some point failed or was not finished; else 0
};

// @throws InputError when DIR holds no readable plan; UsageError for bad options.
RunReport run_sweep(const std::string& dir, const RunOptions& options);

}  // namespace haptex::sweep
