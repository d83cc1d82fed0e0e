// The loader's messages: every problem at once, each "file:line:col: key.path: what; allowed",
// --set overrides, object files, and the exit codes of the error classes.
#include "experiment/experiment.h"

#include "core/errors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace haptex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kData = std::string(HAPTEX_SOURCE_DIR) + "/tests/engine/experiment/data/";

// The problems of the ConfigError that loading `yaml` throws (empty if it loads).
std::vector<std::string> problems(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_experiment_from_string(yaml, "x.yaml", sets);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.exit_code(), kExitInvalidConfig);
    return e.problems();
  }
  return {};
}

std::vector<std::string> file_problems(const std::string& name, const std::vector<std::string>& sets = {}) {
  try {
    load_experiment(kData + name, sets);
  } catch (const ConfigError& e) {
    return e.problems();
  }
  return {};
}

// ---- unknown keys -----------------------------------------------------------------------------

TEST(ExperimentErrors, UnknownKeyHasDidYouMeanAndExactLocation) {
  EXPECT_THAT(problems("seed: 1\nworld:\n  time_stpe_s: 0.001\n"),
              ElementsAre("x.yaml:3:3: world.time_stpe_s: unknown key (did you mean 'time_step_s'?); "
                          "allowed keys: time_step_s, substeps, gravity_m_s2, solver_iterations"));
}

TEST(ExperimentErrors, UnknownKeyInFlowMappingAndNoSuggestionWhenNothingIsClose) {
  EXPECT_THAT(problems("seed: 1\nhand: {left: {tip: {colour: red}}}\n"),
              ElementsAre("x.yaml:2:21: hand.left.tip.colour: unknown key; allowed keys: shape, "
                          "radius_m, half_width_m, thickness_m, stiffness_N_m, damping_N_s_m, friction, friction_kinetic"));
}

TEST(ExperimentErrors, UnknownTopLevelKey) {
  EXPECT_THAT(problems("seed: 1\nduraton_s: 2\n"),
              ElementsAre("x.yaml:2:1: duraton_s: unknown key (did you mean 'duration_s'?); allowed keys: "
                          "name, description, seed, duration_s, world, hand, object, controller, sensors, "
                          "output, exploration, provenance"));
}

TEST(ExperimentErrors, DuplicateAndNonScalarKeys) {
  EXPECT_THAT(problems("seed: 1\nworld:\n  substeps: 2\n  substeps: 3\n? [a]\n: 1\n"),
              ElementsAre("x.yaml:5:3: keys must be plain names, got a sequence",
                          "x.yaml:4:3: world.substeps: key given twice (first at x.yaml:3:3); allowed once"));
}

// ---- wrong types ------------------------------------------------------------------------------

TEST(ExperimentErrors, WrongTypes) {
  EXPECT_THAT(problems("seed: 1\n"
                       "duration_s: long\n"
                       "world: {substeps: 1.5}\n"
                       "hand:\n"
                       "  palm: {enabled: yes}\n"
                       "  left:\n"
                       "    link_lengths_m: [0.04, abc, 0.02]\n"
                       "    joint_min_deg: [1, 2]\n"
                       "    base_W: 5\n"
                       "    link_radius_m:\n"
                       "output: [1]\n"
                       "description: {a: 1}\n"),
              ElementsAre("x.yaml:12:14: description: expected a string, got a mapping",
                          "x.yaml:2:13: duration_s: expected a number, got 'long'",
                          "x.yaml:3:19: world.substeps: expected an integer, got '1.5'",
                          "x.yaml:5:19: hand.palm.enabled: expected true or false, got 'yes'",
                          "x.yaml:9:13: hand.left.base_W: expected a mapping, got '5'; allowed keys: "
                          "x_m, y_m, theta_deg",
                          "x.yaml:7:28: hand.left.link_lengths_m[1]: expected a number, got 'abc'",
                          "x.yaml:10:5: hand.left.link_radius_m: expected a number, got an empty value",
                          "x.yaml:8:20: hand.left.joint_min_deg: expected 3 numbers, got 2",
                          "x.yaml:11:9: output: expected a mapping, got a sequence; allowed keys: "
                          "timeseries_every_ticks, tactile_format"));
}

TEST(ExperimentErrors, NumbersAreStrict) {
  EXPECT_THAT(problems("seed: 1\nduration_s: .inf\nworld: {time_step_s: 1_000, substeps: 0x10}\n"),
              ElementsAre("x.yaml:2:13: duration_s: expected a number, got '.inf'",
                          "x.yaml:3:22: world.time_step_s: expected a number, got '1_000'",
                          "x.yaml:3:39: world.substeps: expected an integer, got '0x10'"));
}

TEST(ExperimentErrors, EnumNames) {
  EXPECT_THAT(problems("seed: 1\nobject:\n  shape: square\n  features: [{kind: bump}]\n"
                       "hand: {right: {tip: {shape: [round]}}}\n"),
              ElementsAre("x.yaml:5:29: hand.right.tip.shape: expected a tip shape, got a sequence; "
                          "allowed: flat, round",
                          "x.yaml:3:10: object.shape: 'square' is not a shape; allowed: sphere, disc, "
                          "box, bar, compound, mesh",
                          "x.yaml:4:21: object.features[0].kind: 'bump' is not a feature kind; allowed: "
                          "ridge, groove"));
}

