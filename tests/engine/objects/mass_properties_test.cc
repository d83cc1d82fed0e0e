// The numeric volume integrator against analytic mass properties.
#include "objects/objects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace haptex {
namespace {

PrimitiveConfig sphere(double r, double x = 0, double y = 0) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::sphere;
  p.radius_m = r;
  p.X_OP = {x, y, 0.0};
  return p;
}

PrimitiveConfig cylinder(double r, double half_depth, double x = 0, double y = 0) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::cylinder;
  p.radius_m = r;
  p.half_depth_m = half_depth;
  p.X_OP = {x, y, 0.0};
  return p;
}

PrimitiveConfig box(double hx, double hy, double hz, Pose2 pose = {}) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::box;
  p.half_extents_m = {hx, hy};
  p.half_depth_m = hz;
  p.X_OP = pose;
  return p;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(MassIntegrator, ConvergesOnASphere) {
  const double r = 0.023;
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  const double k = 0.4 * r * r;
  double previous = 10.0;
  for (int order : {2, 4, 8, 16}) {
    const MassProperties mp = integrate_mass_properties({sphere(r)}, order);
    const double err = std::max(rel(mp.volume_m3, v), rel(mp.inertia_zz_per_kg_m2, k));
    EXPECT_LT(err, previous) << "order " << order;
    previous = err;
  }
  const MassProperties mp8 = integrate_mass_properties({sphere(r)}, 8);
  EXPECT_LT(rel(mp8.volume_m3, v), 1e-3);
  EXPECT_LT(rel(mp8.inertia_zz_per_kg_m2, k), 1e-3);
  const MassProperties mp = integrate_mass_properties({sphere(r)});
  EXPECT_LT(rel(mp.volume_m3, v), 1e-12);
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, k), 1e-12);
  EXPECT_NEAR(mp.com_O.x, 0.0, 1e-15);
  EXPECT_NEAR(mp.com_O.y, 0.0, 1e-15);
}

TEST(MassIntegrator, CylinderAndBoxMatchAnalytic) {
  const MassProperties c = integrate_mass_properties({cylinder(0.04, 0.005)});
  EXPECT_LT(rel(c.volume_m3, kPi * 0.04 * 0.04 * 0.01), 1e-12);
  EXPECT_LT(rel(c.inertia_zz_per_kg_m2, 0.5 * 0.04 * 0.04), 1e-12);

  const MassProperties b = integrate_mass_properties({box(0.03, 0.01, 0.015)});
  EXPECT_LT(rel(b.volume_m3, 0.06 * 0.02 * 0.03), 1e-12);
  EXPECT_LT(rel(b.inertia_zz_per_kg_m2, (0.06 * 0.06 + 0.02 * 0.02) / 12.0), 1e-12);
}

TEST(MassIntegrator, OffsetRotatedBoxKeepsItsOwnInertiaAboutItsCentre) {
  const MassProperties b = integrate_mass_properties({box(0.03, 0.01, 0.015, {0.02, -0.01, 0.6})});
  EXPECT_LT(rel(b.volume_m3, 0.06 * 0.02 * 0.03), 1e-12);
  EXPECT_NEAR(b.com_O.x, 0.02, 1e-14);
  EXPECT_NEAR(b.com_O.y, -0.01, 1e-14);
  EXPECT_LT(rel(b.inertia_zz_per_kg_m2, (0.06 * 0.06 + 0.02 * 0.02) / 12.0), 1e-11);
}

TEST(MassIntegrator, OverlappingSpheresSubtractTheLens) {
  // two equal spheres of radius r, centres d apart: V = 2 · 4/3 π r³ − π (4r + d)(2r − d)² / 12
  const double r = 0.02, d = 0.015;
  const MassProperties mp = integrate_mass_properties({sphere(r, -d / 2, 0.01), sphere(r, d / 2, 0.01)});
  const double v = 2 * 4.0 / 3.0 * kPi * r * r * r - kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  EXPECT_LT(rel(mp.volume_m3, v), 1e-10);
  EXPECT_NEAR(mp.com_O.x, 0.0, 1e-14);
  EXPECT_NEAR(mp.com_O.y, 0.01, 1e-14);
}

TEST(MassIntegrator, PartInsideAnotherAddsNothing) {
  const MassProperties mp = integrate_mass_properties({sphere(0.02), box(0.005, 0.005, 0.005, {0.003, 0, 0.3})});
  EXPECT_LT(rel(mp.volume_m3, 4.0 / 3.0 * kPi * 0.02 * 0.02 * 0.02), 1e-12);
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, 0.4 * 0.02 * 0.02), 1e-12);
}

