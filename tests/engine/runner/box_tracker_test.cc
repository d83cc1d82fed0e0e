// BoxTracker: the rectangle's signed distance and support, and its pose from contact points and
// normals, against known poses (points placed on the faces of a rectangle at a given pose).
#include "runner/box_tracker.h"

#include <haptex/exploration_plan.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace haptex {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec2 kHalf{0.02, 0.015};

// A point on the rectangle (centre c, orientation theta) given in its own frame, and the
// outward normal there, both in W.
struct Touch {
  Vec2 p, n;
};
Touch on_box(Vec2 c, double theta, Vec2 q, Vec2 n_local) {
  const double cs = std::cos(theta), sn = std::sin(theta);
  return {{c.x + cs * q.x - sn * q.y, c.y + sn * q.x + cs * q.y}, {cs * n_local.x - sn * n_local.y, sn * n_local.x + cs * n_local.y}};
}

void track(BoxTracker& t, const std::vector<Touch>& touches, int updates) {
  std::vector<Vec2> p, n;
  for (const Touch& c : touches) {
    p.push_back(c.p);
    n.push_back(c.n);
  }
  for (int i = 0; i < updates; ++i) t.update(p.data(), n.data(), static_cast<int>(p.size()));
}

TEST(BoxTracker, SignedDistanceAndItsGradient) {
  const Vec2 c{0.01, -0.02};
  const double th = 0.3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  for (int k = 0; k < 500; ++k) {
    const Vec2 p{c.x + u(rng), c.y + u(rng)};
    Vec2 g{};
    const double d = BoxTracker::signed_distance_m(p, c, th, kHalf, &g);
    // against central differences (away from the medial lines, where it has a kink)
    const double e = 1e-7;
    const double gx = (BoxTracker::signed_distance_m({p.x + e, p.y}, c, th, kHalf) -
                       BoxTracker::signed_distance_m({p.x - e, p.y}, c, th, kHalf)) / (2 * e);
    const double gy = (BoxTracker::signed_distance_m({p.x, p.y + e}, c, th, kHalf) -
                       BoxTracker::signed_distance_m({p.x, p.y - e}, c, th, kHalf)) / (2 * e);
    if (std::hypot(gx, gy) < 0.999) continue;  // on a kink
    EXPECT_NEAR(g.x, gx, 1e-6);
    EXPECT_NEAR(g.y, gy, 1e-6);
    (void)d;
  }
  // exact values: the centre is inside by the smaller half extent; a face point is on it; a point
  // 3 mm beyond a corner along its diagonal is 3 mm away
  EXPECT_NEAR(BoxTracker::signed_distance_m(c, c, th, kHalf), -0.015, 1e-15);
  EXPECT_NEAR(BoxTracker::signed_distance_m(on_box(c, th, {0.02, 0.004}, {1, 0}).p, c, th, kHalf), 0.0, 1e-15);
  const double diag = std::hypot(kHalf.x, kHalf.y);
  const Touch corner = on_box(c, th, {kHalf.x * (1 + 0.003 / diag), kHalf.y * (1 + 0.003 / diag)}, {1, 0});
  EXPECT_NEAR(BoxTracker::signed_distance_m(corner.p, c, th, kHalf), 0.003, 1e-12);
}

