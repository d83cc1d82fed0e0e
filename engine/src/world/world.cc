// The Bullet world behind haptex::World. See world.h for the contract; this file documents how the
// scene is mapped onto Bullet and which Bullet hazards are set explicitly.
//
// Units are SI. Frames: W = world (x right, y up, z out of the hand plane). For finger link i the
// "link frame" L_i has its origin at joint i and x along the link; Bullet's own link frame sits at
// the link's centre of mass, which is at (L_i / 2, 0) in L_i (same orientation).
//
// Bullet hazards handled here (see /work/shared/notes/BULLET-CERES-ASSIMP.md):
//  * precision: compile-time static_assert on btScalar plus a run-time check that the linked
//    library was built in double precision (btRigidBody::calculateSerializeBufferSize() is
//    compiled inside the library and returns the size of the library's own serialisation struct);
//  * stepping: one tick = stepSimulation(h + h_sub / 2, n, h_sub) with h_sub = h / n. The extra
//    half substep only guards the floor() in Bullet's accumulator against rounding of h / h_sub
//    (which could otherwise drop a substep); maxSubSteps = n clamps it, so every tick is exactly n
//    fixed internal steps. The count is checked after every tick. No motion states, so Bullet's
//    interpolation is never used;
//  * torques: Bullet keeps joint torques (and the gravity forces it adds once per stepSimulation)
//    until the end of stepSimulation, so addJointTorque() in every substep accumulates
//    (τ, 2τ, 3τ, ...). The pre-tick callback therefore OVERWRITES *getJointTorqueMultiDof(j);
//  * contact forces: a manifold only holds the impulse of the last substep, so the post-tick
//    callback accumulates every point's impulses over the tick's substeps (Impl::Tracked);
//  * soft contacts: Bullet makes every manifold point a spring of the full pair stiffness; the
//    pair's k and d are shared among its points before each solve (PlanarMultiBodyWorld);
//  * sleeping: DISABLE_DEACTIVATION on the object and on every link collider, canSleep = false;
//  * multibody damping (default 0.04) set to 0; rolling / spinning friction 0; restitution 0;
//  * margins: set explicitly (Bullet's 4 cm default is larger than the fingertip);
//  * compound shapes: children report a slightly grown AABB so that resting contacts of compound
//    bodies do not drop out (CompoundChild);
//  * determinism: deterministic overlapping pairs on; no global Bullet callback is set (only this
//    world's internal tick callbacks). A fresh World is built per trial.
#include "world/world.h"

#include "world/bullet_includes.h"
#include "world/bullet_setup.h"
#include "world/round_pad_shape.h"
#include "world/world_checks.h"
#include "world/stick_slip_friction.h"

#include "core/errors.h"
#include "objects/objects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

static_assert(sizeof(btScalar) == 8, "haptex needs double-precision Bullet (BT_USE_DOUBLE_PRECISION)");

namespace haptex {
namespace {

constexpr int kFingers = HAPTEX_NUM_FINGERS;
constexpr int kJoints = HAPTEX_JOINTS_PER_FINGER;
constexpr int kDistal = kJoints - 1;

// Collision filtering (which pairs the broadphase may pair): world/bullet_setup.h.
using world_detail::BodyRole;
using world_detail::collision_filter;

constexpr double kPalmDepth_m = 0.03;   // palm extent along z
constexpr double kPalmMargin_m = 0.001;  // inside the box: Bullet keeps a box's outer size
constexpr double kPadDepth_m = kFingertipPadDepth_m;  // fingertip pad extent along z (core/scene.h)
constexpr double kPadMargin_m = 0.0005;
constexpr int kArcSegments = 128;       // round tip (r = 25 mm): facet normals within ±3.2 mrad, sagitta 0.13 µm
constexpr double kSceneHalfExtent_m = 1.0;  // the object has left the scene beyond |x|,|y| > this

// Every contact point Bullet reports carries one of these in m_userPersistentData (an id, never
// dereferenced; Bullet only hands the pointer to gContactDestroyedCallback, which we never set).
// Bullet keeps the value when it refreshes or replaces a cached point and starts new points at
// null, so the id follows "the same contact" across substeps the way Bullet itself does.
constexpr int kMaxTracked = 4 * HAPTEX_MAX_CONTACTS;

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

bool finite(double v) { return std::isfinite(v); }

haptex_body_ref body_ref(int kind, int finger, int link) {
  haptex_body_ref r{};
  r.kind = kind;
  r.finger = finger;
  r.link = link;
  return r;
}

// Stores our identity of a body in Bullet's three user indices.
void tag(btCollisionObject& co, const haptex_body_ref& r) {
  co.setUserIndex(r.kind);
  co.setUserIndex2(r.finger);
  co.setUserIndex3(r.link);
}

haptex_body_ref ref_of(const btCollisionObject* co) {
  if (co == nullptr || co->getUserIndex() <= 0) return body_ref(HAPTEX_BODY_NONE, -1, -1);
  return body_ref(co->getUserIndex(), co->getUserIndex2(), co->getUserIndex3());
}

// A rigid body's contact damping (Bullet default 0.1 N·s/m) is ADDED to the other body's in every
// soft contact. Setting it to 0 through setContactStiffnessAndDamping() would also flag the body
// soft; clearing the flag again leaves the body rigid (Bullet's default contact, stiffness
// BT_LARGE_FLOAT where it meets a soft pad) and makes the pad's damping the effective one.
void make_rigid_without_contact_damping(btCollisionObject& co) {
  co.setContactStiffnessAndDamping(BT_LARGE_FLOAT, 0.0);
  co.setCollisionFlags(co.getCollisionFlags() & ~btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING);
}

void set_surface(btCollisionObject& co, double friction) {
  co.setFriction(friction);
  co.setRollingFriction(0.0);
  co.setSpinningFriction(0.0);
  co.setRestitution(0.0);
}

btTransform planar_transform(double x, double y, double theta) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(x, y, 0.0));
  t.setRotation(btQuaternion(btVector3(0.0, 0.0, 1.0), theta));
  return t;
}

double wrap_to_pi(double a) { return std::remainder(a, 2.0 * kPi); }

// btCompoundCollisionAlgorithm only runs a child's narrowphase while the child's AABB overlaps
// the other body's AABB, with no contact threshold. A compound object resting on the palm touches
// it with a gap of ~1e-10 m after Bullet's penetration recovery, so the AABBs merely touch and the
// contact drops out for a tick now and then (measured: a ridged ball rolling on the palm lost its
// contact for one tick and fell g·h² = 10 µm). Every shape used as a compound child therefore
// reports an AABB grown by kChildAabbSlack_m; AABBs only cull, so this changes no contact.
constexpr double kChildAabbSlack_m = 1e-3;

template <class Shape>
class CompoundChild final : public Shape {
 public:
  template <class... Args>
  explicit CompoundChild(Args&&... args) : Shape(std::forward<Args>(args)...) {}

  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override {
    Shape::getAabb(t, aabb_min, aabb_max);
    const btVector3 slack(kChildAabbSlack_m, kChildAabbSlack_m, kChildAabbSlack_m);
    aabb_min -= slack;
    aabb_max += slack;
  }
};

// A shape of type S, as a compound child (see CompoundChild) or standalone.
template <class S, class... Args>
std::unique_ptr<S> make_shape(bool compound_child, Args&&... args) {
  if (compound_child) return std::make_unique<CompoundChild<S>>(std::forward<Args>(args)...);
  return std::make_unique<S>(std::forward<Args>(args)...);
}

