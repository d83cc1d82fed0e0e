// The trial's seeded random stream: xoshiro256** seeded through SplitMix64. Implemented here (not
// with <random> distributions) so that the sequence of draws is fixed by this code alone and not
// by the standard library's implementation of its distributions.
#pragma once

#include <haptex/plugin_abi.h>

#include <cstdint>

namespace haptex {

class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next_u64();
  double uniform01();  // [0, 1), 53 random bits
  double normal();     // standard normal (Marsaglia polar method)
  // An independent stream for one consumer, derived from this stream's seed and a stream id.
  Rng fork(uint64_t stream_id) const;
  // A C view for plugins; valid while this object lives.
  haptex_rng c_handle();

 private:
  uint64_t seed_;
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// SplitMix64 step, used for seeding and for deriving seeds (e.g. per sweep point).
uint64_t splitmix64(uint64_t& state);
uint64_t derive_seed(uint64_t base_seed, uint64_t id);

}  // namespace haptex
