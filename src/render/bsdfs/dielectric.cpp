// dielectric, thindielectric and roughdielectric, as Mitsuba 3 defines them.
#include "dielectric.h"

#include <algorithm>
#include <cmath>

#include "microfacet.h"

namespace nusselt::render {
namespace {

V3 reflect(V3 w, V3 m) {
  return 2 * dot(w, m) * m - w;
}

// The refracted direction for a facet m (cos_t from fresnel_refraction(dot(w, m), ...)).
V3 refract(V3 w, V3 m, double cos_t, double eta_ti) {
  return (eta_ti * dot(w, m) + cos_t) * m - eta_ti * w;
}

// A rough interface's facet normal for (wi, wo), on the side of the geometric normal, and
// eta = eta_t / eta_i from wi's side; false where the pair cannot be connected.
bool half_vector(const Bsdf& b, V3 wi, V3 wo, V3* m, double* eta) {
  const bool reflect = wi.z * wo.z > 0;
  *eta = wi.z > 0 ? b.ior : 1 / b.ior;
  V3 h = reflect ? wi + wo : wi + *eta * wo;
  const double l = length(h);
  if (!(l > 0)) return false;
  h = h / l;
  if (h.z < 0) h = -h;
  *m = h;
  // a facet is seen from the side it faces only (each direction on its own side)
  return dot(wi, h) * wi.z > 0 && dot(wo, h) * wo.z > 0;
}

// |d m / d wo|: the Jacobian from the outgoing direction to the facet normal.
double facet_jacobian(bool reflect, V3 wi, V3 wo, V3 m, double eta) {
  const double om = dot(wo, m);
  if (reflect) return 1 / (4 * std::abs(om));
  const double den = dot(wi, m) + eta * om;
  return eta * eta * std::abs(om) / (den * den);
}

// Sampling the facets: the visible normals, or (sample_visible false) D cos with the
// roughness widened as Walter et al. suggest for grazing wi.
double sampling_alpha(const Bsdf& b, double cos_i) {
  return b.sample_visible ? b.alpha : b.alpha * (1.2 - 0.2 * std::sqrt(std::abs(cos_i)));
}
double facet_pdf(const Bsdf& b, V3 wi_up, V3 m) {
  const double a = sampling_alpha(b, wi_up.z);
  return b.sample_visible ? md_pdf_visible(b.ggx, a, wi_up, m) : md_D(b.ggx, a, m) * m.z;
}

bool smooth_sample(const Bsdf& b, V3 wi, double u1, BsdfSample* out) {
  const Refraction r = fresnel_refraction(wi.z, b.ior);
  BsdfSample s;
  s.delta = true;
  if (u1 <= r.F) {
    s.wo = {-wi.x, -wi.y, wi.z}, s.pdf = r.F, s.weight = b.specular_reflectance;
  } else {
    s.wo = {-r.eta_ti * wi.x, -r.eta_ti * wi.y, r.cos_t}, s.pdf = 1 - r.F;
    s.weight = r.eta_ti * r.eta_ti * b.specular_transmittance;
  }
  if (!(s.pdf > 0)) return false;
  *out = s;
  return true;
}

// A thin slab: both interfaces and every bounce between them, R = r + t^2 r / (1 - r^2);
// what passes goes straight on.
bool thin_sample(const Bsdf& b, V3 wi, double u1, BsdfSample* out) {
  double R = fresnel_dielectric(wi.z, b.ior);
  if (R < 1) R += (1 - R) * (1 - R) * R / (1 - R * R);
  BsdfSample s;
  s.delta = true;
  if (u1 <= R) {
    s.wo = {-wi.x, -wi.y, wi.z}, s.pdf = R, s.weight = b.specular_reflectance;
  } else {
    s.wo = -wi, s.pdf = 1 - R, s.weight = b.specular_transmittance;
  }
  if (!(s.pdf > 0)) return false;
  *out = s;
  return true;
}

bool rough_sample(const Bsdf& b, V3 wi, double u1, double ux, double uy, BsdfSample* out) {
  const V3 wi_up = wi.z > 0 ? wi : -wi;
  const double a = sampling_alpha(b, wi.z);
  const V3 m =
      b.sample_visible ? md_sample_visible(b.ggx, a, wi_up, ux, uy) : md_sample(b.ggx, a, ux, uy);
  const Refraction r = fresnel_refraction(dot(wi, m), b.ior);
  BsdfSample s;
  const bool reflected = u1 <= r.F;
  s.wo = reflected ? reflect(wi, m) : refract(wi, m, r.cos_t, r.eta_ti);
  // a facet can send wo to the other side than its lobe's: then (wi, wo) has another
  // half vector, and that is not how wo was drawn
  if (reflected != (s.wo.z * wi.z > 0)) return false;
  s.pdf = dielectric_pdf(b, wi, s.wo);
  if (!(s.pdf > 0)) return false;
  s.weight = dielectric_eval(b, wi, s.wo) / s.pdf;
  if (!finite(s.weight)) return false;
  *out = s;
  return true;
}

} // namespace

Refraction fresnel_refraction(double cos_i, double eta) {
  Refraction r;
  const bool outside = cos_i >= 0;
  r.eta_it = outside ? eta : 1 / eta;
  r.eta_ti = 1 / r.eta_it;
  const double ct2 = 1 - r.eta_ti * r.eta_ti * (1 - cos_i * cos_i);
  r.F = fresnel_dielectric(cos_i, r.eta_it);
  r.cos_t = ct2 > 0 ? (outside ? -1 : 1) * std::sqrt(ct2) : 0;
  return r;
}

Rgb dielectric_eval(const Bsdf& b, const V3& wi, const V3& wo) {
  if (b.kind != Bsdf::Kind::roughdielectric || wi.z == 0 || wo.z == 0) return Rgb(0);
  V3 m;
  double eta;
  if (!half_vector(b, wi, wo, &m, &eta)) return Rgb(0);
  const double D = md_D(b.ggx, b.alpha, m);
  const double G = md_G1(b.ggx, b.alpha, wi, m) * md_G1(b.ggx, b.alpha, wo, m);
  const double F = fresnel_refraction(dot(wi, m), b.ior).F;
  if (wi.z * wo.z > 0) return F * D * G / (4 * std::abs(wi.z)) * b.specular_reflectance;
  // Walter's BTDF times |cos_o|, radiance scaled by 1 / eta^2 (which cancels its eta^2)
  const double im = dot(wi, m), om = dot(wo, m), den = im + eta * om;
  return std::abs((1 - F) * D * G * im * om / (wi.z * den * den)) * b.specular_transmittance;
}

double dielectric_pdf(const Bsdf& b, const V3& wi, const V3& wo) {
  if (b.kind != Bsdf::Kind::roughdielectric || wi.z == 0 || wo.z == 0) return 0;
  V3 m;
  double eta;
  if (!half_vector(b, wi, wo, &m, &eta)) return 0;
  const bool reflect = wi.z * wo.z > 0;
  const double F = fresnel_refraction(dot(wi, m), b.ior).F;
  const V3 wi_up = wi.z > 0 ? wi : -wi;
  return facet_pdf(b, wi_up, m) * (reflect ? F : 1 - F) * facet_jacobian(reflect, wi, wo, m, eta);
}

bool dielectric_sample(const Bsdf& b, const V3& wi_in, double u1, double ux, double uy,
                       BsdfSample* out) {
  const V3 wi{wi_in.x, wi_in.y, wi_in.z};
  if (wi.z == 0) return false;
  switch (b.kind) {
  case Bsdf::Kind::dielectric:
    return smooth_sample(b, wi, u1, out);
  case Bsdf::Kind::thindielectric:
    return thin_sample(b, wi, u1, out);
  default:
    return rough_sample(b, wi, u1, ux, uy, out);
  }
}

} // namespace nusselt::render
