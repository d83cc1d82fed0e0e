#include "world/bullet_setup.h"

#include <haptex/plugin_abi.h>

#include <algorithm>

namespace haptex::world_detail {

namespace {
constexpr int kGroupPalm = 1 << 6;
constexpr int kGroupObject = 1 << 7;
constexpr int kGroupFinger[HAPTEX_NUM_FINGERS] = {1 << 8, 1 << 9};
}  // namespace

CollisionFilter collision_filter(bool filtered, BodyRole role, int finger, int /*link*/) {
  if (!filtered) {  // as addRigidBody / addCollisionObject without groups
    if (role == BodyRole::palm) {
      return {btBroadphaseProxy::StaticFilter, btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter};
    }
    return {btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter};
  }
  switch (role) {
    case BodyRole::palm:
      return {kGroupPalm, kGroupObject};
    case BodyRole::object:
      return {kGroupObject, kGroupPalm | kGroupFinger[0] | kGroupFinger[1]};
    case BodyRole::link:
      return {kGroupFinger[finger], kGroupObject | kGroupFinger[1 - finger]};
  }
  return {};
}

double aabb_growth_m(const btCollisionWorld& world) {
  const auto* dispatcher = static_cast<const btCollisionDispatcher*>(world.getDispatcher());
  if (!(dispatcher->getDispatcherFlags() & btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD))
    return gContactBreakingThreshold;  // every manifold then uses the global itself
  double b_max = 0.0;
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    // btCollisionDispatcher::getNewManifold: b = min over the pair of this, so the max bounds it.
    b_max = std::max(b_max, static_cast<double>(
                                objects[i]->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold)));
  }
  return b_max;
}

void update_aabbs(btCollisionWorld& world, double growth_m) {
  const btVector3 growth(growth_m, growth_m, growth_m);
  btBroadphaseInterface* broadphase = world.getBroadphase();
  btDispatcher* dispatcher = world.getDispatcher();
  const bool continuous = world.getDispatchInfo().m_useContinuous;
  btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    btCollisionObject* co = objects[i];
    if (!world.getForceUpdateAllAabbs() && !co->isActive()) continue;
    btVector3 lo, hi;
    co->getCollisionShape()->getAabb(co->getWorldTransform(), lo, hi);
    lo -= growth;
    hi += growth;
    if (continuous && co->getInternalType() == btCollisionObject::CO_RIGID_BODY && !co->isStaticOrKinematicObject()) {
      btVector3 lo2, hi2;  // as Bullet: also cover the predicted pose
      co->getCollisionShape()->getAabb(co->getInterpolationWorldTransform(), lo2, hi2);
      lo.setMin(lo2 - growth);
      hi.setMax(hi2 + growth);
    }
    if (co->isStaticObject() || (hi - lo).length2() < btScalar(1e12)) {
      broadphase->setAabb(co->getBroadphaseHandle(), lo, hi, dispatcher);
    } else {
      world.updateSingleAabb(co);  // Bullet's own handling of an exploded body
    }
  }
}

CullingDispatcher::CullingDispatcher(btCollisionConfiguration* config, bool cull)
    : btCollisionDispatcher(config), cull_(cull) {
  setNearCallback(&CullingDispatcher::near_callback);
  scratch_.reserve(8);
}

void CullingDispatcher::near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                                      const btDispatcherInfo& info) {
  auto& self = static_cast<CullingDispatcher&>(dispatcher);
  if (self.cull_) {
    const btBroadphaseProxy& a = *pair.m_pProxy0;
    const btBroadphaseProxy& b = *pair.m_pProxy1;
    if (!TestAabbAgainstAabb2(a.m_aabbMin, a.m_aabbMax, b.m_aabbMin, b.m_aabbMax)) {
      if (pair.m_algorithm == nullptr) return;  // never came close: nothing to refresh
      self.scratch_.resize(0);
      pair.m_algorithm->getAllContactManifolds(self.scratch_);
      bool has_points = false;
      for (int i = 0; i < self.scratch_.size(); ++i) has_points = has_points || self.scratch_[i]->getNumContacts() > 0;
      if (!has_points) return;
    }
  }
  ++self.narrowphase_pairs_;
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

namespace {
// Bullet's MyPairIndeSortPredicate: descending by (uid0, uid1).
struct PairIndexOrder {
  bool operator()(const DeterministicPairCache::PairIndex& a, const DeterministicPairCache::PairIndex& b) const {
    return a.uid0 > b.uid0 || (a.uid0 == b.uid0 && a.uid1 > b.uid1);
  }
};
}  // namespace

void DeterministicPairCache::processAllOverlappingPairs(btOverlapCallback* callback, btDispatcher* dispatcher,
                                                        const btDispatcherInfo& info) {
  if (!info.m_deterministicOverlappingPairs) {
    processAllOverlappingPairs(callback, dispatcher);
    return;
  }
  // As btHashedOverlappingPairCache::processAllOverlappingPairs (3.24), with a kept array.
  btBroadphasePairArray& pairs = getOverlappingPairArray();
  if (pairs.size() > indices_.capacity()) indices_.reserve(2 * pairs.size());  // rarely, doubling
  indices_.resize(pairs.size());
  for (int i = 0; i < indices_.size(); ++i) {
    const btBroadphasePair& p = pairs[i];
    indices_[i].uid0 = p.m_pProxy0 ? p.m_pProxy0->m_uniqueId : -1;
    indices_[i].uid1 = p.m_pProxy1 ? p.m_pProxy1->m_uniqueId : -1;
    indices_[i].original_index = i;
  }
  indices_.quickSort(PairIndexOrder());
  for (int i = 0; i < indices_.size();) {
    btBroadphasePair* pair = &pairs[indices_[i].original_index];
    if (callback->processOverlap(*pair)) {
      removeOverlappingPair(pair->m_pProxy0, pair->m_pProxy1, dispatcher);
    } else {
      ++i;
    }
  }
}

CountingMultiBodySolver::CountingMultiBodySolver() {
  constexpr int kRows = 4 * HAPTEX_MAX_CONTACTS;  // normal rows; friction rows: two per contact
  constexpr int kDofs = 6 + HAPTEX_JOINTS_PER_FINGER;   // a fixed-base finger's Jacobian width
  m_multiBodyNonContactConstraints.reserve(4 * HAPTEX_NUM_FINGERS * HAPTEX_JOINTS_PER_FINGER);
  m_multiBodyNormalContactConstraints.reserve(kRows);
  m_multiBodyFrictionContactConstraints.reserve(2 * kRows);
  m_tmpSolverContactConstraintPool.reserve(kRows);
  m_tmpSolverContactFrictionConstraintPool.reserve(2 * kRows);
  m_orderTmpConstraintPool.reserve(kRows);
  m_orderFrictionConstraintPool.reserve(2 * kRows);
  m_tmpSolverBodyPool.reserve(16);
  m_data.m_jacobians.reserve(3 * kRows * 2 * kDofs);
  m_data.m_deltaVelocitiesUnitImpulse.reserve(3 * kRows * 2 * kDofs);
  m_data.m_deltaVelocities.reserve(4 * kDofs);
}

btScalar CountingMultiBodySolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  // Bullet may solve several islands per step; the arrays hold the current group's rows.
  rows_.multibody_contact += m_multiBodyNormalContactConstraints.size();
  rows_.rigid_contact += m_tmpSolverContactConstraintPool.size();
  rows_.multibody_non_contact += m_multiBodyNonContactConstraints.size();
  return r;
}

}  // namespace haptex::world_detail
