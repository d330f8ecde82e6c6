// Shared integrator code: shading frames and ray offsets, light selection, light sampling
// with MIS, emitters seen by BSDF samples, and the pixel-class pass.
#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nusselt::render {
namespace {

bool is_diffuse(const Bsdf& b) {
  return b.kind == Bsdf::Kind::diffuse;
}

// Largest coordinate magnitude of the primitive hit: the scale of its rounding error (its
// float vertices in Embree, the float ray origin), independent of the rest of the scene.
[[gnu::always_inline]] inline double primitive_scale(const Scene& s, const Hit& h) {
  const Shape& shape = s.shapes[size_t(h.shape)];
  if (shape.kind == Shape::Kind::sphere)
    return max_comp(vmax(shape.center, -shape.center)) + shape.radius;
  double m = 0;
  for (int k = 0; k < 3; ++k) {
    const V3 q = shape.positions[shape.indices[3 * size_t(h.prim) + size_t(k)]];
    m = std::max(m, max_comp(vmax(q, -q)));
  }
  return m;
}

constexpr double kOffset = 1e-6; // ray origin offset, relative (about 8 float ulps)

// The shading frame, offsets and wi at h. Transmitters are shaded in the frame of the
// geometric normal, so that wi.z < 0 says the viewer is inside; the others in the frame of
// the normal on the viewer's side.
template <bool kTransmits>
[[gnu::always_inline]] inline bool fill_shading(const Scene& s, const Hit& h, V3 d, const Bsdf& b,
                                                Shading* out) {
  const double c = -dot(d, h.ns); // the side: the shading normal's, as in Mitsuba
  if (c == 0 || (!kTransmits && !b.twosided && c < 0)) return false;
  Shading& sh = *out; // in place: a finished local copied out stalled on its own stores
  sh.p = h.p;
  sh.ns = c > 0 ? h.ns : -h.ns;
  sh.frame = Basis(kTransmits ? h.ns : sh.ns);
  sh.bsdf = &b;
  const double eps = kOffset * std::max(max_comp(vmax(h.p, -h.p)), primitive_scale(s, h));
  const V3 ng = dot(d, h.n) < 0 ? h.n : -h.n; // offset off the geometry, on the viewer's side
  sh.sp = ShadingPoint{h.p + eps * ng, sh.ns, h.shape};
  sh.wi_local = sh.frame.to_local(-d);
  if (kTransmits)
    sh.wi_local.z = std::copysign(std::max(std::abs(sh.wi_local.z), 1e-12), c);
  else
    sh.wi_local.z = std::max(sh.wi_local.z, 1e-12);
  return true;
}

// Textured or transmitting BSDFs, out of line: the others' shading stays as it was.
[[gnu::noinline]] bool special_shading(const Scene& s, const Hit& h, V3 d, const Bsdf& b,
                                       Shading* out) {
  const Bsdf* r = b.textured ? resolve_textures(s, b, s.shapes[size_t(h.shape)], h) : &b;
  return r->transmits() ? fill_shading<true>(s, h, d, *r, out)
                        : fill_shading<false>(s, h, d, *r, out);
}

// The pass's (alpha, beta) histogram: set-ups whose projected cap is built (not cone set-ups
// nor deferred ones), of a cap seen from outside the light.
[[gnu::noinline]] void count_alpha_beta(const LightSetup& s, uint64_t* bins) {
  const int conf = s.configuration;
  if (s.cone || s.deferred || s.inside ||
      !(conf == int(Configuration::ellipse) || conf == int(Configuration::ellipse_lune) ||
        conf == int(Configuration::lune)))
    return;
  const CapGeometry& g = s.cap.geometry();
  const int bin =
      alpha_beta_bin(std::atan2(g.sin_alpha, g.cos_alpha), std::atan2(g.sin_beta, g.cos_beta));
  if (bin >= 0) ++bins[bin];
}

} // namespace

double power_heuristic(double na, double pa, double nb, double pb) {
  const double a = na * pa, b = nb * pb;
  if (!(a > 0)) return 0;
  if (std::isinf(a)) return 1;
  return a * a / (a * a + b * b);
}

