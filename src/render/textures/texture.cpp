// Texture lookups and their resolution into a BSDF at a hit.
#include "texture.h"

#include <algorithm>

#include <cmath>

#include "../accel.h"
#include "../scene.h"

namespace nusselt::render {

Rgb Texture::eval(double u, double v) const {
  const double x = to_uv[0] * u + to_uv[1] * v + to_uv[2];
  const double y = to_uv[3] * u + to_uv[4] * v + to_uv[5];
  return kind == Kind::bitmap ? bitmap_eval(*this, x, y) : checkerboard_eval(*this, x, y);
}

Rgb Texture::mean() const {
  if (kind == Kind::checkerboard) return 0.5 * (color0 + color1);
  Rgb m(0);
  for (size_t i = 0; i + 2 < rgb.size(); i += 3) m += Rgb(rgb[i], rgb[i + 1], rgb[i + 2]);
  return rgb.empty() ? m : m / double(rgb.size() / 3);
}

namespace {
double luminance(Rgb c) { // Mitsuba's, of linear sRGB: a colour texture as a float
  return 0.212671 * c.x + 0.715160 * c.y + 0.072169 * c.z;
}
} // namespace

void triangle_uv(const Shape& sh, size_t t, double b1, double b2, double* u, double* v) {
  if (sh.uvs.empty()) return (void)(*u = 0, *v = 0);
  const auto& a = sh.uvs[sh.indices[3 * t]];
  const auto& b = sh.uvs[sh.indices[3 * t + 1]];
  const auto& c = sh.uvs[sh.indices[3 * t + 2]];
  const double b0 = 1 - b1 - b2;
  *u = b0 * a[0] + b1 * b[0] + b2 * c[0];
  *v = b0 * a[1] + b1 * b[1] + b2 * c[1];
}

namespace {
// Barycentrics (b1, b2) of p in triangle t, from p itself: only textured hits need them, so
// the ray casts do not carry Embree's.
void barycentrics(const Shape& sh, size_t t, V3 p, double* b1, double* b2) {
  const V3 a = sh.positions[sh.indices[3 * t]];
  const V3 e1 = sh.positions[sh.indices[3 * t + 1]] - a,
           e2 = sh.positions[sh.indices[3 * t + 2]] - a;
  const V3 q = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double q1 = dot(q, e1), q2 = dot(q, e2), det = d11 * d22 - d12 * d12;
  *b1 = det > 0 ? (d22 * q1 - d12 * q2) / det : 0;
  *b2 = det > 0 ? (d11 * q2 - d12 * q1) / det : 0;
}
} // namespace

void surface_uv(const Shape& sh, const Hit& h, double* u, double* v) {
  if (sh.kind == Shape::Kind::mesh) {
    if (sh.uvs.empty()) return (void)(*u = 0, *v = 0);
    double b1, b2;
    barycentrics(sh, size_t(h.prim), h.p, &b1, &b2);
    return triangle_uv(sh, size_t(h.prim), b1, b2, u, v);
  }
  const V3 l = (h.p - sh.center) / sh.radius;
  double phi = std::atan2(l.y, l.x);
  if (phi < 0) phi += 2 * kPi;
  *u = phi / (2 * kPi);
  *v = std::acos(std::clamp(l.z, -1.0, 1.0)) / kPi;
}

const Bsdf* resolve_textures(const Scene& s, const Bsdf& b, const Shape& shape, const Hit& h) {
  double u, v;
  surface_uv(shape, h, &u, &v);
  // A ring of copies: the path integrator keeps the previous vertex's BSDF while it shades
  // the next one. A slot that last held the same BSDF needs only the textured fields.
  struct Slot {
    const Bsdf* source = nullptr;
    Bsdf copy;
  };
  thread_local Slot ring[4];
  thread_local unsigned next = 0;
  Slot& slot = ring[next++ & 3];
  if (slot.source != &b) slot.copy = b, slot.source = &b;
  Bsdf& c = slot.copy;
  const BsdfTextures& t = b.textures;
  const auto at = [&](int i) { return s.textures[size_t(i)].eval(u, v); };
  if (t.reflectance >= 0) c.reflectance = at(t.reflectance);
  if (t.diffuse_reflectance >= 0) c.diffuse_reflectance = at(t.diffuse_reflectance);
  if (t.specular_reflectance >= 0) c.specular_reflectance = at(t.specular_reflectance);
  if (t.specular_transmittance >= 0) c.specular_transmittance = at(t.specular_transmittance);
  if (t.alpha >= 0) c.alpha = std::max(1e-4, luminance(at(t.alpha)));
  if (t.opacity >= 0) c.opacity = std::clamp(luminance(at(t.opacity)), 0.0, 1.0);
  return &c;
}

} // namespace nusselt::render
