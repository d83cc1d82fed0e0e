// The sweep library without running anything: the sweep file, grid expansion and seeds, shards,
// plan.json, the summary's formatting and the Slurm layout and scripts.
#include "sweep_support.h"

#include "core/errors.h"
#include "core/rng.h"
#include "sweep/layout.h"
#include "sweep/merge.h"
#include "sweep/plan.h"
#include "sweep/shard.h"
#include "sweep/slurm.h"
#include "sweep/text.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace haptex::sweep {
namespace {

using ::testing::HasSubstr;

const std::string kExperiments = std::string(HAPTEX_SOURCE_DIR) + "/experiments";

SweepSpec parse(const std::string& text) { return parse_sweep(text, "s.yaml", kExperiments); }

std::string config_error(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepFile, ExpandsTheFullGridFirstAxisSlowestWithRepeatsFastest) {
  const Plan plan = expand(parse(R"(
name: g
experiment: hold_ball.yaml
base_seed: 42
repeats: 2
set: {duration_s: 0.5}
axes:
  - {key: object.radius_m, values: [0.02, 0.03]}
  - {key: controller.plugin, values: [a.b, c.d, e.f]}
metrics: [steps]
)"));
  ASSERT_EQ(plan.points.size(), 12u);
  EXPECT_EQ(plan.columns, (std::vector<std::string>{"object.radius_m", "controller.plugin"}));
  EXPECT_EQ(plan.spec.experiment_path, kExperiments + "/hold_ball.yaml");
  for (uint64_t i = 0; i < 12; ++i) {
    const Point& p = plan.points[i];
    EXPECT_EQ(p.id, i);
    EXPECT_EQ(p.seed, derive_seed(42, i));
    EXPECT_EQ(p.repeat, static_cast<int>(i % 2));
  }
  // the plugin choice first, so that params set by the sweep are not dropped by choosing it
  EXPECT_EQ(plan.points[0].overrides,
            (std::vector<std::string>{"controller.plugin=a.b", "duration_s=0.5", "object.radius_m=0.02"}));
  EXPECT_EQ(plan.points[1].overrides, plan.points[0].overrides);  // a repeat: same point, new seed
  EXPECT_EQ(plan.points[2].values, (std::vector<std::string>{"0.02", "c.d"}));
  EXPECT_EQ(plan.points[6].values, (std::vector<std::string>{"0.03", "a.b"}));
  EXPECT_EQ(plan.points[11].values, (std::vector<std::string>{"0.03", "e.f"}));
}

TEST(SweepFile, ZippedAxesSequencesAndLinspace) {
  const Plan plan = expand(parse(R"(
experiment: hold_ball.yaml
base_seed: 1
axes:
  - keys: [hand.left.joint_min_deg, hand.right.joint_max_deg]
    values: [[[-15, -140, -100], [15, 140, 100]], [[5,-100,-60], [-5,100,60]]]
  - {key: controller.params.normal_force_N, linspace: {from: 0.1, to: 0.3, count: 3}}
  - {key: name, values: ["with space"]}
)"));
  EXPECT_EQ(plan.spec.name, "s");  // the file's stem
  ASSERT_EQ(plan.points.size(), 6u);
  EXPECT_EQ(plan.columns.size(), 4u);
  EXPECT_EQ(plan.points[0].values[0], "[-15, -140, -100]");
  EXPECT_EQ(plan.points[0].values[1], "[15, 140, 100]");
  EXPECT_EQ(plan.points[5].overrides[0], "hand.left.joint_min_deg=[5, -100, -60]");
  EXPECT_EQ(plan.points[0].values[2], "0.1");
  EXPECT_EQ(plan.points[1].values[2], "0.2");
  EXPECT_EQ(plan.points[2].values[2], "0.3");
  EXPECT_EQ(plan.points[0].values[3], "\"with space\"");  // quoted stays quoted for --set
}

TEST(SweepFile, ReportsEveryProblemAtOnceWithItsLocation) {
  const std::string e = config_error(R"(
experiment: hold_ball.yaml
repeat: 2
axes:
  - {key: seed, values: [1, 2]}
  - {keys: [a.b, c.d], values: [[1, 2], [3]]}
  - {key: object.radius_m, valeus: [1]}
  - {key: object.radius_m, values: [1]}
metrics: [bad path!]
)");
  EXPECT_THAT(e, HasSubstr("s.yaml:3:1: repeat: unknown key (did you mean 'repeats'?)"));
  EXPECT_THAT(e, HasSubstr("base_seed: missing"));
  EXPECT_THAT(e, HasSubstr("'seed' cannot be set"));
  EXPECT_THAT(e, HasSubstr("axes[1].values: each value of a zipped axis is a sequence of 2 values"));
  EXPECT_THAT(e, HasSubstr("axes[2].valeus: unknown key (did you mean 'values'?)"));
  EXPECT_THAT(e, HasSubstr("'bad path!' is not a dotted path"));
}

TEST(SweepFile, AKeyTwiceAndAMissingExperimentAreErrors) {
  EXPECT_THAT(config_error("experiment: hold_ball.yaml\nbase_seed: 1\nset: {duration_s: 1}\n"
                           "axes: [{key: duration_s, values: [1]}]\n"),
              HasSubstr("'duration_s' is given twice"));
  EXPECT_THROW(parse("experiment: nowhere.yaml\nbase_seed: 1\naxes: [{key: a.b, values: [1]}]\n"), InputError);
  EXPECT_THROW(load_sweep_file("/nonexistent/sweep.yaml"), InputError);
}

TEST(SweepPlan, ValidationMarksBadPointsAndKeepsThem) {
  Plan plan = expand(parse(R"(
experiment: hold_ball.yaml
base_seed: 1
axes:
  - {key: object.friction_static, values: [1.0, -1]}
  - {key: controller.params.normal_force_N, values: [0.3, 99]}
)"));
  EXPECT_EQ(validate(plan), 3u);
  EXPECT_TRUE(plan.points[0].valid);
  EXPECT_FALSE(plan.points[1].valid);  // normal_force_N out of the plugin's range
  EXPECT_THAT(plan.points[1].error, HasSubstr("controller.params.normal_force_N"));
  EXPECT_FALSE(plan.points[2].valid);  // negative friction
  EXPECT_THAT(plan.points[2].error, HasSubstr("object.friction_static"));
}

TEST(SweepPlan, JsonRoundTrip) {
  Plan plan = expand(parse(R"(
experiment: hold_ball.yaml
base_seed: 18446744073709551615
set: {duration_s: 0.1}
axes: [{keys: [object.friction_static, object.friction_kinetic], values: [[1, 1], [2, 1]]}]
metrics: [a.b, c]
time_limit_s: 2.5
)"));
  plan.points[1].valid = false;
  plan.points[1].error = "line one\nline two";
  const std::string text = plan_json(plan);
  const Plan back = parse_plan_json(text, "plan.json");
  EXPECT_EQ(plan_json(back), text);
  EXPECT_EQ(back.spec.base_seed, 18446744073709551615ull);
  EXPECT_EQ(back.points[1].error, "line one\nline two");
  EXPECT_THROW(parse_plan_json("{}", "plan.json"), InputError);
  EXPECT_THROW(parse_plan_json("not json", "plan.json"), InputError);
}

TEST(SweepShard, ParsesAndMapsPoints) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_TRUE(s.contains(7));
  EXPECT_FALSE(s.contains(8));
  for (const char* bad : {"5/5", "1", "a/2", "0/0", "-1/2", "1/2/3", ""})
    EXPECT_THROW(parse_shard(bad), UsageError) << bad;

  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  EXPECT_FALSE(shard_from_environment());
  ::setenv("SLURM_ARRAY_TASK_ID", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);  // --array=1-4
  ASSERT_TRUE(shard_from_environment());
  EXPECT_EQ(shard_from_environment()->str(), "3/4");
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  EXPECT_THROW(shard_from_environment(), UsageError);  // 4 of 4 tasks indexed from 0
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
}

TEST(SweepText, FormatsDeterministically) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-5), "1e-05");
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(0.30000000000000004), "0.30000000000000004");
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(one_line("a\n  b\n\nc\n"), "a | b | c");
  EXPECT_EQ(id_ranges({0, 1, 2, 5, 7, 8}), "0-2, 5, 7-8");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("0x10"));
  EXPECT_FALSE(parse_number("1."));
  EXPECT_EQ(parse_number("-2.5e3").value_or(0), -2500.0);
}

