// PolylineIndex (runner/polyline_index.h) against a scan of every sample: the same smallest
// squared distance, bit for bit, and the same samples within a squared distance, in index order,
// for queries on, near and far from contours, with duplicate samples and degenerate sets.
#include "runner/polyline_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace haptex {
namespace {

double brute_min(const std::vector<Vec2>& pts, Vec2 p) {
  double q = std::numeric_limits<double>::infinity();
  for (const Vec2& s : pts) {
    const double dx = s.x - p.x, dy = s.y - p.y;
    q = std::min(q, dx * dx + dy * dy);
  }
  return q;
}

std::vector<int> brute_within(const std::vector<Vec2>& pts, Vec2 p, double q_max) {
  std::vector<int> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double dx = pts[i].x - p.x, dy = pts[i].y - p.y;
    if (dx * dx + dy * dy <= q_max) out.push_back(static_cast<int>(i));
  }
  return out;
}

void check_against_scan(const std::vector<Vec2>& pts, std::mt19937_64& rng, double spread_m, int queries) {
  const PolylineIndex index(pts);
  std::uniform_real_distribution<double> u(-spread_m, spread_m);
  std::vector<int> got;
  for (int k = 0; k < queries; ++k) {
    // half the queries next to a sample (the ICP's case), half anywhere, some far outside
    Vec2 p{u(rng), u(rng)};
    if (k % 2 == 0 && !pts.empty()) {
      const Vec2& s = pts[static_cast<size_t>(k) % pts.size()];
      p = {s.x + 1e-3 * u(rng) / spread_m, s.y + 1e-3 * u(rng) / spread_m};
    }
    if (k % 17 == 0) p = {p.x * 40.0, p.y * 40.0};
    const double q = index.min_squared_distance(p);
    ASSERT_EQ(q, brute_min(pts, p)) << "query " << k << " at " << p.x << ", " << p.y;
    const double q_band = q * (1.0 + 1e-9);
    index.within_squared_distance(p, q_band, got);
    ASSERT_EQ(got, brute_within(pts, p, q_band)) << "query " << k;
    index.within_squared_distance(p, 4e-6, got);  // all within 2 mm
    ASSERT_EQ(got, brute_within(pts, p, 4e-6)) << "query " << k;
  }
}

TEST(PolylineIndex, MatchesAScanOfEverySampleOnACircleAndARidgeLikeContour) {
  std::mt19937_64 rng(7);
  std::vector<Vec2> circle;
  for (int i = 0; i < 1445; ++i) {  // 23 mm radius every 0.1 mm
    const double a = 2.0 * M_PI * i / 1445.0;
    circle.push_back({0.023 * std::cos(a), 0.023 * std::sin(a)});
  }
  check_against_scan(circle, rng, 0.04, 4000);
  std::vector<Vec2> ridge = circle;  // a 3 mm bump on top, and an exact duplicate of a sample
  for (Vec2& p : ridge)
    if (std::abs(p.x) < 0.002 && p.y > 0) p.y += 0.003;
  ridge.push_back(ridge[100]);
  check_against_scan(ridge, rng, 0.04, 4000);
}

TEST(PolylineIndex, DegenerateSetsAreExactToo) {
  std::mt19937_64 rng(3);
  check_against_scan({}, rng, 0.01, 10);                                      // no samples
  check_against_scan({{0.01, -0.02}}, rng, 0.05, 200);                         // one
  check_against_scan(std::vector<Vec2>(50, Vec2{0.003, 0.004}), rng, 0.05, 200);  // all equal
  std::vector<Vec2> line;  // a straight edge: a one-cell-thick grid
  for (int i = 0; i < 400; ++i) line.push_back({-0.02 + 1e-4 * i, 0.005});
  check_against_scan(line, rng, 0.03, 2000);
}

}  // namespace
}  // namespace haptex
