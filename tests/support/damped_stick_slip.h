// The closed form of a slip behind a damped drive (a spring k and a dashpot c in parallel, both
// pulled at speed V), for the tests that hold stick-slip to it: the world's friction model
// (tests/engine/world/stick_slip_friction_test.cc) and a fingertip sliding in an exploration
// (tests/integration/exploration_test.cc).
//
// Relative to steady sliding (drive force μk N), a slip is the free oscillation
// m y'' + c y' + k y = 0. It starts from rest when the drive force k·stretch + c V reaches μs N,
// so y(0) = −(ξ0 − c V)/k with ξ0 = (μs − μk) N, and y'(0) = −V; the slider sticks again if its
// velocity V + y' returns to zero, i.e. y' to −V. With a = ζω, ω = sqrt(k/m) and
// ω_d = ω sqrt(1 − ζ²): y'(t) = e^{−a t} [y'(0) cos ω_d t − (a y'(0) + ω² y(0)) / ω_d sin ω_d t].
#ifndef HAPTEX_TESTS_SUPPORT_DAMPED_STICK_SLIP_H
#define HAPTEX_TESTS_SUPPORT_DAMPED_STICK_SLIP_H

#include <cmath>

namespace haptex::test {

struct DampedDrive {
  double normal_N;        // N
  double k_N_m;           // drive stiffness
  double zeta;            // damping ratio c / (2 sqrt(k m))
  double mass_kg;         // slider mass
  double mu_difference;   // μs − μk

  double omega_rad_s() const { return std::sqrt(k_N_m / mass_kg); }
  double c_N_s_m() const { return 2.0 * zeta * std::sqrt(k_N_m * mass_kg); }
  double xi0_N() const { return mu_difference * normal_N; }

  // Whether the slider, broken away at drive speed V (m/s), sticks again within two damped
  // periods (its velocity's first trough after the start lies within one).
  bool resticks(double V_m_s) const {
    const double w = omega_rad_s(), a = zeta * w, wd = w * std::sqrt(1.0 - zeta * zeta);
    const double y0 = -(xi0_N() - c_N_s_m() * V_m_s) / k_N_m, v0 = -V_m_s;
    const double B = (a * v0 + w * w * y0) / wd;
    const double t_end = 2.0 * 2.0 * 3.14159265358979323846 / wd;
    constexpr int kSamples = 20000;
    for (int i = 1; i <= kSamples; ++i) {
      const double t = t_end * i / kSamples;
      if (std::exp(-a * t) * (v0 * std::cos(wd * t) - B * std::sin(wd * t)) <= -V_m_s) return true;
    }
    return false;
  }

  // The critical drive speed (m/s): the slider sticks and slips below it and slides on above it
  // (bisection between 1 µm/s and 1 m/s).
  double critical_speed_m_s() const {
    double lo = 1e-6, hi = 1.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = std::sqrt(lo * hi);
      (resticks(mid) ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  }
};

}  // namespace haptex::test

#endif  // HAPTEX_TESTS_SUPPORT_DAMPED_STICK_SLIP_H
