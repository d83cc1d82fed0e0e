// Planar grasp stability: pure logic over contact points, no physics (SCIENCE.md §3).
//
// What is here:
//  - GraspContact, the planar contact the stability measures read: point, inward normal, μ.
//  - The two-contact force-closure test of Nguyen with its angular margin (phase 1: finger and
//    finger; phases 2 and 3: finger and palm), SCIENCE §3.2.
//  - The grasp matrix G (3 × 2k) with a characteristic length ρ for the torque row, §3.1.
//  - The phase-ending hysteresis thresholds m_start / m_stop, §3.4.
//  - The measured friction use u = |f_t| / (μ f_n), §3.4.
// The Ferrari–Canny ε is in grasp/epsilon_quality.h, the friction margin under an external wrench
// (gravity) in grasp/friction_margin.h.
//
// Conventions (as in plugin_abi.h). World frame W: x right, y up (away from the palm), z out of
// the hand plane. A planar wrench is [f_x (N), f_y (N), τ_z (N m)], the torque taken about a
// reference point R that the caller chooses (the object's centre, say); in G and in the quality
// measures the torque entry is divided by ρ so that all three entries are in newtons. The contact
// tangent is t_C_W = (−n.y, n.x), the inward normal turned +90° about z. A contact force is
// f_C_W = f_n n_C_W + f_t t_C_W with f_n ≥ 0 pressing the object.
//
// Nothing here throws or allocates: results carry a `valid` flag and a static message, so the
// functions are safe to call inside the tick loop (STYLE habits 9 and 12). Violated programming
// preconditions (more than kMaxGraspContacts contacts for G, ρ ≤ 0) abort with file and line.
#pragma once

#include "core/scene.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <span>

namespace haptex {

// The most contacts one grasp evaluation takes: two fingertips plus two palm contacts (the
// corners of a box face resting on the palm). Keeps every buffer fixed-size.
inline constexpr int kMaxGraspContacts = 4;

// Two normals or two angles closer than this count as equal: a force-closure test reports
// closure only when its margin exceeds it, so that marginal configurations (margin exactly 0 in
// exact arithmetic) are not reported as closure by rounding.
inline constexpr double kGraspAngleToleranceRad = 1e-12;

// One planar contact between the object and a finger or the palm.
struct GraspContact {
  Vec2 p_WC_m{};         // contact point C in W, m
  Vec2 n_C_W{0.0, 1.0};  // inward unit normal at C (pointing INTO the object), in W; |n| = 1
  double mu = 1.0;       // Coulomb friction coefficient at C; [0, ∞)
};

// Tangent of a contact: the inward normal rotated +90° about z, t_C_W = (−n.y, n.x).
inline Vec2 contact_tangent_W(const GraspContact& c) { return Vec2{-c.n_C_W.y, c.n_C_W.x}; }

// Hysteresis on a grasp margin (SCIENCE §3.4 [A]): a grasp is accepted for starting a new phase
// only when its margin is at least start_margin_rad, and a running phase ends for instability
// only when its margin drops below stop_margin_rad. A NaN margin is never accepted and never
// counts as lost (callers validate their inputs).
struct GraspHysteresis {
  double start_margin_rad = deg_to_rad(10.0);  // m_start; > stop_margin_rad
  double stop_margin_rad = deg_to_rad(5.0);    // m_stop; may be negative (then a phase only ends
                                               // once the friction cone is already left)
  bool accepts(double margin_rad) const { return margin_rad >= start_margin_rad; }
  bool lost(double margin_rad) const { return margin_rad < stop_margin_rad; }
};

// ------------------------------------------------------------------ two-contact force closure

// Result of Nguyen's two-contact test.
struct TwoContactClosure {
  bool valid = false;        // false: the contacts coincide, or a normal is not a finite unit
                             // vector (then every number below is NaN and message says which)
  const char* message = "";  // static text, empty when valid
  bool force_closure = false;  // margin_rad > kGraspAngleToleranceRad
  // β_i: angle between the inward normal n_i and the direction from p_i to the other contact,
  // rad, in [0, π].
  std::array<double, 2> beta_rad{std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::quiet_NaN()};
  // Angular margin m = min_i (atan μ_i − β_i), rad; with equal coefficients this is
  // atan μ − max(β₁, β₂). Negative when the grasp is not force closure.
  double margin_rad = std::numeric_limits<double>::quiet_NaN();
  // Friction needed for closure, μ_req = tan(max β_i); +∞ when max β_i ≥ π/2 (no friction
  // suffices). With equal coefficients, margin_rad = atan μ − atan μ_req.
  double mu_required = std::numeric_limits<double>::quiet_NaN();
};

// Nguyen's test: a two-contact frictional planar grasp is force closure iff the segment p₁p₂
// lies strictly inside both friction cones. Works for finger–finger and finger–palm grasps alike.
// Never throws; an invalid input gives valid = false.
TwoContactClosure two_contact_force_closure(const GraspContact& c1, const GraspContact& c2);

// ------------------------------------------------------------------ grasp matrix

// G is 3 × 2k (k ≤ kMaxGraspContacts) and never allocates.
using GraspMatrix =
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, 2 * kMaxGraspContacts>;

// Grasp matrix G for contacts C_i with torques about the reference point p_WR_m (m, in W),
// the torque row divided by rho_m. For contact i, with r_i = p_WC_i − p_WR:
//   column 2i   = [n_i;  (r_i × n_i)_z / ρ]   (normal force f_n,i, N)
//   column 2i+1 = [t_i;  (r_i × t_i)_z / ρ]   (tangential force f_t,i, N)
// so G f = [f_x, f_y, τ_z/ρ] of the total contact wrench on the object. Equilibrium with an
// external wrench w_ext (same layout, same ρ) is G f = −w_ext.
// @pre contacts.size() ≤ kMaxGraspContacts and rho_m > 0 (aborts with file and line otherwise).
GraspMatrix grasp_matrix(std::span<const GraspContact> contacts, Vec2 p_WR_m, double rho_m);

// ------------------------------------------------------------------ measured friction use

// A measured contact force split along the contact's normal and tangent.
struct ContactForce2 {
  double f_n_N = std::numeric_limits<double>::quiet_NaN();  // along n_C_W; > 0 presses
  double f_t_N = std::numeric_limits<double>::quiet_NaN();  // along t_C_W, signed
};

// Splits f_C_W_N (force on the object at C, N, in W) into normal and tangential components.
ContactForce2 decompose_contact_force(const GraspContact& c, Vec2 f_C_W_N);

// Friction use u = |f_t| / (μ f_n) (SCIENCE §3.4): 0 = no tangential load, 1 = at the cone edge
// (slip imminent), > 1 = outside the cone. NaN when f_n ≤ 0 (the contact carries no normal load,
// so the ratio is undefined) or an input is NaN; for μ = 0 it is 0 when f_t = 0 and +∞ otherwise.
double friction_use(const GraspContact& c, double f_n_N, double f_t_N);

// The largest friction use over a grasp's contacts, forces given per contact in the same order.
// NaN entries (unloaded contacts) are skipped; NaN when every entry is NaN or the grasp is empty.
// @pre forces.size() == contacts.size() (otherwise NaN).
double max_friction_use(std::span<const GraspContact> contacts,
                        std::span<const ContactForce2> forces);

}  // namespace haptex
