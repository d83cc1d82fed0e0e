// Exact nearest-sample queries on a dense point set (a sampled contour) through a uniform grid,
// for the object model's scores: the ICP alignment search asks tens of millions of "nearest
// truth sample" questions at the end of a trial, and a linear scan over the ~1500 samples of a
// contour made that 13 % of a 6 s exploration.
//
// Exactness: the grid only decides which samples to look at. min_squared_distance() returns the
// same value as the minimum of dx·dx + dy·dy over every sample (the same arithmetic, and every
// sample that could be nearer is visited: the search stops only when all unvisited cells are
// provably farther, with a relative safety margin of 1e-6 on the bound); within_squared_distance()
// lists every sample with dx·dx + dy·dy <= q_max, in increasing index order — so callers that
// scanned all samples in index order get the same winner, ties included.
#pragma once

#include "objects/geometry2d.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace haptex {

class PolylineIndex {
 public:
  explicit PolylineIndex(const std::vector<Vec2>& points) : points_(points) {
    if (points_.empty()) return;
    double x0 = points_[0].x, x1 = x0, y0 = points_[0].y, y1 = y0;
    for (const Vec2& p : points_) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
    // about one cell per sample over the bounding box (a contour fills a thin band of it)
    const double extent = std::max({x1 - x0, y1 - y0, 1e-9});
    const double n = static_cast<double>(points_.size());
    cell_m_ = std::max(extent / std::sqrt(n), 1e-9);
    x0_ = x0;
    y0_ = y0;
    nx_ = std::max(1, static_cast<int>(std::floor((x1 - x0) / cell_m_)) + 1);
    ny_ = std::max(1, static_cast<int>(std::floor((y1 - y0) / cell_m_)) + 1);
    start_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_) + 1, 0);
    std::vector<int> cell_of(points_.size());
    for (size_t i = 0; i < points_.size(); ++i) {
      cell_of[i] = cell_index(cell_x(points_[i].x), cell_y(points_[i].y));
      ++start_[static_cast<size_t>(cell_of[i]) + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(points_.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < points_.size(); ++i) order_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = static_cast<int>(i);
  }

  const std::vector<Vec2>& points() const { return points_; }

  // min over the samples of dx·dx + dy·dy (+inf without samples).
  double min_squared_distance(Vec2 p) const {
    double q_min = std::numeric_limits<double>::infinity();
    if (points_.empty()) return q_min;
    const int cx = std::clamp(cell_x(p.x), 0, nx_ - 1), cy = std::clamp(cell_y(p.y), 0, ny_ - 1);
    for (int r = 0;; ++r) {
      const int ax = cx - r, bx = cx + r, ay = cy - r, by = cy + r;
      // the ring's cells (the whole square at r = 0)
      for (int j = std::max(ay, 0); j <= std::min(by, ny_ - 1); ++j) {
        const bool edge_row = j == ay || j == by;
        for (int i = std::max(ax, 0); i <= std::min(bx, nx_ - 1); ++i) {
          if (!edge_row && i != ax && i != bx) continue;
          scan_cell(i, j, p, q_min);
        }
      }
      // every unvisited sample lies outside the visited box [ax, bx] × [ay, by] (in cells)
      double bound = std::numeric_limits<double>::infinity();
      if (ax > 0) bound = std::min(bound, p.x - (x0_ + ax * cell_m_));
      if (bx < nx_ - 1) bound = std::min(bound, (x0_ + (bx + 1) * cell_m_) - p.x);
      if (ay > 0) bound = std::min(bound, p.y - (y0_ + ay * cell_m_));
      if (by < ny_ - 1) bound = std::min(bound, (y0_ + (by + 1) * cell_m_) - p.y);
      if (bound == std::numeric_limits<double>::infinity()) return q_min;  // the whole grid is visited
      if (bound > 0 && bound * bound > q_min * (1.0 + 1e-6)) return q_min;
    }
  }

  // Indices of the samples with dx·dx + dy·dy <= q_max, in increasing order, into `out` (cleared).
  void within_squared_distance(Vec2 p, double q_max, std::vector<int>& out) const {
    out.clear();
    if (points_.empty() || !(q_max >= 0)) return;
    const double reach = std::sqrt(q_max) * (1.0 + 1e-6) + 1e-12;
    const int ax = std::max(0, cell_x(p.x - reach)), bx = std::min(nx_ - 1, cell_x(p.x + reach));
    const int ay = std::max(0, cell_y(p.y - reach)), by = std::min(ny_ - 1, cell_y(p.y + reach));
    for (int j = ay; j <= by; ++j)
      for (int i = ax; i <= bx; ++i) {
        const size_t c = static_cast<size_t>(cell_index(i, j));
        for (int k = start_[c]; k < start_[c + 1]; ++k) {
          const int idx = order_[static_cast<size_t>(k)];
          const Vec2 d{points_[static_cast<size_t>(idx)].x - p.x, points_[static_cast<size_t>(idx)].y - p.y};
          if (d.x * d.x + d.y * d.y <= q_max) out.push_back(idx);
        }
      }
    std::sort(out.begin(), out.end());
  }

 private:
  int cell_x(double x) const {
    const double c = std::floor((x - x0_) / cell_m_);
    return c < -1e9 ? -1000000000 : c > 1e9 ? 1000000000 : static_cast<int>(c);
  }
  int cell_y(double y) const {
    const double c = std::floor((y - y0_) / cell_m_);
    return c < -1e9 ? -1000000000 : c > 1e9 ? 1000000000 : static_cast<int>(c);
  }
  int cell_index(int i, int j) const { return std::clamp(j, 0, ny_ - 1) * nx_ + std::clamp(i, 0, nx_ - 1); }
  void scan_cell(int i, int j, Vec2 p, double& q_min) const {
    const size_t c = static_cast<size_t>(cell_index(i, j));
    for (int k = start_[c]; k < start_[c + 1]; ++k) {
      const Vec2& s = points_[static_cast<size_t>(order_[static_cast<size_t>(k)])];
      const double dx = s.x - p.x, dy = s.y - p.y;
      q_min = std::min(q_min, dx * dx + dy * dy);
    }
  }

  std::vector<Vec2> points_;
  double x0_ = 0, y0_ = 0, cell_m_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;  // CSR: samples of cell c are order_[start_[c] .. start_[c + 1])
  std::vector<int> order_;
};

}  // namespace haptex
