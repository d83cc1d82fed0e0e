// haptex.sensor.tactile_array — an 8×8 tactile array on each fingertip pad (Okamura, Turner &
// Cutkosky 1997 §4.2), from the contact force the physics applied and the object's exact shape:
// Winkler pressure over the pad -> Boussinesq skin spread -> element averages -> gain, noise,
// saturation, quantisation -> centroid, force and sharpness. The model is
// haptex/tactile_model.hpp; README.md beside this file lists the parameters and channels.
#include <haptex/plugin.hpp>
#include <haptex/pad_contact.hpp>
#include <haptex/tactile_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace tac = haptex::tactile;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kPluginName = "haptex.sensor.tactile_array";
constexpr int kChannelsPerFinger = 10;

// Channel names, per finger, in the order of the values written by step().
constexpr const char* kChannelNames[HAPTEX_NUM_FINGERS][kChannelsPerFinger] = {
    {"left_tactile_force_N", "left_tactile_force_true_N", "left_tactile_centroid_u_m",
     "left_tactile_centroid_v_m", "left_tactile_true_contact_u_m", "left_tactile_sharpness",
     "left_tactile_spread_u_m", "left_tactile_peak_Pa", "left_tactile_indentation_m",
     "left_tactile_in_contact"},
    {"right_tactile_force_N", "right_tactile_force_true_N", "right_tactile_centroid_u_m",
     "right_tactile_centroid_v_m", "right_tactile_true_contact_u_m", "right_tactile_sharpness",
     "right_tactile_spread_u_m", "right_tactile_peak_Pa", "right_tactile_indentation_m",
     "right_tactile_in_contact"}};

class TactileArraySensor : public haptex::plugin::Sensor {
 public:
  explicit TactileArraySensor(const haptex::plugin::Params& p)
      : config_(make_config(p)), pad_half_depth_m_(p.number("pad_half_depth_m")), peak_fit_(p.boolean("peak_fit")) {
    enabled_ = haptex::plugin::fingers_from_param(p.string("fingers"));
    if (config_.rows * config_.cols > HAPTEX_MAX_TACTILE_ELEMENTS)
      throw std::invalid_argument("rows * cols = " + std::to_string(config_.rows * config_.cols) +
                                  "; violated constraint rows * cols <= " +
                                  std::to_string(HAPTEX_MAX_TACTILE_ELEMENTS));
    const std::string problem = tac::validate(config_);
    if (!problem.empty()) throw std::invalid_argument(problem);
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      if (!enabled_[static_cast<size_t>(f)]) continue;
      tips_[static_cast<size_t>(f)] = std::make_unique<Tip>(config_, pad_half_depth_m_);
      for (const char* name : kChannelNames[f]) haptex::plugin::add_channel(channels_, name);
    }
  }

  void reset(const haptex_world_view& /*initial_view*/) override {
    for (int i = 0; i < channels_.count; ++i) channels_.values[i] = kNaN;
  }

  void step(const haptex_sensor_input& input, haptex_sensor_output& out) override {
    if (input.object_shape.signed_distance_m == nullptr)
      throw std::runtime_error("haptex.sensor.tactile_array needs the object's shape query, but "
                               "input.object_shape.signed_distance_m is NULL");
    if (config_.noise_Pa > 0.0 && input.rng.normal == nullptr)
      throw std::runtime_error("haptex.sensor.tactile_array: noise_Pa > 0 but input.rng.normal is NULL");
    const haptex_world_view& view = *input.view;
    out.num_tactile = 0;
    int channel = 0;
    // the object's rotation, once for both fingertips
    const Rotation R_WO{std::cos(view.X_WO.theta_rad), std::sin(view.X_WO.theta_rad)};
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      Tip* tip = tips_[static_cast<size_t>(f)].get();
      if (!tip) continue;
      haptex_tactile_frame& frame = out.tactile[out.num_tactile++];
      sense(input, R_WO, f, *tip, frame, &channels_.values[channel]);
      channel += kChannelsPerFinger;
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  using Rotation = tac::PadContact::Rotation;
  struct Tip {
    Tip(const tac::ArrayConfig& c, double pad_half_depth_m) : contact(c, pad_half_depth_m, kPluginName) {}
    tac::PadContact contact;  // the pad's Winkler contact: load, gap, pressure
  };

  static std::array<double, HAPTEX_MAX_TACTILE_ELEMENTS> make_nan_block() {
    std::array<double, HAPTEX_MAX_TACTILE_ELEMENTS> a;
    a.fill(kNaN);
    return a;
  }

  static tac::ArrayConfig make_config(const haptex::plugin::Params& p) {
    tac::ArrayConfig c = tac::pad_skin_config(p);  // the pad's skin and sub-grid; then the image's fields
    c.element_fill = p.number("element_fill");
    c.gain = p.number("gain");
    c.noise_Pa = p.number("noise_Pa");
    c.saturation_Pa = p.number("saturation_Pa");
    c.bits = static_cast<int>(p.integer("bits"));
    c.threshold_fraction = p.number("threshold_fraction");
    return c;
  }

  void sense(const haptex_sensor_input& input, Rotation R_WO, int f, Tip& tip, haptex_tactile_frame& frame,
             double* ch) {
    const tac::PadContact::Result contact = tip.contact.solve(input, R_WO, f);
    const double normal_force_N = contact.normal_force_N;
    const tac::ContactSolution& solution = contact.solution;

    const tac::ArrayModel& model = tip.contact.model();
    const int ne = model.elements();
    const double true_peak = model.render(frame.pressure_true_Pa);
    const haptex_rng& rng = input.rng;
    if (rng.normal_fill != nullptr)  // (a host without the batch call: one normal() per draw)
      model.measure_batch(frame.pressure_true_Pa, frame.pressure_Pa,
                          [&rng](double* z, int n) { rng.normal_fill(rng.context, z, n); });
    else
      model.measure(frame.pressure_true_Pa, frame.pressure_Pa, [&rng] { return rng.normal(rng.context); });
    // elements beyond rows·cols are unused: NaN (a block copy, not 2 × 192 scalar stores)
    const size_t tail = sizeof(double) * static_cast<size_t>(HAPTEX_MAX_TACTILE_ELEMENTS - ne);
    std::memcpy(frame.pressure_Pa + ne, nan_block_.data(), tail);
    std::memcpy(frame.pressure_true_Pa + ne, nan_block_.data(), tail);
    const tac::ArrayModel::Estimates est = model.estimate(frame.pressure_Pa, peak_fit_);  // one pass
    const tac::Centroid& centre = est.centroid;
    const tac::ImageShape& shape = est.shape;

    frame.finger = f;
    frame.rows = model.rows();
    frame.cols = model.cols();
    frame.in_contact = true_peak > 0.0 ? 1 : 0;
    frame.pitch_m = config_.pitch_m;
    frame.centroid_u_m = centre.u_m;
    frame.centroid_v_m = centre.v_m;
    frame.true_contact_u_m = contact.true_contact_u_m;
    frame.total_force_N = est.force_N;

    ch[0] = frame.total_force_N;
    ch[1] = normal_force_N;
    ch[2] = frame.centroid_u_m;
    ch[3] = frame.centroid_v_m;
    ch[4] = frame.true_contact_u_m;
    ch[5] = frame.in_contact ? shape.peak_fraction : kNaN;
    ch[6] = frame.in_contact ? shape.spread_u_m : kNaN;
    ch[7] = shape.peak_Pa;
    ch[8] = solution.status == tac::ContactSolution::Status::ok ? solution.indentation_m : kNaN;
    ch[9] = frame.in_contact;
  }

  tac::ArrayConfig config_;
  double pad_half_depth_m_ = 0.0;
  bool peak_fit_ = false;
  std::array<bool, HAPTEX_NUM_FINGERS> enabled_{};
  std::array<std::unique_ptr<Tip>, HAPTEX_NUM_FINGERS> tips_{};
  std::array<double, HAPTEX_MAX_TACTILE_ELEMENTS> nan_block_ = make_nan_block();
  haptex_channels channels_{};
};

