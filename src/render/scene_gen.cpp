// The many-lights scene generator (scene_gen.h).
#include "scene_gen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nusselt::render {
namespace {

// splitmix64: a fixed stream per seed, the same on every platform.
class Stream {
public:
  explicit Stream(uint64_t seed) : s_(seed) {}
  double uniform(double lo, double hi) {
    s_ += 0x9E3779B97F4A7C15ULL;
    uint64_t z = s_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * (double(z >> 11) * 0x1p-53);
  }

private:
  uint64_t s_;
};

void append(std::string* out, const char* fmt, double a, double b, double c, double d, double e,
            double f, double g) {
  char line[512];
  std::snprintf(line, sizeof line, fmt, a, b, c, d, e, f, g);
  *out += line;
}

} // namespace

std::string many_lights_scene_xml(int count, uint64_t seed, bool sun) {
  const int n = std::max(0, count);
  const double half = std::max(5.0, 0.5 * std::sqrt(double(n)));
  std::string x = R"(<scene version="3.0.0">
  <default name="spp" value="4"/>
  <default name="width" value="160"/>
  <default name="height" value="120"/>
  <integrator type="direct"/>
  <sensor type="perspective">
    <float name="fov" value="50"/>
    <transform name="to_world"><lookat origin="0, -7, 6" target="0, 0, 0" up="0, 0, 1"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm"><integer name="width" value="$width"/><integer name="height" value="$height"/>
      <rfilter type="box"/></film>
  </sensor>
)";
  append(&x,
         "  <shape type=\"rectangle\"><transform name=\"to_world\"><scale x=\"%.6g\" y=\"%.6g\" "
         "z=\"1\"/></transform>\n    <bsdf type=\"diffuse\"><rgb name=\"reflectance\" "
         "value=\"0.5\"/></bsdf></shape>\n",
         half, half, 0, 0, 0, 0, 0);
  Stream rng(seed * 0x2545F4914F6CDD1DULL + 1);
  const double boxes[4][4] = {{-2.0, 1.0, 0.6, 0.6},
                              {1.5, -0.5, 0.4, 1.0},
                              {0.3, 2.2, 0.8, 0.3},
                              {-1.2, -1.8, 0.3, 0.5}}; // x, y, half width, half height
  for (const auto& b : boxes)
    append(&x,
           "  <shape type=\"cube\"><transform name=\"to_world\"><scale x=\"%.6g\" y=\"%.6g\" "
           "z=\"%.6g\"/><translate x=\"%.6g\" y=\"%.6g\" z=\"%.6g\"/></transform>\n    <bsdf "
           "type=\"diffuse\"><rgb name=\"reflectance\" value=\"0.6\"/></bsdf></shape>\n",
           b[2], b[2], b[3], b[0], b[1], b[3], 0);
  for (int i = 0; i < n; ++i) {
    const double px = rng.uniform(-half, half), py = rng.uniform(-half, half);
    const double pz = rng.uniform(0.5, 3.0), r = rng.uniform(0.05, 0.3);
    const double L = rng.uniform(5, 15);
    const double cr = rng.uniform(0.2, 1), cg = rng.uniform(0.2, 1), cb = rng.uniform(0.2, 1);
    char line[400];
    std::snprintf(line, sizeof line,
                  "  <shape type=\"sphere\"><point name=\"center\" x=\"%.6g\" y=\"%.6g\" "
                  "z=\"%.6g\"/><float name=\"radius\" value=\"%.4g\"/><emitter type=\"area\"><rgb "
                  "name=\"radiance\" value=\"%.4g, %.4g, %.4g\"/></emitter></shape>\n",
                  px, py, pz, r, L * cr, L * cg, L * cb);
    x += line;
  }
  if (sun)
    x += "  <emitter type=\"directional\"><vector name=\"direction\" x=\"-0.4\" y=\"0.3\" "
         "z=\"-1\"/>\n    <rgb name=\"irradiance\" value=\"1.5, 1.4, 1.2\"/><float name=\"angle\" "
         "value=\"0.53\"/></emitter>\n";
  x += "</scene>\n";
  return x;
}

} // namespace nusselt::render
