// Analytic benchmark plants for the grasp tests (SCIENCE §3.5): contacts on a disc and on a square,
// and rigid motions of whole grasps.
#pragma once

#include "grasp/grasp_stability.h"

#include <cmath>
#include <vector>

namespace haptex::testing {

// A contact on a disc of radius r_m centred at c_W_m, at polar angle angle_rad (from +x, CCW).
// The inward normal points to the centre.
inline GraspContact disc_contact(Vec2 c_W_m, double r_m, double angle_rad, double mu) {
  const Vec2 u{std::cos(angle_rad), std::sin(angle_rad)};
  return GraspContact{Vec2{c_W_m.x + r_m * u.x, c_W_m.y + r_m * u.y}, Vec2{-u.x, -u.y}, mu};
}

// Two contacts on a disc separated by the central angle delta_rad, symmetric about +y.
inline std::vector<GraspContact> disc_pair(double delta_rad, double mu, double r_m = 0.023) {
  const double a = kPi / 2.0;
  return {disc_contact({0.0, 0.0}, r_m, a + delta_rad / 2.0, mu),
          disc_contact({0.0, 0.0}, r_m, a - delta_rad / 2.0, mu)};
}

// Square of side L centred at the origin. Contacts on the left face (x = −L/2) at height y_left
// and on the right face (x = +L/2) at height y_right; inward normals ±x.
inline std::vector<GraspContact> square_opposite(double side_m, double y_left_m, double y_right_m,
                                                 double mu) {
  return {GraspContact{{-side_m / 2.0, y_left_m}, {1.0, 0.0}, mu},
          GraspContact{{side_m / 2.0, y_right_m}, {-1.0, 0.0}, mu}};
}

// Square of side L: a contact on the left face at height y_left and one on the bottom face at
// abscissa x_bottom.
inline std::vector<GraspContact> square_adjacent(double side_m, double y_left_m, double x_bottom_m,
                                                 double mu) {
  return {GraspContact{{-side_m / 2.0, y_left_m}, {1.0, 0.0}, mu},
          GraspContact{{x_bottom_m, -side_m / 2.0}, {0.0, 1.0}, mu}};
}

// X · p for the planar rigid motion X = (rotation angle_rad about the origin, then translation).
inline Vec2 move_point(Vec2 p, double angle_rad, Vec2 translation) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return Vec2{c * p.x - s * p.y + translation.x, s * p.x + c * p.y + translation.y};
}

inline Vec2 rotate(Vec2 v, double angle_rad) { return move_point(v, angle_rad, {0.0, 0.0}); }

inline std::vector<GraspContact> move_grasp(const std::vector<GraspContact>& contacts,
                                            double angle_rad, Vec2 translation) {
  std::vector<GraspContact> out;
  for (const GraspContact& c : contacts) {
    out.push_back(GraspContact{move_point(c.p_WC_m, angle_rad, translation),
                               rotate(c.n_C_W, angle_rad), c.mu});
  }
  return out;
}

}  // namespace haptex::testing
