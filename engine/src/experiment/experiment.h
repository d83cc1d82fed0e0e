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

#include "core/scene.h"

#include <cstdint>
#include <map>
#include <string>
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

struct OutputConfig {
  int timeseries_every_ticks = 1;  // write one timeseries row every N ticks; [1, 100000]
};

struct ExperimentConfig {
  std::string name = "experiment";  // short identifier used in run-directory names
  std::string description;
  uint64_t seed = 0;                // required in the file
  double duration_s = 3.0;          // simulated time; (0, 3600]
  SceneConfig scene;
  PluginChoice controller{"haptex.controller.hold_impedance", {}, {}, "controller"};
  OutputConfig output;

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

}  // namespace haptex