TEST(BoxTracker, SupportHeightCornerAndBoundary) {
  // lying on a face the centre is half its height up; on a corner at 45 deg (a square) half its
  // diagonal
  EXPECT_NEAR(BoxTracker::support_height_m(0.0, kHalf), kHalf.y, 1e-15);
  EXPECT_NEAR(BoxTracker::support_height_m(kPi / 2, kHalf), kHalf.x, 1e-15);
  EXPECT_NEAR(BoxTracker::support_height_m(kPi / 4, {0.02, 0.02}), 0.02 * std::sqrt(2.0), 1e-15);
  // the support function along -y is that height, and its derivative that of the formula
  double d_dtheta = 0;
  const double th = 0.4;
  EXPECT_NEAR(BoxTracker::support_m({0, -1}, th, kHalf, &d_dtheta), BoxTracker::support_height_m(th, kHalf), 1e-15);
  const double e = 1e-7;
  EXPECT_NEAR(d_dtheta, (BoxTracker::support_height_m(th + e, kHalf) - BoxTracker::support_height_m(th - e, kHalf)) / (2 * e),
              1e-7);
  // turned clockwise by 10 deg a square stands on its bottom-right corner; lying flat, the
  // corner toward `side` of the two at the bottom
  const Vec2 c{0.0, 0.02};
  const Vec2 p = BoxTracker::lowest_corner_W(c, -10 * kPi / 180, {0.02, 0.02}, -1.0);
  const double a = -10 * kPi / 180;
  EXPECT_NEAR(p.x, c.x + std::cos(a) * 0.02 - std::sin(a) * -0.02, 1e-15);
  EXPECT_NEAR(p.y, c.y + std::sin(a) * 0.02 + std::cos(a) * -0.02, 1e-15);
  EXPECT_NEAR(BoxTracker::lowest_corner_W(c, 0.0, {0.02, 0.02}, 1.0).x, 0.02, 1e-15);
  EXPECT_NEAR(BoxTracker::lowest_corner_W(c, 0.0, {0.02, 0.02}, -1.0).x, -0.02, 1e-15);
  // the planner's box surface (exploration_plan.hpp, what the runner's moving target uses too): the
  // ray at 30 deg leaves a 40 x 30 mm box through its right face, at 60 deg through its top; turned
  // by 90 deg about (1, 2) cm, the right face's point is above the centre, its normal +y
  haptex_object_estimate box{};
  box.box_half_extents_m = {kHalf.x, kHalf.y};
  const auto r = haptex::exploration::model_surface_at(box, kPi / 6);
  EXPECT_NEAR(r.p_W.x, 0.02, 1e-15);
  EXPECT_NEAR(r.p_W.y, 0.02 * std::tan(kPi / 6), 1e-15);
  EXPECT_EQ(r.n_W.x, 1.0);
  const auto t = haptex::exploration::model_surface_at(box, kPi / 3);
  EXPECT_NEAR(t.p_W.y, 0.015, 1e-15);
  EXPECT_EQ(t.n_W.y, 1.0);
  box.X_WO = {0.01, 0.02, kPi / 2};
  const auto q = haptex::exploration::model_surface_at(box, 0.0);
  EXPECT_NEAR(q.p_W.x, 0.01, 1e-15);
  EXPECT_NEAR(q.p_W.y, 0.04, 1e-15);
  EXPECT_NEAR(q.n_W.y, 1.0, 1e-15);
  EXPECT_NEAR(BoxTracker::tilt_from_face_rad(kPi / 2 + 0.1), 0.1, 1e-12);
}

// Points on three faces fix the pose, orientation included: from 2 mm and 5 deg off the tracker
// converges to the true pose.
TEST(BoxTracker, ContactsOnThreeFacesGiveThePose) {
  const Vec2 c{0.003, 0.021};
  const double th = -0.2;
  const std::vector<Touch> touches = {on_box(c, th, {-0.02, 0.006}, {-1, 0}), on_box(c, th, {-0.02, -0.008}, {-1, 0}),
                                      on_box(c, th, {0.02, 0.002}, {1, 0}), on_box(c, th, {0.005, -0.015}, {0, -1})};
  BoxTracker t(BoxTrackerConfig{kHalf});
  t.reset({c.x + 0.002, c.y - 0.001}, th + 5 * kPi / 180);
  track(t, touches, 10);
  EXPECT_NEAR(t.centre_W_m().x, c.x, 1e-9);
  EXPECT_NEAR(t.centre_W_m().y, c.y, 1e-9);
  EXPECT_NEAR(t.theta_W_rad(), th, 1e-9);
  EXPECT_LT(t.rms_residual_m(), 1e-9);
}

// A square standing on its corner, touched at that corner by the palm (normal straight down) and
// on its two faces parallel to the edge that runs up from that corner (as on the paper square: the
// pads on the left and right faces). The points alone also fit the square slid down along those
// faces — the corner then lies on the right face above the new corner, seen in a run as a pose
// 4.7 mm too low: only the palm's normal, which makes the corner the lowest point, decides.
TEST(BoxTracker, APalmUnderACornerIsTheLowestPoint) {
  const Vec2 h{0.02, 0.02};
  const double th = -0.45;
  const Vec2 c{0.0057, 0.0244};
  const Vec2 corner = BoxTracker::lowest_corner_W(c, th, h, 1.0);
  const std::vector<Touch> touches = {{corner, {0.0, -1.0}}, on_box(c, th, {0.02, 0.012}, {1, 0}),
                                      on_box(c, th, {0.02, 0.002}, {1, 0}), on_box(c, th, {-0.02, 0.004}, {-1, 0})};
  BoxTracker t(BoxTrackerConfig{h});
  // start where the points fit as well: 4.7 mm lower along the faces
  const Vec2 along{-std::sin(th), std::cos(th)};
  t.reset({c.x - 0.0047 * along.x, c.y - 0.0047 * along.y}, th);
  track(t, touches, 20);
  EXPECT_NEAR(t.centre_W_m().x, c.x, 1e-6);
  EXPECT_NEAR(t.centre_W_m().y, c.y, 1e-6);
  EXPECT_NEAR(t.theta_W_rad(), th, 1e-6);
}

