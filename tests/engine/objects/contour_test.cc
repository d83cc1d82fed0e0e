// True contour: analytic benchmarks (circle, rectangle, ball with a rectangular ridge) and the
// turning-number invariant ∮ κ ds = 2π (corners counted) for every shape.
//
// Ridge on a ball, derivation of the oracles. Ridge frame: u along the ridge axis (angle α),
// t across it. The ridge's sides are the lines t = ±w/2, u >= 0; they meet the circle of radius R
// at the roots (sqrt(R² − w²/4), ±w/2), i.e. at polar angles α ∓ β with β = asin(w / 2R). Going
// counter-clockwise, at the cw root the circle's tangent is (sin β, cos β) in (u, t) and the path
// turns onto the side, direction (1, 0): the turn is −(π/2 − β) = −acos(w / 2R) (concave). At the
// two top corners (R + h, ±w/2) it turns +π/2 (convex), at distance sqrt((R + h)² + w²/4) from the
// centre. Perimeter = 2πR − 2βR (arc replaced) + 2 (R + h − sqrt(R² − w²/4)) (sides) + w (top).
// The corners' total turn is 2β − π + π = 2β, exactly what the missing arc 2β would have turned.
#include "objects/objects.h"

#include "core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <string>

namespace haptex {
namespace {

constexpr double kR = 0.023;
constexpr double kH = 0.003;
constexpr double kW = 0.004;

ObjectConfig sphere(double r) {
  ObjectConfig o;
  o.shape = ObjectShape::sphere;
  o.radius_m = r;
  return o;
}

ObjectConfig ridge_ball(double angle_deg) {
  ObjectConfig o = sphere(kR);
  SurfaceFeatureConfig f;
  f.kind = FeatureKind::ridge;
  f.angle_deg = angle_deg;
  f.height_m = kH;
  f.width_m = kW;
  o.features.push_back(f);
  return o;
}

ObjectConfig box(double sx, double sy) {
  ObjectConfig o;
  o.shape = ObjectShape::box;
  o.size_m = {sx, sy};
  o.depth_m = 0.03;
  return o;
}

PrimitiveConfig box_part(double cx, double cy, double hx, double hy, double theta = 0.0) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::box;
  p.half_extents_m = {hx, hy};
  p.half_depth_m = 0.01;
  p.X_OP = {cx, cy, theta};
  return p;
}

PrimitiveConfig sphere_part(double cx, double cy, double r) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::sphere;
  p.radius_m = r;
  p.X_OP = {cx, cy, 0.0};
  return p;
}

ObjectConfig compound(std::vector<PrimitiveConfig> parts) {
  ObjectConfig o;
  o.shape = ObjectShape::compound;
  o.parts = std::move(parts);
  return o;
}

double sampled_turning(const TrueContour& c) {
  return std::accumulate(c.curvature_1_m.begin(), c.curvature_1_m.end(), 0.0) * c.sample_spacing_m;
}

double exact_turning(const TrueContour& c) {
  double sum = 0.0;
  for (const ContourPiece& p : c.pieces) sum += p.curvature_1_m * p.length_m;
  for (const TrueFeature& f : c.features) sum += f.turning_angle_rad;
  return sum;
}

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Structural invariants every contour must satisfy.
void expect_well_formed(const TrueContour& c) {
  const size_t n = c.points_O.size();
  ASSERT_GT(n, 3u);
  ASSERT_EQ(c.normals_O.size(), n);
  ASSERT_EQ(c.arc_length_m.size(), n);
  ASSERT_EQ(c.curvature_1_m.size(), n);
  EXPECT_NEAR(c.sample_spacing_m * static_cast<double>(n), c.perimeter_m, 1e-12);
  double piece_sum = 0.0;
  for (const ContourPiece& p : c.pieces) {
    EXPECT_NEAR(p.start_arc_length_m, piece_sum, 1e-12);
    piece_sum += p.length_m;
  }
  EXPECT_NEAR(piece_sum, c.perimeter_m, 1e-12);
  double area2 = 0.0;  // shoelace on the samples: > 0 for counter-clockwise
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = c.points_O[i];
    const Vec2 b = c.points_O[(i + 1) % n];
    area2 += a.x * b.y - a.y * b.x;
    EXPECT_NEAR(std::hypot(c.normals_O[i].x, c.normals_O[i].y), 1.0, 1e-12);
    EXPECT_NEAR(c.arc_length_m[i], c.sample_spacing_m * static_cast<double>(i), 1e-12);
    // consecutive samples are one spacing apart along the curve, so never further in space
    EXPECT_LE(dist(a, b), c.sample_spacing_m * (1.0 + 1e-9));
  }
  EXPECT_GT(area2, 0.0);
  for (size_t k = 1; k < c.features.size(); ++k)
    EXPECT_GT(c.features[k].arc_length_m, c.features[k - 1].arc_length_m);
}