TEST(ExperimentErrors, SeedMustBeAnUnsigned64BitInteger) {
  EXPECT_THAT(problems("seed: -1\n"),
              ElementsAre("x.yaml:1:7: seed: expected an unsigned 64-bit integer, got '-1'; "
                          "allowed [0, 18446744073709551615]"));
  EXPECT_THAT(problems("seed: 18446744073709551616\n"),
              ElementsAre(HasSubstr("x.yaml:1:7: seed: expected an unsigned 64-bit integer")));
}

// ---- required, empty, syntax ------------------------------------------------------------------

TEST(ExperimentErrors, MissingSeedIsReportedAtTheTopOfTheFile) {
  EXPECT_THAT(problems("# no seed here\nduration_s: 1\n"),
              ElementsAre("x.yaml:1:1: seed: required key is missing; allowed: an unsigned 64-bit "
                          "integer, e.g. 'seed: 1'"));
}

TEST(ExperimentErrors, EmptyFileIsAConfigError) {
  for (const std::string text : {"", "# only a comment\n", "---\n"}) {
    SCOPED_TRACE(text);
    EXPECT_THAT(problems(text), ElementsAre(StartsWith("x.yaml:1:1: the experiment file is empty; "
                                                       "allowed: a mapping of experiment keys with at least 'seed'")));
  }
  EXPECT_THAT(problems("- seed: 1\n"),
              ElementsAre(StartsWith("x.yaml:1:1: expected a mapping of experiment keys, got a sequence")));
  EXPECT_THAT(problems("seed: 1\n---\nseed: 2\n"),
              ElementsAre(StartsWith("x.yaml:3:1: a second YAML document is not allowed")));
}

TEST(ExperimentErrors, SyntaxErrorHasTheParserPosition) {
  EXPECT_THAT(file_problems("syntax_error.yaml"),
              ElementsAre(kData + "syntax_error.yaml:4:21: YAML syntax error: illegal map value"));
  EXPECT_THAT(problems("seed: 1\nworld: {substeps: 2\n"),
              ElementsAre("x.yaml:3:1: YAML syntax error: end of map flow not found"));
}

// ---- ranges and constraints -------------------------------------------------------------------

TEST(ExperimentErrors, OutOfRange) {
  EXPECT_THAT(problems("seed: 1\n"
                       "duration_s: 0\n"
                       "world: {time_step_s: 0.02, substeps: 65, solver_iterations: 0}\n"
                       "hand:\n"
                       "  left:\n"
                       "    tip:\n"
                       "      radius_m: 0.5\n"
                       "    link_lengths_m: [0.045, 0.4, 0.025]\n"
                       "object: {mass_kg: 20, collision_margin_m: -0.001}\n"
                       "output: {timeseries_every_ticks: 0}\n"),
              ElementsAre("x.yaml:2:13: duration_s: 0 is out of range; allowed (0, 3600] s",
                          "x.yaml:3:22: world.time_step_s: 0.02 is out of range; allowed (0, 0.01] s",
                          "x.yaml:3:38: world.substeps: 65 is out of range; allowed [1, 64]",
                          "x.yaml:3:61: world.solver_iterations: 0 is out of range; allowed [1, 1000]",
                          "x.yaml:8:29: hand.left.link_lengths_m[1]: 0.4 is out of range; allowed (0, 0.3] m",
                          "x.yaml:7:17: hand.left.tip.radius_m: 0.5 is out of range; allowed [0.002, 0.2] m",
                          "x.yaml:9:19: object.mass_kg: 20 is out of range; allowed (0, 10] kg",
                          "x.yaml:9:43: object.collision_margin_m: -0.001 is out of range; allowed [0, 0.005] m",
                          "x.yaml:10:34: output.timeseries_every_ticks: 0 is out of range; allowed [1, 100000]"));
}

TEST(ExperimentErrors, NameMustBeUsableInADirectoryName) {
  EXPECT_THAT(problems("seed: 1\nname: hold ball\n"),
              ElementsAre("x.yaml:2:7: name: 'hold ball' is not a valid name; allowed: letters, digits, "
                          "'_', '.' and '-' (at least one, not '.' or '..'), since it names run directories"));
  EXPECT_THAT(problems("seed: 1\nname: ..\n"), ElementsAre(HasSubstr("name: '..' is not a valid name")));
  EXPECT_THAT(problems("seed: 1\nname: a-b_c.1\n"), ElementsAre());
}

TEST(ExperimentErrors, JointLimitConstraints) {
  EXPECT_THAT(problems("seed: 1\n"
                       "hand:\n"
                       "  left:\n"
                       "    joint_min_deg: [-100, -30, -100]\n"
                       "    joint_max_deg: [100, -40, 10]\n"
                       "    initial_joint_deg: [0, -35, 20]\n"),
              ElementsAre("x.yaml:5:21: hand.left.joint_max_deg[0]: joint range 200 deg (from -100 to 100) "
                          "is too wide; allowed joint_max_deg[0] - joint_min_deg[0] <= 180 deg",
                          "x.yaml:4:27: hand.left.joint_min_deg[1]: -30 is not below joint_max_deg[1] = -40; "
                          "allowed joint_min_deg[1] < joint_max_deg[1]",
                          "x.yaml:6:33: hand.left.initial_joint_deg[2]: 20 is outside the joint limits; "
                          "allowed [-100, 10] deg (joint_min_deg[2], joint_max_deg[2])"));
}

