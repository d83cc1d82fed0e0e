// Static and kinetic Coulomb friction with a stick state per contact pair (SCIENCE.md §5.1,
// Karnopp-style), for one Bullet world. Private to engine/src/world/ (it includes Bullet).
//
// Bullet's solver knows one coefficient per contact point (btManifoldPoint::m_combinedFriction,
// set from the PRODUCT of the two bodies' coefficients when the point is made) and no stick
// state. Before every solve, after the collision detection of the same internal step,
// before_solve() decides for each pair of bodies in contact whether it sticks or slips, from what
// the previous solve left in its manifold points, and writes that pair's coefficient into every
// point of its manifolds:
//   stick -> slip  when the previous solve's friction was saturated at μs: Σ|λ_t| >= (1 − ε) μs Σλ_n
//                  with Σλ_n > 0 (the solver could not hold the pair with μs, so it moved);
//   slip -> stick  when the relative tangential speed at the contact is below stick_speed_m_s and
//                  the previous solve's friction was not saturated at μk (the solver stopped the
//                  sliding with less than μk·N: the pair holds again).
//   stick: μ = μs (exactly the value Bullet computes itself), slip: μ = μk.
// λ are the points' applied impulses of the last solve (normal, and lateral in the in-plane
// friction direction); the speed is that of the bodies at the start of the step (the end of the
// last one), at the mean of the pair's points. A pair seen for the first time (or again after it
// separated) starts in stick.
//
// Pair coefficients combine like Bullet's own: μs = clamp(μs_A · μs_B, 10), μk = clamp(μk_A · μk_B,
// 10). A pair with μs == μk is never touched, and when no registered body has μk != μs the model
// does nothing at all, so the default scene (every coefficient 1.0) steps bit for bit as without
// it. Only bodies registered with add_body() take part. No global Bullet callback is used; the
// state lives in this object (one per world). Deterministic: pairs are kept in the order the
// dispatcher lists their manifolds; no pointer value orders anything.
#pragma once

#include <haptex/plugin_abi.h>

#include <vector>

class btCollisionObject;
class btDispatcher;

namespace haptex::world_detail {

struct StickSlipFrictionConfig {
  double stick_speed_m_s = 1e-4;        // Karnopp band: below this relative speed a pair may stick
  double saturation_tolerance = 1e-6;   // friction counts as saturated at (1 − this) · μ · Σλ_n
};

class StickSlipFriction {
 public:
  explicit StickSlipFriction(const StickSlipFrictionConfig& config = {}) : config_(config) {}

  // Registers a body with its static and kinetic coefficients (a kinetic value above the static
  // one counts as the static one). The body's own Bullet friction must be mu_static (Bullet
  // computes the stick coefficient).
  void add_body(const btCollisionObject* body, const haptex_body_ref& ref, double mu_static, double mu_kinetic);

  // True when some registered body has μk != μs (otherwise before_solve() returns at once).
  bool active() const { return active_; }

  // Decides stick/slip for every pair in contact and sets their points' m_combinedFriction.
  void before_solve(btDispatcher& dispatcher);

  // The pairs in contact at the last solve whose coefficients differ (tests, diagnostics).
  struct PairState {
    haptex_body_ref a{};  // the body registered first
    haptex_body_ref b{};
    bool slipping = false;
    double mu = 0.0;                   // the coefficient the last solve used
    double tangential_speed_m_s = 0.0; // |relative tangential speed| the decision saw
    long transitions = 0;              // stick <-> slip changes since the pair made contact
  };
  const std::vector<PairState>& pairs() const { return pairs_; }

 private:
  struct Body {
    const btCollisionObject* object = nullptr;
    haptex_body_ref ref{};
    double mu_static = 0.0;
    double mu_kinetic = 0.0;
  };
  struct Scratch {  // per pair, per solve
    int first = -1, second = -1;  // body indices, first < second
    double mu_static = 0.0, mu_kinetic = 0.0;
    double normal_impulse = 0.0;       // Σλ_n of the last solve [N·s]
    double friction_impulse = 0.0;     // Σ|λ_t| of the last solve [N·s]
    double speed_sum = 0.0;            // Σ relative tangential velocity over the points [m/s]
    int points = 0;
    bool seen = false;
  };

  int body_index(const btCollisionObject* object) const;
  int pair_index(int first, int second) const;

  StickSlipFrictionConfig config_;
  std::vector<Body> bodies_;
  std::vector<PairState> pairs_;
  std::vector<Scratch> scratch_;  // parallel to pairs_
  bool active_ = false;
};

}  // namespace haptex::world_detail
