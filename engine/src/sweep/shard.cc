#include "sweep/shard.h"

#include "core/errors.h"
#include "sweep/text.h"

#include <cstdlib>

namespace haptex::sweep {

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto index = slash == std::string::npos ? std::nullopt : parse_unsigned(text.substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : parse_unsigned(text.substr(slash + 1));
  if (!index || !count || *count == 0 || *index >= *count)
    throw UsageError("--shard '" + text + "': expected i/N with 0 <= i < N, e.g. 0/4");
  return Shard{*index, *count};
}

std::optional<Shard> shard_from_environment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const auto i = parse_unsigned(id), n = parse_unsigned(count);
  const auto m = min ? parse_unsigned(min) : std::optional<uint64_t>(0);
  if (!i || !n || !m || *n == 0 || *i < *m || *i - *m >= *n)
    throw UsageError(std::string("SLURM_ARRAY_TASK_ID=") + id + " with SLURM_ARRAY_TASK_COUNT=" + count +
                     (min ? std::string(" and SLURM_ARRAY_TASK_MIN=") + min : std::string()) +
                     " is not a shard; submit a contiguous array (sbatch --array=0-K) or pass --shard i/N");
  return Shard{*i - *m, *n};
}

}  // namespace haptex::sweep
