// Textures: the bitmap lookup (filters, wrap modes, sRGB decoding, raw) on images written
// here, the checkerboard rule, and a textured diffuse plane under a constant environment,
// whose every pixel is the texture's value at the point it sees (uv from the rectangle's
// own parametrisation, computed here).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <render.h>
#include <textures/texture.h>

#include "test_scenes.h"

namespace nr = nusselt::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

double srgb_decode(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double srgb_encode(double v) { // what write_image's PNG stores, before rounding
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

// A 4 x 2 image, texel (x, y) = (x / 4 + 0.1, y / 2 + 0.2, 0.5), written as `ext`.
std::string write_test_image(const std::string& ext) {
  nr::Image im;
  im.width = 4, im.height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (float v : {float(x / 4.0 + 0.1), float(y / 2.0 + 0.2), 0.5f}) im.rgb.push_back(v);
  const std::string path = ::testing::TempDir() + "/nusselt_tex" + ext;
  nr::write_image(path, im);
  return path;
}

nr::Rgb texel(int x, int y) {
  return {x / 4.0 + 0.1, y / 2.0 + 0.2, 0.5};
}

TEST(Bitmap, NearestAndBilinearWithWrapModes) {
  nr::Texture t;
  nr::load_bitmap(&t, write_test_image(".pfm"), false, "test");
  ASSERT_EQ(t.width, 4);
  ASSERT_EQ(t.height, 2);
  t.nearest = true;
  // v = 0 is the image's first row (PFM stores rows bottom-up; read_image turns them)
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const nr::Rgb c = t.eval((x + 0.3) / 4, (y + 0.6) / 2), e = texel(x, y);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], e[k], 1e-6);
    }
  t.nearest = false;
  // bilinear: texel centres at half-integers; between two centres, their mean
  const nr::Rgb mid = t.eval(2.0 / 4, 0.25), e = 0.5 * (texel(1, 0) + texel(2, 0));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k], e[k], 1e-6);
  // repeat: u + 1 is u; across the seam, texel 3 blends with texel 0
  const nr::Rgb seam = t.eval(1.0, 0.25), es = 0.5 * (texel(3, 0) + texel(0, 0));
  EXPECT_NEAR(seam[0], es[0], 1e-6);
  EXPECT_NEAR(t.eval(1.3, 0.25)[0], t.eval(0.3, 0.25)[0], 1e-12);
  t.wrap = nr::Texture::Wrap::mirror;
  EXPECT_NEAR(t.eval(1.3, 0.25)[0], t.eval(0.7, 0.25)[0], 1e-12);
  EXPECT_NEAR(t.eval(-0.2, 0.25)[0], t.eval(0.2, 0.25)[0], 1e-12);
  t.wrap = nr::Texture::Wrap::clamp;
  EXPECT_NEAR(t.eval(1.7, 0.25)[0], texel(3, 0)[0], 1e-6);
  EXPECT_NEAR(t.eval(-3, 0.25)[0], texel(0, 0)[0], 1e-6);
  // to_uv: u scaled by 2
  t.wrap = nr::Texture::Wrap::repeat, t.nearest = true, t.to_uv[0] = 2;
  EXPECT_NEAR(t.eval(0.3 / 4, 0.25)[0], texel(0, 0)[0], 1e-6);
  EXPECT_NEAR(t.eval(0.6 / 4, 0.25)[0], texel(1, 0)[0], 1e-6);
}

// 8-bit PNG: sRGB-decoded (Mitsuba's RGB variants), or the stored code / 255 with raw.
TEST(Bitmap, PngIsSrgbDecodedUnlessRaw) {
  const std::string png = write_test_image(".png");
  nr::Texture lin, raw;
  nr::load_bitmap(&lin, png, false, "test");
  nr::load_bitmap(&raw, png, true, "test");
  lin.nearest = raw.nearest = true;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const double u = (x + 0.5) / 4, v = (y + 0.5) / 2;
      for (int k = 0; k < 3; ++k) {
        const double code = std::round(255 * srgb_encode(texel(x, y)[k])) / 255;
        EXPECT_NEAR(raw.eval(u, v)[k], code, 1e-6);
        EXPECT_NEAR(lin.eval(u, v)[k], srgb_decode(code), 1e-6);
      }
    }
}

TEST(Bitmap, BadFilesNameTheProblem) {
  const std::string path = ::testing::TempDir() + "/nusselt_bad.png";
  const std::string good = write_test_image(".png");
  std::FILE* in = std::fopen(good.c_str(), "rb");
  ASSERT_TRUE(in);
  char head[60];
  const size_t n = std::fread(head, 1, sizeof head, in);
  std::fclose(in);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(out);
  std::fwrite(head, 1, n, out); // a truncated PNG
  std::fclose(out);
  nr::Texture t;
  try {
    nr::load_bitmap(&t, path, false, "scene.xml:7");
    FAIL() << "no error";
  } catch (const nr::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.xml:7: cannot read image"), std::string::npos)
        << e.what();
  }
}

