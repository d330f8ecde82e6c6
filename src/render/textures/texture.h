// Textures of the Mitsuba 3 subset (internal): `bitmap` (bitmap.cpp) and `checkerboard`
// (checkerboard.cpp), looked up at a surface's (u, v) after the texture's `to_uv`. A BSDF
// parameter that is a texture holds its index in Scene::textures (Bsdf::textures); the
// integrator resolves them per hit (resolve_textures), untextured BSDFs pay one branch.
#pragma once
#include <string>
#include <vector>

#include "../geom.h"

namespace nusselt::render {

struct Scene;
struct Bsdf;
struct Shape;
struct Hit;

struct Texture {
  enum class Kind { bitmap, checkerboard } kind = Kind::checkerboard;
  // to_uv: (u, v) -> (a u + b v + c, d u + e v + f)
  double to_uv[6] = {1, 0, 0, 0, 1, 0};
  // bitmap: linear RGB, rows top to bottom (v = 0 is the image's first row, as Mitsuba's)
  int width = 0, height = 0;
  std::vector<float> rgb;
  bool nearest = false; // filter_type nearest (else bilinear)
  enum class Wrap { repeat, mirror, clamp } wrap = Wrap::repeat;
  // checkerboard
  Rgb color0{0.4}, color1{0.2};

  Rgb eval(double u, double v) const;
  Rgb mean() const; // over the unit square of uv (for light power)
};

// Reads an image for a bitmap texture (PNG, JPEG, HDR via stb_image; EXR; PFM) as linear
// RGB: 8- and 16-bit images are sRGB-decoded unless raw. Throws SceneError "where: ..."
// naming the file and what is wrong with it.
void load_bitmap(Texture* t, const std::string& path, bool raw, const std::string& where);
Rgb bitmap_eval(const Texture& t, double u, double v);
Rgb checkerboard_eval(const Texture& t, double u, double v);

// A hit's surface (u, v): meshes interpolate Shape::uvs (0 without), spheres as Mitsuba's
// (phi / 2 pi, theta / pi about the world axes).
void surface_uv(const Shape& shape, const Hit& h, double* u, double* v);
// The same at barycentrics (b1, b2) of triangle t.
void triangle_uv(const Shape& shape, size_t t, double b1, double b2, double* u, double* v);

// The BSDF with its textured parameters evaluated at the hit: a per-thread copy, valid
// until the same thread has resolved three more textured BSDFs.
const Bsdf* resolve_textures(const Scene& s, const Bsdf& b, const Shape& shape, const Hit& h);

} // namespace nusselt::render
