// What the robot learns from contact samples (object_estimators.h), against analytic truth:
// the §2.4 statistical limit (formula and Monte Carlo spread), the circle of exact data, features
// on a ball with the paper's ridge (contacts of a rolled round fingertip, computed exactly), no
// features on a plain ball or a large circle, the square's corners, friction, and the friction
// residual's Jacobian against finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "estimation/object_estimators.h"

namespace haptex::estimation {
namespace {

constexpr double kR = 0.023;
constexpr double kDeg = kPi / 180.0;

double sd(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m += x / static_cast<double>(v.size());
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double mean(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m += x / static_cast<double>(v.size());
  return m;
}

// A flat pad sliding over a still circle of radius R from polar angle a0 to a1 (CCW), a sample
// every `step_m`, with isotropic position noise σ_p and normal-angle noise σ_ψ. The host's arc
// length is R·angle from +x.
void add_segment(std::vector<ContactObservation>& obs, int segment, double R, double a0, double a1,
                 double step_m, double sigma_p, double sigma_psi, std::mt19937_64& rng, int finger = 0) {
  std::normal_distribution<double> z(0.0, 1.0);
  const int n = static_cast<int>(std::floor((a1 - a0) * R / step_m)) + 1;
  for (int k = 0; k < n; ++k) {
    const double a = a0 + k * step_m / R;
    ContactObservation o;
    o.time_s = static_cast<double>(obs.size()) * 1e-3;
    o.finger = finger;
    o.phase = 2;
    o.segment = segment;
    o.moving = true;
    o.p_O = {R * std::cos(a) + sigma_p * z(rng), R * std::sin(a) + sigma_p * z(rng)};
    const double psi = a + sigma_psi * z(rng);
    o.n_O = {std::cos(psi), std::sin(psi)};
    o.tip_angle_O_rad = psi + kPi;  // a flat pad's normal is its own orientation
    o.tip_curvature_1_m = 0.0;
    o.contact_on_tip_m = 0.0;
    o.s_m = R * std::fmod(a + 2 * kPi, 2 * kPi);
    o.position_sigma_m = std::max(sigma_p, 1e-6);
    o.normal_sigma_rad = std::max(sigma_psi, 1e-5);
    obs.push_back(o);
  }
}

TEST(ArcLimit, MatchesTheScienceTable) {
  // SCIENCE §2.4: N = 50 over 40 mm, σ_p = 1 mm -> 2.28 m⁻¹ (discrete design; the continuous
  // formula is 4 % above it); normals alone σ_ψ = 1°, N = 20, L = 20 mm -> 0.68 m⁻¹
  EXPECT_NEAR(arc_curvature_limit_1_m(50, 0.040, 1e-3, kInf), 2.28, 0.05 * 2.28);
  EXPECT_NEAR(arc_curvature_limit_1_m(20, 0.020, kInf, 1.0 * kDeg), 0.676, 0.005);
  // independent information adds
  const double a = arc_curvature_limit_1_m(20, 0.02, 1e-3, kInf), b = arc_curvature_limit_1_m(20, 0.02, kInf, kDeg);
  EXPECT_NEAR(arc_curvature_limit_1_m(20, 0.02, 1e-3, kDeg), 1.0 / std::sqrt(1 / (a * a) + 1 / (b * b)), 1e-12);
  EXPECT_EQ(arc_curvature_limit_1_m(0, 0.02, 1e-3, kDeg), kInf);
}

TEST(Circle, ExactDataGiveTheExactCurvature) {
  std::mt19937_64 rng(1);
  std::vector<ContactObservation> obs;
  for (int k = 0; k < 8; ++k) add_segment(obs, k, kR, k * 0.7, k * 0.7 + 0.15, 0.25e-3, 0.0, 0.0, rng);
  const std::vector<Path> paths = split_paths(obs);
  ASSERT_EQ(paths.size(), 8u);
  CircleOptions o;
  o.arc.max_curvature_sigma_1_m = 1e9;
  const CircleEstimate c = estimate_circle(obs, paths, {}, o);
  ASSERT_TRUE(c.summary.usable) << c.summary.message;
  EXPECT_EQ(c.segments_used, 8);
  EXPECT_NEAR(c.curvature_1_m.value, 1.0 / kR, 1e-8 / kR);
  EXPECT_NEAR(c.radius_m.value, kR, 1e-10);
  EXPECT_NEAR(c.rolling_curvature_1_m.value, 1.0 / kR, 1e-8 / kR);  // finger rotation vs travel
}

TEST(Circle, SpreadOverSeedsAgreesWithTheStatisticalLimit) {
  // 12 still segments of 3 mm, a sample every 0.25 mm, σ_p = 50 µm, σ_ψ = 0.2° (a flat pad)
  const double sp = 50e-6, sn = 0.2 * kDeg, L = 3e-3, step = 0.25e-3;
  std::vector<double> kappa, predicted;
  for (int trial = 0; trial < 150; ++trial) {
    std::mt19937_64 rng(1000 + static_cast<uint64_t>(trial));
    std::vector<ContactObservation> obs;
    for (int k = 0; k < 12; ++k) add_segment(obs, k, kR, 0.5 * k, 0.5 * k + L / kR, step, sp, sn, rng);
    CircleOptions o;
    o.arc.max_curvature_sigma_1_m = 1e9;
    const CircleEstimate c = estimate_circle(obs, split_paths(obs), {}, o);
    ASSERT_TRUE(c.summary.usable) << c.summary.message;
    kappa.push_back(c.curvature_1_m.value);
    predicted.push_back(c.predicted_sigma_1_m);
  }
  // the §2.4 limit with the true noise: 12 segments of N = 13 points over 3 mm
  const double per = arc_curvature_limit_1_m(13, L, sp, sn);
  const double limit = per / std::sqrt(12.0);
  const double spread = sd(kappa);
  EXPECT_NEAR(mean(kappa), 1.0 / kR, 4.0 * spread / std::sqrt(150.0));
  EXPECT_GT(spread, 0.75 * limit) << "limit " << limit;
  EXPECT_LT(spread, 1.33 * limit) << "limit " << limit;
  // the estimator's own prediction (from the residuals it sees) agrees too
  EXPECT_NEAR(mean(predicted), limit, 0.25 * limit);
}

// ---- a ball with the paper's ridge, touched by a rolled round fingertip

struct RidgeBall {
  double R = kR, h = 3e-3, w = 4e-3, axis = 0.5 * kPi;
  std::vector<Vec2> boundary;  // dense, CCW
  RidgeBall() {
    // in the ridge's own frame (axis along +y), then rotated
    const double half = 0.5 * w, y_root = std::sqrt(R * R - half * half);
    std::vector<Vec2> pts;
    const double a_root = std::atan2(y_root, half);  // polar angle of the right root
    const double d = 4e-5;                           // spacing of the boundary points
    // from the left root round the bottom to the right root, up, across the top, down
    for (double a = kPi - a_root; a < 2 * kPi + a_root; a += d / R) pts.push_back({R * std::cos(a), R * std::sin(a)});
    for (double y = y_root; y < R + h; y += d) pts.push_back({half, y});
    for (double x = half; x > -half; x -= d) pts.push_back({x, R + h});
    for (double y = R + h; y > y_root; y -= d) pts.push_back({-half, y});
    const double c = std::cos(axis - 0.5 * kPi), s = std::sin(axis - 0.5 * kPi);
    for (const Vec2& p : pts) boundary.push_back({c * p.x - s * p.y, s * p.x + c * p.y});
  }
  Vec2 top_centre() const { return {(R + h) * std::cos(axis), (R + h) * std::sin(axis)}; }
};

// A round fingertip of radius r_f whose centre is moved around the object at polar angle φ and
// pressed until it touches: its contact points (one, or two when it bridges a concave place; a
// soft pad indented by 0.3 mm touches both sides over a range of φ, as the simulated pads do).
struct TipContact {
  Vec2 p{};
  Vec2 n{};
  double spread = 0.0;
};
TipContact touch(const std::vector<Vec2>& boundary, double r_f, double phi) {
  const Vec2 u{std::cos(phi), std::sin(phi)};
  auto clearance = [&](double rho) {
    double m = kInf;
    for (const Vec2& q : boundary) m = std::min(m, std::hypot(rho * u.x - q.x, rho * u.y - q.y));
    return m;
  };
  double lo = 0.0, hi = 0.1;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (clearance(mid) >= r_f ? hi : lo) = mid;
  }
  const Vec2 c{hi * u.x, hi * u.y};
  TipContact t;
  std::vector<Vec2> near;
  for (const Vec2& q : boundary)
    if (std::hypot(c.x - q.x, c.y - q.y) < r_f + 0.3e-3) near.push_back(q);
  t.p = near.front();
  double closest = kInf;
  for (const Vec2& q : near) {
    const double d = std::hypot(c.x - q.x, c.y - q.y);
    if (d < closest) {
      closest = d;
      t.p = q;
    }
  }
  // the touched boundary points fall into separate pieces when the pad bridges a concave place
  for (size_t i = 1; i < near.size(); ++i)
    if (std::hypot(near[i].x - near[i - 1].x, near[i].y - near[i - 1].y) > 0.5e-3)
      t.spread = std::max(t.spread, std::hypot(near.back().x - near.front().x, near.back().y - near.front().y));
  if (t.spread > 1e-3) {  // the sensed point is the mean of the two
    Vec2 m{};
    for (const Vec2& q : near) m = {m.x + q.x / static_cast<double>(near.size()), m.y + q.y / static_cast<double>(near.size())};
    t.p = m;
  }
  const double d = std::hypot(c.x - t.p.x, c.y - t.p.y);
  t.n = {(c.x - t.p.x) / d, (c.y - t.p.y) / d};
  return t;
}

std::vector<ContactObservation> ridge_observations(const RidgeBall& ball, double sigma_p, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<ContactObservation> obs;
  const double r_f = 0.025;
  int segment = 0;
  // still segments of about 8° of tip travel each, all around
  for (double a0 = 0.0; a0 < 2 * kPi - 1e-9; a0 += 8 * kDeg, ++segment) {
    for (double phi = a0; phi < a0 + 8 * kDeg - 1e-9; phi += 0.25 * kDeg) {
      const TipContact t = touch(ball.boundary, r_f, phi);
      ContactObservation o;
      o.time_s = static_cast<double>(obs.size()) * 1e-3;
      o.finger = 1;
      o.phase = 2;
      o.segment = segment;
      o.moving = true;
      o.p_O = {t.p.x + sigma_p * z(rng), t.p.y + sigma_p * z(rng)};
      o.n_O = t.n;
      o.tip_curvature_1_m = 1.0 / r_f;
      o.contact_spread_m = t.spread;
      o.s_m = kR * std::fmod(std::atan2(o.p_O.y, o.p_O.x) + 2 * kPi, 2 * kPi);
      o.position_sigma_m = std::max(sigma_p, 2e-5);
      o.normal_sigma_rad = 0.5 * kDeg;
      obs.push_back(o);
    }
  }
  return obs;
}

TEST(Features, TheRidgeIsFoundWithItsHeightAndWidth) {
  const RidgeBall ball;
  const std::vector<ContactObservation> obs = ridge_observations(ball, 20e-6, 7);
  const std::vector<Path> paths = split_paths(obs);
  for (const LocalMethod method : {LocalMethod::profile, LocalMethod::arc_windows}) {
    LocalCurvatureOptions lo;
    lo.method = method;
    const std::vector<CurvaturePoint> k = local_curvature(obs, paths, lo);
    const std::vector<DetectedFeature> f = detect_features(obs, paths, k, FeatureOptions{});
    std::string found;
    for (const DetectedFeature& d : f)
      found += " [kind " + std::to_string(static_cast<int>(d.kind)) + " convex " + std::to_string(d.convexity == FeatureConvexity::convex) +
               " at (" + std::to_string(d.p_O.x * 1e3) + ", " + std::to_string(d.p_O.y * 1e3) + ") mm h " +
               std::to_string(d.height_m * 1e3) + " w " + std::to_string(d.width_m * 1e3) + "]";
    ASSERT_EQ(f.size(), 1u) << (method == LocalMethod::profile ? "profile" : "arc windows") << found;
    const DetectedFeature& r = f[0];
    EXPECT_EQ(r.convexity, FeatureConvexity::convex);
    EXPECT_EQ(r.kind, FeatureKind::ridge);
    const Vec2 t = ball.top_centre();
    EXPECT_LT(std::hypot(r.p_O.x - t.x, r.p_O.y - t.y), 2e-3);
    EXPECT_NEAR(r.height_m, ball.h, 0.5e-3);
    EXPECT_NEAR(r.width_m, ball.w, 1.5e-3);
    EXPECT_TRUE(r.evidence_kinematic);  // the tip bridged the roots
  }
}

// Dynamic evidence from a dynamic skin sensor: a burst of skin acceleration (SCIENCE §4.6) while
// the pad passes the ridge corroborates it; the same background everywhere, or bursts far from
// it (40 mm away: beyond the ±0.2 s of samples a sighting looks at, 50° of this sampling), do
// not. (No force transients here: they are NaN, as without a force history.)
TEST(Features, ASkinAccelerationBurstAtTheRidgeIsDynamicEvidence) {
  const RidgeBall ball;
  const Vec2 top = ball.top_centre();
  for (const int burst_at : {0, 1, 2}) {  // 0: none, 1: within 2 mm of the ridge's top, 2: 40 mm away
    std::vector<ContactObservation> obs = ridge_observations(ball, 20e-6, 7);
    for (ContactObservation& o : obs) {
      const double d = std::hypot(o.p_O.x - top.x, o.p_O.y - top.y);
      const bool burst = (burst_at == 1 && d < 2e-3) || (burst_at == 2 && std::abs(d - 40e-3) < 1e-3);
      o.skin_accel_m_s2 = burst ? 0.5 : 0.02;
    }
    const std::vector<Path> paths = split_paths(obs);
    const std::vector<CurvaturePoint> k = local_curvature(obs, paths, LocalCurvatureOptions{});
    const std::vector<DetectedFeature> f = detect_features(obs, paths, k, FeatureOptions{});
    ASSERT_EQ(f.size(), 1u) << burst_at;
    EXPECT_EQ(f[0].evidence_dynamic, burst_at == 1) << burst_at;
    EXPECT_TRUE(f[0].evidence_kinematic);  // the rest of the evidence is unchanged
  }
}

TEST(Features, NoneOnAPlainBallOrALargeCircle) {
  for (const double R : {kR, 0.1}) {
    std::mt19937_64 rng(3);
    std::vector<ContactObservation> obs;
    int seg = 0;
    for (double a = 0.0; a < 2 * kPi - 1e-9; a += 3e-3 / R + 1e-4, ++seg)
      add_segment(obs, seg, R, a, a + 3e-3 / R, 0.25e-3, 50e-6, 0.2 * kDeg, rng);
    const std::vector<Path> paths = split_paths(obs);
    for (const LocalMethod method : {LocalMethod::profile, LocalMethod::arc_windows}) {
      LocalCurvatureOptions lo;
      lo.method = method;
      const std::vector<CurvaturePoint> k = local_curvature(obs, paths, lo);
      ASSERT_GT(k.size(), 45u);  // arc windows as long as the 3 mm paths: one per path
      const std::vector<DetectedFeature> f = detect_features(obs, paths, k, FeatureOptions{});
      EXPECT_TRUE(f.empty()) << "R = " << R << ": " << f.size() << " features, first at s = " << (f.empty() ? 0 : f[0].s_m);
    }
  }
}

TEST(Features, TheSquaresCornersAreCorners) {
  // a 40 mm square; a flat pad slides along each face and pivots on each corner
  const double a = 0.02;
  std::vector<ContactObservation> obs;
  int seg = 0;
  const Vec2 corners[4] = {{a, -a}, {a, a}, {-a, a}, {-a, -a}};
  for (int c = 0; c < 4; ++c, ++seg) {
    const Vec2 p0 = corners[c], p1 = corners[(c + 1) % 4];
    const double face = std::atan2(p1.y - p0.y, p1.x - p0.x) - 0.5 * kPi;  // outward normal
    auto push = [&](Vec2 p, double psi) {
      ContactObservation o;
      o.time_s = static_cast<double>(obs.size()) * 1e-3;
      o.phase = 2;
      o.segment = seg;
      o.moving = true;
      o.p_O = p;
      o.n_O = {std::cos(psi), std::sin(psi)};
      o.tip_angle_O_rad = psi + kPi;
      o.s_m = kNaN;
      o.position_sigma_m = 5e-5;
      o.normal_sigma_rad = 0.2 * kDeg;
      obs.push_back(o);
    };
    for (double t = 0.0; t <= 1.0 + 1e-9; t += 0.25e-3 / (2 * a)) push({p0.x + t * (p1.x - p0.x), p0.y + t * (p1.y - p0.y)}, face);
    for (double turn = 0.0; turn <= 0.5 * kPi + 1e-9; turn += 2 * kDeg) push(p1, face + turn);  // pivot
  }
  // the host's arc length: along the square from where +x leaves it
  double s = 0.0;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (i > 0) s += std::hypot(obs[i].p_O.x - obs[i - 1].p_O.x, obs[i].p_O.y - obs[i - 1].p_O.y);
    obs[i].s_m = std::fmod(s + 7 * a, 8 * a);
  }
  const std::vector<Path> paths = split_paths(obs);
  const std::vector<CurvaturePoint> k = local_curvature(obs, paths, LocalCurvatureOptions{});
  const std::vector<DetectedFeature> f = detect_features(obs, paths, k, FeatureOptions{});
  ASSERT_EQ(f.size(), 4u);
  for (const DetectedFeature& d : f) {
    EXPECT_EQ(d.kind, FeatureKind::corner);
    EXPECT_EQ(d.convexity, FeatureConvexity::convex);
    double best = kInf;
    for (const Vec2& c : corners) best = std::min(best, std::hypot(d.p_O.x - c.x, d.p_O.y - c.y));
    EXPECT_LT(best, 2e-3);
  }
}

// ---- friction

TEST(Friction, RecoversMuKFromSlidingSamplesWithStickOutliers) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> fn(0.2, 0.4);
  std::normal_distribution<double> z(0.0, 0.01);
  std::vector<ContactObservation> obs;
  const double mu = 0.8;
  for (int i = 0; i < 300; ++i) {
    ContactObservation o;
    o.moving = o.sliding = true;
    o.segment = 0;
    o.normal_N = fn(rng);
    o.slip_speed_m_s = 0.01;
    const bool stuck = i % 5 == 0;  // a stick phase: below the cone
    o.tangential_N = (stuck ? 0.3 : 1.0) * mu * o.normal_N * (i % 2 ? 1.0 : -1.0) + z(rng);
    obs.push_back(o);
  }
  const FrictionEstimate e = estimate_friction(obs, FrictionOptions{});
  ASSERT_TRUE(e.summary.usable) << e.summary.message;
  EXPECT_EQ(e.samples, 300);
  EXPECT_NEAR(e.mu_k.value, mu, 0.02);
  EXPECT_LT(std::abs(e.mu_k.value - mu), 4 * e.mu_k.sigma + 0.01);
  // not sliding, or too few: no estimate, and the message says why
  for (ContactObservation& o : obs) o.slip_speed_m_s = 0.0;
  const FrictionEstimate none = estimate_friction(obs, FrictionOptions{});
  EXPECT_FALSE(none.summary.usable);
  EXPECT_EQ(none.summary.status, FitStatus::too_few_points);
  EXPECT_NE(none.summary.message.find("too few sliding samples: 0"), std::string::npos) << none.summary.message;
}

