#include "core/rng.h"

#include <cmath>

namespace haptex {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t derive_seed(uint64_t base_seed, uint64_t id) {
  uint64_t state = base_seed ^ (0xd1b54a32d192ed03ULL * (id + 1));
  splitmix64(state);
  return splitmix64(state);
}

Rng::Rng(uint64_t seed) : seed_(seed) {
  uint64_t state = seed;
  for (uint64_t& word : s_) word = splitmix64(state);
}

static inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t Rng::next_u64() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * factor;
  has_spare_ = true;
  return u * factor;
}

Rng Rng::fork(uint64_t stream_id) const { return Rng(derive_seed(seed_, stream_id)); }

haptex_rng Rng::c_handle() {
  haptex_rng handle{};
  handle.context = this;
  handle.next_u64 = [](void* c) { return static_cast<Rng*>(c)->next_u64(); };
  handle.uniform01 = [](void* c) { return static_cast<Rng*>(c)->uniform01(); };
  handle.normal = [](void* c) { return static_cast<Rng*>(c)->normal(); };
  return handle;
}

}  // namespace haptex
