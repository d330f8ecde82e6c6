// Mitsuba's mask (internal): a BSDF seen with probability `opacity`; otherwise the light
// passes straight through (a delta transmission of weight 1). The transmitters' entry
// points, which bsdf.cpp calls for every BSDF with transmits().
#pragma once
#include "../bsdf.h"

namespace nusselt::render {

Rgb transmitter_eval(const Bsdf& b, const V3& wi, const V3& wo);
double transmitter_pdf(const Bsdf& b, const V3& wi, const V3& wo);
bool transmitter_sample(const Bsdf& b, const V3& wi, double u1, double ux, double uy,
                        BsdfSample* out);

} // namespace nusselt::render
