// The tiled render loop, and the names of the render options.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <common/progress.h>

#include "camera.h"
#include "integrator.h"

namespace nusselt::render {

LightSelection default_light_selection(Map strategy) {
  return strategy == Map::cone ? LightSelection::power : LightSelection::irradiance;
}
const char* light_selection_name(LightSelection l) {
  switch (l) {
  case LightSelection::all:
    return "all";
  case LightSelection::uniform:
    return "uniform";
  case LightSelection::power:
    return "power";
  case LightSelection::irradiance:
    return "irradiance";
  case LightSelection::bvh:
    return "bvh";
  case LightSelection::tree:
    return "tree";
  }
  return "all";
}
bool parse_light_selection(const std::string& s, LightSelection* out) {
  for (LightSelection l : {LightSelection::all, LightSelection::uniform, LightSelection::power,
                           LightSelection::irradiance, LightSelection::bvh, LightSelection::tree})
    if (s == light_selection_name(l)) return *out = l, true;
  return false;
}
const char* pixel_class_name(PixelClass c) {
  static const char* const names[kPixelClasses] = {"background", "emitter", "diffuse",
                                                   "penumbra",   "shadow",  "glossy"};
  return names[int(c)];
}
const char* sampler_name(SamplerKind k) {
  return k == SamplerKind::independent  ? "independent"
         : k == SamplerKind::stratified ? "stratified"
                                        : "sobol";
}
bool parse_sampler(const std::string& s, SamplerKind* out) {
  if (s == "independent") return *out = SamplerKind::independent, true;
  if (s == "stratified") return *out = SamplerKind::stratified, true;
  if (s == "sobol" || s == "ldsampler" || s == "multijitter")
    return *out = SamplerKind::sobol, true;
  return false;
}

RenderResult render(const Scene& scene, const RenderOptions& opt) {
  // The image is the film's crop window; a size on the command line replaces both (the
  // film is then the image).
  const bool crop = opt.width <= 0 && opt.height <= 0;
  const int W = opt.width > 0 ? opt.width : scene.crop_width;
  const int H = opt.height > 0 ? opt.height : scene.crop_height;
  const int spp = opt.spp > 0 ? opt.spp : scene.spp;
  const SamplerKind kind = opt.sampler.value_or(scene.sampler);
  const LightSelection selection = opt.light_selection ? *opt.light_selection
                                   : scene.light_selection
                                       ? *scene.light_selection
                                       : default_light_selection(opt.light_sampling);
  const Integrator integ(scene, opt.light_sampling, selection, opt.passes);
  const Camera cam(scene, crop ? scene.width : W, crop ? scene.height : H, crop);
  const bool path = scene.integrator == "path";
  const uint64_t seed = mix64(opt.seed ^ mix64(scene.sampler_seed + 0x51ed2701ULL));

  RenderResult res;
  res.image.width = W, res.image.height = H;
  res.image.rgb.assign(size_t(W) * size_t(H) * 3, 0.f);
  res.light_sampling = opt.light_sampling;
  res.light_selection = selection;
  res.filter_radius = opt.pixel_centers ? 0 : filter_radius(scene.filter);
  if (opt.passes) {
    res.pixel_class.assign(size_t(W) * size_t(H), PixelClass::background);
    res.configurations.assign(6, 0);
    res.alpha_beta.assign(size_t(kAlphaBins) * kBetaBins, 0);
  }
  std::mutex counts_mutex; // integer counts: their sum does not depend on the order

  const int tile = 16;
  const int tiles_x = (W + tile - 1) / tile, tiles_y = (H + tile - 1) / tile;
  const int total_tiles = tiles_x * tiles_y;
  ProgressBar progress("rendering", total_tiles, opt.progress); // draws only on a terminal
  const auto t0 = std::chrono::steady_clock::now();

  const auto stopped = [&opt] { return opt.cancel && opt.cancel->load(std::memory_order_relaxed); };
  auto body = [&](const tbb::blocked_range2d<int>& r) {
    Workspace ws = integ.make_workspace();
    for (LightCache& c : ws.cache) {
      c.configurations = opt.passes ? ws.configurations.data() : nullptr;
      c.alpha_beta = opt.passes ? ws.alpha_beta.data() : nullptr;
    }
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
        for (int y = ty * tile; y < std::min(H, (ty + 1) * tile); ++y)
          for (int x = tx * tile; x < std::min(W, (tx + 1) * tile); ++x) {
            const uint64_t pix = uint64_t(y) * uint64_t(W) + uint64_t(x);
            Sampler smp(kind, uint32_t(spp), mix64(seed + 0x9E3779B97F4A7C15ULL * (pix + 1)));
            Rgb sum(0);
            for (int i = 0; i < spp; ++i) {
              if ((i & 63) == 0 && stopped()) break;
              smp.start(uint32_t(i));
              const Vec2<double> u = smp.next2d();
              const Vec2<double> off =
                  opt.pixel_centers ? Vec2<double>{0, 0} : filter_offset(scene.filter, u);
              V3 o, d;
              cam.ray(x + 0.5 + off.x, y + 0.5 + off.y, &o, &d);
              Rgb L = path ? integ.path(o, d, smp, ws) : integ.direct(o, d, smp, ws);
              if (!finite(L)) L = Rgb(0);
              sum += L;
            }
            sum = sum / double(spp);
            float* px = &res.image.rgb[3 * pix];
            px[0] = float(sum.x), px[1] = float(sum.y), px[2] = float(sum.z);
            if (opt.passes) {
              V3 o, d;
              cam.ray(x + 0.5, y + 0.5, &o, &d);
              res.pixel_class[pix] = integ.classify(o, d, ws);
            }
          }
        progress.advance(1);
      }
    if (opt.passes) {
      const std::lock_guard<std::mutex> lock(counts_mutex);
      for (size_t i = 0; i < res.configurations.size(); ++i)
        res.configurations[i] += ws.configurations[i];
      for (size_t i = 0; i < res.alpha_beta.size(); ++i) res.alpha_beta[i] += ws.alpha_beta[i];
    }
  };
  const int threads =
      opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(threads);
  arena.execute(
      [&] { tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 1, 0, tiles_x, 1), body); });
  progress.finish();
  if (stopped()) throw RenderStopped("render stopped");
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.samples = uint64_t(W) * uint64_t(H) * uint64_t(spp);
  return res;
}

int alpha_beta_bin(double alpha, double beta) {
  if (!(alpha > 0 && alpha <= kPi / 2 + 1e-12 && std::fabs(beta) <= kPi / 2 + 1e-12)) return -1;
  const double fa =
      std::log(std::max(alpha, kAlphaMin) / kAlphaMin) / std::log(kPi / 2 / kAlphaMin);
  const int i = std::min(kAlphaBins - 1, int(fa * kAlphaBins));
  const int j = std::clamp(int((beta / kPi + 0.5) * kBetaBins), 0, kBetaBins - 1);
  return i * kBetaBins + j;
}

double alpha_bin_edge(int i) {
  return kAlphaMin * std::pow(kPi / 2 / kAlphaMin, double(i) / kAlphaBins);
}

double beta_bin_edge(int j) {
  return (double(j) / kBetaBins - 0.5) * kPi;
}

} // namespace nusselt::render
