// Two-contact force closure (Nguyen), the grasp matrix and the friction use.
#include "grasp/grasp_stability.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace haptex {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// always-on check for programming preconditions: abort with file and line
#define HAPTEX_GRASP_CHECK(cond, what)                                                    \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "%s:%d: check failed: %s (%s)\n", __FILE__, __LINE__, #cond, \
                   what);                                                                 \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

bool is_unit_normal(Vec2 n) {
  const double norm = std::hypot(n.x, n.y);
  return std::isfinite(norm) && std::abs(norm - 1.0) <= 1e-6;
}

// angle between two nonzero vectors, in [0, π]; atan2 keeps it accurate near 0 and π
double angle_between(Vec2 a, Vec2 b) {
  const double cross = a.x * b.y - a.y * b.x;
  const double dot = a.x * b.x + a.y * b.y;
  return std::atan2(std::abs(cross), dot);
}

double cross_z(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

TwoContactClosure two_contact_force_closure(const GraspContact& c1, const GraspContact& c2) {
  TwoContactClosure out;
  // reject inputs the angles are not defined for
  if (!is_unit_normal(c1.n_C_W) || !is_unit_normal(c2.n_C_W)) {
    out.message = "contact normal is not a finite unit vector";
    return out;
  }
  if (!(c1.mu >= 0.0) || !(c2.mu >= 0.0)) {
    out.message = "friction coefficient is negative or NaN";
    return out;
  }
  const Vec2 d12{c2.p_WC_m.x - c1.p_WC_m.x, c2.p_WC_m.y - c1.p_WC_m.y};
  const double length_m = std::hypot(d12.x, d12.y);
  if (!std::isfinite(length_m) || length_m <= 0.0) {
    out.message = "contact points coincide or are not finite";
    return out;
  }
  // β_i: inward normal versus the direction to the other contact
  out.beta_rad[0] = angle_between(c1.n_C_W, d12);
  out.beta_rad[1] = angle_between(c2.n_C_W, Vec2{-d12.x, -d12.y});
  const double beta_max_rad = std::max(out.beta_rad[0], out.beta_rad[1]);
  // margin: the tighter of the two cones
  out.margin_rad = std::min(std::atan(c1.mu) - out.beta_rad[0], std::atan(c2.mu) - out.beta_rad[1]);
  out.mu_required = beta_max_rad >= kPi / 2.0 ? kInf : std::tan(beta_max_rad);
  out.force_closure = out.margin_rad > kGraspAngleToleranceRad;
  out.valid = true;
  return out;
}

GraspMatrix grasp_matrix(std::span<const GraspContact> contacts, Vec2 p_WR_m, double rho_m) {
  HAPTEX_GRASP_CHECK(contacts.size() <= static_cast<size_t>(kMaxGraspContacts),
                     "grasp_matrix takes at most kMaxGraspContacts contacts");
  HAPTEX_GRASP_CHECK(rho_m > 0.0, "grasp_matrix needs a characteristic length rho_m > 0");
  const auto k = static_cast<Eigen::Index>(contacts.size());
  GraspMatrix G(3, 2 * k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const GraspContact& c = contacts[static_cast<size_t>(i)];
    const Vec2 r_RC_W{c.p_WC_m.x - p_WR_m.x, c.p_WC_m.y - p_WR_m.y};
    const Vec2 n = c.n_C_W;
    const Vec2 t = contact_tangent_W(c);
    G.col(2 * i) << n.x, n.y, cross_z(r_RC_W, n) / rho_m;
    G.col(2 * i + 1) << t.x, t.y, cross_z(r_RC_W, t) / rho_m;
  }
  return G;
}

ContactForce2 decompose_contact_force(const GraspContact& c, Vec2 f_C_W_N) {
  const Vec2 t = contact_tangent_W(c);
  return ContactForce2{f_C_W_N.x * c.n_C_W.x + f_C_W_N.y * c.n_C_W.y,
                       f_C_W_N.x * t.x + f_C_W_N.y * t.y};
}

double friction_use(const GraspContact& c, double f_n_N, double f_t_N) {
  if (std::isnan(f_n_N) || std::isnan(f_t_N) || std::isnan(c.mu)) return kNaN;
  if (f_n_N <= 0.0) return kNaN;  // unloaded: the ratio is undefined
  if (c.mu <= 0.0) return f_t_N == 0.0 ? 0.0 : kInf;
  return std::abs(f_t_N) / (c.mu * f_n_N);
}

double max_friction_use(std::span<const GraspContact> contacts,
                        std::span<const ContactForce2> forces) {
  if (contacts.size() != forces.size()) return kNaN;
  double worst = kNaN;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const double u = friction_use(contacts[i], forces[i].f_n_N, forces[i].f_t_N);
    if (std::isnan(u)) continue;
    worst = std::isnan(worst) ? u : std::max(worst, u);
  }
  return worst;
}

}  // namespace haptex