// Bullet turns every manifold point into its own spring of the pair's combined stiffness, so the
// pair's stiffness would depend on how many points Bullet happens to keep: our bodies are planar
// shapes extruded along z, and a flat pad on a flat face arrives as 4 points (two z ends times two
// in-plane ends; measured); a sliding pad can leave a second point behind. Before every solve this
// shares the pair's stiffness k and damping d among all points of the manifold (one manifold = one pair of
// bodies), weighted by penetration: point i gets w_i·k and w_i·d, w_i = δ_i / Σδ (δ floored at
// kMinShareDepth_m, so speculative points get almost nothing). The pair then pushes with
// k·Σδ²/Σδ: exactly k·δ when its points agree (a single point, a pad pressed flat, the two z ends
// of a line contact; nothing tilts out of the plane), and continuous when points appear or leave
// (a new point enters with δ ≈ 0 and weight ≈ 0). erp = h·k_i/(h·k_i + d_i) is unchanged by the
// split; cfm = 1/(h·k_i + d_i) grows as 1/w_i.
constexpr double kMinShareDepth_m = 1e-9;

void share_soft_contact_stiffness(btDispatcher& dispatcher) {
  const int nm = dispatcher.getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = man->getBody0();
    const btCollisionObject* b = man->getBody1();
    const int flags = a->getCollisionFlags() | b->getCollisionFlags();
    const int n = man->getNumContacts();
    if (n == 0 || !(flags & btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING)) continue;
    // Bullet's own combination rules (btManifoldResult): series stiffness, summed damping.
    const double k = 1.0 / (1.0 / a->getContactStiffness() + 1.0 / b->getContactStiffness());
    const double d = a->getContactDamping() + b->getContactDamping();
    double sum = 0.0;
    for (int p = 0; p < n; ++p) sum += std::max(-man->getContactPoint(p).getDistance(), kMinShareDepth_m);
    for (int p = 0; p < n; ++p) {
      btManifoldPoint& pt = man->getContactPoint(p);
      const double w = std::max(-pt.getDistance(), kMinShareDepth_m) / sum;
      pt.m_combinedContactStiffness1 = w * k;
      pt.m_combinedContactDamping1 = w * d;
    }
  }
}

// The multibody world with the soft-contact sharing above run right before each solve (after
// collision detection of the same internal step, so every point's depth is current).
class PlanarMultiBodyWorld final : public btMultiBodyDynamicsWorld {
 public:
  PlanarMultiBodyWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                       btMultiBodyConstraintSolver* solver, btCollisionConfiguration* config)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config) {}

  void solveConstraints(btContactSolverInfo& info) override {
    share_soft_contact_stiffness(*getDispatcher());
    if (friction != nullptr) friction->before_solve(*getDispatcher());  // μs/μk per pair
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }

  // Tuned broadphase (world/bullet_setup.h); 0 keeps Bullet's own 2 cm (the naive set-up).
  void updateAabbs() override {
    if (aabb_growth_m > 0.0) {
      world_detail::update_aabbs(*this, aabb_growth_m);
    } else {
      btMultiBodyDynamicsWorld::updateAabbs();
    }
  }

  world_detail::StickSlipFriction* friction = nullptr;  // owned by World::Impl
  double aabb_growth_m = 0.0;
};

}  // namespace

// ------------------------------------------------------------------------------------------------

struct World::Impl {
  struct Finger {
    const FingerConfig* config = nullptr;
    std::unique_ptr<btMultiBody> body;
    std::array<std::unique_ptr<btMultiBodyLinkCollider>, kJoints> colliders;
    std::array<std::unique_ptr<btMultiBodyJointLimitConstraint>, kJoints> limits;
    std::array<double, kJoints> length_m{};
    double damping = 0.0;
    std::array<double, kJoints> tau_sum{};  // sum over the tick's substeps of the written torque
  };

  struct Tracked {
    std::uintptr_t id = 0;
    double normal_impulse = 0.0;  // sum over substeps [N·s], on body A along m_normalWorldOnB
    btVector3 lateral_impulse{0.0, 0.0, 0.0};  // sum over substeps [N·s], on body A
  };

  Impl(const SceneConfig& s, const WorldOptions& o);
  ~Impl();

  void teardown();
  void check_precision() const;
  void validate() const;
  void build_world();
  void build_palm();
  void build_object();
  void build_finger(int f, const FingerConfig& fc);
  btCollisionShape* own(std::unique_ptr<btCollisionShape> shape);
  btCollisionShape* make_distal_shape(const FingerConfig& fc);

  void pre_tick();
  void post_tick();
  Tracked* find_tracked(std::uintptr_t id);
  void fill_view();
  void fill_contacts();
  StepReport check_state() const;

  static void pre_tick_cb(btDynamicsWorld* w, btScalar) {
    static_cast<Impl*>(w->getWorldUserInfo())->pre_tick();
  }
  static void post_tick_cb(btDynamicsWorld* w, btScalar) {
    static_cast<Impl*>(w->getWorldUserInfo())->post_tick();
  }

  SceneConfig scene;
  WorldOptions options;
  ObjectGeometry geometry;
  double h = 0.0;      // tick
  double h_sub = 0.0;  // internal step
  int substeps = 1;

  // Bullet infrastructure (destroyed explicitly in ~Impl, world first).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<world_detail::CullingDispatcher> dispatcher;
  std::unique_ptr<world_detail::DeterministicPairCache> pair_cache;  // outlives the broadphase
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<world_detail::CountingMultiBodySolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> palm;
  std::unique_ptr<btRigidBody> object;
  std::array<Finger, kFingers> fingers;

  haptex_commands commands{};
  world_detail::StickSlipFriction friction;  // static/kinetic friction with a stick state per pair
  haptex_vec2 object_force_W{0.0, 0.0};      // set_object_force_W(), for the next tick only
  long internal_steps = 0;
  int substeps_this_tick = 0;
  bool bullet_only = false;  // inside step_bullet_only()
  std::array<Tracked, kMaxTracked> tracked{};
  int num_tracked = 0;
  std::uintptr_t next_contact_id = 1;
  double theta_O = 0.0;  // unwrapped object angle

  haptex_world_view view{};
};

World::Impl::Impl(const SceneConfig& s, const WorldOptions& o) : scene(s), options(o) {
  h = scene.world.time_step_s;
  substeps = scene.world.substeps;
  validate();
  h_sub = h / substeps;
  geometry = build_object_geometry(scene.object);
  if (geometry.parts.empty()) throw ConfigError("object: the object geometry has no parts");
  try {
    build_world();
    if (scene.hand.palm.enabled) build_palm();
    build_object();
    build_finger(HAPTEX_FINGER_LEFT, scene.hand.left);
    build_finger(HAPTEX_FINGER_RIGHT, scene.hand.right);
    if (options.cull_narrowphase)  // once every shape is in (world/bullet_setup.h)
      static_cast<PlanarMultiBodyWorld&>(*world).aabb_growth_m = world_detail::aabb_growth_m(*world);
  } catch (...) {
    teardown();  // the destructor does not run for a half-built Impl
    throw;
  }
  check_precision();

  std::memset(&view, 0, sizeof view);
  theta_O = scene.object.X_WO.theta_rad;
  fill_view();
}

