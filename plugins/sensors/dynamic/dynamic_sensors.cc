// haptex.sensor.dynamic — the dynamic skin sensors the paper's discussion names for small
// features (Okamura, Turner & Cutkosky 1997 §5; SCIENCE.md §4.6): per fingertip a stress-rate
// sensor (a PVDF film in the skin, Howe & Cutkosky 1993) and a skin accelerometer (Howe &
// Cutkosky 1989). Both read the pad's Winkler contact with the object's exact shape
// (haptex/pad_contact.hpp, the tactile array's model); their signal chains are
// haptex/dynamic_sensing.hpp. README.md beside this file lists the parameters and channels.
#include <haptex/dynamic_sensing.hpp>
#include <haptex/pad_contact.hpp>
#include <haptex/plugin.hpp>
#include <haptex/tactile_model.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace tac = haptex::tactile;
namespace dyn = haptex::dynamic;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kPluginName = "haptex.sensor.dynamic";
constexpr int kChannelsPerFinger = 6;

// Channel names, per finger, in the order of the values written by step().
constexpr const char* kChannelNames[HAPTEX_NUM_FINGERS][kChannelsPerFinger] = {
    {"left_stress_rate_Pa_s", "left_stress_rate_true_Pa_s", "left_skin_stress_true_Pa", "left_skin_accel_m_s2",
     "left_skin_accel_true_m_s2", "left_skin_compression_true_m"},
    {"right_stress_rate_Pa_s", "right_stress_rate_true_Pa_s", "right_skin_stress_true_Pa", "right_skin_accel_m_s2",
     "right_skin_accel_true_m_s2", "right_skin_compression_true_m"}};

using haptex::plugin::is_distal_link_of;

// A number for a message: "0.05", "600", "0.001".
std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

// A square patch of the skin (side size_m, centred at (u_m, v_m) in the array frame A), as the
// sub-grid cells whose centres lie in it.
struct Patch {
  double u_m = 0.0, v_m = 0.0, size_m = 0.0;
};

