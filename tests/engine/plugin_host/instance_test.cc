// PluginInstance: create, reset, step and channels through real plugin libraries, including
// plugins that fail on purpose (the process must survive and the message must name the plugin).
#include "core/errors.h"
#include "plugin_host/plugin_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace haptex {
namespace {

using ::testing::HasSubstr;

const std::string kDir = HAPTEX_TEST_PLUGIN_DIR;

const PluginRegistry& test_registry() {
  static const PluginRegistry registry = [] {
    PluginSearchPath path;
    path.directories = {kDir};
    return PluginRegistry::discover(path);
  }();
  return registry;
}

PluginChoice choice(const std::string& name, std::map<std::string, RawParam> params = {}) {
  PluginChoice c;
  c.name = name;
  c.params = std::move(params);
  c.location = SourceLocation{"exp.yaml", 7, 15};
  c.key_path = "controller";
  return c;
}

RawParam raw(const std::string& value) { return RawParam{value, true, SourceLocation{"exp.yaml", 9, 5}}; }

// require + resolve + create, as the runner does it
PluginInstance make(const PluginChoice& c) {
  const DiscoveredPlugin& plugin = test_registry().require(c, HAPTEX_KIND_CONTROLLER);
  return PluginInstance::create(plugin, ResolvedParams::resolve(*plugin.descriptor, c));
}

// A fixed "random" stream so the test knows what the plugin drew.
double fixed_uniform(void* context) { return *static_cast<double*>(context); }
uint64_t fixed_u64(void*) { return 7; }
double fixed_normal(void*) { return 0.0; }

struct Tick {
  std::unique_ptr<haptex_world_view> view = std::make_unique<haptex_world_view>();
  double sample = 0.25;
  haptex_controller_input input{};
  haptex_commands commands{};
  Tick() {
    view->struct_size = sizeof(haptex_world_view);
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f)
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j)
        view->fingers[f].q_rad[j] = 0.1 * (f + 1) + 0.01 * j;  // 0.10 0.11 0.12 | 0.20 0.21 0.22
    input.view = view.get();
    input.rng = haptex_rng{&sample, &fixed_u64, &fixed_uniform, &fixed_normal, nullptr};  // (no batch call)
  }
};

TEST(PluginInstanceTest, StepsTheGoodControllerAndGetsWhatItComputes) {
  PluginInstance c = make(choice("haptex.test.good_controller", {{"stiffness_Nm_rad", raw("3")},
                                                                 {"bias_Nm", raw("0.1")},
                                                                 {"repeat", raw("2")},
                                                                 {"finger", raw("left")}}));
  EXPECT_EQ(c.name(), "haptex.test.good_controller");
  Tick t;
  EXPECT_EQ(c.reset(*t.view), "");
  for (auto& finger : t.commands.joint_torque_Nm)
    for (double& tau : finger) tau = 99.0;  // written, not accumulated
  EXPECT_EQ(c.step(&t.input, &t.commands), "");

  double sum = 0.0;
  for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
    const double expected = -3.0 * t.view->fingers[0].q_rad[j] + 2 * 0.1;
    EXPECT_DOUBLE_EQ(t.commands.joint_torque_Nm[0][j], expected) << "left joint " << j;
    EXPECT_EQ(t.commands.joint_torque_Nm[1][j], 0.0) << "right joint " << j;
    sum += expected;
  }

  const haptex_channels* ch = c.channels();
  ASSERT_NE(ch, nullptr);
  ASSERT_EQ(ch->count, 3);
  EXPECT_STREQ(ch->names[0], "steps");
  EXPECT_STREQ(ch->names[1], "rng_sample");
  EXPECT_STREQ(ch->names[2], "tau_sum_Nm");
  EXPECT_EQ(ch->values[0], 1.0);
  EXPECT_EQ(ch->values[1], 0.25);  // drawn from the host's stream, not its own
  EXPECT_DOUBLE_EQ(ch->values[2], sum);

  t.sample = 0.75;
  EXPECT_EQ(c.step(&t.input, &t.commands), "");
  EXPECT_EQ(c.channels()->values[0], 2.0);
  EXPECT_EQ(c.channels()->values[1], 0.75);
  EXPECT_EQ(c.reset(*t.view), "");
  EXPECT_EQ(c.channels()->values[0], 0.0);
}