World::Impl::~Impl() { teardown(); }

// Removes every body and constraint from the Bullet world, then destroys the world. Safe on a
// partly built Impl (removing what was never added is a no-op in Bullet).
void World::Impl::teardown() {
  if (world) {
    for (Finger& f : fingers) {
      for (auto& c : f.limits)
        if (c) world->removeMultiBodyConstraint(c.get());
      for (auto& c : f.colliders)
        if (c) world->removeCollisionObject(c.get());
      if (f.body) world->removeMultiBody(f.body.get());
    }
    if (object) world->removeRigidBody(object.get());
    if (palm) world->removeRigidBody(palm.get());
    world.reset();
  }
  // The rest is freed by the members' destructors: bodies, constraints and shapes do not refer
  // back to the (already destroyed) world; the solver, broadphase and dispatcher outlived it.
}

void World::Impl::check_precision() const {
  // btIsDoublePrecision() is an inline of the header (our compile-time choice); the serialise
  // size below is computed inside the library, so together they catch a float library linked
  // with double headers (whose mangled names mostly coincide).
  const int lib_size = object->calculateSerializeBufferSize();
  const int our_size = static_cast<int>(sizeof(btRigidBodyDoubleData));
  if (!btIsDoublePrecision() || lib_size != our_size) {
    std::fprintf(stderr,
                 "haptex: fatal: Bullet precision mismatch: haptex is compiled for double "
                 "precision (btIsDoublePrecision() = %d, sizeof(btScalar) = %zu) but the linked "
                 "Bullet library serialises rigid bodies in %d bytes (double build: %d). Link the "
                 "float64 libraries (pkg-config bullet-float64).\n",
                 btIsDoublePrecision(), sizeof(btScalar), lib_size, our_size);
    std::abort();
  }
}

