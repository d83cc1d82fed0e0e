#include "sweep/plan.h"

#include "core/errors.h"
#include "core/rng.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace haptex::sweep {

Plan expand(const SweepSpec& spec) {
  Plan plan;
  plan.spec = spec;
  uint64_t grid = 1;
  for (const Axis& axis : spec.axes) {
    for (const std::string& key : axis.keys) plan.columns.push_back(key);
    grid *= axis.values.size();
    if (grid * static_cast<uint64_t>(spec.repeats) > kMaxPoints)
      throw ConfigError(spec.source_path + ": axes: the grid has more than " + std::to_string(kMaxPoints) +
                        " points; split the sweep");
  }
  const uint64_t total = grid * static_cast<uint64_t>(spec.repeats);
  plan.points.reserve(total);
  std::vector<size_t> index(spec.axes.size(), 0);  // the odometer: last axis fastest
  for (uint64_t g = 0; g < grid; ++g) {
    std::vector<std::string> values, overrides;
    for (const auto& [key, text] : spec.fixed) overrides.push_back(key + "=" + text);
    for (size_t a = 0; a < spec.axes.size(); ++a) {
      const Axis& axis = spec.axes[a];
      for (size_t k = 0; k < axis.keys.size(); ++k) {
        values.push_back(axis.values[index[a]][k]);
        overrides.push_back(axis.keys[k] + "=" + axis.values[index[a]][k]);
      }
    }
    // Plugin choices first: a --set of controller.plugin drops the params set before it (they
    // belong to the previous plugin), so params given by the sweep must come after it.
    std::stable_partition(overrides.begin(), overrides.end(), [](const std::string& o) {
      const std::string key = o.substr(0, o.find('='));
      return key == "plugin" || (key.size() > 7 && key.compare(key.size() - 7, 7, ".plugin") == 0);
    });
    for (int r = 0; r < spec.repeats; ++r) {
      Point p;
      p.id = plan.points.size();
      p.seed = derive_seed(spec.base_seed, p.id);
      p.repeat = r;
      p.values = values;
      p.overrides = overrides;
      plan.points.push_back(std::move(p));
    }
    for (size_t a = spec.axes.size(); a-- > 0;) {
      if (++index[a] < spec.axes[a].values.size()) break;
      index[a] = 0;
    }
  }
  return plan;
}

size_t validate(Plan& plan) {
  const PluginRegistry registry = PluginRegistry::discover(PluginSearchPath::standard());
  size_t invalid = 0;
  // Repeats of one grid point share their overrides: check each grid point once.
  const size_t repeats = static_cast<size_t>(std::max(1, plan.spec.repeats));
  for (size_t first = 0; first < plan.points.size(); first += repeats) {
    bool valid = true;
    std::string error;
    try {
      const ExperimentConfig config = load_experiment(plan.spec.experiment_path, plan.points[first].overrides);
      const DiscoveredPlugin& plugin = registry.require(config.controller, HAPTEX_KIND_CONTROLLER);
      (void)ResolvedParams::resolve(*plugin.descriptor, config.controller);
    } catch (const HaptexError& e) {
      valid = false;
      error = e.what();
    }
    for (size_t i = first; i < std::min(first + repeats, plan.points.size()); ++i) {
      plan.points[i].valid = valid;
      plan.points[i].error = error;
      invalid += valid ? 0 : 1;
    }
  }
  return invalid;
}

std::string plan_json(const Plan& plan) {
  const SweepSpec& s = plan.spec;
  nlohmann::json j;
  j["format"] = "haptex-sweep-plan/1";
  j["name"] = s.name;
  j["description"] = s.description;
  j["sweep_file"] = s.source_path;
  j["sweep_text"] = s.source_text;
  j["experiment"] = s.experiment_path;
  j["base_seed"] = s.base_seed;
  j["repeats"] = s.repeats;
  j["time_limit_s"] = s.time_limit_s;
  j["set"] = nlohmann::json::array();
  for (const auto& [key, text] : s.fixed) j["set"].push_back({{"key", key}, {"value", text}});
  j["axes"] = nlohmann::json::array();
  for (const Axis& a : s.axes) j["axes"].push_back({{"keys", a.keys}, {"values", a.values}});
  j["metrics"] = s.metrics;
  j["columns"] = plan.columns;
  j["points"] = nlohmann::json::array();
  for (const Point& p : plan.points) {
    nlohmann::json q = {{"id", p.id},         {"seed", p.seed},   {"repeat", p.repeat},
                        {"values", p.values}, {"set", p.overrides}, {"valid", p.valid}};
    if (!p.valid) q["error"] = p.error;
    j["points"].push_back(std::move(q));
  }
  return j.dump(1) + "\n";
}

Plan parse_plan_json(const std::string& text, const std::string& name_for_messages) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format") != "haptex-sweep-plan/1")
      throw InputError(name_for_messages + ": not a haptex sweep plan (format " + j.at("format").dump() + ")");
    Plan plan;
    SweepSpec& s = plan.spec;
    s.name = j.at("name").get<std::string>();
    s.description = j.at("description").get<std::string>();
    s.source_path = j.at("sweep_file").get<std::string>();
    s.source_text = j.at("sweep_text").get<std::string>();
    s.experiment_path = j.at("experiment").get<std::string>();
    s.base_seed = j.at("base_seed").get<uint64_t>();
    s.repeats = j.at("repeats").get<int>();
    s.time_limit_s = j.at("time_limit_s").get<double>();
    for (const auto& e : j.at("set")) s.fixed.emplace_back(e.at("key").get<std::string>(), e.at("value").get<std::string>());
    for (const auto& a : j.at("axes"))
      s.axes.push_back({a.at("keys").get<std::vector<std::string>>(),
                        a.at("values").get<std::vector<std::vector<std::string>>>()});
    s.metrics = j.at("metrics").get<std::vector<std::string>>();
    plan.columns = j.at("columns").get<std::vector<std::string>>();
    for (const auto& q : j.at("points")) {
      Point p;
      p.id = q.at("id").get<uint64_t>();
      p.seed = q.at("seed").get<uint64_t>();
      p.repeat = q.at("repeat").get<int>();
      p.values = q.at("values").get<std::vector<std::string>>();
      p.overrides = q.at("set").get<std::vector<std::string>>();
      p.valid = q.at("valid").get<bool>();
      if (!p.valid) p.error = q.at("error").get<std::string>();
      if (p.id != plan.points.size())
        throw InputError(name_for_messages + ": point ids are not 0..N-1 in order (found " + std::to_string(p.id) + ")");
      plan.points.push_back(std::move(p));
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name_for_messages + ": not a readable sweep plan: " + e.what());
  }
}

}  // namespace haptex::sweep
