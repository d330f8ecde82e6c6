// Shared by cuda_bench.cu and cuda_check.cu: error checking and a per-thread random
// configuration (the same class mix as nusselt_bench, drawn on the device).
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <nusselt/nusselt.h>

#define NUSSELT_CUDA_CHECK(call)                                                                   \
  do {                                                                                             \
    const cudaError_t err_ = (call);                                                               \
    if (err_ != cudaSuccess) {                                                                     \
      std::fprintf(stderr, "%s:%d: %s: %s\n", __FILE__, __LINE__, #call,                           \
                   cudaGetErrorString(err_));                                                      \
      std::exit(1);                                                                                \
    }                                                                                              \
  } while (0)

namespace nusselt {
namespace gpu {

// PCG-style hash (one 32-bit output per call), identical on host and device.
NUSSELT_HOST_DEVICE inline uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
NUSSELT_HOST_DEVICE inline double unit(uint32_t h) {
  return double(h >> 8) * (1.0 / 16777216.0);
}

// Configuration k of the mix: (alpha, beta) from one of the six classes of issue 3.
NUSSELT_HOST_DEVICE inline void mix_config(uint32_t k, double* alpha, double* beta) {
  const double r0 = unit(hash32(2 * k + 1)), r1 = unit(hash32(2 * k + 2));
  const double sun = 0.00465, half_pi = kHalfPi;
  double a = 0, b = 0;
  switch (k % 6) {
  case 0:
    a = 0.01 + 1.19 * r0, b = a + (half_pi - a) * r1;
    break; // ellipse
  case 1:
    a = 0.05 + 1.45 * r0, b = a * r1;
    break; // ellipse_lune
  case 2:
    a = 0.05 + 1.45 * r0, b = -a * (1 - r1) * 0.999999;
    break; // lune
  case 3:
    a = sun, b = sun + (half_pi - sun) * r1;
    break; // sun_full
  case 4:
    a = sun, b = sun * (2 * r1 - 1) * 0.999999;
    break; // sun_horizon
  default:
    a = 1.2 + 0.35 * r0, b = -a * 0.999999 + (half_pi + a) * r1;
    break; // large
  }
  *alpha = a;
  *beta = b;
}

} // namespace gpu
} // namespace nusselt
