// Which points one `sweep run` takes: shard i/N holds the points whose id % N == i.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace haptex::sweep {

struct Shard {
  uint64_t index = 0;
  uint64_t count = 1;
  bool contains(uint64_t point_id) const { return point_id % count == index; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "i/N" with 0 <= i < N. @throws UsageError (exit 2) otherwise.
Shard parse_shard(const std::string& text);

// From Slurm's array variables: SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN when set) over
// SLURM_ARRAY_TASK_COUNT; nothing when they are not set. @throws UsageError when they are set but
// do not make a shard (e.g. an array with a step).
std::optional<Shard> shard_from_environment();

}  // namespace haptex::sweep
