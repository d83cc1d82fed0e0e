// Defaults, every key, and resolved_yaml(): what the loader fills in, and that the resolved text
// loads back to the identical config (compared field by field, doubles bit for bit).
#include "experiment/experiment.h"

#include "core/errors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace haptex {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kData = std::string(HAPTEX_SOURCE_DIR) + "/tests/engine/experiment/data/";

// ---- field-by-field comparison (written out, so that it does not share a field list with the
// code under test) ------------------------------------------------------------------------------

void expect_same(const Pose2& a, const Pose2& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
}

void expect_same(const Vec2& a, const Vec2& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
}

void expect_same(const TipConfig& a, const TipConfig& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.radius_m, b.radius_m);
  EXPECT_EQ(a.half_width_m, b.half_width_m);
  EXPECT_EQ(a.thickness_m, b.thickness_m);
  EXPECT_EQ(a.stiffness_N_m, b.stiffness_N_m);
  EXPECT_EQ(a.damping_N_s_m, b.damping_N_s_m);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.friction_kinetic, b.friction_kinetic);
}

void expect_same(const FingerConfig& a, const FingerConfig& b, const std::string& what) {
  SCOPED_TRACE(what);
  expect_same(a.base_W, b.base_W, "base_W");
  EXPECT_EQ(a.link_lengths_m, b.link_lengths_m);
  EXPECT_EQ(a.link_masses_kg, b.link_masses_kg);
  EXPECT_EQ(a.link_radius_m, b.link_radius_m);
  EXPECT_EQ(a.joint_min_deg, b.joint_min_deg);
  EXPECT_EQ(a.joint_max_deg, b.joint_max_deg);
  EXPECT_EQ(a.initial_joint_deg, b.initial_joint_deg);
  EXPECT_EQ(a.joint_damping_Nm_s_rad, b.joint_damping_Nm_s_rad);
  EXPECT_EQ(a.link_friction, b.link_friction);
  expect_same(a.tip, b.tip, "tip");
}

void expect_same(const ObjectConfig& a, const ObjectConfig& b) {
  SCOPED_TRACE("object");
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.radius_m, b.radius_m);
  expect_same(a.size_m, b.size_m, "size_m");
  EXPECT_EQ(a.depth_m, b.depth_m);
  ASSERT_EQ(a.features.size(), b.features.size());
  for (size_t i = 0; i < a.features.size(); ++i) {
    SCOPED_TRACE("features[" + std::to_string(i) + "]");
    EXPECT_EQ(a.features[i].kind, b.features[i].kind);
    EXPECT_EQ(a.features[i].angle_deg, b.features[i].angle_deg);
    EXPECT_EQ(a.features[i].height_m, b.features[i].height_m);
    EXPECT_EQ(a.features[i].width_m, b.features[i].width_m);
  }
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    SCOPED_TRACE("parts[" + std::to_string(i) + "]");
    EXPECT_EQ(a.parts[i].kind, b.parts[i].kind);
    EXPECT_EQ(a.parts[i].radius_m, b.parts[i].radius_m);
    expect_same(a.parts[i].half_extents_m, b.parts[i].half_extents_m, "half_extents_m");
    EXPECT_EQ(a.parts[i].half_depth_m, b.parts[i].half_depth_m);
    expect_same(a.parts[i].X_OP, b.parts[i].X_OP, "X_OP");
  }
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.friction_static, b.friction_static);
  EXPECT_EQ(a.friction_kinetic, b.friction_kinetic);
  EXPECT_EQ(a.collision_margin_m, b.collision_margin_m);
  expect_same(a.X_WO, b.X_WO, "X_WO");
}

