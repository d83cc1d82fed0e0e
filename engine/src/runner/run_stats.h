// Small pieces shared by the trial loops: running statistics without storage, and the
// events.jsonl record format.
#pragma once

#include <haptex/plugin_abi.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace haptex {

// Running mean/min/max without storage; non-finite samples are skipped.
struct Stat {
  double sum = 0, min = std::numeric_limits<double>::infinity(),
         max = -std::numeric_limits<double>::infinity();
  long count = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    sum += v;
    min = std::min(min, v);
    max = std::max(max, v);
    ++count;
  }
  double mean() const {
    return count ? sum / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN();
  }
  // {"mean", "min", "max"} scaled by `to_unit`, or null when nothing was added.
  nlohmann::json json(double to_unit = 1.0) const {
    if (!count) return nullptr;
    return {{"mean", mean() * to_unit}, {"min", min * to_unit}, {"max", max * to_unit}};
  }
};

// One events.jsonl record: time, tick, event name and the given details.
inline std::string event_json(const haptex_world_view& view, const std::string& event,
                              const nlohmann::json& details) {
  nlohmann::json j = {{"t_s", view.time_s}, {"tick", view.tick}, {"event", event}};
  for (auto it = details.begin(); it != details.end(); ++it) j[it.key()] = it.value();
  return j.dump();
}

}  // namespace haptex