TEST(TrueContour, CircleHasPerimeter2PiRAndCurvatureOneOverR) {
  const double r = kR;
  const TrueContour c = true_contour(sphere(r));
  expect_well_formed(c);
  EXPECT_NEAR(c.perimeter_m, 2.0 * kPi * r, 1e-12);
  EXPECT_TRUE(c.features.empty());
  ASSERT_EQ(c.pieces.size(), 1u);
  EXPECT_EQ(c.pieces[0].kind, ContourPiece::Kind::arc);
  for (size_t i = 0; i < c.points_O.size(); ++i) {
    EXPECT_NEAR(c.curvature_1_m[i] * r, 1.0, 1e-9);
    const Vec2 p = c.points_O[i];
    EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-12);
    // outward normal is radial; arc length is R times the polar angle (start at +x, CCW)
    EXPECT_NEAR(c.normals_O[i].x, p.x / r, 1e-12);
    EXPECT_NEAR(c.normals_O[i].y, p.y / r, 1e-12);
    EXPECT_NEAR(p.x, r * std::cos(c.arc_length_m[i] / r), 1e-12);
    EXPECT_NEAR(p.y, r * std::sin(c.arc_length_m[i] / r), 1e-12);
  }
  EXPECT_NEAR(c.points_O[0].x, r, 1e-15);
  EXPECT_NEAR(c.sample_spacing_m, 1e-4, 0.5e-4 / static_cast<double>(c.points_O.size()) + 1e-12);
}

TEST(TrueContour, DiscIsACircleOfItsRadius) {
  ObjectConfig o;
  o.shape = ObjectShape::disc;
  o.radius_m = 0.04;
  o.depth_m = 0.01;
  const TrueContour c = true_contour(o, 2e-4);
  expect_well_formed(c);
  EXPECT_NEAR(c.perimeter_m, 2.0 * kPi * 0.04, 1e-12);
  for (double k : c.curvature_1_m) EXPECT_NEAR(k * 0.04, 1.0, 1e-9);
}

TEST(TrueContour, BoxHasFourConvexRightCorners) {
  const double sx = 0.04, sy = 0.03;
  const TrueContour c = true_contour(box(sx, sy));
  expect_well_formed(c);
  EXPECT_NEAR(c.perimeter_m, 2.0 * (sx + sy), 1e-12);
  // starts on the +x face at (sx/2, 0), counter-clockwise
  EXPECT_NEAR(c.points_O[0].x, sx / 2, 1e-15);
  EXPECT_NEAR(c.points_O[0].y, 0.0, 1e-15);
  EXPECT_GT(c.points_O[1].y, 0.0);
  ASSERT_EQ(c.features.size(), 4u);
  const Vec2 corners[4] = {{sx / 2, sy / 2}, {-sx / 2, sy / 2}, {-sx / 2, -sy / 2}, {sx / 2, -sy / 2}};
  const double s_corner[4] = {sy / 2, sy / 2 + sx, sy / 2 + sx + sy, sy / 2 + 2 * sx + sy};
  for (int k = 0; k < 4; ++k) {
    const TrueFeature& f = c.features[k];
    EXPECT_EQ(f.type, TrueFeature::Type::convex);
    EXPECT_NEAR(f.turning_angle_rad, kPi / 2, 1e-12);
    EXPECT_NEAR(f.p_O.x, corners[k].x, 1e-15);
    EXPECT_NEAR(f.p_O.y, corners[k].y, 1e-15);
    EXPECT_NEAR(f.arc_length_m, s_corner[k], 1e-15);
    EXPECT_EQ(f.label, "corner");
    EXPECT_EQ(f.width_m, 0.0);
  }
  // straight edges carry zero curvature, corner cells carry turn / spacing
  int corner_samples = 0;
  for (size_t i = 0; i < c.points_O.size(); ++i) {
    const double k = c.curvature_1_m[i];
    if (k != 0.0) {
      ++corner_samples;
      EXPECT_NEAR(k * c.sample_spacing_m, kPi / 2, 1e-9);
    }
  }
  EXPECT_EQ(corner_samples, 4);
}

