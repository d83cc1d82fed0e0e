// Friction margin of a grasp under an external wrench such as gravity (SCIENCE §3.3, in the style
// of Yoshikawa & Nagai 1991): how much of the available friction the grasp needs to hold the
// object in equilibrium with bounded normal forces.
//
// Problem. Find the smallest friction μ' for which contact forces exist with
//     G f = −w_ext,   |f_t,i| ≤ μ' f_n,i,   f_min ≤ f_n,i ≤ f_max,
// G the grasp matrix of grasp_stability.h. μ'·f_n is bilinear, so the solver bisects on μ' and
// solves one small feasibility LP per step (a dense phase-1 simplex, no allocation). Each contact
// force is written on its two cone edges, f_i = c_i+ (n_i + μ' t_i) + c_i− (n_i − μ' t_i) with
// c ≥ 0, which makes |f_t| ≤ μ' f_n exact; f_n = c+ + c− gets its bounds through a surplus and
// a slack variable.
//
// Unequal coefficients. The bisection variable is an angle δ taken off every cone: contact i may
// use the half-angle max(0, atan μ_i − δ). The margin is the largest feasible δ. With equal
// coefficients μ (the usual case) this is exactly the problem above: μ_req = tan(atan μ − δ*)
// is the minimal μ', and margin = atan μ − atan μ_req. With unequal ones μ_req is the coefficient
// the most frictional contact needs; the margin is the same angular margin as Nguyen's
// min_i (atan μ_i − β_i).
//
// Infeasible grasps. When the forces are impossible at the actual coefficients the solver keeps
// widening the cones (δ < 0, up to μ' = 1000) so that μ_req still says how much friction would do
// (and margin < 0); if even that fails, μ_req = +∞ and margin = −∞.
#pragma once

#include "grasp/grasp_stability.h"

#include <array>
#include <limits>
#include <span>

namespace haptex {

// An external wrench on the object: force (N, in W) and torque about the reference point R
// (N m, about +z).
struct ObjectWrench {
  Vec2 f_W_N{};
  double tau_R_Nm = 0.0;
};

// Gravity on the object as an external wrench about R: f = m g, τ = (p_WCm − p_WR) × f.
ObjectWrench gravity_wrench(double mass_kg, Vec2 gravity_W_m_s2, Vec2 p_WCm_m, Vec2 p_WR_m);

// Warm start for a sequence of margins of one slowly changing grasp (the exploration evaluates
// each phase's grasp every few ticks). It keeps the last call's final bisection bracket; the next
// call solves the LPs at those two points first, and every bisection point at or below a point
// found feasible (at or above one found infeasible) is then decided without its LP. Feasibility
// is monotone in δ (eroded cones are nested), and the bisection only ever asks about points of
// its own grid, so the answer, the forces and the bracket are those of the cold bisection — as
// long as the LP's own answer is monotone on that grid, i.e. its rounding-level uncertainty
// about feasibility (~1e-11 rad) stays below the grid spacing (the tolerance). Only a call with
// the same tolerance, the same largest cone and the same starting bracket uses the points.
struct FrictionMarginWarmStart {
  bool valid = false;
  bool root_feasible = true;  // the bisection started from [0, atan μ_max] (else [δ_min, 0])
  double alpha_max_rad = 0.0;
  double tolerance_rad = 0.0;
  double lo_rad = 0.0;  // the last call's final bracket
  double hi_rad = 0.0;
};

struct FrictionMarginOptions {
  double f_min_N = 0.0;  // lower bound on every normal force; [0, f_max_N]
  double f_max_N = std::numeric_limits<double>::infinity();  // upper bound; (0, ∞]
  Vec2 p_WR_m{};         // reference point of the torques (the one w_ext's torque is about), in W
  double rho_m = 0.02;   // characteristic length scaling the torque row (conditioning only;
                         // the answer does not depend on it); > 0
  double tolerance_rad = 1e-12;  // bisection stops when the bracket on δ is this narrow; > 0
  // optional warm start (read, then overwritten with this call's bracket); use it only with a
  // tolerance well above 1e-11 rad (see FrictionMarginWarmStart)
  FrictionMarginWarmStart* warm_start = nullptr;
  // Predict δ* by the secant of the LP's phase-1 infeasibility and solve the bisection's final
  // cell around the prediction first (friction_margin.cc): the same answer, forces and bracket,
  // bit for bit, as the plain bisection (false), in fewer LPs (11 instead of about 18 per margin
  // in the ridge exploration).
  bool predict = true;
};

struct FrictionMargin {
  bool valid = false;        // false: bad input or options (message says which)
  const char* message = "";  // static text, empty when valid
  // Equilibrium is possible with the actual coefficients (margin_rad ≥ 0).
  bool feasible = false;
  // Smallest friction needed (see the header comment); > μ when infeasible; +∞ when no friction
  // suffices (for example the normal-force bounds cannot balance the wrench).
  double mu_required = std::numeric_limits<double>::quiet_NaN();
  // Angular friction margin δ*, rad: atan μ − atan μ_req for equal coefficients; < 0 when
  // infeasible; −∞ when no friction suffices.
  double margin_rad = std::numeric_limits<double>::quiet_NaN();
  // Contact forces found at μ_req (one per contact, in input order): an equilibrium that uses
  // the least friction. NaN when no friction suffices.
  int num_contacts = 0;
  std::array<ContactForce2, kMaxGraspContacts> forces{};
  int lp_solves = 0;  // feasibility LPs solved
};

// Friction margin of `contacts` (1 ≤ k ≤ kMaxGraspContacts) holding the object against w_ext.
// Never throws, never allocates.
FrictionMargin friction_margin(std::span<const GraspContact> contacts, const ObjectWrench& w_ext,
                               const FrictionMarginOptions& options = {});

}  // namespace haptex
