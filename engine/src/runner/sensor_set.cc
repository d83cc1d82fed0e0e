#include "runner/sensor_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptex {

namespace {
// Random stream ids of sensors: 100 + position in the sensor list (controller 1, planner 2).
constexpr uint64_t kFirstSensorStream = 100;

double query_signed_distance(void* context, double x_O_m, double y_O_m, double z_O_m) {
  return static_cast<const ObjectDistanceField*>(context)->signed_distance_m(x_O_m, y_O_m, z_O_m);
}

double query_ray_gap(void* context, double x_O_m, double y_O_m, double z_O_m, double nx_O, double ny_O,
                     double max_gap_m) {
  return static_cast<const ObjectDistanceField*>(context)->ray_gap_m(x_O_m, y_O_m, z_O_m, nx_O, ny_O, max_gap_m);
}
}  // namespace

SensorSet::SensorSet(const ExperimentConfig& config, const PluginRegistry& registry,
                     const Rng& trial_rng) {
  if (config.sensors.empty()) return;
  // tactile frames at the time series' rate: every tick at 1 kHz would be ~2.6 MB per second
  tactile_every_ticks_ = std::max(1, config.output.timeseries_every_ticks);
  tactile_npy_ = config.output.tactile_format == TactileFormat::npy;
  distance_field_ = std::make_unique<ObjectDistanceField>(build_object_geometry(config.scene.object));
  for (size_t i = 0; i < config.sensors.size(); ++i) {
    const PluginChoice& choice = config.sensors[i];
    const DiscoveredPlugin& plugin = registry.require(choice, HAPTEX_KIND_SENSOR);
    const ResolvedParams params = ResolvedParams::resolve(*plugin.descriptor, choice);
    sensors_.push_back(Sensor{plugin.descriptor->name, plugin.descriptor->version,
                              PluginInstance::create(plugin, params),
                              std::make_unique<Rng>(trial_rng.fork(kFirstSensorStream + i)), nullptr, 0,
                              std::make_unique<haptex_sensor_output>()});
  }
}

std::string SensorSet::reset(const haptex_world_view& view) {
  channel_columns_.clear();
  for (size_t i = 0; i < sensors_.size(); ++i) {
    Sensor& s = sensors_[i];
    const std::string error = s.instance.reset(view);
    if (!error.empty()) return error;
    s.channels = s.instance.channels();
    s.num_channels = s.channels ? std::clamp<int>(s.channels->count, 0, HAPTEX_MAX_CHANNELS) : 0;
    for (int c = 0; c < s.num_channels; ++c)
      channel_columns_.push_back("sensor" + std::to_string(i) + "_" +
                                 (s.channels->names[c] ? s.channels->names[c] : "channel" + std::to_string(c)));
  }
  return {};
}

std::string SensorSet::sense(const haptex_world_view& view) {
  for (size_t i = 0; i < sensors_.size(); ++i) {
    Sensor& s = sensors_[i];
    haptex_sensor_input input{};
    input.view = &view;
    input.rng = s.rng->c_handle();
    input.object_shape.context = distance_field_.get();
    input.object_shape.signed_distance_m = &query_signed_distance;
    input.object_shape.ray_gap_m = &query_ray_gap;
    haptex_sensor_output& output = *s.output;
    output.num_tactile = 0;
    const std::string error = s.instance.step(&input, &output);
    if (!error.empty()) return error;
    const int frames = std::clamp<int>(output.num_tactile, 0, HAPTEX_NUM_FINGERS);
    if (view.tick % static_cast<uint64_t>(tactile_every_ticks_) == 0)
      for (int f = 0; f < frames; ++f) write_frame(static_cast<int>(i), view, output.tactile[f]);
  }
  return {};
}

void SensorSet::channel_values(double* out) const {
  size_t k = 0;
  for (const Sensor& s : sensors_)
    for (int c = 0; c < s.num_channels; ++c) out[k++] = s.channels->values[c];
}

