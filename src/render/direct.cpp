// The `direct` integrator: emitter_samples light samples and bsdf_samples BSDF samples at
// the first hit, combined with the power heuristic.
#include "camera.h"
#include "integrator.h"

namespace nusselt::render {

Rgb Integrator::direct(V3 o, V3 d, Sampler& smp, Workspace& ws) const {
  Hit h;
  if (!intersect(s_, o, d, &h) || beyond_far_clip(s_, h.p))
    return s_.hide_emitters ? Rgb(0) : escaped(d, nullptr, nullptr, 0, 0, 0, true);
  Rgb L = s_.hide_emitters ? Rgb(0) : hit_emitter(h, d, nullptr, nullptr, 0, 0, 0, true);
  Shading sh;
  if (!make_shading(h, d, &sh)) return L;
  LightCache& c = ws.cache[0];
  c.reset();
  const int ne = s_.emitter_samples, nb = s_.bsdf_samples;
  L += sample_emitters(sh, c, smp, ne, nb);
  for (int k = 0; k < nb; ++k) {
    const double u1 = smp.next1d();
    const Vec2<double> u2 = smp.next2d();
    BsdfSample bs;
    if (!bsdf_sample(*sh.bsdf, sh.wi_local, u1, u2.x, u2.y, &bs)) continue;
    const V3 w = sh.frame.to_world(bs.wo);
    Hit h2;
    const Rgb Le = intersect(s_, sh.sp.o, w, &h2)
                       ? hit_emitter(h2, w, &sh, &c, nb, bs.pdf, ne, bs.delta)
                       : escaped(w, &sh, &c, nb, bs.pdf, ne, bs.delta);
    L += (1.0 / nb) * bs.weight * Le;
  }
  return L;
}

} // namespace nusselt::render
