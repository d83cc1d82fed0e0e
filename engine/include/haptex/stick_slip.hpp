// Header-only stick-slip detectors on a tangential-force signal (SCIENCE.md §5.3). Standard
// library only, so sensor and planner plugins can use them.
//
//  - ForceDropDetector: a streaming force-drop detector. The force is high-passed (first order,
//    ~2 Hz, removes the slow drift of the mean friction force), smoothed (first order low-pass,
//    30 Hz by default), and a drop is flagged when the smoothed signal falls more than
//    threshold = max(3 σ_F, 0.05 N) below its maximum over the last window (≤ 30 ms). A drop ends
//    when the signal has risen threshold/2 above the drop's minimum (hysteresis); the window then
//    restarts empty, so the peak before a drop that just ended cannot trigger a second detection
//    of the same slip. The drop's size ΔF (< 0) is its minimum minus the window maximum when it
//    began; SCIENCE §5.1 gives μ_s − μ_k ≈ |ΔF|/(2N). State has a fixed size: no allocation.
//    Why the smoothing: with white noise of σ_F = 0.02 N per sample, "3 σ_F below the maximum of
//    the last 30 samples" happens in almost every window. Measured at 1 kHz with the §5.1 drops
//    (0.12 N) plus white noise of 0.02 N, and on 2000 s of noise alone (white, and white through
//    the force sensor's 200 Hz low-pass, both scaled to σ = 0.02 N):
//        smoothing  false drops (white / 200 Hz)   T = 71 ms: found, ΔF   T = 25 ms: found, ΔF
//        30 Hz      0 / 0                          100 %, −0.106 N        91 %, −0.072 N
//        40 Hz      0 / 9                          100 %, −0.115 N       100 %, −0.083 N
//        50 Hz      0 / ~110                       100 %, −0.120 N       100 %, −0.095 N
//    The default is the fastest setting with no false drop on either noise in 2000 s; it reads
//    ΔF about 12 % low for the T = 71 ms case (the smoothing rounds the saw-tooth's peak by about
//    rise rate × τ) and misses about 1 in 10 of the short (t_slip = 13 ms) slips, which read 40 %
//    low. Raise smoothing_Hz for fast stick-slip when the noise is white.
//  - spectral_index(): peak-to-median power ratio of the periodogram (Hann window, mean removed)
//    in a band (5–200 Hz by default) over one window of at most 512 samples (0.5 s at 1 kHz), with
//    the peak's frequency, to compare with the §5.1 prediction f = 1/T. A plain DFT of the band's
//    bins; a single window rather than Welch averaging.
#ifndef HAPTEX_STICK_SLIP_HPP
#define HAPTEX_STICK_SLIP_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace haptex::stick_slip {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ForceDropConfig {
  double sample_period_s = 1e-3;  // > 0
  double highpass_Hz = 2.0;       // first-order high-pass corner; >= 0 (0 = off)
  double smoothing_Hz = 30.0;     // first-order low-pass corner; >= 0 (0 = off)
  double force_sigma_N = 0.02;    // σ_F of the force measurement (SCIENCE §4.4); >= 0
  double min_drop_N = 0.05;       // absolute floor of the threshold; > 0
  double window_s = 0.030;        // a drop must happen within this time; window_s / sample_period_s <= 512
};