// Every configuration field; not source_path / object_file (where it was read from) and not the
// locations (where in the text).
void expect_same(const ExperimentConfig& a, const ExperimentConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.duration_s, b.duration_s);
  const WorldConfig& wa = a.scene.world;
  const WorldConfig& wb = b.scene.world;
  EXPECT_EQ(wa.time_step_s, wb.time_step_s);
  EXPECT_EQ(wa.substeps, wb.substeps);
  expect_same(wa.gravity_m_s2, wb.gravity_m_s2, "gravity_m_s2");
  EXPECT_EQ(wa.solver_iterations, wb.solver_iterations);
  const PalmConfig& pa = a.scene.hand.palm;
  const PalmConfig& pb = b.scene.hand.palm;
  EXPECT_EQ(pa.enabled, pb.enabled);
  EXPECT_EQ(pa.width_m, pb.width_m);
  EXPECT_EQ(pa.thickness_m, pb.thickness_m);
  EXPECT_EQ(pa.top_y_m, pb.top_y_m);
  EXPECT_EQ(pa.friction, pb.friction);
  EXPECT_EQ(pa.friction_kinetic, pb.friction_kinetic);
  expect_same(a.scene.hand.left, b.scene.hand.left, "hand.left");
  expect_same(a.scene.hand.right, b.scene.hand.right, "hand.right");
  expect_same(a.scene.object, b.scene.object);
  EXPECT_EQ(a.controller.name, b.controller.name);
  EXPECT_EQ(a.controller.key_path, b.controller.key_path);
  ASSERT_EQ(a.controller.params.size(), b.controller.params.size());
  for (const auto& [name, param] : a.controller.params) {
    SCOPED_TRACE("controller.params." + name);
    ASSERT_EQ(b.controller.params.count(name), 1u);
    EXPECT_EQ(param.value, b.controller.params.at(name).value);
    EXPECT_EQ(param.is_scalar, b.controller.params.at(name).is_scalar);
  }
  EXPECT_EQ(a.output.timeseries_every_ticks, b.output.timeseries_every_ticks);
}

// Writes, reloads and compares; also checks that writing again gives the same text.
void expect_round_trip(const ExperimentConfig& config) {
  const std::string text = resolved_yaml(config, {{"haptex_version", "0.1.0"}, {"git", "abc 123"}});
  ExperimentConfig again;
  try {
    again = load_experiment_from_string(text, "resolved.yaml");
  } catch (const HaptexError& e) {
    FAIL() << e.what() << "\n" << text;
  }
  expect_same(config, again);
  EXPECT_EQ(resolved_yaml(again, {{"haptex_version", "0.1.0"}, {"git", "abc 123"}}), text);
}

// ---- defaults ---------------------------------------------------------------------------------

TEST(ExperimentDefaults, OnlySeedGivesTheStructDefaults) {
  const ExperimentConfig config = load_experiment(kData + "only_seed.yaml");
  ExperimentConfig expected;
  expected.seed = 1;
  expect_same(config, expected);
  // spot checks against the documented values, so that a wrong default in the structs shows too
  EXPECT_EQ(config.name, "experiment");
  EXPECT_EQ(config.duration_s, 3.0);
  EXPECT_EQ(config.scene.world.time_step_s, 1e-3);
  EXPECT_EQ(config.scene.hand.left.tip.shape, TipShape::flat);
  EXPECT_EQ(config.scene.hand.right.tip.shape, TipShape::round);
  EXPECT_EQ(config.scene.hand.left.base_W.theta_rad, deg_to_rad(90.0));
  EXPECT_EQ(config.scene.hand.right.joint_min_deg[1], 30.0);
  EXPECT_EQ(config.scene.object.shape, ObjectShape::sphere);
  EXPECT_EQ(config.controller.name, "haptex.controller.hold_impedance");
  EXPECT_TRUE(config.controller.params.empty());
  EXPECT_EQ(config.controller.key_path, "controller");
  EXPECT_EQ(config.source_path, kData + "only_seed.yaml");
  EXPECT_EQ(config.object_file, "");
}

