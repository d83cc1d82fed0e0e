#include "sweep/slurm.h"

#include "core/errors.h"
#include "sweep/layout.h"
#include "sweep/plan.h"
#include "sweep/process.h"
#include "sweep/text.h"

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <filesystem>

namespace haptex::sweep {

namespace fs = std::filesystem;

SlurmLayout slurm_layout(uint64_t points, const SlurmOptions& options) {
  if (options.array_limit == 0) throw UsageError("--array-limit must be at least 1");
  if (options.points_per_task == 0) throw UsageError("--points-per-task must be at least 1");
  if (options.cpus_per_task < 1) throw UsageError("--cpus-per-task must be at least 1");
  SlurmLayout layout;
  layout.points = points;
  layout.tasks = (points + options.points_per_task - 1) / options.points_per_task;
  for (uint64_t offset = 0; offset < layout.tasks; offset += options.array_limit)
    layout.arrays.push_back({offset, std::min(options.array_limit, layout.tasks - offset)});
  return layout;
}

namespace {

std::string job_name(const std::string& name) {
  std::string out = "haptex-";
  for (char c : name) out += (c == ' ' || c == '\'' || c == '"') ? '_' : c;
  return out;
}

void write_script(const std::string& path, const std::string& text) {
  write_text_atomically(path, text);
  ::chmod(path.c_str(), 0755);
}

std::string join_quoted(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) out += (out.empty() ? "" : " ") + shell_quote(a);
  return out;
}

}  // namespace

SlurmFiles write_slurm_files(const std::string& dir_arg, const SlurmOptions& options) {
  SweepDir dir{fs::absolute(dir_arg).lexically_normal().string()};
  while (dir.root.size() > 1 && dir.root.back() == '/') dir.root.pop_back();
  const Plan plan = parse_plan_json(read_text_file(dir.plan_file()), dir.plan_file());
  if (plan.points.empty()) throw UsageError(dir.plan_file() + ": the plan has no points");
  SlurmFiles files;
  files.layout = slurm_layout(plan.points.size(), options);
  const std::string slurm = dir.slurm_dir();
  std::error_code ec;
  fs::create_directories(slurm + "/logs", ec);
  if (ec) throw InputError("cannot create '" + slurm + "/logs': " + ec.message());
  const std::string exe = options.executable.empty() ? self_executable() : options.executable;

  std::string common;
  if (!options.partition.empty()) common += "#SBATCH --partition=" + options.partition + "\n";

  files.sweep_script = slurm + "/sweep.sbatch";
  std::string s = "#!/bin/bash\n";
  s += "#SBATCH --job-name=" + job_name(plan.spec.name) + "\n";
  s += "#SBATCH --output=" + slurm + "/logs/task-%A_%a.out\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_task) + "\n";
  if (!options.time.empty()) s += "#SBATCH --time=" + options.time + "\n";
  s += common;
  s += "# Written by `haptex sweep submit --slurm`. One array task runs one shard of the sweep:\n"
       "# the points whose id % TASKS == OFFSET + SLURM_ARRAY_TASK_ID. Arguments: OFFSET TASKS.\n"
       "# A task whose points failed still exits 0: the failures are recorded in their point.json\n"
       "# and in summary.csv. Any other non-zero exit (usage, interrupted) fails the task.\n";
  s += "set -u\n";
  s += "offset=\"${1:?offset}\"\n";
  s += "tasks=\"${2:?tasks}\"\n";
  s += "shard=$((offset + SLURM_ARRAY_TASK_ID))\n";
  s += shell_quote(exe) + " sweep run " + shell_quote(dir.root) +
       " --shard \"$shard/$tasks\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  s += "rc=$?\n";
  s += "if [ \"$rc\" -eq 1 ]; then exit 0; fi\n";
  s += "exit \"$rc\"\n";
  write_script(files.sweep_script, s);

  files.merge_script = slurm + "/merge.sbatch";
  std::string m = "#!/bin/bash\n";
  m += "#SBATCH --job-name=" + job_name(plan.spec.name) + "-merge\n";
  m += "#SBATCH --output=" + slurm + "/logs/merge-%j.out\n";
  m += "#SBATCH --cpus-per-task=1\n";
  m += "#SBATCH --kill-on-invalid-dep=yes\n";  // a failed task: cancel the merge, do not keep it pending
  m += common;
  m += "# Written by `haptex sweep submit --slurm`: merges the points into summary.csv once every\n"
       "# array task has ended (submitted with --dependency=afterok on the array jobs). When a task\n"
       "# fails (e.g. it hit --time), Slurm cancels this job; submit again to finish the sweep (the\n"
       "# points already done are skipped).\n";
  m += "exec " + shell_quote(exe) + " sweep merge " + shell_quote(dir.root) + "\n";
  write_script(files.merge_script, m);

  const std::string tasks = std::to_string(files.layout.tasks);
  for (const ArrayChunk& chunk : files.layout.arrays) {
    std::string array = "--array=0-" + std::to_string(chunk.count - 1);
    if (options.max_running > 0) array += "%" + std::to_string(options.max_running);
    files.array_commands.push_back(
        {"sbatch", "--parsable", array, files.sweep_script, std::to_string(chunk.offset), tasks});
  }
  files.merge_command = {"sbatch", "--parsable", files.merge_script};

  files.submit_script = slurm + "/submit.sh";
  std::string sub = "#!/bin/bash\n";
  sub += "# Submits the sweep's array job(s) and then the merge job, as `haptex sweep submit --slurm`\n"
         "# does. " + std::to_string(plan.points.size()) + " points in " + tasks + " tasks (" +
         std::to_string(files.layout.arrays.size()) + " array job(s)).\n";
  sub += "set -euo pipefail\n";
  sub += "ids=\"\"\n";
  for (const auto& cmd : files.array_commands) {
    sub += "id=$(" + join_quoted(cmd) + ")\n";
    sub += "ids=\"$ids:${id%%;*}\"\n";
    sub += "echo \"array job ${id%%;*}\"\n";
  }
  sub += "merge=$(sbatch --parsable \"--dependency=afterok$ids\" " + shell_quote(files.merge_script) + ")\n";
  sub += "echo \"merge job ${merge%%;*}\"\n";
  write_script(files.submit_script, sub);
  return files;
}