// "ForceDropConfig::field = value; violated constraint ..." or empty when valid.
inline std::string validate(const ForceDropConfig& c) {
  std::ostringstream m;
  auto fail = [&](const char* field, double value, const char* constraint) {
    m << "ForceDropConfig::" << field << " = " << value << "; violated constraint " << constraint;
    return m.str();
  };
  if (!(c.sample_period_s > 0.0) || !std::isfinite(c.sample_period_s))
    return fail("sample_period_s", c.sample_period_s, "sample_period_s > 0");
  if (!(c.highpass_Hz >= 0.0) || !std::isfinite(c.highpass_Hz)) return fail("highpass_Hz", c.highpass_Hz, "highpass_Hz >= 0");
  if (!(c.smoothing_Hz >= 0.0) || !std::isfinite(c.smoothing_Hz))
    return fail("smoothing_Hz", c.smoothing_Hz, "smoothing_Hz >= 0");
  if (!(c.force_sigma_N >= 0.0) || !std::isfinite(c.force_sigma_N))
    return fail("force_sigma_N", c.force_sigma_N, "force_sigma_N >= 0");
  if (!(c.min_drop_N > 0.0) || !std::isfinite(c.min_drop_N)) return fail("min_drop_N", c.min_drop_N, "min_drop_N > 0");
  if (!(c.window_s >= c.sample_period_s) || !(c.window_s / c.sample_period_s <= 512.0))
    return fail("window_s", c.window_s, "sample_period_s <= window_s <= 512 * sample_period_s");
  return {};
}

// μ_s − μ_k from a stick-slip force drop ΔF at normal force N (SCIENCE §5.1: ΔF = 2(μ_s − μ_k)N).
inline double friction_difference_from_drop(double drop_N, double normal_force_N) {
  return std::abs(drop_N) / (2.0 * normal_force_N);
}

class ForceDropDetector {
 public:
  static constexpr int kMaxWindow = 513;  // samples kept: the window plus the current one

  // @throws std::invalid_argument with validate()'s message.
  explicit ForceDropDetector(const ForceDropConfig& config) : c_(config) {
    const std::string problem = validate(config);
    if (!problem.empty()) throw std::invalid_argument(problem);
    const double dt = c_.sample_period_s;
    hp_a_ = c_.highpass_Hz > 0.0 ? 1.0 / (1.0 + 2.0 * kPi * c_.highpass_Hz * dt) : 1.0;
    lp_b_ = c_.smoothing_Hz > 0.0 ? 1.0 - std::exp(-2.0 * kPi * c_.smoothing_Hz * dt) : 1.0;
    window_ = std::min(kMaxWindow - 1, std::max(1, static_cast<int>(std::lround(c_.window_s / dt))));
    threshold_ = std::max(3.0 * c_.force_sigma_N, c_.min_drop_N);
    reset();
  }

  void reset() {
    started_ = false;
    x_prev_ = 0.0;
    hp_ = 0.0;
    smooth_ = 0.0;
    count_ = 0;
    head_ = 0;
    in_drop_ = false;
    drop_start_max_ = kNaN;
    drop_min_ = kNaN;
    last_drop_ = kNaN;
    drops_ = 0;
    samples_ = 0;
    last_drop_sample_ = -1;
  }

  // Feeds one force sample (N); true on the sample at which a new drop is detected.
  bool update(double force_N) {
    if (!started_) {
      x_prev_ = force_N;
      started_ = true;
    }
    hp_ = c_.highpass_Hz > 0.0 ? hp_a_ * (hp_ + force_N - x_prev_) : force_N;
    x_prev_ = force_N;
    smooth_ += lp_b_ * (hp_ - smooth_);
    ++samples_;

    // maximum over the previous `window_` samples
    double window_max = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < count_; ++i) window_max = std::max(window_max, ring_[static_cast<size_t>(i)]);
    ring_[static_cast<size_t>(head_)] = smooth_;
    head_ = (head_ + 1) % window_;
    count_ = std::min(count_ + 1, window_);