TEST(ExperimentErrors, DefaultValueOutsideNewLimitsIsMarkedAsDefault) {
  // the default initial angle of the left base joint is 37.3 deg; the new limits exclude it
  EXPECT_THAT(problems("seed: 1\nhand:\n  left:\n    joint_max_deg: [30, -30, 10]\n"),
              ElementsAre("x.yaml:4:5: hand.left.initial_joint_deg[0]: 37.311620060733595 (default) is "
                          "outside the joint limits; allowed [-15, 30] deg (joint_min_deg[0], "
                          "joint_max_deg[0])"));
}

TEST(ExperimentErrors, FrictionAndTipConstraints) {
  EXPECT_THAT(problems("seed: 1\nobject: {friction_static: 0.5, friction_kinetic: 0.8}\n"
                       "hand: {right: {tip: {radius_m: 0.005}}}\n"),
              ElementsAre("x.yaml:3:32: hand.right.tip.radius_m: radius_m 0.005 is smaller than "
                          "half_width_m 0.01; allowed for a round tip: radius_m >= half_width_m",
                          "x.yaml:2:50: object.friction_kinetic: 0.8 is greater than friction_static = 0.5; "
                          "allowed friction_kinetic <= friction_static"));
  // a flat tip ignores its radius (but the radius must still be in its range)
  EXPECT_THAT(problems("seed: 1\nhand: {left: {tip: {radius_m: 0.005}}}\n"), ElementsAre());
}

TEST(ExperimentErrors, KineticFrictionOfTipsAndPalmIsAtMostTheStatic) {
  EXPECT_THAT(problems("seed: 1\nhand:\n  palm: {friction: 0.5, friction_kinetic: 0.6}\n"
                       "  left: {tip: {friction: 0.8, friction_kinetic: 0.9}}\n"
                       "  right: {tip: {friction_kinetic: 11}}\n"),
              ElementsAre("x.yaml:3:43: hand.palm.friction_kinetic: 0.6 is greater than friction = 0.5; "
                          "allowed friction_kinetic <= friction",
                          "x.yaml:4:49: hand.left.tip.friction_kinetic: 0.9 is greater than friction = 0.8; "
                          "allowed friction_kinetic <= friction",
                          "x.yaml:5:35: hand.right.tip.friction_kinetic: 11 is out of range; allowed [0, 10]",
                          "x.yaml:5:35: hand.right.tip.friction_kinetic: 11 is greater than friction = 1; "
                          "allowed friction_kinetic <= friction"));
}

// A kinetic coefficient that no layer gives equals the static one, whatever that is (so lowering
// `friction` alone is valid); a given one is kept, from the file or from --set.
TEST(ExperimentLoader, KineticFrictionFollowsTheStaticUnlessGiven) {
  const ExperimentConfig a = load_experiment_from_string(
      "seed: 1\nhand: {palm: {friction: 0.4}, left: {tip: {friction: 0.3}}}\nobject: {friction_static: 0.6}\n",
      "x.yaml", {"hand.right.tip.friction=0.7"});
  EXPECT_EQ(a.scene.hand.palm.friction_kinetic, 0.4);
  EXPECT_EQ(a.scene.hand.left.tip.friction_kinetic, 0.3);
  EXPECT_EQ(a.scene.hand.right.tip.friction_kinetic, 0.7);
  EXPECT_EQ(a.scene.object.friction_kinetic, 0.6);
  const ExperimentConfig b = load_experiment_from_string(
      "seed: 1\nhand: {left: {tip: {friction: 0.9, friction_kinetic: 0.5}}}\n", "x.yaml",
      {"object.friction_kinetic=0.7"});
  EXPECT_EQ(b.scene.hand.left.tip.friction_kinetic, 0.5);
  EXPECT_EQ(b.scene.hand.right.tip.friction_kinetic, 1.0);
  EXPECT_EQ(b.scene.object.friction_static, 1.0);
  EXPECT_EQ(b.scene.object.friction_kinetic, 0.7);
}

