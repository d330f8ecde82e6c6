// BSDFs of the Mitsuba 3 subset, evaluated in the local shading frame (z = normal).
// wi points towards the viewer, wo towards the light; eval() includes cos(theta_o).
#pragma once
#include "geom.h"

namespace nusselt::render {

struct Bsdf {
  enum class Kind { diffuse, conductor, roughconductor, plastic, roughplastic, null };
  Kind kind = Kind::diffuse;
  bool twosided = false;
  Rgb reflectance{0.5};          // diffuse
  Rgb eta{0.0}, k{1.0};          // conductors (complex index of refraction)
  Rgb specular_reflectance{1.0}; // conductors, plastics
  Rgb diffuse_reflectance{0.5};  // plastics
  double alpha = 0.1;            // rough*: microfacet roughness
  bool ggx = true;               // rough*: GGX (else Beckmann)
  double ior = 1.49 / 1.000277;  // plastics: int_ior / ext_ior
  bool nonlinear = false;        // plastics
  double fdr_int = 0;            // plastics: internal diffuse Fresnel reflectance (derived)
  double spec_weight = 0.5;      // plastics: specular sampling weight (derived)
  void finalize();               // computes the derived members
  // Only delta lobes (no light-sampling contribution at all).
  bool pure_delta() const { return kind == Kind::conductor; }
};

struct BsdfSample {
  V3 wo;
  Rgb weight; // eval * cos / pdf (for delta lobes: the lobe's albedo over its selection pdf)
  double pdf = 0;
  bool delta = false;
};

// f(wi, wo) cos(theta_o); 0 for delta lobes.
Rgb bsdf_eval(const Bsdf& b, V3 wi, V3 wo);
// Solid-angle pdf of bsdf_sample() producing wo (non-delta part).
double bsdf_pdf(const Bsdf& b, V3 wi, V3 wo);
// u1 selects the lobe, u2 the direction. Returns false when nothing was sampled.
bool bsdf_sample(const Bsdf& b, V3 wi, double u1, double u2x, double u2y, BsdfSample* out);

double fresnel_dielectric(double cos_i, double eta);
Rgb fresnel_conductor(double cos_i, Rgb eta, Rgb k);

} // namespace nusselt::render
