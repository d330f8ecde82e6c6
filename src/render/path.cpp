// The `path` integrator: unidirectional path tracing with next-event estimation and MIS
// (power heuristic) at every vertex, Russian roulette from rr_depth.
#include <algorithm>

#include "camera.h"
#include "integrator.h"

namespace nusselt::render {

Rgb Integrator::path(V3 o, V3 d, Sampler& smp, Workspace& ws) const {
  Rgb L(0), beta(1);
  const int max_depth = s_.max_depth;
  if (max_depth == 0) return L; // Mitsuba: not even the emitters seen directly
  // The previous vertex and its light set-ups: the MIS pdfs of what its BSDF sample hits.
  Shading prev;
  LightCache* prev_cache = nullptr;
  double prev_pdf = 0;
  bool prev_delta = true;
  for (int depth = 1;; ++depth) {
    Hit h;
    const bool first = depth == 1;
    const Shading* from = first ? nullptr : &prev;
    if (!intersect(s_, o, d, &h) || (first && beyond_far_clip(s_, h.p))) {
      if (!(first && s_.hide_emitters))
        L += beta * escaped(d, from, prev_cache, 1, prev_pdf, 1, prev_delta);
      break;
    }
    if (!(first && s_.hide_emitters))
      L += beta * hit_emitter(h, d, from, prev_cache, 1, prev_pdf, 1, prev_delta);
    if (max_depth >= 0 && depth >= max_depth) break;
    Shading sh;
    if (!make_shading(h, d, &sh)) break;
    LightCache& c = ws.cache[depth & 1]; // not the previous vertex's
    c.reset();
    L += beta * sample_emitters(sh, c, smp, 1, 1);
    const double u1 = smp.next1d();
    const Vec2<double> u2 = smp.next2d();
    BsdfSample bs;
    if (!bsdf_sample(*sh.bsdf, sh.wi_local, u1, u2.x, u2.y, &bs)) break;
    beta *= bs.weight;
    if (!finite(beta) || is_black(beta)) break;
    prev = sh, prev_cache = &c, prev_pdf = bs.pdf, prev_delta = bs.delta;
    o = sh.sp.o;
    d = sh.frame.to_world(bs.wo);
    if (depth >= s_.rr_depth) {
      const double q = std::min(0.95, max_comp(beta));
      if (smp.next1d() >= q) break;
      beta = beta / q;
    }
  }
  return L;
}

} // namespace nusselt::render
