// Error types for set-up time (never thrown inside the tick loop). Each carries the process exit
// code DESIGN.md assigns to its class of mistake, and every message says where and what.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace haptex {

enum ExitCode : int {
  kExitOk = 0,
  kExitRunsFailed = 1,
  kExitUsage = 2,
  kExitInvalidConfig = 3,
  kExitMissingInput = 4,
  kExitInterrupted = 130,
};

class HaptexError : public std::runtime_error {
 public:
  HaptexError(int exit_code, const std::string& message)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// A bad experiment, object file or plugin parameter. Holds every problem found, one per line,
// each formatted "file:line:col: key.path: what is wrong; what is allowed".
class ConfigError : public HaptexError {
 public:
  explicit ConfigError(std::vector<std::string> problems)
      : HaptexError(kExitInvalidConfig, join(problems)), problems_(std::move(problems)) {}
  explicit ConfigError(const std::string& problem) : ConfigError(std::vector<std::string>{problem}) {}
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
    return out;
  }
  std::vector<std::string> problems_;
};

// A missing or unloadable input: a file that does not exist, a mesh or plugin that cannot load.
class InputError : public HaptexError {
 public:
  explicit InputError(const std::string& message) : HaptexError(kExitMissingInput, message) {}
};

class UsageError : public HaptexError {
 public:
  explicit UsageError(const std::string& message) : HaptexError(kExitUsage, message) {}
};

}  // namespace haptex
