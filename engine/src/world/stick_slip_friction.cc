// Stick/slip friction per contact pair; see stick_slip_friction.h.
#include "world/stick_slip_friction.h"

#include "world/bullet_includes.h"

#include <algorithm>
#include <cmath>

namespace haptex::world_detail {

namespace {

// Bullet's own combination (btManifoldResult::calculateCombinedFriction): product, clamped to ±10.
double combine(double a, double b) { return std::clamp(a * b, -10.0, 10.0); }

// World axes and pivots of multibody joints, computed once per solve: every contact point on a
// link needs those of its whole chain, and each localDirToWorld / localPosToWorld walks the chain
// again. The same calls as without the cache, so the same values.
class JointFrames {
 public:
  void clear() { count_ = 0; }
  // (axis, pivot) of joint j of mb in world.
  void get(const btMultiBody* mb, int j, btVector3& axis, btVector3& pivot) {
    for (int i = 0; i < count_; ++i)
      if (entries_[i].mb == mb && entries_[i].joint == j) {
        axis = entries_[i].axis;
        pivot = entries_[i].pivot;
        return;
      }
    const btMultibodyLink& link = mb->getLink(j);
    axis = link.m_jointType == btMultibodyLink::ePrismatic ? mb->localDirToWorld(j, link.getAxisBottom(0))
                                                           : mb->localDirToWorld(j, link.getAxisTop(0));
    pivot = mb->localPosToWorld(j, -link.m_dVector);
    if (count_ < kMaxEntries) entries_[count_++] = Entry{mb, j, axis, pivot};
  }

 private:
  struct Entry {
    const btMultiBody* mb = nullptr;
    int joint = -1;
    btVector3 axis, pivot;
  };
  static constexpr int kMaxEntries = 16;  // two fingers of three joints fit with room to spare
  Entry entries_[kMaxEntries];
  int count_ = 0;
};

// Velocity (world frame) of the material point of `co` at world point p: a rigid body's
// v + ω × r, a multibody link's sum over its chain of revolute joint rates q̇_j · a_j × (p − o_j)
// (a_j the joint axis, o_j the pivot, both in world) plus the base motion; 0 for anything else
// (static bodies).
btVector3 velocity_at(const btCollisionObject* co, const btVector3& p, JointFrames& frames) {
  if (const btRigidBody* rb = btRigidBody::upcast(co)) {
    return rb->getVelocityInLocalPoint(p - rb->getCenterOfMassPosition());
  }
  if (const btMultiBodyLinkCollider* lc = btMultiBodyLinkCollider::upcast(co)) {
    const btMultiBody* mb = lc->m_multiBody;
    btVector3 v = mb->getBaseVel() + mb->getBaseOmega().cross(p - mb->getBasePos());
    for (int j = lc->m_link; j >= 0; j = mb->getParent(j)) {
      const btMultibodyLink& link = mb->getLink(j);
      const double qd = mb->getJointVel(j);
      if (link.m_jointType == btMultibodyLink::eRevolute) {
        btVector3 axis, pivot;
        frames.get(mb, j, axis, pivot);
        v += qd * axis.cross(p - pivot);
      } else if (link.m_jointType == btMultibodyLink::ePrismatic) {
        btVector3 axis, pivot;
        frames.get(mb, j, axis, pivot);
        v += qd * axis;
      }
    }
    return v;
  }
  return btVector3(0.0, 0.0, 0.0);
}

}  // namespace

void StickSlipFriction::add_body(const btCollisionObject* body, const haptex_body_ref& ref, double mu_static,
                                 double mu_kinetic) {
  // μk above μs counts as μs: a scene built in code that lowers only the static value (a
  // frictionless pad, say) must not gain kinetic friction (the loader never lets μk > μs)
  const double kinetic = std::min(mu_kinetic, mu_static);
  bodies_.push_back(Body{body, ref, mu_static, kinetic});
  if (kinetic != mu_static) active_ = true;
}

int StickSlipFriction::body_index(const btCollisionObject* object) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].object == object) return static_cast<int>(i);
  return -1;
}

int StickSlipFriction::pair_index(int first, int second) const {
  for (size_t k = 0; k < scratch_.size(); ++k)
    if (scratch_[k].first == first && scratch_[k].second == second) return static_cast<int>(k);
  return -1;
}

