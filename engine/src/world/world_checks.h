// Checks of the world's Bullet set-up that tests run directly (std-only header: tests never
// include Bullet).
#pragma once

#include "core/scene.h"

#include <cstdint>

namespace haptex::world_checks {

struct SupportCheck {
  long directions = 0;
  long mismatches = 0;  // directions where RoundPadShape's support point differs from the full scan
};

// Builds the round pad of `tip` as World does and compares, bit for bit, RoundPadShape's support
// point with the full scan over the same points (what btConvexHullShape answers): axes, near-z
// and zero directions, every arc angle, and `random_directions` random ones from `seed`.
SupportCheck round_pad_support(const TipConfig& tip, long random_directions, uint64_t seed);

}  // namespace haptex::world_checks
