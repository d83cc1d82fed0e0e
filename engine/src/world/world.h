// The physics world: the only module that includes Bullet.
//
// Builds, from a SceneConfig, the paper's planar hand (static palm, two 3-revolute-joint fingers as
// btMultiBody with joint limits) with soft fingertip pads, and an object locked to the hand plane
// (x, y, rotation about z). One call to step() applies the commanded joint torques (written, not
// accumulated, at every internal substep) and advances exactly one tick of `time_step_s` made of
// `substeps` fixed internal steps. A fresh World is built for every trial: Bullet's reset-in-place
// is not bit-reproducible once contacts have existed.
//
// The view() is a read-only snapshot in the project's own C types (plugin_abi.h). Contact forces
// in it are averaged over the substeps of the last tick: normal_force_N and tangential_force_N of
// a point are (sum over the tick's substeps of its impulses) / time_step_s, a point counting zero
// in the substeps before it appeared. Points that vanished before the end of the tick are not
// reported. All manifold points are listed, speculative ones (penetration_m < 0) included.
//
// What the material values of a SceneConfig mean here:
//  * Friction. Bullet's pair coefficient is the PRODUCT of the two bodies' values (clamped to
//    10). Bodies carry a static and a kinetic value: palm = (palm.friction,
//    palm.friction_kinetic), object = (friction_static, friction_kinetic), finger links 0 and 1 =
//    link_friction for both, the whole distal link (its capsule and its pad) = (tip.friction,
//    tip.friction_kinetic). So pad–object μs = tip.friction × friction_static and μk = the product
//    of the kinetic values. Each pair of bodies in contact sticks or slips
//    (stick_slip_friction.h): the solver gets μs while it sticks, μk while it slips; it slips
//    once the friction it needs saturates at μs and sticks again once the sliding stops (relative
//    speed below 0.1 mm/s with friction below μk·N). With the paper's 1.0 everywhere (μs = μk)
//    every pair has μ = 1 and the model does nothing. A kinetic value above its static one (a
//    scene built in code that lowers only `friction`) counts as the static one.
//  * Stiffness and damping. Only the distal-link collider is soft (tip.stiffness_N_m,
//    tip.damping_N_s_m); palm, object and links 0/1 are rigid and carry contact damping 0.
//    Bullet combines a pair as k = 1/(1/kA + 1/kB) (a rigid body counts as 1e30) and d = dA + dB,
//    so pad–object and pad–(other finger's link 0/1) pairs get exactly the pad's k and d; a
//    pad–pad contact gets the series k and the summed d. (The palm touches only the object.) k and d belong to the PAIR: the world
//    shares them among Bullet's points of that pair (weighted by penetration, see world.cc), so
//    the pair pushes with k·δ + (implicit) d·δ̇ whether Bullet keeps one point or four.
//  * Joint damping joint_damping_Nm_s_rad is applied as the explicit torque -d·q̇ (q̇ at the start
//    of each internal step); it must stay below 2·I/h_sub (checked at construction).
#pragma once

#include <haptex/plugin_abi.h>

#include "core/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace haptex {

// How the world sets Bullet up. The defaults are the tuned set-up; WorldOptions::naive() builds
// the world the way a plain Bullet program does (every body in the default collision group
// against every other, each finger colliding with itself, Bullet's 2 cm AABB growth, the round
// pad as a btConvexHullShape) and is kept so that benchmarks measure the gain. Each tuning is
// separately switchable so tests can check that it leaves the physics as it was
// (tests/engine/world/world_setup_test.cc). Details in world/bullet_setup.h and
// world/round_pad_shape.h.
//
// Joint limits are btMultiBodyJointLimitConstraint in every set-up: Bullet 3.24 adds a limit's
// solver row only in an internal step that starts with the joint at or beyond that limit
// (btMultiBodyJointLimitConstraint::createConstraintRows), so joints away from their limits
// already cost no rows (last_step_stats().limit_rows). In every set-up the broadphase's
// deterministic pair pass sorts into an array it keeps, so a steady-state step allocates nothing
// (Bullet's own allocates once per internal step; tests/perf/allocation_test.cc).
struct WorldOptions {
  // Collision groups and masks: only palm–object, object–link and link–(other finger's link)
  // pairs. Off: everything against everything, finger self-collision on.
  bool filter_pairs = true;
  // Broadphase AABBs grown by the largest contact-breaking threshold instead of 2 cm, and no
  // narrowphase for pairs whose exact AABBs are apart.
  bool cull_narrowphase = true;
  // The round pad's hull answered analytically (same support points, bit for bit).
  bool fast_round_pad = true;

