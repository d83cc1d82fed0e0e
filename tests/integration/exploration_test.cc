// The exploration cycle end to end through the real `haptex` executable: the paper's ball run
// turns the ball a full revolution through cycles driven by measured events, logs every
// transition with its reason, and reports the exploration metrics.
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

// The paper's claim for the ball (§4.1), on the shipped experiment as a user runs it: the cycle
// repeats until the ball has turned a full revolution clockwise, every phase occurs at least
// twice, the fingertips touch at least 95 % of the perimeter, and no grasp is lost. The rotation
// and coverage are measured on the true object (the controller and planner never see it).
TEST(Exploration, BallTurnsAFullRevolutionWithoutLosingTheGrasp) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_explore_ball_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + kSource + "/experiments/paper/ball.yaml --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "completed") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "object turned stop_after_rotation_deg and the cycle returned to phase 1");
  EXPECT_LE(s["object_rotation_deg"].get<double>(), -360.0) << "clockwise is negative";
  EXPECT_GE(s["cycles"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase1"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase2"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase3"].get<int>(), 2);
  EXPECT_GE(s["coverage"]["either"].get<double>(), 0.95) << s["coverage"].dump();
  EXPECT_EQ(s["grasp_lost_events"].get<int>(), 0) << s.dump(2);
  // the ball stays where the hand holds it (it rolls in place, it is not pushed off the palm)
  EXPECT_LT(s["object_final_offset_m"].get<double>(), 0.005);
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

// Rolling alone wears the round fingertip out: with the pure-rolling planner the right contact
// walks along the tip's arc every cycle until no phase 1 can be planned, and the ball turns far
// less than with the paper's heuristic (which slides the tip back to its preferred orientation).
TEST(Exploration, PureRollingPlannerGetsLessFarThanTheHeuristic) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_explore_rolling_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + kSource + "/experiments/paper/ball.yaml --out " + dir +
                                      " --set duration_s=40 --set exploration.planner.plugin=haptex.planner.pure_rolling");
  ASSERT_TRUE(r.exit_code == 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_GT(s["object_rotation_deg"].get<double>(), -180.0) << s.dump(2);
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
