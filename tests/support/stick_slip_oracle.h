// Closed forms of spring-driven stick-slip (SCIENCE.md §5.1), for the tests that hold the
// friction model, the detectors and the explorations to them.
//
// SpringDrivenStickSlip: a slider of mass m behind a spring k whose far end moves at V, with
// ξ0 = (μs − μk) N and ω = sqrt(k/m): the exact limit cycle breaks away at μs N, sticks again at
// (2μk − μs) N (a drop of 2ξ0), sticks for 2ξ0/(kV) and slips for (π + 2 atan(kV/(ω ξ0)))/ω, and
// during the slip the spring force swings through μk N ± sqrt(ξ0² + (kV/ω)²).
//
// DampedDrive: the same with a dashpot c beside the spring. Relative to steady sliding (drive force μk N), a slip is the free oscillation
// m y'' + c y' + k y = 0. It starts from rest when the drive force k·stretch + c V reaches μs N,
// so y(0) = −(ξ0 − c V)/k with ξ0 = (μs − μk) N, and y'(0) = −V; the slider sticks again if its
// velocity V + y' returns to zero, i.e. y' to −V. With a = ζω, ω = sqrt(k/m) and
// ω_d = ω sqrt(1 − ζ²): y'(t) = e^{−a t} [y'(0) cos ω_d t − (a y'(0) + ω² y(0)) / ω_d sin ω_d t].
#ifndef HAPTEX_TESTS_SUPPORT_STICK_SLIP_ORACLE_H
#define HAPTEX_TESTS_SUPPORT_STICK_SLIP_ORACLE_H

#include <cmath>

namespace haptex::test {

inline constexpr double kOraclePi = 3.14159265358979323846;

struct SpringDrivenStickSlip {
  double m_kg, k_N_m, V_m_s;
  double mu_difference;  // μs − μk
  double N = 0.3;        // normal force (N)
  double mu_s = 1.0;
  double omega_rad_s() const { return std::sqrt(k_N_m / m_kg); }
  double xi0_N() const { return mu_difference * N; }
  double t_stick_s() const { return 2.0 * xi0_N() / (k_N_m * V_m_s); }
  double t_slip_s() const {
    return (kOraclePi + 2.0 * std::atan(k_N_m * V_m_s / (omega_rad_s() * xi0_N()))) / omega_rad_s();
  }
  double period_s() const { return t_stick_s() + t_slip_s(); }
  double f_max_N() const { return mu_s * N; }
  double f_min_N() const { return (2.0 * (mu_s - mu_difference) - mu_s) * N; }
  // slip amplitude of the spring force about μk N
  double swing_N() const { return std::hypot(xi0_N(), k_N_m * V_m_s / omega_rad_s()); }
};

// A saw-tooth with the limit cycle's peak, trough, stick and slip times: a linear rise while
// sticking, a half-cosine fall while slipping (the tangential force a sensor would see).
inline double sawtooth_N(const SpringDrivenStickSlip& o, double t_s) {
  const double T = o.period_s(), ts = o.t_stick_s();
  const double phase = std::fmod(t_s, T);
  if (phase < ts) return o.f_min_N() + (o.f_max_N() - o.f_min_N()) * phase / ts;
  const double x = (phase - ts) / o.t_slip_s();
  return o.f_min_N() + (o.f_max_N() - o.f_min_N()) * 0.5 * (1.0 + std::cos(kOraclePi * x));
}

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
    const double t_end = 2.0 * 2.0 * kOraclePi / wd;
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

#endif  // HAPTEX_TESTS_SUPPORT_STICK_SLIP_ORACLE_H
