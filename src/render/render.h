// nusselt::render — a small Mitsuba-3-XML-compatible direct/path tracer built on Embree 3
// and TBB, whose sphere and sun lights are sampled by projected solid angle (nusselt core).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nusselt::render {

// Linear RGB, row-major, top row first, 3 floats per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

enum class LightSampling { cone, parallel, radial };
enum class SamplerKind { independent, stratified, sobol };

struct RenderOptions {
  int spp = 0; // 0 = the scene's sample_count
  LightSampling light_sampling = LightSampling::radial;
  std::optional<SamplerKind> sampler; // empty = the scene's sampler
  uint64_t seed = 0;
  int threads = 0;            // 0 = all cores
  int width = 0, height = 0;  // 0 = the scene's film size
  bool progress = false;      // progress bar with ETA on stderr (only if it is a TTY)
  bool pixel_centers = false; // one ray through each pixel centre (no filter; for tests)
};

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
  uint64_t samples = 0; // camera samples taken (pixels x spp)
};

RenderResult render(const Scene& scene, const RenderOptions& options);

// By extension .exr / .pfm / .png, atomically (temp + rename); throws std::runtime_error
// naming the path.
void write_image(const std::string& path, const Image& image);
// .exr and .pfm.
Image read_image(const std::string& path);

const char* light_sampling_name(LightSampling);
bool parse_light_sampling(const std::string&, LightSampling*);
const char* sampler_name(SamplerKind);
bool parse_sampler(const std::string&, SamplerKind*);

// ---- extras ---------------------------------------------------------------------------
// Root-mean-square difference over all pixels and channels (sizes must match, else throws
// std::invalid_argument).
double rmse(const Image& a, const Image& b);
// RMSE over the pixels whose 3x3 neighbourhood in `reference` stays at or below `threshold`
// in every channel: leaves out emitters seen directly and their anti-aliased edges, whose
// (strategy-independent) pixel-coverage noise otherwise dominates the RMSE. *kept gets the
// fraction of pixels used.
double rmse_masked(const Image& image, const Image& reference, double threshold = 1.5,
                   double* kept = nullptr);

// Scene facts, for tools and tests.
struct SceneInfo {
  int width = 0, height = 0, spp = 0;
  SamplerKind sampler = SamplerKind::independent;
  std::optional<LightSampling> light_sampling; // set in the scene's integrator
  std::string integrator;                      // "direct" | "path"
  size_t shapes = 0, emitters = 0;
  std::vector<std::string> warnings;
};
SceneInfo scene_info(const Scene& scene);

} // namespace nusselt::render
