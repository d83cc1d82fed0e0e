// How the world sets Bullet up beyond building bodies: which pairs of bodies the broadphase may
// pair at all, and a solver that counts what it solved. Private to engine/src/world/ (it includes
// Bullet). See world.h (WorldOptions) for the naive and the tuned set-up.
#pragma once

#include "world/bullet_includes.h"

namespace haptex::world_detail {

// Broadphase collision groups and masks (Bullet pairs two proxies only when each one's group is
// in the other's mask). Naive: every body in the default group against everything (a static palm
// in the static group), as a world built without filtering does. Tuned: only pairs that can make
// a contact the simulation needs:
//   palm    – object                  (the object rests on or rolls along the palm);
//   object  – every finger link       (fingertip pads roll on it; links 0/1 may touch it, and the
//                                       runner counts those link contacts);
//   finger  – other finger's links    (the fingers can meet when no object is between them).
// Never paired in the tuned world: the palm and the finger links (the fingers are mounted at the
// palm and their bases overlap it all the time; no controller presses a link into the palm on
// purpose, and nothing measured depends on it) and the links of one finger (their capsules
// overlap at every joint). A finger curled far enough can put its distal link on its own proximal
// link; like the world before this filter, the model lets it pass through itself.
struct CollisionFilter {
  int group = 0;
  int mask = 0;
};

enum class BodyRole { palm, object, link };

// The filter of one body. `finger`/`link` are used for BodyRole::link only.
CollisionFilter collision_filter(bool filtered, BodyRole role, int finger = 0, int link = 0);

// Narrowphase culling. Bullet's broadphase is coarse at this scale: every AABB is grown by the
// global gContactBreakingThreshold (2 cm, sized for metre-scale scenes) and the dynamic tree
// keeps a pair while its leaf volumes, fattened by gDbvtMargin (5 cm), overlap. The hashed pair
// cache never rechecks the exact AABBs, so the narrowphase runs every step on pairs of bodies
// centimetres apart (measured: 16 pairs for 3 contact points in the held ball).
//
// The tuned world grows the AABBs by g = aabb_growth_m() instead (update_aabbs) and the
// dispatcher skips the narrowphase of a pair whose exact AABBs do not overlap. Why that loses no
// contact: a point exists only while the surfaces are closer than the manifold's contact-breaking
// threshold b (btManifoldResult::addContactPoint; b = min over the pair of the shapes'
// getContactBreakingThreshold, so g = the largest of those bounds b), and AABBs grown by g each
// overlap whenever the shapes are closer than 2g. A skipped pair whose manifold still holds points
// (the bodies jumped apart in one step) is run anyway, so Bullet drops those points itself.
// What can change: a pair's collision algorithm and manifold are made when its exact AABBs first
// overlap instead of its tree leaves, so Bullet's manifold list may be in another order, which
// orders the solver's rows (the last bits of results when several pairs touch at once). In every
// scene of tests/engine/world/world_setup_test.cc the trajectories stayed bit-identical.
double aabb_growth_m(const btCollisionWorld& world);

// btCollisionWorld::updateAabbs with `growth_m` in place of Bullet's 2 cm.
void update_aabbs(btCollisionWorld& world, double growth_m);

// The dispatcher: counts the pairs it hands to the narrowphase in the current internal step
// (reset with begin_step()) and, when culling, skips pairs as described above.
class CullingDispatcher final : public btCollisionDispatcher {
 public:
  CullingDispatcher(btCollisionConfiguration* config, bool cull);

  void begin_step() { narrowphase_pairs_ = 0; }
  int narrowphase_pairs() const { return narrowphase_pairs_; }

 private:
  static void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                            const btDispatcherInfo& info);
  bool cull_;
  int narrowphase_pairs_ = 0;
  btManifoldArray scratch_;  // keeps its capacity: no allocation per step
};

// btHashedOverlappingPairCache whose deterministic pass (m_deterministicOverlappingPairs) sorts
// the pairs in an array it keeps, instead of a local array allocated and freed in every internal
// step (Bullet 3.24, btOverlappingPairCache.cpp): the same sort of the same keys, so the same
// order, without the heap.
class DeterministicPairCache final : public btHashedOverlappingPairCache {
 public:
  using btHashedOverlappingPairCache::processAllOverlappingPairs;
  void processAllOverlappingPairs(btOverlapCallback* callback, btDispatcher* dispatcher,
                                  const btDispatcherInfo& info) override;

  struct PairIndex {
    int original_index;
    int uid0;
    int uid1;
  };

 private:
  btAlignedObjectArray<PairIndex> indices_;
};

// btMultiBodyConstraintSolver that counts the rows it set up in the current internal step
// (reset with begin_step()). Counting reads the sizes of Bullet's own row arrays after set-up;
// it changes nothing in the solve, and neither does reserving capacity.
class CountingMultiBodySolver final : public btMultiBodyConstraintSolver {
 public:
  struct Rows {
    int multibody_contact = 0;   // normal rows of contacts with a finger link
    int rigid_contact = 0;       // normal rows of rigid–rigid contacts (object–palm)
    int multibody_non_contact = 0;  // joint-limit rows (the only multibody constraints here)
  };

  // Reserves the solver's row arrays for more rows than a scene here makes, so contacts that come
  // and go never grow them inside a step (Bullet grows an array to each new maximum otherwise).
  CountingMultiBodySolver();

  void begin_step() { rows_ = {}; }
  const Rows& rows() const { return rows_; }

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug_drawer) override;

 private:
  Rows rows_;
};

}  // namespace haptex::world_detail
