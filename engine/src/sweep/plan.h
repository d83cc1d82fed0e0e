// A parameter sweep: the sweep file, its expansion into numbered points, and plan.json.
//
// ---- The sweep file (YAML) ---------------------------------------------------------------------
//   name: friction_workspace            # [A-Za-z0-9_.-]+; default: the file's stem
//   description: "..."                  # optional
//   experiment: ../hold_ball.yaml       # REQUIRED: the base experiment, relative to this file
//   base_seed: 1                        # REQUIRED: point i runs with seed derive_seed(base_seed, i)
//   repeats: 1                          # points (seeds) per grid point; >= 1
//   set: {duration_s: 0.5}              # optional: --set overrides applied to every point first
//   axes:                               # the full grid, first axis slowest
//     - {key: controller.params.normal_force_N, values: [0.2, 0.3]}
//     - {key: controller.plugin, values: [haptex.controller.hold_impedance]}  # plugin choice
//     - {key: object.radius_m, linspace: {from: 0.02, to: 0.03, count: 3}}
//     - keys: [object.friction_static, object.friction_kinetic]   # zipped: one value sets all
//       values: [[0.5, 0.5], [1.0, 0.8]]
//   metrics: [hold.force_balance_rel_error, object_max_drift_m]  # dotted summary.json paths
//   time_limit_s: 600                   # wall-clock limit of one point; default 3600
//
// Values are YAML scalars or flow collections; each is handed to `haptex run --set key=value`
// as written (a sequence such as [-15, -140, -100] as flow text). Overrides of plugin choices
// (keys ending in `plugin`) go first, so that the sweep's plugin parameters apply to the chosen
// plugin whatever the order of the axes (choosing a plugin drops the params set before it). Point ids number the grid in
// row-major order with the repeat fastest: id = grid_index * repeats + repeat.
//
// This module parses the sweep file with yaml-cpp itself (the second YAML client after
// experiment/; to be folded into that module once it is finished).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace haptex::sweep {

// One axis of the grid: one key, or several keys zipped together (each value sets all of them).
struct Axis {
  std::vector<std::string> keys;                 // experiment key paths
  std::vector<std::vector<std::string>> values;  // values[v][k]: the YAML text for keys[k]
};

struct SweepSpec {
  std::string name;
  std::string description;
  std::string source_path;      // the sweep file, absolute
  std::string source_text;      // its contents, kept with the plan
  std::string experiment_path;  // the base experiment, absolute
  uint64_t base_seed = 0;
  int repeats = 1;
  std::vector<std::pair<std::string, std::string>> fixed;  // `set:` key -> YAML text, in order
  std::vector<Axis> axes;
  std::vector<std::string> metrics;
  double time_limit_s = 3600.0;
};

struct Point {
  uint64_t id = 0;
  uint64_t seed = 0;
  int repeat = 0;
  std::vector<std::string> values;     // one per axis column (the keys of all axes, in order)
  std::vector<std::string> overrides;  // "key=value": plugin choices, then the rest in file order
  bool valid = true;
  std::string error;  // why the point's experiment is invalid (when !valid)
};

struct Plan {
  SweepSpec spec;
  std::vector<std::string> columns;  // the axis keys, in axis order
  std::vector<Point> points;         // points[i].id == i
};

// Largest grid `expand` accepts.
inline constexpr uint64_t kMaxPoints = 10'000'000;

// @throws InputError (exit 4) when the file or its experiment is missing; ConfigError (exit 3)
// listing every problem as "file:line:col: key: what is wrong; what is allowed".
SweepSpec load_sweep_file(const std::string& path);
// Same from text (for tests); relative experiment paths resolve against `base_dir`.
SweepSpec parse_sweep(const std::string& yaml_text, const std::string& name_for_messages,
                      const std::string& base_dir);

// The grid as numbered points with their overrides and seeds; no validation. Deterministic.
// @throws ConfigError when the grid has more than kMaxPoints points.
Plan expand(const SweepSpec& spec);

// Loads every point's experiment (load_experiment with its overrides) and checks its controller
// plugin and parameters against the plugins on the standard search path, as `haptex validate`
// does. A point that fails is kept and marked invalid with the message. Returns the number of
// invalid points.
size_t validate(Plan& plan);

// plan.json: the spec, the columns and every point. Reads back to an equal plan.
std::string plan_json(const Plan& plan);
// @throws InputError when the text is not a plan (names `name_for_messages`).
Plan parse_plan_json(const std::string& text, const std::string& name_for_messages);

}  // namespace haptex::sweep