Integrator::Integrator(const Scene& s, Map map, LightSelection selection, bool count)
    : s_(s), map_(map), selection_(selection), count_(count), lights_(make_lights(s, map)),
      weigh_(selection == LightSelection::irradiance || selection == LightSelection::tree) {
  double total = 0;
  for (size_t i = 0; i < lights_.size(); ++i) {
    if (lights_[i]->is_infinite()) infinite_.push_back(i);
    total += std::max(0.0, lights_[i]->power());
    power_cdf_.push_back(total);
  }
  if (selection_ == LightSelection::bvh || selection_ == LightSelection::tree)
    tree_ = std::make_unique<LightTree>(
        lights_, selection_ == LightSelection::bvh ? LightTree::Mode::bvh : LightTree::Mode::tree);
}

Workspace Integrator::make_workspace() const {
  Workspace ws;
  ws.configurations.assign(6, 0);
  ws.alpha_beta.assign(size_t(kAlphaBins) * kBetaBins, 0);
  for (LightCache& c : ws.cache) {
    // sparse where a shading point sets up a few lights (all and irradiance set up all)
    c.sparse = selection_ != LightSelection::all && selection_ != LightSelection::irradiance;
    if (c.sparse) {
      c.slot.assign(lights_.size(), 0);
    } else {
      c.setups.resize(lights_.size());
      c.cdf.resize(lights_.size());
    }
  }
  return ws;
}

bool Integrator::make_shading(const Hit& h, V3 d, Shading* out) const {
  const Shape& shape = s_.shapes[size_t(h.shape)];
  if (shape.bsdf < 0) return false;
  const Bsdf& b = s_.bsdfs[size_t(shape.bsdf)];
  if (__builtin_expect(b.special, 0)) return special_shading(s_, h, d, b, out);
  return fill_shading<false>(s_, h, d, b, out);
}

// setup(), sampling_setup() and light_contribution() are inlined at every use, as GCC did
// by itself before sampling_setup() existed: its inlining of the three moved with each small
// change (each call left out of line cost 1-2 % of a render's instructions with `all`).
[[gnu::always_inline]] inline const LightSetup& Integrator::setup(LightCache& c, size_t light,
                                                                  const ShadingPoint& sp) const {
  LightSetup& s = c.entry(light);
  if (!s.ready) {
    c.touched.push_back(uint32_t(light));
    const Light& l = *lights_[light];
    const V3 n = sp.n;
    if (s.built && l.normal_only() && s.built_for.x == n.x && s.built_for.y == n.y &&
        s.built_for.z == n.z) {
      s.ready = true; // the same set-up, bit for bit
    } else {
      l.prepare(sp, weigh_, &s);
      s.ready = true, s.built = true, s.built_for = n;
    }
    if (c.configurations && s.configuration >= 0) ++c.configurations[s.configuration];
    if (c.configurations && c.alpha_beta) count_alpha_beta(s, c.alpha_beta);
  }
  return s;
}

[[gnu::always_inline]] inline const LightSetup&
Integrator::sampling_setup(LightCache& c, size_t light, const ShadingPoint& sp) const {
  const LightSetup& s = setup(c, light, sp);
  if (s.deferred) complete_setup(c, light, sp);
  return s;
}

// Out of line: the deferred set-ups are the rare case.
[[gnu::noinline]] void Integrator::complete_setup(LightCache& c, size_t light,
                                                  const ShadingPoint& sp) const {
  lights_[light]->complete(sp, &c.entry(light));
}

double Integrator::weight(LightCache& c, size_t light, const ShadingPoint& sp) const {
  const LightSetup& s = setup(c, light, sp);
  return s.usable ? std::max(0.0, s.weight) : 0;
}

