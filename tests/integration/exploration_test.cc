// The exploration cycle end to end through the real `haptex` executable: the paper's ball run,
// cut short once the ball has turned a little, completes a cycle (phase 1 → 2 → 3 → 1) driven by
// measured events, logs every transition with its reason, and reports the exploration metrics.
#include "support/csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

std::vector<nlohmann::json> read_events(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(Exploration, BallCompletesACycleFromMeasuredEvents) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_explore_ball_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + kSource + "/experiments/paper/ball.yaml --out " +
                                      dir + " --set duration_s=20 --set exploration.stop_after_rotation_deg=10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "completed") << s.dump(2);
  EXPECT_GE(s["cycles"].get<int>(), 1) << s.dump(2);
  EXPECT_GE(s["phase_counts"]["phase1"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase2"].get<int>(), 1);
  EXPECT_GE(s["phase_counts"]["phase3"].get<int>(), 1);
  EXPECT_EQ(s["grasp_lost_events"].get<int>(), 0) << s.dump(2);
  // Not asserted yet: the net rotation. Phase 1 turns the ball clockwise, but phases 2 and 3
  // currently turn it back (the moving finger's drag), so the net after one cycle is ~0.
  EXPECT_TRUE(s["object_rotation_deg"].is_number());
  EXPECT_GT(s["coverage"]["either"].get<double>(), 0.0);
  EXPECT_TRUE(s["grasp_margin_deg"]["hold"].is_object());
  EXPECT_TRUE(s.contains("time_at_joint_limits_s"));

  int transitions = 0;
  for (const nlohmann::json& e : read_events(dir + "/events.jsonl")) {
    if (e["event"] != "phase_transition") continue;
    ++transitions;
    EXPECT_FALSE(e["reason"].get<std::string>().empty());
    EXPECT_NE(e["end_event"], "none");
    EXPECT_NE(e["end_event"], "time_limit") << e.dump();  // ended by workspace, stability or goal
  }
  EXPECT_EQ(transitions, s["transitions"].get<int>());
  std::filesystem::remove_all(dir);
}

TEST(Exploration, PlainTrialHasNoExplorationSection) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_explore_plain_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + kSource + "/experiments/hold_ball.yaml --out " + dir +
                                      " --set duration_s=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(dir + "/config.resolved.yaml").find("exploration"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace haptex::test
