// The sensor plugins of a trial: created at set-up, run at step 1 of every tick (after the world's
// last step, before phase logic and controllers), each with its own random stream and the exact
// shape query of the true object. Their channels go to timeseries.csv; their tactile frames to
// tactile.npy (default) or tactile.csv (output.tactile_format; one record or row per frame;
// layout in README.md).
#pragma once

#include "experiment/experiment.h"
#include "objects/objects.h"
#include "plugin_host/plugin_host.h"
#include "runner/output_files.h"
#include "core/npy.h"
#include "core/rng.h"

#include <memory>
#include <string>
#include <vector>

namespace haptex {

class SensorSet {
 public:
  // @throws ConfigError / InputError like the controller's set-up.
  SensorSet(const ExperimentConfig& config, const PluginRegistry& registry, const Rng& trial_rng);
  SensorSet(const SensorSet&) = delete;
  SensorSet& operator=(const SensorSet&) = delete;

  bool empty() const { return sensors_.empty(); }
  // Empty string on success, else the failing plugin's message. Call once before the loop.
  std::string reset(const haptex_world_view& view);
  // Column names of the channels, prefixed "sensor<i>_"; fixed after reset().
  const std::vector<std::string>& channel_columns() const { return channel_columns_; }
  // Runs every sensor on `view`; writes tactile frames to the tactile log when open. Never throws.
  std::string sense(const haptex_world_view& view);
  // Current channel values, in channel_columns() order.
  void channel_values(double* out) const;
  // Versions for the provenance record: "name version".
  std::vector<std::string> descriptions() const;
  // The latest output of sensor i (its tactile frames and channels), valid until the next sense().
  const haptex_sensor_output& output(size_t i) const { return *sensors_[i].output; }
  size_t size() const { return sensors_.size(); }
  // Opens <dir>/tactile.npy or .csv (the header is written with the first frame, then one frame per
  // output.timeseries_every_ticks ticks). Empty dir: no file.
  void open_tactile_log(const std::string& dir);
  void close();

 private:
  struct Sensor {
    std::string name;
    std::string version;
    PluginInstance instance;
    std::unique_ptr<Rng> rng;
    const haptex_channels* channels = nullptr;
    int num_channels = 0;
    std::unique_ptr<haptex_sensor_output> output;
  };
  void write_frame(int sensor_index, const haptex_world_view& view, const haptex_tactile_frame& frame);

  std::unique_ptr<ObjectDistanceField> distance_field_;
  std::vector<Sensor> sensors_;
  std::vector<std::string> channel_columns_;
  std::string tactile_path_;
  bool tactile_npy_ = true;  // output.tactile_format
  CsvWriter tactile_csv_;
  NpyRecordWriter tactile_records_;
  size_t tactile_elements_ = 0;
  std::vector<double> tactile_row_;
  int tactile_every_ticks_ = 1;
};

}  // namespace haptex
