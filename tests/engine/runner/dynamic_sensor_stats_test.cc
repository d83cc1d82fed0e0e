// summary.json "dynamic_sensors": the RMS of the dynamic sensors' noise-free channels near the
// true features and elsewhere, over ticks on which the accelerometer touches the object.
#include "runner/dynamic_sensor_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace haptex {
namespace {

// Channel columns as SensorSet names them: a force sensor first, then the dynamic sensor.
constexpr int kRight = 1;
const std::vector<std::string> kSensors = {"haptex.sensor.fingertip_force", "haptex.sensor.dynamic"};
std::vector<std::string> columns() {
  std::vector<std::string> c = {"sensor0_left_force_normal_N"};
  for (const char* f : {"left", "right"})
    for (const char* k : {"stress_rate_Pa_s", "stress_rate_true_Pa_s", "skin_stress_true_Pa", "skin_accel_m_s2",
                          "skin_accel_true_m_s2", "skin_compression_true_m"})
      c.push_back(std::string("sensor1_") + f + "_" + k);
  return c;
}

TEST(DynamicSensorStats, SplitsTheRmsByTheDistanceToTheNearestFeatureAlongTheContour) {
  // one feature at 10 mm on a 100 mm contour; near = within 5 mm (also across the contour's end)
  DynamicSensorStats stats(kSensors, columns(), {0.010}, 0.100);
  ASSERT_TRUE(stats.active());
  std::vector<double> v(columns().size(), 0.0);
  auto set_right = [&v](double rate, double accel, double compression) {
    v[7 + 1] = rate;   // right stress_rate_true
    v[7 + 4] = accel;  // right skin_accel_true
    v[7 + 5] = compression;
  };
  set_right(3.0, 4.0, 1e-6);
  stats.add(kRight, v.data(), 0.012);  // 2 mm from the feature
  set_right(-5.0, 2.0, 1e-6);
  stats.add(kRight, v.data(), 0.098);  // 12 mm back, across the end: elsewhere
  set_right(1.0, 2.0, 1e-6);
  stats.add(kRight, v.data(), 0.0149);  // 4.9 mm: near
  set_right(100.0, 100.0, 0.0);
  stats.add(kRight, v.data(), 0.010);  // the accelerometer off the object: not counted
  set_right(7.0, 1.0, 1e-6);
  stats.add(kRight, v.data(), std::numeric_limits<double>::quiet_NaN());  // unknown: elsewhere
  const nlohmann::json s = stats.summary();
  const nlohmann::json& r = s["right"];
  EXPECT_EQ(r["ticks_near_features"], 2);
  EXPECT_EQ(r["ticks_elsewhere"], 2);
  EXPECT_DOUBLE_EQ(r["stress_rate_rms_near_features_Pa_s"].get<double>(), std::sqrt((9.0 + 1.0) / 2));
  EXPECT_DOUBLE_EQ(r["skin_accel_rms_near_features_m_s2"].get<double>(), std::sqrt((16.0 + 4.0) / 2));
  EXPECT_DOUBLE_EQ(r["stress_rate_rms_elsewhere_Pa_s"].get<double>(), std::sqrt((25.0 + 49.0) / 2));
  EXPECT_DOUBLE_EQ(r["skin_accel_rms_elsewhere_m_s2"].get<double>(), std::sqrt((4.0 + 1.0) / 2));
  EXPECT_EQ(s["left"]["ticks_near_features"], 0);
  EXPECT_TRUE(s["left"]["skin_accel_rms_near_features_m_s2"].is_null());
  EXPECT_NE(s["source"].get<std::string>().find("sensor1"), std::string::npos);
}

TEST(DynamicSensorStats, InactiveWithoutTheDynamicSensor) {
  DynamicSensorStats stats({"haptex.sensor.tactile_array"}, {"sensor0_left_tactile_force_N"}, {0.01}, 0.1);
  EXPECT_FALSE(stats.active());
  const double v[1] = {1.0};
  stats.add(0, v, 0.01);  // ignored
}

}  // namespace
}  // namespace haptex