TEST(ExperimentDefaults, DefaultControllerIsLocatedAtTheFile) {
  const ExperimentConfig config = load_experiment_from_string("seed: 1\n", "x.yaml");
  EXPECT_EQ(config.controller.location.str(), "x.yaml");
}

TEST(SourceLocation, Str) {
  EXPECT_EQ((SourceLocation{"experiments/x.yaml", 12, 7}.str()), "experiments/x.yaml:12:7");
  EXPECT_EQ((SourceLocation{"x.yaml", 0, 0}.str()), "x.yaml");
  EXPECT_EQ((SourceLocation{"--set hand.left.x", 0, 0}.str()), "--set hand.left.x");
}

// ---- every key --------------------------------------------------------------------------------

TEST(ExperimentKeys, EveryKeyIsRead) {
  const ExperimentConfig c = load_experiment(kData + "every_key.yaml");
  EXPECT_EQ(c.name, "every_key.v2-test");
  EXPECT_EQ(c.description, "All keys: set.");
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  EXPECT_EQ(c.duration_s, 12.5);
  const WorldConfig& w = c.scene.world;
  EXPECT_EQ(w.time_step_s, 0.0005);
  EXPECT_EQ(w.substeps, 4);
  EXPECT_EQ(w.gravity_m_s2.x, 0.5);
  EXPECT_EQ(w.gravity_m_s2.y, -9.7);
  EXPECT_EQ(w.solver_iterations, 50);
  const PalmConfig& palm = c.scene.hand.palm;
  EXPECT_FALSE(palm.enabled);
  EXPECT_EQ(palm.width_m, 0.09);
  EXPECT_EQ(palm.thickness_m, 0.02);
  EXPECT_EQ(palm.top_y_m, -0.001);
  EXPECT_EQ(palm.friction, 0.7);
  EXPECT_EQ(palm.friction_kinetic, 0.55);

  const FingerConfig& l = c.scene.hand.left;
  EXPECT_EQ(l.base_W.x_m, -0.051);
  EXPECT_EQ(l.base_W.y_m, 0.002);
  EXPECT_EQ(l.base_W.theta_rad, deg_to_rad(88.5));
  EXPECT_EQ(l.link_lengths_m, (std::array<double, 3>{0.046, 0.036, 0.026}));
  EXPECT_EQ(l.link_masses_kg, (std::array<double, 3>{0.016, 0.011, 0.009}));
  EXPECT_EQ(l.link_radius_m, 0.007);
  EXPECT_EQ(l.joint_min_deg, (std::array<double, 3>{-16, -141, -101}));
  EXPECT_EQ(l.joint_max_deg, (std::array<double, 3>{94, -29, 11}));
  EXPECT_EQ(l.initial_joint_deg, (std::array<double, 3>{30.25, -80.5, -40.125}));
  EXPECT_EQ(l.joint_damping_Nm_s_rad, 0.01);
  EXPECT_EQ(l.link_friction, 0.9);
  EXPECT_EQ(l.tip.shape, TipShape::round);
  EXPECT_EQ(l.tip.radius_m, 0.03);
  EXPECT_EQ(l.tip.half_width_m, 0.011);
  EXPECT_EQ(l.tip.thickness_m, 0.005);
  EXPECT_EQ(l.tip.stiffness_N_m, 2000.0);
  EXPECT_EQ(l.tip.damping_N_s_m, 6.0);
  EXPECT_EQ(l.tip.friction, 0.8);
  EXPECT_EQ(l.tip.friction_kinetic, 0.65);

  const FingerConfig& r = c.scene.hand.right;
  EXPECT_EQ(r.base_W.x_m, 0.052);
  EXPECT_EQ(r.base_W.y_m, 0.003);
  EXPECT_EQ(r.base_W.theta_rad, deg_to_rad(91.5));
  EXPECT_EQ(r.link_lengths_m, (std::array<double, 3>{0.047, 0.037, 0.027}));
  EXPECT_EQ(r.link_masses_kg, (std::array<double, 3>{0.017, 0.012, 0.0095}));
  EXPECT_EQ(r.link_radius_m, 0.0065);
  EXPECT_EQ(r.joint_min_deg, (std::array<double, 3>{-96, 31, -11}));
  EXPECT_EQ(r.joint_max_deg, (std::array<double, 3>{16, 141, 101}));
  EXPECT_EQ(r.initial_joint_deg, (std::array<double, 3>{-30.5, 80.25, 40.75}));
  EXPECT_EQ(r.joint_damping_Nm_s_rad, 0.02);
  EXPECT_EQ(r.link_friction, 0.85);
  EXPECT_EQ(r.tip.shape, TipShape::flat);
  EXPECT_EQ(r.tip.radius_m, 0.024);
  EXPECT_EQ(r.tip.half_width_m, 0.012);
  EXPECT_EQ(r.tip.thickness_m, 0.006);
  EXPECT_EQ(r.tip.stiffness_N_m, 3000.0);
  EXPECT_EQ(r.tip.damping_N_s_m, 7.0);
  EXPECT_EQ(r.tip.friction, 0.75);
  EXPECT_EQ(r.tip.friction_kinetic, 0.7);

  const ObjectConfig& o = c.scene.object;
  EXPECT_EQ(o.name, "ridged_disc");
  EXPECT_EQ(o.shape, ObjectShape::disc);
  EXPECT_EQ(o.radius_m, 0.021);
  EXPECT_EQ(o.size_m.x, 0.05);
  EXPECT_EQ(o.size_m.y, 0.06);
  EXPECT_EQ(o.depth_m, 0.025);
  ASSERT_EQ(o.features.size(), 2u);
  EXPECT_EQ(o.features[0].kind, FeatureKind::groove);
  EXPECT_EQ(o.features[0].angle_deg, 45.0);
  EXPECT_EQ(o.features[0].height_m, 0.002);
  EXPECT_EQ(o.features[0].width_m, 0.003);
  EXPECT_EQ(o.features[1].kind, FeatureKind::ridge);
  EXPECT_EQ(o.features[1].angle_deg, -120.5);
  EXPECT_EQ(o.features[1].height_m, 0.0025);
  EXPECT_EQ(o.features[1].width_m, 0.0035);
  EXPECT_TRUE(o.parts.empty());
  EXPECT_EQ(o.mass_kg, 0.04);
  EXPECT_EQ(o.friction_static, 0.9);
  EXPECT_EQ(o.friction_kinetic, 0.6);
  EXPECT_EQ(o.collision_margin_m, 0.0004);
  EXPECT_EQ(o.X_WO.x_m, 0.001);
  EXPECT_EQ(o.X_WO.y_m, 0.061);
  EXPECT_EQ(o.X_WO.theta_rad, deg_to_rad(12.5));

  EXPECT_EQ(c.controller.name, "haptex.controller.test_all_keys");
  ASSERT_EQ(c.controller.params.size(), 3u);
  EXPECT_EQ(c.controller.params.at("normal_force_N").value, "0.35");
  EXPECT_TRUE(c.controller.params.at("normal_force_N").is_scalar);
  EXPECT_EQ(c.controller.params.at("normal_force_N").location.str(), kData + "every_key.yaml:70:5");
  EXPECT_EQ(c.controller.params.at("mode").value, "slow");
  EXPECT_FALSE(c.controller.params.at("gains").is_scalar);
  EXPECT_EQ(c.controller.params.at("gains").value, "[1, 2]");
  EXPECT_EQ(c.controller.location.str(), kData + "every_key.yaml:68:11");
  EXPECT_EQ(c.output.timeseries_every_ticks, 10);
}