void World::Impl::validate() const {
  std::vector<std::string> problems;
  const WorldConfig& wc = scene.world;
  if (!(wc.time_step_s > 0.0) || !finite(wc.time_step_s)) {
    problems.push_back("world.time_step_s = " + fmt_double(wc.time_step_s) +
                       "; violated constraint time_step_s > 0");
  }
  if (wc.substeps < 1) {
    problems.push_back("world.substeps = " + std::to_string(wc.substeps) +
                       "; violated constraint substeps >= 1");
  }
  if (wc.solver_iterations < 1) {
    problems.push_back("world.solver_iterations = " + std::to_string(wc.solver_iterations) +
                       "; violated constraint solver_iterations >= 1");
  }
  const double h_sub_check = wc.substeps >= 1 ? wc.time_step_s / wc.substeps : wc.time_step_s;
  const char* names[kFingers] = {"hand.left", "hand.right"};
  const FingerConfig* fcs[kFingers] = {&scene.hand.left, &scene.hand.right};
  for (int f = 0; f < kFingers; ++f) {
    const FingerConfig& fc = *fcs[f];
    const std::string n = names[f];
    for (int j = 0; j < kJoints; ++j) {
      const std::string idx = "[" + std::to_string(j) + "]";
      const double lo = fc.joint_min_deg[j], hi = fc.joint_max_deg[j], q0 = fc.initial_joint_deg[j];
      if (!(lo < hi)) {
        problems.push_back(n + ".joint_min_deg" + idx + " = " + fmt_double(lo) + ", " + n +
                           ".joint_max_deg" + idx + " = " + fmt_double(hi) +
                           "; violated constraint joint_min_deg < joint_max_deg");
      } else if (!(q0 >= lo && q0 <= hi)) {
        problems.push_back(n + ".initial_joint_deg" + idx + " = " + fmt_double(q0) +
                           "; violated constraint joint_min_deg <= initial_joint_deg <= "
                           "joint_max_deg (" + fmt_double(lo) + " .. " + fmt_double(hi) +
                           "): Bullet's limit constraint would kick the link");
      }
      if (!(fc.link_lengths_m[j] > 0.0) || !(fc.link_masses_kg[j] > 0.0)) {
        problems.push_back(n + ".link_lengths_m / link_masses_kg" + idx +
                           "; violated constraint > 0");
      }
    }
    if (!(fc.link_radius_m > 0.0)) {
      problems.push_back(n + ".link_radius_m = " + fmt_double(fc.link_radius_m) +
                         "; violated constraint link_radius_m > 0");
    }
    const TipConfig& t = fc.tip;
    if (!(t.half_width_m > 0.0) || !(t.thickness_m > 0.0) || !(t.stiffness_N_m > 0.0) ||
        !(t.damping_N_s_m >= 0.0)) {
      problems.push_back(n + ".tip: violated constraint half_width_m > 0, thickness_m > 0, "
                         "stiffness_N_m > 0, damping_N_s_m >= 0");
    } else if (t.shape == TipShape::round) {
      if (!(t.radius_m > t.half_width_m)) {
        problems.push_back(n + ".tip.radius_m = " + fmt_double(t.radius_m) +
                           "; violated constraint radius_m > half_width_m (" +
                           fmt_double(t.half_width_m) + "): the arc's chord is 2 * half_width_m");
      } else {
        const double sag =
            t.radius_m - std::sqrt(t.radius_m * t.radius_m - t.half_width_m * t.half_width_m);
        if (sag > t.thickness_m) {
          problems.push_back(n + ".tip.thickness_m = " + fmt_double(t.thickness_m) +
                             "; violated constraint thickness_m >= arc sagitta " + fmt_double(sag) +
                             " (= radius_m - sqrt(radius_m^2 - half_width_m^2)): the arc would "
                             "reach behind the link end");
        }
      }
    }
    // The damping torque -d·q̇ is explicit (evaluated at the start of each substep); it is
    // unstable once d·h_sub exceeds about 2·I. The distal link's inertia about its own joint is
    // the smallest inertia in the chain, so this rejects the clear cases with a readable message.
    const double m2 = fc.link_masses_kg[kDistal], l2 = fc.link_lengths_m[kDistal];
    const double i2 = m2 * l2 * l2 / 3.0;
    if (!(fc.joint_damping_Nm_s_rad >= 0.0)) {
      problems.push_back(n + ".joint_damping_Nm_s_rad = " + fmt_double(fc.joint_damping_Nm_s_rad) +
                         "; violated constraint joint_damping_Nm_s_rad >= 0");
    } else if (fc.joint_damping_Nm_s_rad * h_sub_check > 2.0 * i2) {
      problems.push_back(n + ".joint_damping_Nm_s_rad = " + fmt_double(fc.joint_damping_Nm_s_rad) +
                         "; violated constraint joint_damping_Nm_s_rad < 2 * I / h_sub = " +
                         fmt_double(2.0 * i2 / h_sub_check) +
                         " (explicit damping torque; I = distal link inertia about its joint, "
                         "h_sub = time_step_s / substeps): raise world.substeps or lower it");
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
}

void World::Impl::build_world() {
  collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<world_detail::CullingDispatcher>(collision_config.get(),
                                                                options.cull_narrowphase);
  pair_cache = std::make_unique<world_detail::DeterministicPairCache>();  // no heap use per step
  broadphase = std::make_unique<btDbvtBroadphase>(pair_cache.get());
  solver = std::make_unique<world_detail::CountingMultiBodySolver>();
  auto planar = std::make_unique<PlanarMultiBodyWorld>(dispatcher.get(), broadphase.get(),
                                                       solver.get(), collision_config.get());
  planar->friction = &friction;
  world = std::move(planar);
  world->setGravity(btVector3(scene.world.gravity_m_s2.x, scene.world.gravity_m_s2.y, 0.0));
  world->getSolverInfo().m_numIterations = scene.world.solver_iterations;
  world->getDispatchInfo().m_deterministicOverlappingPairs = true;
  // Both slots coexist; the user-info pointer is shared.
  world->setInternalTickCallback(&Impl::pre_tick_cb, this, /*isPreTick=*/true);
  world->setInternalTickCallback(&Impl::post_tick_cb, this, /*isPreTick=*/false);
}

btCollisionShape* World::Impl::own(std::unique_ptr<btCollisionShape> shape) {
  shapes.push_back(std::move(shape));
  return shapes.back().get();
}

void World::Impl::build_palm() {
  const PalmConfig& p = scene.hand.palm;
  auto box = std::make_unique<btBoxShape>(
      btVector3(0.5 * p.width_m, 0.5 * p.thickness_m, 0.5 * kPalmDepth_m));
  box->setMargin(std::min(kPalmMargin_m, 0.25 * p.thickness_m));  // keeps the outer size
  btCollisionShape* shape = own(std::move(box));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape, btVector3(0.0, 0.0, 0.0));
  info.m_startWorldTransform = planar_transform(0.0, p.top_y_m - 0.5 * p.thickness_m, 0.0);
  palm = std::make_unique<btRigidBody>(info);
  set_surface(*palm, p.friction);
  make_rigid_without_contact_damping(*palm);
  tag(*palm, body_ref(HAPTEX_BODY_PALM, -1, -1));
  friction.add_body(palm.get(), body_ref(HAPTEX_BODY_PALM, -1, -1), p.friction, p.friction_kinetic);
  const auto filter = collision_filter(options.filter_pairs, BodyRole::palm);
  world->addRigidBody(palm.get(), filter.group, filter.mask);
}

// A convex-hull part (mesh objects). Steps:
//  1. the exact hull's vertices (btConvexHullComputer);
//  2. more than kClusterTarget of them (a scanned mesh has thousands): grid clustering, keeping
//     in each cell the vertex farthest from the centroid, with the cell grown until at most
//     kClusterTarget remain (cells of ~2 mm on a 66 mm can: the surface moves by ~c²/8R, 0.02 mm);
//  3. the hull's faces moved inward by the margin (btConvexHullComputer's shrink), which Bullet
//     adds back outside, so the collision surface is the hull itself with margin-rounded edges;
//  4. only if that still has more than kMaxHullVertices vertices, btShapeHull (its vertices are
//     support points in ~42 directions: measured 1.2 mm inside a 23 mm icosphere, hence last).
namespace {

constexpr size_t kClusterTarget = 600;
constexpr int kMaxHullVertices = 4096;

std::vector<double> cluster_points(const btAlignedObjectArray<btVector3>& v) {
  btVector3 lo = v[0], hi = v[0], centroid(0, 0, 0);
  for (int i = 0; i < v.size(); ++i) {
    lo.setMin(v[i]);
    hi.setMax(v[i]);
    centroid += v[i];
  }
  centroid /= static_cast<double>(v.size());
  double cell = (hi - lo).length() / 64.0;
  std::vector<double> out;
  for (int round = 0; round < 60; ++round, cell *= 1.2) {
    std::map<std::array<long, 3>, int> best;  // cell -> index of the farthest vertex
    for (int i = 0; i < v.size(); ++i) {
      const btVector3 q = (v[i] - lo) / cell;
      const std::array<long, 3> key{std::lround(std::floor(q.x())), std::lround(std::floor(q.y())),
                                    std::lround(std::floor(q.z()))};
      auto [it, inserted] = best.emplace(key, i);
      if (!inserted && (v[i] - centroid).length2() > (v[it->second] - centroid).length2()) it->second = i;
    }
    if (best.size() > kClusterTarget && round + 1 < 60) continue;
    for (const auto& [key, i] : best) out.insert(out.end(), {v[i].x(), v[i].y(), v[i].z()});
    break;
  }
  return out;
}

std::unique_ptr<btConvexHullShape> make_hull_shape(const PrimitiveConfig& p, double margin,
                                                   bool child, const std::string& where) {
  const size_t n = p.points_O.size();
  if (n < 4) throw ConfigError(where + ": a convex hull needs at least 4 points (got " + std::to_string(n) + ")");
  std::vector<double> coords;
  coords.reserve(3 * n);
  for (const Vec3& q : p.points_O) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      throw ConfigError(where + ": a convex hull point is not finite");
    coords.insert(coords.end(), {q.x, q.y, q.z});
  }
  constexpr int kStride = static_cast<int>(3 * sizeof(double));
  btConvexHullComputer computer;
  if (computer.compute(coords.data(), kStride, static_cast<int>(n), 0.0, 0.0) < 0.0 ||
      computer.vertices.size() < 4)
    throw ConfigError(where + ": the convex hull of its " + std::to_string(n) + " points is degenerate");
  if (static_cast<size_t>(computer.vertices.size()) > kClusterTarget) {
    coords = cluster_points(computer.vertices);
  } else {
    coords.clear();
    for (int i = 0; i < computer.vertices.size(); ++i)
      coords.insert(coords.end(), {computer.vertices[i].x(), computer.vertices[i].y(), computer.vertices[i].z()});
  }
  const double shrunk = computer.compute(coords.data(), kStride, static_cast<int>(coords.size() / 3), margin, 0.5);
  if (shrunk < 0.0 || computer.vertices.size() < 4)
    throw ConfigError(where + ": the convex hull of its " + std::to_string(n) +
                      " points is flat or degenerate (no volume)");
  if (shrunk < margin * (1.0 - 1e-9))
    throw ConfigError(where + ": object.collision_margin_m = " + fmt_double(margin) +
                      "; violated constraint collision_margin_m < half the hull's inner radius");
  std::vector<btVector3> vertices;
  for (int i = 0; i < computer.vertices.size(); ++i) vertices.push_back(computer.vertices[i]);
  if (vertices.size() > static_cast<size_t>(kMaxHullVertices)) {
    btConvexHullShape full(&vertices[0][0], static_cast<int>(vertices.size()), sizeof(btVector3));
    full.setMargin(0.0);
    full.recalcLocalAabb();
    btShapeHull reducer(&full);
    if (!reducer.buildHull(0.0))
      throw ConfigError(where + ": btShapeHull could not reduce the convex hull of " + std::to_string(n) + " points");
    vertices.assign(reducer.getVertexPointer(), reducer.getVertexPointer() + reducer.numVertices());
  }
  auto hull = make_shape<btConvexHullShape>(child, &vertices[0][0], static_cast<int>(vertices.size()),
                                            static_cast<int>(sizeof(btVector3)));
  hull->setMargin(margin);  // before recalcLocalAabb, or the cached AABB keeps the 4 cm default
  hull->recalcLocalAabb();
  return hull;
}

}  // namespace

