// nusselt_bench_profile setup: the Setup/ loop of nusselt_bench under callgrind. A
// translation unit of its own: in profile.cpp its uses of the set-up moved GCC's inlining of
// the Sample loop there (+18 instructions per parallel ellipse sample, +96 on ellipse+lune).
#include <cstdio>
#include <valgrind/callgrind.h>
#include <vector>

#include "bench_cases.h"

namespace {

using namespace nusselt;
using namespace nusselt::bench;

// The set-up alone, as nusselt_bench's Setup/ loop: the cone's, or the projected cap's for
// the given map (radial: every field; parallel: without the radial map's own).
template <Strategy S, class T>
NUSSELT_NOINLINE double timed_setup_loop(const std::vector<Light<T>>& table, long n) {
  const Scene<T> sc;
  double sink = 0;
  size_t i = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (long k = 0; k < n; ++k) {
    if (S == Strategy::cone) {
      const ConeSetup<T> cs = cone_setup(table[i], sc);
      sink += double(cs.omc) + double(cs.b1.x);
    } else {
      const ProjectedCap<T> cap = cap_setup(table[i], sc, strategy_map(S));
      sink += double(cap.projected_solid_angle()) + cap.frame().x.x;
    }
    if (++i == table.size()) i = 0;
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  return sink;
}

template <class T>
int setup(Strategy s, Class c, long n) {
  const std::vector<Light<T>> table = light_table<T>(c);
  const double sink = s == Strategy::cone       ? timed_setup_loop<Strategy::cone>(table, n)
                      : s == Strategy::parallel ? timed_setup_loop<Strategy::parallel>(table, n)
                      : s == Strategy::radial   ? timed_setup_loop<Strategy::radial>(table, n)
                                                : timed_setup_loop<Strategy::hybrid>(table, n);
  std::printf("setup %s/%s/%s: %ld set-ups, checksum %.17g\n", strategy_name(s), class_name(c),
              sizeof(T) == 4 ? "float" : "double", n, sink);
  return 0;
}

} // namespace

int profile_setup(Strategy s, Class c, bool is_float, long n) {
  return is_float ? setup<float>(s, c, n) : setup<double>(s, c, n);
}