std::vector<std::string> SensorSet::descriptions() const {
  std::vector<std::string> out;
  for (const Sensor& s : sensors_) out.push_back(s.name + " " + s.version);
  return out;
}

void SensorSet::open_tactile_log(const std::string& dir) {
  if (!dir.empty() && !sensors_.empty()) tactile_path_ = dir + (tactile_npy_ ? "/tactile.npy" : "/tactile.csv");
}

void SensorSet::write_frame(int sensor_index, const haptex_world_view& view,
                            const haptex_tactile_frame& frame) {
  if (tactile_path_.empty()) return;
  const size_t elements = static_cast<size_t>(std::clamp(frame.rows * frame.cols, 0, HAPTEX_MAX_TACTILE_ELEMENTS));
  if (!tactile_csv_.enabled() && !tactile_records_.enabled()) {
    // the layout needs the array size, known from the first frame
    tactile_elements_ = elements;
    if (tactile_npy_) {
      // (a frame of rows × cols; sub-array fields need both > 0)
      const int rows = elements > 0 ? frame.rows : 1, cols = elements > 0 ? frame.cols : 1;
      tactile_elements_ = static_cast<size_t>(rows) * static_cast<size_t>(cols);
      tactile_records_.open(tactile_path_, {{"time_s", NpyType::f8},
                                            {"tick", NpyType::i8},
                                            {"sensor", NpyType::i4},
                                            {"finger", NpyType::i4},
                                            {"rows", NpyType::i4},
                                            {"cols", NpyType::i4},
                                            {"pitch_m", NpyType::f8},
                                            {"in_contact", NpyType::i4},
                                            {"centroid_u_m", NpyType::f8},
                                            {"centroid_v_m", NpyType::f8},
                                            {"true_contact_u_m", NpyType::f8},
                                            {"total_force_N", NpyType::f8},
                                            {"p_Pa", NpyType::f8, rows, cols},
                                            {"true_p_Pa", NpyType::f8, rows, cols}});
    } else {
      std::vector<std::string> columns = {"time_s", "tick", "sensor", "finger", "rows", "cols",
                                          "pitch_m", "in_contact", "centroid_u_m", "centroid_v_m",
                                          "true_contact_u_m", "total_force_N"};
      for (size_t e = 0; e < elements; ++e) columns.push_back("p" + std::to_string(e) + "_Pa");
      for (size_t e = 0; e < elements; ++e) columns.push_back("true_p" + std::to_string(e) + "_Pa");
      tactile_csv_.open(tactile_path_, columns);
    }
    tactile_row_.assign(12 + 2 * tactile_elements_, std::numeric_limits<double>::quiet_NaN());
  }
  size_t k = 0;
  double* row = tactile_row_.data();
  row[k++] = view.time_s;
  row[k++] = static_cast<double>(view.tick);
  row[k++] = sensor_index;
  row[k++] = frame.finger;
  row[k++] = frame.rows;
  row[k++] = frame.cols;
  row[k++] = frame.pitch_m;
  row[k++] = frame.in_contact;
  row[k++] = frame.centroid_u_m;
  row[k++] = frame.centroid_v_m;
  row[k++] = frame.true_contact_u_m;
  row[k++] = frame.total_force_N;
  // Frames of another size than the first are padded with NaN (never written out of bounds).
  for (size_t e = 0; e < tactile_elements_; ++e) row[k++] = e < elements ? frame.pressure_Pa[e] : std::nan("");
  for (size_t e = 0; e < tactile_elements_; ++e) row[k++] = e < elements ? frame.pressure_true_Pa[e] : std::nan("");
  if (tactile_npy_)
    tactile_records_.append(row);
  else
    tactile_csv_.write_row(row);
}

void SensorSet::close() {
  tactile_csv_.close();
  tactile_records_.close();
}

}  // namespace haptex
