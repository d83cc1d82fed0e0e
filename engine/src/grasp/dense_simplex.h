// A tiny dense simplex (phase 1 only) for the friction-margin feasibility problems: is there an
// x ≥ 0 with A x = b? Fixed-capacity Eigen storage, so it never allocates. Internal to grasp.
#pragma once

#include <Eigen/Core>

namespace haptex {

inline constexpr int kSimplexMaxRows = 12;
inline constexpr int kSimplexMaxCols = 20;

using SimplexMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSimplexMaxRows,
                  kSimplexMaxCols>;
using SimplexRhs = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kSimplexMaxRows, 1>;
using SimplexSolution =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kSimplexMaxCols, 1>;

struct SimplexResult {
  bool feasible = false;
  // Phase-1 optimum: sum of the artificial variables at the end, in the units of b. 0 when
  // feasible (up to the tolerance).
  double infeasibility = 0.0;
  int iterations = 0;
  bool iteration_limit = false;  // true if the pivoting stopped early (should never happen)
};

// Phase 1 of the simplex method with Bland's rule (no cycling): minimises the sum of one
// artificial variable per row. b is scaled to unit size internally; feasible when the remaining
// infeasibility is ≤ 1e-12 × max(|b|). On return *x holds a basic feasible point when feasible.
// @pre A.rows() == b.rows() ≤ kSimplexMaxRows, A.cols() ≤ kSimplexMaxCols.
SimplexResult find_nonnegative_solution(const SimplexMatrix& A, const SimplexRhs& b,
                                        SimplexSolution* x);

}  // namespace haptex
