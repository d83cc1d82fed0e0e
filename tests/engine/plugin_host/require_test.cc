// PluginRegistry::require: the messages a user sees when an experiment names a plugin that cannot
// be used, and which error class (exit code) each mistake gets.
#include "core/errors.h"
#include "plugin_host/plugin_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace haptex {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kDir = HAPTEX_TEST_PLUGIN_DIR;
std::string lib(const std::string& file) { return kDir + "/" + file; }

const PluginRegistry& test_registry() {
  static const PluginRegistry registry = [] {
    PluginSearchPath path;
    path.directories = {kDir};
    return PluginRegistry::discover(path);
  }();
  return registry;
}

PluginChoice choice(const std::string& name) {
  PluginChoice c;
  c.name = name;
  c.location = SourceLocation{"exp.yaml", 7, 15};
  c.key_path = "controller";
  return c;
}

template <class Error>
Error error_of(const PluginRegistry& registry, const PluginChoice& c,
               haptex_plugin_kind kind = HAPTEX_KIND_CONTROLLER) {
  try {
    registry.require(c, kind);
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return Error("wrong exception");
  }
  ADD_FAILURE() << "require('" << c.name << "') did not throw";
  return Error("no exception");
}

TEST(PluginRequire, FindsAPluginOfTheRightKind) {
  const DiscoveredPlugin& p = test_registry().require(choice("haptex.test.good_controller"),
                                                      HAPTEX_KIND_CONTROLLER);
  EXPECT_EQ(p.library_path, lib("haptex_test_good_controller.so"));
  EXPECT_EQ(&p, test_registry().find("haptex.test.good_controller"));
}

TEST(PluginRequire, AFilePathIsRejectedAsAConfigError) {
  const ConfigError e = error_of<ConfigError>(test_registry(), choice("x/y.so"));
  EXPECT_EQ(e.exit_code(), kExitInvalidConfig);
  EXPECT_STREQ(e.what(),
               "exp.yaml:7:15: controller.plugin: 'x/y.so' is not a plugin name; plugins are named "
               "by their dotted name (e.g. haptex.controller.hold_impedance), never by a file path");
}

TEST(PluginRequire, APathToAKnownLibrarySuggestsItsName) {
  const ConfigError e = error_of<ConfigError>(
      test_registry(), choice("/opt/plugins/haptex_test_good_controller.so"));
  EXPECT_THAT(e.what(), HasSubstr("never by a file path (did you mean "
                                  "'haptex.test.good_controller'?)"));
  // a bare ".so" name and a name without dots are not plugin names either
  EXPECT_THAT(error_of<ConfigError>(test_registry(), choice("good_controller.so")).what(),
              HasSubstr("'good_controller.so' is not a plugin name"));
  const ConfigError undotted = error_of<ConfigError>(test_registry(), choice("good_controller"));
  EXPECT_THAT(undotted.what(), StartsWith("exp.yaml:7:15: controller.plugin: 'good_controller' is "
                                          "not a plugin name;"));
  EXPECT_THAT(undotted.what(), HasSubstr("(did you mean 'haptex.test.good_controller'?)"));
}

TEST(PluginRequire, UnknownNameIsAnInputErrorWithEverythingFound) {
  const InputError e = error_of<InputError>(test_registry(), choice("haptex.test.good_controler"));
  EXPECT_EQ(e.exit_code(), kExitMissingInput);
  const std::string text = e.what();
  EXPECT_THAT(text, StartsWith("exp.yaml:7:15: controller.plugin: no plugin named "
                               "'haptex.test.good_controler' (did you mean "
                               "'haptex.test.good_controller'?)\n"));
  EXPECT_THAT(text, HasSubstr("\n  search path: " + kDir + "\n"));
  EXPECT_THAT(text, HasSubstr("\n  load problems (6):\n"));
  EXPECT_THAT(text, HasSubstr("\n    " + lib("haptex_test_wrong_abi.so") +
                              ": ABI mismatch (plugin abi=999 scalar=8, host abi=" + std::to_string(HAPTEX_PLUGIN_ABI_VERSION) + " scalar=8)\n"));
  EXPECT_THAT(text, HasSubstr("\n    " + lib("haptex_test_missing_entry.so") +
                              ": no entry point 'haptex_plugin_entry': "));
  EXPECT_THAT(text, HasSubstr("\n  plugins found (5):\n"));
  EXPECT_THAT(text, HasSubstr("\n    haptex.test.good_controller (controller 1.2.3) in " +
                              lib("haptex_test_good_controller.so")));
  EXPECT_THAT(text, HasSubstr("\n    haptex.test.planner (planner 0.0.1) in " +
                              lib("haptex_test_planner.so")));
}

