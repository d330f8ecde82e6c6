// nusselt_bench (issue 3): cost per sample of the projected-solid-angle maps against
// uniform cone sampling, for the renderer case (set-up for a new configuration + one sample
// to a world-space direction with its pdf).
//
//   Sample/<strategy>/<class>/<type>  set-up + one sample (the figure of merit)
//   Sample/... sets up for the map that samples (a renderer knows its strategy)
//   Setup/<cone|projected|parallel>/<class>/<type>  set-up only: projected = for any map,
//                                     parallel = for the parallel map (no radial fields)
//   Map/<strategy>/<class>/<type>     one sample from a pre-built set-up (sampling only)
//   Baseline/cone_projectedcap/<class>/<type>  ProjectedCap::sample(Map::cone): the core's
//                                     own cone path, which pays for the projected set-up
//
// Configurations cycle through a fixed-seed table per class (bench_cases.h), so the branch
// predictor cannot learn a single case. bench/ratios.py prints the ratio table.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_cases.h"

namespace {

using namespace nusselt;
using namespace nusselt::bench;

template <class T>
const char* type_name() {
  return sizeof(T) == 4 ? "float" : "double";
}

// Tables are built once per (class, type), before any timing.
template <class T>
const std::vector<Light<T>>& lights(Class c) {
  static std::vector<Light<T>> tables[7];
  auto& t = tables[int(c)];
  if (t.empty()) t = light_table<T>(c);
  return t;
}

template <class T>
const std::vector<Vec2<T>>& us() {
  static const std::vector<Vec2<T>> t = u_table<T>();
  return t;
}

template <class T>
void consume(const DirectionSample<T>& d) {
  benchmark::DoNotOptimize(d.direction);
  benchmark::DoNotOptimize(d.pdf);
}

template <Strategy S, class T>
void bm_sample(benchmark::State& state, Class c) {
  const std::vector<Light<T>>& table = lights<T>(c);
  const std::vector<Vec2<T>>& u = us<T>();
  const Scene<T> sc;
  size_t i = 0, j = 0;
  for (auto _ : state) {
    consume(sample_once<S>(table[i], sc, u[j]));
    if (++i == table.size()) i = 0;
    if (++j == u.size()) j = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void bm_setup_cone(benchmark::State& state, Class c) {
  const std::vector<Light<T>>& table = lights<T>(c);
  const Scene<T> sc;
  size_t i = 0;
  for (auto _ : state) {
    const ConeSetup<T> cs = cone_setup(table[i], sc);
    benchmark::DoNotOptimize(cs);
    if (++i == table.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void bm_setup_projected(benchmark::State& state, Class c, bool any_map) {
  const std::vector<Light<T>>& table = lights<T>(c);
  const Scene<T> sc;
  size_t i = 0;
  for (auto _ : state) {
    const ProjectedCap<T> cap =
        any_map ? cap_setup(table[i], sc) : cap_setup(table[i], sc, Map::parallel);
    benchmark::DoNotOptimize(cap);
    if (++i == table.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

// Sampling only: the set-ups are built before timing and cycled like the configurations.
template <Strategy S, class T>
void bm_map(benchmark::State& state, Class c) {
  const std::vector<Light<T>>& table = lights<T>(c);
  const std::vector<Vec2<T>>& u = us<T>();
  const Scene<T> sc;
  size_t j = 0, i = 0;
  if (S == Strategy::cone) {
    std::vector<ConeSetup<T>> setups;
    for (const Light<T>& l : table) setups.push_back(cone_setup(l, sc));
    for (auto _ : state) {
      consume(cone_sample(setups[i], u[j]));
      if (++i == setups.size()) i = 0;
      if (++j == u.size()) j = 0;
    }
  } else {
    std::vector<ProjectedCap<T>> caps;
    const Map m = strategy_map(S);
    for (const Light<T>& l : table) caps.push_back(cap_setup(l, sc, m));
    for (auto _ : state) {
      consume(caps[i].sample(m, u[j]));
      if (++i == caps.size()) i = 0;
      if (++j == u.size()) j = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void bm_cone_projectedcap(benchmark::State& state, Class c) {
  const std::vector<Light<T>>& table = lights<T>(c);
  const std::vector<Vec2<T>>& u = us<T>();
  const Scene<T> sc;
  size_t i = 0, j = 0;
  for (auto _ : state) {
    consume(cap_setup(table[i], sc, Map::cone).sample(Map::cone, u[j]));
    if (++i == table.size()) i = 0;
    if (++j == u.size()) j = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void register_type() {
  const std::string type = type_name<T>();
  for (Class c : kClasses) {
    const std::string cls = class_name(c);
    benchmark::RegisterBenchmark(("Sample/cone/" + cls + "/" + type).c_str(),
                                 bm_sample<Strategy::cone, T>, c);
    benchmark::RegisterBenchmark(("Sample/parallel/" + cls + "/" + type).c_str(),
                                 bm_sample<Strategy::parallel, T>, c);
    benchmark::RegisterBenchmark(("Sample/radial/" + cls + "/" + type).c_str(),
                                 bm_sample<Strategy::radial, T>, c);
    benchmark::RegisterBenchmark(("Sample/hybrid/" + cls + "/" + type).c_str(),
                                 bm_sample<Strategy::hybrid, T>, c);
  }
  for (Class c : kClasses) {
    const std::string cls = class_name(c);
    benchmark::RegisterBenchmark(("Setup/cone/" + cls + "/" + type).c_str(), bm_setup_cone<T>, c);
    benchmark::RegisterBenchmark(("Setup/projected/" + cls + "/" + type).c_str(),
                                 bm_setup_projected<T>, c, true);
    benchmark::RegisterBenchmark(("Setup/parallel/" + cls + "/" + type).c_str(),
                                 bm_setup_projected<T>, c, false);
  }
  for (Class c : kClasses) {
    const std::string cls = class_name(c);
    benchmark::RegisterBenchmark(("Map/cone/" + cls + "/" + type).c_str(),
                                 bm_map<Strategy::cone, T>, c);
    benchmark::RegisterBenchmark(("Map/parallel/" + cls + "/" + type).c_str(),
                                 bm_map<Strategy::parallel, T>, c);
    benchmark::RegisterBenchmark(("Map/radial/" + cls + "/" + type).c_str(),
                                 bm_map<Strategy::radial, T>, c);
    benchmark::RegisterBenchmark(("Map/hybrid/" + cls + "/" + type).c_str(),
                                 bm_map<Strategy::hybrid, T>, c);
  }
  for (Class c : kClasses)
    benchmark::RegisterBenchmark(
        ("Baseline/cone_projectedcap/" + std::string(class_name(c)) + "/" + type).c_str(),
        bm_cone_projectedcap<T>, c);
}

} // namespace

int main(int argc, char** argv) {
  register_type<float>();
  register_type<double>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
