// Helpers for the sweep tests: a temporary folder per test, the real `haptex` binary, processes
// in their own process group, and a small CSV reader that understands quoted cells.
#pragma once

#include "support/csv.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace haptex::test {

inline const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
inline const std::string kSweepData = std::string(HAPTEX_SOURCE_DIR) + "/tests/sweep/data";
// The test plugins, and the subfolder with the one that calls abort() (kept apart so that the
// plugin-host tests, which list the main folder, do not see it).
inline const std::string kTestPlugins = std::string(HAPTEX_TEST_PLUGIN_DIR) + ":" + HAPTEX_TEST_PLUGIN_DIR "/crashing";

// A fresh folder under the system temp folder, removed at the end unless the test failed
// (then it is kept and its path printed, for a look at the point folders).
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("haptex_sweep_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    if (::testing::Test::HasFailure())
      std::fprintf(stderr, "kept %s for inspection\n", path_.c_str());
    else
      std::filesystem::remove_all(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `haptex ARGS` through the shell (stdout and stderr captured together).
inline CommandResult haptex(const std::string& args, const std::string& env = "") {
  return run_command((env.empty() ? "" : env + " ") + quote(kHaptex) + " " + args);
}

// Starts argv in a process group of its own (so the whole group can be signalled); stdout and
// stderr go to `log`.
inline pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) ::dup2(STDOUT_FILENO, STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent, so the group exists before we signal it
  return pid;
}

// Waits for a child; returns its exit code, 128+signal when it was killed, -1 on timeout.
inline int wait_for(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t got = ::waitpid(pid, &status, WNOHANG);
    if (got == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (got < 0 || std::chrono::steady_clock::now() > end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Entries of DIR/points: finished ids (as names) and temporary folders.
struct PointsOnDisk {
  std::vector<std::string> finished;
  std::vector<std::string> temporaries;
};
inline PointsOnDisk points_on_disk(const std::string& sweep_dir) {
  PointsOnDisk out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(sweep_dir + "/points", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    (name.find(".tmp-") != std::string::npos ? out.temporaries : out.finished).push_back(name);
  }
  std::sort(out.finished.begin(), out.finished.end());
  return out;
}

// A CSV file as rows of cells (RFC 4180 quoting).
inline std::vector<std::vector<std::string>> read_csv_cells(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<std::vector<std::string>> rows(1);
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      rows.back().push_back(cell);
      cell.clear();
      rows.emplace_back();
    } else {
      cell += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

inline size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace haptex::test
