// summary.json "dynamic_sensors": what the dynamic skin sensors (haptex.sensor.dynamic: a
// stress-rate film and a skin accelerometer per pad) read near the object's true features and
// elsewhere, so a run says whether they sense the features (SCIENCE.md §4.6: "these sensors work
// best with sliding fingertips").
//
// Per finger, over the ticks the runner watches (the sliding finger after its phase's start-up,
// as for stick-slip) on which the accelerometer's patch touches the object (its compression > 0):
// the RMS of the noise-free stress rate and skin acceleration, split by whether the finger's
// contact lies within near_feature_m of a true feature along the contour. Inactive (no summary
// entry) when the experiment has no haptex.sensor.dynamic. Allocation free per tick.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace haptex {

class DynamicSensorStats {
 public:
  // channel_columns: SensorSet::channel_columns() ("sensor<i>_<channel>"); the first
  // haptex.sensor.dynamic's channels are found by name. sensor_names: the experiment's sensors in order.
  DynamicSensorStats(const std::vector<std::string>& sensor_names, const std::vector<std::string>& channel_columns,
                     std::vector<double> feature_arc_lengths_m, double perimeter_m, double near_feature_m = 0.005);
  bool active() const { return active_; }
  // One watched tick of `finger`: all sensor channel values (in channel_columns' order) and the
  // finger's contact position along the true contour (NaN when unknown).
  void add(int finger, const double* channel_values, double arc_length_m);
  nlohmann::json summary() const;

 private:
  struct Sums {
    long ticks = 0;
    double rate_sq = 0.0, accel_sq = 0.0;
  };
  struct Finger {
    int rate = -1, accel = -1, compression = -1;  // channel indices
    Sums near, elsewhere;
  };
  bool active_ = false;
  std::string source_;
  std::vector<double> features_m_;
  double perimeter_m_ = 0.0, near_feature_m_ = 0.0;
  std::array<Finger, 2> fingers_{};
};

}  // namespace haptex