// One face touched (a flat pad at two points): the orientation and the distance to that face are
// fixed, the slide along it is not; the prior keeps it where it was.
TEST(BoxTracker, TheFreeDirectionStaysWhereItWas) {
  const Vec2 c{0.0, 0.02};
  const double th = 0.1;
  const std::vector<Touch> touches = {on_box(c, th, {-0.02, 0.01}, {-1, 0}), on_box(c, th, {-0.02, -0.01}, {-1, 0})};
  BoxTracker t(BoxTrackerConfig{kHalf});
  const Vec2 along{-std::sin(th), std::cos(th)};
  const Vec2 start{c.x + 0.003 * along.x + 0.001 * std::cos(th), c.y + 0.003 * along.y + 0.001 * std::sin(th)};
  t.reset(start, th + 0.05);
  track(t, touches, 30);
  EXPECT_NEAR(t.theta_W_rad(), th, 1e-6);
  const Vec2 e{t.centre_W_m().x - c.x, t.centre_W_m().y - c.y};
  EXPECT_NEAR(e.x * std::cos(th) + e.y * std::sin(th), 0.0, 1e-6);       // across the face: fixed
  EXPECT_NEAR(e.x * along.x + e.y * along.y, 0.003, 2e-4);                // along it: where it was
}

// A contact with something that is not the box (3 mm off its boundary) weighs by |d|, not d^2:
// with four good contacts it moves the pose by a fraction of a millimetre.
TEST(BoxTracker, AnOutlierDoesNotDragThePose) {
  const Vec2 c{0.0, 0.02};
  const double th = 0.0;
  std::vector<Touch> touches = {on_box(c, th, {-0.02, 0.006}, {-1, 0}), on_box(c, th, {-0.02, -0.008}, {-1, 0}),
                                on_box(c, th, {0.02, 0.002}, {1, 0}), on_box(c, th, {0.005, -0.015}, {0, -1}),
                                on_box(c, th, {-0.01, -0.015}, {0, -1})};
  touches.push_back({{0.023, 0.025}, {1, 0}});  // 3 mm outside the right face
  BoxTracker t(BoxTrackerConfig{kHalf});
  t.reset(c, th);
  track(t, touches, 20);
  EXPECT_LT(std::hypot(t.centre_W_m().x - c.x, t.centre_W_m().y - c.y), 6e-4);
  EXPECT_LT(std::abs(t.theta_W_rad() - th), 0.02);
  Vec2 none{};
  EXPECT_FALSE(t.update(&none, &none, 0));
}

// ---- ellipse model -------------------------------------------------------------------------------

const Vec2 kAxes{0.044, 0.025};  // the mustard bottle's section, about

// The point of the ellipse at parameter t (x = a cos t, y = b sin t in its frame) and its outward
// normal (b cos t, a sin t) / |.|, in W.
Touch on_ellipse(Vec2 c, double theta, double t) {
  const Vec2 q{kAxes.x * std::cos(t), kAxes.y * std::sin(t)};
  const double nx = kAxes.y * std::cos(t), ny = kAxes.x * std::sin(t), len = std::hypot(nx, ny);
  return on_box(c, theta, q, {nx / len, ny / len});
}

// (x/a)^2 + (y/b)^2 - 1 of a point in W, for the ellipse at (c, theta): 0 on its boundary.
double ellipse_residual(Vec2 p, Vec2 c, double theta) {
  const double dx = p.x - c.x, dy = p.y - c.y, cs = std::cos(theta), sn = std::sin(theta);
  const double qx = cs * dx + sn * dy, qy = -sn * dx + cs * dy;
  return qx * qx / (kAxes.x * kAxes.x) + qy * qy / (kAxes.y * kAxes.y) - 1.0;
}