TEST(ExperimentErrors, ShapeConstraints) {
  EXPECT_THAT(problems("seed: 1\nobject:\n  shape: box\n  size_m: [0.04, 0]\n"
                       "  features: [{kind: ridge}]\n  parts: [{kind: sphere, radius_m: 0.01}]\n"),
              ElementsAre("x.yaml:4:18: object.size_m[1]: 0 is out of range; allowed (0, inf) m",
                          "x.yaml:5:13: object.features: features are only allowed on a sphere or disc, "
                          "not on a box; allowed: shape sphere or disc, or no features",
                          "x.yaml:6:10: object.parts: parts are only used by a compound object, not by a "
                          "box; allowed: shape compound, or no parts"));
  EXPECT_THAT(problems("seed: 1\nobject:\n  shape: compound\n"),
              ElementsAre("x.yaml:3:10: object.shape: a compound object has no parts; allowed: a list of "
                          "at least one part (sphere, cylinder or box)"));
  EXPECT_THAT(problems("seed: 1\nobject:\n  shape: compound\n  parts:\n    - {kind: cylinder, radius_m: 0.01}\n"
                       "    - {kind: box, half_extents_m: [0.01, -0.01], half_depth_m: 0.01}\n"),
              ElementsAre("x.yaml:5:7: object.parts[0].half_depth_m: 0 (default) is out of range; allowed (0, inf) m",
                          "x.yaml:6:42: object.parts[1].half_extents_m[1]: -0.01 is out of range; allowed (0, inf) m"));
  EXPECT_THAT(problems("seed: 1\nobject: {radius_m: 0.02, features: [{height_m: 0.02, width_m: 0.004}]}\n"),
              ElementsAre("x.yaml:2:48: object.features[0].height_m: 0.02 is out of range; allowed (0, 0.02) m "
                          "(below the object's radius_m)"));
  EXPECT_THAT(problems("seed: 1\nobject: {shape: disc, depth_m: 0}\n"),
              ElementsAre("x.yaml:2:32: object.depth_m: 0 is out of range; allowed (0, inf) m"));
}

TEST(ExperimentErrors, AnUnreadableValueIsNotCheckedAgain) {
  // joint_min_deg cannot be read, so the limits it takes part in are not checked either
  EXPECT_THAT(problems("seed: 1\nhand: {left: {joint_min_deg: [a, b, c], joint_max_deg: [-50, -150, -200]}}\n"),
              ElementsAre("x.yaml:2:31: hand.left.joint_min_deg[0]: expected a number, got 'a'",
                          "x.yaml:2:34: hand.left.joint_min_deg[1]: expected a number, got 'b'",
                          "x.yaml:2:37: hand.left.joint_min_deg[2]: expected a number, got 'c'"));
}

TEST(ExperimentErrors, SeveralErrorsInOneFileAreAllReported) {
  const std::string f = kData + "many_errors.yaml";
  try {
    load_experiment(f);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.exit_code(), 3);
    EXPECT_THAT(e.problems(),
                ElementsAre(f + ":5:13: world.substeps: expected an integer, got 'many'",
                            f + ":4:3: world.time_stpe_s: unknown key (did you mean 'time_step_s'?); "
                                "allowed keys: time_step_s, substeps, gravity_m_s2, solver_iterations",
                            f + ":8:21: hand.left.link_lengths_m: expected 3 numbers, got 2",
                            f + ":11:10: object.shape: 'square' is not a shape; allowed: sphere, disc, box, "
                                "bar, compound, mesh",
                            f + ":2:13: duration_s: -1 is out of range; allowed (0, 3600] s",
                            f + ":9:21: hand.left.tip.radius_m: 0.5 is out of range; allowed [0.002, 0.2] m"));
    // what() has them all, one per line
    EXPECT_EQ(std::string(e.what()).find(f + ":5:13:"), 0u);
    EXPECT_EQ(std::count(e.what(), e.what() + std::string(e.what()).size(), '\n'), 5);
  }
}

// ---- --set overrides --------------------------------------------------------------------------

TEST(ExperimentOverrides, NumberSequencePluginAndParamsAreSet) {
  const ExperimentConfig c = load_experiment_from_string(
      "seed: 1\nobject: {radius_m: 0.03}\ncontroller:\n  params: {normal_force_N: 0.3, k: 1}\n", "x.yaml",
      {"object.radius_m=0.02", "hand.left.initial_joint_deg=[1, -50, -5]",
       "controller.params.normal_force_N=0.4", "world={substeps: 2}", "description=hello world",
       "object.radius_m=0.021"});
  EXPECT_EQ(c.scene.object.radius_m, 0.021);  // the last --set wins
  EXPECT_EQ(c.scene.hand.left.initial_joint_deg, (std::array<double, 3>{1, -50, -5}));
  EXPECT_EQ(c.scene.world.substeps, 2);
  EXPECT_EQ(c.scene.world.time_step_s, 0.001);  // a mapping value changes only the keys it gives
  EXPECT_EQ(c.description, "hello world");
  ASSERT_EQ(c.controller.params.size(), 2u);
  EXPECT_EQ(c.controller.params.at("normal_force_N").value, "0.4");
  EXPECT_EQ(c.controller.params.at("normal_force_N").location.str(), "--set controller.params.normal_force_N");
  EXPECT_EQ(c.controller.params.at("k").location.str(), "x.yaml:4:33");
}