double Integrator::selection_pdf(LightCache& c, size_t light, const ShadingPoint& sp) const {
  const size_t n = lights_.size();
  switch (selection_) {
  case LightSelection::all:
    return 1;
  case LightSelection::uniform:
    return 1.0 / double(n);
  case LightSelection::power: {
    const double total = power_cdf_.back(), lo = light ? power_cdf_[light - 1] : 0;
    return total > 0 ? (power_cdf_[light] - lo) / total : 0;
  }
  case LightSelection::bvh:
  case LightSelection::tree:
    return tree_->pmf(sp, light, [&](size_t i) { return weight(c, i, sp); });
  case LightSelection::irradiance:
    break;
  }
  if (!c.weights_ready) {
    double total = 0;
    for (size_t i = 0; i < n; ++i) {
      total += weight(c, i, sp);
      c.cdf[i] = total;
    }
    c.weights_ready = true;
  }
  const double total = c.cdf[n - 1], lo = light ? c.cdf[light - 1] : 0;
  return total > 0 ? (c.cdf[light] - lo) / total : 0;
}

bool Integrator::select(LightCache& c, const ShadingPoint& sp, double* u, size_t* light,
                        double* p) const {
  const size_t n = lights_.size();
  if (selection_ == LightSelection::uniform) {
    const double x = *u * double(n);
    const size_t i = std::min(n - 1, size_t(x));
    *light = i, *p = 1.0 / double(n), *u = std::min(x - double(i), 1 - 0x1p-53);
    return true;
  }
  if (tree_) return tree_->select(sp, u, light, p, [&](size_t i) { return weight(c, i, sp); });
  if (selection_ == LightSelection::irradiance) selection_pdf(c, 0, sp); // builds the CDF
  const std::vector<double>& cdf = selection_ == LightSelection::power ? power_cdf_ : c.cdf;
  const double total = cdf[n - 1];
  if (!(total > 0)) return false;
  const double x = *u * total;
  // The first light whose cumulative weight exceeds x: lights of weight 0 are never picked.
  const size_t i =
      std::min(n - 1, size_t(std::upper_bound(cdf.begin(), cdf.end(), x) - cdf.begin()));
  const double lo = i ? cdf[i - 1] : 0, w = cdf[i] - lo;
  if (!(w > 0)) return false;
  *light = i, *p = w / total, *u = std::min(std::max(0.0, (x - lo) / w), 1 - 0x1p-53);
  return true;
}

[[gnu::always_inline]] inline Rgb Integrator::light_contribution(const Shading& sh, LightCache& c,
                                                                 size_t light, Vec2<double> u,
                                                                 double select_pdf, int ne,
                                                                 int nb) const {
  const LightSetup& st = sampling_setup(c, light, sh.sp);
  LightSample ls;
  if (!st.usable || !lights_[light]->sample(sh.sp, st, u, &ls)) return Rgb(0);
  const V3 wo = sh.frame.to_local(ls.w);
  const Rgb f = bsdf_eval(*sh.bsdf, sh.wi_local, wo);
  if (is_black(f) || !same_side(sh, ls.w)) return Rgb(0);
  const double tmax = std::isinf(ls.dist) ? std::numeric_limits<double>::infinity()
                                          : shadow_tmax(ls.dist, sh.sp.o + ls.dist * ls.w);
  if (occluded(s_, sh.sp.o, ls.w, tmax)) return Rgb(0);
  const double pdf = select_pdf * ls.pdf;
  double wgt = 1;
  if (!ls.delta && nb > 0) wgt = power_heuristic(ne, pdf, nb, bsdf_pdf(*sh.bsdf, sh.wi_local, wo));
  return (wgt / pdf) * f * ls.Le;
}

Rgb Integrator::sample_emitters(const Shading& sh, LightCache& c, Sampler& smp, int ne,
                                int nb) const {
  Rgb L(0);
  if (ne <= 0 || sh.bsdf->pure_delta() || lights_.empty()) return L;
  if (selection_ == LightSelection::all) {
    for (size_t i = 0; i < lights_.size(); ++i) {
      Rgb sum(0);
      for (int k = 0; k < ne; ++k) sum += light_contribution(sh, c, i, smp.next2d(), 1, ne, nb);
      L += sum / double(ne);
    }
    return L;
  }
  for (int k = 0; k < ne; ++k) {
    Vec2<double> u = smp.next2d();
    size_t i;
    double p;
    if (select(c, sh.sp, &u.x, &i, &p)) L += light_contribution(sh, c, i, u, p, ne, nb);
  }
  return L / double(ne);
}

