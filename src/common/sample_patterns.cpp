#include "common/sample_patterns.h"

#include <cmath>

#include "common/rng.h"

namespace nusselt {

bool parse_pattern(const std::string& name, Pattern* out) {
  if (name == "independent")
    *out = Pattern::independent;
  else if (name == "stratified")
    *out = Pattern::stratified;
  else if (name == "sobol")
    *out = Pattern::sobol;
  else
    return false;
  return true;
}

const char* pattern_name(Pattern p) {
  switch (p) {
  case Pattern::independent:
    return "independent";
  case Pattern::stratified:
    return "stratified";
  case Pattern::sobol:
    return "sobol";
  }
  return "?";
}

namespace {

uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
  x = ((x >> 8) & 0x00FF00FFu) | ((x & 0x00FF00FFu) << 8);
  return (x >> 16) | (x << 16);
}

// Second Sobol dimension (primitive polynomial x + 1): direction numbers v_k = v_{k-1} ^
// (v_{k-1} >> 1), v_0 = 2^31, bit-reversed representation.
uint32_t sobol_dim1(uint32_t i) {
  uint32_t v = 1u << 31, r = 0;
  for (; i; i >>= 1, v ^= v >> 1)
    if (i & 1) r ^= v;
  return r;
}

// A hash-based permutation in which each bit depends only on lower bits of a
// bit-reversed value: applied between two reversals it is a nested uniform (Owen)
// scramble (Laine-Karras construction; constants from Burley 2020).
uint32_t lk_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(lk_permutation(reverse_bits(x), seed));
}

double to_unit(uint32_t x) {
  return std::fmin(double(x) * 0x1.0p-32, 0x1.fffffffffffffp-1);
}

} // namespace

Vec2<double> sobol_owen_2d(uint32_t i, uint32_t seed) {
  // Shuffle the index order too (Owen scrambling of the index), then scramble each
  // dimension with its own seed.
  const uint32_t idx = owen_scramble(i, uint32_t(mix64(seed)));
  const uint32_t a = reverse_bits(idx), b = sobol_dim1(idx);
  return {to_unit(owen_scramble(a, uint32_t(mix64(seed + 1)))),
          to_unit(owen_scramble(b, uint32_t(mix64(seed + 2))))};
}

void square_grid(uint64_t n, uint32_t* nx, uint32_t* ny) {
  uint64_t a = uint64_t(std::sqrt(double(n)));
  while (a > 1 && n % a) --a;
  if (a == 0) a = 1;
  *nx = uint32_t(a);
  *ny = uint32_t(n / a);
}

std::vector<Vec2<double>> make_pattern(Pattern p, uint64_t count, uint64_t seed) {
  std::vector<Vec2<double>> pts;
  pts.reserve(count);
  Pcg32 rng(seed, 0x4e757373656c74ULL);
  switch (p) {
  case Pattern::independent:
    for (uint64_t i = 0; i < count; ++i) pts.push_back({rng.next_double(), rng.next_double()});
    break;
  case Pattern::stratified: {
    uint32_t nx = 1, ny = 1;
    square_grid(count, &nx, &ny);
    for (uint64_t i = 0; i < count; ++i)
      pts.push_back(jitter_in_stratum(uint32_t(i), nx, ny, {rng.next_double(), rng.next_double()}));
    break;
  }
  case Pattern::sobol:
    for (uint64_t i = 0; i < count; ++i) pts.push_back(sobol_owen_2d(uint32_t(i), uint32_t(seed)));
    break;
  }
  return pts;
}

} // namespace nusselt