namespace {

std::string submit_one(const std::vector<std::string>& argv) {
  const Captured r = run_captured(argv);
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r' || out.back() == ' ')) out.pop_back();
  if (r.exit_code == 127)
    throw InputError("sbatch not found: install Slurm's client (Debian: slurm-client) or use --write-only");
  // --parsable prints "jobid" or "jobid;cluster" on the last line
  const size_t nl = out.rfind('\n');
  std::string last = nl == std::string::npos ? out : out.substr(nl + 1);
  last = last.substr(0, last.find(';'));
  if (r.exit_code != 0 || !parse_unsigned(last))
    throw InputError("sbatch refused the job (exit " + std::to_string(r.exit_code) + "): " + one_line(out) +
                     "\n  command: " + join_quoted(argv));
  return last;
}

}  // namespace

SlurmJobs submit_slurm(const std::string& dir_arg, const SlurmFiles& files) {
  SweepDir dir{fs::absolute(dir_arg).lexically_normal().string()};
  SlurmJobs jobs;
  for (const auto& cmd : files.array_commands) jobs.array_job_ids.push_back(submit_one(cmd));
  std::string dependency = "--dependency=afterok";
  for (const std::string& id : jobs.array_job_ids) dependency += ":" + id;
  std::vector<std::string> merge = files.merge_command;
  merge.insert(merge.begin() + 2, dependency);
  jobs.merge_job_id = submit_one(merge);
  nlohmann::json j = {{"array_jobs", jobs.array_job_ids}, {"merge_job", jobs.merge_job_id},
                      {"tasks", files.layout.tasks}, {"points", files.layout.points}};
  write_text_atomically(dir.slurm_dir() + "/jobs.json", j.dump(2) + "\n");
  return jobs;
}

}  // namespace haptex::sweep
