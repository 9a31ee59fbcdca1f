#pragma once
/// Deterministic random numbers. std:: distributions are implementation-defined, so every draw
/// in Foresight comes from these (xoshiro256** seeded by SplitMix64), and draws that must not
/// depend on the thread schedule use the counter-based `hashUniform`.
#include <cmath>
#include <cstdint>

namespace foresight {

inline uint64_t splitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Stateless hash of up to three counters and a seed, uniform over 64 bits.
inline uint64_t hash64(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  uint64_t s = seed;
  uint64_t h = splitMix64(s);
  s = h ^ a;
  h = splitMix64(s);
  s = h ^ b;
  h = splitMix64(s);
  s = h ^ c;
  return splitMix64(s);
}

/// hash64(seed, a, b, c) for many draws under one (seed, a), e.g. every pixel of a frame: the
/// shared half of the chain is computed once, the per-pixel part once per b.
class Hash64Prefix {
 public:
  Hash64Prefix(uint64_t seed, uint64_t a) : h_(step(step(seed) ^ a)) {}
  /// The state after b; hash64(seed, a, b, c) == finish(after(b), c).
  uint64_t after(uint64_t b) const { return step(h_ ^ b); }
  static uint64_t finish(uint64_t after_b, uint64_t c) { return step(after_b ^ c); }

 private:
  static uint64_t step(uint64_t state) { return splitMix64(state); }  // on a copy
  uint64_t h_;
};

/// Uniform in [0, 1) from a 64-bit value (53 mantissa bits).
inline double toUnit(uint64_t x) { return double(x >> 11) * 0x1.0p-53; }

class Rng {
 public:
  explicit Rng(uint64_t seed) {
    uint64_t s = seed;
    for (auto& w : s_) w = splitMix64(s);
  }

  uint64_t next() {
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

  /// Uniform in [0, 1).
  double uniform() { return toUnit(next()); }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (inclusive), unbiased.
  int64_t uniformInt(int64_t lo, int64_t hi) {
    const uint64_t range = uint64_t(hi - lo) + 1;
    if (range == 0) return int64_t(next());
    const uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    uint64_t x;
    do {
      x = next();
    } while (x >= limit);
    return lo + int64_t(x % range);
  }
  bool bernoulli(double p) { return uniform() < p; }
  /// Standard normal (Box–Muller, one value per call).
  double normal() {
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  /// Independent child engine, e.g. one per subsystem, derived from this one's seed stream.
  Rng split() { return Rng(next()); }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace foresight
