// Sensor plugins inside a real trial: the tactile image's noise-free total force equals the
// normal force Bullet applied at that fingertip (same tick), tactile.csv holds one frame per
// fingertip per tick, and the noisy channels are reproducible from the seed (and only from it).
#include "support/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kExperiment = std::string(HAPTEX_SOURCE_DIR) + "/experiments/hold_ball_tactile.yaml";

std::string run(const std::string& tag, const std::string& extra) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_sensors_" + std::to_string(::getpid()) + "_" + tag);
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + kExperiment + " --out " + dir +
                                      " --set duration_s=0.3 " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

TEST(SensorsInTrial, TactileForceMatchesTheAppliedNormalForceEveryTick) {
  const std::string dir = run("a", "");
  const Table t = read_csv(dir + "/timeseries.csv");
  int checked = 0;
  for (const char* finger : {"left", "right"}) {
    const size_t applied = t.index(std::string(finger) + "_tip_normal_force_N");
    const size_t image = t.index(std::string("sensor0_") + finger + "_tactile_force_true_N");
    for (const auto& r : t.rows) {
      if (r[applied] < 0.05) continue;  // contact still building up at the start
      ASSERT_NEAR(r[image], r[applied], 0.01 * r[applied]) << finger << " at t = " << r[0];
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  const Table frames = read_csv(dir + "/tactile.csv");
  // One frame per fingertip at tick 0 (initial state) and after each of the 300 steps.
  EXPECT_EQ(frames.rows.size(), 2u * 301u);
  EXPECT_EQ(frames.columns.size(), 12u + 2u * 64u);
  std::filesystem::remove_all(dir);
}

TEST(SensorsInTrial, NoiseComesFromTheTrialSeed) {
  const std::string a = run("s1", ""), b = run("s1b", ""), c = run("s2", "--seed 2");
  EXPECT_TRUE(read_file(a + "/tactile.csv") == read_file(b + "/tactile.csv"));
  EXPECT_TRUE(read_file(a + "/timeseries.csv") == read_file(b + "/timeseries.csv"));
  EXPECT_FALSE(read_file(a + "/tactile.csv") == read_file(c + "/tactile.csv"));
  for (const auto& d : {a, b, c}) std::filesystem::remove_all(d);
}

}  // namespace
}  // namespace haptex::test