  static WorldOptions naive() { return {false, false, false}; }
};

// What Bullet did in the last internal step (for benchmarks and tests).
struct WorldStepStats {
  int broadphase_pairs = 0;       // pairs in Bullet's broadphase pair cache
  int narrowphase_pairs = 0;      // of those, pairs whose collision algorithm ran
  int manifolds = 0;              // persistent manifolds (pairs whose shapes came close)
  int contact_points = 0;         // points in them, speculative ones included
  int multibody_contact_rows = 0; // solver normal rows of contacts with a finger link
  int rigid_contact_rows = 0;     // solver normal rows of rigid–rigid contacts (object–palm)
  int limit_rows = 0;             // solver rows of joint limits
  int limit_constraints = 0;      // joint-limit constraints in the world
};

struct StepReport {
  bool ok = true;
  std::string reason;  // set when !ok, e.g. "object state is not finite at t = 1.234 s"
};

class World {
 public:
  // @throws ConfigError if Bullet cannot build the scene as described (for example initial joint
  // angles outside the limits). Checks at construction that the Bullet library linked is the
  // double-precision build and aborts with a clear message if not.
  explicit World(const SceneConfig& scene, const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The state after the last step (or the initial state before any step).
  const haptex_world_view& view() const;

  // Applies `commands` (joint torques, held constant over the tick) and advances one tick.
  // Never throws; reports non-finite state as !ok.
  StepReport step(const haptex_commands& commands);

  const SceneConfig& scene() const;

  // For benchmarks: one tick of Bullet alone, as step() takes it (the same torques written in
  // every internal step, the same internal steps, solver and soft-contact sharing) but without
  // the contact-force bookkeeping, the view and the checks. view() is not updated; sync_view()
  // refreshes it (contact forces of ticks stepped this way read 0). The physics is bit for bit
  // that of step() with the same commands.
  void step_bullet_only(const haptex_commands& commands);
  void sync_view();

  WorldStepStats last_step_stats() const;

  // Ground truth for tests: the world-frame position of a point given in the local frame of a
  // finger link (Bullet's own link transform). Link frame: origin at the link's joint, x along
  // the link.
  haptex_vec2 link_point_W(int finger, int link, haptex_vec2 p_L) const;

  // Number of internal Bullet steps taken since construction.
  long internal_steps() const;

  // For tests and analytic plants (a block pulled through a spring, a kicked object): a force on
  // the object's centre of mass, world frame, applied during the next step() only (all of its
  // substeps) and then cleared.
  void set_object_force_W(haptex_vec2 force_N);

  // The contact pairs whose static and kinetic coefficients differ, as the last internal step's
  // solve saw them (empty when every body has μs = μk).
  struct FrictionPair {
    haptex_body_ref a{};
    haptex_body_ref b{};
    bool slipping = false;
    double mu = 0.0;                    // the coefficient the solve used
    double tangential_speed_m_s = 0.0;  // relative tangential speed the stick/slip decision saw
    long transitions = 0;               // stick <-> slip changes since the pair made contact
  };
  std::vector<FrictionPair> friction_pairs() const;
  // The pair between finger `finger`'s distal link (its pad) and the object, without allocating
  // (the runner asks every tick): false when that pair is not in contact or has μs = μk (then it
  // cannot stick and slip).
  bool fingertip_friction_pair(int finger, FrictionPair& out) const;

  // Ground truth for tests: the object's out-of-plane state, which the planar lock (linear factor
  // (1, 1, 0), angular factor (0, 0, 1)) should keep at exactly zero. quat_x/quat_y are the x and y
  // components of the body's orientation quaternion (0 for a pure rotation about z).
  struct OutOfPlane {
    double z_m = 0.0;
    double vz_m_s = 0.0;
    double omega_x_rad_s = 0.0;
    double omega_y_rad_s = 0.0;
    double quat_x = 0.0;
    double quat_y = 0.0;
  };
  OutOfPlane object_out_of_plane() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace haptex