TEST(Friction, ResidualJacobianMatchesFiniteDifferences) {
  for (const double mu : {0.1, 0.8, 1.7})
    for (const double ft : {-0.3, 0.05, 0.4}) {
      double d = 0.0;
      friction_residual(mu, 0.3, ft, 0.02, &d);
      const double h = 1e-6;
      const double fd = (friction_residual(mu + h, 0.3, ft, 0.02) - friction_residual(mu - h, 0.3, ft, 0.02)) / (2 * h);
      EXPECT_NEAR(d, fd, 1e-7 * std::max(1.0, std::abs(fd)));
    }
}

TEST(Paths, SplitOnPhaseSegmentAndJumpAndSkipBridgedSamples) {
  std::mt19937_64 rng(5);
  std::vector<ContactObservation> obs;
  add_segment(obs, 0, kR, 0.0, 0.1, 0.25e-3, 0.0, 0.0, rng);
  add_segment(obs, 1, kR, 0.1, 0.2, 0.25e-3, 0.0, 0.0, rng);
  obs[3].contact_spread_m = 5e-3;  // bridging: off the surface
  obs[4].tactile_peaks = 2;        // two blobs
  const std::vector<Path> p = split_paths(obs);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].still && p[1].still);
  EXPECT_EQ(p[0].samples.size() + p[1].samples.size(), obs.size() - 2);
  EXPECT_NEAR(p[1].path_s_m.back(), 0.1 * kR, 0.3e-3);
  EXPECT_TRUE(std::find(p[0].samples.begin(), p[0].samples.end(), 3u) == p[0].samples.end());
}

}  // namespace
}  // namespace haptex::estimation