TEST(ExperimentKeys, CompoundPartsAreRead) {
  const ExperimentConfig c = load_experiment(kData + "compound.yaml");
  const ObjectConfig& o = c.scene.object;
  EXPECT_EQ(o.shape, ObjectShape::compound);
  ASSERT_EQ(o.parts.size(), 3u);
  EXPECT_EQ(o.parts[0].kind, PrimitiveKind::sphere);
  EXPECT_EQ(o.parts[0].radius_m, 0.01);
  EXPECT_EQ(o.parts[0].X_OP.x_m, -0.03);
  EXPECT_EQ(o.parts[1].kind, PrimitiveKind::cylinder);
  EXPECT_EQ(o.parts[1].half_depth_m, 0.01);
  EXPECT_EQ(o.parts[1].X_OP.theta_rad, deg_to_rad(90.0));
  EXPECT_EQ(o.parts[2].kind, PrimitiveKind::box);
  EXPECT_EQ(o.parts[2].half_extents_m.x, 0.008);
  EXPECT_EQ(o.parts[2].half_extents_m.y, 0.006);
  EXPECT_EQ(o.parts[2].X_OP.theta_rad, deg_to_rad(33.3));
}

TEST(ExperimentKeys, NumbersAndBooleansInTheirYamlSpellings) {
  const ExperimentConfig c = load_experiment_from_string(
      "seed: +42\nduration_s: 1e1\nworld: {time_step_s: .001, gravity_m_s2: [-0., \"-9.5\"]}\n"
      "hand: {palm: {enabled: False}}\n",
      "x.yaml");
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.duration_s, 10.0);
  EXPECT_EQ(c.scene.world.time_step_s, 0.001);
  EXPECT_TRUE(std::signbit(c.scene.world.gravity_m_s2.x));
  EXPECT_EQ(c.scene.world.gravity_m_s2.y, -9.5);
  EXPECT_FALSE(c.scene.hand.palm.enabled);
}

