// nusselt_bench_profile: companion of nusselt_bench for the work that timing cannot show.
//
//   nusselt_bench_profile run <strategy> <class> <float|double> [N]
//       N iterations (default 100000) of exactly the Sample/<strategy>/<class>/<type> loop,
//       with callgrind instrumentation switched on around the loop only:
//         valgrind --tool=callgrind --instr-atstart=no nusselt_bench_profile run radial mix float
//       instructions per sample = Ir / N. Also prints the mean Newton iterations.
//   nusselt_bench_profile setup <strategy> <class> <float|double> [N]
//       the same for the Setup/<cone|radial|parallel> loop (set-up only; radial = every
//       field, as Setup/projected).
//   nusselt_bench_profile iterations [G]
//       Newton iterations of the inversions over a dense sweep: every class's 4096 table
//       configurations (local set-up and world set-up) times a G x G grid of (s, t) (default
//       33, endpoints included) plus t within a few ulp of 0, 1/2 and 1; prints max, mean
//       and the histogram per map, class and type. Rows "t-end" collect t = 0, 1/2, 1
//       exactly (u = 0 or 1: the root of the inversion sits on its bracket's end).
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_cases.h"

// The Setup/ loop under callgrind (profile_setup.cpp: a translation unit of its own, so
// that its uses of the set-up do not move GCC's inlining of the Sample loop here).
int profile_setup(nusselt::bench::Strategy s, nusselt::bench::Class c, bool is_float, long n);

