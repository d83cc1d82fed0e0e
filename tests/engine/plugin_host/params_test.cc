// ResolvedParams: defaults, parsing per declared type, ranges, and every problem reported at once
// with its location and key path. Uses the declarations of haptex.test.good_controller:
//   stiffness_Nm_rad NUMBER 2 [0, 100] N*m/rad; bias_Nm NUMBER 0 [-1, 1] N*m;
//   repeat INTEGER 1 [1, 10]; enabled BOOL true; finger STRING "both".
#include "core/errors.h"
#include "plugin_host/plugin_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

namespace haptex {
namespace {

using ::testing::ElementsAre;
using ::testing::Pair;

const PluginRegistry& test_registry() {
  static const PluginRegistry registry = [] {
    PluginSearchPath path;
    path.directories = {HAPTEX_TEST_PLUGIN_DIR};
    return PluginRegistry::discover(path);
  }();
  return registry;
}

const haptex_plugin_descriptor& good() {
  const DiscoveredPlugin* p = test_registry().find("haptex.test.good_controller");
  if (!p) throw std::runtime_error("test plugin haptex.test.good_controller not found");
  return *p->descriptor;
}

RawParam raw(const std::string& value, int line, int column = 5) {
  return RawParam{value, true, SourceLocation{"exp.yaml", line, column}};
}

PluginChoice choice(std::map<std::string, RawParam> params) {
  PluginChoice c;
  c.name = "haptex.test.good_controller";
  c.params = std::move(params);
  c.location = SourceLocation{"exp.yaml", 7, 15};
  c.key_path = "controller";
  return c;
}

std::vector<std::string> problems_of(const haptex_plugin_descriptor& d, const PluginChoice& c) {
  try {
    ResolvedParams::resolve(d, c);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.exit_code(), kExitInvalidConfig);
    return e.problems();
  }
  ADD_FAILURE() << "resolve did not throw";
  return {};
}

TEST(ResolvedParamsTest, DefaultsInDeclarationOrder) {
  const ResolvedParams p = ResolvedParams::resolve(good(), choice({}));
  ASSERT_EQ(p.values().size(), 5u);
  EXPECT_STREQ(p.values()[0].name, "stiffness_Nm_rad");
  EXPECT_EQ(p.values()[0].number, 2.0);
  EXPECT_EQ(p.values()[0].string, nullptr);
  EXPECT_EQ(p.values()[2].number, 1.0);
  EXPECT_EQ(p.values()[3].number, 1.0);
  EXPECT_STREQ(p.values()[4].string, "both");
  EXPECT_THAT(p.as_text(), ElementsAre(Pair("stiffness_Nm_rad", "2"), Pair("bias_Nm", "0"),
                                       Pair("repeat", "1"), Pair("enabled", "true"),
                                       Pair("finger", "both")));
}

TEST(ResolvedParamsTest, ParsesEveryType) {
  const ResolvedParams p = ResolvedParams::resolve(
      good(), choice({{"stiffness_Nm_rad", raw("12.5", 8)},
                      {"bias_Nm", raw("-2.5e-1", 9)},
                      {"repeat", raw("+3", 10)},
                      {"enabled", raw("false", 11)},
                      {"finger", raw("left", 12)}}));
  EXPECT_EQ(p.values()[0].number, 12.5);
  EXPECT_EQ(p.values()[1].number, -0.25);
  EXPECT_EQ(p.values()[2].number, 3.0);
  EXPECT_EQ(p.values()[3].number, 0.0);
  EXPECT_STREQ(p.values()[4].string, "left");
  EXPECT_THAT(p.as_text(), ElementsAre(Pair("stiffness_Nm_rad", "12.5"), Pair("bias_Nm", "-0.25"),
                                       Pair("repeat", "3"), Pair("enabled", "false"),
                                       Pair("finger", "left")));
  // a string parameter takes any scalar, even one that looks like a number
  EXPECT_STREQ(ResolvedParams::resolve(good(), choice({{"finger", raw("123", 8)}})).values()[4].string,
               "123");
  // range ends are inclusive
  EXPECT_EQ(ResolvedParams::resolve(good(), choice({{"stiffness_Nm_rad", raw("100", 8)}}))
                .values()[0].number, 100.0);
}

TEST(ResolvedParamsTest, AsTextReadsBackToTheSameValues) {
  const ResolvedParams p = ResolvedParams::resolve(
      good(), choice({{"stiffness_Nm_rad", raw("0.1", 8)}, {"bias_Nm", raw("0.3", 9)}}));
  std::map<std::string, RawParam> again;
  int line = 1;
  for (const auto& [name, text] : p.as_text()) again[name] = raw(text, line++);
  const ResolvedParams q = ResolvedParams::resolve(good(), choice(again));
  for (size_t i = 0; i < p.values().size(); ++i) EXPECT_EQ(p.values()[i].number, q.values()[i].number);
  EXPECT_STREQ(q.values()[4].string, "both");
}

TEST(ResolvedParamsTest, UnknownNameGetsDidYouMeanAndTheDeclaredNames) {
  EXPECT_THAT(problems_of(good(), choice({{"stifness_Nm_rad", raw("3", 9)}})),
              ElementsAre("exp.yaml:9:5: controller.params.stifness_Nm_rad: unknown parameter of "
                          "plugin 'haptex.test.good_controller' (did you mean 'stiffness_Nm_rad'?); "
                          "declared parameters: stiffness_Nm_rad, bias_Nm, repeat, enabled, finger"));
  EXPECT_THAT(problems_of(good(), choice({{"colour", raw("red", 9)}})),
              ElementsAre("exp.yaml:9:5: controller.params.colour: unknown parameter of plugin "
                          "'haptex.test.good_controller'; declared parameters: stiffness_Nm_rad, "
                          "bias_Nm, repeat, enabled, finger"));
}

TEST(ResolvedParamsTest, PluginWithoutParametersSaysSo) {
  const DiscoveredPlugin* p = test_registry().find("haptex.test.step_throws");
  ASSERT_NE(p, nullptr);
  PluginChoice c = choice({{"gain", raw("1", 4, 3)}});
  EXPECT_THAT(problems_of(*p->descriptor, c),
              ElementsAre("exp.yaml:4:3: controller.params.gain: unknown parameter of plugin "
                          "'haptex.test.step_throws'; the plugin declares no parameters"));
  EXPECT_TRUE(ResolvedParams::resolve(*p->descriptor, choice({})).values().empty());
}

TEST(ResolvedParamsTest, WrongTypes) {
  const auto one = [](const std::string& name, const std::string& value) {
    const std::vector<std::string> p = problems_of(good(), choice({{name, raw(value, 9)}}));
    return p.size() == 1 ? p[0] : "(" + std::to_string(p.size()) + " problems)";
  };
  const std::string stiff = "exp.yaml:9:5: controller.params.stiffness_Nm_rad: ";
  EXPECT_EQ(one("stiffness_Nm_rad", "abc"),
            stiff + "'abc' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "1.5x"),
            stiff + "'1.5x' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", ""),
            stiff + "'' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", " 1"),
            stiff + "' 1' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "0x10"),
            stiff + "'0x10' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "+-1"),
            stiff + "'+-1' is not a number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "inf"),
            stiff + "'inf' is not a finite number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "nan"),
            stiff + "'nan' is not a finite number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("stiffness_Nm_rad", "1e999"),
            stiff + "'1e999' is not a finite number; expected a number in [0, 100] N*m/rad");
  EXPECT_EQ(one("repeat", "2.5"), "exp.yaml:9:5: controller.params.repeat: '2.5' is not an "
                                  "integer; expected an integer in [1, 10]");
  EXPECT_EQ(one("repeat", "1e1"), "exp.yaml:9:5: controller.params.repeat: '1e1' is not an "
                                  "integer; expected an integer in [1, 10]");
  EXPECT_EQ(one("enabled", "yes"), "exp.yaml:9:5: controller.params.enabled: 'yes' is not a "
                                   "boolean; expected true or false");
  EXPECT_EQ(one("enabled", "1"), "exp.yaml:9:5: controller.params.enabled: '1' is not a "
                                 "boolean; expected true or false");
}