using haptex::plugin::bool_param;
using haptex::plugin::integer_param;
using haptex::plugin::number_param;
using haptex::plugin::string_param;

const haptex_param_decl kParams[] = {
    integer_param("rows", 8, 1, 16, "", "elements along v (across the hand plane, along z)"),
    integer_param("cols", 8, 1, 16, "", "elements along u (in the hand plane, across the pad)"),
    number_param("pitch_m", 0.002, 1e-4, 0.01, "m", "element spacing"),
    number_param("element_fill", 1.0, 0.05, 1.0, "", "sensing width of an element as a fraction of the pitch"),
    number_param("skin_depth_m", 0.001, 1e-5, 0.01, "m", "depth d of the sensing elements below the skin surface"),
    number_param("winkler_stiffness_Pa_m", 1.5e9, 1e6, 1e13, "Pa/m",
                 "Winkler foundation stiffness k_w = E_eff / h of the skin"),
    integer_param("subsamples", 3, 1, 32, "", "sub-grid cells per element per axis for pressure and stress"),
    number_param("kernel_radius_m", 0.0, 0.0, 0.05, "m", "truncation radius of the skin kernel (0: 4 skin depths)"),
    number_param("noise_Pa", 200.0, 0.0, 1e6, "Pa", "standard deviation of the additive Gaussian noise per element"),
    number_param("gain", 1.0, 1e-3, 1e3, "", "element output per pascal of sub-surface stress"),
    number_param("saturation_Pa", 1e5, 1.0, 1e9, "Pa", "output range is +-saturation_Pa"),
    integer_param("bits", 12, 1, 24, "", "converter resolution over +-saturation_Pa"),
    number_param("threshold_fraction", 0.05, 0.0, 0.99, "",
                 "centroid weights are the element values minus this fraction of the peak, where positive"),
    bool_param("peak_fit", false, "locate the contact by a 3-point parabolic peak fit instead of the centroid"),
    string_param("fingers", "both", "which fingertips carry an array: both, left or right"),
    number_param("pad_half_depth_m", 0.008, 1e-4, 0.1, "m", "half extent of the pad along z (the world's pad is 16 mm deep)"),
};

const haptex_plugin_descriptor kTactileArray = haptex::plugin::describe<TactileArraySensor>(
    "haptex.sensor.tactile_array", "1.0.0",
    "tactile array per fingertip: Winkler pressure from the exact shape, Boussinesq skin, noisy quantised image",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kTactileArray)