TEST(TrueContour, RidgeBallMatchesAnalyticCorners) {
  const double alpha = kPi / 2;
  const double beta = std::asin(kW / (2 * kR));
  const double root_turn = -std::acos(kW / (2 * kR));
  const TrueContour c = true_contour(ridge_ball(90.0));
  expect_well_formed(c);

  const double side = kR + kH - std::sqrt(kR * kR - kW * kW / 4);
  EXPECT_NEAR(c.perimeter_m, 2 * kPi * kR - 2 * beta * kR + 2 * side + kW, 1e-12);

  ASSERT_EQ(c.features.size(), 4u);
  const TrueFeature& root_cw = c.features[0];
  const TrueFeature& top_cw = c.features[1];
  const TrueFeature& top_ccw = c.features[2];
  const TrueFeature& root_ccw = c.features[3];
  EXPECT_EQ(root_cw.label, "ridge_root_cw");
  EXPECT_EQ(top_cw.label, "ridge_top_cw");
  EXPECT_EQ(top_ccw.label, "ridge_top_ccw");
  EXPECT_EQ(root_ccw.label, "ridge_root_ccw");
  for (const TrueFeature& f : c.features) {
    EXPECT_EQ(f.source_feature, 0);
    EXPECT_EQ(f.source_feature_width_m, kW);
  }

  // roots: concave, on the circle at α ∓ β, turning −acos(w / 2R)
  for (const TrueFeature* f : {&root_cw, &root_ccw}) {
    EXPECT_EQ(f->type, TrueFeature::Type::concave);
    EXPECT_NEAR(f->turning_angle_rad, root_turn, 1e-12);
    EXPECT_NEAR(std::hypot(f->p_O.x, f->p_O.y), kR, 1e-15);
  }
  EXPECT_NEAR(root_cw.p_O.x, kR * std::cos(alpha - beta), 1e-15);
  EXPECT_NEAR(root_cw.p_O.y, kR * std::sin(alpha - beta), 1e-15);
  EXPECT_NEAR(root_ccw.p_O.x, kR * std::cos(alpha + beta), 1e-15);
  EXPECT_NEAR(root_ccw.p_O.y, kR * std::sin(alpha + beta), 1e-15);

  // tops: convex right angles at (±w/2, R + h) for a ridge pointing up
  for (const TrueFeature* f : {&top_cw, &top_ccw}) {
    EXPECT_EQ(f->type, TrueFeature::Type::convex);
    EXPECT_NEAR(f->turning_angle_rad, kPi / 2, 1e-12);
    EXPECT_NEAR(std::hypot(f->p_O.x, f->p_O.y), std::sqrt((kR + kH) * (kR + kH) + kW * kW / 4), 1e-15);
  }
  EXPECT_NEAR(top_cw.p_O.x, kW / 2, 1e-15);
  EXPECT_NEAR(top_ccw.p_O.x, -kW / 2, 1e-15);
  EXPECT_NEAR(top_cw.p_O.y, kR + kH, 1e-15);

  // arc lengths from +x
  const double s0 = kR * (alpha - beta);
  EXPECT_NEAR(root_cw.arc_length_m, s0, 1e-14);
  EXPECT_NEAR(top_cw.arc_length_m, s0 + side, 1e-14);
  EXPECT_NEAR(top_ccw.arc_length_m, s0 + side + kW, 1e-14);
  EXPECT_NEAR(root_ccw.arc_length_m, s0 + 2 * side + kW, 1e-14);

  // pieces: arc, side, top, side, arc
  ASSERT_EQ(c.pieces.size(), 5u);
  EXPECT_EQ(c.pieces[0].kind, ContourPiece::Kind::arc);
  EXPECT_EQ(c.pieces[1].kind, ContourPiece::Kind::segment);
  EXPECT_NEAR(c.pieces[1].length_m, side, 1e-15);
  EXPECT_NEAR(c.pieces[2].length_m, kW, 1e-15);
  EXPECT_EQ(c.pieces[4].kind, ContourPiece::Kind::arc);

  // samples away from the corners: 1/R on the ball, 0 on the ridge's straight edges
  for (size_t i = 0; i < c.points_O.size(); ++i) {
    const double s = c.arc_length_m[i];
    double nearest = 1.0;
    for (const TrueFeature& f : c.features) nearest = std::min(nearest, std::abs(s - f.arc_length_m));
    if (nearest < c.sample_spacing_m) continue;
    const Vec2 p = c.points_O[i];
    if (std::abs(std::hypot(p.x, p.y) - kR) < 1e-12) {
      EXPECT_NEAR(c.curvature_1_m[i] * kR, 1.0, 1e-9);
    } else {
      EXPECT_EQ(c.curvature_1_m[i], 0.0);
    }
  }
}

