// Determinism golden: the held-ball experiment with a fixed seed gives bit-identical
// timeseries.csv in two runs, and its hash matches the committed constant. Changing the constant
// is a deliberate, reviewed edit with the reason in the commit message (tools/update_golden).
#include "support/csv.h"

#include <gtest/gtest.h>

#include <cinttypes>
#include <filesystem>

namespace haptex::test {
namespace {

// FNV-1a of experiments/hold_ball.yaml's timeseries.csv (seed 1), Bullet 3.24 float64, GCC 12,
// x86-64. Update with tools/update_golden after a deliberate physics or output change.
constexpr uint64_t kHoldBallTimeseriesHash = 0x8f6b52d69cfb31acULL;

std::string run_once(const std::string& tag) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_golden_" + std::to_string(::getpid()) + "_" + tag);
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(std::string(HAPTEX_BINARY_DIR) + "/bin/haptex run " +
                                      HAPTEX_SOURCE_DIR + "/experiments/hold_ball.yaml --out " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::string bytes = read_file(dir + "/timeseries.csv");
  std::filesystem::remove_all(dir);
  return bytes;
}

TEST(Determinism, HoldBallTimeseriesIsBitIdenticalAndMatchesTheGolden) {
  const std::string first = run_once("a");
  const std::string second = run_once("b");
  ASSERT_FALSE(first.empty());
  ASSERT_EQ(first.size(), second.size());
  ASSERT_TRUE(first == second) << "two runs of the same experiment and seed differ";
  const uint64_t hash = fnv1a(first);
  EXPECT_EQ(hash, kHoldBallTimeseriesHash)
      << "DETERMINISM GOLDEN CHANGED: timeseries hash is 0x" << std::hex << hash
      << ". If the physics or output changed on purpose, update kHoldBallTimeseriesHash in "
         "tests/golden/determinism_test.cc and say why in the commit message.";
}

}  // namespace
}  // namespace haptex::test