TEST(SweepMerge, SummaryCsvTextIsAPureFunctionOfPlanRecordsAndSummaries) {
  Plan plan = expand(parse(R"(
experiment: hold_ball.yaml
base_seed: 1
axes: [{key: controller.plugin, values: [x.y, "a,b"]}]
metrics: [hold.force_balance_rel_error, steps, name, missing.metric, flag]
)"));
  std::vector<PointRecord> records(2);
  records[0].status = "completed";
  records[0].termination_reason = "duration reached";
  records[1].status = "failed";
  records[1].termination_reason = "line one\nline, two";
  const std::vector<std::string> summaries = {
      R"({"hold": {"force_balance_rel_error": 0.1}, "steps": 200, "name": "n", "flag": true})", ""};
  const std::string csv = summary_csv_text(plan, records, summaries);
  EXPECT_EQ(csv,
            "id,controller.plugin,repeat,seed,status,termination_reason,hold.force_balance_rel_error,steps,name,"
            "missing.metric,flag,path\n"
            "0,x.y,0," + std::to_string(derive_seed(1, 0)) + ",completed,duration reached,0.1,200,n,,true,points/0\n"
            "1,\"\"\"a,b\"\"\",0," + std::to_string(derive_seed(1, 1)) + ",failed,\"line one | line, two\",,,,,,points/1\n");
}

TEST(SweepSlurm, SplitsLargeArraysAndBatchesPoints) {
  SlurmOptions o;
  o.array_limit = 1000;
  SlurmLayout l = slurm_layout(2500, o);
  EXPECT_EQ(l.tasks, 2500u);
  ASSERT_EQ(l.arrays.size(), 3u);
  EXPECT_EQ(l.arrays[2].offset, 2000u);
  EXPECT_EQ(l.arrays[2].count, 500u);
  o.points_per_task = 4;
  l = slurm_layout(2500, o);
  EXPECT_EQ(l.tasks, 625u);
  EXPECT_EQ(l.arrays.size(), 1u);
  o.points_per_task = 0;
  EXPECT_THROW(slurm_layout(10, o), UsageError);
}

TEST(SweepSlurm, WritesTheArrayAndMergeScripts) {
  test::TempDir tmp("slurm_scripts");
  const std::string dir = tmp / "sweep";
  std::filesystem::create_directories(dir);
  const Plan plan = expand(parse("experiment: hold_ball.yaml\nbase_seed: 1\n"
                                 "axes: [{key: duration_s, linspace: {from: 0.1, to: 0.5, count: 5}}]\n"));
  write_text_atomically(dir + "/plan.json", plan_json(plan));
  SlurmOptions o;
  o.array_limit = 2;
  o.points_per_task = 1;
  o.cpus_per_task = 3;
  o.max_running = 2;
  o.partition = "debug";
  o.time = "0:10:00";
  o.executable = "/opt/haptex/bin/haptex";
  const SlurmFiles f = write_slurm_files(dir, o);
  EXPECT_EQ(f.layout.tasks, 5u);
  ASSERT_EQ(f.array_commands.size(), 3u);  // 2 + 2 + 1 tasks
  EXPECT_EQ(f.array_commands[0],
            (std::vector<std::string>{"sbatch", "--parsable", "--array=0-1%2", f.sweep_script, "0", "5"}));
  EXPECT_EQ(f.array_commands[2],
            (std::vector<std::string>{"sbatch", "--parsable", "--array=0-0%2", f.sweep_script, "4", "5"}));
  const std::string s = test::read_file(f.sweep_script);
  EXPECT_THAT(s, HasSubstr("#SBATCH --cpus-per-task=3\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --partition=debug\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --time=0:10:00\n"));
  EXPECT_THAT(s, HasSubstr("'/opt/haptex/bin/haptex' sweep run '" + dir +
                           "' --shard \"$shard/$tasks\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\""));
  EXPECT_THAT(test::read_file(f.merge_script), HasSubstr("exec '/opt/haptex/bin/haptex' sweep merge '" + dir + "'"));
  EXPECT_THAT(test::read_file(f.submit_script), HasSubstr("--dependency=afterok$ids"));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/slurm/logs"));
}

}  // namespace
}  // namespace haptex::sweep