TEST(ResolvedParamsTest, NonScalarIsAnError) {
  PluginChoice c = choice({});
  c.params["bias_Nm"] = RawParam{"", false, SourceLocation{"exp.yaml", 9, 14}};
  EXPECT_THAT(problems_of(good(), c),
              ElementsAre("exp.yaml:9:14: controller.params.bias_Nm: must be a single value, not a "
                          "list or mapping; expected a number in [-1, 1] N*m"));
  c.params = {{"finger", RawParam{"", false, SourceLocation{"exp.yaml", 3, 4}}}};
  EXPECT_THAT(problems_of(good(), c),
              ElementsAre("exp.yaml:3:4: controller.params.finger: must be a single value, not a "
                          "list or mapping; expected any text"));
}

TEST(ResolvedParamsTest, OutOfRange) {
  EXPECT_THAT(problems_of(good(), choice({{"stiffness_Nm_rad", raw("250", 9)}})),
              ElementsAre("exp.yaml:9:5: controller.params.stiffness_Nm_rad: 250 is out of range; "
                          "expected a number in [0, 100] N*m/rad"));
  EXPECT_THAT(problems_of(good(), choice({{"bias_Nm", raw("-1.0001", 9)}})),
              ElementsAre("exp.yaml:9:5: controller.params.bias_Nm: -1.0001 is out of range; "
                          "expected a number in [-1, 1] N*m"));
  EXPECT_THAT(problems_of(good(), choice({{"repeat", raw("0", 9)}})),
              ElementsAre("exp.yaml:9:5: controller.params.repeat: 0 is out of range; expected an "
                          "integer in [1, 10]"));
}