TEST(ExperimentOverrides, ChangingThePluginDropsTheParamsOfTheOtherPlugin) {
  const std::string yaml = "seed: 1\ncontroller:\n  plugin: a.b\n  params: {force: 0.3}\n";
  const ExperimentConfig other = load_experiment_from_string(yaml, "x.yaml", {"controller.plugin=x.y"});
  EXPECT_EQ(other.controller.name, "x.y");
  EXPECT_EQ(other.controller.location.str(), "--set controller.plugin");
  EXPECT_TRUE(other.controller.params.empty());
  // the same plugin keeps them; params given after the change are kept
  EXPECT_EQ(load_experiment_from_string(yaml, "x.yaml", {"controller.plugin=a.b"}).controller.params.size(), 1u);
  const ExperimentConfig later = load_experiment_from_string(
      yaml, "x.yaml", {"controller={plugin: x.y, params: {gain: 2}}", "controller.params.speed=1"});
  ASSERT_EQ(later.controller.params.size(), 2u);
  EXPECT_EQ(later.controller.params.at("gain").value, "2");
}

TEST(ExperimentOverrides, UnknownKeyIsLocatedAtTheSet) {
  EXPECT_THAT(problems("seed: 1\n", {"hand.left.link_lenghts_m=[0.04, 0.03, 0.02]", "hand.left.x=1"}),
              ElementsAre("--set hand.left.link_lenghts_m: hand.left.link_lenghts_m: unknown key "
                          "(did you mean 'link_lengths_m'?); allowed keys: base_W, link_lengths_m, "
                          "link_masses_kg, link_radius_m, joint_min_deg, joint_max_deg, "
                          "initial_joint_deg, joint_damping_Nm_s_rad, link_friction, tip",
                          "--set hand.left.x: hand.left.x: unknown key; allowed keys: base_W, "
                          "link_lengths_m, link_masses_kg, link_radius_m, joint_min_deg, joint_max_deg, "
                          "initial_joint_deg, joint_damping_Nm_s_rad, link_friction, tip"));
}

TEST(ExperimentOverrides, BadValuesAreReportedWithTheFileProblems) {
  EXPECT_THAT(problems("seed: 1\nworld: {substeps: x}\n",
                       {"object.radius_m=abc", "object.mass_kg=20", "world.substeps=[1", "abc",
                        "hand..left=1", "hand.left.link_lengths_m=0.05", "seed=-1"}),
              ElementsAre("x.yaml:2:19: world.substeps: expected an integer, got 'x'",
                          "--set object.radius_m: object.radius_m: expected a number, got 'abc'",
                          "--set world.substeps: world.substeps: cannot read the value '[1' as YAML (end of "
                          "sequence flow not found); allowed: a YAML scalar or flow value, e.g. 0.02 or [1, 2, 3]",
                          "--set abc: expected key.path=value, got 'abc'; allowed: e.g. --set object.radius_m=0.02",
                          "--set hand..left: hand..left: not a key path; allowed: key names joined by '.', "
                          "e.g. hand.left.tip.radius_m",
                          "--set hand.left.link_lengths_m: hand.left.link_lengths_m: expected 3 numbers, got '0.05'",
                          "--set seed: seed: expected an unsigned 64-bit integer, got '-1'; allowed "
                          "[0, 18446744073709551615]",
                          "--set object.mass_kg: object.mass_kg: 20 is out of range; allowed (0, 10] kg"));
}

TEST(ExperimentOverrides, SeedMustStillBeInTheFile) {
  EXPECT_THAT(problems("duration_s: 1\n", {"seed=3"}),
              ElementsAre(HasSubstr("x.yaml:1:1: seed: required key is missing")));
}

TEST(ExperimentOverrides, ListOfMappingsIsReplacedWhole) {
  const ExperimentConfig c = load_experiment(kData + "with_object.yaml",
                                             {"object.features=[{kind: groove, height_m: 0.001}]"});
  ASSERT_EQ(c.scene.object.features.size(), 1u);
  EXPECT_EQ(c.scene.object.features[0].kind, FeatureKind::groove);
  EXPECT_EQ(c.scene.object.features[0].height_m, 0.001);
  EXPECT_EQ(c.scene.object.features[0].angle_deg, 90.0);  // the struct default, not the file's
  EXPECT_TRUE(load_experiment(kData + "with_object.yaml", {"object.features=[]"}).scene.object.features.empty());
}

// ---- object files -----------------------------------------------------------------------------

TEST(ExperimentObjectFile, RelativePathAndKeysBesideFileOverrideIt) {
  const ExperimentConfig c = load_experiment(kData + "with_object.yaml");
  const ObjectConfig& o = c.scene.object;
  EXPECT_EQ(o.name, "ridge_ball");              // from the object file
  EXPECT_EQ(o.radius_m, 0.025);                 // from the object file
  ASSERT_EQ(o.features.size(), 1u);             // from the object file
  EXPECT_EQ(o.features[0].width_m, 0.004);
  EXPECT_EQ(o.friction_kinetic, 0.8);           // from the object file
  EXPECT_EQ(o.mass_kg, 0.05);                   // beside `file:`
  EXPECT_EQ(o.X_WO.y_m, 0.07);                  // beside `file:`
  EXPECT_EQ(o.depth_m, 0.03);                   // default
  EXPECT_EQ(c.object_file, kData + "objects/ridge_ball.yaml");
  EXPECT_EQ(c.source_path, kData + "with_object.yaml");
}

TEST(ExperimentObjectFile, PathThroughParentFolder) {
  const ExperimentConfig c = load_experiment(kData + "sub/parent_object.yaml");
  EXPECT_EQ(c.scene.object.shape, ObjectShape::box);
  EXPECT_EQ(c.scene.object.name, "square_from_sub");
  EXPECT_EQ(c.object_file, kData + "objects/square.yaml");
}

