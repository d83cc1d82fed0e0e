// Stick-slip events per fingertip; see stick_slip_monitor.h.
#include "runner/stick_slip_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace haptex {

namespace {

stick_slip::ForceDropConfig drop_config(const StickSlipMonitorConfig& c) {
  stick_slip::ForceDropConfig d = c.drop;
  d.sample_period_s = c.sample_period_s;
  return d;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json StickSlipEvent::details() const {
  return {{"finger", finger},
          {"slip_time_s", time_s},
          {"drop_N", drop_N},
          {"normal_N", number_or_null(normal_N)},
          {"mu_difference", number_or_null(mu_difference)},
          {"frequency_Hz", number_or_null(frequency_Hz)},
          {"spectral_index", number_or_null(spectral_index)},
          {"interval_s", number_or_null(interval_s)}};
}

StickSlipMonitor::StickSlipMonitor(const StickSlipMonitorConfig& config) : c_(config) {
  const std::string problem = stick_slip::validate(drop_config(c_));
  if (!problem.empty()) throw std::invalid_argument(problem);
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!(c_.min_normal_N >= 0.0))
    throw std::invalid_argument("StickSlipMonitorConfig::min_normal_N = " + std::to_string(c_.min_normal_N) +
                                "; violated constraint min_normal_N >= 0");
  if (!positive(c_.max_drop_duration_s))
    throw std::invalid_argument("StickSlipMonitorConfig::max_drop_duration_s = " +
                                std::to_string(c_.max_drop_duration_s) + "; violated constraint > 0");
  if (!(c_.train_gap_s >= 0.0 && std::isfinite(c_.train_gap_s)))
    throw std::invalid_argument("StickSlipMonitorConfig::train_gap_s = " + std::to_string(c_.train_gap_s) +
                                "; violated constraint >= 0");
  if (!positive(c_.spectral_window_s))
    throw std::invalid_argument("StickSlipMonitorConfig::spectral_window_s = " +
                                std::to_string(c_.spectral_window_s) + "; violated constraint > 0");
  spectral_samples_ = std::clamp(static_cast<int>(std::lround(c_.spectral_window_s / c_.sample_period_s)), 1,
                                 stick_slip::kMaxSpectralSamples);
  fingers_.assign(HAPTEX_NUM_FINGERS, Finger(drop_config(c_)));
}

void StickSlipMonitor::restart(Finger& f) const {
  if (f.held) ++f.isolated;  // contact lost before a second drop: it stays alone
  f.held = false;
  f.last_reported_time_s = stick_slip::kNaN;
  f.detector.reset();
  f.ring_head = f.ring_count = 0;
  f.pending = false;
  f.normal_sum_N = 0.0;
  f.normal_count = 0;
}

long StickSlipMonitor::isolated_drops(int finger) const {
  return finger >= 0 && finger < static_cast<int>(fingers_.size()) ? fingers_[static_cast<size_t>(finger)].isolated : 0;
}

long StickSlipMonitor::events(int finger) const {
  return finger >= 0 && finger < static_cast<int>(fingers_.size()) ? fingers_[static_cast<size_t>(finger)].events : 0;
}

StickSlipReady StickSlipMonitor::update(double time_s, int finger, double tangential_N, double normal_N) {
  StickSlipReady ready;
  if (finger < 0 || finger >= static_cast<int>(fingers_.size())) return ready;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  if (!(normal_N >= c_.min_normal_N) || !std::isfinite(tangential_N) || !std::isfinite(normal_N)) {
    if (f.detector.drop_count() > 0 || f.ring_count > 0 || f.pending || f.held) restart(f);
    return ready;
  }
  // a held drop with no second one within the gap stays alone
  if (f.held && time_s - f.held_event.time_s > c_.train_gap_s) {
    f.held = false;
    ++f.isolated;
  }
  const double ft = std::abs(tangential_N);
  f.ring[static_cast<size_t>(f.ring_head)] = ft;
  f.ring_head = (f.ring_head + 1) % spectral_samples_;
  f.ring_count = std::min(f.ring_count + 1, spectral_samples_);

  if (f.detector.update(ft)) {
    f.pending = true;
    f.detect_time_s = time_s;
    f.normal_sum_N = 0.0;
    f.normal_count = 0;
  }
  if (!f.pending) return ready;
  f.normal_sum_N += normal_N;
  ++f.normal_count;
  // (a small allowance so that a duration of exactly N ticks is not missed by rounding)
  const bool timed_out = time_s - f.detect_time_s >= c_.max_drop_duration_s - 1e-9 * c_.sample_period_s;
  if (f.detector.in_drop() && !timed_out) return ready;

  StickSlipEvent e;
  e.finger = finger;
  e.time_s = f.detect_time_s;
  e.reported_time_s = time_s;
  e.drop_N = f.detector.last_drop_N();
  e.normal_N = f.normal_sum_N / static_cast<double>(f.normal_count);
  e.mu_difference = stick_slip::friction_difference_from_drop(e.drop_N, e.normal_N);
  e.interval_s = f.detect_time_s - f.last_event_time_s;  // NaN for the first
  // the last ring_count samples in time order
  const int n = f.ring_count;
  for (int i = 0; i < n; ++i) {
    const int j = (f.ring_head - n + i + 2 * spectral_samples_) % spectral_samples_;
    scratch_[static_cast<size_t>(i)] = f.ring[static_cast<size_t>(j)];
  }
  const stick_slip::SpectralIndex s =
      stick_slip::spectral_index(scratch_.data(), n, c_.sample_period_s, c_.spectral_low_Hz, c_.spectral_high_Hz);
  e.frequency_Hz = s.peak_Hz;
  e.spectral_index = s.index;
  f.pending = false;
  f.last_event_time_s = f.detect_time_s;
  // report it as part of a train, or hold it for a second drop
  const bool continues_train = std::isfinite(f.last_reported_time_s) && e.time_s - f.last_reported_time_s <= c_.train_gap_s;
  const bool completes_train = f.held && e.time_s - f.held_event.time_s <= c_.train_gap_s;
  if (c_.train_gap_s > 0.0 && !continues_train && !completes_train) {
    // (a hold held here is still within the gap: an expired one was counted above, since
    // time_s >= e.time_s)
    f.held = true;
    f.held_event = e;
    return ready;
  }
  if (f.held) {
    ready.events[static_cast<size_t>(ready.count++)] = f.held_event;
    f.held = false;
    ++f.events;
  }
  ready.events[static_cast<size_t>(ready.count++)] = e;
  ++f.events;
  f.last_reported_time_s = e.time_s;
  return ready;
}

}  // namespace haptex
