// A finger state for the kinematics tests: the paper-like left finger (lengths 45/35/25 mm,
// base pointing up), with COMs at mid-link and a 4 mm pad.
#pragma once

#include <haptex/plugin_abi.h>

#include <cmath>

namespace haptex::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

inline haptex_finger_state make_finger(double base_x_m = -0.05, double base_y_m = 0.0,
                                       double base_theta_rad = 90.0 * kDeg) {
  haptex_finger_state f{};
  f.X_WB = {base_x_m, base_y_m, base_theta_rad};
  const double lengths[3] = {0.045, 0.035, 0.025};
  const double masses[3] = {0.015, 0.010, 0.008};
  const double q_min[3] = {-15.0, -140.0, -100.0};
  const double q_max[3] = {95.0, -30.0, 10.0};
  for (int i = 0; i < 3; ++i) {
    f.link_length_m[i] = lengths[i];
    f.link_mass_kg[i] = masses[i];
    f.link_com_m[i] = 0.5 * lengths[i];
    f.q_min_rad[i] = q_min[i] * kDeg;
    f.q_max_rad[i] = q_max[i] * kDeg;
    f.q_rad[i] = 0.5 * (f.q_min_rad[i] + f.q_max_rad[i]);
  }
  f.tip_shape = HAPTEX_TIP_FLAT;
  f.tip_radius_m = 0.0;
  f.tip_offset_m = 0.004;
  f.tip_half_width_m = 0.01;
  return f;
}

}  // namespace haptex::test