class DynamicSensors : public haptex::plugin::Sensor {
 public:
  explicit DynamicSensors(const haptex::plugin::Params& p)
      : config_(tac::pad_skin_config(p)),
        pad_half_depth_m_(p.number("pad_half_depth_m")),
        film_{p.number("stress_rate_u_m"), p.number("stress_rate_v_m"), p.number("stress_rate_size_m")},
        accelerometer_{p.number("accelerometer_u_m"), p.number("accelerometer_v_m"), p.number("accelerometer_size_m")},
        tau_s_(p.number("stress_rate_time_constant_s")),
        film_gain_(p.number("stress_rate_gain")),
        film_noise_Pa_s_(p.number("stress_rate_noise_Pa_s")),
        low_cut_Hz_(p.number("accel_low_cut_Hz")),
        high_cut_Hz_(p.number("accel_high_cut_Hz")),
        accel_noise_m_s2_(p.number("accel_noise_m_s2")),
        release_mass_kg_(p.number("release_mass_kg")) {
    enabled_ = haptex::plugin::fingers_from_param(p.string("fingers"));
    if (!(low_cut_Hz_ < high_cut_Hz_))
      throw std::invalid_argument("accel_low_cut_Hz = " + num(low_cut_Hz_) + ", accel_high_cut_Hz = " +
                                  num(high_cut_Hz_) +
                                  "; violated constraint accel_low_cut_Hz < accel_high_cut_Hz");
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      if (!enabled_[static_cast<size_t>(f)]) continue;
      tips_[static_cast<size_t>(f)] = std::make_unique<Tip>(config_, pad_half_depth_m_);
      for (const char* name : kChannelNames[f]) haptex::plugin::add_channel(channels_, name);
    }
    // the patches' cells and the film's patch-averaged stress kernel, on the first tip's grid
    // (both tips have the same one)
    for (auto& tip : tips_) {
      if (!tip) continue;
      const tac::ArrayModel& model = tip->contact.model();
      film_cells_ = patch_cells(model, film_, "stress_rate");
      accelerometer_cells_ = patch_cells(model, accelerometer_, "accelerometer");
      film_kernel_ = patch_kernel(model, film_cells_);
      accelerometer_mask_.assign(static_cast<size_t>(model.grid_cols() * model.grid_rows()), 0);
      for (int idx : accelerometer_cells_) accelerometer_mask_[static_cast<size_t>(idx)] = 1;
      break;
    }
  }

  void reset(const haptex_world_view& view) override {
    for (int i = 0; i < channels_.count; ++i) channels_.values[i] = kNaN;
    configured_time_step_s_ = kNaN;
    configure(view.time_step_s);
    for (auto& tip : tips_)
      if (tip) tip->reset();
  }

  void step(const haptex_sensor_input& input, haptex_sensor_output& out) override {
    if (input.object_shape.signed_distance_m == nullptr)
      throw std::runtime_error(std::string(kPluginName) + " needs the object's shape query, but "
                               "input.object_shape.signed_distance_m is NULL");
    const bool noisy = film_noise_Pa_s_ > 0.0 || accel_noise_m_s2_ > 0.0;
    if (noisy && input.rng.normal == nullptr)
      throw std::runtime_error(std::string(kPluginName) + ": noise > 0 but input.rng.normal is NULL");
    const haptex_world_view& view = *input.view;
    configure(view.time_step_s);
    out.num_tactile = 0;
    const tac::PadContact::Rotation R_WO{std::cos(view.X_WO.theta_rad), std::sin(view.X_WO.theta_rad)};
    int channel = 0;
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      Tip* tip = tips_[static_cast<size_t>(f)].get();
      if (!tip) continue;
      sense(input, R_WO, f, *tip, &channels_.values[channel]);
      channel += kChannelsPerFinger;
    }
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  struct Tip {
    Tip(const tac::ArrayConfig& c, double pad_half_depth_m) : contact(c, pad_half_depth_m, kPluginName) {}
    void reset() {
      film.reset();
      accelerometer.reset();
      previous_tangential_N = 0.0;
    }
    tac::PadContact contact;
    dyn::StressRateChain film;
    dyn::SkinAccelerationChain accelerometer;
    double previous_tangential_N = 0.0;  // |tangential force| on the pad at the last tick
  };

  // The sub-grid cells whose centres lie in the patch; at least the one nearest its centre.
  static std::vector<int> patch_cells(const tac::ArrayModel& model, const Patch& patch, const char* what) {
    const double half = 0.5 * patch.size_m;
    const double extent_u = 0.5 * model.cols() * model.config().pitch_m;
    const double extent_v = 0.5 * model.rows() * model.config().pitch_m;
    if (std::abs(patch.u_m) > extent_u || std::abs(patch.v_m) > extent_v)
      throw std::invalid_argument(std::string(what) + "_u_m, " + what + "_v_m = " + num(patch.u_m) + ", " +
                                  num(patch.v_m) +
                                  "; violated constraint: the patch centre lies on the grid (|u| <= cols * pitch / 2, "
                                  "|v| <= rows * pitch / 2)");
    std::vector<int> cells;
    for (int iv = 0; iv < model.grid_rows(); ++iv)
      for (int iu = 0; iu < model.grid_cols(); ++iu)
        if (std::abs(model.grid_u_m(iu) - patch.u_m) <= half && std::abs(model.grid_v_m(iv) - patch.v_m) <= half)
          cells.push_back(iv * model.grid_cols() + iu);
    if (cells.empty()) {
      const tac::GridPoint g = model.nearest_cell(patch.u_m, patch.v_m);
      cells.push_back(g.iv * model.grid_cols() + g.iu);
    }
    return cells;
  }

  // K̄(j) = mean over the patch's cells s of the discrete skin kernel K(s − j), for every cell j
  // of the grid: the patch-averaged stress is then Σ_j p_j h² K̄(j) over the loaded cells.
  static std::vector<double> patch_kernel(const tac::ArrayModel& model, const std::vector<int>& cells) {
    const int gc = model.grid_cols(), gr = model.grid_rows();
    std::vector<double> k(static_cast<size_t>(gc * gr), 0.0);
    for (int j = 0; j < gc * gr; ++j) {
      double sum = 0.0;
      for (int s : cells) sum += model.kernel_1_m2(s % gc - j % gc, s / gc - j / gc);
      k[static_cast<size_t>(j)] = sum / static_cast<double>(cells.size());
    }
    return k;
  }

  void configure(double time_step_s) {
    if (time_step_s == configured_time_step_s_) return;
    if (!(time_step_s > 0.0)) throw std::runtime_error(std::string(kPluginName) + ": the view's time step is not > 0");
    const double nyquist_Hz = 0.5 / time_step_s;
    if (!(high_cut_Hz_ < nyquist_Hz))
      throw std::runtime_error(std::string(kPluginName) + ": accel_high_cut_Hz = " + num(high_cut_Hz_) +
                               " is not below the Nyquist frequency " + num(nyquist_Hz) +
                               " Hz of the time step " + num(time_step_s) +
                               " s; lower it or the world's time step");
    for (auto& tip : tips_) {
      if (!tip) continue;
      tip->film.configure(tau_s_, film_gain_, time_step_s);
      tip->accelerometer.configure(low_cut_Hz_, high_cut_Hz_, time_step_s);
    }
    configured_time_step_s_ = time_step_s;
  }

  void sense(const haptex_sensor_input& input, tac::PadContact::Rotation R_WO, int f, Tip& tip, double* ch) {
    const tac::PadContact::Result contact = tip.contact.solve(input, R_WO, f);
    const tac::ArrayModel& model = tip.contact.model();
    const double k_w = model.config().winkler_stiffness_Pa_m;
    const double h2 = model.grid_spacing_m() * model.grid_spacing_m();
    double stress_Pa = 0.0, compression_sum_m = 0.0;
    if (contact.solution.status == tac::ContactSolution::Status::ok) {
      for (int k = 0; k < model.num_loaded_cells(); ++k) {
        const tac::GridPoint g = model.loaded_cell(k);
        const size_t idx = static_cast<size_t>(g.iv * model.grid_cols() + g.iu);
        const double p = model.loaded_pressure_Pa(k);
        stress_Pa += p * h2 * film_kernel_[idx];
        if (accelerometer_mask_[idx]) compression_sum_m += p / k_w;  // Winkler: p = k_w · compression
      }
    }
    const double compression_m = compression_sum_m / static_cast<double>(accelerometer_cells_.size());

    // a release of tangential load on the pad (a slip) kicks the skin: ΔF_t / m_eff (SCIENCE §4.6 [A])
    double impulse_m_s2 = 0.0;
    if (release_mass_kg_ > 0.0) {
      const double tangential_N = pad_tangential_force_N(*input.view, f);
      const double drop_N = tip.previous_tangential_N - tangential_N;
      if (drop_N > 0.0) impulse_m_s2 = drop_N / release_mass_kg_;
      tip.previous_tangential_N = tangential_N;
    }

    const double rate_true = tip.film.step(stress_Pa);
    const double accel_true = tip.accelerometer.step(compression_m, impulse_m_s2);
    double z[2] = {0.0, 0.0};
    if (film_noise_Pa_s_ > 0.0 || accel_noise_m_s2_ > 0.0) {
      const haptex_rng& rng = input.rng;
      if (rng.normal_fill != nullptr) {
        rng.normal_fill(rng.context, z, 2);
      } else {
        for (double& zi : z) zi = rng.normal(rng.context);
      }
    }
    ch[0] = rate_true + film_noise_Pa_s_ * z[0];
    ch[1] = rate_true;
    ch[2] = stress_Pa;
    ch[3] = accel_true + accel_noise_m_s2_ * z[1];
    ch[4] = accel_true;
    ch[5] = compression_m;
  }

  // |Σ tangential force| of the contacts between the object and finger f's distal link (N).
  static double pad_tangential_force_N(const haptex_world_view& view, int f) {
    double sum = 0.0;
    for (int i = 0; i < view.num_contacts && i < HAPTEX_MAX_CONTACTS; ++i) {
      const haptex_contact& k = view.contacts[i];
      const bool on_tip = (is_distal_link_of(k.body_a, f) && k.body_b.kind == HAPTEX_BODY_OBJECT) ||
                          (is_distal_link_of(k.body_b, f) && k.body_a.kind == HAPTEX_BODY_OBJECT);
      if (on_tip) sum += k.tangential_force_N * (is_distal_link_of(k.body_a, f) ? 1.0 : -1.0);
    }
    return std::abs(sum);
  }

  tac::ArrayConfig config_;
  double pad_half_depth_m_ = 0.0;
  Patch film_, accelerometer_;
  double tau_s_, film_gain_, film_noise_Pa_s_;
  double low_cut_Hz_, high_cut_Hz_, accel_noise_m_s2_, release_mass_kg_;
  double configured_time_step_s_ = kNaN;
  std::vector<int> film_cells_, accelerometer_cells_;
  std::vector<double> film_kernel_;
  std::vector<unsigned char> accelerometer_mask_;
  std::array<bool, HAPTEX_NUM_FINGERS> enabled_{};
  std::array<std::unique_ptr<Tip>, HAPTEX_NUM_FINGERS> tips_{};
  haptex_channels channels_{};
};

