// nusselt::render — a small Mitsuba-3-XML-compatible direct/path tracer built on Embree 3
// and TBB, whose sphere and sun lights are sampled by projected solid angle (nusselt core).
#pragma once
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nusselt/map.h>

namespace nusselt::render {

// Linear RGB, row-major, top row first, 3 floats per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

enum class SamplerKind { independent, stratified, sobol };

// How the lights are chosen for each emitter sample (docs/renderer.md):
//   all        every light, emitter_samples each (one shadow ray per light and sample)
//   uniform    one light per emitter sample, uniformly
//   power      one light per emitter sample, by emitted power
//   irradiance one light per emitter sample, by its unoccluded irradiance Le F at the
//              shading point (exact F for sphere and sun lights)
//   bvh        one light per emitter sample, by pbrt-v4's BVHLightSampler (light tree)
//   tree       one light per emitter sample, down the same tree by bounds of Le F, and by
//              the exact Le F within clusters of up to 8 lights
enum class LightSelection { all, uniform, power, irradiance, bvh, tree };
// The default for a strategy: irradiance with the projected maps, power with the cone.
LightSelection default_light_selection(Map strategy);

struct RenderOptions {
  int spp = 0; // 0 = the scene's sample_count
  Map light_sampling = Map::radial;
  std::optional<LightSelection> light_selection; // empty = the scene's, else the default
  std::optional<SamplerKind> sampler;            // empty = the scene's sampler
  uint64_t seed = 0;
  int threads = 0;            // 0 = all cores
  int width = 0, height = 0;  // 0 = the scene's film size
  bool progress = false;      // progress bar with ETA on stderr (only if it is a TTY)
  bool pixel_centers = false; // one ray through each pixel centre (no filter jitter): two
                              // renders then differ only by light transport
  bool passes = false;        // also fill RenderResult::pixel_class, ::configurations and
                              // ::alpha_beta
  // When set, polled while rendering (every 64 samples of a pixel): once it reads true,
  // each thread stops within 64 samples and render() throws RenderStopped (the Python
  // module's Ctrl-C). The flag does not touch the random streams: images are unchanged.
  const std::atomic<bool>* cancel = nullptr;
};

// RenderResult::alpha_beta's bins: the cap's angular radius alpha log-spaced over
// [kAlphaMin, pi/2] (smaller alphas in the first bin), its centre's elevation beta over the
// shading point's tangent plane evenly over [-pi/2, pi/2].
constexpr int kAlphaBins = 24, kBetaBins = 36;
constexpr double kAlphaMin = 1e-3;
// The bin (alpha major: alpha_bin * kBetaBins + beta_bin) of a set-up; -1 outside.
int alpha_beta_bin(double alpha, double beta);
// The lower edge of alpha bin i (i = kAlphaBins: pi/2) and of beta bin j.
double alpha_bin_edge(int i);
double beta_bin_edge(int j);

// What the camera ray of a pixel centre sees (RenderOptions::passes), for per-region errors
// and masks. Decided from the pixel centre's ray and the shading point's lights.
enum class PixelClass : unsigned char {
  background, // the ray escapes (environment / sun seen directly, or black)
  emitter,    // the ray hits an emitter (its filter footprint included, see emitter_mask)
  diffuse,    // diffuse surface, every light sample point unoccluded (as far as tested)
  penumbra,   // diffuse surface, some but not all tested light directions occluded
  shadow,     // diffuse surface, every tested direction occluded
  glossy,     // any non-diffuse (glossy, rough plastic, conductor, dielectric) surface
};
constexpr int kPixelClasses = 6;
const char* pixel_class_name(PixelClass);

struct Scene; // opaque

// Bad scene input; the message names the file and line.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::shared_ptr<const Scene>
load_scene_file(const std::string& path, const std::map<std::string, std::string>& defines = {});
std::shared_ptr<const Scene>
load_scene_string(const std::string& xml, const std::string& name,
                  const std::map<std::string, std::string>& defines = {},
                  const std::string& base_dir = ".");
// The built-in default scene (scenes/default.xml, embedded at configure time).
const std::string& default_scene_xml();

struct RenderResult {
  Image image;
  double seconds = 0;
  uint64_t samples = 0;             // camera samples taken (pixels x spp)
  Map light_sampling = Map::radial; // what was used
  LightSelection light_selection = LightSelection::all;
  int filter_radius = 1; // pixels (0 with pixel_centers): the radius for emitter_mask
  // With RenderOptions::passes: one PixelClass per pixel (row-major), and how many
  // (shading point, sphere/sun light) set-ups fell in each nusselt::Configuration
  // (indexed by its value) over the whole render.
  std::vector<PixelClass> pixel_class;
  std::vector<uint64_t> configurations;
  // With passes: the same set-ups' (alpha, beta) where the light built its projected cap
  // (sphere and sun lights outside the light, with a projected map; not cone set-ups, nor
  // those left deferred by irradiance selection), kAlphaBins x kBetaBins (alpha_beta_bin).
  std::vector<uint64_t> alpha_beta;
};

// A render stopped through RenderOptions::cancel; its image is incomplete and not returned.
struct RenderStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

RenderResult render(const Scene& scene, const RenderOptions& options);

// By extension .exr / .pfm / .png, atomically (temp + rename); throws std::runtime_error
// naming the path.
void write_image(const std::string& path, const Image& image);
// .exr and .pfm.
Image read_image(const std::string& path);

const char* light_selection_name(LightSelection);
bool parse_light_selection(const std::string&, LightSelection*);
const char* sampler_name(SamplerKind);
bool parse_sampler(const std::string&, SamplerKind*);

// ---- extras ---------------------------------------------------------------------------
// Root-mean-square difference over all pixels and channels (sizes must match, else throws
// std::invalid_argument).
double rmse(const Image& a, const Image& b);
// RMSE over the pixels whose 3x3 neighbourhood in `reference` stays at or below `threshold`
// in every channel. Superseded by rmse_unmasked with emitter_mask (a fixed threshold keeps
// dim lights seen directly and drops real highlights); kept for old callers. *kept gets
// the fraction of pixels used.
double rmse_masked(const Image& image, const Image& reference, double threshold = 1.5,
                   double* kept = nullptr);
// RMSE over the pixels where mask is false (mask: one entry per pixel). *kept as above.
double rmse_unmasked(const Image& image, const Image& reference, const std::vector<bool>& mask,
                     double* kept = nullptr);
// The pixels whose camera ray hits an emitter, grown by the filter's footprint (radius in
// pixels, rounded up): the mask for rmse_unmasked. From a pixel_class pass.
std::vector<bool> emitter_mask(const std::vector<PixelClass>& pixel_class, int width, int height,
                               int radius);

// Scene facts, for tools and tests.
struct SceneInfo {
  int width = 0, height = 0, spp = 0;
  SamplerKind sampler = SamplerKind::independent;
  std::optional<Map> light_sampling;             // set in the scene's integrator
  std::optional<LightSelection> light_selection; // set in the scene's integrator
  std::string integrator;                        // "direct" | "path"
  size_t shapes = 0, emitters = 0;
  std::vector<std::string> warnings;
};
SceneInfo scene_info(const Scene& scene);

} // namespace nusselt::render
