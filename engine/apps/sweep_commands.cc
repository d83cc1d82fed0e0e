#include "sweep_commands.h"

#include "core/errors.h"
#include "sweep/layout.h"
#include "sweep/merge.h"
#include "sweep/plan.h"
#include "sweep/pool.h"
#include "sweep/process.h"
#include "sweep/shard.h"
#include "sweep/slurm.h"
#include "sweep/text.h"
#include "report/report.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

namespace haptex {

namespace fs = std::filesystem;
using namespace haptex::sweep;

struct SweepCommands::State {
  CLI::App* sweep = nullptr;
  CLI::App* plan_cmd = nullptr;
  CLI::App* run_cmd = nullptr;
  CLI::App* merge_cmd = nullptr;
  CLI::App* submit_cmd = nullptr;

  std::string sweep_file, out_dir, dir, shard, progress = "auto";
  int jobs = 0;
  bool retry_failed = false;

  bool slurm = false, write_only = false;
  uint64_t array_limit = 1000, points_per_task = 1, max_running = 0;
  int cpus_per_task = 1;
  std::string partition, time;

  int do_plan() const;
  int do_run() const;
  int do_merge() const;
  int do_submit() const;
};

namespace {

constexpr size_t kListedInvalid = 10;

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

}  // namespace

SweepCommands::SweepCommands(CLI::App& app) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.sweep = app.add_subcommand("sweep", "parameter sweeps: plan a grid, run it locally or on Slurm, merge");
  s.sweep->require_subcommand(1);

  s.plan_cmd = s.sweep->add_subcommand("plan", "expand a sweep file into numbered points and validate each");
  s.plan_cmd->add_option("sweep", s.sweep_file, "sweep file (YAML)")->required();
  s.plan_cmd->add_option("--out", s.out_dir, "sweep directory to create (holds plan.json, points/, summary.csv)")
      ->required();

  s.run_cmd = s.sweep->add_subcommand("run", "run the points of a planned sweep that are not done yet");
  s.run_cmd->add_option("dir", s.dir, "sweep directory (from `sweep plan`)")->required();
  s.run_cmd->add_option("--jobs,-j", s.jobs, "points run at once (default: the usable CPUs)")
      ->check(CLI::Range(1, 100000));
  s.run_cmd->add_option("--shard", s.shard,
                    "run only the points with id % N == i (default: from SLURM_ARRAY_TASK_ID/COUNT, else all)");
  s.run_cmd->add_flag("--retry-failed", s.retry_failed, "run the shard's failed points again");
  s.run_cmd->add_option("--progress", s.progress, "auto (a line on a terminal, else a log line every 10 s), line, log, quiet")
      ->check(CLI::IsMember({"auto", "line", "log", "quiet"}));

  s.merge_cmd = s.sweep->add_subcommand("merge", "check every point is there and write summary.csv");
  s.merge_cmd->add_option("dir", s.dir, "sweep directory")->required();

  s.submit_cmd = s.sweep->add_subcommand("submit", "write (and submit) the sweep as Slurm job arrays plus a merge job");
  s.submit_cmd->add_option("dir", s.dir, "sweep directory (from `sweep plan`)")->required();
  s.submit_cmd->add_flag("--slurm", s.slurm, "submit to Slurm (the only scheduler so far)");
  s.submit_cmd->add_flag("--write-only", s.write_only, "write DIR/slurm/ but do not call sbatch");
  s.submit_cmd->add_option("--array-limit", s.array_limit, "tasks per array job; more are split (default 1000)")
      ->check(CLI::PositiveNumber);
  s.submit_cmd->add_option("--points-per-task", s.points_per_task, "points per array task (default 1)")
      ->check(CLI::PositiveNumber);
  s.submit_cmd->add_option("--cpus-per-task", s.cpus_per_task, "CPUs per task = its --jobs (default 1)")
      ->check(CLI::Range(1, 100000));
  s.submit_cmd->add_option("--max-running", s.max_running, "at most this many tasks at once (--array=...%N)");
  s.submit_cmd->add_option("--partition", s.partition, "Slurm partition");
  s.submit_cmd->add_option("--time", s.time, "time limit per array task, in Slurm's format (e.g. 2:00:00)");
}

SweepCommands::~SweepCommands() = default;

bool SweepCommands::parsed() const { return state_->sweep->parsed(); }

int SweepCommands::run() const {
  const State& s = *state_;
  if (s.plan_cmd->parsed()) return s.do_plan();
  if (s.run_cmd->parsed()) return s.do_run();
  if (s.merge_cmd->parsed()) return s.do_merge();
  return s.do_submit();
}

