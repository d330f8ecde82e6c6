// The dielectric BSDFs of Mitsuba 3 (internal; bsdf.cpp dispatches to them): `dielectric`
// (a smooth interface), `thindielectric` (a thin slab, both its interfaces and the light
// bouncing between them) and `roughdielectric` (a microfacet interface, Walter et al. 2007).
// wi.z < 0: the viewer is inside (b.ior is int_ior / ext_ior, the normal points outside).
// Radiance transport: refraction scales by (eta_i / eta_t)^2.
#pragma once
#include "../bsdf.h"

namespace nusselt::render {

// Mitsuba's Fresnel term for a wave arriving at cos(theta_i) (its sign telling the side)
// on an interface of relative index eta (inside over outside).
struct Refraction {
  double F;      // reflectance
  double cos_t;  // cos(theta_t), of the opposite sign (0 under total internal reflection)
  double eta_it; // eta_t / eta_i
  double eta_ti; // eta_i / eta_t
};
Refraction fresnel_refraction(double cos_i, double eta);

// All three kinds (the smooth ones: 0, their lobes are deltas).
Rgb dielectric_eval(const Bsdf& b, const V3& wi, const V3& wo);
double dielectric_pdf(const Bsdf& b, const V3& wi, const V3& wo);
bool dielectric_sample(const Bsdf& b, const V3& wi, double u1, double ux, double uy,
                       BsdfSample* out);

} // namespace nusselt::render