// `--set object.file=F` is as if the experiment named F: the object comes from F, the keys the
// experiment writes beside `file:` (its pose and mass here) still apply on top, and other
// overrides on top of those (a sweep over object files keeps the experiment's placement).
TEST(ExperimentObjectFile, SetObjectFileReplacesTheFileAndKeepsTheKeysBesideIt) {
  const ExperimentConfig c =
      load_experiment(kData + "with_object.yaml", {"object.depth_m=0.02", "object.file=objects/square.yaml"});
  EXPECT_EQ(c.scene.object.shape, ObjectShape::box);
  EXPECT_EQ(c.scene.object.name, "square");
  EXPECT_TRUE(c.scene.object.features.empty());
  EXPECT_EQ(c.scene.object.mass_kg, 0.05);  // beside `file:` in the experiment
  EXPECT_EQ(c.scene.object.X_WO.y_m, 0.07); // beside `file:` in the experiment
  EXPECT_EQ(c.scene.object.depth_m, 0.02);  // the other override, whatever its order
  EXPECT_EQ(c.object_file, kData + "objects/square.yaml");
}

TEST(ExperimentObjectFile, ProblemsInTheObjectFileAreLocatedThere) {
  const std::string obj = kData + "objects/bad_values.yaml";
  EXPECT_THAT(file_problems("bad_object.yaml"),
              ElementsAre(obj + ":5:1: object.frction_static: unknown key (did you mean 'friction_static'?); "
                                "allowed keys: name, shape, radius_m, size_m, depth_m, features, parts, mass_kg, "
                                "friction_static, friction_kinetic, collision_margin_m, X_WO, mesh",
                          obj + ":4:10: object.mass_kg: 20 is out of range; allowed (0, 10] kg"));
}

// A mesh's rotations and origin: read in order, written back by the resolved config, and checked
// with locations (an unknown axis or origin lists the allowed names; an angle is within ±360°).
TEST(ExperimentMesh, RotationsAndOriginAreReadAndChecked) {
  const std::string mesh =
      std::string(HAPTEX_SOURCE_DIR) + "/../shared/testdata/meshes/ycb/YcbFoamBrick/textured_simple_reoriented.obj";
  const std::string head = "seed: 1\nobject:\n  shape: mesh\n  mesh:\n    file: " + mesh + "\n";
  const ExperimentConfig c = load_experiment_from_string(
      head + "    rotations: [{axis: z, angle_deg: -70.3}, {axis: y, angle_deg: -90}]\n    origin: centroid\n", "x.yaml");
  const MeshConfig& m = c.scene.object.mesh;
  ASSERT_EQ(m.rotations.size(), 2u);
  EXPECT_EQ(m.rotations[0].axis, Axis3::z);
  EXPECT_EQ(m.rotations[0].angle_deg, -70.3);
  EXPECT_EQ(m.rotations[1].axis, Axis3::y);
  EXPECT_EQ(m.rotations[1].angle_deg, -90.0);
  EXPECT_EQ(m.origin, MeshOrigin::centroid);
  const ExperimentConfig again = load_experiment_from_string(resolved_yaml(c), "resolved.yaml");
  ASSERT_EQ(again.scene.object.mesh.rotations.size(), 2u);
  EXPECT_EQ(again.scene.object.mesh.rotations[0].angle_deg, -70.3);
  EXPECT_EQ(again.scene.object.mesh.origin, MeshOrigin::centroid);
  EXPECT_THAT(problems(head + "    rotations: [{axis: w, angle_deg: 40}]\n    origin: middle\n"),
              ElementsAre("x.yaml:6:24: object.mesh.rotations[0].axis: 'w' is not a rotation axis; allowed: x, y, z",
                          "x.yaml:7:13: object.mesh.origin: 'middle' is not a mesh origin; allowed: file, centroid, "
                          "bounds_centre"));
  EXPECT_THAT(problems(head + "    rotations: [{axis: x, angle_deg: 10}, {axis: y, angle_deg: 400}]\n"),
              ElementsAre("x.yaml:6:64: object.mesh.rotations[1].angle_deg: 400 is out of range; allowed [-360, 360] deg"));
}

// collision: slabs is read and written back; an unknown collision lists every allowed one.
TEST(ExperimentMesh, SlabsCollisionIsReadWrittenBackAndListedWhenWrong) {
  const std::string mesh =
      std::string(HAPTEX_SOURCE_DIR) + "/../shared/testdata/meshes/ycb/YcbMustardBottle/textured_simple_reoriented.obj";
  const std::string head = "seed: 1\nobject:\n  shape: mesh\n  mesh:\n    file: " + mesh + "\n";
  const ExperimentConfig c = load_experiment_from_string(head + "    collision: slabs\n", "x.yaml");
  EXPECT_EQ(c.scene.object.mesh.collision, MeshCollision::slabs);
  EXPECT_EQ(load_experiment_from_string(resolved_yaml(c), "resolved.yaml").scene.object.mesh.collision,
            MeshCollision::slabs);
  EXPECT_THAT(problems(head + "    collision: slices\n"),
              ElementsAre("x.yaml:6:16: object.mesh.collision: 'slices' is not a mesh collision; allowed: hull, "
                          "decomposition, slabs, file:<path of a convex decomposition>"));
}

