// Local sweeps through the real `haptex` executable: the process pool against separate shards,
// a sweep killed with SIGKILL and resumed, SIGINT, failing points and the per-point time limit.
#include "sweep_support.h"

#include "core/rng.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

namespace haptex::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json json_file(const std::string& path) { return nlohmann::json::parse(read_file(path)); }

TEST(LocalSweep, PoolAndSeparateShardsMergeToTheSameBytes) {
  TempDir tmp("pool_vs_shards");
  const std::string pooled = tmp / "pooled", sharded = tmp / "sharded";
  for (const std::string& d : {pooled, sharded}) {
    const CommandResult r = haptex("sweep plan " + quote(kSweepData + "/grid.yaml") + " --out " + quote(d));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("6 points (2 x 3 values x 1 repeat)"), std::string::npos) << r.output;
  }

  CommandResult r = haptex("sweep run " + quote(pooled) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;

  r = haptex("sweep run " + quote(sharded) + " --shard 1/2 --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("shard 1/2: 3 points, 0 done before, 3 to run"), std::string::npos) << r.output;
  // Half the sweep: merge refuses and names what is missing.
  r = haptex("sweep merge " + quote(sharded));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("3 of 6 points missing: 0, 2, 4"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(sharded + "/summary.csv"));

  // The other shard through Slurm's variables, as an array task would get it.
  r = haptex("sweep run " + quote(sharded) + " --jobs 1",
             "SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("shard 0/2: 3 points"), std::string::npos) << r.output;

  for (const std::string& d : {pooled, sharded}) {
    r = haptex("sweep merge " + quote(d));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("merged 6 points (6 ok, 0 failed)"), std::string::npos) << r.output;
  }
  const std::string a = read_file(pooled + "/summary.csv"), b = read_file(sharded + "/summary.csv");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find(tmp.str()), std::string::npos) << "no absolute paths in summary.csv";

  const auto rows = read_csv_cells(pooled + "/summary.csv");
  ASSERT_EQ(rows.size(), 7u);
  const std::vector<std::string> header = {"id", "object.friction_static", "object.friction_kinetic",
                                           "controller.params.normal_force_N", "repeat", "seed", "status",
                                           "termination_reason", "hold.force_balance_rel_error",
                                           "object_max_drift_m", "steps", "controller.name",
                                           "hold.tip_normal_force_N.left.mean", "path"};
  EXPECT_EQ(rows[0], header);
  const std::vector<std::string> friction = {"0.5", "0.5", "0.5", "1.0", "1.0", "1.0"};
  const std::vector<std::string> force = {"0.2", "0.25", "0.3", "0.2", "0.25", "0.3"};
  for (size_t i = 0; i < 6; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[0], std::to_string(i));
    EXPECT_EQ(row[1], friction[i]);  // first axis slowest
    EXPECT_EQ(row[3], force[i]);
    EXPECT_EQ(row[5], std::to_string(derive_seed(7, i)));  // from (base seed, id), never the shard
    EXPECT_EQ(row[6], "completed");
    EXPECT_EQ(row[10], "200");
    EXPECT_EQ(row[11], "haptex.controller.hold_impedance");
    EXPECT_EQ(row[13], "points/" + std::to_string(i));
    // The point ran with its seed and its overrides.
    const nlohmann::json s = json_file(pooled + "/points/" + std::to_string(i) + "/summary.json");
    EXPECT_EQ(s["seed"].get<uint64_t>(), derive_seed(7, i));
    EXPECT_DOUBLE_EQ(std::stod(row[8]), s["hold"]["force_balance_rel_error"].get<double>());
  }
  // Wall times are kept, but apart from the deterministic summary.
  EXPECT_EQ(read_csv_cells(pooled + "/timing.csv").size(), 7u);

  // Running a finished sweep again runs nothing and changes nothing.
  const std::string before = read_file(pooled + "/points/3/point.json");
  r = haptex("sweep run " + quote(pooled) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("6 done before, 0 to run"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(pooled + "/points/3/point.json"), before);
}

