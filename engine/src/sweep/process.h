// Child processes for the sweep: one `haptex run` per point, and short commands (sbatch).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace haptex::sweep {

// Starts `executable` with `argv` (argv[0] included) and returns its pid. The child gets
// /dev/null as stdin, `log_path` (created, truncated) as stdout and stderr, no core dumps, and
// SIGKILL when the calling process dies (so a killed sweep leaves no orphan runs behind).
// @throws InputError when the log cannot be opened or fork fails.
pid_t spawn_logged(const std::string& executable, const std::vector<std::string>& argv,
                   const std::string& log_path);

struct Captured {
  int exit_code = -1;  // -1 when it did not exit normally or could not start
  std::string output;  // stdout and stderr together
};
// Runs argv[0] (looked up on PATH) to completion, capturing its output.
Captured run_captured(const std::vector<std::string>& argv);

// The path of the running executable (/proc/self/exe resolved).
std::string self_executable();

// "SIGABRT" for 6, "signal 77" for an unknown number.
std::string signal_name(int signal);

// Usable CPUs of this process (its affinity mask), at least 1.
int usable_cpus();

}  // namespace haptex::sweep