TEST(PluginRequire, SuggestionsIncludeNamesWhoseLibraryFailed) {
  const InputError e = error_of<InputError>(test_registry(), choice("haptex.test.bad_parm"));
  EXPECT_THAT(e.what(), StartsWith("exp.yaml:7:15: controller.plugin: no plugin named "
                                   "'haptex.test.bad_parm' (did you mean 'haptex.test.bad_param'?)"));
}

TEST(PluginRequire, UnknownNameWithNothingCloseHasNoSuggestion) {
  const InputError e = error_of<InputError>(test_registry(), choice("lab.controller.other"));
  EXPECT_THAT(e.what(), StartsWith("exp.yaml:7:15: controller.plugin: no plugin named "
                                   "'lab.controller.other'\n"));
}

TEST(PluginRequire, EmptyRegistrySaysSo) {
  PluginSearchPath path;
  path.directories = {"/nonexistent/haptex"};
  path.may_be_missing = path.directories;
  const PluginRegistry empty = PluginRegistry::discover(path);
  PluginChoice c = choice("haptex.controller.hold_impedance");
  c.location = SourceLocation{"--set", 0, 0};
  const InputError e = error_of<InputError>(empty, c);
  EXPECT_STREQ(e.what(),
               "--set: controller.plugin: no plugin named 'haptex.controller.hold_impedance'\n"
               "  search path: /nonexistent/haptex\n"
               "  load problems: none\n"
               "  plugins found: none");
}

TEST(PluginRequire, ADefaultChoiceWithoutLocationSaysDefault) {
  PluginChoice c = choice("lab.missing");
  c.location = {};
  EXPECT_THAT(error_of<InputError>(test_registry(), c).what(),
              StartsWith("(default): controller.plugin: no plugin named 'lab.missing'"));
}

TEST(PluginRequire, DuplicateNameIsAnInputErrorNamingBothLibraries) {
  const InputError e = error_of<InputError>(test_registry(), choice("haptex.test.duplicate"));
  EXPECT_EQ(e.exit_code(), kExitMissingInput);
  EXPECT_THAT(e.what(),
              StartsWith("exp.yaml:7:15: controller.plugin: plugin 'haptex.test.duplicate' cannot be "
                         "used: duplicate plugin name 'haptex.test.duplicate' in " +
                         lib("haptex_test_duplicate_a.so") + " and " +
                         lib("haptex_test_duplicate_b.so") + "\n  search path: "));
}

TEST(PluginRequire, NameOfAFailedLibraryIncludesItsProblem) {
  const InputError e = error_of<InputError>(test_registry(), choice("haptex.test.bad_param"));
  EXPECT_THAT(e.what(),
              StartsWith("exp.yaml:7:15: controller.plugin: plugin 'haptex.test.bad_param' cannot be "
                         "used: its library " + lib("haptex_test_bad_param.so") +
                         " failed to load: plugin 'haptex.test.bad_param': parameter 'gain' default "
                         "12 is outside its range [0, 10]\n"));
}

TEST(PluginRequire, WrongKindIsAConfigError) {
  const ConfigError e = error_of<ConfigError>(test_registry(), choice("haptex.test.planner"));
  EXPECT_EQ(e.exit_code(), kExitInvalidConfig);
  EXPECT_EQ(std::string(e.what()),
            "exp.yaml:7:15: controller.plugin: 'haptex.test.planner' is a planner plugin (in " +
                lib("haptex_test_planner.so") +
                "), not a controller plugin; controller plugins found: haptex.test.create_fails, "
                "haptex.test.good_controller, haptex.test.repeated, haptex.test.step_throws");
  // and the other way round
  const ConfigError sensor = error_of<ConfigError>(test_registry(), choice("haptex.test.good_controller"),
                                                   HAPTEX_KIND_SENSOR);
  EXPECT_THAT(sensor.what(), HasSubstr("is a controller plugin (in " +
                                       lib("haptex_test_good_controller.so") +
                                       "), not a sensor plugin; no sensor plugins were found"));
  EXPECT_EQ(&test_registry().require(choice("haptex.test.planner"), HAPTEX_KIND_PLANNER),
            test_registry().find("haptex.test.planner"));
}

}  // namespace
}  // namespace haptex
