// Certified point sets (NIST StRD style) for the arc fit: tests/engine/estimation/data/*.txt.
//
// Each file lists its points and "# certified <name> <value>" lines, with the derivation in its
// header: symmetry plus a hand argument for the symmetric sets, 60-digit Newton on grad F = 0
// for the others. The circle sets are also re-derived here, independently of the library and of
// Ceres, by a brute-force search over the centre (x, y) with the radius = mean distance, refined
// on nested grids. Both the fit and the search must match the certified values to 1e-8 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "estimation/curvature_fit.h"

namespace haptex::estimation {
namespace {

struct DataSet {
  std::vector<Vec2> points;
  std::map<std::string, double> certified;
};

DataSet load(const std::string& name) {
  const std::string path = std::string(HAPTEX_SOURCE_DIR) + "/tests/engine/estimation/data/" + name;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  DataSet d;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ss(line);
    if (line[0] == '#') {
      std::string hash, word, key;
      double value = 0.0;
      ss >> hash >> word;
      if (word == "certified" && (ss >> key >> value)) d.certified[key] = value;
      continue;
    }
    Vec2 p;
    ss >> p.x >> p.y;
    EXPECT_FALSE(ss.fail()) << path << ": bad line '" << line << "'";
    d.points.push_back(p);
  }
  return d;
}

// F(c) = Σ (d_i − mean d)² and the mean distance.
double spread(const std::vector<Vec2>& pts, double cx, double cy, double* mean_out = nullptr) {
  std::vector<double> d;
  double mean = 0.0;
  for (const Vec2& p : pts) {
    d.push_back(std::hypot(p.x - cx, p.y - cy));
    mean += d.back();
  }
  mean /= static_cast<double>(pts.size());
  double f = 0.0;
  for (double v : d) f += (v - mean) * (v - mean);
  if (mean_out) *mean_out = mean;
  return f;
}

struct Circle {
  double cx, cy, r;
};

// Brute force: a 201 × 201 grid over a box of ±4 data extents around the centroid, then nested
// 21 × 21 grids of ±2 cells around the best node, shrinking 5× per level, down to 1e-14 m.
Circle brute_force_circle(const std::vector<Vec2>& pts) {
  double mx = 0.0, my = 0.0, extent = 0.0;
  for (const Vec2& p : pts) {
    mx += p.x / static_cast<double>(pts.size());
    my += p.y / static_cast<double>(pts.size());
  }
  for (const Vec2& p : pts) extent = std::max(extent, std::hypot(p.x - mx, p.y - my));
  double bx = mx, by = my;
  double half = 4.0 * extent;
  int n = 201;
  while (half > 1e-14) {
    const double step = 2.0 * half / (n - 1);
    double best = spread(pts, bx, by);
    double nbx = bx, nby = by;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double x = bx - half + i * step;
        const double y = by - half + j * step;
        const double f = spread(pts, x, y);
        if (f < best) {
          best = f;
          nbx = x;
          nby = y;
        }
      }
    }
    bx = nbx;
    by = nby;
    half = 2.0 * step;
    n = 21;
  }
  double r = 0.0;
  spread(pts, bx, by, &r);
  return {bx, by, r};
}

ArcFitOptions plain_least_squares() {
  ArcFitOptions o;
  o.loss.kind = LossKind::none;  // certified values are for the plain geometric fit
  o.position_sigma_m = 1e-4;
  o.max_curvature_sigma_1_m = 1e6;
  return o;
}

class CertifiedCircle : public ::testing::TestWithParam<const char*> {};

TEST_P(CertifiedCircle, FitMatchesCertifiedValuesTo1e8) {
  const DataSet d = load(GetParam());
  ASSERT_GE(d.points.size(), 5u);
  const double cx = d.certified.at("centre_x_m");
  const double cy = d.certified.at("centre_y_m");
  const double r = d.certified.at("radius_m");
  const double tol = 1e-8 * r;

  const ArcFit fit = fit_arc(d.points, plain_least_squares());
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_NEAR(fit.centre_O.x, cx, tol);
  EXPECT_NEAR(fit.centre_O.y, cy, tol);
  EXPECT_NEAR(fit.radius_m.value, r, tol);
  EXPECT_NEAR(fit.curvature_1_m.value * r, 1.0, 1e-8);  // relative
  EXPECT_FALSE(fit.oriented);                           // points only: convex assumed
  EXPECT_TRUE(std::isfinite(fit.curvature_1_m.sigma));
  EXPECT_GT(fit.curvature_1_m.sigma, 0.0);
}

TEST_P(CertifiedCircle, BruteForceSearchReproducesCertifiedValues) {
  const DataSet d = load(GetParam());
  const Circle c = brute_force_circle(d.points);
  const double r = d.certified.at("radius_m");
  EXPECT_NEAR(c.cx, d.certified.at("centre_x_m"), 1e-8 * r);
  EXPECT_NEAR(c.cy, d.certified.at("centre_y_m"), 1e-8 * r);
  EXPECT_NEAR(c.r, r, 1e-8 * r);
}

INSTANTIATE_TEST_SUITE_P(Data, CertifiedCircle,
                         ::testing::Values("circle_symmetric_12.txt", "arc_mirror_9.txt",
                                           "arc_irregular_12.txt", "arc_short_noisy_12.txt"));

TEST(CertifiedLine, FitIsTheLineOfSymmetry) {
  const DataSet d = load("line_mirror_18.txt");
  ASSERT_EQ(d.points.size(), 18u);
  const ArcFit fit = fit_arc(d.points, plain_least_squares());
  ASSERT_TRUE(fit.summary.usable) << fit.summary.message;
  EXPECT_NEAR(fit.curvature_1_m.value, d.certified.at("curvature_1_m"), 1e-8);
  EXPECT_TRUE(std::isfinite(fit.curvature_1_m.sigma));
  EXPECT_GT(fit.curvature_1_m.sigma, 0.0);
  // the fitted line passes through (1, 2) mm with normal ±(−0.6, 0.8)
  const double nx = d.certified.at("normal_x"), ny = d.certified.at("normal_y");
  const double th = fit.normal_angle_rad.value;
  EXPECT_NEAR(std::abs(std::cos(th) * nx + std::sin(th) * ny), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(std::cos(th) * ny - std::sin(th) * nx), 0.0, 1e-8);
  const double dist = (fit.nearest_point_O.x - d.certified.at("point_x_m")) * nx +
                      (fit.nearest_point_O.y - d.certified.at("point_y_m")) * ny;
  EXPECT_NEAR(dist, 0.0, 1e-11);
  EXPECT_NEAR(fit.summary.position_rms_m, d.certified.at("position_rms_m"), 1e-12);
  EXPECT_EQ(fit.radius_m.value, kInf);
}

}  // namespace
}  // namespace haptex::estimation
