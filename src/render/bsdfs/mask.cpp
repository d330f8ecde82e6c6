// mask: opacity times the BSDF under it, and a straight pass-through for the rest.
#include "mask.h"

#include "dielectric.h"

namespace nusselt::render {
namespace {

// The BSDF under the mask (a copy: masks are the rare case).
Bsdf under(const Bsdf& b) {
  Bsdf c = b;
  c.masked = false, c.twosided = b.inner_twosided, c.opacity = 1;
  c.transmitter = c.kind >= Bsdf::Kind::dielectric;
  return c;
}

} // namespace

Rgb transmitter_eval(const Bsdf& b, const V3& wi, const V3& wo) {
  if (!b.masked) return dielectric_eval(b, wi, wo);
  return b.opacity * bsdf_eval(under(b), wi, wo);
}

double transmitter_pdf(const Bsdf& b, const V3& wi, const V3& wo) {
  if (!b.masked) return dielectric_pdf(b, wi, wo);
  return b.opacity * bsdf_pdf(under(b), wi, wo);
}

bool transmitter_sample(const Bsdf& b, const V3& wi, double u1, double ux, double uy,
                        BsdfSample* out) {
  if (!b.masked) return dielectric_sample(b, wi, u1, ux, uy, out);
  const double pass = 1 - b.opacity;
  if (u1 < pass) {
    BsdfSample s;
    s.wo = -wi, s.weight = Rgb(1), s.pdf = pass, s.delta = true;
    *out = s;
    return true;
  }
  if (!bsdf_sample(under(b), wi, (u1 - pass) / b.opacity, ux, uy, out)) return false;
  out->pdf *= b.opacity; // the weight stays: eval and pdf both carry the opacity
  return true;
}

} // namespace nusselt::render