void World::Impl::build_object() {
  const ObjectConfig& oc = scene.object;
  const double margin = oc.collision_margin_m;
  auto part_shape = [&](const PrimitiveConfig& p, int i, bool child) -> btCollisionShape* {
    const std::string where = "object part " + std::to_string(i);
    switch (p.kind) {
      case PrimitiveKind::sphere:
        // A sphere's margin is its radius; setMargin would not change its surface.
        return own(make_shape<btSphereShape>(child, p.radius_m));
      case PrimitiveKind::cylinder: {
        if (!(margin < 0.5 * std::min(p.radius_m, p.half_depth_m))) {
          throw ConfigError(where + ": object.collision_margin_m = " + fmt_double(margin) +
                            "; violated constraint collision_margin_m < half the cylinder's "
                            "smallest half size");
        }
        auto c = make_shape<btCylinderShapeZ>(child,
                                              btVector3(p.radius_m, p.radius_m, p.half_depth_m));
        c->setMargin(margin);  // inside: the outer size stays as given
        return own(std::move(c));
      }
      case PrimitiveKind::box: {
        const double smallest =
            std::min({p.half_extents_m.x, p.half_extents_m.y, p.half_depth_m});
        if (!(margin < 0.5 * smallest)) {
          throw ConfigError(where + ": object.collision_margin_m = " + fmt_double(margin) +
                            "; violated constraint collision_margin_m < half the box's smallest "
                            "half size");
        }
        auto b = make_shape<btBoxShape>(
            child, btVector3(p.half_extents_m.x, p.half_extents_m.y, p.half_depth_m));
        b->setMargin(margin);  // inside: the outer size stays as given
        return own(std::move(b));
      }
      case PrimitiveKind::convex_hull:
        return own(make_hull_shape(p, margin, child, where));
    }
    throw ConfigError(where + ": unknown primitive kind");
  };

  // The rigid body's frame is at the centre of mass com_O; the parts are given in O.
  const Vec2 com = geometry.com_O;
  btCollisionShape* shape = nullptr;
  const PrimitiveConfig& p0 = geometry.parts.front();
  if (geometry.parts.size() == 1 && p0.X_OP.x_m == com.x && p0.X_OP.y_m == com.y &&
      p0.X_OP.theta_rad == 0.0) {
    shape = part_shape(p0, 0, /*child=*/false);
  } else {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false,
                                                      static_cast<int>(geometry.parts.size()));
    for (size_t i = 0; i < geometry.parts.size(); ++i) {
      const PrimitiveConfig& p = geometry.parts[i];
      compound->addChildShape(
          planar_transform(p.X_OP.x_m - com.x, p.X_OP.y_m - com.y, p.X_OP.theta_rad),
          part_shape(p, static_cast<int>(i), /*child=*/true));
    }
    shape = own(std::move(compound));
  }

  // Only I_zz matters (angular factor (0, 0, 1)); x and y get the same positive value.
  const double izz = geometry.inertia_zz_kg_m2;
  btRigidBody::btRigidBodyConstructionInfo info(geometry.mass_kg, nullptr, shape,
                                                btVector3(izz, izz, izz));
  const Pose2& X = oc.X_WO;
  const double c = std::cos(X.theta_rad), s = std::sin(X.theta_rad);
  info.m_startWorldTransform = planar_transform(X.x_m + c * com.x - s * com.y,
                                                X.y_m + s * com.x + c * com.y, X.theta_rad);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  object = std::make_unique<btRigidBody>(info);
  set_surface(*object, oc.friction_static);
  make_rigid_without_contact_damping(*object);
  object->setLinearFactor(btVector3(1.0, 1.0, 0.0));
  object->setAngularFactor(btVector3(0.0, 0.0, 1.0));
  object->setActivationState(DISABLE_DEACTIVATION);
  tag(*object, body_ref(HAPTEX_BODY_OBJECT, -1, -1));
  friction.add_body(object.get(), body_ref(HAPTEX_BODY_OBJECT, -1, -1), oc.friction_static, oc.friction_kinetic);
  const auto filter = collision_filter(options.filter_pairs, BodyRole::object);
  world->addRigidBody(object.get(), filter.group, filter.mask);
}

// The round pad's hull points, in the pad frame (origin at the link end, x along the link), in
// the order RoundPadShape expects. Hull points are inset by the margin, which Bullet adds outside
// a hull: an arc of radius R - m about the same centre dilated by m is the arc of radius R (apex
// at the pad thickness t).
struct RoundPad {
  std::vector<btVector3> points;
  double half_angle_rad = 0.0;
  double margin_m = 0.0;
};

RoundPad round_pad(const TipConfig& tip) {
  const double t = tip.thickness_m, hw = tip.half_width_m;
  const double m = std::min(kPadMargin_m, 0.25 * std::min(t, hw));
  const double hz = 0.5 * kPadDepth_m;
  const double R = tip.radius_m;
  const double rho = R - m;
  const double alpha = std::asin(hw / R);
  const double xc = t - R;  // arc centre, measured from the link end along the link
  const double zi = hz - m;
  RoundPad pad;
  pad.half_angle_rad = alpha;
  pad.margin_m = m;
  double x_end = 0.0, y_end = 0.0;
  for (int k = 0; k <= kArcSegments; ++k) {
    const double a = -alpha + 2.0 * alpha * k / kArcSegments;
    const double x = xc + rho * std::cos(a), y = rho * std::sin(a);
    pad.points.emplace_back(x, y, zi);
    pad.points.emplace_back(x, y, -zi);
    if (k == 0) {
      x_end = x;
      y_end = std::abs(y);
    }
  }
  const double x_back = std::min(m, x_end);  // back face at the link end (dilated by m)
  for (double sy : {-1.0, 1.0}) {
    for (double sz : {-1.0, 1.0}) pad.points.emplace_back(x_back, sy * y_end, sz * zi);
  }
  return pad;
}

// The distal link's collider, in Bullet's distal link frame (origin at the link's COM, x along
// the link): a capsule shortened so that its end cap stops at the link end, plus the pad beyond.
btCollisionShape* World::Impl::make_distal_shape(const FingerConfig& fc) {
  const double L = fc.link_lengths_m[kDistal];
  const double r = fc.link_radius_m;
  const TipConfig& tip = fc.tip;
  const double t = tip.thickness_m, hw = tip.half_width_m;
  const double m = std::min(kPadMargin_m, 0.25 * std::min(t, hw));
  const double hz = 0.5 * kPadDepth_m;

  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, 2);
  // Capsule: cylinder part of height hc, spanning [-r, L] along the link (or a sphere ending at L
  // if the link is shorter than its radius).
  const double hc = std::max(L - r, 0.0);
  const double centre = L - r - 0.5 * hc;
  btCollisionShape* capsule = own(std::make_unique<CompoundChild<btCapsuleShapeX>>(r, hc));
  compound->addChildShape(planar_transform(centre - 0.5 * L, 0.0, 0.0), capsule);

  if (tip.shape == TipShape::flat) {
    auto box = std::make_unique<CompoundChild<btBoxShape>>(btVector3(0.5 * t, hw, hz));
    box->setMargin(m);  // inside the box: outer face exactly at L + t
    compound->addChildShape(planar_transform(0.5 * L + 0.5 * t, 0.0, 0.0), own(std::move(box)));
  } else {
    RoundPad pad = round_pad(tip);
    std::unique_ptr<btCollisionShape> hull;
    if (!options.fast_round_pad) {  // the plain hull; RoundPadShape answers the same, faster
      auto plain = std::make_unique<CompoundChild<btConvexHullShape>>();
      for (const btVector3& p : pad.points) plain->addPoint(p, false);
      plain->setMargin(pad.margin_m);  // before recalcLocalAabb, or the cached AABB keeps the 4 cm default
      plain->recalcLocalAabb();
      hull = std::move(plain);
    } else {
      hull = std::make_unique<CompoundChild<world_detail::RoundPadShape>>(std::move(pad.points), kArcSegments,
                                                                          pad.half_angle_rad, pad.margin_m);
    }
    compound->addChildShape(planar_transform(0.5 * L, 0.0, 0.0), own(std::move(hull)));
  }
  return own(std::move(compound));
}

