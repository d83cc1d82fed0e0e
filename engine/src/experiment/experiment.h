// An experiment: one YAML file mapped onto typed structs with defaults in the structs.
//
// load_experiment() starts from the defaults below, applies the file, then the --set overrides,
// and reports every problem found (unknown keys with "did you mean", wrong types, out-of-range
// values, cross-field constraints) at once as a ConfigError whose lines read
//   file:line:col: key.path: what is wrong; what is allowed
// A missing experiment or object file is an InputError (exit 4).
//
// This module is the only one that includes the YAML library.
#pragma once

#include <haptex/plugin_abi.h>

#include "core/scene.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace haptex {

// Where a value came from, for error messages: "experiments/x.yaml:12:7" or "--set".
struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when not from a file
  int column = 0;  // 1-based
  std::string str() const;  // "file:line:col"
};

// A plugin parameter as written in the experiment (checked later against the plugin's declared
// parameters, which the loader does not know).
struct RawParam {
  std::string value;        // the scalar as written ("0.3", "true", "abc")
  bool is_scalar = true;    // false for a sequence or mapping (always an error for now)
  SourceLocation location;
};

struct PluginChoice {
  std::string name;  // dotted plugin name, e.g. "haptex.controller.hold_impedance"
  std::map<std::string, RawParam> params;
  SourceLocation location;  // of the plugin name
  std::string key_path;     // "controller"
};

// How tactile frames are written: tactile.npy (binary records, the default: writing a frame costs
// a copy) or tactile.csv (text, one row per frame; formatting its ~260 distinct numbers costs
// about 1.5 µs per tick more, 0.13 of a raw Bullet step of the hold scene).
enum class TactileFormat { npy, csv };

struct OutputConfig {
  int timeseries_every_ticks = 1;  // write one timeseries row every N ticks; [1, 100000]
  TactileFormat tactile_format = TactileFormat::npy;
};

enum class ExplorationDirection { clockwise, counter_clockwise };

// The object model the planner plans with (the paper's: a sphere of about the ball's diameter and
// no features). Separate from `object:`, which is what the physics simulates.
enum class PlannerModelShape { sphere, disc, box, ellipse };
struct PlannerObjectModel {
  // sphere or disc (a circle in the hand plane), box (a rectangle of size_m, its sides along the
  // object frame's axes at the start: orientation 0), or ellipse (of axes size_m along them). A
  // box's or an ellipse's pose, orientation included, is tracked from the contacts
  // (runner/box_tracker.h); phase 1 on the palm pivots a box about the palm corner on the side it
  // turns to, and rolls an ellipse on its lowest point.
  PlannerModelShape shape = PlannerModelShape::sphere;
  double radius_m = 0.023;                  // circle radius; (0, 0.2]; a box uses half its smaller side
  Vec2 size_m{0.04, 0.04};                  // box, ellipse: full size in x and y; (0, 0.4] each
  double mass_kg = 0.0;                     // for gravity compensation; 0: unknown; [0, 10]
};