TEST(TrueContour, RidgeAtAngleZeroStartsOnItsTop) {
  const TrueContour c = true_contour(ridge_ball(0.0));
  expect_well_formed(c);
  EXPECT_NEAR(c.points_O[0].x, kR + kH, 1e-15);
  EXPECT_NEAR(c.points_O[0].y, 0.0, 1e-15);
  ASSERT_EQ(c.features.size(), 4u);
  // the contour meets the ccw top first (it starts between the two tops)
  EXPECT_EQ(c.features[0].label, "ridge_top_ccw");
  EXPECT_EQ(c.features[1].label, "ridge_root_ccw");
  EXPECT_EQ(c.features[2].label, "ridge_root_cw");
  EXPECT_EQ(c.features[3].label, "ridge_top_cw");
  EXPECT_NEAR(c.features[0].arc_length_m, kW / 2, 1e-15);
}

TEST(TrueContour, TurningSumsTo2PiForEveryShape) {
  ObjectConfig disc;
  disc.shape = ObjectShape::disc;
  disc.radius_m = 0.03;
  ObjectConfig bar = box(0.1, 0.01);
  bar.shape = ObjectShape::bar;
  ObjectConfig two_ridges = ridge_ball(90.0);
  SurfaceFeatureConfig second = two_ridges.features[0];
  second.angle_deg = 200.0;
  second.width_m = 0.008;
  second.height_m = 0.001;
  two_ridges.features.push_back(second);
  ObjectConfig ridge_disc = ridge_ball(-45.0);
  ridge_disc.shape = ObjectShape::disc;

  const std::vector<std::pair<std::string, ObjectConfig>> shapes = {
      {"sphere", sphere(kR)},
      {"disc", disc},
      {"box", box(0.04, 0.03)},
      {"bar", bar},
      {"ridge ball", ridge_ball(90.0)},
      {"ridge ball at 30 deg", ridge_ball(30.0)},
      {"two ridges", two_ridges},
      {"ridge disc", ridge_disc},
      {"L of two boxes", compound({box_part(0, 0, 0.02, 0.005), box_part(-0.015, 0.015, 0.005, 0.02)})},
      {"two spheres", compound({sphere_part(-0.01, 0, 0.015), sphere_part(0.012, 0.003, 0.012)})},
      {"stadium", compound({box_part(0, 0, 0.02, 0.01), sphere_part(-0.02, 0, 0.01),
                            sphere_part(0.02, 0, 0.01)})},
      {"rotated box on a sphere", compound({sphere_part(0, 0, 0.02), box_part(0.02, 0.01, 0.01, 0.004, 0.7)})},
  };
  for (const auto& [name, object] : shapes) {
    SCOPED_TRACE(name);
    const TrueContour c = true_contour(object);
    expect_well_formed(c);
    EXPECT_NEAR(exact_turning(c), 2 * kPi, 1e-9);
    EXPECT_NEAR(sampled_turning(c), 2 * kPi, 1e-9);
  }
}

TEST(TrueContour, LShapeHasOneConcaveRightCorner) {
  const TrueContour c =
      true_contour(compound({box_part(0, 0, 0.02, 0.005), box_part(-0.015, 0.015, 0.005, 0.02)}));
  int concave = 0, convex = 0;
  for (const TrueFeature& f : c.features) {
    if (f.type == TrueFeature::Type::concave) {
      ++concave;
      EXPECT_NEAR(f.turning_angle_rad, -kPi / 2, 1e-12);
      EXPECT_NEAR(f.p_O.x, -0.01, 1e-15);
      EXPECT_NEAR(f.p_O.y, 0.005, 1e-15);
    } else {
      ++convex;
      EXPECT_NEAR(f.turning_angle_rad, kPi / 2, 1e-12);
    }
  }
  EXPECT_EQ(concave, 1);
  EXPECT_EQ(convex, 5);
  // an L (x in [−0.02, 0.02], y in [−0.005, 0.035]) has the perimeter of its bounding box
  EXPECT_NEAR(c.perimeter_m, 2 * (0.04 + 0.04), 1e-12);
}

