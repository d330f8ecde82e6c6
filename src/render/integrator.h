// The integrators (internal): light selection and MIS shared by `direct` (direct.cpp) and
// `path` (path.cpp); the lights behind the interface in lights/light.h.
#pragma once
#include <deque>
#include <memory>
#include <vector>

#include "light_tree.h"
#include "lights/light.h"
#include "sampler.h"

namespace nusselt::render {

struct Shading {
  V3 p;  // surface point
  V3 ns; // normal on the viewer's side
  Basis frame{V3(0, 0, 1)};
  V3 wi_local;
  const Bsdf* bsdf = nullptr;
  ShadingPoint sp; // what the lights see: the offset origin o, ns, the shape
};

// A direction on the viewer's side of sh (always, but for transmitting BSDFs): light samples
// see that side only, so a transmitted direction is found by BSDF samples alone (weight 1).
inline bool same_side(const Shading& sh, const V3& w) {
  return !sh.bsdf->transmits() || dot(w, sh.sp.n) > 0;
}
// The origin of a ray leaving sh along w: for transmitters, offset to the side of the
// geometry w leaves on (sp.o is offset along the geometric normal, on the viewer's side).
inline V3 ray_origin(const Shading& sh, const V3& w) {
  if (!sh.bsdf->transmits()) return sh.sp.o;
  const V3 off = sh.sp.o - sh.p;
  return dot(w, off) >= 0 ? sh.sp.o : sh.p - off;
}

// The light set-ups of one shading point, built on first use and then reused by the light
// samples and the BSDF samples' MIS pdfs; with irradiance selection also the selection CDF.
// Dense (one set-up per light: `all` and `irradiance`, which set up every light) or sparse
// (the others): a pool of set-ups and a slot per light, so that a workspace costs 4 bytes
// per light rather than a set-up (~500 bytes, which each workspace zeroed: uniform selection
// spent 6 s of a 6.3 s render of 10^5 lights making workspaces). Either way reset() clears
// only the set-ups made since the last reset (`touched`).
struct LightCache {
  std::vector<LightSetup> setups; // dense: one per light
  std::deque<LightSetup> pool;    // sparse: the set-ups (a deque: references stay valid)
  std::vector<uint32_t> slot;     // sparse: light -> pool index + 1 (0: none yet)
  std::vector<uint32_t> touched;  // the lights set up since reset()
  size_t pool_used = 0;
  bool sparse = false;
  std::vector<double> cdf; // irradiance selection: cumulative weights
  bool weights_ready = false;
  uint64_t* configurations = nullptr; // counts per nusselt::Configuration, or null
  uint64_t* alpha_beta = nullptr;     // with configurations: RenderResult::alpha_beta's bins
  LightSetup& entry(size_t light) {
    if (!sparse) return setups[light];
    uint32_t& k = slot[light];
    if (!k) {
      if (pool_used == pool.size()) pool.emplace_back();
      k = uint32_t(++pool_used);
      LightSetup& s = pool[k - 1];
      s.ready = false, s.built = false;
    }
    return pool[k - 1];
  }
  void reset() {
    if (sparse) {
      for (uint32_t i : touched) slot[i] = 0;
      pool_used = 0;
    } else {
      for (uint32_t i : touched) setups[i].ready = false;
    }
    touched.clear();
    weights_ready = false;
  }
};

// Per-thread scratch: the current and the previous vertex's caches, and counters.
struct Workspace {
  LightCache cache[2];
  std::vector<uint64_t> configurations; // per nusselt::Configuration value
  std::vector<uint64_t> alpha_beta;     // RenderResult::alpha_beta's bins
};

class Integrator {
public:
  Integrator(const Scene& s, Map map, LightSelection selection, bool count_configurations);

  Workspace make_workspace() const;
  Rgb direct(V3 o, V3 d, Sampler& smp, Workspace& ws) const;
  Rgb path(V3 o, V3 d, Sampler& smp, Workspace& ws) const;
  // What the ray o + t d shows (RenderOptions::passes), from a fixed set of light samples.
  PixelClass classify(V3 o, V3 d, Workspace& ws) const;

private:
  bool make_shading(const Hit& h, V3 d, Shading* out) const;
  const LightSetup& setup(LightCache& c, size_t light, const ShadingPoint& sp) const;
  // The set-up, completed for sampling and pdfs (setup() may leave it deferred: its weight only).
  const LightSetup& sampling_setup(LightCache& c, size_t light, const ShadingPoint& sp) const;
  void complete_setup(LightCache& c, size_t light, const ShadingPoint& sp) const;
  // The irradiance-selection weight of a light (0 where it cannot reach sp).
  double weight(LightCache& c, size_t light, const ShadingPoint& sp) const;
  // Probability that the light sampling at sp picks `light` for one sample (1 for `all`).
  double selection_pdf(LightCache& c, size_t light, const ShadingPoint& sp) const;
  // Picks a light from u (u rescaled for re-use); false if no light can be picked.
  bool select(LightCache& c, const ShadingPoint& sp, double* u, size_t* light, double* p) const;
  Rgb sample_emitters(const Shading& sh, LightCache& c, Sampler& smp, int ne, int nb) const;
  Rgb light_contribution(const Shading& sh, LightCache& c, size_t light, Vec2<double> u,
                         double select_pdf, int ne, int nb) const;
  // Radiance of the area light hit at h along w; from a BSDF sample of sh (pdf pb, nb per
  // vertex; ne light samples) weighted by the power heuristic. sh = null: weight 1.
  Rgb hit_emitter(const Hit& h, V3 w, const Shading* sh, LightCache* c, int nb, double pb, int ne,
                  bool delta) const;
  // The same for a ray escaping along w (environment, sun disks).
  Rgb escaped(V3 w, const Shading* sh, LightCache* c, int nb, double pb, int ne, bool delta) const;

  const Scene& s_;
  Map map_;
  LightSelection selection_;
  bool count_;
  std::vector<std::unique_ptr<Light>> lights_; // one per Scene::emitters entry, same order
  std::vector<size_t> infinite_;               // lights seen by escaping rays
  std::vector<double> power_cdf_;              // power selection
  bool weigh_;                                 // set-ups with the irradiance weight
  std::unique_ptr<LightTree> tree_;            // bvh and tree selection
};

double power_heuristic(double na, double pa, double nb, double pb);

} // namespace nusselt::render
