// The held-ball run, end to end through the real `haptex` executable, checked against physics:
// the contact forces on the ball balance its weight, each fingertip presses with the commanded
// normal force, the ball stays exactly in the hand plane, and the joint limits hold.
#include "support/csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

class HoldBallRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_dir_ = new std::string(std::filesystem::temp_directory_path() /
                               ("haptex_hold_ball_" + std::to_string(::getpid())));
    std::filesystem::remove_all(*run_dir_);
    const CommandResult r =
        run_command(kHaptex + " run " + kSource + "/experiments/hold_ball.yaml --out " + *run_dir_);
    exit_code_ = r.exit_code;
    output_ = new std::string(r.output);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*run_dir_);
    delete run_dir_;
    delete output_;
  }
  static nlohmann::json summary() { return nlohmann::json::parse(read_file(*run_dir_ + "/summary.json")); }
  // Rows of the second half of the run, when the hold has settled.
  static std::vector<std::vector<double>> settled_rows(const Table& t) {
    return {t.rows.begin() + static_cast<long>(t.rows.size() / 2), t.rows.end()};
  }
  static std::string* run_dir_;
  static std::string* output_;
  static int exit_code_;
};
std::string* HoldBallRun::run_dir_ = nullptr;
std::string* HoldBallRun::output_ = nullptr;
int HoldBallRun::exit_code_ = -1;

TEST_F(HoldBallRun, CompletesAndWritesTheRunDirectory) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  for (const char* f : {"config.resolved.yaml", "summary.json", "timeseries.csv", "events.jsonl"})
    EXPECT_TRUE(std::filesystem::exists(*run_dir_ + "/" + f)) << f;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["seed"], 1);
  EXPECT_EQ(s["steps"], 3000);
  EXPECT_NEAR(s["sim_time_s"].get<double>(), 3.0, 1e-9);
}

TEST_F(HoldBallRun, ContactForcesBalanceTheWeight) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  const Table t = read_csv(*run_dir_ + "/timeseries.csv");
  const double weight_N = 0.03 * 9.81;
  const size_t fx = t.index("object_contact_force_x_N"), fy = t.index("object_contact_force_y_N");
  double sum_x = 0, sum_y = 0;
  const auto rows = settled_rows(t);
  for (const auto& r : rows) {
    sum_x += r[fx];
    sum_y += r[fy];
  }
  const double mean_x = sum_x / static_cast<double>(rows.size());
  const double mean_y = sum_y / static_cast<double>(rows.size());
  // Mean contact force + m g = 0 (the ball is at rest on average): residual under 1 % of m g.
  EXPECT_LT(std::hypot(mean_x, mean_y - weight_N), 0.01 * weight_N)
      << "mean contact force (" << mean_x << ", " << mean_y << ") N vs weight " << weight_N << " N";
  // And the ball is carried by the fingertips, not by the palm or the finger links.
  for (const auto& r : rows) {
    ASSERT_EQ(r[t.index("palm_normal_force_N")], 0.0);
    ASSERT_EQ(r[t.index("left_link_contacts")], 0.0);
    ASSERT_EQ(r[t.index("right_link_contacts")], 0.0);
  }
}

TEST_F(HoldBallRun, EachTipPressesWithTheCommandedNormalForce) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  const Table t = read_csv(*run_dir_ + "/timeseries.csv");
  const double commanded_N = 0.3;
  for (const char* finger : {"left", "right"}) {
    const size_t i = t.index(std::string(finger) + "_tip_normal_force_N");
    for (const auto& r : settled_rows(t))
      ASSERT_NEAR(r[i], commanded_N, 0.1 * commanded_N) << finger << " at t = " << r[0] << " s";
  }
}

TEST_F(HoldBallRun, BallStaysExactlyInThePlaneAndIsHeld) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  const Table t = read_csv(*run_dir_ + "/timeseries.csv");
  const size_t z = t.index("object_z_m"), tilt = t.index("object_tilt_rad");
  for (const auto& r : t.rows) {
    ASSERT_EQ(r[z], 0.0) << "t = " << r[0];
    ASSERT_EQ(r[tilt], 0.0) << "t = " << r[0];
  }
  // Held, not dropped: the ball ends within 2 mm of where it started (0, 60 mm).
  const auto& last = t.rows.back();
  EXPECT_NEAR(last[t.index("object_x_m")], 0.0, 2e-3);
  EXPECT_NEAR(last[t.index("object_y_m")], 0.06, 2e-3);
}

TEST_F(HoldBallRun, JointLimitsHold) {
  ASSERT_EQ(exit_code_, 0) << *output_;
  const Table t = read_csv(*run_dir_ + "/timeseries.csv");
  // The default hand's limits (core/scene.cc), in degrees.
  const double left_min[3] = {-15, -140, -100}, left_max[3] = {95, -30, 10};
  const double deg = M_PI / 180.0;
  for (int j = 0; j < 3; ++j) {
    const auto ql = t.column("left_q" + std::to_string(j) + "_rad");
    const auto qr = t.column("right_q" + std::to_string(j) + "_rad");
    for (size_t k = 0; k < ql.size(); ++k) {
      ASSERT_GE(ql[k], left_min[j] * deg - 1e-3);
      ASSERT_LE(ql[k], left_max[j] * deg + 1e-3);
      ASSERT_GE(qr[k], -left_max[j] * deg - 1e-3);
      ASSERT_LE(qr[k], -left_min[j] * deg + 1e-3);
    }
  }
  EXPECT_LE(summary()["joint_limit_max_violation_rad"].get<double>(), 1e-3);
}

}  // namespace
}  // namespace haptex::test
