// Friction margin under an external wrench: bisection over the cone erosion δ with one
// feasibility LP per step.
#include "grasp/friction_margin.h"

#include "grasp/dense_simplex.h"

#include <algorithm>
#include <cmath>

namespace haptex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// widest cone tried when the grasp is infeasible at the actual friction: μ' = 1000 (wider
// cones make the edge columns too badly scaled for the simplex; a grasp that needs more friction
// than that is reported as needing infinite friction)
const double kWidestHalfAngleRad = std::atan(1e3);

struct LpProblem {
  std::span<const GraspContact> contacts;
  GraspMatrix G;
  Eigen::Vector3d minus_w_ext;  // −w_ext with the torque divided by ρ
  double f_min_N = 0.0;
  double f_max_N = kInf;
  std::array<double, kMaxGraspContacts> alpha_rad{};  // atan μ_i
};

struct LpOutcome {
  bool feasible = false;
  bool has_forces = true;  // false: feasibility inferred from a solved point, forces not known
  std::array<ContactForce2, kMaxGraspContacts> forces{};
  double infeasibility = 0.0;  // the phase-1 optimum (N): 0 when feasible, growing with δ past δ*
};

// feasibility at erosion δ: variables [c+_i, c−_i]_i, (surplus_i), (slack_i). With f_min = 0
// (the exploration's case) the rows f_n ≥ f_min are implied by c ≥ 0 and left out: the same
// feasible set in a 3 + k-row LP instead of 3 + 2k rows (fewer pivots, a smaller basis to check).
LpOutcome feasible_at(const LpProblem& p, double delta_rad) {
  const auto k = static_cast<Eigen::Index>(p.contacts.size());
  const bool bounded = std::isfinite(p.f_max_N);
  const bool floored = p.f_min_N > 0.0;
  const Eigen::Index floor_rows = floored ? k : 0;
  const Eigen::Index rows = 3 + floor_rows + (bounded ? k : 0);
  const Eigen::Index cols = 2 * k + floor_rows + (bounded ? k : 0);
  SimplexMatrix A = SimplexMatrix::Zero(rows, cols);
  SimplexRhs b = SimplexRhs::Zero(rows);
  std::array<double, kMaxGraspContacts> mu_eff{};

  for (Eigen::Index i = 0; i < k; ++i) {
    // the eroded cone of contact i and its two edge columns
    const double half_angle =
        std::clamp(p.alpha_rad[static_cast<size_t>(i)] - delta_rad, 0.0, kWidestHalfAngleRad);
    const double mu = std::tan(half_angle);
    mu_eff[static_cast<size_t>(i)] = mu;
    A.block(0, 2 * i, 3, 1) = p.G.col(2 * i) + mu * p.G.col(2 * i + 1);
    A.block(0, 2 * i + 1, 3, 1) = p.G.col(2 * i) - mu * p.G.col(2 * i + 1);
    // f_min ≤ c+ + c−  (surplus)
    if (floored) {
      A(3 + i, 2 * i) = 1.0;
      A(3 + i, 2 * i + 1) = 1.0;
      A(3 + i, 2 * k + i) = -1.0;
      b(3 + i) = p.f_min_N;
    }
    // c+ + c− ≤ f_max  (slack)
    if (bounded) {
      const Eigen::Index row = 3 + floor_rows + i;
      A(row, 2 * i) = 1.0;
      A(row, 2 * i + 1) = 1.0;
      A(row, 2 * k + floor_rows + i) = 1.0;
      b(row) = p.f_max_N;
    }
  }
  b.head(3) = p.minus_w_ext;

  SimplexSolution x;
  const SimplexResult r = find_nonnegative_solution(A, b, &x);
  LpOutcome out;
  out.feasible = r.feasible;
  out.infeasibility = r.infeasibility;
  if (r.feasible) {
    for (Eigen::Index i = 0; i < k; ++i) {
      const double c_plus = x(2 * i);
      const double c_minus = x(2 * i + 1);
      out.forces[static_cast<size_t>(i)] =
          ContactForce2{c_plus + c_minus, mu_eff[static_cast<size_t>(i)] * (c_plus - c_minus)};
    }
  }
  return out;
}

}  // namespace

ObjectWrench gravity_wrench(double mass_kg, Vec2 gravity_W_m_s2, Vec2 p_WCm_m, Vec2 p_WR_m) {
  const Vec2 f{mass_kg * gravity_W_m_s2.x, mass_kg * gravity_W_m_s2.y};
  const double rx = p_WCm_m.x - p_WR_m.x;
  const double ry = p_WCm_m.y - p_WR_m.y;
  return ObjectWrench{f, rx * f.y - ry * f.x};
}

