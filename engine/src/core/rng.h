// The trial's seeded random stream: xoshiro256** seeded through SplitMix64. Implemented here (not
// with <random> distributions) so that the sequence of draws is fixed by this code alone and not
// by the standard library's implementation of its distributions.
//
// Normal draws: the ziggurat method (Marsaglia & Tsang 2000, "The Ziggurat Method for Generating
// Random Variables", J. Stat. Softw. 5(8)) with 256 layers: one 64-bit draw gives the layer, the
// sign and a 53-bit uniform; 98.8 % of draws are accepted at once with a multiply and a compare,
// the rest by the exact wedge test or Marsaglia's tail sampler. Exactly N(0, 1) up to the 2^-53
// resolution of the uniform; about 4 times as fast as the polar method it replaced (which spent
// a log, a square root and a division per pair: the 128 noise draws of two 8 × 8 tactile arrays
// were a third of their cost).
#pragma once

#include <haptex/plugin_abi.h>

#include <cstdint>

namespace haptex {

class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next_u64();
  double uniform01();  // [0, 1), 53 random bits
  double normal();     // standard normal (ziggurat)
  void normal_fill(double* out, int count);  // `count` normal() draws, in order
  // An independent stream for one consumer, derived from this stream's seed and a stream id.
  Rng fork(uint64_t stream_id) const;
  // A C view for plugins; valid while this object lives.
  haptex_rng c_handle();

 private:
  uint64_t seed_;
  uint64_t s_[4];
};

// SplitMix64 step, used for seeding and for deriving seeds (e.g. per sweep point).
uint64_t splitmix64(uint64_t& state);
uint64_t derive_seed(uint64_t base_seed, uint64_t id);

}  // namespace haptex
