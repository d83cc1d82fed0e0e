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
//    10). Bodies carry: palm = palm.friction, object = object.friction_static (the stick-slip
//    model comes later), finger links 0 and 1 = link_friction, the whole distal link (its
//    capsule and its pad) = tip.friction. So pad–object μ = tip.friction × friction_static, and
//    with the paper's 1.0 on every body every pair has μ = 1.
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

namespace haptex {

struct StepReport {
  bool ok = true;
  std::string reason;  // set when !ok, e.g. "object state is not finite at t = 1.234 s"
};

class World {
 public:
  // @throws ConfigError if Bullet cannot build the scene as described (for example initial joint
  // angles outside the limits). Checks at construction that the Bullet library linked is the
  // double-precision build and aborts with a clear message if not.
  explicit World(const SceneConfig& scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The state after the last step (or the initial state before any step).
  const haptex_world_view& view() const;

  // Applies `commands` (joint torques, held constant over the tick) and advances one tick.
  // Never throws; reports non-finite state as !ok.
  StepReport step(const haptex_commands& commands);

  const SceneConfig& scene() const;

  // Ground truth for tests: the world-frame position of a point given in the local frame of a
  // finger link (Bullet's own link transform). Link frame: origin at the link's joint, x along
  // the link.
  haptex_vec2 link_point_W(int finger, int link, haptex_vec2 p_L) const;

  // Number of internal Bullet steps taken since construction.
  long internal_steps() const;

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
