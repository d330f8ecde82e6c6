#include "bsdf.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "bsdfs/dielectric.h"
#include "bsdfs/mask.h"
#include "bsdfs/microfacet.h"

namespace nusselt::render {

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

namespace {

V3 cosine_hemisphere(double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u1))};
}

// Diffuse Fresnel reflectance for relative index eta: the fits Mitsuba 3 uses (Egan and
// Hilgeman for eta < 1, d'Eon and Irving for eta >= 1).
double fresnel_diffuse_reflectance(double eta) {
  if (eta < 1) return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta;
  const double x = 1 / eta;
  return 0.919317 + x * (-3.4793 + x * (6.75335 + x * (-7.80989 + x * (4.98554 - 1.36881 * x))));
}

// Gauss-Legendre nodes and weights on [0, 1] (Newton on the Legendre recurrence).
void gauss_legendre(int n, std::vector<double>* x, std::vector<double>* w) {
  x->resize(size_t(n)), w->resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    (*x)[size_t(i)] = 0.5 * (1 - z);
    (*w)[size_t(i)] = 1 / ((1 - z * z) * dp * dp); // 2 / ((1 - z^2) P'^2), halved for [0, 1]
  }
}

// Integral over the visible microfacet normals m of wi (density G1(wi, m) <wi, m> D(m) / mu)
// of F G1(wr, m) (reflection) or (1 - F) G1(wt, m) (transmission). Quadrature in (theta_m,
// phi): theta_m through the distribution's own sampling map (so D cancels) with u1 =
// 1 - (1 - s)^2 against the tail, phi split where <wi, m> reaches 0 and the critical angle
// (F's square-root edge), theta_m split where those splits appear or vanish, so that Gauss
// rules see only smooth pieces with edge singularities.
double rough_interface(const Bsdf& b, double mu, double eta, bool transmit) {
  constexpr int kTheta = 40, kPhi = 28;
  static thread_local std::vector<double> xs, ws, xp, wp;
  if (xs.empty()) gauss_legendre(kTheta, &xs, &ws), gauss_legendre(kPhi, &xp, &wp);
  mu = std::clamp(mu, 1e-9, 1.0);
  const V3 wi(std::sqrt(std::max(0.0, 1 - mu * mu)), 0, mu);
  const double theta_i = std::acos(mu), a2 = b.alpha * b.alpha;
  // total internal reflection for <wi, m> below c_crit (only when eta < 1)
  const double c_crit = eta < 1 ? std::sqrt(1 - eta * eta) : 0;
  const auto s_of_theta = [&](double th) { // inverse of the theta_m map below
    const double t2 = std::tan(th) * std::tan(th);
    const double u1 = b.ggx ? t2 / (a2 + t2) : -std::expm1(-t2 / a2);
    return 1 - std::sqrt(std::max(0.0, 1 - u1));
  };
  std::vector<double> cuts{0, 1};
  const double tc = std::acos(c_crit);
  for (double th : {kPi / 2 - theta_i, theta_i - tc, theta_i + tc})
    if (th > 0 && th < kPi / 2) cuts.push_back(s_of_theta(th));
  std::sort(cuts.begin(), cuts.end());
  // phi where <wi, m> = c for facets at theta_m (0 or pi when c is out of reach)
  const auto phi_at = [&](double c, double cm, double sm) {
    const double den = wi.x * sm;
    if (!(den > 0)) return wi.z * cm > c ? kPi : 0.0;
    return std::acos(std::clamp((c - wi.z * cm) / den, -1.0, 1.0));
  };
  double acc = 0;
  for (size_t seg = 0; seg + 1 < cuts.size(); ++seg) {
    const double s0 = cuts[seg], s1 = cuts[seg + 1];
    if (!(s1 > s0)) continue;
    for (int i = 0; i < kTheta; ++i) {
      const double s = s0 + (s1 - s0) * xs[size_t(i)], u1 = 1 - (1 - s) * (1 - s);
      const double du = 2 * (1 - s) * (s1 - s0) * ws[size_t(i)];
      const double t2 = b.ggx ? a2 * u1 / std::max(1e-300, 1 - u1) : -a2 * std::log1p(-u1);
      const double cm = 1 / std::sqrt(1 + t2), sm = std::sqrt(std::max(0.0, 1 - cm * cm));
      if (!(cm > 0)) continue;
      const double phi_vis = phi_at(0, cm, sm), phi_tir = phi_at(c_crit, cm, sm);
      double inner = 0;
      for (int part = 0; part < 2; ++part) {
        const double p0 = part ? phi_tir : 0, p1 = part ? phi_vis : phi_tir;
        if (!(p1 > p0)) continue;
        double sum = 0;
        for (int j = 0; j < kPhi; ++j) {
          const double phi = p0 + (p1 - p0) * xp[size_t(j)];
          const V3 m(sm * std::cos(phi), sm * std::sin(phi), cm);
          const double ci = dot(wi, m);
          if (ci <= 0) continue;
          double f = 0;
          const double st2 = (1 - ci * ci) / (eta * eta);
          const double F = fresnel_dielectric(ci, eta);
          if (!transmit) {
            const V3 wr = 2 * ci * m - wi;
            if (wr.z > 0) f = F * md_G1(b.ggx, b.alpha, wr, m);
          } else if (st2 < 1) {
            const double ct = std::sqrt(1 - st2);
            const V3 wt = (ci / eta - ct) * m - wi / eta;
            if (wt.z < 0) f = (1 - F) * md_G1(b.ggx, b.alpha, wt, m);
          }
          sum += wp[size_t(j)] * md_G1(b.ggx, b.alpha, wi, m) * ci / (mu * cm) * f;
        }
        inner += sum * (p1 - p0);
      }
      // the (u1, phi) map has density D cos(theta_m) / (2 pi); both phi halves are equal
      acc += du * inner * 2 / (2 * kPi);
    }
  }
  return acc;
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
// (Transmitters, twosided too, are dispatched before: bsdf_eval, bsdf_pdf.)
bool orient(const Bsdf& b, V3* wi, V3* wo) {
  if (b.twosided && wi->z < 0) wi->z = -wi->z, wo->z = -wo->z;
  return wi->z > 0;
}

// Mitsuba's lobe selection: by the reflected fraction (Fresnel, or 1 - T for rough plastic).
double plastic_spec_prob(const Bsdf& b, double cos_i) {
  const double F = b.kind == Bsdf::Kind::roughplastic ? 1 - rough_transmittance(b, cos_i)
                                                      : fresnel_dielectric(cos_i, b.ior);
  const double s = F * b.spec_weight, d = (1 - F) * (1 - b.spec_weight);
  return s + d > 0 ? s / (s + d) : 0;
}

// The diffuse base seen through the interface: transmitted in (Ti), scattered internally
// (1 / (1 - fdr_int), or per channel 1 / (1 - d fdr_int) when nonlinear), transmitted out
// (To), with the radiance compression 1 / eta^2.
Rgb plastic_diffuse(const Bsdf& b, V3 wi, V3 wo) {
  double ti, to;
  if (b.kind == Bsdf::Kind::roughplastic) {
    ti = rough_transmittance(b, wi.z), to = rough_transmittance(b, wo.z);
  } else {
    ti = 1 - fresnel_dielectric(wi.z, b.ior), to = 1 - fresnel_dielectric(wo.z, b.ior);
  }
  Rgb d = b.diffuse_reflectance;
  const Rgb denom = b.nonlinear ? Rgb(1) - b.fdr_int * d : Rgb(1 - b.fdr_int);
  d = d / denom;
  return ti * to / (b.ior * b.ior) * kInvPi * wo.z * d;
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

double rough_interface_reflectance(const Bsdf& b, double mu, double eta) {
  return rough_interface(b, mu, eta, false);
}
double rough_interface_transmittance(const Bsdf& b, double mu, double eta) {
  return rough_interface(b, mu, eta, true);
}

double rough_transmittance(const Bsdf& b, double mu) {
  const double x = std::clamp(mu, 0.0, 1.0) * (Bsdf::kTransmittanceRes - 1);
  const int i = std::min(int(x), Bsdf::kTransmittanceRes - 2);
  const double t = x - i;
  return (1 - t) * b.transmittance[size_t(i)] + t * b.transmittance[size_t(i) + 1];
}

void Bsdf::finalize() {
  alpha = std::max(alpha, 1e-4);
  transmitter = kind >= Kind::dielectric || masked;
  special = textured || transmits();
  twosided = twosided || transmits();
  if (kind == Kind::plastic || kind == Kind::roughplastic) {
    fdr_int = fresnel_diffuse_reflectance(1 / ior);
    const double s = mean(specular_reflectance), d = mean(diffuse_reflectance);
    spec_weight = s + d > 0 ? s / (s + d) : 0;
  }
  if (kind == Kind::roughplastic) {
    // The tables take ~10 ms; scenes repeat materials (and twosided copies them), so keep
    // the last few interfaces.
    struct Entry {
      bool ggx;
      double alpha, ior;
      std::array<double, kTransmittanceRes> t;
      double r;
    };
    static std::mutex mutex;
    static std::vector<Entry> cache;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (const Entry& e : cache)
        if (e.ggx == ggx && e.alpha == alpha && e.ior == ior) {
          transmittance = e.t, fdr_int = e.r;
          return;
        }
    }
    // Mitsuba 3's tables: T(mu) at 64 evenly spaced mu, and the internal reflectance as
    // twice the plain mean of mu R(mu, 1 / eta) over the same nodes (not a trapezoid rule:
    // this is its definition, and the diffuse term is sensitive to it through 1 / (1 - R)).
    double r = 0;
    for (int k = 0; k < kTransmittanceRes; ++k) {
      const double mu = std::max(1e-6, double(k) / (kTransmittanceRes - 1));
      transmittance[size_t(k)] = rough_interface_transmittance(*this, mu, ior);
      r += mu * rough_interface_reflectance(*this, mu, 1 / ior);
    }
    fdr_int = 2 * r / kTransmittanceRes;
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 64) cache.erase(cache.begin());
    cache.push_back({ggx, alpha, ior, transmittance, fdr_int});
  }
}

