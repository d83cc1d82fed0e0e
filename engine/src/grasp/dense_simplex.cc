// Phase-1 dense simplex on a fixed-capacity tableau.
#include "grasp/dense_simplex.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptex {
namespace {

constexpr double kPivotTolerance = 1e-11;
constexpr double kFeasibilityTolerance = 1e-12;

// row length of the tableau: [A | I | b], padded to an even count
constexpr int kTableauStride = (kSimplexMaxCols + kSimplexMaxRows + 1 + 1) / 2 * 2;

}  // namespace

SimplexResult find_nonnegative_solution(const SimplexMatrix& A, const SimplexRhs& b,
                                        SimplexSolution* x) {
  SimplexResult result;
  const Eigen::Index m = A.rows();
  const Eigen::Index n = A.cols();
  x->setZero(n);

  // scale the right-hand side to unit size
  double b_scale = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) b_scale = std::max(b_scale, std::abs(b(i)));
  if (b_scale == 0.0) {  // x = 0 solves A x = 0
    result.feasible = true;
    return result;
  }

  // tableau [A | I | b] with rows flipped so that b >= 0; last row holds the reduced costs.
  // Row-major and contiguous (each pivot works on whole rows); every entry gets exactly the
  // arithmetic of the former Eigen expressions (T.row(i) -= f * T.row(leave) and so on), so the
  // pivot sequence and the basis are bit for bit the same.
  const Eigen::Index rhs = n + m;
  const Eigen::Index width = n + m + 1;
  alignas(16) double T[kSimplexMaxRows + 1][kTableauStride];
  for (Eigen::Index i = 0; i <= m; ++i)
    for (Eigen::Index j = 0; j < width; ++j) T[i][j] = 0.0;
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1, Eigen::ColMajor, kSimplexMaxRows, 1> basis(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double sign = b(i) < 0.0 ? -1.0 : 1.0;
    for (Eigen::Index j = 0; j < n; ++j) T[i][j] = sign * A(i, j);
    T[i][n + i] = 1.0;
    T[i][rhs] = sign * b(i) / b_scale;
    basis(i) = n + i;
  }
  // phase-1 cost: the sum of the artificials, priced out of the starting basis
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < width; ++j) T[m][j] -= T[i][j];
  for (Eigen::Index i = 0; i < m; ++i) T[m][n + i] = 0.0;

  // pivot with Bland's rule until no reduced cost is negative
  const int max_iterations = 50 * static_cast<int>(n + m + 1);
  for (;;) {
    Eigen::Index enter = -1;
    for (Eigen::Index j = 0; j < n + m; ++j) {
      if (T[m][j] < -kPivotTolerance) {
        enter = j;
        break;
      }
    }
    if (enter < 0) break;
    if (result.iterations >= max_iterations) {
      result.iteration_limit = true;
      break;
    }
    Eigen::Index leave = -1;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < m; ++i) {
      if (T[i][enter] > kPivotTolerance) {
        // smallest ratio; ties go to the smallest basic variable index (Bland)
        const double ratio = T[i][rhs] / T[i][enter];
        if (leave < 0 || ratio < best_ratio - 1e-15) {
          leave = i;
          best_ratio = ratio;
        } else if (ratio <= best_ratio + 1e-15 && basis(i) < basis(leave)) {
          leave = i;
          best_ratio = std::min(best_ratio, ratio);
        }
      }
    }
    if (leave < 0) break;  // unbounded direction: cannot happen in phase 1 (cost bounded below)
    // pivot on (leave, enter)
    double* const pivot_row = T[leave];
    const double pivot = pivot_row[enter];
    for (Eigen::Index j = 0; j < width; ++j) pivot_row[j] /= pivot;
    for (Eigen::Index i = 0; i <= m; ++i) {
      if (i == leave) continue;
      const double f = T[i][enter];
      if (f == 0.0) continue;
      double* const row = T[i];
      for (Eigen::Index j = 0; j < width; ++j) row[j] -= f * pivot_row[j];
    }
    basis(leave) = enter;
    ++result.iterations;
  }

  // recompute the final basic solution from the original data: near degenerate grasps the
  // tableau pivots on small elements and its right-hand side and objective pick up rounding
  // errors far above the tolerance (seen: a 1e-8 infeasibility reported as 0)
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               kSimplexMaxRows, kSimplexMaxRows>;
  Square B = Square::Zero(m, m);
  SimplexRhs b_signed(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double sign = b(i) < 0.0 ? -1.0 : 1.0;
    b_signed(i) = sign * b(i) / b_scale;
    for (Eigen::Index r = 0; r < m; ++r) {
      const double row_sign = b(r) < 0.0 ? -1.0 : 1.0;
      B(r, i) = basis(i) < n ? row_sign * A(r, basis(i)) : (basis(i) - n == r ? 1.0 : 0.0);
    }
  }
  const Eigen::FullPivLU<Square> lu(B);
  const SimplexRhs x_basic = lu.solve(b_signed);
  const double residual = (B * x_basic - b_signed).lpNorm<Eigen::Infinity>();

  // feasible: basic values nonnegative, artificials zero, the solve exact
  double infeasibility = 0.0;
  bool negative = false;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (basis(i) >= n) infeasibility += std::abs(x_basic(i));
    if (x_basic(i) < -kFeasibilityTolerance) negative = true;
  }
  result.infeasibility = infeasibility * b_scale;
  result.feasible = !result.iteration_limit && lu.isInvertible() && !negative &&
                    residual <= kFeasibilityTolerance && infeasibility <= kFeasibilityTolerance;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (basis(i) < n) (*x)(basis(i)) = std::max(0.0, x_basic(i)) * b_scale;
  }
  return result;
}

}  // namespace haptex