using haptex::plugin::integer_param;
using haptex::plugin::number_param;
using haptex::plugin::string_param;

const haptex_param_decl kParams[] = {
    string_param("fingers", "both", "which fingertips carry the sensors: both, left or right"),
    // the grid the pad's contact is solved on (the tactile array's by default)
    integer_param("rows", 8, 1, 64, "", "contact grid: cells of pitch_m along v (across the hand plane)"),
    integer_param("cols", 8, 1, 64, "", "contact grid: cells of pitch_m along u (in the hand plane, across the pad)"),
    number_param("pitch_m", 0.002, 1e-4, 0.01, "m", "contact grid spacing (each split into subsamples^2 cells)"),
    integer_param("subsamples", 3, 1, 32, "", "sub-cells per grid cell per axis"),
    number_param("skin_depth_m", 0.001, 1e-5, 0.01, "m", "depth of the film (and of the kernel) below the skin surface"),
    number_param("winkler_stiffness_Pa_m", 1.5e9, 1e6, 1e13, "Pa/m", "Winkler foundation stiffness of the skin"),
    number_param("kernel_radius_m", 0.0, 0.0, 0.05, "m", "truncation radius of the skin kernel (0: 4 skin depths)"),
    number_param("pad_half_depth_m", 0.008, 1e-4, 0.1, "m", "half extent of the pad along z"),
    // stress-rate sensor (PVDF film)
    number_param("stress_rate_u_m", 0.0, -0.1, 0.1, "m", "film patch centre, across the pad (array frame u)"),
    number_param("stress_rate_v_m", 0.0, -0.1, 0.1, "m", "film patch centre, along z (array frame v)"),
    number_param("stress_rate_size_m", 0.002, 0.0, 0.05, "m", "side of the square film patch"),
    number_param("stress_rate_time_constant_s", 0.005, 1e-5, 10.0, "s",
                 "high-pass time constant: an ideal rate sensor below 1/(2 pi tau)"),
    number_param("stress_rate_gain", 1.0, 1e-6, 1e6, "", "output per unit of stress rate"),
    number_param("stress_rate_noise_Pa_s", 2000.0, 0.0, 1e9, "Pa/s", "standard deviation of the additive output noise"),
    // skin accelerometer
    number_param("accelerometer_u_m", 0.0, -0.1, 0.1, "m", "accelerometer patch centre, across the pad (u)"),
    number_param("accelerometer_v_m", 0.0, -0.1, 0.1, "m", "accelerometer patch centre, along z (v)"),
    number_param("accelerometer_size_m", 0.002, 0.0, 0.05, "m", "side of the square patch the accelerometer follows"),
    number_param("accel_low_cut_Hz", 5.0, 0.01, 1e5, "Hz", "band-pass: first-order high-pass corner"),
    number_param("accel_high_cut_Hz", 400.0, 0.1, 1e6, "Hz",
                 "band-pass: first-order low-pass corner (below the Nyquist frequency of the time step)"),
    number_param("accel_noise_m_s2", 0.002, 0.0, 1e6, "m/s^2", "standard deviation of the additive output noise"),
    number_param("release_mass_kg", 0.0, 0.0, 1.0, "kg",
                 "effective skin mass of the kick a tangential load release gives (0: none; SCIENCE 4.6 [A])"),
};

const haptex_plugin_descriptor kDynamic = haptex::plugin::describe<DynamicSensors>(
    kPluginName, "1.0.0",
    "dynamic skin sensors per fingertip: a stress-rate film (PVDF) and a skin accelerometer, from the pad's "
    "Winkler contact with the exact shape",
    kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kDynamic)
