// `sweep submit --slurm`: the sweep as Slurm job arrays plus a merge job.
//
//   DIR/slurm/sweep.sbatch   one array task = one shard: `haptex sweep run DIR --shard
//                            $((OFFSET + SLURM_ARRAY_TASK_ID))/TASKS --jobs $SLURM_CPUS_PER_TASK`
//                            (arguments OFFSET TASKS), so a task runs about points_per_task
//                            points; a task whose points merely failed exits 0 (they are recorded)
//   DIR/slurm/merge.sbatch   `haptex sweep merge DIR`, submitted with --dependency=afterok:<ids>
//   DIR/slurm/submit.sh      the sbatch commands, for submitting by hand after --write-only
//   DIR/slurm/logs/          the jobs' output (task-<array job>_<task>.out, merge-<job>.out)
//   DIR/slurm/jobs.json      the submitted job ids (after a submission)
// More tasks than `array_limit` (Slurm's MaxArraySize defaults to 1001, sites often cap lower)
// are split into several arrays of at most `array_limit` tasks, each indexed from 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace haptex::sweep {

struct SlurmOptions {
  uint64_t array_limit = 1000;   // tasks per array
  uint64_t points_per_task = 1;  // points per array task (they share the task's CPUs)
  int cpus_per_task = 1;         // --cpus-per-task and the task's --jobs
  uint64_t max_running = 0;      // --array=...%N throttle; 0: none
  std::string partition;         // --partition, when given
  std::string time;              // --time per array task, when given (Slurm's format)
  std::string executable;        // the haptex binary the jobs run (absolute)
};

struct ArrayChunk {
  uint64_t offset = 0;  // shard index of the chunk's task 0
  uint64_t count = 0;   // tasks in this array
};

struct SlurmLayout {
  uint64_t points = 0;
  uint64_t tasks = 0;  // = shard count
  std::vector<ArrayChunk> arrays;
};

// @throws UsageError for a zero limit or batch size.
SlurmLayout slurm_layout(uint64_t points, const SlurmOptions& options);

struct SlurmFiles {
  std::string sweep_script;
  std::string merge_script;
  std::string submit_script;
  SlurmLayout layout;
  std::vector<std::vector<std::string>> array_commands;  // sbatch argv per array
  std::vector<std::string> merge_command;                // sbatch argv without the dependency
};

// Writes DIR/slurm/{sweep,merge}.sbatch, submit.sh and logs/. DIR is made absolute.
// @throws InputError when DIR holds no plan; UsageError for bad options.
SlurmFiles write_slurm_files(const std::string& dir, const SlurmOptions& options);

struct SlurmJobs {
  std::vector<std::string> array_job_ids;
  std::string merge_job_id;
};

// Runs the sbatch commands (sbatch --parsable) and writes DIR/slurm/jobs.json.
// @throws InputError when sbatch is missing or refuses a job (its message included).
SlurmJobs submit_slurm(const std::string& dir, const SlurmFiles& files);

}  // namespace haptex::sweep
