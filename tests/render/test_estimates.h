// Test helpers: image means over seeds with their standard errors, and their agreement;
// the XML of a sphere light.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <render.h>

namespace nusselt_test {

inline double image_mean(const nusselt::render::Image& im) {
  double m = 0;
  for (float v : im.rgb) m += v;
  return m / double(im.rgb.size());
}

struct Estimate {
  double mean = 0, se = 0;
};
// The image mean over seeds first_seed, first_seed + 1, ...: mean and standard error.
inline Estimate mean_over_seeds(const nusselt::render::Scene& s, nusselt::render::RenderOptions o,
                                int seeds, uint64_t first_seed = 2000) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < seeds; ++i) {
    o.seed = first_seed + uint64_t(i);
    const double m = image_mean(nusselt::render::render(s, o).image);
    sum += m, sum2 += m * m;
  }
  Estimate e;
  e.mean = sum / seeds;
  e.se = std::sqrt(std::max(0.0, sum2 / seeds - e.mean * e.mean) / (seeds - 1));
  return e;
}

// Two independent estimates agree: |a - b| < 4.5 standard errors.
inline void expect_agree(const Estimate& a, const Estimate& b, const std::string& what) {
  const double z = std::abs(a.mean - b.mean) / std::sqrt(a.se * a.se + b.se * b.se + 1e-300);
  EXPECT_LT(z, 4.5) << what << ": " << a.mean << " +- " << a.se << " vs " << b.mean << " +- "
                    << b.se;
}

// A sphere light of centre (x, y, z), radius r and grey radiance L.
inline std::string sphere_light_xml(double x, double y, double z, double r, double L) {
  char b[400];
  std::snprintf(b, sizeof b,
                "<shape type=\"sphere\"><point name=\"center\" x=\"%.17g\" y=\"%.17g\" "
                "z=\"%.17g\"/><float name=\"radius\" value=\"%.17g\"/><emitter type=\"area\">"
                "<rgb name=\"radiance\" value=\"%.17g\"/></emitter></shape>",
                x, y, z, r, L);
  return b;
}

} // namespace nusselt_test