TEST(ExperimentObjectFile, AnObjectFileCannotNameAnotherFile) {
  EXPECT_THAT(file_problems("nested_object_file.yaml"),
              ElementsAre(kData + "objects/names_a_file.yaml:1:1: object.file: not allowed inside an object "
                                  "file; allowed only in the experiment's object mapping"));
}

TEST(ExperimentObjectFile, MissingObjectFileIsAnInputErrorNamingPathKeyAndLocation) {
  try {
    load_experiment(kData + "missing_object.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_EQ(std::string(e.what()), "object file not found: " + kData + "objects/no_such_object.yaml (object.file at " +
                                         kData + "missing_object.yaml:3:9)");
  }
  EXPECT_THROW(load_experiment(kData + "only_seed.yaml", {"object.file=nope.yaml"}), InputError);
}

TEST(ExperimentObjectFile, MissingExperimentFileIsAnInputError) {
  try {
    load_experiment(kData + "nope.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_EQ(std::string(e.what()), "experiment file not found: " + kData + "nope.yaml");
  }
  EXPECT_THROW(load_experiment(kData + "objects"), InputError);  // a folder
}

// The experiments shipped in the repository load (their object files are found through "..").
TEST(ExperimentObjectFile, ShippedHoldBallExperimentLoads) {
  const std::string path = std::string(HAPTEX_SOURCE_DIR) + "/experiments/hold_ball.yaml";
  const ExperimentConfig c = load_experiment(path);
  EXPECT_EQ(c.name, "hold_ball");
  EXPECT_EQ(c.scene.object.name, "ball");
  EXPECT_EQ(c.object_file, std::string(HAPTEX_SOURCE_DIR) + "/objects/ball.yaml");
  EXPECT_EQ(c.controller.params.at("normal_force_N").value, "0.3");
  EXPECT_EQ(c.controller.location.str(), path + ":15:11");
}

// ---- exploration section ------------------------------------------------------------------

TEST(ExplorationSection, AbsentMeansDisabledAndTheResolvedConfigHasNoSection) {
  const ExperimentConfig c = load_experiment_from_string("seed: 1\n", "x.yaml");
  EXPECT_FALSE(c.exploration.enabled);
  EXPECT_EQ(resolved_yaml(c).find("exploration"), std::string::npos);
}

TEST(ExplorationSection, IsReadAndRoundTrips) {
  const std::string yaml =
      "seed: 1\n"
      "exploration:\n"
      "  enabled: true\n"
      "  direction: counter_clockwise\n"
      "  planner: {plugin: haptex.planner.pure_rolling, params: {contact_speed_m_s: 0.02}}\n"
      "  object_model: {shape: disc, radius_m: 0.02, mass_kg: 0.01}\n"
      "  startup_duration_s: 0.1\n"
      "  phase_time_limit_s: 5\n"
      "  start_margin_deg: 12\n"
      "  stop_margin_deg: 4\n"
      "  workspace_limit_margin_deg: 2\n"
      "  max_consecutive_bypasses: 3\n"
      "  phase1_palm_contact: false\n"
      "  stop_after_rotation_deg: 720\n"
      "  max_phase1_rotation_deg: 45\n"
      "  contact_travel_deg: 30\n"
      "  pad_recentre_speed_m_s: 0.04\n"
      "  normal_force_N: 0.4\n"
      "  hold_force_N: 0.7\n"
      "  internal_force_N: 0.8\n"
      "  planner_mu: 0.9\n"
      "  grasp_max_force_N: 4\n";
  const ExperimentConfig c = load_experiment_from_string(yaml, "x.yaml");
  const ExplorationConfig& e = c.exploration;
  EXPECT_TRUE(e.enabled);
  EXPECT_EQ(e.direction, ExplorationDirection::counter_clockwise);
  EXPECT_EQ(e.planner.name, "haptex.planner.pure_rolling");
  EXPECT_EQ(e.planner.params.at("contact_speed_m_s").value, "0.02");
  EXPECT_EQ(e.planner.key_path, "exploration.planner");
  EXPECT_EQ(e.object_model.shape, PlannerModelShape::disc);
  EXPECT_EQ(e.object_model.radius_m, 0.02);
  EXPECT_EQ(e.object_model.mass_kg, 0.01);
  EXPECT_EQ(e.startup_duration_s, 0.1);
  EXPECT_EQ(e.phase_time_limit_s, 5.0);
  EXPECT_EQ(e.start_margin_deg, 12.0);
  EXPECT_EQ(e.stop_margin_deg, 4.0);
  EXPECT_EQ(e.workspace_limit_margin_deg, 2.0);
  EXPECT_EQ(e.max_consecutive_bypasses, 3);
  EXPECT_FALSE(e.phase1_palm_contact);
  EXPECT_EQ(e.stop_after_rotation_deg, 720.0);
  EXPECT_EQ(e.max_phase1_rotation_deg, 45.0);
  EXPECT_EQ(e.contact_travel_deg, 30.0);
  EXPECT_EQ(e.pad_recentre_speed_m_s, 0.04);
  EXPECT_EQ(e.normal_force_N, 0.4);
  EXPECT_EQ(e.hold_force_N, 0.7);
  EXPECT_EQ(e.internal_force_N, 0.8);
  EXPECT_EQ(e.planner_mu, 0.9);
  EXPECT_EQ(e.grasp_max_force_N, 4.0);
  const std::string text = resolved_yaml(c);
  const ExperimentConfig again = load_experiment_from_string(text, "x.yaml");
  EXPECT_EQ(resolved_yaml(again), text);
  EXPECT_EQ(again.exploration.planner.params.at("contact_speed_m_s").value, "0.02");
  EXPECT_EQ(again.exploration.pad_recentre_speed_m_s, 0.04);
}

TEST(ExperimentErrors, TactileFormatIsNpyOrCsv) {
  EXPECT_THAT(problems("seed: 1\noutput: {tactile_format: png}\n"),
              ElementsAre("x.yaml:2:26: output.tactile_format: 'png' is not a tactile format; allowed: npy, csv"));
  EXPECT_THAT(problems("seed: 1\noutput: {tactile_format: csv}\n"), testing::IsEmpty());
}

TEST(ExplorationSection, UnknownKeysAndRangesAreLocated) {
  EXPECT_THAT(problems("seed: 1\nexploration:\n  enabeld: true\n"),
              ElementsAre(StartsWith("x.yaml:3:3: exploration.enabeld: unknown key (did you mean 'enabled'?); "
                                     "allowed keys: enabled, direction, planner,")));
  EXPECT_THAT(problems("seed: 1\nexploration:\n  direction: sideways\n"),
              ElementsAre("x.yaml:3:14: exploration.direction: 'sideways' is not a direction; allowed: "
                          "clockwise, counter_clockwise"));
  EXPECT_THAT(problems("seed: 1\nexploration:\n  stop_margin_deg: 12\n"),
              ElementsAre(HasSubstr("exploration.start_margin_deg: 10 (default) is out of range; allowed (12, 90] deg")));
  EXPECT_THAT(problems("seed: 1\nexploration: {object_model: {shape: bar}, normal_force_N: 0}\n"),
              ElementsAre(HasSubstr("exploration.object_model.shape: 'bar' is not a planner model; allowed: sphere, disc, box, ellipse"),
                          HasSubstr("exploration.normal_force_N: 0 is out of range; allowed (0, 5] N")));
  EXPECT_THAT(problems("seed: 1\nexploration:\n  pad_recentre_speed_m_s: -0.01\n"),
              ElementsAre("x.yaml:3:27: exploration.pad_recentre_speed_m_s: -0.01 is out of range; allowed [0, 1] m/s"));
  // a box model needs a positive size (its pose is tracked from the contacts on its faces)
  EXPECT_THAT(problems("seed: 1\nexploration: {object_model: {shape: box, size_m: [0, 0.04]}}\n"),
              ElementsAre(HasSubstr("exploration.object_model.size_m[0]: 0 is out of range; allowed (0, 0.4] m")));
  EXPECT_TRUE(problems("seed: 1\nexploration: {object_model: {shape: box, size_m: [0.04, 0.03]}}\n").empty());
  EXPECT_THAT(problems("seed: 1\n", {"exploration.planner.colour=red"}),
              ElementsAre(HasSubstr("exploration.planner.colour: unknown key; allowed keys: plugin, params")));
}

}  // namespace
}  // namespace haptex

