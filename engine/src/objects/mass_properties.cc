// Numeric mass properties of a union of primitive parts with uniform density.
//
// Every part is centred on z = 0, so over a point (x, y) of the plane each part occupies a
// symmetric interval |z| <= h_k(x, y) and the union occupies |z| <= H = max_k h_k. The 3-D
// integrals reduce to 2-D ones of 2H: V = ∫∫ 2H, first moments ∫∫ 2H (x, y), and
// I_zz / ρ = ∫∫ 2H (x² + y²). H is smooth except across part boundaries (jumps, or the
// square-root rim of a sphere) and across the curves where the largest part changes (a line
// between two spheres, a circle of radius sqrt(r² − hd²) between a sphere and a flat part). We
// split at all of them: along x at every place where the set of y-breakpoints changes (circle
// extremes, corners, pairwise intersections), along y at every curve crossing, and integrate
// each smooth cell with a cosine-mapped Gauss–Legendre rule.
#include "objects/geometry2d.h"
#include "objects/objects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace haptex {

using namespace objects_internal;

namespace {

struct GaussRule {
  std::vector<double> nodes;    // on [0, π] (cosine-map angle)
  std::vector<double> weights;  // including the sin θ · (1/2) Jacobian of the cosine map
};

// Gauss–Legendre nodes on [−1, 1] by Newton iteration on P_n, mapped to θ ∈ [0, π]; the map
// x = (a + b)/2 − (b − a)/2 cos θ makes dx = (b − a)/2 sin θ dθ.
GaussRule cosine_gauss_rule(int n) {
  GaussRule rule;
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0;
      double p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - t * t) * dp * dp);
    const double theta = 0.5 * kPi * (1.0 + t);
    rule.nodes.push_back(theta);
    rule.weights.push_back(0.5 * kPi * w * 0.5 * std::sin(theta));
  }
  return rule;
}

// Curves along which the integrand may be non-smooth.
struct Breaklines {
  std::vector<Circle2> circles;
  std::vector<Segment2> segments;
};

void sorted_unique(std::vector<double>& v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  v = std::move(out);
}

}  // namespace