TEST(PluginInstanceTest, DefaultsCommandBothFingers) {
  PluginInstance c = make(choice("haptex.test.good_controller"));
  Tick t;
  ASSERT_EQ(c.reset(*t.view), "");
  ASSERT_EQ(c.step(&t.input, &t.commands), "");
  for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f)
    for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j)
      EXPECT_DOUBLE_EQ(t.commands.joint_torque_Nm[f][j], -2.0 * t.view->fingers[f].q_rad[j]);
}

TEST(PluginInstanceTest, CreateFailureIsAnInputErrorWithThePluginsMessage) {
  try {
    make(choice("haptex.test.create_fails"));
    FAIL() << "create did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_EQ(std::string(e.what()),
              "exp.yaml:7:15: controller: plugin 'haptex.test.create_fails' (from " + kDir +
                  "/haptex_test_create_fails.so) failed in create: create_fails: refusing to start "
                  "on purpose");
  }
  // a plugin's own check of its values comes back the same way
  try {
    make(choice("haptex.test.good_controller", {{"finger", raw("middle")}}));
    FAIL() << "create did not throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("failed in create: finger must be left, right or both, not "
                                    "'middle'"));
  }
  // and the process carries on: the good controller still works
  PluginInstance c = make(choice("haptex.test.good_controller"));
  Tick t;
  EXPECT_EQ(c.step(&t.input, &t.commands), "");
}

TEST(PluginInstanceTest, StepThrowsGivesThePluginsMessageAndTheProcessSurvives) {
  PluginInstance c = make(choice("haptex.test.step_throws"));
  Tick t;
  EXPECT_EQ(c.reset(*t.view), "");
  EXPECT_EQ(c.step(&t.input, &t.commands),
            "plugin 'haptex.test.step_throws' failed in step: step_throws: tick failed on purpose");
  EXPECT_EQ(c.step(&t.input, &t.commands),
            "plugin 'haptex.test.step_throws' failed in step: step_throws: tick failed on purpose");
  EXPECT_EQ(c.channels(), nullptr);  // the adapter's default: no channels

  PluginInstance good = make(choice("haptex.test.good_controller"));
  EXPECT_EQ(good.step(&t.input, &t.commands), "");
  EXPECT_DOUBLE_EQ(t.commands.joint_torque_Nm[1][2], -2.0 * 0.22);
}

TEST(PluginInstanceTest, MovedFromInstanceIsInert) {
  PluginInstance a = make(choice("haptex.test.good_controller"));
  PluginInstance b = std::move(a);
  Tick t;
  EXPECT_EQ(b.step(&t.input, &t.commands), "");
  EXPECT_EQ(b.channels()->values[0], 1.0);
  EXPECT_EQ(a.step(&t.input, &t.commands),  // NOLINT(bugprone-use-after-move)
            "plugin 'haptex.test.good_controller' has no live instance (moved from)");
  EXPECT_EQ(a.channels(), nullptr);                                                // NOLINT
  PluginInstance c = make(choice("haptex.test.step_throws"));
  c = std::move(b);  // destroys the step_throws instance, takes over the good one
  EXPECT_EQ(c.name(), "haptex.test.good_controller");
  EXPECT_EQ(c.step(&t.input, &t.commands), "");
  EXPECT_EQ(c.channels()->values[0], 2.0);
}

TEST(PluginInstanceTest, ParamsResolvedForAnotherPluginAreRefused) {
  const DiscoveredPlugin& good = test_registry().require(choice("haptex.test.good_controller"),
                                                         HAPTEX_KIND_CONTROLLER);
  const DiscoveredPlugin& other = test_registry().require(choice("haptex.test.step_throws"),
                                                          HAPTEX_KIND_CONTROLLER);
  const ResolvedParams good_params = ResolvedParams::resolve(*good.descriptor, choice(good.descriptor->name));
  EXPECT_THROW(PluginInstance::create(other, good_params), std::invalid_argument);
  EXPECT_THROW(PluginInstance::create(good, ResolvedParams{}), std::invalid_argument);
  // a plugin without parameters takes the empty set
  PluginInstance c = PluginInstance::create(other, ResolvedParams{});
  EXPECT_EQ(c.name(), "haptex.test.step_throws");
}

}  // namespace
}  // namespace haptex
