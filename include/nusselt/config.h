// Nusselt core: compile-time configuration shared by every header.
#pragma once

// Every core function is callable from host and CUDA device code.
#if defined(__CUDACC__)
#define NUSSELT_HOST_DEVICE __host__ __device__
#else
#define NUSSELT_HOST_DEVICE
#endif

// For the small hot-path helpers that GCC would otherwise leave out of line once they have
// many call sites (a call costs more than their body).
#if defined(__CUDACC__)
#define NUSSELT_INLINE __forceinline__
#elif defined(__GNUC__)
#define NUSSELT_INLINE inline __attribute__((always_inline))
#else
#define NUSSELT_INLINE inline
#endif

// For the refusal paths of the set-ups: without it GCC guessed the valid path cold, laid it
// out for size and called libm's sqrt there instead of inlining sqrtsd.
#if defined(__GNUC__) && !defined(__CUDACC__)
#define NUSSELT_COLD __attribute__((cold, noinline))
#else
#define NUSSELT_COLD
#endif

// For the Newton loops (the partial configurations', the parallel map's): out of line, so
// that their size does not push the radial map's fully visible path (ProjectedCap::sample,
// the whole ellipse, no loop) out of line with them.
#if defined(__CUDACC__)
#define NUSSELT_NOINLINE __noinline__
#elif defined(__GNUC__)
#define NUSSELT_NOINLINE __attribute__((noinline))
#else
#define NUSSELT_NOINLINE
#endif

#define NUSSELT_VERSION_MAJOR 0
#define NUSSELT_VERSION_MINOR 1
#define NUSSELT_VERSION_PATCH 0

#include <cmath>

namespace nusselt {

// Finite (not NaN, not infinite), on host and device.
NUSSELT_HOST_DEVICE inline bool is_finite(double x) {
#if defined(__CUDA_ARCH__)
  return isfinite(x);
#else
  return std::isfinite(x);
#endif
}

// pi and friends in double; every internal computation of the core is in double (see
// docs/numerics.md: the float API rounds exact double results).
constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kHalfPi = kPi / 2;
constexpr double kTwoPi = 2 * kPi;
constexpr double kInvPi = 1 / kPi;
constexpr double kMaxDouble = 1.7976931348623157e308; // DBL_MAX
} // namespace nusselt