MassProperties integrate_mass_properties(const std::vector<PrimitiveConfig>& parts, int order) {
  if (parts.empty()) throw std::invalid_argument("integrate_mass_properties: no parts");
  if (order < 2) throw std::invalid_argument("integrate_mass_properties: order must be >= 2");

  std::vector<PartSection> sections;
  for (const PrimitiveConfig& p : parts) sections.push_back(make_section(p));

  // bounding box of the sections in the plane
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const PartSection& s : sections) {
    if (s.is_round()) {
      x_min = std::min(x_min, s.centre_O.x - s.radius_m);
      x_max = std::max(x_max, s.centre_O.x + s.radius_m);
      y_min = std::min(y_min, s.centre_O.y - s.radius_m);
      y_max = std::max(y_max, s.centre_O.y + s.radius_m);
    } else {
      for (Vec2 c : s.corners_O) {
        x_min = std::min(x_min, c.x);
        x_max = std::max(x_max, c.x);
        y_min = std::min(y_min, c.y);
        y_max = std::max(y_max, c.y);
      }
    }
  }
  const double scale = std::max(x_max - x_min, y_max - y_min);
  const double tol = 1e-12 * scale;

  // part boundaries, and the curves where the largest half height switches between two parts
  Breaklines lines;
  for (const PartSection& s : sections) {
    if (s.is_round()) {
      lines.circles.push_back({s.centre_O, s.radius_m});
    } else {
      for (int k = 0; k < 4; ++k) lines.segments.push_back({s.corners_O[k], s.corners_O[(k + 1) % 4]});
    }
  }
  for (size_t i = 0; i < sections.size(); ++i) {
    const PartSection& si = sections[i];
    if (si.kind != PrimitiveKind::sphere) continue;
    for (size_t j = 0; j < sections.size(); ++j) {
      if (j == i) continue;
      const PartSection& sj = sections[j];
      if (sj.kind == PrimitiveKind::sphere) {
        if (j < i) continue;
        // r_i² − |p − c_i|² = r_j² − |p − c_j|²  ⇔  2 p·(c_i − c_j) = r_j² − r_i² + |c_i|² − |c_j|²
        const Vec2 n = si.centre_O - sj.centre_O;
        const double nn = dot(n, n);
        if (nn < tol * tol) continue;  // concentric: one sphere dominates everywhere
        const double rhs = 0.5 * (sj.radius_m * sj.radius_m - si.radius_m * si.radius_m +
                                  dot(si.centre_O, si.centre_O) - dot(sj.centre_O, sj.centre_O));
        const Vec2 p0 = (rhs / nn) * n;
        const Vec2 dir = unit(perp(n));
        const double reach = 2.0 * (scale + norm(p0) + std::abs(x_min) + std::abs(y_min));
        lines.segments.push_back({p0 + (-reach) * dir, p0 + reach * dir});
      } else if (sj.half_depth_m < si.radius_m) {
        lines.circles.push_back(
            {si.centre_O, std::sqrt(si.radius_m * si.radius_m - sj.half_depth_m * sj.half_depth_m)});
      }
    }
  }

  // x-breakpoints: wherever the structure of the y-breakpoints can change
  std::vector<double> xs{x_min, x_max};
  for (const Circle2& c : lines.circles) {
    xs.push_back(c.centre.x - c.radius);
    xs.push_back(c.centre.x + c.radius);
  }
  for (const Segment2& s : lines.segments) {
    xs.push_back(s.a.x);
    xs.push_back(s.b.x);
  }
  for (size_t i = 0; i < lines.circles.size(); ++i) {
    for (size_t j = i + 1; j < lines.circles.size(); ++j)
      for (Vec2 p : intersect(lines.circles[i], lines.circles[j], tol)) xs.push_back(p.x);
    for (const Segment2& s : lines.segments)
      for (Vec2 p : intersect(s, lines.circles[i], tol)) xs.push_back(p.x);
  }
  for (size_t i = 0; i < lines.segments.size(); ++i)
    for (size_t j = i + 1; j < lines.segments.size(); ++j)
      for (Vec2 p : intersect(lines.segments[i], lines.segments[j], tol)) xs.push_back(p.x);
  for (double& x : xs) x = std::clamp(x, x_min, x_max);
  sorted_unique(xs, tol);

  const GaussRule rule = cosine_gauss_rule(order);
  double vol = 0.0, mx = 0.0, my = 0.0, j_zz = 0.0;  // ∫∫ 2H (1, x, y, x² + y²)
  std::vector<double> ys;
  for (size_t ix = 0; ix + 1 < xs.size(); ++ix) {
    const double xa = xs[ix];
    const double xb = xs[ix + 1];
    for (size_t kx = 0; kx < rule.nodes.size(); ++kx) {
      const double x = 0.5 * (xa + xb) - 0.5 * (xb - xa) * std::cos(rule.nodes[kx]);
      const double wx = rule.weights[kx] * (xb - xa);
      // y-breakpoints on the vertical line through x
      ys.assign({y_min, y_max});
      for (const Circle2& c : lines.circles) {
        const double dx = x - c.centre.x;
        if (std::abs(dx) < c.radius) {
          const double h = std::sqrt(c.radius * c.radius - dx * dx);
          ys.push_back(c.centre.y - h);
          ys.push_back(c.centre.y + h);
        }
      }
      for (const Segment2& s : lines.segments) {
        const double lo = std::min(s.a.x, s.b.x);
        const double hi = std::max(s.a.x, s.b.x);
        if (x > lo && x < hi) ys.push_back(s.a.y + (s.b.y - s.a.y) * (x - s.a.x) / (s.b.x - s.a.x));
      }
      for (double& y : ys) y = std::clamp(y, y_min, y_max);
      sorted_unique(ys, tol);
      for (size_t iy = 0; iy + 1 < ys.size(); ++iy) {
        const double ya = ys[iy];
        const double yb = ys[iy + 1];
        for (size_t ky = 0; ky < rule.nodes.size(); ++ky) {
          const double y = 0.5 * (ya + yb) - 0.5 * (yb - ya) * std::cos(rule.nodes[ky]);
          double h = 0.0;
          for (const PartSection& s : sections) h = std::max(h, half_height(s, {x, y}));
          if (h == 0.0) continue;
          const double w = wx * rule.weights[ky] * (yb - ya) * 2.0 * h;
          vol += w;
          mx += w * x;
          my += w * y;
          j_zz += w * (x * x + y * y);
        }
      }
    }
  }

  MassProperties out;
  out.volume_m3 = vol;
  out.com_O = {mx / vol, my / vol};
  out.inertia_zz_per_kg_m2 = j_zz / vol - dot(out.com_O, out.com_O);
  return out;
}

}  // namespace haptex