namespace haptex {
namespace {

TEST(ExperimentSensors, ListOfPluginChoicesWithLocations) {
  const ExperimentConfig c = load_experiment_from_string(
      "seed: 1\nsensors:\n  - plugin: haptex.sensor.tactile_array\n    params: {rows: 4}\n"
      "  - {plugin: haptex.sensor.fingertip_force}\n",
      "x.yaml");
  ASSERT_EQ(c.sensors.size(), 2u);
  EXPECT_EQ(c.sensors[0].name, "haptex.sensor.tactile_array");
  EXPECT_EQ(c.sensors[0].key_path, "sensors[0]");
  EXPECT_EQ(c.sensors[0].params.at("rows").value, "4");
  EXPECT_EQ(c.sensors[1].name, "haptex.sensor.fingertip_force");
  EXPECT_EQ(c.sensors[1].location.line, 5);
  // The resolved config reads back to the same sensors.
  const ExperimentConfig again = load_experiment_from_string(resolved_yaml(c), "r.yaml");
  ASSERT_EQ(again.sensors.size(), 2u);
  EXPECT_EQ(again.sensors[0].params.at("rows").value, "4");
  EXPECT_EQ(again.sensors[1].name, "haptex.sensor.fingertip_force");
}

TEST(ExperimentSensors, UnknownKeyInASensorIsLocated) {
  try {
    load_experiment_from_string("seed: 1\nsensors:\n  - plugn: x.y\n", "x.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:3:5: sensors[0].plugn: unknown key (did you mean 'plugin'?)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace haptex
