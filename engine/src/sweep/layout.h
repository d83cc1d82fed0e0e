// The sweep directory and the per-point records.
//
//   DIR/plan.json                 the expanded grid (written by `plan`)
//   DIR/sweep.yaml                a copy of the sweep file
//   DIR/points/<id>/              one finished point: the run directory of `haptex run` plus
//       run.log                   the child's stdout and stderr
//       point.json                the sweep's record: status, reason, exit code or signal, wall time
//   DIR/points/<id>.tmp-<pid>/    a point being run by the `sweep run` process <pid>; renamed to
//                                 points/<id> once point.json is in it, so points/<id> exists
//                                 only for finished points
//   DIR/locks/<id>.lock           flock()ed while a process works on the point
//   DIR/summary.csv, timing.csv   written by `merge`
//   DIR/slurm/                    written by `submit --slurm`
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace haptex::sweep {

struct SweepDir {
  std::string root;
  std::string plan_file() const { return root + "/plan.json"; }
  std::string sweep_copy() const { return root + "/sweep.yaml"; }
  std::string points_dir() const { return root + "/points"; }
  std::string locks_dir() const { return root + "/locks"; }
  std::string point_dir(uint64_t id) const { return points_dir() + "/" + std::to_string(id); }
  std::string point_record(uint64_t id) const { return point_dir(id) + "/point.json"; }
  std::string temp_dir(uint64_t id, long pid) const {
    return points_dir() + "/" + std::to_string(id) + ".tmp-" + std::to_string(pid);
  }
  std::string lock_file(uint64_t id) const { return locks_dir() + "/" + std::to_string(id) + ".lock"; }
  std::string summary_csv() const { return root + "/summary.csv"; }
  std::string timing_csv() const { return root + "/timing.csv"; }
  std::string slurm_dir() const { return root + "/slurm"; }
  std::string relative_point_dir(uint64_t id) const { return "points/" + std::to_string(id); }
};

// What `sweep run` recorded about one point.
struct PointRecord {
  uint64_t id = 0;
  uint64_t seed = 0;
  std::vector<std::string> overrides;
  std::string status;              // completed | terminated | failed
  std::string termination_reason;  // from summary.json, or why the point failed
  std::optional<int> exit_code;    // of `haptex run`; none when it was killed or never started
  std::optional<int> signal;       // the signal that ended it
  bool time_limit_exceeded = false;
  double wall_time_s = 0.0;        // of the child process, measured by the sweep runner
  std::string host;
  std::string detail;  // for failures: the last lines of run.log, or the full validation message
  bool ok() const { return status == "completed" || status == "terminated"; }
};

std::string point_record_json(const PointRecord& record);
// @throws InputError naming `name_for_messages` when the text is not a point record.
PointRecord parse_point_record(const std::string& text, const std::string& name_for_messages);

// True when points/<id> exists (it is only ever created by renaming a finished temporary folder).
bool point_done(const SweepDir& dir, uint64_t id);

// Reads a file whole. @throws InputError when it cannot be read.
std::string read_text_file(const std::string& path);
// Writes through a temporary name, fsync and rename. @throws InputError.
void write_text_atomically(const std::string& path, const std::string& text);

// What points/ holds besides finished points: temporary folders by point id (e.g. left behind
// by a killed run) and entries that are neither (reported by merge).
struct PointsListing {
  std::vector<uint64_t> finished;                              // ids of points/<id>, sorted
  std::map<uint64_t, std::vector<std::string>> temporaries;   // id -> paths of <id>.tmp-*
  std::vector<std::string> strangers;                         // anything else, by name
};
PointsListing list_points(const SweepDir& dir);

// An exclusive flock() on DIR/locks/<id>.lock, released when destroyed (or when the process dies).
class PointLock {
 public:
  // Nothing when another process holds it. @throws InputError when the file cannot be opened.
  static std::optional<PointLock> try_acquire(const std::string& path);
  PointLock(PointLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  PointLock& operator=(PointLock&& other) noexcept;
  PointLock(const PointLock&) = delete;
  PointLock& operator=(const PointLock&) = delete;
  ~PointLock();

 private:
  explicit PointLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace haptex::sweep