    bool fired = false;
    if (in_drop_) {
      drop_min_ = std::min(drop_min_, smooth_);
      last_drop_ = drop_min_ - drop_start_max_;
      if (smooth_ > drop_min_ + 0.5 * threshold_) {
        in_drop_ = false;
        count_ = 0;  // re-arm: only samples after the drop count for the next one
        head_ = 0;
      }
    } else if (smooth_ - window_max < -threshold_) {
      in_drop_ = true;
      fired = true;
      drop_start_max_ = window_max;
      drop_min_ = smooth_;
      last_drop_ = drop_min_ - drop_start_max_;
      ++drops_;
      last_drop_sample_ = samples_ - 1;
    }
    return fired;
  }

  double threshold_N() const { return threshold_; }
  int window_samples() const { return window_; }
  double filtered_N() const { return smooth_; }  // the band-passed signal the test runs on
  bool in_drop() const { return in_drop_; }
  // ΔF (N, < 0) of the current or the last drop; NaN before the first.
  double last_drop_N() const { return last_drop_; }
  long drop_count() const { return drops_; }
  // Index (0-based, counting every update since reset) of the sample that detected the last
  // drop; −1 before the first.
  long last_drop_sample() const { return last_drop_sample_; }

 private:
  ForceDropConfig c_;
  double hp_a_ = 1.0, lp_b_ = 1.0, threshold_ = 0.0;
  int window_ = 1;
  bool started_ = false;
  double x_prev_ = 0.0, hp_ = 0.0, smooth_ = 0.0;
  std::array<double, kMaxWindow> ring_{};
  int count_ = 0, head_ = 0;
  bool in_drop_ = false;
  double drop_start_max_ = kNaN, drop_min_ = kNaN, last_drop_ = kNaN;
  long drops_ = 0, samples_ = 0, last_drop_sample_ = -1;
};

struct SpectralIndex {
  double index = kNaN;    // peak power / median power over the band's bins
  double peak_Hz = kNaN;  // frequency of the peak bin
  int bins = 0;           // bins in the band (0: invalid input, index NaN)
};

inline constexpr int kMaxSpectralSamples = 512;

// Stick-slip spectral index of x[0..n) sampled every sample_period_s. Needs 16 <= n <= 512 and at
// least 3 bins (spacing 1/(n·dt)) in [f_lo, min(f_hi, Nyquist)]; otherwise bins = 0 and NaN.
inline SpectralIndex spectral_index(const double* x, int n, double sample_period_s, double f_lo_Hz = 5.0,
                                    double f_hi_Hz = 200.0) {
  SpectralIndex out;
  if (x == nullptr || n < 16 || n > kMaxSpectralSamples || !(sample_period_s > 0.0)) return out;
  const double df = 1.0 / (n * sample_period_s);
  const int k_lo = std::max(1, static_cast<int>(std::ceil(f_lo_Hz / df - 1e-9)));
  const int k_hi = std::min(n / 2, static_cast<int>(std::floor(f_hi_Hz / df + 1e-9)));
  if (k_hi - k_lo + 1 < 3) return out;
  double mean = 0.0;
  for (int i = 0; i < n; ++i) mean += x[i];
  mean /= n;
  std::array<double, kMaxSpectralSamples> w{};
  for (int i = 0; i < n; ++i) w[static_cast<size_t>(i)] = (x[i] - mean) * (0.5 - 0.5 * std::cos(2.0 * kPi * i / n));
  std::array<double, kMaxSpectralSamples / 2 + 1> power{};
  int m = 0;
  double best = -1.0;
  int best_k = k_lo;
  for (int k = k_lo; k <= k_hi; ++k) {
    // rotating phasor e^{-2πi k j / n}
    const double step = -2.0 * kPi * k / n;
    const double cs = std::cos(step), sn = std::sin(step);
    double re = 0.0, im = 0.0, pr = 1.0, pi = 0.0;
    for (int j = 0; j < n; ++j) {
      re += w[static_cast<size_t>(j)] * pr;
      im += w[static_cast<size_t>(j)] * pi;
      const double t = pr * cs - pi * sn;
      pi = pr * sn + pi * cs;
      pr = t;
    }
    const double p = re * re + im * im;
    power[static_cast<size_t>(m++)] = p;
    if (p > best) {
      best = p;
      best_k = k;
    }
  }
  const auto mid = power.begin() + m / 2;
  std::nth_element(power.begin(), mid, power.begin() + m);
  double median = *mid;
  if (m % 2 == 0) median = 0.5 * (median + *std::max_element(power.begin(), mid));
  out.bins = m;
  out.peak_Hz = best_k * df;
  out.index = median > 0.0 ? best / median : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace haptex::stick_slip

#endif  // HAPTEX_STICK_SLIP_HPP
