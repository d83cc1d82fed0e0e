// Header-only models of the dynamic skin sensors (SCIENCE.md §4.6): the stress-rate sensor
// (Howe & Cutkosky 1993: a PVDF film in the skin) and the skin accelerometer (Howe & Cutkosky
// 1989), with the discrete filters they use and their exact frequency responses, so tests can
// check the sampled outputs against analytic answers. Standard library only.
//
//  - Stress rate: y = G · HP_τ[σ̄] / τ (Pa/s), where σ̄ is the mean sub-surface normal stress over
//    the film's patch and HP_τ a first-order high-pass of time constant τ. Below the corner
//    1/(2πτ) this is G · dσ̄/dt (an ideal rate sensor: for a pattern sliding at speed V,
//    dσ/dt = V ∂σ/∂x, so the output is linear in V); far above it, G · σ̄ / τ.
//  - Skin acceleration: a = BP[d²u_n/dt²] (m/s²), where u_n is the skin's normal compression over
//    the accelerometer's patch and BP a first-order high-pass then a first-order low-pass. Sliding
//    over a profile h(x) at speed V gives d²u_n/dt² = V² h″: for h = A sin(2πx/λ) the amplitude
//    is A (2πV/λ)².
//
// Discretisation (time step h): the high-pass is the RC circuit by backward Euler,
// y_k = a (y_{k−1} + x_k − x_{k−1}), a = τ/(τ + h); the low-pass is exact for a step,
// y_k = y_{k−1} + b (x_k − y_{k−1}), b = 1 − e^{−h/τ}; the second derivative is the central
// difference (x_k − 2x_{k−1} + x_{k−2})/h², one step late. Their gains at frequency f are below.
#ifndef HAPTEX_DYNAMIC_SENSING_HPP
#define HAPTEX_DYNAMIC_SENSING_HPP

#include <cmath>

namespace haptex::dynamic {

inline constexpr double kPi = 3.14159265358979323846;

// First-order high-pass y_k = a (y_{k−1} + x_k − x_{k−1}). The first sample after reset() is
// taken as the input's previous value (the filter starts settled: output 0).
class HighPass {
 public:
  void configure(double time_constant_s, double time_step_s) { a_ = time_constant_s / (time_constant_s + time_step_s); }
  void reset() { started_ = false; }
  double step(double x) {
    if (!started_) {
      x_prev_ = x;
      y_ = 0.0;
      started_ = true;
    }
    y_ = a_ * (y_ + x - x_prev_);
    x_prev_ = x;
    return y_;
  }
  // |H(e^{jωh})| at f (Hz): a · 2 sin(ω/2) / sqrt(1 − 2a cos ω + a²), ω = 2π f h.
  static double gain(double f_Hz, double time_constant_s, double time_step_s) {
    const double a = time_constant_s / (time_constant_s + time_step_s), w = 2.0 * kPi * f_Hz * time_step_s;
    return a * 2.0 * std::sin(0.5 * w) / std::sqrt(1.0 - 2.0 * a * std::cos(w) + a * a);
  }

 private:
  double a_ = 1.0;
  double x_prev_ = 0.0, y_ = 0.0;
  bool started_ = false;
};

// First-order low-pass y_k = y_{k−1} + b (x_k − y_{k−1}), starting at the first input.
class LowPass {
 public:
  void configure(double time_constant_s, double time_step_s) { b_ = 1.0 - std::exp(-time_step_s / time_constant_s); }
  void reset() { started_ = false; }
  double step(double x) {
    if (!started_) {
      y_ = x;
      started_ = true;
    }
    y_ += b_ * (x - y_);
    return y_;
  }
  // |H(e^{jωh})| at f (Hz): b / sqrt(1 − 2(1 − b) cos ω + (1 − b)²).
  static double gain(double f_Hz, double time_constant_s, double time_step_s) {
    const double b = 1.0 - std::exp(-time_step_s / time_constant_s), c = 1.0 - b;
    const double w = 2.0 * kPi * f_Hz * time_step_s;
    return b / std::sqrt(1.0 - 2.0 * c * std::cos(w) + c * c);
  }

