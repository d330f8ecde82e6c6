// Mitsuba's checkerboard: color0 where the fractional parts of u and v lie on the same side
// of 1/2, else color1.
#include <cmath>

#include "texture.h"

namespace nusselt::render {

Rgb checkerboard_eval(const Texture& t, double u, double v) {
  const bool a = u - std::floor(u) > 0.5, b = v - std::floor(v) > 0.5;
  return a == b ? t.color0 : t.color1;
}

} // namespace nusselt::render