namespace {

using namespace nusselt;
using namespace nusselt::bench;

// The instrumented loop, one instantiation per (strategy, type) like nusselt_bench's
// bm_sample, so that GCC inlines the kernel into it as it does there (a switch over the
// strategies in one loop, or a second loop beside it, moved its inlining decisions).
template <Strategy S, class T>
NUSSELT_NOINLINE double timed_loop(const std::vector<Light<T>>& table,
                                   const std::vector<Vec2<T>>& u, long n) {
  const Scene<T> sc;
  double sink = 0;
  size_t i = 0, j = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (long k = 0; k < n; ++k) {
    const DirectionSample<T> d = sample_once<S>(table[i], sc, u[j]);
    sink += double(d.direction.x) + double(d.pdf);
    if (++i == table.size()) i = 0;
    if (++j == u.size()) j = 0;
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  return sink;
}

// Mean Newton iterations of the same workload (not instrumented).
template <class T>
NUSSELT_NOINLINE double mean_iterations(const std::vector<Light<T>>& table,
                                        const std::vector<Vec2<T>>& u, Strategy s, long n) {
  if (s == Strategy::cone) return 0;
  const Scene<T> sc;
  long total = 0;
  size_t i = 0, j = 0;
  for (long k = 0; k < n; ++k) {
    int it = 0;
    cap_setup(table[i], sc, strategy_map(s)).sample(strategy_map(s), u[j], &it);
    total += it;
    if (++i == table.size()) i = 0;
    if (++j == u.size()) j = 0;
  }
  return double(total) / double(n);
}

template <class T>
int run(Strategy s, Class c, long n) {
  const std::vector<Light<T>> table = light_table<T>(c);
  const std::vector<Vec2<T>> u = u_table<T>();
  const double sink = s == Strategy::cone       ? timed_loop<Strategy::cone>(table, u, n)
                      : s == Strategy::parallel ? timed_loop<Strategy::parallel>(table, u, n)
                      : s == Strategy::radial   ? timed_loop<Strategy::radial>(table, u, n)
                                                : timed_loop<Strategy::hybrid>(table, u, n);
  std::printf("%s/%s/%s: %ld samples, checksum %.17g, mean Newton iterations %.4f\n",
              strategy_name(s), class_name(c), sizeof(T) == 4 ? "float" : "double", n, sink,
              mean_iterations(table, u, s, n));
  return 0;
}

struct Stats {
  long count = 0, total = 0;
  int max = 0;
  long hist[8] = {}; // 0, 1, ..., 6, >= 7
  double max_alpha = 0, max_beta = 0, max_s = 0, max_t = 0;
  void add(int it, double a, double b, double s, double t) {
    ++count;
    total += it;
    ++hist[it < 7 ? it : 7];
    if (it > max) max = it, max_alpha = a, max_beta = b, max_s = s, max_t = t;
  }
};

template <class T>
std::vector<Vec2<T>> sweep_us(int g) {
  std::vector<Vec2<T>> out;
  for (int a = 0; a < g; ++a)
    for (int b = 0; b < g; ++b) out.push_back({T(double(a) / (g - 1)), T(double(b) / (g - 1))});
  // t at and next to the fold t = 1/2 and the ends; s at its ends and middle.
  const T ts[] = {T(0.5),
                  std::nextafter(T(0.5), T(0)),
                  std::nextafter(T(0.5), T(1)),
                  std::nextafter(std::nextafter(T(0.5), T(1)), T(1)),
                  std::nextafter(T(1), T(0)),
                  std::nextafter(T(0), T(1)),
                  T(1e-6),
                  T(1 - 1e-6)};
  for (T t : ts)
    for (T s : {T(0), T(0.5), T(1)}) out.push_back({s, t});
  return out;
}

template <class T>
void sweep(int g) {
  const char* type = sizeof(T) == 4 ? "float" : "double";
  const std::vector<Vec2<T>> us = sweep_us<T>(g);
  const Scene<T> sc;
  for (Strategy s : {Strategy::parallel, Strategy::radial, Strategy::hybrid}) {
    const Map m = strategy_map(s);
    for (Class c : kClasses) {
      if (c == Class::mix) continue;
      Stats local, world, ends; // ends: t in {0, 1/2, 1} exactly (u = 0 or 1)
      const std::vector<Angles> angles = angle_table(c);
      const std::vector<Light<T>> lights = light_table<T>(c);
      for (size_t k = 0; k < angles.size(); ++k) {
        const ProjectedCap<T> lc = ProjectedCap<T>::local(T(angles[k].alpha), T(angles[k].beta), m);
        const ProjectedCap<T> wc = cap_setup(lights[k], sc, m);
        for (const Vec2<T>& u : us) {
          int it = 0;
          const bool end = u.y == T(0) || u.y == T(0.5) || u.y == T(1);
          lc.sample(m, u, &it);
          (end ? ends : local).add(it, angles[k].alpha, angles[k].beta, u.x, u.y);
          wc.sample(m, u, &it);
          (end ? ends : world).add(it, angles[k].alpha, angles[k].beta, u.x, u.y);
        }
      }
      for (int w = 0; w < 3; ++w) {
        const Stats& st = w == 2 ? ends : w ? world : local;
        std::printf("%-8s %-12s %-6s %-5s max %3d mean %.3f  hist", strategy_name(s), class_name(c),
                    type,
                    w == 2 ? "t-end"
                    : w    ? "world"
                           : "local",
                    st.max, double(st.total) / double(st.count));
        for (long h : st.hist) std::printf(" %.4f", double(h) / double(st.count));
        std::printf("  (max at alpha %.6g beta %.6g s %.9g t %.9g)\n", st.max_alpha, st.max_beta,
                    st.max_s, st.max_t);
      }
      std::fflush(stdout);
    }
  }
}

int usage() {
  std::fprintf(stderr, "usage: nusselt_bench_profile run <cone|parallel|radial|hybrid> <class> "
                       "<float|double> [N]\n       nusselt_bench_profile setup "
                       "<cone|parallel|radial|hybrid> <class> <float|double> [N]\n"
                       "       nusselt_bench_profile iterations [G]\n");
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  const bool is_run = argc >= 2 && std::strcmp(argv[1], "run") == 0;
  if ((is_run || (argc >= 2 && std::strcmp(argv[1], "setup") == 0)) && argc >= 5) {
    Strategy s = Strategy::cone;
    Class c = Class::ellipse;
    if (!parse_strategy(argv[2], &s) || !parse_class(argv[3], &c)) return usage();
    const long n = argc >= 6 ? std::atol(argv[5]) : 100000;
    if (n <= 0) return usage();
    const bool is_float = std::strcmp(argv[4], "float") == 0;
    if (!is_float && std::strcmp(argv[4], "double") != 0) return usage();
    if (!is_run) return profile_setup(s, c, is_float, n);
    return is_float ? run<float>(s, c, n) : run<double>(s, c, n);
  }
  if (argc >= 2 && std::strcmp(argv[1], "iterations") == 0) {
    const int g = argc >= 3 ? std::atoi(argv[2]) : 33;
    if (g < 2) return usage();
    std::printf("map      class        type   setup Newton iterations: max, mean, fraction "
                "with 0 1 2 3 4 5 6 >=7\n");
    sweep<float>(g);
    sweep<double>(g);
    return 0;
  }
  return usage();
}
