// Random streams for sampling: PCG32 (O'Neill, "PCG: A Family of Simple
// Fast Space-Efficient Statistically Good Algorithms for Random Number
// Generation", 2014), one stream per pixel, seeded from (seed, pixel) by
// SplitMix64 (Steele et al. 2014), so a pixel's samples do not depend on
// which thread renders it or in what order.
//
// Consumes: a seed and a pixel index.
// Produces: uniform floats in [0, 1).
#pragma once

#include <cstdint>

namespace candela::gi {

inline uint64_t split_mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

class Random {
 public:
  Random(uint64_t seed, uint64_t stream) {
    increment_ = (split_mix64(stream ^ 0x5851f42d4c957f2dull) << 1u) | 1u;
    state_ = 0;
    next();
    state_ += split_mix64(seed);
    next();
  }

  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + increment_;
    const uint32_t shifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rotation = static_cast<uint32_t>(old >> 59u);
    return (shifted >> rotation) | (shifted << ((~rotation + 1u) & 31u));
  }

  // [0, 1): 24 random bits, so 1 is never returned.
  float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }

 private:
  uint64_t state_ = 0;
  uint64_t increment_ = 1;
};

}  // namespace candela::gi