TEST(LocalSweep, KilledWithSigkillResumesWithNothingLostAndNothingRunTwice) {
  TempDir tmp("sigkill");
  const std::string dir = tmp / "sweep";
  CommandResult r = haptex("sweep plan " + quote(kSweepData + "/long.yaml") + " --out " + quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const pid_t pid = spawn_in_own_group({kHaptex, "sweep", "run", dir, "--jobs", "2"}, tmp / "first.log");
  // Kill it once two points are finished and others are running.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  PointsOnDisk seen;
  while (std::chrono::steady_clock::now() < give_up) {
    seen = points_on_disk(dir);
    if (seen.finished.size() >= 2 && !seen.temporaries.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(seen.finished.size(), 2u) << read_file(tmp / "first.log");
  ASSERT_LT(seen.finished.size(), 6u) << "the sweep finished before it could be killed";
  ASSERT_EQ(::kill(-pid, SIGKILL), 0);
  ASSERT_EQ(wait_for(pid, 10), 128 + SIGKILL);

  const PointsOnDisk killed = points_on_disk(dir);
  EXPECT_FALSE(killed.temporaries.empty()) << "a killed sweep leaves its running points as temporaries";
  std::map<std::string, std::string> records;
  for (const std::string& id : killed.finished) records[id] = read_file(dir + "/points/" + id + "/point.json");

  // The temporaries are not results: merge says what is missing.
  r = haptex("sweep merge " + quote(dir));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unfinished temporary folder"), std::string::npos) << r.output;

  r = haptex("sweep run " + quote(dir) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(killed.finished.size()) + " done before, " +
                          std::to_string(6 - killed.finished.size()) + " to run"),
            std::string::npos)
      << r.output;

  const PointsOnDisk resumed = points_on_disk(dir);
  EXPECT_EQ(resumed.finished, (std::vector<std::string>{"0", "1", "2", "3", "4", "5"}));
  EXPECT_TRUE(resumed.temporaries.empty());
  for (const std::string& id : resumed.finished) {
    const std::string p = dir + "/points/" + id;
    for (const char* f : {"config.resolved.yaml", "summary.json", "timeseries.csv", "events.jsonl", "run.log",
                          "point.json"})
      EXPECT_TRUE(fs::is_regular_file(p + "/" + f)) << p << "/" << f;
    const nlohmann::json s = json_file(p + "/summary.json");
    EXPECT_EQ(s["status"], "completed") << p;
    EXPECT_EQ(s["steps"], 20000) << p;
    EXPECT_EQ(json_file(p + "/point.json")["status"], "completed") << p;
    // one trial_end in events.jsonl: the folder holds exactly one run
    const std::string events = read_file(p + "/events.jsonl");
    EXPECT_EQ(events.find("trial_end"), events.rfind("trial_end")) << p;
  }
  for (const auto& [id, text] : records)
    EXPECT_EQ(read_file(dir + "/points/" + id + "/point.json"), text) << "point " << id << " ran twice";

  r = haptex("sweep merge " + quote(dir));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(LocalSweep, SigintStopsLaunchingDiscardsInterruptedPointsAndExits130) {
  TempDir tmp("sigint");
  const std::string dir = tmp / "sweep";
  CommandResult r = haptex("sweep plan " + quote(kSweepData + "/long.yaml") + " --out " + quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const pid_t pid = spawn_in_own_group({kHaptex, "sweep", "run", dir, "--jobs", "2"}, tmp / "run.log");
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up && points_on_disk(dir).temporaries.size() < 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the children are stepping
  ASSERT_EQ(::kill(pid, SIGINT), 0);  // the sweep only: it must pass the signal on
  EXPECT_EQ(wait_for(pid, 20), 130) << read_file(tmp / "run.log");
  const std::string log = read_file(tmp / "run.log");
  EXPECT_NE(log.find("SIGINT: stopping"), std::string::npos) << log;

  const PointsOnDisk after = points_on_disk(dir);
  EXPECT_TRUE(after.temporaries.empty()) << "interrupted points are discarded";
  EXPECT_LT(after.finished.size(), 6u);
  for (const std::string& id : after.finished)
    EXPECT_EQ(json_file(dir + "/points/" + id + "/point.json")["status"], "completed") << id;
}

TEST(LocalSweep, FailingPointsAreRecordedWithTheirReasonAndTheOthersComplete) {
  TempDir tmp("failures");
  const std::string dir = tmp / "sweep";
  const std::string env = "HAPTEX_PLUGIN_PATH=" + quote(kTestPlugins);
  CommandResult r = haptex("sweep plan " + quote(kSweepData + "/failures.yaml") + " --out " + quote(dir), env);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 valid, 1 invalid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("invalid point 3 (haptex.test.no_such_plugin)"), std::string::npos) << r.output;

  r = haptex("sweep run " + quote(dir) + " --jobs 2", env);
  EXPECT_EQ(r.exit_code, 1) << r.output;  // some points failed
  EXPECT_NE(r.output.find("1 ok, 3 failed of 4 points"), std::string::npos) << r.output;

  r = haptex("sweep merge " + quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("merged 4 points (1 ok, 3 failed)"), std::string::npos) << r.output;
  const auto rows = read_csv_cells(dir + "/summary.csv");
  ASSERT_EQ(rows.size(), 5u);
  const size_t status = column_of(rows[0], "status"), reason = column_of(rows[0], "termination_reason"),
               steps = column_of(rows[0], "steps");
  EXPECT_EQ(rows[1][status], "completed");
  EXPECT_EQ(rows[1][steps], "200");

  EXPECT_EQ(rows[2][status], "failed");  // threw in step: the run ends cleanly with a summary
  EXPECT_NE(rows[2][reason].find("step_throws: tick failed on purpose"), std::string::npos) << rows[2][reason];
  EXPECT_EQ(rows[2][steps], "0");

  EXPECT_EQ(rows[3][status], "failed");  // abort(): the process died
  EXPECT_EQ(rows[3][reason], "crashed: killed by signal 6 (SIGABRT)");
  EXPECT_EQ(rows[3][steps], "");
  const nlohmann::json crashed = json_file(dir + "/points/2/point.json");
  EXPECT_EQ(crashed["signal"], 6);
  EXPECT_TRUE(crashed["exit_code"].is_null());

  EXPECT_EQ(rows[4][status], "failed");  // never started
  EXPECT_EQ(rows[4][reason].rfind("invalid config: ", 0), 0u) << rows[4][reason];
  EXPECT_NE(rows[4][reason].find("no plugin named 'haptex.test.no_such_plugin'"), std::string::npos);

  // Failed points count as done; --retry-failed runs them again (and they fail again).
  r = haptex("sweep run " + quote(dir), env);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("4 done before, 0 to run"), std::string::npos) << r.output;
  r = haptex("sweep run " + quote(dir) + " --retry-failed --shard 2/4", env);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("0 done before, 1 to run"), std::string::npos) << r.output;
  EXPECT_EQ(points_on_disk(dir).finished.size(), 4u);
}

TEST(LocalSweep, APointOverTheTimeLimitIsStoppedAndRecorded) {
  TempDir tmp("time_limit");
  const std::string dir = tmp / "sweep";
  CommandResult r = haptex("sweep plan " + quote(kSweepData + "/time_limit.yaml") + " --out " + quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto start = std::chrono::steady_clock::now();
  r = haptex("sweep run " + quote(dir) + " --jobs 2");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_LT(wall, 10.0) << "the 600 s point was not stopped";
  const nlohmann::json ok = json_file(dir + "/points/0/point.json");
  EXPECT_EQ(ok["status"], "completed");
  const nlohmann::json over = json_file(dir + "/points/1/point.json");
  EXPECT_EQ(over["status"], "failed");
  EXPECT_EQ(over["termination_reason"], "time limit exceeded (1 s)");
  EXPECT_EQ(over["time_limit_exceeded"], true);
  // It was asked to stop (SIGTERM), so what it computed is there.
  EXPECT_EQ(json_file(dir + "/points/1/summary.json")["status"], "interrupted");
}

}  // namespace
}  // namespace haptex::test
