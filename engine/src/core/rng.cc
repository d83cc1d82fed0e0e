#include "core/rng.h"

#include <cmath>
#include <cstring>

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

namespace {

// The 256-layer ziggurat of the standard normal density f(x) = exp(−x²/2) (unnormalised). Layer
// i is the strip between f(x_i) and f(x_{i+1}) with x_0 = v / f(r), x_1 = r, x_256 = 0; every
// layer, the base with its tail included, has area v. Constants from Marsaglia & Tsang (2000).
struct Ziggurat {
  static constexpr int kLayers = 256;
  static constexpr double kTail = 3.6541528853610088;  // r
  static constexpr double kArea = 4.92867323399e-3;    // v
  double x[kLayers + 1];
  double f[kLayers + 1];
  Ziggurat() {
    x[0] = kArea / std::exp(-0.5 * kTail * kTail);
    x[1] = kTail;
    for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(kArea / x[i] + std::exp(-0.5 * x[i] * x[i])));
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }
};

// built at load time (namespace scope: no initialisation guard on the draw's fast path)
const Ziggurat kZiggurat;

inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// One xoshiro256** step on a state held in locals (so a batch keeps it in registers).
inline uint64_t xoshiro_next(uint64_t& s0, uint64_t& s1, uint64_t& s2, uint64_t& s3) {
  const uint64_t result = rotl(s1 * 5, 7) * 9;
  const uint64_t t = s1 << 17;
  s2 ^= s0;
  s3 ^= s1;
  s1 ^= s2;
  s0 ^= s3;
  s2 ^= t;
  s3 = rotl(s3, 45);
  return result;
}

// [0, 1) from the top 53 bits (through int64: the conversion of a value known to fit is one
// instruction, the unsigned one is not)
inline double unit_interval(uint64_t bits) { return static_cast<double>(static_cast<int64_t>(bits >> 11)) * 0x1.0p-53; }

// x with the sign bit of `bits` bit 8 (branch-free: the sign is a coin flip, so a branch on it
// would be mispredicted half the time)
inline double with_sign(double x, uint64_t bits) {
  uint64_t v;
  std::memcpy(&v, &x, sizeof v);
  v ^= (bits & 0x100) << 55;
  std::memcpy(&x, &v, sizeof v);
  return x;
}

// A normal draw from the ziggurat; `next` gives the 64-bit draws.
template <class Next>
inline double ziggurat_normal(Next&& next) {
  const Ziggurat& z = kZiggurat;
  for (;;) {
    const uint64_t bits = next();
    const int layer = static_cast<int>(bits & 0xff);
    const double x = unit_interval(bits) * z.x[layer];
    if (x < z.x[layer + 1]) return with_sign(x, bits);  // inside the layer's rectangle under f
    if (layer == 0) {
      // the tail beyond r (Marsaglia 1964): x = r + a with a ~ Exp(r), accepted with e^{−a²/2}
      double a, b;
      do {
        a = -std::log(1.0 - unit_interval(next())) / Ziggurat::kTail;
        b = -std::log(1.0 - unit_interval(next()));
      } while (b + b < a * a);
      return with_sign(Ziggurat::kTail + a, bits);
    }
    // the wedge between the rectangles: accept under the density
    const double y = z.f[layer] + unit_interval(next()) * (z.f[layer + 1] - z.f[layer]);
    if (y < std::exp(-0.5 * x * x)) return with_sign(x, bits);
  }
}

}  // namespace

uint64_t Rng::next_u64() { return xoshiro_next(s_[0], s_[1], s_[2], s_[3]); }

double Rng::uniform01() { return unit_interval(next_u64()); }

double Rng::normal() {
  return ziggurat_normal([this] { return next_u64(); });
}

void Rng::normal_fill(double* out, int count) {
  uint64_t s0 = s_[0], s1 = s_[1], s2 = s_[2], s3 = s_[3];
  auto next = [&] { return xoshiro_next(s0, s1, s2, s3); };
  for (int i = 0; i < count; ++i) out[i] = ziggurat_normal(next);
  s_[0] = s0;
  s_[1] = s1;
  s_[2] = s2;
  s_[3] = s3;
}

Rng Rng::fork(uint64_t stream_id) const { return Rng(derive_seed(seed_, stream_id)); }

haptex_rng Rng::c_handle() {
  haptex_rng handle{};
  handle.context = this;
  handle.next_u64 = [](void* c) { return static_cast<Rng*>(c)->next_u64(); };
  handle.uniform01 = [](void* c) { return static_cast<Rng*>(c)->uniform01(); };
  handle.normal = [](void* c) { return static_cast<Rng*>(c)->normal(); };
  handle.normal_fill = [](void* c, double* out, int32_t count) { static_cast<Rng*>(c)->normal_fill(out, count); };
  return handle;
}

}  // namespace haptex
