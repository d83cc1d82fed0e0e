// Sensor plugins inside a real trial: the tactile image's noise-free total force equals the
// normal force Bullet applied at that fingertip (same tick), tactile.npy holds one frame per
// fingertip per tick (and tactile.csv, when asked for, the same numbers), NumPy loads it, and the
// noisy channels are reproducible from the seed (and only from it).
#include "support/csv.h"

#include "core/npy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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
  std::vector<std::string> names;
  std::vector<std::vector<double>> frames;
  read_npy_records(
      dir + "/tactile.npy", [&](const std::vector<std::string>& n) { names = n; },
      [&](const std::vector<double>& v) {
        frames.push_back(v);
        return true;
      });
  // One frame per fingertip at tick 0 (initial state) and after each of the 300 steps.
  EXPECT_EQ(frames.size(), 2u * 301u);
  ASSERT_EQ(names.size(), 12u + 2u * 64u);
  EXPECT_EQ(names[12], "p_Pa[0]");
  EXPECT_EQ(names[12 + 64], "true_p_Pa[0]");
  EXPECT_FALSE(std::filesystem::exists(dir + "/tactile.csv"));
  std::filesystem::remove_all(dir);
}

// The two formats hold the same numbers: every value of tactile.csv (shortest round-trip text)
// parses back to the bits tactile.npy stores.
TEST(SensorsInTrial, TactileNpyAndCsvHoldTheSameFrames) {
  const std::string a = run("npy", ""), b = run("csv", "--set output.tactile_format=csv");
  EXPECT_FALSE(std::filesystem::exists(b + "/tactile.npy"));
  const Table csv = read_csv(b + "/tactile.csv");
  std::vector<std::vector<double>> npy;
  read_npy_records(
      a + "/tactile.npy", [](const std::vector<std::string>&) {},
      [&](const std::vector<double>& v) {
        npy.push_back(v);
        return true;
      });
  ASSERT_EQ(csv.rows.size(), npy.size());
  ASSERT_EQ(csv.columns.size(), 12u + 2u * 64u);
  size_t compared = 0;
  for (size_t r = 0; r < npy.size(); ++r) {
    ASSERT_EQ(csv.rows[r].size(), npy[r].size());
    for (size_t c = 0; c < npy[r].size(); ++c, ++compared) {
      const double x = csv.rows[r][c], y = npy[r][c];
      ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << "frame " << r << " column " << csv.columns[c];
    }
  }
  EXPECT_GT(compared, 80000u);
  EXPECT_TRUE(read_file(a + "/timeseries.csv") == read_file(b + "/timeseries.csv"));
  for (const auto& d : {a, b}) std::filesystem::remove_all(d);
}

// NumPy itself loads tactile.npy as a record array whose image fields are rows x cols frames.
TEST(SensorsInTrial, NumpyLoadsTactileNpy) {
  if (std::system("/usr/bin/python3 -c 'import numpy' 2>/dev/null") != 0)
    GTEST_SKIP() << "python3-numpy is not installed (tools/setup installs it)";
  const std::string dir = run("numpy", "");
  const std::string script = dir + "/check.py";
  std::ofstream(script) << "import numpy as np, sys\n"
                           "a = np.load(sys.argv[1])\n"
                           "assert a.shape == (602,), a.shape\n"
                           "assert a['p_Pa'].shape == (602, 8, 8), a['p_Pa'].shape\n"
                           "assert a['tick'].dtype == np.int64 and a['tick'][-1] == 300\n"
                           "assert set(a['finger']) == {0, 1}\n"
                           "k = int(np.argmax(a['total_force_N']))\n"
                           "f = a['true_p_Pa'][k].sum() * a['pitch_m'][k] ** 2\n"
                           "assert f > 0.05, f\n"
                           "print('ok', a.dtype.names[:4])\n";
  const CommandResult r = run_command("/usr/bin/python3 " + script + " " + dir + "/tactile.npy");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(SensorsInTrial, NoiseComesFromTheTrialSeed) {
  const std::string a = run("s1", ""), b = run("s1b", ""), c = run("s2", "--seed 2");
  EXPECT_TRUE(read_file(a + "/tactile.npy") == read_file(b + "/tactile.npy"));
  EXPECT_TRUE(read_file(a + "/timeseries.csv") == read_file(b + "/timeseries.csv"));
  EXPECT_FALSE(read_file(a + "/tactile.npy") == read_file(c + "/tactile.npy"));
  for (const auto& d : {a, b, c}) std::filesystem::remove_all(d);
}

}  // namespace
}  // namespace haptex::test
