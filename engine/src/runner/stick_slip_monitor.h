// Stick-slip events of the fingertips for events.jsonl: the detectors of haptex/stick_slip.hpp
// (SCIENCE.md §5.3) applied, per finger, to the magnitude of the tangential contact force.
//
// Feed one sample per finger per tick, in time order (the fingertip_force sensor's measured
// tangential and normal force, or the world's contact totals). Per finger:
//  - while the normal force is below min_normal_N (no contact, or barely touching) the finger's
//    detector is reset and nothing is reported: making and losing contact is not stick-slip;
//  - |f_t| runs through a ForceDropDetector (30 Hz smoothing, drop of more than max(3σ_F, 0.05 N)
//    below the maximum of the last 30 ms by default). Its high-pass is off by default here: after
//    a friction step up (contact made while sliding, a change of direction) a 2 Hz high-pass
//    output decays by 31 % of the step in 30 ms, so steps above 0.19 N read as drops; slow drift
//    needs no high-pass, since the drop is measured against the last 30 ms only;
//  - a detected drop is reported once it has ended (the detector's hysteresis released, so
//    drop_N is its full size) or max_drop_duration_s after it was detected, whichever is first,
//    with the spectral index and peak frequency (5–200 Hz) of |f_t| over the last
//    spectral_window_s, the time since the finger's previous event, and μs − μk ≈ |ΔF|/(2N)
//    (SCIENCE §5.1) with N the mean normal force during the drop. A drop during which the contact
//    was lost is dropped with the detector's state.
// Pure function of the samples fed (no clock, no randomness); allocation free after construction.
#pragma once

#include <haptex/plugin_abi.h>
#include <haptex/stick_slip.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <vector>

namespace haptex {

inline stick_slip::ForceDropConfig default_monitor_drop_config() {
  stick_slip::ForceDropConfig c;
  c.highpass_Hz = 0.0;
  return c;
}

struct StickSlipMonitorConfig {
  double sample_period_s = 1e-3;      // one sample per tick; > 0
  // the detector; its sample_period_s is replaced by the one above
  stick_slip::ForceDropConfig drop = default_monitor_drop_config();
  double min_normal_N = 0.05;         // below: not in contact; >= 0
  double max_drop_duration_s = 0.1;   // report a drop that has not ended after this; > 0
  double spectral_window_s = 0.5;     // at most 512 samples (0.512 s at 1 kHz)
  double spectral_low_Hz = 5.0;
  double spectral_high_Hz = 200.0;
};

struct StickSlipEvent {
  int finger = 0;                  // 0 left, 1 right
  double time_s = 0.0;             // the sample at which the drop was detected
  double reported_time_s = 0.0;    // the sample at which the drop ended (the event is due then)
  double drop_N = 0.0;             // ΔF (< 0) of the band-passed |f_t|
  double normal_N = 0.0;           // mean normal force during the drop
  double mu_difference = 0.0;      // μs − μk ≈ |ΔF| / (2 N)
  double interval_s = stick_slip::kNaN;      // since the previous event of this finger; NaN first
  double frequency_Hz = stick_slip::kNaN;    // spectral peak in the band; NaN with < 16 samples
  double spectral_index = stick_slip::kNaN;  // peak / median power in the band

  // The details for events.jsonl (event name "stick_slip"): finger, slip_time_s, drop_N,
  // normal_N, mu_difference, frequency_Hz, spectral_index, interval_s (NaN is written null).
  nlohmann::json details() const;
};

class StickSlipMonitor {
 public:
  // @throws std::invalid_argument for an invalid configuration (the detector's message).
  explicit StickSlipMonitor(const StickSlipMonitorConfig& config = {});

  // One sample of finger `finger` (0 or 1; others are ignored). Returns the event whose drop
  // ended at this sample, if any.
  std::optional<StickSlipEvent> update(double time_s, int finger, double tangential_N, double normal_N);

  long events(int finger) const;  // reported so far

 private:
  struct Finger {
    explicit Finger(const stick_slip::ForceDropConfig& c) : detector(c) {}
    stick_slip::ForceDropDetector detector;
    std::array<double, stick_slip::kMaxSpectralSamples> ring{};  // last |f_t| samples
    int ring_head = 0, ring_count = 0;
    bool pending = false;       // a detected drop not reported yet
    double detect_time_s = 0.0;
    double normal_sum_N = 0.0;
    long normal_count = 0;
    double last_event_time_s = stick_slip::kNaN;
    long events = 0;
  };
  void restart(Finger& f) const;

  StickSlipMonitorConfig c_;
  int spectral_samples_ = 0;
  std::vector<Finger> fingers_;
  std::array<double, stick_slip::kMaxSpectralSamples> scratch_{};
};

}  // namespace haptex