// Support height, lowest point and the point with a given normal, against the parametric ellipse.
TEST(EllipseModel, SupportLowestPointAndThePointWithANormal) {
  const auto E = TrackedShape::ellipse;
  EXPECT_NEAR(BoxTracker::support_height_m(0.0, kAxes, E), kAxes.y, 1e-15);
  EXPECT_NEAR(BoxTracker::support_height_m(kPi / 2, kAxes, E), kAxes.x, 1e-15);
  const Vec2 c{0.002, 0.03};
  for (double th : {-0.4, -0.1, 0.0, 0.25, 1.2}) {
    for (double t = 0.0; t < 2 * kPi; t += 0.37) {
      const Touch k = on_ellipse(c, th, t);
      const Vec2 q = BoxTracker::ellipse_point_with_normal_W(k.n, c, th, kAxes);
      EXPECT_NEAR(q.x, k.p.x, 1e-12) << th << " " << t;
      EXPECT_NEAR(q.y, k.p.y, 1e-12) << th << " " << t;
    }
    // the lowest point is the parametric ellipse's lowest (sampled finely), support_height below
    // the centre
    const Vec2 low = BoxTracker::lowest_corner_W(c, th, kAxes, 1.0, E);
    Touch lowest = on_ellipse(c, th, 0.0);
    for (int k = 1; k < 200000; ++k) {
      const Touch p = on_ellipse(c, th, 2 * kPi * k / 200000);
      if (p.p.y < lowest.p.y) lowest = p;
    }
    // the sampling's step there is < 1.4 um along x, and its lowest sample lies at most
    // a (step)^2 / 2 ~ 2e-11 m above the true lowest point, never below it
    EXPECT_NEAR(low.x, lowest.p.x, 2e-6);
    EXPECT_LE(low.y, lowest.p.y + 1e-15);
    EXPECT_GT(low.y, lowest.p.y - 1e-10);
    EXPECT_NEAR(c.y - low.y, BoxTracker::support_height_m(th, kAxes, E), 1e-12);
    EXPECT_NEAR(ellipse_residual(low, c, th), 0.0, 1e-12);
  }
}

// A pinch at the ends of the long axis and the palm under it, as on the palm in phase 1: the
// supports there change with the turn only to second order, where on the ellipse the contacts
// lie to first order. From 3 mm and 8 deg off the tracker converges to the true pose.
TEST(EllipseModel, APinchOnThePalmGivesThePose) {
  const Vec2 c{0.004, 0.0262};
  const double th = -0.21;
  // the ends of the long axis, a little off them (where the pads touch as it turns), and the palm
  // under the lowest point
  const Vec2 low = BoxTracker::lowest_corner_W(c, th, kAxes, 1.0, TrackedShape::ellipse);
  const std::vector<Touch> touches = {on_ellipse(c, th, kPi + 0.15), on_ellipse(c, th, -0.1), {low, {0.0, -1.0}}};
  BoxTracker t(BoxTrackerConfig{kAxes, TrackedShape::ellipse});
  t.reset({c.x + 0.003, c.y - 0.002}, th + 8 * kPi / 180);
  track(t, touches, 20);
  EXPECT_NEAR(t.centre_W_m().x, c.x, 1e-9);
  EXPECT_NEAR(t.centre_W_m().y, c.y, 1e-9);
  EXPECT_NEAR(t.theta_W_rad(), th, 1e-9);
  EXPECT_LT(t.rms_residual_m(), 1e-9);
}

// The planner's surface point on an ellipse model: on the boundary, with the boundary's normal,
// at the ends of the axes exactly.
TEST(EllipseModel, ThePlannersSurfacePointIsOnTheEllipse) {
  haptex_object_estimate o{};
  o.X_WO = {0.001, 0.03, 0.4};
  o.box_half_extents_m = {kAxes.x, kAxes.y};
  o.model_shape = HAPTEX_MODEL_ELLIPSE;
  ASSERT_TRUE(haptex::exploration::is_ellipse(o));
  ASSERT_FALSE(haptex::exploration::is_box(o));
  const Vec2 c{o.X_WO.x_m, o.X_WO.y_m};
  for (double a = -3.0; a < 3.2; a += 0.3) {
    const haptex::exploration::ModelSurfacePoint s = haptex::exploration::model_surface_at(o, a);
    const Vec2 p{s.p_W.x, s.p_W.y};
    EXPECT_NEAR(ellipse_residual(p, c, o.X_WO.theta_rad), 0.0, 1e-12);
    // on the ray at angle a from the centre, in the model's frame
    EXPECT_NEAR(std::remainder(std::atan2(p.y - c.y, p.x - c.x) - o.X_WO.theta_rad - a, 2 * kPi), 0.0, 1e-12);
    const Vec2 q = BoxTracker::ellipse_point_with_normal_W({s.n_W.x, s.n_W.y}, c, o.X_WO.theta_rad, kAxes);
    EXPECT_NEAR(q.x, p.x, 1e-12);
    EXPECT_NEAR(q.y, p.y, 1e-12);
  }
  const haptex::exploration::ModelSurfacePoint end = haptex::exploration::model_surface_at(o, 0.0);
  EXPECT_NEAR(end.p_W.x, c.x + kAxes.x * std::cos(0.4), 1e-15);
  EXPECT_NEAR(end.n_W.y, std::sin(0.4), 1e-15);
}

}  // namespace
}  // namespace haptex