TEST(ResolvedParamsTest, AllProblemsAtOnceInFileOrder) {
  PluginChoice c = choice({{"stiffness_Nm_rad", raw("-1", 12)},
                           {"bias_Nm", raw("0.5", 10)},  // fine
                           {"repet", raw("2", 11)},
                           {"enabled", raw("maybe", 13)},
                           {"repeat", raw("x", 14)}});
  c.params["finger"] = RawParam{"", false, SourceLocation{"--set", 0, 0}};
  c.key_path = "sweep.controller";
  const std::vector<std::string> problems = problems_of(good(), c);
  EXPECT_THAT(problems,
              ElementsAre("exp.yaml:11:5: sweep.controller.params.repet: unknown parameter of "
                          "plugin 'haptex.test.good_controller' (did you mean 'repeat'?); declared "
                          "parameters: stiffness_Nm_rad, bias_Nm, repeat, enabled, finger",
                          "exp.yaml:12:5: sweep.controller.params.stiffness_Nm_rad: -1 is out of "
                          "range; expected a number in [0, 100] N*m/rad",
                          "exp.yaml:13:5: sweep.controller.params.enabled: 'maybe' is not a "
                          "boolean; expected true or false",
                          "exp.yaml:14:5: sweep.controller.params.repeat: 'x' is not an integer; "
                          "expected an integer in [1, 10]",
                          "--set: sweep.controller.params.finger: must be a single value, not a "
                          "list or mapping; expected any text"));
  // the exception text is the problems, one per line
  try {
    ResolvedParams::resolve(good(), c);
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), problems[0] + "\n" + problems[1] + "\n" + problems[2] + "\n" +
                                         problems[3] + "\n" + problems[4]);
  }
}

TEST(ResolvedParamsTest, CopiesOwnTheirStrings) {
  std::optional<ResolvedParams> original =
      ResolvedParams::resolve(good(), choice({{"finger", raw("a rather long finger name to "
                                                             "defeat the small-string buffer", 3)}}));
  ResolvedParams copy = *original;
  ResolvedParams assigned;
  assigned = *original;
  ResolvedParams moved = std::move(*original);
  original.reset();
  for (const ResolvedParams* p : {&copy, &assigned, &moved}) {
    ASSERT_EQ(p->values().size(), 5u);
    EXPECT_STREQ(p->values()[0].name, "stiffness_Nm_rad");
    EXPECT_STREQ(p->values()[4].string, "a rather long finger name to defeat the small-string buffer");
  }
  // short strings live inside the std::string object itself
  std::optional<ResolvedParams> small = ResolvedParams::resolve(good(), choice({{"finger", raw("l", 3)}}));
  ResolvedParams small_copy = *small;
  small.reset();
  EXPECT_STREQ(small_copy.values()[4].string, "l");
  EXPECT_STREQ(small_copy.values()[2].name, "repeat");
}

}  // namespace
}  // namespace haptex