// The directions by reference, copied by component (docs/renderer.md, round 13: by value,
// or copied whole, they moved in 16-byte halves the processor cannot forward from the
// caller's fresh 8-byte stores).
Rgb bsdf_eval(const Bsdf& b, const V3& wi_in, const V3& wo_in) {
  // behind the twosided test, which one-sided BSDFs take anyway
  if (b.twosided && __builtin_expect(b.transmits(), 0)) return transmitter_eval(b, wi_in, wo_in);
  V3 wi{wi_in.x, wi_in.y, wi_in.z}, wo{wo_in.x, wo_in.y, wo_in.z};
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

double bsdf_pdf(const Bsdf& b, const V3& wi_in, const V3& wo_in) {
  if (b.twosided && __builtin_expect(b.transmits(), 0)) return transmitter_pdf(b, wi_in, wo_in);
  V3 wi{wi_in.x, wi_in.y, wi_in.z}, wo{wo_in.x, wo_in.y, wo_in.z};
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

bool bsdf_sample(const Bsdf& b, const V3& wi_in, double u1, double ux, double uy, BsdfSample* out) {
  if (b.twosided && __builtin_expect(b.transmits(), 0))
    return transmitter_sample(b, wi_in, u1, ux, uy, out);
  V3 wi{wi_in.x, wi_in.y, wi_in.z};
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
