// The tactile model (haptex/tactile_model.hpp) driven by the objects' exact signed distance, as
// the tactile_array plugin drives it: pad rays, sphere tracing, Winkler solve, skin, elements.
// Oracles [D]:
//  - flat pad on the 23 mm ball: the sphere solution (δ = sqrt(F/(π k_w R))), force conserved,
//    centroid at the contact;
//  - round pad (a cylinder of R = 25 mm about z) on the ball: an elliptic paraboloid gap
//    g = u²/2R_u + v²/2R_v with 1/R_u = 1/25 mm + 1/23 mm and R_v = 23 mm, for which Winkler gives
//    F = π k_w δ² sqrt(R_u R_v);
//  - flat pad flat on the ridge's 4 mm × 4 mm top: a flat punch, uniform p = F/A, δ = F/(k_w A);
//  - Okamura, Turner & Cutkosky 1997 Fig. 4, qualitatively: while the pad passes the ridge's edge
//    the image is sharper (a larger share of the force in the peak element) than the ball's.
#include "objects/objects.h"

#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace haptex {
namespace {

namespace tac = haptex::tactile;

constexpr double kR = 0.023;
constexpr double kForce_N = 0.3;
constexpr double kPen = 3e-4;  // the pad overlaps the object by this much, as in Bullet's soft contact

ObjectConfig ball(bool ridge) {
  ObjectConfig o;
  o.shape = ObjectShape::sphere;
  o.radius_m = kR;
  if (ridge) {
    SurfaceFeatureConfig f;
    f.angle_deg = 90.0;  // ridge along +y of O, 3 mm high, 4 mm wide
    o.features.push_back(f);
  }
  return o;
}

struct Pad {
  const ObjectDistanceField* field;
  tac::ArrayModel model;
  tac::PadRays rays;
  std::vector<double> image;
  tac::ContactSolution solution;
  explicit Pad(const ObjectDistanceField* f, tac::ArrayConfig c = noise_free())
      : field(f), model(c), rays(model.grid_u(), model.grid_v()), image(static_cast<size_t>(model.elements())) {}
  static tac::ArrayConfig noise_free() {
    tac::ArrayConfig c;
    c.noise_Pa = 0.0;
    return c;
  }
  // The pad faces the object's centre from polar angle psi (in O), its surface `distance_m` from
  // O's origin; a round pad bulges toward the object. Seeds at the given u (pad coordinates).
  void press(double psi, double distance_m, bool round, std::vector<double> seed_u) {
    const double nx = std::cos(psi), ny = std::sin(psi);
    rays.set_shape(round, round ? 0.025 : 0.0, 0.01, 0.008);
    rays.set_pose({nx * distance_m, ny * distance_m, psi + kPi});  // x_T = −n points at the object
    auto sdf = [this](double x, double y, double z) { return field->signed_distance_m(x, y, z); };
    auto gap = [&](int iu, int iv, double cutoff_m) { return rays.gap_m(sdf, iu, iv, 0.01, cutoff_m); };
    std::vector<tac::GridPoint> seeds;
    for (double u : seed_u) seeds.push_back(model.nearest_cell(u, 0.0));
    solution = model.solve(gap, kForce_N, seeds.data(), static_cast<int>(seeds.size()));
    model.render(image.data());
  }
};

TEST(TactileOnExactShapes, FlatPadOnTheBallIsTheSphereSolution) {
  const ObjectGeometry g = build_object_geometry(ball(false));
  const ObjectDistanceField field(g);
  Pad pad(&field);
  pad.press(0.3, kR - kPen, false, {0.0});
  ASSERT_EQ(pad.solution.status, tac::ContactSolution::Status::ok);
  EXPECT_NEAR(pad.model.image_force_N(pad.image.data()), kForce_N, 1e-9);
  const double k = pad.model.config().winkler_stiffness_Pa_m;
  // approach relative to the gap at the pad centre (the apex), −kPen
  EXPECT_NEAR(pad.solution.approach_m + kPen, tac::winkler_sphere_approach_m(k, kR, kForce_N), 0.01 * 52.6e-6);
  const tac::Centroid c = pad.model.centroid(pad.image.data());
  EXPECT_NEAR(c.u_m, 0.0, 1e-12);
  EXPECT_NEAR(c.v_m, 0.0, 1e-12);
  // only a neighbourhood of the contact was ray-traced
  EXPECT_LT(pad.solution.evaluated_cells, 120);
}

TEST(TactileOnExactShapes, RoundPadOnTheBallIsAnEllipticContact) {
  const ObjectGeometry g = build_object_geometry(ball(false));
  const ObjectDistanceField field(g);
  tac::ArrayConfig c = Pad::noise_free();
  c.subsamples = 8;
  Pad pad(&field, c);
  // a contact 2 mm (arc length) off the pad centre: the pad turned so that the ray at u = 2 mm
  // points at the ball's centre
  const double R_tip = 0.025, u0 = 2e-3, phi = u0 / R_tip;
  // arc centre C on the line from the ball's centre at polar angle psi, at distance R + R_tip − pen
  const double psi = 0.4;
  const double cx = (kR + R_tip - kPen) * std::cos(psi), cy = (kR + R_tip - kPen) * std::sin(psi);
  // the pad's contact direction from C is −(cos psi, sin psi) = the pad normal turned by phi
  const double theta_T = psi + kPi - phi;
  pad.rays.set_shape(true, R_tip, 0.01, 0.008);
  pad.rays.set_pose({cx + R_tip * std::cos(theta_T), cy + R_tip * std::sin(theta_T), theta_T});
  auto sdf = [&](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
  auto gap = [&](int iu, int iv) { return pad.rays.gap_m(sdf, iu, iv, 0.01); };
  const tac::GridPoint seed = pad.model.nearest_cell(0.0, 0.0);
  const tac::ContactSolution s = pad.model.solve(gap, kForce_N, &seed, 1);
  ASSERT_EQ(s.status, tac::ContactSolution::Status::ok);
  pad.model.render(pad.image.data());
  const double k = pad.model.config().winkler_stiffness_Pa_m;
  const double R_u = 1.0 / (1.0 / R_tip + 1.0 / kR), R_v = kR;
  const double delta = std::sqrt(kForce_N / (kPi * k * std::sqrt(R_u * R_v)));
  EXPECT_NEAR(s.approach_m + kPen, delta, 0.01 * delta);
  EXPECT_NEAR(pad.model.image_force_N(pad.image.data()), kForce_N, 1e-9);
  const tac::Centroid ce = pad.model.centroid(pad.image.data());
  EXPECT_NEAR(ce.u_m, u0, 0.05e-3);
  EXPECT_NEAR(ce.v_m, 0.0, 1e-12);
  // the loaded cells fill the ellipse of semi-axes sqrt(2 R_u δ) (in arc length) and sqrt(2 R_v δ)
  double u_extent = 0.0, v_extent = 0.0;
  for (int i = 0; i < pad.model.num_loaded_cells(); ++i) {
    const tac::GridPoint p = pad.model.loaded_cell(i);
    u_extent = std::max(u_extent, std::abs(pad.model.grid_u_m(p.iu) - u0));
    v_extent = std::max(v_extent, std::abs(pad.model.grid_v_m(p.iv)));
  }
  const double h = pad.model.grid_spacing_m();
  EXPECT_NEAR(u_extent, std::sqrt(2.0 * R_u * delta), 1.5 * h);
  EXPECT_NEAR(v_extent, std::sqrt(2.0 * R_v * delta), 1.5 * h);
}

TEST(TactileOnExactShapes, FlatPadOnTheRidgeTopIsAFlatPunch) {
  const ObjectGeometry g = build_object_geometry(ball(true));
  const ObjectDistanceField field(g);
  Pad pad(&field);
  pad.press(0.5 * kPi, kR + 0.003 - kPen, false, {0.0});
  ASSERT_EQ(pad.solution.status, tac::ContactSolution::Status::ok);
  const double area = 0.004 * 0.004;
  const double k = pad.model.config().winkler_stiffness_Pa_m;
  const double h = pad.model.grid_spacing_m();
  EXPECT_EQ(pad.solution.loaded_cells, static_cast<int>(std::lround(area / (h * h))));
  EXPECT_NEAR(pad.solution.indentation_m, kForce_N / (k * area), 1e-12);
  for (int i = 0; i < pad.model.num_loaded_cells(); ++i)
    EXPECT_NEAR(pad.model.loaded_pressure_Pa(i), kForce_N / area, 1e-6);
  EXPECT_NEAR(pad.model.image_force_N(pad.image.data()), kForce_N, 1e-9);
  EXPECT_NEAR(pad.model.centroid(pad.image.data()).u_m, 0.0, 1e-12);
}

TEST(TactileOnExactShapes, CutoffSearchMatchesTheFullSolveOnTheRidge) {
  // the search with ray cutoffs against every cell traced to the end, pad across the ridge
  const ObjectGeometry g = build_object_geometry(ball(true));
  const ObjectDistanceField field(g);
  Pad a(&field), b(&field);
  for (double deg : {60.0, 78.0, 83.0, 88.0, 90.0}) {
    const double psi = deg * kPi / 180.0;
    const double support = std::max(kR, (deg < 90.0 ? 0.002 : -0.002) * std::cos(psi) + (kR + 0.003) * std::sin(psi));
    const double seed_u = deg < 70.0 ? 0.0 : 0.002 * std::sin(psi) - (kR + 0.003) * std::cos(psi);
    a.press(psi, support - kPen, false, {seed_u});
    b.rays.set_shape(false, 0.0, 0.01, 0.008);
    b.rays.set_pose({std::cos(psi) * (support - kPen), std::sin(psi) * (support - kPen), psi + kPi});
    auto sdf = [&](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
    auto full_gap = [&](int iu, int iv) { return b.rays.gap_m(sdf, iu, iv, 0.01); };
    const tac::ContactSolution s = b.model.solve_everywhere(full_gap, kForce_N);
    b.model.render(b.image.data());
    EXPECT_NEAR(a.solution.approach_m, s.approach_m, 1e-12) << deg;
    EXPECT_EQ(a.solution.loaded_cells, s.loaded_cells) << deg;
    EXPECT_LT(a.solution.evaluated_cells, s.evaluated_cells / 10) << deg;
    for (size_t i = 0; i < a.image.size(); ++i) EXPECT_NEAR(a.image[i], b.image[i], 1e-6) << deg;
  }
}

TEST(TactileOnExactShapes, PassingTheRidgeEdgeSharpensTheImage) {
  const ObjectGeometry g = build_object_geometry(ball(true));
  const ObjectDistanceField field(g);
  Pad pad(&field);
  // the ball alone (the pad far from the ridge)
  pad.press(0.5 * kPi - 0.8, kR - kPen, false, {0.0});
  const tac::ImageShape sphere = pad.model.shape(pad.image.data());
  // pad tangent planes from 76° to 86° touch only the ridge's top edge (a line along z); place
  // the pad at the edge's support distance minus the overlap, seed at the edge
  const PrimitiveConfig& box = g.parts[1];
  double mean_fraction = 0.0;
  int n = 0;
  for (double deg = 76.0; deg <= 86.01; deg += 1.0) {
    const double psi = deg * kPi / 180.0;
    const double nx = std::cos(psi), ny = std::sin(psi);
    // the top corner nearer to psi: (x, y) = (∓w/2, R + H) for psi below / above 90°
    const double cx = box.X_OP.x_m + (deg < 90.0 ? 0.5 * 0.004 : -0.5 * 0.004);
    const double cy = kR + 0.003;
    const double support = cx * nx + cy * ny;
    // the edge's u on the pad: its component along y_T = (sin psi, −cos psi)
    pad.press(psi, support - kPen, false, {cx * std::sin(psi) - cy * std::cos(psi)});
    ASSERT_EQ(pad.solution.status, tac::ContactSolution::Status::ok) << deg;
    EXPECT_NEAR(pad.model.image_force_N(pad.image.data()), kForce_N, 0.01 * kForce_N) << deg;
    const tac::ImageShape edge = pad.model.shape(pad.image.data());
    EXPECT_GT(edge.peak_fraction, 1.1 * sphere.peak_fraction) << deg;
    mean_fraction += edge.peak_fraction;
    ++n;
  }
  mean_fraction /= n;
  EXPECT_GT(mean_fraction, 1.3 * sphere.peak_fraction);
  std::printf("[ sharpness ] ball %.3f, ridge edge %.3f (mean over 76..86 deg)\n", sphere.peak_fraction,
              mean_fraction);
}

}  // namespace
}  // namespace haptex
