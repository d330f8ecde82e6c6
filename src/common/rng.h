// PCG32 (O'Neill 2014): small, fast, statistically strong, with independent streams, so
// every pixel / test gets a reproducible stream from (seed, index).
#pragma once
#include <cstdint>

namespace nusselt {

class Pcg32 {
public:
  explicit Pcg32(uint64_t seed = 0, uint64_t stream = 0) { reseed(seed, stream); }
  void reseed(uint64_t seed, uint64_t stream) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    next_u32();
    state_ += seed;
    next_u32();
  }
  uint32_t next_u32() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
  }
  // Uniform in [0, 1): 53 random bits for double, 24 for float.
  double next_double() {
    const uint64_t hi = next_u32(), lo = next_u32();
    return double(((hi << 32) | lo) >> 11) * 0x1.0p-53;
  }
  float next_float() { return float(next_u32() >> 8) * 0x1.0p-24f; }

private:
  uint64_t state_ = 0, inc_ = 1;
};

// A 64-bit mix (splitmix64 finaliser) for deriving seeds from indices.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

} // namespace nusselt