FrictionMargin friction_margin(std::span<const GraspContact> contacts, const ObjectWrench& w_ext,
                               const FrictionMarginOptions& options) {
  FrictionMargin out;
  // validate without aborting: this runs inside the tick loop
  if (contacts.empty() || contacts.size() > static_cast<size_t>(kMaxGraspContacts)) {
    out.message = "expected 1 to kMaxGraspContacts (4) contacts";
    return out;
  }
  if (!(options.f_min_N >= 0.0) || !(options.f_max_N >= options.f_min_N) ||
      !(options.f_max_N > 0.0) || !std::isfinite(options.f_min_N)) {
    out.message = "normal-force bounds must satisfy 0 <= f_min_N <= f_max_N, f_max_N > 0";
    return out;
  }
  if (!(options.rho_m > 0.0) || !std::isfinite(options.rho_m) || !(options.tolerance_rad > 0.0)) {
    out.message = "rho_m and tolerance_rad must be finite and > 0";
    return out;
  }
  if (!std::isfinite(w_ext.f_W_N.x) || !std::isfinite(w_ext.f_W_N.y) ||
      !std::isfinite(w_ext.tau_R_Nm)) {
    out.message = "external wrench is not finite";
    return out;
  }
  LpProblem p;
  p.contacts = contacts;
  double alpha_max_rad = 0.0;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const GraspContact& c = contacts[i];
    const double norm = std::hypot(c.n_C_W.x, c.n_C_W.y);
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6 || !(c.mu >= 0.0) ||
        !std::isfinite(c.p_WC_m.x) || !std::isfinite(c.p_WC_m.y)) {
      out.message = "contact has a non-unit normal, a non-finite point or mu < 0 / NaN";
      return out;
    }
    p.alpha_rad[i] = std::atan(c.mu);  // atan(+inf) = π/2 is fine
    alpha_max_rad = std::max(alpha_max_rad, p.alpha_rad[i]);
  }
  p.G = grasp_matrix(contacts, options.p_WR_m, options.rho_m);
  p.minus_w_ext = -Eigen::Vector3d(w_ext.f_W_N.x, w_ext.f_W_N.y, w_ext.tau_R_Nm / options.rho_m);
  p.f_min_N = options.f_min_N;
  p.f_max_N = options.f_max_N;
  out.valid = true;
  out.num_contacts = static_cast<int>(contacts.size());

  // Feasibility at δ through what is already known: every δ at or below a solved feasible point
  // is feasible, every δ at or above a solved infeasible one is not. Without a warm start the
  // bisection never asks about such a point (except δ = α_max = 0, the same LP as δ = 0), so
  // this changes nothing; with one, the warm points decide the bisection's path down to their
  // bracket (FrictionMarginWarmStart).
  double known_feasible_rad = -kInf;  // largest δ solved feasible, with its outcome
  LpOutcome known_feasible_outcome;
  double known_infeasible_rad = kInf;  // smallest δ solved infeasible
  // the two smallest δ solved infeasible and their phase-1 infeasibility (for the prediction)
  double infeasible_rad[2] = {kInf, kInf}, infeasible_h[2] = {0.0, 0.0};
  int num_infeasible = 0;
  auto solve = [&](double delta_rad) {
    LpOutcome o;
    if (delta_rad == known_feasible_rad) return known_feasible_outcome;
    if (delta_rad < known_feasible_rad) {
      o.feasible = true;
      o.has_forces = false;  // solved below if this point ends as lo
      return o;
    }
    if (delta_rad >= known_infeasible_rad) return o;
    ++out.lp_solves;
    o = feasible_at(p, delta_rad);
    if (o.feasible) {
      known_feasible_rad = delta_rad;
      known_feasible_outcome = o;
    } else {
      known_infeasible_rad = delta_rad;
      // (the two smallest infeasible points, for the prediction below)
      if (num_infeasible == 0 || delta_rad < infeasible_rad[0]) {
        infeasible_rad[1] = infeasible_rad[0];
        infeasible_h[1] = infeasible_h[0];
        infeasible_rad[0] = delta_rad;
        infeasible_h[0] = o.infeasibility;
        num_infeasible = std::min(num_infeasible + 1, 2);
      }
    }
    return o;
  };
  FrictionMarginWarmStart* const warm = options.warm_start;
  const bool warm_usable = warm != nullptr && warm->valid && warm->tolerance_rad == options.tolerance_rad &&
                           warm->alpha_max_rad == alpha_max_rad;
  // the last bracket's points, when they are points of the bisection about to run
  auto probe_warm = [&](bool root_feasible) {
    if (!warm_usable || warm->root_feasible != root_feasible) return;
    solve(warm->lo_rad);
    if (warm->hi_rad != warm->lo_rad) solve(warm->hi_rad);
  };

  // bracket δ*: feasible at lo, infeasible at hi
  double lo_rad = 0.0;
  double hi_rad = 0.0;
  bool root_feasible = true;
  probe_warm(true);  // points of [0, α_max]: they decide δ = 0 only when one is feasible
  LpOutcome at_lo = solve(0.0);
  if (at_lo.feasible) {
    const LpOutcome frictionless = solve(alpha_max_rad);
    if (frictionless.feasible) {  // no friction needed at all
      lo_rad = hi_rad = alpha_max_rad;
      at_lo = frictionless;
    } else {
      hi_rad = alpha_max_rad;
    }
  } else {
    root_feasible = false;
    probe_warm(false);
    lo_rad = alpha_max_rad - kWidestHalfAngleRad;
    at_lo = solve(lo_rad);
    if (!at_lo.feasible) {  // no friction suffices
      out.feasible = false;
      out.mu_required = kInf;
      out.margin_rad = -kInf;
      for (auto& f : out.forces) f = ContactForce2{};
      if (warm) warm->valid = false;
      return out;
    }
    hi_rad = 0.0;
  }

  // Prediction, then the bisection. The phase-1 infeasibility h(δ) of the LP is 0 up to δ* and
  // grows about linearly past it, so the secant through the two smallest infeasible points
  // predicts δ*. The bisection's final cell around the prediction (its midpoints computed as the
  // bisection computes them) is solved at both ends: when its lower end is feasible and its upper
  // end infeasible, the bisection below decides every one of its points from those two (the
  // known-point rule above) and ends in that cell, so the answer is the plain bisection's, bit
  // for bit; a wrong prediction only adds its LPs, and its infeasible end feeds the next secant.
  // (11 LPs per margin instead of about 18 in the ridge exploration.)
  int predictions = 0;
  double predicted_from = kInf;  // the smallest infeasible point the last prediction used
  auto predict = [&]() {
    while (options.predict && predictions < 6 && num_infeasible == 2 && infeasible_rad[0] != predicted_from) {
      const double d0 = infeasible_rad[0], d1 = infeasible_rad[1], h0 = infeasible_h[0], h1 = infeasible_h[1];
      predicted_from = d0;
      ++predictions;
      if (!(h1 > h0) || !(h0 > 0.0) || !(d1 > d0)) return;
      const double predicted = d0 - h0 * (d1 - d0) / (h1 - h0);
      if (!(predicted > lo_rad && predicted < hi_rad)) return;
      double a = lo_rad, b = hi_rad;  // the bisection's path to `predicted`
      while (b - a > options.tolerance_rad) {
        const double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;
        (mid < predicted ? a : b) = mid;
      }
      if (!solve(a).feasible) continue;  // δ* below the cell: a new, closer infeasible point
      solve(b);                          // infeasible: the cell holds δ*; feasible: δ* lies above it
      return;
    }
  };

  // bisect on δ, keeping the forces of the feasible end
  while (hi_rad - lo_rad > options.tolerance_rad) {
    predict();
    const double mid_rad = 0.5 * (lo_rad + hi_rad);
    if (mid_rad <= lo_rad || mid_rad >= hi_rad) break;  // bracket at rounding level
    const LpOutcome at_mid = solve(mid_rad);
    if (at_mid.feasible) {
      lo_rad = mid_rad;
      at_lo = at_mid;
    } else {
      hi_rad = mid_rad;
    }
  }
  if (!at_lo.has_forces) {  // lo was decided by a warm point: its forces come from its own LP
    ++out.lp_solves;
    at_lo = feasible_at(p, lo_rad);
  }
  if (warm) *warm = FrictionMarginWarmStart{true, root_feasible, alpha_max_rad, options.tolerance_rad, lo_rad, hi_rad};

  out.margin_rad = lo_rad;
  out.feasible = lo_rad >= 0.0;
  out.mu_required = std::tan(std::clamp(alpha_max_rad - lo_rad, 0.0, kPi / 2.0));
  for (size_t i = 0; i < kMaxGraspContacts; ++i) {
    out.forces[i] = i < contacts.size() ? at_lo.forces[i] : ContactForce2{};
  }
  return out;
}

}  // namespace haptex