TEST(ExperimentKeys, ProvenanceIsAcceptedAndIgnored) {
  const ExperimentConfig c = load_experiment_from_string(
      "seed: 1\nprovenance: {haptex_version: 9.9, anything: [1, {x: 2}]}\n", "x.yaml");
  expect_same(c, load_experiment_from_string("seed: 1\n", "y.yaml"));
}

// ---- resolved_yaml ----------------------------------------------------------------------------

TEST(ResolvedYaml, DefaultConfigRoundTrips) {
  ExperimentConfig config;
  config.seed = 1;
  expect_round_trip(config);
}

TEST(ResolvedYaml, EveryKeyRoundTrips) {
  const ExperimentConfig config = load_experiment(kData + "every_key.yaml");
  expect_round_trip(config);
  // a list-valued param stays one flow value, and what follows it keeps its block style
  const std::string text = resolved_yaml(config, {{"haptex_version", "0.1.0"}, {"note", "a: b"}});
  EXPECT_THAT(text, HasSubstr("  params:\n    gains: [1, 2]\n    mode: slow\n    normal_force_N: 0.35\n"));
  EXPECT_THAT(text, HasSubstr("\nprovenance:\n  haptex_version: 0.1.0\n  note: \"a: b\"\n"));
}

TEST(ResolvedYaml, FeaturesAndPartsRoundTrip) {
  expect_round_trip(load_experiment(kData + "compound.yaml"));
  expect_round_trip(load_experiment(kData + "with_object.yaml"));
}

// Angles are degrees in the file and radians in the struct; the written degrees must convert back
// to exactly the stored radians, or a resolved config would not reproduce its run bit for bit.
TEST(ResolvedYaml, AnglesFromDegreesRoundTripBitForBit) {
  for (const double d : {37.311620060733595, 0.1, -123.456, 1e-9, 359.99999999999994, 1.0 / 3.0,
                         88.5, -0.0, 179.999, 12.345678901234567}) {
    SCOPED_TRACE(d);
    ExperimentConfig config;
    config.scene.hand.left.base_W.theta_rad = deg_to_rad(d);
    config.scene.hand.right.base_W.theta_rad = deg_to_rad(-d);
    config.scene.object.X_WO.theta_rad = deg_to_rad(d / 7.0);
    expect_round_trip(config);
  }
}