void World::Impl::build_finger(int f, const FingerConfig& fc) {
  Finger& F = fingers[f];
  F.config = &fc;
  F.damping = fc.joint_damping_Nm_s_rad;
  for (int j = 0; j < kJoints; ++j) F.length_m[j] = fc.link_lengths_m[j];

  F.body = std::make_unique<btMultiBody>(kJoints, /*base mass (unused, fixed)*/ 1.0,
                                         btVector3(1.0, 1.0, 1.0), /*fixedBase=*/true,
                                         /*canSleep=*/false);
  btMultiBody& mb = *F.body;
  mb.setBaseWorldTransform(planar_transform(fc.base_W.x_m, fc.base_W.y_m, fc.base_W.theta_rad));
  const double r = fc.link_radius_m;
  for (int j = 0; j < kJoints; ++j) {
    const double L = fc.link_lengths_m[j], m = fc.link_masses_kg[j];
    // Solid capsule approximated as a solid cylinder of the link's length (COM at L/2).
    const double i_axial = 0.5 * m * r * r;
    const double i_transverse = m * (3.0 * r * r + L * L) / 12.0;
    const btVector3 parent_com_to_pivot =
        j == 0 ? btVector3(0.0, 0.0, 0.0) : btVector3(0.5 * fc.link_lengths_m[j - 1], 0.0, 0.0);
    mb.setupRevolute(j, m, btVector3(i_axial, i_transverse, i_transverse), j - 1,
                     btQuaternion::getIdentity(), btVector3(0.0, 0.0, 1.0), parent_com_to_pivot,
                     btVector3(0.5 * L, 0.0, 0.0), /*disableParentCollision=*/true);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0.0);  // Bullet's default is 0.04
  mb.setAngularDamping(0.0);
  mb.setHasSelfCollision(!options.filter_pairs);  // the filter never pairs them anyway
  mb.setCanSleep(false);
  world->addMultiBody(F.body.get());
  for (int j = 0; j < kJoints; ++j) {
    mb.setJointPos(j, deg_to_rad(fc.initial_joint_deg[j]));
    mb.setJointVel(j, 0.0);
  }

  for (int j = 0; j < kJoints; ++j) {
    btCollisionShape* shape =
        j == kDistal ? make_distal_shape(fc)
                     : own(std::make_unique<btCapsuleShapeX>(r, fc.link_lengths_m[j]));
    auto col = std::make_unique<btMultiBodyLinkCollider>(F.body.get(), j);
    col->setCollisionShape(shape);
    if (j == kDistal) {
      set_surface(*col, fc.tip.friction);
      col->setContactStiffnessAndDamping(fc.tip.stiffness_N_m, fc.tip.damping_N_s_m);
    } else {
      set_surface(*col, fc.link_friction);
      make_rigid_without_contact_damping(*col);
    }
    col->setActivationState(DISABLE_DEACTIVATION);
    tag(*col, body_ref(HAPTEX_BODY_FINGER_LINK, f, j));
    if (j == kDistal) {
      friction.add_body(col.get(), body_ref(HAPTEX_BODY_FINGER_LINK, f, j), fc.tip.friction, fc.tip.friction_kinetic);
    } else {
      friction.add_body(col.get(), body_ref(HAPTEX_BODY_FINGER_LINK, f, j), fc.link_friction, fc.link_friction);
    }
    mb.getLink(j).m_collider = col.get();
    F.colliders[j] = std::move(col);
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(kJoints + 1);
  local_origin.resize(kJoints + 1);
  mb.forwardKinematics(world_to_local, local_origin);
  mb.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  for (int j = 0; j < kJoints; ++j) {
    const auto filter = collision_filter(options.filter_pairs, BodyRole::link, f, j);
    world->addCollisionObject(F.colliders[j].get(), filter.group, filter.mask);
  }
  for (int j = 0; j < kJoints; ++j) {
    F.limits[j] = std::make_unique<btMultiBodyJointLimitConstraint>(
        F.body.get(), j, deg_to_rad(fc.joint_min_deg[j]), deg_to_rad(fc.joint_max_deg[j]));
    F.limits[j]->finalizeMultiDof();
    world->addMultiBodyConstraint(F.limits[j].get());
  }
}

// ------------------------------------------------------------------------------------------------
// Tick callbacks. Both run inside stepSimulation, once per internal step.

void World::Impl::pre_tick() {
  solver->begin_step();
  dispatcher->begin_step();
  for (int f = 0; f < kFingers; ++f) {
    Finger& F = fingers[f];
    for (int j = 0; j < kJoints; ++j) {
      // Written, never added: Bullet clears joint torques only at the end of stepSimulation.
      const double tau = commands.joint_torque_Nm[f][j] - F.damping * F.body->getJointVel(j);
      *F.body->getJointTorqueMultiDof(j) = tau;
      F.tau_sum[j] += tau;
    }
  }
}

World::Impl::Tracked* World::Impl::find_tracked(std::uintptr_t id) {
  for (int i = 0; i < num_tracked; ++i) {
    if (tracked[i].id == id) return &tracked[i];
  }
  return nullptr;
}

void World::Impl::post_tick() {
  ++internal_steps;
  ++substeps_this_tick;
  if (bullet_only) return;  // step_bullet_only(): no contact-force bookkeeping
  const int nm = dispatcher->getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(i);
    for (int k = 0; k < man->getNumContacts(); ++k) {
      const btManifoldPoint& pt = man->getContactPoint(k);
      auto id = reinterpret_cast<std::uintptr_t>(pt.m_userPersistentData);
      if (id == 0) {
        id = next_contact_id++;
        pt.m_userPersistentData = reinterpret_cast<void*>(id);  // mutable in Bullet
      }
      Tracked* tr = find_tracked(id);
      if (tr == nullptr) {
        if (num_tracked == kMaxTracked) continue;  // more points than the view can ever hold
        tr = &tracked[num_tracked++];
        tr->id = id;
        tr->normal_impulse = 0.0;
        tr->lateral_impulse.setValue(0.0, 0.0, 0.0);
      }
      tr->normal_impulse += pt.getAppliedImpulse();
      tr->lateral_impulse += pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                             pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
    }
  }
}

// ------------------------------------------------------------------------------------------------
// The view.