// The optional `exploration:` section: run the paper's three-phase cycle (phase machine +
// planner plugin + the `controller:` plugin, which gets the task every tick).
struct ExplorationConfig {
  bool enabled = false;
  ExplorationDirection direction = ExplorationDirection::clockwise;
  PluginChoice planner{"haptex.planner.heuristic", {}, {}, "exploration.planner"};
  // The estimator plugin that builds the object model from touch (object_model.json).
  PluginChoice estimator{"haptex.estimator.profile_fit", {}, {}, "exploration.estimator"};
  PlannerObjectModel object_model;
  // Plan each phase with the radius estimated from touch once the estimate is usable, instead
  // of object_model.radius_m (which stays the planner's model until then).
  bool plan_with_estimate = true;
  double startup_duration_s = 0.25;       // start-up (ramp) segment of every phase; [0, limit)
  double phase_time_limit_s = 10.0;       // (0, 3600]
  double start_margin_deg = 10.0;         // accept a grasp at margin >= this; (stop, 90]
  double stop_margin_deg = 5.0;           // a phase ends for instability below this; [-90, 90)
  double workspace_limit_margin_deg = 1.0;  // a joint this close to a limit is "at the limit"; [0, 90)
  int max_consecutive_bypasses = 2;       // bypasses allowed since phase 1 last began; [0, 100]
  bool phase1_palm_contact = true;        // phase 1 keeps the object on the palm
  double stop_after_rotation_deg = 360.0; // end the trial once the object turned this far; (0, 36000]
  double max_phase1_rotation_deg = 60.0;  // phase 1 plans at most this much rotation; (0, 180]
  double return_overshoot_deg = 15.0;     // phases 2/3: the moving contact goes back to where
                                          // the first grasp had it, and this far beyond (against
                                          // the rotation); [0, 90]
  double contact_travel_deg = 40.0;       // phases 2/3: how far the moving contact goes around
                                          // the model; (0, 180]
  double pad_recentre_speed_m_s = 0.0;    // phases 2/3: how fast a moving flat pad slides back to
                                          // centre itself on its contact (m/s; 0: at the planner's
                                          // contact speed); [0, 1]
  double normal_force_N = 0.3;            // moving finger's normal force; (0, 5]
  double hold_force_N = 0.3;              // holding finger's force (phases 2/3); (0, 5]
  double internal_force_N = 0.6;          // phase-1 internal grasp force; (0, 5]
  double planner_mu = 1.0;                // friction the planner and the margins assume; [0, 10]
  double grasp_max_force_N = 3.0;         // normal-force bound in the margin LP; (0, 100]
};

struct ExperimentConfig {
  std::string name = "experiment";  // short identifier used in run-directory names
  std::string description;
  uint64_t seed = 0;                // required in the file
  double duration_s = 3.0;          // simulated time; (0, 3600]
  SceneConfig scene;
  PluginChoice controller{"haptex.controller.hold_impedance", {}, {}, "controller"};
  // Sensor plugins run at the start of every tick (step 1 of the tick order), in list order.
  std::vector<PluginChoice> sensors;
  OutputConfig output;
  ExplorationConfig exploration;  // optional; disabled by default

  std::string source_path;      // the experiment file as given
  std::string object_file;      // resolved object file, if the object came from one
};

// @throws ConfigError (exit 3) listing every problem; InputError (exit 4) for missing files.
// `overrides` are "key.path=value" strings from --set, applied after the file (their value is
// parsed as YAML, so "--set object.radius_m=0.02" and "--set hand.left.initial_joint_deg=[1,2,3]"
// both work).
ExperimentConfig load_experiment(const std::string& path,
                                 const std::vector<std::string>& overrides = {});

// Same, from YAML text (for tests); `name_for_messages` stands in for the file name (messages,
// source_path, and the folder that a relative `object.file` is found in).
ExperimentConfig load_experiment_from_string(const std::string& yaml_text,
                                             const std::string& name_for_messages,
                                             const std::vector<std::string>& overrides = {});

// The fully resolved config (every field, defaults included) as YAML, loadable again by
// load_experiment_from_string with the same result. `extra` entries (e.g. versions) are added
// under a top-level `provenance:` mapping, which the loader accepts and ignores.
std::string resolved_yaml(const ExperimentConfig& config,
                          const std::map<std::string, std::string>& provenance = {});

// Every declared parameter of the plugin a choice names, (name, value text) in declaration order:
// the given value or the default. The plugin host knows the plugins (this module does not), so
// the caller supplies it, typically
//   [&](const PluginChoice& c, haptex_plugin_kind k) {
//     return ResolvedParams::resolve(*registry.require(c, k).descriptor, c).as_text(); }
using DeclaredParams =
    std::function<std::vector<std::pair<std::string, std::string>>(const PluginChoice&, haptex_plugin_kind)>;

// Adds to the controller, every sensor and (when exploration is enabled) the planner each
// declared parameter that the choice does not give, as its default's text, so that
// resolved_yaml() lists every parameter with its value. Given parameters stay as written, so
// loading the resolved text and doing this again changes nothing (validate -> resolved ->
// validate is the same text). @throws whatever `declared` throws (unknown plugin, bad params).
void add_declared_params(ExperimentConfig& config, const DeclaredParams& declared);

}  // namespace haptex
