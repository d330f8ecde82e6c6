#include "bsdf.h"

#include <cmath>

namespace nusselt::render {
namespace {

// Microfacet distribution: GGX (Trowbridge-Reitz) or Beckmann, isotropic.
double md_D(bool ggx, double a, V3 m) {
  const double c = m.z;
  if (c <= 0) return 0;
  const double c2 = c * c, a2 = a * a;
  if (ggx) {
    const double d = c2 * (a2 - 1) + 1;
    return a2 / (kPi * d * d);
  }
  const double t2 = (1 - c2) / c2;
  return std::exp(-t2 / a2) / (kPi * a2 * c2 * c2);
}

double md_G1(bool ggx, double a, V3 v, V3 m) {
  if (dot(v, m) * v.z <= 0) return 0;
  const double c2 = v.z * v.z;
  const double t2 = std::max(0.0, 1 - c2) / c2;
  if (t2 == 0) return 1;
  if (ggx) return 2 / (1 + std::sqrt(1 + a * a * t2));
  const double b = 1 / (a * std::sqrt(t2));
  if (b >= 1.6) return 1;
  return (3.535 * b + 2.181 * b * b) / (1 + 2.276 * b + 2.577 * b * b);
}

V3 md_sample(bool ggx, double a, double u1, double u2) {
  const double t2 = ggx ? a * a * u1 / std::max(1e-300, 1 - u1) : -a * a * std::log1p(-u1);
  const double c = 1 / std::sqrt(1 + t2), s = std::sqrt(std::max(0.0, 1 - c * c));
  const double phi = 2 * kPi * u2;
  return {s * std::cos(phi), s * std::sin(phi), c};
}

V3 cosine_hemisphere(double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u1))};
}

// Internal diffuse Fresnel reflectance for relative index eta (polynomial fit, d'Eon).
double fresnel_diffuse_reflectance(double eta) {
  if (eta < 1) {
    return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta;
  }
  const double ie = 1 / eta, ie2 = ie * ie, ie3 = ie2 * ie;
  return -0.4399 + 0.7099 * ie - 0.3319 * ie2 + 0.0636 * ie3;
}

// Microfacet specular term (incl. cos_o) without the Fresnel factor's colour.
double microfacet(const Bsdf& b, V3 wi, V3 wo, double* fresnel_cos) {
  V3 h = wi + wo;
  const double hl = length(h);
  if (hl == 0) return 0;
  h = h / hl;
  *fresnel_cos = dot(wi, h);
  const double D = md_D(b.ggx, b.alpha, h);
  const double G = md_G1(b.ggx, b.alpha, wi, h) * md_G1(b.ggx, b.alpha, wo, h);
  return D * G / (4 * wi.z);
}

double microfacet_pdf(const Bsdf& b, V3 wi, V3 wo) {
  V3 h = wi + wo;
  const double hl = length(h);
  if (hl == 0) return 0;
  h = h / hl;
  const double d = dot(wo, h);
  if (d <= 0) return 0;
  return md_D(b.ggx, b.alpha, h) * h.z / (4 * d);
}

// Brings (wi, wo) to the front side for twosided BSDFs; false if the pair is black.
bool orient(const Bsdf& b, V3* wi, V3* wo) {
  if (b.twosided && wi->z < 0) wi->z = -wi->z, wo->z = -wo->z;
  return wi->z > 0;
}

double plastic_spec_prob(const Bsdf& b, double cos_i) {
  const double F = fresnel_dielectric(cos_i, b.ior);
  const double s = F * b.spec_weight, d = (1 - F) * (1 - b.spec_weight);
  return s + d > 0 ? s / (s + d) : 0;
}

Rgb plastic_diffuse(const Bsdf& b, V3 wi, V3 wo) {
  const double Fi = fresnel_dielectric(wi.z, b.ior), Fo = fresnel_dielectric(wo.z, b.ior);
  Rgb d = b.diffuse_reflectance;
  const Rgb denom = b.nonlinear ? Rgb(1) - b.fdr_int * d : Rgb(1 - b.fdr_int);
  d = d / denom;
  return (1 - Fi) * (1 - Fo) / (b.ior * b.ior) * kInvPi * wo.z * d;
}

} // namespace

