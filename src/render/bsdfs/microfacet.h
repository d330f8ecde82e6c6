// Isotropic microfacet distributions, GGX (Trowbridge-Reitz) or Beckmann, in the local
// shading frame (internal; defined in bsdf.cpp, visible-normal sampling in microfacet.cpp).
#pragma once
#include "../geom.h"

namespace nusselt::render {

// D(m); 0 for m below the surface.
double md_D(bool ggx, double a, V3 m);
// Smith's masking of v by facets m (Mitsuba's rational fit for Beckmann); 0 when v sees m's
// back.
double md_G1(bool ggx, double a, V3 v, V3 m);
// m with density D(m) cos(theta_m).
V3 md_sample(bool ggx, double a, double u1, double u2);
// m among the normals visible from v (v.z > 0), with density G1(v, m) <v, m> D(m) / v.z.
V3 md_sample_visible(bool ggx, double a, V3 v, double u1, double u2);
double md_pdf_visible(bool ggx, double a, V3 v, V3 m);

} // namespace nusselt::render
