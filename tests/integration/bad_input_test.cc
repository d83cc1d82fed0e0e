// Bad input through the real executable: each mistake gives a clear message that says where and
// what, and the documented exit code (3 invalid experiment, 4 missing or unloadable input) —
// never a crash.
#include "support/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("haptex_bad_input_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  CommandResult validate(const std::string& path, const std::string& env = "") {
    return run_command(env + " " + kHaptex + " validate " + path);
  }
  std::filesystem::path dir_;
};

TEST_F(BadInput, UnknownKeyIsExit3WithLocationAndSuggestion) {
  const std::string path = write("x.yaml", "seed: 1\nworld:\n  time_stpe_s: 0.001\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(path + ":3:3: world.time_stpe_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'time_step_s'"), std::string::npos) << r.output;
}

TEST_F(BadInput, WrongTypeIsExit3) {
  const std::string path = write("x.yaml", "seed: 1\nduration_s: long\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(path + ":2:13: duration_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("long"), std::string::npos) << r.output;
}

TEST_F(BadInput, OutOfRangeIsExit3AndAllErrorsAreReported) {
  const std::string path = write("x.yaml",
                                 "seed: 1\n"
                                 "object:\n"
                                 "  radius_m: -0.01\n"
                                 "hand:\n"
                                 "  right:\n"
                                 "    tip:\n"
                                 "      radius_m: 5.0\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(path + ":3:13: object.radius_m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(path + ":7:17: hand.right.tip.radius_m"), std::string::npos) << r.output;
}

TEST_F(BadInput, MissingExperimentFileIsExit4) {
  const CommandResult r = validate((dir_ / "nope.yaml").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("nope.yaml"), std::string::npos) << r.output;
}

TEST_F(BadInput, MissingObjectFileIsExit4) {
  const std::string path = write("x.yaml", "seed: 1\nobject:\n  file: missing_object.yaml\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("missing_object.yaml"), std::string::npos) << r.output;
}

TEST_F(BadInput, UnknownPluginIsExit4WithSuggestion) {
  const std::string path =
      write("x.yaml", "seed: 1\ncontroller:\n  plugin: haptex.controller.hold_impedence\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("haptex.controller.hold_impedence"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'haptex.controller.hold_impedance'"), std::string::npos)
      << r.output;
}

TEST_F(BadInput, UnknownSensorPluginIsExit4WithItsKey) {
  const std::string path =
      write("x.yaml", "seed: 1\nsensors:\n  - plugin: haptex.sensor.tactile_aray\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(path + ":3:13: sensors[0].plugin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'haptex.sensor.tactile_array'"), std::string::npos) << r.output;
}

TEST_F(BadInput, PluginNamedByPathIsRejected) {
  const std::string path = write("x.yaml", "seed: 1\ncontroller:\n  plugin: /tmp/evil.so\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(path + ":3:11: controller.plugin"), std::string::npos) << r.output;
}

TEST_F(BadInput, PluginWithWrongAbiIsReportedByName) {
  // The broken test plugins are only on the path when HAPTEX_PLUGIN_PATH says so.
  const std::string path = write("x.yaml", "seed: 1\ncontroller:\n  plugin: haptex.test.wrong_abi\n");
  const CommandResult r =
      validate(path, std::string("HAPTEX_PLUGIN_PATH=") + HAPTEX_TEST_PLUGIN_DIR);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("ABI mismatch"), std::string::npos) << r.output;
}

TEST_F(BadInput, BadPluginParameterIsExit3) {
  const std::string path = write("x.yaml",
                                 "seed: 1\ncontroller:\n  plugin: haptex.controller.hold_impedance\n"
                                 "  params:\n    normal_forse_N: 0.3\n");
  const CommandResult r = validate(path);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(path + ":5:5: controller.params.normal_forse_N"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("did you mean 'normal_force_N'"), std::string::npos) << r.output;
}

// A plugin that refuses its values when created (its own check, beyond the declared ranges) is
// named with where the experiment chose it.
TEST_F(BadInput, PluginRefusingItsValuesIsNamedWithWhereItWasChosen) {
  const std::string path = write("x.yaml",
                                 "seed: 1\nduration_s: 0.01\nsensors:\n  - plugin: haptex.sensor.dynamic\n"
                                 "    params: {stress_rate_u_m: 0.05}\n");
  const CommandResult r = run_command(kHaptex + " run " + path + " --out " + (dir_ / "run").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(path + ":4:13: sensors[0]: plugin 'haptex.sensor.dynamic'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stress_rate_u_m, stress_rate_v_m = 0.05, 0; violated constraint"), std::string::npos)
      << r.output;
}

TEST_F(BadInput, FailingPluginStepEndsTheRunAsFailedWithItsName) {
  const std::string path = write("x.yaml", "seed: 1\nduration_s: 0.1\ncontroller:\n  plugin: haptex.test.step_throws\n");
  const CommandResult r = run_command(std::string("HAPTEX_PLUGIN_PATH=") + HAPTEX_TEST_PLUGIN_DIR +
                                      " " + kHaptex + " run " + path + " --out " + (dir_ / "run").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string summary = read_file((dir_ / "run" / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("haptex.test.step_throws"), std::string::npos) << summary;
}

TEST_F(BadInput, UsageErrorIsExit2) {
  const CommandResult r = run_command(kHaptex + " run");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace haptex::test
