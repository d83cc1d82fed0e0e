// Tactile scoring (runner/tactile_scoring.h) against geometry with known answers: the true pad
// contact of a flat and a round pad on a ball lies on the line of centres (the overlap is
// symmetric about it), a flat pad half over a box face is centred on the overlap, and a pad near
// but off the ball gives its closest point; the error statistics of known errors; the sharpness
// measures of images with closed-form moments; and the paper's Fig. 4 claim on the tactile
// model's own images (the ridge's edge gives a sharper image than the ball).
#include "runner/tactile_scoring.h"

#include <haptex/tactile_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace haptex {
namespace {

constexpr double kBall_m = 0.023;

ObjectDistanceField ball_field() {
  ObjectConfig o;
  o.radius_m = kBall_m;
  return ObjectDistanceField(build_object_geometry(o));
}

haptex_finger_state flat_pad(double x, double y, double theta) {
  haptex_finger_state f{};
  f.tip_shape = HAPTEX_TIP_FLAT;
  f.tip_half_width_m = 0.01;
  f.X_WT = {x, y, theta};
  return f;
}

TEST(TruePadContact, FlatPadOnABallIsCentredOnTheLineOfCentres) {
  const ObjectDistanceField field = ball_field();
  const haptex_pose2 X_WO{0.0, 0.06, 0.7};  // the ball's rotation changes nothing
  for (const double u0 : {0.0, 0.4e-3, -2.3e-3, 6e-3}) {
    const double pen = 3e-4;
    // pad facing +x on the ball's left; the ball centre is at y_T = u0
    const PadContactTruth t = true_pad_contact(field, flat_pad(-kBall_m + pen, 0.06 - u0, 0.0), X_WO);
    ASSERT_TRUE(t.in_contact);
    EXPECT_TRUE(t.penetrating);
    EXPECT_NEAR(t.u_m, u0, 1e-6) << u0;
    EXPECT_NEAR(t.max_penetration_m, pen, 1e-6);
    EXPECT_NEAR(t.overlap_length_m, 2.0 * std::sqrt(2.0 * kBall_m * pen - pen * pen), 2 * 5e-5);
  }
}

TEST(TruePadContact, RoundPadOnABallIsCentredOnTheLineOfCentres) {
  const ObjectDistanceField field = ball_field();
  const haptex_pose2 X_WO{0.01, 0.06, 0.0};
  const double Rp = 0.025, pen = 2e-4;
  for (const double phi : {0.0, 0.05, -0.2}) {
    const double theta = 0.3;  // T's x axis in W
    const double alpha = theta + phi;  // direction from the arc centre to the ball centre, in W
    const double d = kBall_m + Rp - pen;
    const double cx = X_WO.x_m - d * std::cos(alpha), cy = X_WO.y_m - d * std::sin(alpha);
    haptex_finger_state f{};
    f.tip_shape = HAPTEX_TIP_ROUND;
    f.tip_radius_m = Rp;
    f.tip_half_width_m = 0.01;
    f.X_WT = {cx + Rp * std::cos(theta), cy + Rp * std::sin(theta), theta};  // arc centre at (−Rp, 0) in T
    const PadContactTruth t = true_pad_contact(field, f, X_WO);
    ASSERT_TRUE(t.in_contact);
    EXPECT_TRUE(t.penetrating);
    EXPECT_NEAR(t.u_m, Rp * phi, 1e-6) << phi;  // arc length from the pad centre
    EXPECT_NEAR(t.max_penetration_m, pen, 1e-6);
  }
}

TEST(TruePadContact, FlatPadHalfOverABoxFaceIsCentredOnTheOverlap) {
  ObjectConfig o;
  o.shape = ObjectShape::box;
  o.size_m = {0.04, 0.04};
  const ObjectDistanceField field(build_object_geometry(o));
  // the face x = −0.02 spans y in [−0.02, 0.02]; the pad (y in [0.006, 0.026]) overlaps it on
  // u = y − 0.016 in [−0.01, 0.004], depth 0.2 mm everywhere
  const PadContactTruth t = true_pad_contact(field, flat_pad(-0.02 + 2e-4, 0.016, 0.0), {0.0, 0.0, 0.0});
  ASSERT_TRUE(t.penetrating);
  EXPECT_NEAR(t.u_m, -0.003, 2.5e-5);  // half a scan step at each end of the overlap
  EXPECT_NEAR(t.max_penetration_m, 2e-4, 1e-12);
  EXPECT_NEAR(t.overlap_length_m, 0.014, 5e-5);
}

TEST(TruePadContact, NearButNotTouchingGivesTheClosestPointAndFarGivesNone) {
  const ObjectDistanceField field = ball_field();
  const haptex_pose2 X_WO{0.0, 0.06, 0.0};
  const PadContactTruth near = true_pad_contact(field, flat_pad(-kBall_m - 2e-4, 0.06 - 1.1e-3, 0.0), X_WO);
  ASSERT_TRUE(near.in_contact);
  EXPECT_FALSE(near.penetrating);
  EXPECT_NEAR(near.u_m, 1.1e-3, 2e-6);
  EXPECT_NEAR(near.max_penetration_m, -2e-4, 1e-8);
  const PadContactTruth far = true_pad_contact(field, flat_pad(-kBall_m - 5e-3, 0.06, 0.0), X_WO);
  EXPECT_FALSE(far.in_contact);
  EXPECT_TRUE(std::isnan(far.u_m));
}

// The previous true_pad_contact, which traced every ray (with the field's exact ray query, as
// the scorer does): the skipping scan must give the same bits (the overlap's sums run over the
// same rays in the same order).
PadContactTruth full_scan_pad_contact(const ObjectDistanceField& field, const haptex_finger_state& finger,
                                      const haptex_pose2& X_WO, double resolution_m = 2.5e-5,
                                      double max_gap_m = 1e-3) {
  namespace tac = haptex::tactile;
  PadContactTruth out;
  const bool round = finger.tip_shape == HAPTEX_TIP_ROUND && finger.tip_radius_m > 0.0;
  const double R = finger.tip_radius_m, hw = finger.tip_half_width_m;
  const double u_max = round ? R * std::asin(std::min(1.0, hw / R)) : hw;
  const int n = std::max(3, static_cast<int>(std::floor(2.0 * u_max / resolution_m)) + 1);
  std::vector<double> grid_u(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) grid_u[static_cast<size_t>(i)] = -u_max + 2.0 * u_max * i / (n - 1);
  tac::PadRays rays(grid_u, std::vector<double>{0.0});
  rays.set_shape(round, R, hw, tac::kInf);
  const tac::Pose2d X_OT = tac::relative_pose({X_WO.x_m, X_WO.y_m, X_WO.theta_rad},
                                              {finger.X_WT.x_m, finger.X_WT.y_m, finger.X_WT.theta_rad});
  rays.set_pose(X_OT);
  if (field.signed_distance_m(X_OT.x_m, X_OT.y_m, 0.0) > u_max + max_gap_m) return out;
  double w_sum = 0.0, wu_sum = 0.0, deepest = -tac::kInf;
  int first_in = -1, last_in = -1, best = -1;
  auto ray_gap = [&field, max_gap_m](double px, double py, double pz, double nx, double ny) {
    return field.ray_gap_m(px, py, pz, nx, ny, max_gap_m);
  };
  std::vector<double> gaps(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double g = rays.gap_by_query_m(ray_gap, i, 0);
    gaps[static_cast<size_t>(i)] = g;
    if (!std::isfinite(g)) continue;
    if (best < 0 || g < gaps[static_cast<size_t>(best)]) best = i;
    if (g < 0.0) {
      w_sum += -g;
      wu_sum += -g * grid_u[static_cast<size_t>(i)];
      deepest = std::max(deepest, -g);
      if (first_in < 0) first_in = i;
      last_in = i;
    }
  }
  if (best < 0) return out;
  out.in_contact = true;
  if (w_sum > 0.0) {
    out.penetrating = true;
    out.u_m = wu_sum / w_sum;
    out.max_penetration_m = deepest;
    out.overlap_length_m = grid_u[static_cast<size_t>(last_in)] - grid_u[static_cast<size_t>(first_in)];
    return out;
  }
  double u = grid_u[static_cast<size_t>(best)];
  if (best > 0 && best < n - 1 && std::isfinite(gaps[static_cast<size_t>(best - 1)]) &&
      std::isfinite(gaps[static_cast<size_t>(best + 1)])) {
    const double a = gaps[static_cast<size_t>(best - 1)], b = gaps[static_cast<size_t>(best)],
                 c = gaps[static_cast<size_t>(best + 1)];
    const double den = a - 2.0 * b + c;
    if (den > 0.0) u += std::clamp(0.5 * (a - c) / den, -0.5, 0.5) * (grid_u[1] - grid_u[0]);
  }
  out.u_m = u;
  out.max_penetration_m = -gaps[static_cast<size_t>(best)];
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(TruePadContact, SkippingScanIsBitIdenticalToTheFullScan) {
  ObjectConfig ridge;
  ridge.radius_m = kBall_m;
  SurfaceFeatureConfig feature;
  feature.angle_deg = 180.0;  // on the side the pads come from
  ridge.features.push_back(feature);
  ObjectConfig box;
  box.shape = ObjectShape::box;
  box.size_m = {0.046, 0.046};
  const ObjectDistanceField fields[] = {ball_field(), ObjectDistanceField(build_object_geometry(ridge)),
                                        ObjectDistanceField(build_object_geometry(box))};
  uint64_t state = 12345;
  auto uniform = [&state](double lo, double hi) {  // SplitMix64-like, fixed
    state += 0x9E3779B97F4A7C15ull;
    uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  };
  int penetrating = 0, near = 0;
  for (int k = 0; k < 3000; ++k) {
    const ObjectDistanceField& field = fields[k % 3];
    const haptex_pose2 X_WO{uniform(-0.01, 0.01), uniform(0.04, 0.08), uniform(-3.2, 3.2)};
    haptex_finger_state f{};
    const bool round = (k / 3) % 2 == 1;
    f.tip_shape = round ? HAPTEX_TIP_ROUND : HAPTEX_TIP_FLAT;
    f.tip_radius_m = round ? 0.025 : 0.0;
    f.tip_half_width_m = 0.01;
    // the pad facing the object's centre from about its radius (or the ridge top), some
    // penetrating, some just off, tilted and shifted
    const double alpha = uniform(-3.2, 3.2), dist = uniform(kBall_m - 1e-3, kBall_m + 3.5e-3);
    const double theta = alpha + haptex::tactile::kPi + uniform(-0.3, 0.3);
    const double shift = uniform(-0.008, 0.008);
    f.X_WT = {X_WO.x_m + dist * std::cos(alpha) - shift * std::sin(theta),
              X_WO.y_m + dist * std::sin(alpha) + shift * std::cos(theta), theta};
    const PadContactTruth a = true_pad_contact(field, f, X_WO), b = full_scan_pad_contact(field, f, X_WO);
    ASSERT_EQ(a.in_contact, b.in_contact) << k;
    ASSERT_EQ(a.penetrating, b.penetrating) << k;
    ASSERT_TRUE(same_bits(a.u_m, b.u_m)) << k << " " << a.u_m << " " << b.u_m;
    ASSERT_TRUE(same_bits(a.max_penetration_m, b.max_penetration_m)) << k;
    ASSERT_TRUE(same_bits(a.overlap_length_m, b.overlap_length_m)) << k;
    penetrating += a.penetrating;
    near += a.in_contact && !a.penetrating;
  }
  EXPECT_GT(penetrating, 300);  // both branches are exercised
  EXPECT_GT(near, 100);
}

TEST(TactileLocalisationScore, StatisticsOfKnownErrors) {
  TactileLocalisationScore score;
  PadContactTruth truth;
  truth.in_contact = true;
  truth.u_m = 1e-3;
  for (int i = 1; i <= 20; ++i) score.add(1e-3 + (i % 2 ? 1 : -1) * 1e-4 * i, truth);  // errors 0.1 .. 2.0 mm
  score.add(std::nan(""), truth);                        // in contact, not located
  score.add(0.5, PadContactTruth{});                      // not in contact: ignored
  const TactileLocalisationScore::Summary s = score.summary();
  EXPECT_EQ(s.frames, 21);
  EXPECT_EQ(s.located, 20);
  EXPECT_EQ(s.missed, 1);
  EXPECT_NEAR(s.mean_mm, 1.05, 1e-12);
  EXPECT_NEAR(s.rms_mm, std::sqrt(1.435), 1e-12);  // Σ (0.1 i)² / 20 = 0.01 · 2870 / 20
  EXPECT_NEAR(s.p95_mm, 1.9, 1e-12);              // nearest rank: the 19th of 20
  EXPECT_NEAR(s.max_mm, 2.0, 1e-12);
  const nlohmann::json j = score.json();
  EXPECT_EQ(j["frames"], 21);
  EXPECT_NEAR(j["p95_mm"].get<double>(), 1.9, 1e-12);
  EXPECT_TRUE(TactileLocalisationScore{}.json()["mean_mm"].is_null());
}

TEST(ImageSharpness, ClosedFormMoments) {
  const double p = 0.002;
  std::vector<double> img(64, 0.0);
  // a uniform 3 x 3 patch centred on element (3, 4): flat, var = 2p²/3 on each axis
  for (int r = 2; r <= 4; ++r)
    for (int c = 3; c <= 5; ++c) img[r * 8 + c] = 1000.0;
  ImageSharpness s = image_sharpness(img.data(), 8, 8, p);
  EXPECT_EQ(s.contact_elements, 9);
  EXPECT_DOUBLE_EQ(s.peak_to_mean, 1.0);
  EXPECT_DOUBLE_EQ(s.peak_fraction, 1.0 / 9.0);
  EXPECT_NEAR(s.sigma_u_m, p * std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.sigma_v_m, p * std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.elongation, 1.0, 1e-12);
  // plus a peak in the middle: peak / mean = 2000 / (10000 / 9)
  img[3 * 8 + 4] = 2000.0;
  s = image_sharpness(img.data(), 8, 8, p);
  EXPECT_NEAR(s.peak_to_mean, 1.8, 1e-12);
  EXPECT_NEAR(s.peak_fraction, 0.2, 1e-12);
  // a diagonal line of 5 equal elements: all the second moment on one principal axis,
  // σ_major = sqrt(2 · 2p²) = 2p
  std::fill(img.begin(), img.end(), 0.0);
  for (int k = 0; k < 5; ++k) img[(1 + k) * 8 + (2 + k)] = 500.0;
  img[0] = -50.0;  // noise below zero is never a weight
  s = image_sharpness(img.data(), 8, 8, p);
  EXPECT_EQ(s.contact_elements, 5);
  EXPECT_NEAR(s.sigma_major_m, 2.0 * p, 1e-15);
  EXPECT_NEAR(s.sigma_minor_m, 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(s.elongation));
  // a single element: a point
  std::fill(img.begin(), img.end(), 0.0);
  img[10] = 7.0;
  s = image_sharpness(img.data(), 8, 8, p);
  EXPECT_DOUBLE_EQ(s.peak_fraction, 1.0);
  EXPECT_EQ(s.sigma_major_m, 0.0);
  EXPECT_EQ(s.elongation, 1.0);
  // nothing positive
  std::fill(img.begin(), img.end(), -1.0);
  EXPECT_TRUE(std::isnan(image_sharpness(img.data(), 8, 8, p).peak_to_mean));
}

// Noise-free images of the tactile model at 0.3 N, the contact moved across the array in steps of
// a quarter pitch (so that no element alignment favours either): the flat pad pressed on the
// ball, and the flat pad tilted by 8.6° onto the edge of the paper's ridge (3 mm high, 4 mm wide),
// which it touches along a 4 mm line. The ridge images are sharper (Fig. 4): more of the force in
// the peak element, a larger peak-to-mean ratio, and elongated along the edge.
TEST(ImageSharpness, TheRidgesEdgeIsSharperThanTheBall) {
  namespace tac = haptex::tactile;
  ObjectConfig o;
  o.radius_m = kBall_m;
  SurfaceFeatureConfig ridge;
  ridge.angle_deg = 180.0;  // on the ball's left, facing the pad
  o.features.push_back(ridge);
  const ObjectDistanceField ridged(build_object_geometry(o));
  const ObjectDistanceField ball = ball_field();
  auto image = [](const ObjectDistanceField& field, tac::Pose2d X_OT, double seed_u) {
    tac::ArrayModel model(tac::ArrayConfig{});
    tac::PadRays rays(model.grid_u(), model.grid_v());
    rays.set_shape(false, 0.0, 0.01, 0.008);
    rays.set_pose(X_OT);
    auto sdf = [&field](double x, double y, double z) { return field.signed_distance_m(x, y, z); };
    auto gap = [&](int iu, int iv, double cutoff) { return rays.gap_m(sdf, iu, iv, 0.01, cutoff); };
    const tac::GridPoint seed = model.nearest_cell(seed_u, 0.0);
    EXPECT_EQ(model.solve(gap, 0.3, &seed, 1).status, tac::ContactSolution::Status::ok);
    std::vector<double> img(64);
    model.render(img.data());
    return image_sharpness(img.data(), 8, 8, 0.002);
  };
  // pad rotation about z (its outward normal x_T turned toward −y, away from the ridge's top), the
  // edge 0.1 mm behind the pad surface (x_T = −pen: overlap); the top and the side of the ridge
  // stay in front of it
  const double theta = 0.15, pen = 1e-4;
  const double nx = std::cos(theta), ny = std::sin(theta);  // pad normal (x_T) in O
  const double cx = -kBall_m - ridge.height_m, cy = -0.5 * ridge.width_m;  // the touching edge
  ImageSharpness ball_mean{}, ridge_mean{};
  auto accumulate = [](ImageSharpness& sum, const ImageSharpness& s) {
    sum.peak_fraction += s.peak_fraction / 4.0;
    sum.peak_to_mean += s.peak_to_mean / 4.0;
    sum.elongation += s.elongation / 4.0;
  };
  ball_mean.peak_fraction = ball_mean.peak_to_mean = ball_mean.elongation = 0.0;
  ridge_mean = ball_mean;
  for (int k = 0; k < 4; ++k) {
    const double u = 0.5e-3 * k;
    const ImageSharpness b = image(ball, {-kBall_m + 3e-4, -u, 0.0}, u);
    // the pad origin so that the edge is at (x_T, y_T) = (−pen, u)
    const ImageSharpness r = image(ridged, {cx + pen * nx + u * ny, cy + pen * ny - u * nx, theta}, u);
    std::printf("[ sharpness ] contact at u = %.1f mm: ball peak/mean %.3f, peak fraction %.3f, elongation %.2f; "
                "ridge edge peak/mean %.3f, peak fraction %.3f, elongation %.2f\n",
                u * 1e3, b.peak_to_mean, b.peak_fraction, b.elongation, r.peak_to_mean, r.peak_fraction,
                r.elongation);
    accumulate(ball_mean, b);
    accumulate(ridge_mean, r);
  }
  // measured (means over the four positions): peak fraction 0.327 vs 0.290, peak/mean 2.73 vs
  // 1.75, elongation 1.91 vs 1.01
  EXPECT_GT(ridge_mean.peak_fraction, 1.05 * ball_mean.peak_fraction);
  EXPECT_GT(ridge_mean.peak_to_mean, 1.3 * ball_mean.peak_to_mean);
  EXPECT_GT(ridge_mean.elongation, 1.5 * ball_mean.elongation);
}

}  // namespace
}  // namespace haptex