TEST(ResolvedYaml, ShortestDegreeTextIsWritten) {
  ExperimentConfig config;
  config.scene.object.X_WO.theta_rad = deg_to_rad(30.0);
  const std::string text = resolved_yaml(config);
  EXPECT_THAT(text, HasSubstr("X_WO: {x_m: 0, y_m: 0.06, theta_deg: 30}")) << text;
  EXPECT_THAT(text, HasSubstr("base_W: {x_m: -0.05, y_m: 0, theta_deg: 90}")) << text;
}

// Radians that never were degrees may have no double in degrees that maps back exactly; they still
// come back within a unit in the last place.
TEST(ResolvedYaml, RadiansNotFromDegreesComeBackWithinOneUlp) {
  for (const double rad : {1.0, -2.5, 0.123456789, 3.0}) {
    SCOPED_TRACE(rad);
    ExperimentConfig config;
    config.scene.object.X_WO.theta_rad = rad;
    const ExperimentConfig again = load_experiment_from_string(resolved_yaml(config), "r.yaml");
    EXPECT_LE(std::fabs(again.scene.object.X_WO.theta_rad - rad),
              std::fabs(std::nextafter(rad, 2 * rad) - rad));
  }
}

TEST(ResolvedYaml, WritesEveryFieldTheObjectInlineAndTheProvenance) {
  const ExperimentConfig config = load_experiment(kData + "with_object.yaml");
  const std::string text = resolved_yaml(config, {{"haptex_version", "0.1.0"}});
  EXPECT_THAT(text, Not(HasSubstr("file:")));
  EXPECT_THAT(text, HasSubstr("\nobject:\n  name: ridge_ball\n  shape: sphere\n  radius_m: 0.025\n"));
  EXPECT_THAT(text, HasSubstr("  features:\n    - {kind: ridge, angle_deg: 90, height_m: 0.003, width_m: 0.004}\n"));
  EXPECT_THAT(text, HasSubstr("  collision_margin_m: 0.0005\n"));
  EXPECT_THAT(text, HasSubstr("\nprovenance:\n  haptex_version: 0.1.0\n"));
  EXPECT_THAT(text, HasSubstr("\ncontroller:\n  plugin: haptex.controller.hold_impedance\n  params: {}\n"));
  EXPECT_THAT(text, HasSubstr("    initial_joint_deg: [37.311620060733595, -83.54741467999811, -43.76420538073548]\n"));
  EXPECT_THAT(text, HasSubstr("\ndescription: \"\"\n"));
  // every key of every struct appears
  for (const char* key : {"name:", "description:", "seed:", "duration_s:", "time_step_s:", "substeps:",
                          "gravity_m_s2:", "solver_iterations:", "enabled:", "width_m:", "top_y_m:",
                          "base_W:", "link_lengths_m:", "link_masses_kg:", "link_radius_m:",
                          "joint_min_deg:", "joint_max_deg:", "joint_damping_Nm_s_rad:",
                          "link_friction:", "shape:", "half_width_m:", "stiffness_N_m:",
                          "damping_N_s_m:", "size_m:", "depth_m:", "parts:", "mass_kg:",
                          "friction_static:", "friction_kinetic:", "X_WO:", "timeseries_every_ticks:"})
    EXPECT_THAT(text, HasSubstr(key));
}

TEST(ResolvedYaml, ParamsAreWrittenAsGiven) {
  const ExperimentConfig config = load_experiment_from_string(
      "seed: 1\ncontroller:\n  params: {normal_force_N: 0.30, label: \"a: b\", empty: \"\", flag: true}\n",
      "x.yaml");
  const std::string text = resolved_yaml(config);
  EXPECT_THAT(text, HasSubstr("    normal_force_N: 0.30\n"));
  EXPECT_THAT(text, HasSubstr("    label: \"a: b\"\n"));
  expect_round_trip(config);
}

