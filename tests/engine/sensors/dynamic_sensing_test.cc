// The dynamic sensors' signal chains (haptex/dynamic_sensing.hpp) against analytic answers
// (SCIENCE.md §4.6–4.7): sinusoids through the discrete filters give their closed-form gains;
// the skin acceleration of a sinusoidal profile sliding at V is A (2πV/λ)²; the stress-rate
// output is linear in V below its corner.
#include <haptex/dynamic_sensing.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace {

namespace dyn = haptex::dynamic;
constexpr double kPi = dyn::kPi;
constexpr double kStep_s = 1e-3;

// Amplitude of the f-Hz component of y over ticks [from, to): a least-squares fit of
// a sin + b cos over a whole number of periods.
double amplitude_at(const std::function<double(double)>& y_of_t, double f_Hz, int from, int to) {
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (int k = from; k < to; ++k) {
    const double t = k * kStep_s, s = std::sin(2 * kPi * f_Hz * t), c = std::cos(2 * kPi * f_Hz * t);
    const double y = y_of_t(t);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

// Runs a chain over a sampled input for `ticks` ticks and returns the fitted output amplitude
// over the last `fit_ticks` (a whole number of periods).
template <class Chain, class Input>
double chain_amplitude(Chain& chain, Input&& x_of_t, double f_Hz, int ticks, int fit_ticks) {
  std::vector<double> out(static_cast<size_t>(ticks));
  for (int k = 0; k < ticks; ++k) out[static_cast<size_t>(k)] = chain.step(x_of_t(k * kStep_s));
  return amplitude_at([&](double t) { return out[static_cast<size_t>(std::lround(t / kStep_s))]; }, f_Hz,
                      ticks - fit_ticks, ticks);
}

TEST(DynamicSensing, FilterGainsAreTheirClosedForms) {
  for (double f : {1.0, 10.0, 50.0, 200.0}) {
    SCOPED_TRACE(f);
    dyn::HighPass hp;
    hp.configure(dyn::time_constant_s(5.0), kStep_s);
    auto sine = [f](double t) { return std::sin(2 * kPi * f * t); };
    EXPECT_NEAR(chain_amplitude(hp, sine, f, 4000, 2000), dyn::HighPass::gain(f, dyn::time_constant_s(5.0), kStep_s),
                1e-9);
    dyn::LowPass lp;
    lp.configure(dyn::time_constant_s(40.0), kStep_s);
    EXPECT_NEAR(chain_amplitude(lp, sine, f, 4000, 2000), dyn::LowPass::gain(f, dyn::time_constant_s(40.0), kStep_s),
                1e-9);
  }
  // far inside the pass bands both are 1, to O(h/τ) and O(ωh) (backward Euler's high-pass falls
  // to 2a/(1 + a) at Nyquist: 0.9969 here); at the corner 1/√2
  EXPECT_NEAR(dyn::HighPass::gain(100.0, dyn::time_constant_s(1.0), kStep_s), 1.0, 4e-3);
  EXPECT_NEAR(dyn::LowPass::gain(0.1, dyn::time_constant_s(100.0), kStep_s), 1.0, 1e-5);
  EXPECT_NEAR(dyn::HighPass::gain(10.0, dyn::time_constant_s(10.0), kStep_s), std::sqrt(0.5), 0.03);
  EXPECT_NEAR(dyn::LowPass::gain(10.0, dyn::time_constant_s(10.0), kStep_s), std::sqrt(0.5), 0.03);
}

TEST(DynamicSensing, SkinAccelerationOfASlidingSinusoidIsAmplitudeTimesOmegaSquared) {
  // h(x) = A sin(2πx/λ) slid past at V: u_n(t) = A sin(2π V t / λ), d²u_n/dt² = −A (2πV/λ)² sin
  const double A = 2e-6, lambda = 0.004;
  for (double V : {0.02, 0.1, 0.4}) {
    SCOPED_TRACE(V);
    const double f = V / lambda;  // 5, 25, 100 Hz
    dyn::SkinAccelerationChain chain;
    chain.configure(1.0, 400.0, kStep_s);
    auto u = [&](double t) { return 3e-6 + A * std::sin(2 * kPi * V * t / lambda); };
    const int fit = static_cast<int>(std::lround(4.0 / f / kStep_s));  // four periods
    const double measured = chain_amplitude(chain, u, f, 4000, fit);
    const double analytic = A * std::pow(2 * kPi * V / lambda, 2);
    // exactly the discrete chain's response to the analytic acceleration ...
    EXPECT_NEAR(measured / analytic, dyn::SkinAccelerationChain::gain(f, 1.0, 400.0, kStep_s), 1e-6);
    // ... which is the analytic value within the band-pass and sampling losses (< 6 % here)
    EXPECT_NEAR(measured / analytic, 1.0, 0.06);
  }
  // a constant or linearly growing compression gives nothing
  dyn::SkinAccelerationChain chain;
  chain.configure(1.0, 400.0, kStep_s);
  double last = 1.0;
  for (int k = 0; k < 3000; ++k) last = chain.step(1e-6 + 1e-5 * k * kStep_s);
  EXPECT_NEAR(last, 0.0, 1e-9);
}

TEST(DynamicSensing, StressRateIsLinearInSlidingSpeedBelowItsCorner) {
  // σ(t) = S sin(2π V t / λ): dσ/dt has amplitude S 2πV/λ; the output should too
  const double S = 2e4, lambda = 0.004, tau = 0.005;  // corner 32 Hz
  double amplitude[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    const double V = 0.004 * (i + 1);  // 1 and 2 Hz
    const double f = V / lambda;
    dyn::StressRateChain chain;
    chain.configure(tau, 1.0, kStep_s);
    auto sigma = [&](double t) { return 5e4 + S * std::sin(2 * kPi * f * t); };
    amplitude[i] = chain_amplitude(chain, sigma, f, 4000, 2000);
    EXPECT_NEAR(amplitude[i] / (S * 2 * kPi * f), dyn::StressRateChain::rate_gain(f, tau, 1.0, kStep_s), 1e-7);
    EXPECT_NEAR(amplitude[i] / (S * 2 * kPi * f), 1.0, 0.01);
  }
  EXPECT_NEAR(amplitude[1] / amplitude[0], 2.0, 0.01);
  // a step of stress: the output jumps by G·Δσ/τ scaled by a = τ/(τ + h), then decays as a^k
  dyn::StressRateChain chain;
  chain.configure(tau, 2.0, kStep_s);
  chain.step(0.0);
  const double a = tau / (tau + kStep_s);
  double y = chain.step(1000.0);
  EXPECT_NEAR(y, 2.0 * a * 1000.0 / tau, 1e-9);
  for (int k = 1; k < 20; ++k) {
    const double next = chain.step(1000.0);
    EXPECT_NEAR(next, y * a, 1e-9);
    y = next;
  }
}

}  // namespace
