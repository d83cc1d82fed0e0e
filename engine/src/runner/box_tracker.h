// Pose of a rectangular object model (the planner's `object_model: {shape: box}`) from the points
// where the hand touches it and the contact normals there. A circle's orientation cannot be seen
// from contacts, a rectangle's can: a flat pad or the palm lying flush on a face touches it at two
// or more points, and points on two faces fix where the corners are. Each tick the tracker moves
// the previous pose by a few Gauss-Newton steps to the pose that best satisfies, for every
// contact, (1) the point lies on the rectangle's boundary (its signed distance is 0) and (2) the
// contact's tangent line supports the rectangle (the rectangle's extent along the outward contact
// normal ends at the point). (2) is what a corner contact says — the palm under a square standing
// on a corner touches its lowest point — and (1) alone cannot tell a corner from a point on the
// face beside it (seen: a square standing on its corner fitted 4.7 mm too low along a face).
// Residuals are Huber-weighted so that a contact with something else does not drag the pose, and a
// weak prior on the previous pose holds the directions the contacts leave free (one face touched:
// sliding along it).
// An ellipse model (`shape: ellipse`, semi-axes half_extents_m) is tracked from the same data
// with one residual per contact: the contact point minus the ellipse's point whose outward normal
// is the contact's, both components. Along the normal that is the support condition; along the
// tangent it is where on the ellipse the contact lies, which a turn moves to first order
// ((a^2 - b^2) / a per radian at the ends of the long axis) while the support changes only to
// second order there: contacts at the ends of the axes, as in a pinch on the palm, show the
// orientation only through it.
// No allocation after construction; deterministic.
#pragma once

#include "core/scene.h"

#include <array>

namespace haptex {

enum class TrackedShape { rectangle, ellipse };

struct BoxTrackerConfig {
  Vec2 half_extents_m{0.02, 0.02};     // the model rectangle's half size (ellipse: semi-axes)
  TrackedShape shape = TrackedShape::rectangle;
  int iterations = 5;                  // Gauss-Newton steps per update
  double huber_m = 1e-3;               // points farther off the boundary weigh as |d| (not d^2)
  double prior_position_weight = 0.05;  // residual per metre of centre change (points: 1 per m)
  double prior_angle_weight_m = 1e-3;   // residual per radian of orientation change, in metres
};

class BoxTracker {
 public:
  static constexpr int kMaxPoints = 32;

  explicit BoxTracker(const BoxTrackerConfig& config) : config_(config) {}

  // Starts (or restarts) from a pose: centre in W, orientation of the model's x axis in W.
  void reset(Vec2 centre_W_m, double theta_W_rad);

  // The points (in W, on the object's surface) touched this tick and the object's outward unit
  // normals there (from the contacts); n <= kMaxPoints used. Returns false (pose unchanged)
  // without points.
  bool update(const Vec2* points_W_m, const Vec2* normals_out_W, int n);

  Vec2 centre_W_m() const { return centre_; }
  double theta_W_rad() const { return theta_; }
  // RMS distance of the last update's points from the rectangle, m (0 without points)
  double rms_residual_m() const { return rms_m_; }

  // Signed distance from the rectangle (centre c, orientation theta, half extents h) to p: < 0
  // inside. gradient_W (optional): its gradient with respect to p, in W.
  static double signed_distance_m(Vec2 p_W, Vec2 c_W, double theta_rad, Vec2 h, Vec2* gradient_W = nullptr);

  // The lowest corner in W of the rectangle at the given pose: of the corners within 1 mm of the
  // lowest height, the one furthest toward `side` (+1: +x, -1: -x). An ellipse's lowest point.
  static Vec2 lowest_corner_W(Vec2 c_W, double theta_rad, Vec2 h, double side,
                              TrackedShape shape = TrackedShape::rectangle);
  // Height of the rectangle's centre above its lowest point (its support in -y) at orientation theta.
  static double support_height_m(double theta_rad, Vec2 h, TrackedShape shape = TrackedShape::rectangle);
  // Extent of the rectangle (orientation theta, half extents h) from its centre along the unit
  // direction n (its support function), and the derivative of that extent with respect to theta.
  static double support_m(Vec2 n, double theta_rad, Vec2 h, double* d_dtheta = nullptr);
  // How far a rectangle at orientation theta is turned from lying on a face, in (-pi/4, pi/4].
  static double tilt_from_face_rad(double theta_rad);

  // The point of the ellipse (centre c, orientation theta, semi-axes h) whose outward normal is n.
  static Vec2 ellipse_point_with_normal_W(Vec2 n_W, Vec2 c_W, double theta_rad, Vec2 h);

 private:
  bool update_ellipse(const Vec2* points_W_m, const Vec2* normals_out_W, int n);
  BoxTrackerConfig config_;
  Vec2 centre_{};
  double theta_ = 0.0;
  double rms_m_ = 0.0;
};

}  // namespace haptex