double fresnel_dielectric(double cos_i, double eta) {
  cos_i = std::min(1.0, std::abs(cos_i));
  const double sin_t2 = (1 - cos_i * cos_i) / (eta * eta);
  if (sin_t2 >= 1) return 1;
  const double cos_t = std::sqrt(1 - sin_t2);
  const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

Rgb fresnel_conductor(double cos_i, Rgb eta, Rgb k) {
  Rgb r;
  const double c2 = cos_i * cos_i, s2 = 1 - c2;
  for (int i = 0; i < 3; ++i) {
    const double e = eta[i], kk = k[i];
    const double t0 = e * e - kk * kk - s2;
    const double a2b2 = std::sqrt(t0 * t0 + 4 * e * e * kk * kk);
    const double t1 = a2b2 + c2;
    const double a = std::sqrt(std::max(0.0, 0.5 * (a2b2 + t0)));
    const double t2 = 2 * a * cos_i;
    const double rs = (t1 - t2) / (t1 + t2);
    const double t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
    const double rp = rs * (t3 - t4) / (t3 + t4);
    r[i] = 0.5 * (rs + rp);
  }
  return r;
}

void Bsdf::finalize() {
  if (kind == Kind::plastic || kind == Kind::roughplastic) {
    fdr_int = fresnel_diffuse_reflectance(1 / ior);
    const double s = mean(specular_reflectance), d = mean(diffuse_reflectance);
    spec_weight = s + d > 0 ? s / (s + d) : 0;
  }
  alpha = std::max(alpha, 1e-4);
}

Rgb bsdf_eval(const Bsdf& b, V3 wi, V3 wo) {
  if (!orient(b, &wi, &wo) || wo.z <= 0) return Rgb(0);
  switch (b.kind) {
  case Bsdf::Kind::diffuse:
    return kInvPi * wo.z * b.reflectance;
  case Bsdf::Kind::roughconductor: {
    double fc = 0;
    const double m = microfacet(b, wi, wo, &fc);
    if (m == 0) return Rgb(0);
    return m * b.specular_reflectance * fresnel_conductor(fc, b.eta, b.k);
  }
  case Bsdf::Kind::plastic:
    return plastic_diffuse(b, wi, wo);
  case Bsdf::Kind::roughplastic: {
    double fc = 0;
    const double m = microfacet(b, wi, wo, &fc);
    Rgb r = plastic_diffuse(b, wi, wo);
    if (m > 0) r += m * fresnel_dielectric(fc, b.ior) * b.specular_reflectance;
    return r;
  }
  default:
    return Rgb(0);
  }
}

double bsdf_pdf(const Bsdf& b, V3 wi, V3 wo) {
  if (!orient(b, &wi, &wo) || wo.z <= 0) return 0;
  switch (b.kind) {
  case Bsdf::Kind::diffuse:
    return wo.z * kInvPi;
  case Bsdf::Kind::roughconductor:
    return microfacet_pdf(b, wi, wo);
  case Bsdf::Kind::plastic:
    return (1 - plastic_spec_prob(b, wi.z)) * wo.z * kInvPi;
  case Bsdf::Kind::roughplastic: {
    const double ps = plastic_spec_prob(b, wi.z);
    return ps * microfacet_pdf(b, wi, wo) + (1 - ps) * wo.z * kInvPi;
  }
  default:
    return 0;
  }
}

bool bsdf_sample(const Bsdf& b, V3 wi, double u1, double ux, double uy, BsdfSample* out) {
  const bool flip = b.twosided && wi.z < 0;
  if (flip) wi.z = -wi.z;
  if (wi.z <= 0) return false;
  BsdfSample s;
  switch (b.kind) {
  case Bsdf::Kind::diffuse:
    s.wo = cosine_hemisphere(ux, uy);
    break;
  case Bsdf::Kind::conductor:
    s.wo = {-wi.x, -wi.y, wi.z};
    s.delta = true, s.pdf = 1;
    s.weight = b.specular_reflectance * fresnel_conductor(wi.z, b.eta, b.k);
    break;
  case Bsdf::Kind::roughconductor: {
    const V3 m = md_sample(b.ggx, b.alpha, ux, uy);
    s.wo = 2 * dot(wi, m) * m - wi;
    break;
  }
  case Bsdf::Kind::plastic: {
    const double ps = plastic_spec_prob(b, wi.z);
    if (u1 < ps) {
      s.wo = {-wi.x, -wi.y, wi.z};
      s.delta = true, s.pdf = ps;
      s.weight = fresnel_dielectric(wi.z, b.ior) / ps * b.specular_reflectance;
    } else {
      s.wo = cosine_hemisphere(ux, uy);
    }
    break;
  }
  case Bsdf::Kind::roughplastic: {
    const double ps = plastic_spec_prob(b, wi.z);
    if (u1 < ps) {
      const V3 m = md_sample(b.ggx, b.alpha, ux, uy);
      s.wo = 2 * dot(wi, m) * m - wi;
    } else {
      s.wo = cosine_hemisphere(ux, uy);
    }
    break;
  }
  default:
    return false;
  }
  if (s.wo.z <= 0) return false;
  if (!s.delta) {
    s.pdf = bsdf_pdf(b, wi, s.wo);
    if (!(s.pdf > 0)) return false;
    s.weight = bsdf_eval(b, wi, s.wo) / s.pdf;
  }
  if (flip) s.wo.z = -s.wo.z;
  *out = s;
  return true;
}

} // namespace nusselt::render
