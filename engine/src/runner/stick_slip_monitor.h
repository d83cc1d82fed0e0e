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
//    was lost is dropped with the detector's state;
//  - stick-slip is an oscillation, so a drop is reported only as part of a train: when another
//    drop of the same finger (in the same contact) follows or precedes it within train_gap_s. The
//    first drop of a train is held until the second arrives, and both are reported then; a drop
//    that stays alone is counted as an isolated drop, not reported (train_gap_s = 0: every drop is
//    reported at once). Measured against the world's own stick/slip state (runner/slip_truth.h):
//    on the plain ball (μs = μk, nothing can stick and slip) single drops — 10 in 20 s — were
//    all false; on the ridge run 8 of 20 drops had no true slip onset, 3 of 15 in trains.
// Pure function of the samples fed (no clock, no randomness); allocation free after construction.
#pragma once

#include <haptex/plugin_abi.h>
#include <haptex/stick_slip.hpp>

#include <nlohmann/json.hpp>

#include <array>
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
  double train_gap_s = 0.25;          // drops further apart than this are isolated; >= 0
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

// The events one update() made due: none, one, or two (the held first drop of a train and the
// drop that made it one), in time order; iterable.
struct StickSlipReady {
  int count = 0;
  std::array<StickSlipEvent, 2> events{};
  bool empty() const { return count == 0; }
  const StickSlipEvent* begin() const { return events.data(); }
  const StickSlipEvent* end() const { return events.data() + count; }
};

class StickSlipMonitor {
 public:
  // @throws std::invalid_argument for an invalid configuration (the detector's message).
  explicit StickSlipMonitor(const StickSlipMonitorConfig& config = {});

  // One sample of finger `finger` (0 or 1; others are ignored). Returns the events due at this
  // sample: the drop that ended here when it belongs to a train, and the train's held first drop.
  StickSlipReady update(double time_s, int finger, double tangential_N, double normal_N);

  long events(int finger) const;          // reported so far
  long isolated_drops(int finger) const;  // drops with no other within train_gap_s (not reported)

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
    double last_event_time_s = stick_slip::kNaN;  // the last drop's (reported or not)
    long events = 0;
    bool held = false;                // a drop waiting for a second one within train_gap_s
    StickSlipEvent held_event{};
    double last_reported_time_s = stick_slip::kNaN;
    long isolated = 0;
  };
  void restart(Finger& f) const;

  StickSlipMonitorConfig c_;
  int spectral_samples_ = 0;
  std::vector<Finger> fingers_;
  std::array<double, stick_slip::kMaxSpectralSamples> scratch_{};
};

}  // namespace haptex