void World::Impl::fill_view() {
  view.struct_size = static_cast<uint32_t>(sizeof(haptex_world_view));
  view.time_step_s = h;
  view.time_s = static_cast<double>(view.tick) * h;
  view.gravity_W_m_s2 = {scene.world.gravity_m_s2.x, scene.world.gravity_m_s2.y};
  const double n_sub = substeps_this_tick > 0 ? substeps_this_tick : 1;

  for (int f = 0; f < kFingers; ++f) {
    const Finger& F = fingers[f];
    const FingerConfig& fc = *F.config;
    haptex_finger_state& s = view.fingers[f];
    s.X_WB = {fc.base_W.x_m, fc.base_W.y_m, fc.base_W.theta_rad};
    double phi = fc.base_W.theta_rad;
    for (int j = 0; j < kJoints; ++j) {
      s.link_length_m[j] = fc.link_lengths_m[j];
      s.link_mass_kg[j] = fc.link_masses_kg[j];
      s.link_com_m[j] = 0.5 * fc.link_lengths_m[j];
      s.q_min_rad[j] = deg_to_rad(fc.joint_min_deg[j]);
      s.q_max_rad[j] = deg_to_rad(fc.joint_max_deg[j]);
      s.q_rad[j] = F.body->getJointPos(j);
      s.qd_rad_s[j] = F.body->getJointVel(j);
      s.tau_applied_Nm[j] = substeps_this_tick > 0 ? F.tau_sum[j] / n_sub : 0.0;
      phi += s.q_rad[j];
    }
    s.tip_shape = fc.tip.shape == TipShape::round ? HAPTEX_TIP_ROUND : HAPTEX_TIP_FLAT;
    s.reserved = 0;
    s.tip_radius_m = fc.tip.shape == TipShape::round ? fc.tip.radius_m : 0.0;
    s.tip_offset_m = fc.tip.thickness_m;
    s.tip_half_width_m = fc.tip.half_width_m;
    const double L2 = fc.link_lengths_m[kDistal];
    const btVector3 p_tip =
        F.body->localPosToWorld(kDistal, btVector3(0.5 * L2 + fc.tip.thickness_m, 0.0, 0.0));
    s.X_WT = {p_tip.x(), p_tip.y(), phi};
  }

  // Object: Bullet's body frame is at the centre of mass; report the pose of O.
  const btTransform& T = object->getWorldTransform();
  const btQuaternion q = T.getRotation();
  const double raw = 2.0 * std::atan2(q.z(), q.w());
  theta_O += wrap_to_pi(raw - theta_O);
  const double c = std::cos(theta_O), s = std::sin(theta_O);
  const Vec2 com = geometry.com_O;
  const double rx = c * com.x - s * com.y, ry = s * com.x + c * com.y;  // O origin -> COM, in W
  const btVector3 v = object->getLinearVelocity();
  const double w = object->getAngularVelocity().z();
  view.X_WO = {T.getOrigin().x() - rx, T.getOrigin().y() - ry, theta_O};
  view.V_WO = {v.x() + w * ry, v.y() - w * rx, w};
  view.object_mass_kg = geometry.mass_kg;
  view.object_inertia_zz_kg_m2 = geometry.inertia_zz_kg_m2;
  view.palm_top_y_m = scene.hand.palm.enabled ? scene.hand.palm.top_y_m : std::nan("");
  fill_contacts();
}

void World::Impl::fill_contacts() {
  int n = 0;
  int truncated = 0;
  const int nm = dispatcher->getNumManifolds();
  for (int i = 0; i < nm; ++i) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(i);
    for (int k = 0; k < man->getNumContacts(); ++k) {
      if (n == HAPTEX_MAX_CONTACTS) {
        truncated = 1;
        continue;
      }
      const btManifoldPoint& pt = man->getContactPoint(k);
      haptex_contact& c = view.contacts[n++];
      c.body_a = ref_of(man->getBody0());
      c.body_b = ref_of(man->getBody1());
      const btVector3& pa = pt.getPositionWorldOnA();
      const btVector3& pb = pt.getPositionWorldOnB();
      c.p_W_on_a = {pa.x(), pa.y()};
      c.p_W_on_b = {pb.x(), pb.y()};
      c.z_W_m = 0.5 * (pa.z() + pb.z());
      const btVector3& nb = pt.m_normalWorldOnB;  // from B into A
      const double len = std::hypot(nb.x(), nb.y());
      c.n_W = len > 0.0 ? haptex_vec2{nb.x() / len, nb.y() / len} : haptex_vec2{0.0, 0.0};
      const Tracked* tr = find_tracked(reinterpret_cast<std::uintptr_t>(pt.m_userPersistentData));
      if (tr != nullptr) {
        c.normal_force_N = tr->normal_impulse / h;
        const haptex_vec2 t_W{-c.n_W.y, c.n_W.x};
        c.tangential_force_N =
            (tr->lateral_impulse.x() * t_W.x + tr->lateral_impulse.y() * t_W.y) / h;
      } else {
        c.normal_force_N = 0.0;
        c.tangential_force_N = 0.0;
      }
      c.penetration_m = -pt.getDistance();
    }
  }
  for (int i = n; i < HAPTEX_MAX_CONTACTS; ++i) std::memset(&view.contacts[i], 0, sizeof view.contacts[i]);
  view.num_contacts = n;
  view.contacts_truncated = truncated;
}

StepReport World::Impl::check_state() const {
  auto fail = [&](const std::string& what) {
    StepReport r;
    r.ok = false;
    char t[64];
    std::snprintf(t, sizeof t, "%.6g", view.time_s);
    r.reason = what + " at t = " + t + " s (tick " + std::to_string(view.tick) + ")";
    return r;
  };
  if (substeps_this_tick != substeps) {
    return fail("Bullet took " + std::to_string(substeps_this_tick) + " internal steps instead of " +
                std::to_string(substeps));
  }
  for (int f = 0; f < kFingers; ++f) {
    const haptex_finger_state& s = view.fingers[f];
    for (int j = 0; j < kJoints; ++j) {
      if (!finite(s.q_rad[j]) || !finite(s.qd_rad_s[j]) || !finite(s.tau_applied_Nm[j])) {
        return fail(std::string(f == 0 ? "left" : "right") + " finger joint " + std::to_string(j) +
                    " state is not finite (q = " + fmt_double(s.q_rad[j]) +
                    " rad, qd = " + fmt_double(s.qd_rad_s[j]) + " rad/s)");
      }
    }
  }
  const haptex_pose2& X = view.X_WO;
  const haptex_twist2& V = view.V_WO;
  if (!finite(X.x_m) || !finite(X.y_m) || !finite(X.theta_rad) || !finite(V.vx_m_s) ||
      !finite(V.vy_m_s) || !finite(V.omega_rad_s)) {
    return fail("object state is not finite");
  }
  for (int i = 0; i < view.num_contacts; ++i) {
    const haptex_contact& c = view.contacts[i];
    if (!finite(c.normal_force_N) || !finite(c.tangential_force_N) || !finite(c.penetration_m) ||
        !finite(c.p_W_on_a.x) || !finite(c.p_W_on_a.y) || !finite(c.p_W_on_b.x) ||
        !finite(c.p_W_on_b.y)) {
      return fail("contact " + std::to_string(i) + " is not finite");
    }
  }
  if (std::abs(X.x_m) > kSceneHalfExtent_m || std::abs(X.y_m) > kSceneHalfExtent_m) {
    return fail("object left the scene (x = " + fmt_double(X.x_m) + " m, y = " +
                fmt_double(X.y_m) + " m; limit |x|, |y| <= " + fmt_double(kSceneHalfExtent_m) +
                " m)");
  }
  return {};
}

// ------------------------------------------------------------------------------------------------

World::World(const SceneConfig& scene, const WorldOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}

World::~World() = default;

const haptex_world_view& World::view() const { return impl_->view; }