int SweepCommands::State::do_plan() const {
  SweepSpec spec = load_sweep_file(sweep_file);
  Plan plan = expand(spec);
  const size_t invalid = validate(plan);
  const std::string text = plan_json(plan);

  SweepDir d{out_dir};
  std::error_code ec;
  bool unchanged = false;
  if (fs::exists(d.plan_file(), ec)) {
    const std::string old = read_text_file(d.plan_file());
    unchanged = old == text;
    if (!unchanged && !list_points(d).finished.empty())
      throw UsageError(out_dir + " already holds results of a different plan; plan into a new --out folder "
                       "(or delete " + out_dir + ")");
  }
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("cannot create '" + out_dir + "': " + ec.message());
  if (!unchanged) {
    write_text_atomically(d.plan_file(), text);
    write_text_atomically(d.sweep_copy(), spec.source_text);
  }

  std::vector<std::string> sizes;
  for (const Axis& a : spec.axes) sizes.push_back(std::to_string(a.values.size()));
  std::printf("sweep %s: %zu points (%s values x %d repeat%s), base seed %llu\n", spec.name.c_str(),
              plan.points.size(), join(sizes, " x ").c_str(), spec.repeats, spec.repeats == 1 ? "" : "s",
              static_cast<unsigned long long>(spec.base_seed));
  std::printf("  experiment: %s\n", spec.experiment_path.c_str());
  for (const auto& [key, value] : spec.fixed) std::printf("  set %s=%s\n", key.c_str(), value.c_str());
  for (const Axis& a : spec.axes) {
    std::vector<std::string> values;
    for (const auto& v : a.values) values.push_back(v.size() == 1 ? v[0] : "(" + join(v, ", ") + ")");
    std::printf("  axis %s: %s\n", join(a.keys, " + ").c_str(), join(values, " | ").c_str());
  }
  if (!spec.metrics.empty()) std::printf("  metrics: %s\n", join(spec.metrics, ", ").c_str());
  for (const std::string& m : spec.metrics)
    if (m == "wall_time_s" || m == "real_time_factor")
      std::fprintf(stderr, "haptex sweep plan: warning: metric %s depends on wall time, so summary.csv will "
                   "differ from run to run (timing.csv has each point's wall time)\n", m.c_str());
  std::printf("  time limit per point: %s s\n", format_number(spec.time_limit_s).c_str());
  std::printf("  %zu valid, %zu invalid\n", plan.points.size() - invalid, invalid);
  size_t listed = 0;
  for (const Point& p : plan.points) {
    if (p.valid || listed == kListedInvalid) continue;
    ++listed;
    std::printf("  invalid point %llu (%s): %s\n", static_cast<unsigned long long>(p.id),
                join(p.values, ", ").c_str(), first_line(p.error).c_str());
  }
  if (listed < invalid) std::printf("  ... and %zu more invalid points (see plan.json)\n", invalid - listed);
  std::printf("%s %s\n", unchanged ? "plan unchanged:" : "plan written:", d.plan_file().c_str());
  if (invalid == plan.points.size()) {
    std::fprintf(stderr, "haptex sweep plan: every point is invalid; fix the experiment or the axes\n");
    return kExitInvalidConfig;
  }
  return kExitOk;
}

int SweepCommands::State::do_run() const {
  RunOptions options;
  options.jobs = jobs;
  if (!shard.empty()) {
    options.shard = parse_shard(shard);
  } else if (const auto from_env = shard_from_environment()) {
    options.shard = *from_env;
  }
  options.retry_failed = retry_failed;
  options.progress = progress == "line"    ? Progress::line
                     : progress == "log"   ? Progress::log
                     : progress == "quiet" ? Progress::quiet
                                           : Progress::automatic;
  return run_sweep(dir, options).exit_code();
}

int SweepCommands::State::do_merge() const {
  const MergeReport r = merge_sweep(dir);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "sweep merge: warning: %s\n", w.c_str());
  for (const std::string& p : r.problems) std::fprintf(stderr, "sweep merge: %s\n", p.c_str());
  if (!r.missing.empty())
    std::fprintf(stderr, "sweep merge: %zu of %zu points missing: %s\n", r.missing.size(), r.points,
                 id_ranges(r.missing).c_str());
  if (r.unfinished_temporaries)
    std::fprintf(stderr, "sweep merge: %zu unfinished temporary folder%s in points/ ignored\n",
                 r.unfinished_temporaries, r.unfinished_temporaries == 1 ? "" : "s");
  if (!r.written) {
    std::fprintf(stderr, "sweep merge: summary.csv not written; run `haptex sweep run %s` to finish the sweep\n",
                 dir.c_str());
    return r.exit_code();
  }
  std::printf("merged %zu points (%zu ok, %zu failed): %s\n", r.points, r.ok, r.failed,
              SweepDir{dir}.summary_csv().c_str());
  try {  // summary.csv is the result; its HTML view failing is only a warning
    report::write_sweep_report(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep merge: warning: sweep.html not written: %s\n", e.what());
  }
  return r.exit_code();
}

int SweepCommands::State::do_submit() const {
  if (!slurm) throw UsageError("sweep submit: say which scheduler: --slurm (the only one so far)");
  SlurmOptions options;
  options.array_limit = array_limit;
  options.points_per_task = points_per_task;
  options.cpus_per_task = cpus_per_task;
  options.max_running = max_running;
  options.partition = partition;
  options.time = time;
  options.executable = self_executable();
  const SlurmFiles files = write_slurm_files(dir, options);
  std::printf("%llu points in %llu array task%s (%zu array job%s): %s\n",
              static_cast<unsigned long long>(files.layout.points),
              static_cast<unsigned long long>(files.layout.tasks), files.layout.tasks == 1 ? "" : "s",
              files.layout.arrays.size(), files.layout.arrays.size() == 1 ? "" : "s", files.sweep_script.c_str());
  if (write_only) {
    std::printf("merge job script: %s\nsubmit with: %s\n", files.merge_script.c_str(), files.submit_script.c_str());
    return kExitOk;
  }
  const SlurmJobs submitted = submit_slurm(dir, files);
  for (size_t i = 0; i < submitted.array_job_ids.size(); ++i) {
    const ArrayChunk& c = files.layout.arrays[i];
    std::printf("array job %s: shards %llu-%llu of %llu\n", submitted.array_job_ids[i].c_str(),
                static_cast<unsigned long long>(c.offset), static_cast<unsigned long long>(c.offset + c.count - 1),
                static_cast<unsigned long long>(files.layout.tasks));
  }
  std::printf("merge job %s: after %s\n", submitted.merge_job_id.c_str(), join(submitted.array_job_ids, ", ").c_str());
  return kExitOk;
}

}  // namespace haptex