// The bytes written to path must be refused with `why` in the message.
void expect_refused(const std::string& name, const std::string& bytes, const std::string& why) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::FILE* out = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(out);
  std::fwrite(bytes.data(), 1, bytes.size(), out);
  std::fclose(out);
  nr::Texture t;
  try {
    nr::load_bitmap(&t, path, false, "scene.xml:3");
    FAIL() << name << ": no error";
  } catch (const nr::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

// Fuzzer findings: Debian's stb_image loops for ever on a zero-length literal run in an
// HDR scanline (and on the zeros it reads past a truncated one), and its 16-bit PNM path
// overran its buffer; both are refused before stb decodes.
TEST(Bitmap, HdrRunOfLengthZeroAndOtherFormatsAreRefused) {
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 16\n";
  std::string zero_run = header + std::string("\x02\x02\x00\x10", 4);
  zero_run += std::string(1, '\x00') + std::string(60, '\x01');
  expect_refused("zero_run.hdr", zero_run, "run of length 0");
  std::string cut = header + std::string("\x02\x02\x00\x10", 4) + "\x90\x01\x90";
  cut += std::string(40, '\x01');
  expect_refused("cut_rle.hdr", cut, "truncated image");
  expect_refused("image.pgm", "P5\n4 4\n65535\n" + std::string(32, '\x07'),
                 "not a PNG, JPEG or Radiance HDR file");
}

TEST(Checkerboard, Mitsubas_rule) {
  nr::Texture t;
  t.color0 = nr::Rgb(1), t.color1 = nr::Rgb(0);
  EXPECT_EQ(t.eval(0.2, 0.3)[0], 1);
  EXPECT_EQ(t.eval(0.7, 0.8)[0], 1);
  EXPECT_EQ(t.eval(0.7, 0.3)[0], 0);
  EXPECT_EQ(t.eval(-0.2, 0.3)[0], 0); // -0.2 is 0.8 in the repeated square
}

// The checker value that pixel (x, y) of the 24 x 16 view from (0, 0, 4) sees on the plane
// z = 0 through a [-5, 5]^2 parametrisation ((x / 5 + 1) / 2, (y / 5 + 1) / 2), to_uv (3, 2);
// false on a checker edge.
bool checker_seen(int x, int y, const double c0[3], const double c1[3], double out[3]) {
  const double tx = std::tan(20 * kPi / 180), ty = tx * 16 / 24;
  const double px = 4 * (2 * (x + 0.5) / 24 - 1) * tx, py = 4 * (1 - 2 * (y + 0.5) / 16) * ty;
  const double u = 3 * (px / 5 + 1) / 2, v = 2 * (py / 5 + 1) / 2;
  const double fu = u - std::floor(u), fv = v - std::floor(v);
  if (std::abs(fu - 0.5) < 1e-3 || std::abs(fv - 0.5) < 1e-3 || fu < 1e-3 || fv < 1e-3)
    return false;
  const bool first = (fu > 0.5) == (fv > 0.5);
  for (int k = 0; k < 3; ++k) out[k] = first ? c0[k] : c1[k];
  return true;
}

const std::string kCamera = nusselt_test::sensor_xml("0, 0, 4", "0, 1, 0", 40, 1, 24, 16) + R"(
  <texture type="checkerboard" id="checks">
    <rgb name="color0" value="0.8, 0.6, 0.4"/><rgb name="color1" value="0.1, 0.2, 0.3"/>
    <transform name="to_uv"><scale x="3" y="2"/></transform>
  </texture>)";

void expect_checker_image(const std::string& body, const std::string& name) {
  const std::string xml = std::string("<scene version=\"3.0.0\"><integrator type=\"direct\"/>") +
                          kCamera + body + "</scene>";
  const auto scene = nr::load_scene_string(xml, name, {}, ::testing::TempDir());
  nr::RenderOptions o;
  o.pixel_centers = true;
  const nr::Image im = nr::render(*scene, o).image;
  const double c0[3] = {0.8, 0.6, 0.4}, c1[3] = {0.1, 0.2, 0.3};
  int checked = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      double e[3];
      if (!checker_seen(x, y, c0, c1, e)) continue;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(im.rgb[size_t(y * 24 + x) * 3 + size_t(k)], e[k], 1e-5)
            << name << " " << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 300) << name;
}

// A checkerboard on a diffuse rectangle under a constant environment of radiance 1 seen
// from above: each pixel centre shows the texture at its point exactly (cosine-weighted
// environment samples of a diffuse surface carry its albedo).
TEST(Textured, DiffusePlaneShowsTheTexture) {
  expect_checker_image(R"(<shape type="rectangle">
    <transform name="to_world"><scale value="5"/></transform>
    <bsdf type="diffuse"><ref name="reflectance" id="checks"/></bsdf></shape>
  <emitter type="constant"/>)",
                       "textured_plane.xml");
}

// The same texture as an area light's radiance, seen directly.
TEST(Textured, AreaEmitterRadiance) {
  expect_checker_image(R"(<shape type="rectangle">
    <transform name="to_world"><scale value="5"/></transform>
    <emitter type="area"><ref name="radiance" id="checks"/></emitter></shape>)",
                       "textured_emitter.xml");
}

// An OBJ quad with the rectangle's uvs written as OBJ stores them (v up: Mitsuba flips v on
// loading) shows the same image; its vertices are shared by the two triangles with uvs.
TEST(Textured, ObjUvsAreFlippedAsMitsubas) {
  std::FILE* f = std::fopen((::testing::TempDir() + "/nusselt_quad.obj").c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("v -5 -5 0\nv 5 -5 0\nv 5 5 0\nv -5 5 0\n"
             "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\n"
             "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n",
             f);
  std::fclose(f);
  expect_checker_image(R"(<shape type="obj"><string name="filename" value="nusselt_quad.obj"/>
    <bsdf type="diffuse"><ref name="reflectance" id="checks"/></bsdf></shape>
  <emitter type="constant"/>)",
                       "textured_obj.xml");
}

} // namespace
