// The adversarial sweep behind `nusselt selftest`: generators of lights that sit on or next
// to every configuration boundary, of (s, t) points on the edges of the square, of invalid
// set-ups, and the sweep that runs every sample through the checks of selftest_checks.h.
// Shared by the CLI and the tests. Deterministic: the result depends on the options' seed,
// samples and world count, never on the number of threads.
//
// The walk (docs/reliability.md): alpha densely around 0, the denormals, 0.00465 (the sun)
// and pi/2 with nextafter neighbours; for each alpha, beta around +-alpha, 0, +-pi/2 and
// pi/2 - alpha (the cap touching the normal); plus random world-space spheres (outside,
// inside, on the surface) and suns with random and axis-aligned normals of any length.
#pragma once
#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <nusselt/nusselt.h>

#include "common/rng.h"
#include "selftest_checks.h"

namespace nusselt::selftest {

// One light to sweep, in the API type T.
template <class T>
struct Light {
  enum Kind { local, sphere, distant } kind = local;
  T alpha = 0, beta = 0;      // local
  Vec3<T> c{}, p{}, n{}, d{}; // sphere centre / point / normal; distant direction
  T r = 0;                    // sphere radius or distant angular radius
};

// The cap of a light in T, its double twin (same inputs: the core computes in double) and
// the long-double reference of the checks.
template <class T>
struct Built {
  ProjectedCap<T> cap;
  ProjectedCap<double> twin;
  Reference ref;
};

// ---- generators (instantiated for float and double) --------------------------------------

// x moved by k ulps (k < 0: down).
template <class T>
T ulps_up(T x, int k);
// The largest T not above pi/2 (float(pi/2) rounds up, which the core rejects).
template <class T>
T half_pi_below();
// Cap half-angles: 0, denormals, 1e-30 .. 1.4, the largest T <= pi/2, each +-2 ulps, and
// pi/2 - 10^-j; sorted, unique, all in [0, pi/2].
template <class T>
std::vector<T> alpha_walk();
// Elevations for one alpha around every boundary it has (+-alpha, 0, +-pi/2, pi/2 - alpha),
// plus 8 random ones from rng; sorted, unique, all in [-pi/2, pi/2].
template <class T>
std::vector<T> beta_walk(T alpha, Pcg32& rng);
// `count` random world-space lights whose (alpha, beta) come from the walks.
template <class T>
std::vector<Light<T>> world_walk(const std::vector<T>& alphas, int count, Pcg32& rng);
// Every local (alpha, beta) of the walks, then world_walk(world_count).
template <class T>
std::vector<Light<T>> all_lights(uint64_t seed, int world_count);
template <class T>
Built<T> build(const Light<T>& light);
// "float radial sphere(c=(..), ...) u=(.., ..)" with hex floats: a reproducer.
template <class T>
std::string describe(const Light<T>& light, Map map, Vec2<T> u);
// The (s, t) every (cap, map) starts with, most important first: centre, corners, edges,
// 1 - 2^-24, the largest T below 1, the smallest denormal, 1/2 +- 1 ulp.
template <class T>
std::vector<Vec2<T>> special_points();
// Uniform in the square; 1/4 of the points have one coordinate from `special`.
template <class T>
Vec2<T> random_point(Pcg32& rng, const std::vector<Vec2<T>>& special);
// NaN, inf, out-of-range, zero normal / direction / radius: the core must reject each.
template <class T>
std::vector<ProjectedCap<T>> invalid_setups();

// ---- the sweep ------------------------------------------------------------------------

// Counters of one table row: (type, map, space).
struct Row {
  uint64_t samples = 0;
  uint64_t flags[kFlagCount] = {};
  double worst_area = 0;
  uint64_t area_measured = 0;
  double worst_inverse_ratio = 0;
  double worst_outside_ulps = 0;
  std::string worst_area_at; // the sample of worst_area (when above 1e-4), for the report
  // Adds o's counts; on a tie of worst_area the earlier (this) reproducer is kept.
  void merge(const Row& o);
};

// Rows: float then double; each map of kMaps; local then world space.
constexpr int kMapCount = int(std::size(kMaps));
constexpr int kRowsPerType = kMapCount * 2;
constexpr int kRows = 2 * kRowsPerType;
inline int row_index(bool is_float, int map, bool world) {
  return (is_float ? 0 : kRowsPerType) + map * 2 + (world ? 1 : 0);
}
inline const char* row_type(int row) {
  return row < kRowsPerType ? "float" : "double";
}
inline Map row_map(int row) {
  return kMaps[(row % kRowsPerType) / 2];
}
inline const char* row_space(int row) {
  return row % 2 ? "world" : "local";
}

struct SweepOptions {
  uint64_t samples = 10000000; // in total, over every (light, map)
  unsigned threads = 0;        // 0: all cores
  uint64_t seed = 1;           // of the random parts of the walk
  int world = 0;               // world-space lights per type; 0: 2000
  int examples = 1;            // reproducers kept per (failure kind, row)
};

struct SweepResult {
  Row rows[kRows];
  // Reproducers of failures, per (flag, row): examples[flag * kRows + row], in light order.
  std::vector<std::string> examples[kFlagCount * kRows];
  uint64_t float_lights = 0, double_lights = 0;
  uint64_t empty_caps = 0;   // below the horizon: nothing to sample
  uint64_t rejected = 0;     // lights of the walk the core rejects as out of range
  uint64_t rejected_bad = 0; // invalid set-ups accepted or sampled badly (failures)
  unsigned threads = 0;
  double seconds = 0;

  Row total() const;
  uint64_t failures() const; // failing flags of every row + rejected_bad
};

// progress(n) is called (from worker threads, possibly concurrently) after each n lights.
SweepResult run_sweep(const SweepOptions& options,
                      const std::function<void(uint64_t lights_done)>& progress = {});

// Total number of lights run_sweep walks for these options (float + double).
uint64_t sweep_light_count(const SweepOptions& options);

} // namespace nusselt::selftest