// add_declared_params(): every declared parameter of the controller, the sensors and (with
// exploration) the planner is written, given ones as written and the others as their defaults;
// the resolved text loads back and, completed again, is the same text (validate -> resolved ->
// validate). The declarations here stand in for the plugin host's.
TEST(ResolvedYaml, DeclaredParamsAreAllWrittenAndRoundTrip) {
  const DeclaredParams declared = [](const PluginChoice& c, haptex_plugin_kind kind) {
    std::vector<std::pair<std::string, std::string>> out;
    auto param = [&](const std::string& name, const std::string& fallback) {
      out.emplace_back(name, c.params.count(name) ? c.params.at(name).value : fallback);
    };
    if (kind == HAPTEX_KIND_CONTROLLER) {
      param("normal_force_N", "0.3");
      param("gain_N_m", "30");
    } else if (kind == HAPTEX_KIND_SENSOR && c.name == "haptex.sensor.tactile_array") {
      param("rows", "8");
      param("noise_Pa", "200");
      param("fingers", "both");
    } else if (kind == HAPTEX_KIND_SENSOR) {
      param("noise_N", "0.02");
      param("bandwidth_Hz", "200");
    } else if (kind == HAPTEX_KIND_PLANNER) {
      param("regions", "4");
    }
    return out;
  };
  ExperimentConfig config = load_experiment_from_string(
      "seed: 1\ncontroller:\n  params: {normal_force_N: 0.30}\nsensors:\n"
      "  - {plugin: haptex.sensor.tactile_array, params: {fingers: right}}\n"
      "  - plugin: haptex.sensor.fingertip_force\nexploration: {enabled: true}\n",
      "x.yaml");
  add_declared_params(config, declared);
  EXPECT_EQ(config.controller.params.at("normal_force_N").value, "0.30");  // as given
  EXPECT_EQ(config.controller.params.at("gain_N_m").value, "30");
  EXPECT_EQ(config.sensors[0].params.at("fingers").value, "right");
  EXPECT_EQ(config.sensors[0].params.at("noise_Pa").value, "200");
  EXPECT_EQ(config.sensors[1].params.size(), 2u);
  EXPECT_EQ(config.exploration.planner.params.at("regions").value, "4");
  const std::string text = resolved_yaml(config);
  EXPECT_THAT(text, HasSubstr("    gain_N_m: 30\n    normal_force_N: 0.30\n"));  // by name
  EXPECT_THAT(text, HasSubstr("  - plugin: haptex.sensor.tactile_array\n    params:\n      fingers: right\n"
                              "      noise_Pa: 200\n      rows: 8\n"));
  EXPECT_THAT(text, HasSubstr("  - plugin: haptex.sensor.fingertip_force\n    params:\n      bandwidth_Hz: 200\n"
                              "      noise_N: 0.02\n"));
  ExperimentConfig again = load_experiment_from_string(text, "resolved.yaml");
  add_declared_params(again, declared);
  EXPECT_EQ(resolved_yaml(again), text);

  // a disabled exploration section gets no planner params (its section stays unwritten)
  ExperimentConfig plain = load_experiment_from_string("seed: 1\n", "x.yaml");
  add_declared_params(plain, declared);
  EXPECT_TRUE(plain.exploration.planner.params.empty());
  EXPECT_THAT(resolved_yaml(plain), Not(HasSubstr("exploration:")));
}

TEST(ResolvedYaml, EmptyProvenanceIsAnEmptyMapping) {
  EXPECT_THAT(resolved_yaml(ExperimentConfig{}), HasSubstr("\nprovenance: {}\n"));
}

}  // namespace
}  // namespace haptex
