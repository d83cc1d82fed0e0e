// `sweep merge`: one summary.csv for the whole sweep.
//
// Checks that every planned point is present exactly once (points/<id> with a point.json that
// names the same id, seed and overrides as the plan) and writes
//   DIR/summary.csv  id, each axis column, repeat, seed, status, termination_reason, each metric,
//                    path — one row per point sorted by id. Deterministic: the same bytes
//                    whatever the shard count, job count, order or machine that produced the
//                    points (no absolute paths, no times; numbers in shortest round-trip form).
//   DIR/timing.csv   id, wall_time_s, host — how long each point took where (not deterministic,
//                    hence not in summary.csv).
// A metric is a dotted path into the point's summary.json; a number is written in shortest
// round-trip form, a string as is, true/false, and an absent or null value as an empty cell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace haptex::sweep {

struct Plan;
struct PointRecord;

struct MergeReport {
  size_t points = 0;
  size_t ok = 0;
  size_t failed = 0;
  std::vector<uint64_t> missing;      // planned ids without a finished point
  std::vector<std::string> problems;  // points that do not match the plan (merge refuses)
  std::vector<std::string> warnings;  // other entries in points/ (ignored)
  size_t unfinished_temporaries = 0;  // <id>.tmp-* folders (ignored; a running or killed run)
  bool written = false;               // summary.csv and timing.csv were written
  int exit_code() const;              // 0 written; 1 points missing or not matching the plan
};

// @throws InputError when DIR holds no readable plan.
MergeReport merge_sweep(const std::string& dir);

// summary.csv's text from the plan, the records (records[i] of point i) and each point's
// summary.json text ("" when it has none). Pure; exposed for tests.
std::string summary_csv_text(const Plan& plan, const std::vector<PointRecord>& records,
                             const std::vector<std::string>& summaries);

}  // namespace haptex::sweep
