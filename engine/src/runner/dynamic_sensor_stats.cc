// The dynamic skin sensors near features and elsewhere; see dynamic_sensor_stats.h.
#include "runner/dynamic_sensor_stats.h"

#include "runner/slip_truth.h"

#include <cmath>
#include <utility>

namespace haptex {

DynamicSensorStats::DynamicSensorStats(const std::vector<std::string>& sensor_names,
                                       const std::vector<std::string>& channel_columns,
                                       std::vector<double> feature_arc_lengths_m, double perimeter_m,
                                       double near_feature_m)
    : features_m_(std::move(feature_arc_lengths_m)), perimeter_m_(perimeter_m), near_feature_m_(near_feature_m) {
  for (size_t i = 0; i < sensor_names.size(); ++i) {
    if (sensor_names[i] != "haptex.sensor.dynamic") continue;
    const char* names[2] = {"left", "right"};
    for (int f = 0; f < 2; ++f) {
      const std::string prefix = "sensor" + std::to_string(i) + "_" + names[f] + "_";
      for (size_t c = 0; c < channel_columns.size(); ++c) {
        const std::string& column = channel_columns[c];
        Finger& finger = fingers_[static_cast<size_t>(f)];
        if (column == prefix + "stress_rate_true_Pa_s") finger.rate = static_cast<int>(c);
        if (column == prefix + "skin_accel_true_m_s2") finger.accel = static_cast<int>(c);
        if (column == prefix + "skin_compression_true_m") finger.compression = static_cast<int>(c);
      }
      if (fingers_[static_cast<size_t>(f)].rate >= 0) active_ = true;
    }
    source_ = "sensor" + std::to_string(i) + " " + sensor_names[i] + " (noise-free channels)";
    break;
  }
}

void DynamicSensorStats::add(int finger, const double* v, double arc_length_m) {
  if (!active_ || finger < 0 || finger > 1) return;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  if (f.rate < 0 || f.accel < 0 || f.compression < 0) return;
  if (!(v[f.compression] > 0.0)) return;  // the accelerometer's patch is off the object
  const double d = distance_to_nearest_feature_m(arc_length_m, features_m_, perimeter_m_);
  Sums& s = d <= near_feature_m_ ? f.near : f.elsewhere;  // (NaN: elsewhere)
  ++s.ticks;
  s.rate_sq += v[f.rate] * v[f.rate];
  s.accel_sq += v[f.accel] * v[f.accel];
}

nlohmann::json DynamicSensorStats::summary() const {
  auto rms = [](double sum_sq, long n) {
    return n > 0 ? nlohmann::json(std::sqrt(sum_sq / static_cast<double>(n))) : nlohmann::json(nullptr);
  };
  nlohmann::json out = {
      {"source", source_},
      {"near_feature_m", near_feature_m_},
      {"note", "RMS of the noise-free stress rate and skin acceleration over the ticks the runner watches (the sliding "
               "finger after the start-up) on which the accelerometer's patch touches the object, split by whether "
               "the finger's contact lies within near_feature_m of a true feature along the contour"}};
  const char* names[2] = {"left", "right"};
  for (int f = 0; f < 2; ++f) {
    const Finger& finger = fingers_[static_cast<size_t>(f)];
    if (finger.rate < 0) continue;
    out[names[f]] = {{"ticks_near_features", finger.near.ticks},
                     {"ticks_elsewhere", finger.elsewhere.ticks},
                     {"stress_rate_rms_near_features_Pa_s", rms(finger.near.rate_sq, finger.near.ticks)},
                     {"stress_rate_rms_elsewhere_Pa_s", rms(finger.elsewhere.rate_sq, finger.elsewhere.ticks)},
                     {"skin_accel_rms_near_features_m_s2", rms(finger.near.accel_sq, finger.near.ticks)},
                     {"skin_accel_rms_elsewhere_m_s2", rms(finger.elsewhere.accel_sq, finger.elsewhere.ticks)}};
  }
  return out;
}

}  // namespace haptex
