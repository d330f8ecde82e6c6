// nusselt_light_tree_bench (issue 29): the light trees against the number of lights, on the
// many-lights scene (render/scene_gen.h) of N = 10 ... 10^5 sphere lights.
//
//   Select/<bvh|tree>/N   one selection at a shading point of the floor (a new point each
//                         time): bvh's descent; tree's descent with the set-ups of the
//                         clusters it weighs (no cache: each point is new)
//   Render/<selection>/N  whole renders, 32 x 24 pixel centres, one thread, the `direct`
//                         integrator with the radial map: the CPU time of 8 spp, as the
//                         difference of a 10 spp and a 2 spp render (the set-up of lights
//                         and tree is Build); counter ns_per_sample
//   Load/N                XML parse + Embree build of the scene (scene_gen's text)
//   Build/N               the light tree alone (at the start of a render)
// Counters: tree_bytes_per_light (the tree), cache_bytes_per_light (what one thread's
// workspace holds per light with the trees: a slot in each of its two caches).
#include <benchmark/benchmark.h>

#include <ctime>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <integrator.h>
#include <light_tree.h>
#include <render.h>
#include <scene.h>
#include <scene_gen.h>

namespace {

namespace nr = nusselt::render;

const std::string& scene_text(int n) {
  static std::map<int, std::string> texts;
  auto& t = texts[n];
  if (t.empty()) t = nr::many_lights_scene_xml(n, 1, false);
  return t;
}

const nr::Scene& scene(int n) {
  static std::map<int, std::shared_ptr<const nr::Scene>> scenes;
  auto& s = scenes[n];
  if (!s) s = nr::load_scene_string(scene_text(n), "many");
  return *s;
}

// Shading points on the floor in the camera's view, upward normals.
std::vector<nr::ShadingPoint> floor_points() {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<nr::ShadingPoint> p(4096);
  for (nr::ShadingPoint& sp : p) sp = {nr::V3(5 * u(g), 4 * u(g), 1e-6), nr::V3(0, 0, 1), 0};
  return p;
}

void bm_select(benchmark::State& state, nr::LightTree::Mode mode) {
  const int n = int(state.range(0));
  const auto lights = nr::make_lights(scene(n), nusselt::Map::radial);
  const nr::LightTree tree(lights, mode);
  const std::vector<nr::ShadingPoint> points = floor_points();
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u01(0, 1);
  size_t i = 0;
  for (auto _ : state) {
    const nr::ShadingPoint& sp = points[i++ & 4095];
    auto weight = [&](size_t l) {
      nr::LightSetup s;
      lights[l]->prepare(sp, true, &s);
      return s.usable ? std::max(0.0, s.weight) : 0;
    };
    double x = u01(g), p = 0;
    size_t light = 0;
    benchmark::DoNotOptimize(tree.select(sp, &x, &light, &p, weight));
    benchmark::DoNotOptimize(p);
  }
  state.counters["tree_bytes_per_light"] = double(tree.bytes()) / n;
  state.counters["cache_bytes_per_light"] = 2.0 * sizeof(uint32_t);
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The process's CPU time of a render at 10 spp less that at 2 spp, over the samples between:
// the render loop alone (no set-up of lights and tree, no workspaces), and CPU time, not wall
// time, which other processes on a shared machine stretch.
void bm_render(benchmark::State& state, nr::LightSelection sel) {
  const int n = int(state.range(0));
  const nr::Scene& s = scene(n);
  nr::RenderOptions o;
  o.width = 32, o.height = 24, o.threads = 1, o.pixel_centers = true;
  o.light_selection = sel;
  double seconds = 0, samples = 0;
  for (auto _ : state) {
    double dt = 0, ds = 0;
    for (int spp : {2, 10}) {
      o.spp = spp;
      const double t0 = cpu_seconds();
      const nr::RenderResult r = nr::render(s, o);
      const double t = cpu_seconds() - t0;
      benchmark::DoNotOptimize(r.image.rgb.data());
      dt = spp == 2 ? -t : dt + t, ds = spp == 2 ? -double(r.samples) : ds + double(r.samples);
    }
    state.SetIterationTime(std::max(0.0, dt));
    seconds += dt, samples += ds;
  }
  state.counters["ns_per_sample"] = 1e9 * seconds / samples;
}

void bm_load(benchmark::State& state) {
  const int n = int(state.range(0));
  const std::string& text = scene_text(n);
  for (auto _ : state) benchmark::DoNotOptimize(nr::load_scene_string(text, "many"));
}

void bm_build(benchmark::State& state) {
  const int n = int(state.range(0));
  const auto lights = nr::make_lights(scene(n), nusselt::Map::radial);
  for (auto _ : state) benchmark::DoNotOptimize(nr::LightTree(lights, nr::LightTree::Mode::tree));
}

void counts(benchmark::internal::Benchmark* b) {
  for (int n : {10, 100, 1000, 10000, 100000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(bm_select, bvh, nr::LightTree::Mode::bvh)->Apply(counts);
BENCHMARK_CAPTURE(bm_select, tree, nr::LightTree::Mode::tree)->Apply(counts);
BENCHMARK_CAPTURE(bm_render, bvh, nr::LightSelection::bvh)->Apply(counts)->UseManualTime();
BENCHMARK_CAPTURE(bm_render, tree, nr::LightSelection::tree)->Apply(counts)->UseManualTime();
BENCHMARK_CAPTURE(bm_render, uniform, nr::LightSelection::uniform)->Apply(counts)->UseManualTime();
BENCHMARK_CAPTURE(bm_render, power, nr::LightSelection::power)->Apply(counts)->UseManualTime();
BENCHMARK_CAPTURE(bm_render, irradiance, nr::LightSelection::irradiance)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime();
BENCHMARK(bm_load)->Apply(counts)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_build)->Apply(counts)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
