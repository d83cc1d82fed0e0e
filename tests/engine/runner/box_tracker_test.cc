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

}  // namespace
}  // namespace haptex