 private:
  double b_ = 1.0;
  double y_ = 0.0;
  bool started_ = false;
};

// Corner frequency (Hz) <-> time constant (s) of a first-order section.
inline double time_constant_s(double corner_Hz) { return 1.0 / (2.0 * kPi * corner_Hz); }

// Second difference (x_k − 2x_{k−1} + x_{k−2})/h²; 0 until it has three samples.
class SecondDifference {
 public:
  void reset() { count_ = 0; }
  double step(double x, double time_step_s) {
    const double out = count_ >= 2 ? (x - 2.0 * x1_ + x2_) / (time_step_s * time_step_s) : 0.0;
    x2_ = x1_;
    x1_ = x;
    if (count_ < 2) ++count_;
    return out;
  }
  // Its gain at f relative to d²/dt² of a sinusoid: (2 sin(ω/2)/h)² / (2πf)², ω = 2π f h.
  static double gain_relative_to_continuous(double f_Hz, double time_step_s) {
    const double w = 2.0 * kPi * f_Hz * time_step_s;
    const double s = 2.0 * std::sin(0.5 * w) / w;
    return s * s;
  }

 private:
  double x1_ = 0.0, x2_ = 0.0;
  int count_ = 0;
};

// The stress-rate sensor's signal chain: HP_τ, then the gain G, per τ (Pa/s for stress in Pa).
class StressRateChain {
 public:
  void configure(double time_constant_s, double gain, double time_step_s) {
    tau_ = time_constant_s;
    gain_ = gain;
    hp_.configure(time_constant_s, time_step_s);
  }
  void reset() { hp_.reset(); }
  double step(double stress_Pa) { return gain_ * hp_.step(stress_Pa) / tau_; }
  // Output amplitude per amplitude of dσ/dt at f (1 below the corner for G = 1).
  static double rate_gain(double f_Hz, double time_constant_s, double gain, double time_step_s) {
    return gain * HighPass::gain(f_Hz, time_constant_s, time_step_s) / (2.0 * kPi * f_Hz * time_constant_s);
  }

 private:
  HighPass hp_;
  double tau_ = 1.0, gain_ = 1.0;
};

// The skin accelerometer's signal chain: d²/dt² (plus any impulse the caller adds), then the
// band-pass f_low..f_high.
class SkinAccelerationChain {
 public:
  void configure(double low_cut_Hz, double high_cut_Hz, double time_step_s) {
    h_ = time_step_s;
    hp_.configure(time_constant_s(low_cut_Hz), time_step_s);
    lp_.configure(time_constant_s(high_cut_Hz), time_step_s);
  }
  void reset() {
    d2_.reset();
    hp_.reset();
    lp_.reset();
  }
  // compression_m: u_n now; impulse_m_s2 is added to the acceleration before the band-pass.
  double step(double compression_m, double impulse_m_s2 = 0.0) {
    return lp_.step(hp_.step(d2_.step(compression_m, h_) + impulse_m_s2));
  }
  // Output amplitude per amplitude of d²u_n/dt² of a sinusoid at f.
  static double gain(double f_Hz, double low_cut_Hz, double high_cut_Hz, double time_step_s) {
    return SecondDifference::gain_relative_to_continuous(f_Hz, time_step_s) *
           HighPass::gain(f_Hz, time_constant_s(low_cut_Hz), time_step_s) *
           LowPass::gain(f_Hz, time_constant_s(high_cut_Hz), time_step_s);
  }

 private:
  SecondDifference d2_;
  HighPass hp_;
  LowPass lp_;
  double h_ = 1e-3;
};

}  // namespace haptex::dynamic

#endif  // HAPTEX_DYNAMIC_SENSING_HPP
