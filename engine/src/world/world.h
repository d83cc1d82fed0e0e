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
// in it are averaged over the substeps of the last tick.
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

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace haptex
