// 2-D sample patterns on [0,1)^2: independent, jittered-stratified and Owen-scrambled
// Sobol (0,2)-sequence. Used by `nusselt sample`, the renderer's samplers and the tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nusselt/vec.h>

namespace nusselt {

enum class Pattern { independent, stratified, sobol };

// Parses "independent" | "stratified" | "sobol"; returns false for anything else.
bool parse_pattern(const std::string& name, Pattern* out);
const char* pattern_name(Pattern p);

// Point i of the Owen-scrambled 2-D Sobol sequence (first two Sobol dimensions, nested
// uniform scrambling by hashing, after Burley 2020), for scramble seed `seed`.
Vec2<double> sobol_owen_2d(uint32_t i, uint32_t seed);

// Jittered sample in stratum `index` of a grid nx x ny (row-major), with uniform u.
inline Vec2<double> jitter_in_stratum(uint32_t index, uint32_t nx, uint32_t ny, Vec2<double> u) {
  const uint32_t ix = index % nx, iy = index / nx;
  return {(ix + u.x) / nx, (iy + u.y) / ny};
}

// `count` points of the given pattern. Stratified uses the most square grid nx x ny with
// nx * ny == count (count prime -> a 1 x count grid: still one point per stratum).
std::vector<Vec2<double>> make_pattern(Pattern p, uint64_t count, uint64_t seed);

// The most square factorisation nx * ny == n with nx <= ny.
void square_grid(uint64_t n, uint32_t* nx, uint32_t* ny);

} // namespace nusselt