const SceneConfig& World::scene() const { return impl_->scene; }

long World::internal_steps() const { return impl_->internal_steps; }

StepReport World::step(const haptex_commands& commands) {
  Impl& w = *impl_;
  for (int f = 0; f < kFingers; ++f) {
    for (int j = 0; j < kJoints; ++j) {
      if (!finite(commands.joint_torque_Nm[f][j])) {
        StepReport r;
        r.ok = false;
        r.reason = "joint torque command [" + std::to_string(f) + "][" + std::to_string(j) +
                   "] = " + fmt_double(commands.joint_torque_Nm[f][j]) +
                   " is not finite; the world was not stepped (tick " +
                   std::to_string(w.view.tick) + ")";
        return r;
      }
    }
  }
  w.commands = commands;
  w.substeps_this_tick = 0;
  w.num_tracked = 0;
  for (auto& F : w.fingers) F.tau_sum.fill(0.0);

  if (w.object_force_W.x != 0.0 || w.object_force_W.y != 0.0) {
    // held over every substep: Bullet clears applied forces only at the end of stepSimulation
    w.object->applyCentralForce(btVector3(w.object_force_W.x, w.object_force_W.y, 0.0));
    w.object_force_W = {0.0, 0.0};
  }
  w.world->stepSimulation(w.h + 0.5 * w.h_sub, w.substeps, w.h_sub);

  ++w.view.tick;
  w.fill_view();
  return w.check_state();
}

void World::step_bullet_only(const haptex_commands& commands) {
  Impl& w = *impl_;
  w.commands = commands;
  w.substeps_this_tick = 0;
  w.num_tracked = 0;
  for (auto& F : w.fingers) F.tau_sum.fill(0.0);
  w.bullet_only = true;
  w.world->stepSimulation(w.h + 0.5 * w.h_sub, w.substeps, w.h_sub);
  w.bullet_only = false;
  ++w.view.tick;
}

void World::sync_view() {
  Impl& w = *impl_;
  w.num_tracked = 0;
  w.fill_view();
}

WorldStepStats World::last_step_stats() const {
  const Impl& w = *impl_;
  WorldStepStats s;
  s.broadphase_pairs = w.world->getBroadphase()->getOverlappingPairCache()->getNumOverlappingPairs();
  s.narrowphase_pairs = w.dispatcher->narrowphase_pairs();
  s.manifolds = w.dispatcher->getNumManifolds();
  for (int i = 0; i < s.manifolds; ++i) s.contact_points += w.dispatcher->getManifoldByIndexInternal(i)->getNumContacts();
  const auto& rows = w.solver->rows();
  s.multibody_contact_rows = rows.multibody_contact;
  s.rigid_contact_rows = rows.rigid_contact;
  s.limit_rows = rows.multibody_non_contact;
  s.limit_constraints = w.world->getNumMultiBodyConstraints();
  return s;
}

haptex_vec2 World::link_point_W(int finger, int link, haptex_vec2 p_L) const {
  if (finger < 0 || finger >= kFingers || link < 0 || link >= kJoints) {
    throw std::out_of_range("World::link_point_W: finger " + std::to_string(finger) + ", link " +
                            std::to_string(link) + " does not exist");
  }
  const Impl::Finger& F = impl_->fingers[finger];
  const btVector3 p =
      F.body->localPosToWorld(link, btVector3(p_L.x - 0.5 * F.length_m[link], p_L.y, 0.0));
  return {p.x(), p.y()};
}

void World::set_object_force_W(haptex_vec2 force_N) { impl_->object_force_W = force_N; }

std::vector<World::FrictionPair> World::friction_pairs() const {
  std::vector<FrictionPair> out;
  for (const auto& p : impl_->friction.pairs())
    out.push_back(FrictionPair{p.a, p.b, p.slipping, p.mu, p.tangential_speed_m_s, p.transitions});
  return out;
}

bool World::fingertip_friction_pair(int finger, FrictionPair& out) const {
  const auto is_pad = [finger](const haptex_body_ref& r) {
    return r.kind == HAPTEX_BODY_FINGER_LINK && r.finger == finger && r.link == HAPTEX_JOINTS_PER_FINGER - 1;
  };
  for (const auto& p : impl_->friction.pairs()) {
    const bool pad_object = (is_pad(p.a) && p.b.kind == HAPTEX_BODY_OBJECT) || (is_pad(p.b) && p.a.kind == HAPTEX_BODY_OBJECT);
    if (!pad_object) continue;
    out = FrictionPair{p.a, p.b, p.slipping, p.mu, p.tangential_speed_m_s, p.transitions};
    return true;
  }
  return false;
}

World::OutOfPlane World::object_out_of_plane() const {
  const btRigidBody& o = *impl_->object;
  const btQuaternion q = o.getWorldTransform().getRotation();
  OutOfPlane r;
  r.z_m = o.getWorldTransform().getOrigin().z();
  r.vz_m_s = o.getLinearVelocity().z();
  r.omega_x_rad_s = o.getAngularVelocity().x();
  r.omega_y_rad_s = o.getAngularVelocity().y();
  r.quat_x = q.x();
  r.quat_y = q.y();
  return r;
}

namespace world_checks {

SupportCheck round_pad_support(const TipConfig& tip, long random_directions, uint64_t seed) {
  RoundPad pad = round_pad(tip);
  const world_detail::RoundPadShape shape(std::move(pad.points), kArcSegments, pad.half_angle_rad, pad.margin_m);
  SupportCheck result;
  auto check = [&](const btVector3& d) {
    ++result.directions;
    const btVector3 a = shape.localGetSupportingVertexWithoutMargin(d);
    const btVector3 b = shape.support_by_full_scan(d);
    if (a.x() != b.x() || a.y() != b.y() || a.z() != b.z()) ++result.mismatches;
  };
  // Axes, their diagonals, directions nearly along z and toward the arc's ends, and zero.
  const double tiny[] = {0.0, 1e-300, 1e-17, 1e-9, 1e-7, 1e-6, 1e-5, 1e-3};
  for (double e : tiny) {
    for (double sz : {-1.0, 0.0, 1.0}) {
      for (double sx : {-1.0, 0.0, 1.0}) {
        for (double sy : {-1.0, 0.0, 1.0}) check(btVector3(sx * e, sy * e, sz));
      }
      for (int k = 0; k <= 8 * kArcSegments; ++k) {  // every arc angle, and between facets
        const double a = -kPi + 2.0 * kPi * k / (8 * kArcSegments);
        check(btVector3(std::cos(a), std::sin(a), sz * e));
        check(btVector3(e * std::cos(a), e * std::sin(a), sz));
      }
    }
  }
  // Random directions, isotropic and concentrated near the plane.
  uint64_t x = seed ? seed : 1;
  auto uniform = [&x]() {  // xorshift64*: a test-only stream, seeded by the caller
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    return static_cast<double>((x * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
  };
  for (long i = 0; i < random_directions; ++i) {
    const double a = 2.0 * kPi * uniform();
    const double z = (uniform() - 0.5) * (i % 2 ? 2.0 : 1e-3);
    const double scale = std::exp2(60.0 * (uniform() - 0.5));  // the direction's length is arbitrary
    check(btVector3(scale * std::cos(a), scale * std::sin(a), scale * z));
  }
  return result;
}

}  // namespace world_checks

}  // namespace haptex
