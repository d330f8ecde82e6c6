// BSDFs of the Mitsuba 3 subset, evaluated in the local shading frame (z = normal).
// wi points towards the viewer, wo towards the light; eval() includes cos(theta_o).
#pragma once
#include <array>

#include "geom.h"

namespace nusselt::render {

// Parameters given as textures: indices into Scene::textures (-1: the constant value).
struct BsdfTextures {
  int reflectance = -1, diffuse_reflectance = -1, specular_reflectance = -1;
  int specular_transmittance = -1, alpha = -1, opacity = -1;
};

struct Bsdf {
  enum class Kind {
    diffuse,
    conductor,
    roughconductor,
    plastic,
    roughplastic,
    null,
    dielectric,     // bsdfs/dielectric.cpp, these three
    thindielectric, //
    roughdielectric //
  };
  Kind kind = Kind::diffuse;
  bool twosided = false;           // shades both sides: the twosided wrapper, and every transmitter
  Rgb reflectance{0.5};            // diffuse
  Rgb eta{0.0}, k{1.0};            // conductors (complex index of refraction)
  Rgb specular_reflectance{1.0};   // conductors, plastics
  Rgb diffuse_reflectance{0.5};    // plastics
  Rgb specular_transmittance{1.0}; // dielectrics
  double alpha = 0.1;              // rough*: microfacet roughness
  bool ggx = true;                 // rough*: GGX (else Beckmann)
  double ior = 1.49 / 1.000277;    // plastics, dielectrics: int_ior / ext_ior
  bool sample_visible = true;      // roughdielectric: sample the visible normals
  bool nonlinear = false;          // plastics
  // Derived by finalize(), as Mitsuba 3 defines them (docs/renderer.md, "Materials"):
  double fdr_int = 0;       // plastics: internal reflectance of the diffuse light (smooth:
                            // Egan-Hilgeman fit; rough: 2 mean(mu R_int(mu)) over the table)
  double spec_weight = 0.5; // plastics: specular sampling weight
  // roughplastic: transmittance of the rough interface from outside, T(mu) at
  // mu = max(1e-6, k / 63), interpolated linearly in mu
  static constexpr int kTransmittanceRes = 64;
  std::array<double, kTransmittanceRes> transmittance{};
  BsdfTextures textures;
  bool textured = false; // any of them (make_shading then resolves them at the hit)
  bool special = false;  // textured or transmits(): shaded out of line (set by finalize)
  void finalize();       // computes the derived members
  // Only delta lobes (no light-sampling contribution at all).
  bool pure_delta() const {
    return kind == Kind::conductor || kind == Kind::dielectric || kind == Kind::thindielectric;
  }
  // Scatters into both hemispheres: shaded in the frame of the geometric normal (wi.z < 0
  // from the inside); finalize() makes it twosided, no twosided wrapper may hold it.
  bool transmits() const { return transmitter; }
  bool transmitter = false; // a dielectric or masked (set by finalize and the mask parser)
  // mask (bsdfs/mask.cpp): this BSDF with `opacity`; the rest passes straight through.
  bool masked = false;
  double opacity = 1;
  bool inner_twosided = false; // masked: whether the BSDF under the mask is twosided
};

struct BsdfSample {
  V3 wo;
  Rgb weight; // eval * cos / pdf (for delta lobes: the lobe's albedo over its selection pdf)
  double pdf = 0;
  bool delta = false;
};

// f(wi, wo) cos(theta_o); 0 for delta lobes.
Rgb bsdf_eval(const Bsdf& b, const V3& wi, const V3& wo);
// Solid-angle pdf of bsdf_sample() producing wo (non-delta part).
double bsdf_pdf(const Bsdf& b, const V3& wi, const V3& wo);
// u1 selects the lobe, u2 the direction. Returns false when nothing was sampled.
bool bsdf_sample(const Bsdf& b, const V3& wi, double u1, double u2x, double u2y, BsdfSample* out);

double fresnel_dielectric(double cos_i, double eta);
// Directional albedos of a rough dielectric interface (relative index eta, light arriving
// from the side the normal points to, at cos(theta) = mu): the microfacet reflection and
// the transmission, each with Smith masking of the outgoing direction.
double rough_interface_reflectance(const Bsdf& b, double mu, double eta);
double rough_interface_transmittance(const Bsdf& b, double mu, double eta);
// Linear interpolation in Bsdf::transmittance.
double rough_transmittance(const Bsdf& b, double mu);
Rgb fresnel_conductor(double cos_i, Rgb eta, Rgb k);

} // namespace nusselt::render