TEST(TrueContour, AbuttingAndDuplicatePartsLeaveNoInnerEdges) {
  // two boxes sharing a face make one rectangle; a duplicated part changes nothing
  const TrueContour c = true_contour(compound(
      {box_part(-0.01, 0, 0.01, 0.005), box_part(0.01, 0, 0.01, 0.005), box_part(0.01, 0, 0.01, 0.005)}));
  expect_well_formed(c);
  EXPECT_NEAR(c.perimeter_m, 2 * (0.04 + 0.01), 1e-12);
  ASSERT_EQ(c.features.size(), 4u);
  ASSERT_EQ(c.pieces.size(), 5u);  // four edges, the +x one split at the start
}

TEST(TrueContour, StadiumIsTangentContinuous) {
  const TrueContour c = true_contour(
      compound({box_part(0, 0, 0.02, 0.01), sphere_part(-0.02, 0, 0.01), sphere_part(0.02, 0, 0.01)}));
  EXPECT_TRUE(c.features.empty());
  EXPECT_NEAR(c.perimeter_m, 2 * 0.04 + 2 * kPi * 0.01, 1e-12);
}

TEST(TrueContour, DisconnectedCompoundIsRejected) {
  const ObjectConfig o = compound({sphere_part(-0.03, 0, 0.01), sphere_part(0.03, 0, 0.01)});
  EXPECT_THROW(true_contour(o), ConfigError);
  EXPECT_THROW(build_object_geometry(o), ConfigError);
}

// Signed distance to a part's section at z = 0, written independently of the module.
double part_distance(const PrimitiveConfig& p, Vec2 q) {
  const double dx = q.x - p.X_OP.x_m, dy = q.y - p.X_OP.y_m;
  if (p.kind != PrimitiveKind::box) return std::hypot(dx, dy) - p.radius_m;
  const double c = std::cos(p.X_OP.theta_rad), s = std::sin(p.X_OP.theta_rad);
  const double lx = std::abs(c * dx + s * dy) - p.half_extents_m.x;
  const double ly = std::abs(-s * dx + c * dy) - p.half_extents_m.y;
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
}

TEST(TrueContour, RandomCompoundsLieOnTheUnionBoundary) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> pos(-0.0105, 0.0105);  // |centre| < 15 mm: inside the core
  std::uniform_real_distribution<double> size(0.003, 0.012);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<PrimitiveConfig> parts{sphere_part(0, 0, 0.015)};  // the core keeps it connected
    const int extra = 1 + trial % 4;
    for (int k = 0; k < extra; ++k) {
      if ((trial + k) % 2) parts.push_back(sphere_part(pos(rng), pos(rng), size(rng)));
      else parts.push_back(box_part(pos(rng), pos(rng), size(rng), size(rng), angle(rng)));
    }
    const TrueContour c = true_contour(compound(parts), 2e-4);
    expect_well_formed(c);
    EXPECT_NEAR(exact_turning(c), 2 * kPi, 1e-9);
    EXPECT_NEAR(sampled_turning(c), 2 * kPi, 1e-9);
    for (size_t i = 0; i < c.points_O.size(); ++i) {
      double d_min = 1e9;
      for (const PrimitiveConfig& p : parts) d_min = std::min(d_min, part_distance(p, c.points_O[i]));
      ASSERT_NEAR(d_min, 0.0, 1e-12) << "sample " << i;  // on the union's boundary
      // a little way out along the normal is outside every part
      const Vec2 out{c.points_O[i].x + 1e-6 * c.normals_O[i].x, c.points_O[i].y + 1e-6 * c.normals_O[i].y};
      for (const PrimitiveConfig& p : parts) ASSERT_GT(part_distance(p, out), 0.0) << "sample " << i;
    }
  }
}

TEST(TrueContour, RejectsBadSpacing) {
  EXPECT_THROW(true_contour(sphere(kR), 0.0), std::invalid_argument);
  EXPECT_THROW(true_contour(sphere(kR), -1e-3), std::invalid_argument);
  EXPECT_THROW(true_contour(sphere(kR), 1e-12), std::invalid_argument);
}

}  // namespace
}  // namespace haptex