Rgb Integrator::hit_emitter(const Hit& h, V3 w, const Shading* sh, LightCache* c, int nb, double pb,
                            int ne, bool delta) const {
  const int e = s_.shapes[size_t(h.shape)].emitter;
  if (e < 0) return Rgb(0);
  const size_t i = size_t(e);
  const Rgb Le = lights_[i]->radiance_at(h, w);
  if (is_black(Le) || !sh || delta || ne <= 0 || !same_side(*sh, w)) return Le;
  const double pl =
      selection_pdf(*c, i, sh->sp) * lights_[i]->pdf(sh->sp, sampling_setup(*c, i, sh->sp), w, &h);
  return power_heuristic(nb, pb, ne, pl) * Le;
}

Rgb Integrator::escaped(V3 w, const Shading* sh, LightCache* c, int nb, double pb, int ne,
                        bool delta) const {
  Rgb L(0);
  for (size_t i : infinite_) {
    const Rgb Le = lights_[i]->radiance_escaped(w);
    if (is_black(Le)) continue;
    double wgt = 1;
    if (sh && !delta && ne > 0 && same_side(*sh, w)) {
      const double pl = selection_pdf(*c, i, sh->sp) *
                        lights_[i]->pdf(sh->sp, sampling_setup(*c, i, sh->sp), w, nullptr);
      wgt = power_heuristic(nb, pb, ne, pl);
    }
    L += wgt * Le;
  }
  return L;
}

PixelClass Integrator::classify(V3 o, V3 d, Workspace& ws) const {
  Hit h;
  if (!intersect(s_, o, d, &h)) return PixelClass::background;
  if (s_.shapes[size_t(h.shape)].emitter >= 0) return PixelClass::emitter;
  Shading sh;
  if (!make_shading(h, d, &sh)) return PixelClass::shadow; // the black back of a surface
  if (!is_diffuse(*sh.bsdf)) return PixelClass::glossy;
  // Light samples on a fixed 4x4 grid of each light: how many reach it unoccluded. With a
  // light tree, 64 lights and directions picked by its selection from a fixed 8x8 grid
  // instead (every light would make the pass O(N) per pixel: hours at 10^4 lights).
  LightCache& c = ws.cache[1];
  c.reset();
  uint64_t* counts = c.configurations;
  c.configurations = nullptr; // the pass's set-ups are not the render's
  int tested = 0, visible = 0;
  auto probe = [&](size_t i, const LightSetup& st, Vec2<double> u) {
    LightSample ls;
    if (!lights_[i]->sample(sh.sp, st, u, &ls)) return;
    if (is_black(bsdf_eval(*sh.bsdf, sh.wi_local, sh.frame.to_local(ls.w)))) return;
    ++tested;
    const double tmax = std::isinf(ls.dist) ? std::numeric_limits<double>::infinity()
                                            : shadow_tmax(ls.dist, sh.sp.o + ls.dist * ls.w);
    visible += !occluded(s_, sh.sp.o, ls.w, tmax);
  };
  if (tree_) {
    for (int k = 0; k < 64; ++k) {
      Vec2<double> u{(k % 8 + 0.5) / 8, (k / 8 + 0.5) / 8};
      size_t i;
      double p;
      if (!select(c, sh.sp, &u.x, &i, &p)) continue;
      const LightSetup& st = sampling_setup(c, i, sh.sp);
      if (st.usable) probe(i, st, u);
    }
  } else {
    for (size_t i = 0; i < lights_.size(); ++i) {
      const LightSetup& st = sampling_setup(c, i, sh.sp);
      if (!st.usable) continue;
      for (int k = 0; k < (lights_[i]->is_delta() ? 1 : 16); ++k)
        probe(i, st, Vec2<double>{(k % 4 + 0.5) / 4, (k / 4 + 0.5) / 4});
    }
  }
  c.configurations = counts;
  if (tested > 0 && visible == tested) return PixelClass::diffuse;
  return visible > 0 ? PixelClass::penumbra : PixelClass::shadow;
}

} // namespace nusselt::render