TEST(MassIntegrator, DisjointPartsAddUp) {
  // a cylinder and a box that do not overlap: volumes add, COM is the volume-weighted mean
  const MassProperties mp =
      integrate_mass_properties({cylinder(0.01, 0.01, -0.03, 0.0), box(0.01, 0.01, 0.01, {0.03, 0.0, 0.0})});
  const double vc = kPi * 0.01 * 0.01 * 0.02;
  const double vb = 0.02 * 0.02 * 0.02;
  EXPECT_LT(rel(mp.volume_m3, vc + vb), 1e-12);
  EXPECT_NEAR(mp.com_O.x, (-0.03 * vc + 0.03 * vb) / (vc + vb), 1e-14);
  const double i_about_o = vc * (0.5 * 0.01 * 0.01 + 0.03 * 0.03) + vb * ((0.02 * 0.02 * 2) / 12.0 + 0.03 * 0.03);
  const double expected = i_about_o / (vc + vb) - mp.com_O.x * mp.com_O.x;
  EXPECT_LT(rel(mp.inertia_zz_per_kg_m2, expected), 1e-11);
}

// Brute force: midpoint rule of 2·max_k h_k(x, y) on a fine grid, written independently.
MassProperties brute_force(const std::vector<PrimitiveConfig>& parts, double half_size, int n) {
  auto half_height = [](const PrimitiveConfig& p, double x, double y) {
    const double dx = x - p.X_OP.x_m, dy = y - p.X_OP.y_m;
    if (p.kind == PrimitiveKind::sphere) return std::sqrt(std::max(0.0, p.radius_m * p.radius_m - dx * dx - dy * dy));
    if (p.kind == PrimitiveKind::cylinder) return dx * dx + dy * dy < p.radius_m * p.radius_m ? p.half_depth_m : 0.0;
    const double c = std::cos(p.X_OP.theta_rad), s = std::sin(p.X_OP.theta_rad);
    const bool in = std::abs(c * dx + s * dy) < p.half_extents_m.x && std::abs(-s * dx + c * dy) < p.half_extents_m.y;
    return in ? p.half_depth_m : 0.0;
  };
  const double h = 2 * half_size / n;
  double v = 0, mx = 0, my = 0, j = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const double x = -half_size + (i + 0.5) * h, y = -half_size + (k + 0.5) * h;
      double hh = 0;
      for (const PrimitiveConfig& p : parts) hh = std::max(hh, half_height(p, x, y));
      const double w = 2 * hh * h * h;
      v += w;
      mx += w * x;
      my += w * y;
      j += w * (x * x + y * y);
    }
  MassProperties out;
  out.volume_m3 = v;
  out.com_O = {mx / v, my / v};
  out.inertia_zz_per_kg_m2 = j / v - (out.com_O.x * out.com_O.x + out.com_O.y * out.com_O.y);
  return out;
}

TEST(MassIntegrator, RandomUnionsAgreeWithABruteForceGrid) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-0.012, 0.012), size(0.003, 0.012), angle(-kPi, kPi);
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<PrimitiveConfig> parts{sphere(0.012)};
    for (int k = 0; k < 3; ++k) {
      switch ((trial + k) % 3) {
        case 0: parts.push_back(sphere(size(rng), pos(rng), pos(rng))); break;
        case 1: parts.push_back(cylinder(size(rng), size(rng), pos(rng), pos(rng))); break;
        default: parts.push_back(box(size(rng), size(rng), size(rng), {pos(rng), pos(rng), angle(rng)}));
      }
    }
    const MassProperties exact = integrate_mass_properties(parts);
    const MassProperties grid = brute_force(parts, 0.03, 1500);
    EXPECT_LT(rel(exact.volume_m3, grid.volume_m3), 2e-3);
    EXPECT_NEAR(exact.com_O.x, grid.com_O.x, 3e-5);
    EXPECT_NEAR(exact.com_O.y, grid.com_O.y, 3e-5);
    EXPECT_LT(rel(exact.inertia_zz_per_kg_m2, grid.inertia_zz_per_kg_m2), 3e-3);
    // and the integrator agrees with itself at a much higher order
    const MassProperties high = integrate_mass_properties(parts, 96);
    EXPECT_LT(rel(exact.volume_m3, high.volume_m3), 1e-9);
    EXPECT_LT(rel(exact.inertia_zz_per_kg_m2, high.inertia_zz_per_kg_m2), 1e-9);
  }
}

}  // namespace
}  // namespace haptex