void StickSlipFriction::before_solve(btDispatcher& dispatcher) {
  if (!active_) return;
  for (Scratch& s : scratch_) {
    s.normal_impulse = s.friction_impulse = s.speed_sum = 0.0;
    s.points = 0;
    s.seen = false;
  }

  // 1. what the last solve left in each pair's points, and the relative speed now
  JointFrames frames;
  const int nm = dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    const btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(i);
    const int n = man->getNumContacts();
    if (n == 0) continue;
    const int i0 = body_index(man->getBody0()), i1 = body_index(man->getBody1());
    if (i0 < 0 || i1 < 0) continue;
    const int first = std::min(i0, i1), second = std::max(i0, i1);
    const double mu_s = combine(bodies_[first].mu_static, bodies_[second].mu_static);
    const double mu_k = combine(bodies_[first].mu_kinetic, bodies_[second].mu_kinetic);
    if (mu_s == mu_k) continue;
    int k = pair_index(first, second);
    if (k < 0) {
      PairState p;
      p.a = bodies_[first].ref;
      p.b = bodies_[second].ref;
      p.mu = mu_s;
      pairs_.push_back(p);
      Scratch s;
      s.first = first;
      s.second = second;
      scratch_.push_back(s);
      k = static_cast<int>(scratch_.size()) - 1;
    }
    Scratch& s = scratch_[static_cast<size_t>(k)];
    s.seen = true;
    s.mu_static = mu_s;
    s.mu_kinetic = mu_k;
    // the normal points from body 1 into body 0; orient it into `first` so that the tangential
    // velocities of the pair's manifolds add up with one sign
    const double sign = man->getBody0() == bodies_[first].object ? 1.0 : -1.0;
    const btCollisionObject* a = bodies_[first].object;
    const btCollisionObject* b = bodies_[second].object;
    for (int j = 0; j < n; ++j) {
      const btManifoldPoint& pt = man->getContactPoint(j);
      const btVector3 nw = sign * pt.m_normalWorldOnB;
      const double len = std::hypot(nw.x(), nw.y());
      if (len > 0.0) {
        const btVector3 p = 0.5 * (pt.getPositionWorldOnA() + pt.getPositionWorldOnB());
        const btVector3 v = velocity_at(a, p, frames) - velocity_at(b, p, frames);
        s.speed_sum += (-v.x() * nw.y() + v.y() * nw.x()) / len;  // along t = z × n
      }
      s.normal_impulse += std::max(0.0, static_cast<double>(pt.getAppliedImpulse()));
      s.friction_impulse += std::hypot(pt.m_appliedImpulseLateral1, pt.m_appliedImpulseLateral2);
      ++s.points;
    }
  }

  // 2. decide, and forget pairs that are no longer in contact
  size_t kept = 0;
  for (size_t k = 0; k < scratch_.size(); ++k) {
    Scratch& s = scratch_[k];
    PairState& p = pairs_[k];
    if (!s.seen) continue;
    const double keep = 1.0 - config_.saturation_tolerance;
    const double speed = s.points > 0 ? std::abs(s.speed_sum / s.points) : 0.0;
    if (!p.slipping) {
      if (s.normal_impulse > 0.0 && s.friction_impulse >= keep * s.mu_static * s.normal_impulse) {
        p.slipping = true;
        ++p.transitions;
      }
    } else {
      const bool saturated = s.normal_impulse > 0.0 && s.friction_impulse >= keep * s.mu_kinetic * s.normal_impulse;
      if (speed < config_.stick_speed_m_s && !saturated) {
        p.slipping = false;
        ++p.transitions;
      }
    }
    p.mu = p.slipping ? s.mu_kinetic : s.mu_static;
    p.tangential_speed_m_s = speed;
    if (kept != k) {
      scratch_[kept] = s;
      pairs_[kept] = p;
    }
    ++kept;
  }
  scratch_.resize(kept);
  pairs_.resize(kept);

  // 3. the coefficient of each pair into all of its points
  for (int i = 0; i < nm; ++i) {
    btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(i);
    const int n = man->getNumContacts();
    if (n == 0) continue;
    const int i0 = body_index(man->getBody0()), i1 = body_index(man->getBody1());
    if (i0 < 0 || i1 < 0) continue;
    const int k = pair_index(std::min(i0, i1), std::max(i0, i1));
    if (k < 0) continue;
    const PairState& p = pairs_[static_cast<size_t>(k)];
    // stick: Bullet's own value from the bodies' (static) coefficients, bit for bit
    const double mu = p.slipping ? p.mu : combine(man->getBody0()->getFriction(), man->getBody1()->getFriction());
    for (int j = 0; j < n; ++j) man->getContactPoint(j).m_combinedFriction = mu;
  }
}

}  // namespace haptex::world_detail
