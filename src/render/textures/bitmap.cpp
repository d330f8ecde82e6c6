// Mitsuba's bitmap texture: the image as linear RGB, looked up bilinearly (texel centres at
// half-integers) or at the nearest texel, outside [0, 1]^2 repeated, mirrored or clamped.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>

#include <stb/stb_image.h>

#include "../render.h"
#include "texture.h"

namespace nusselt::render {
namespace {

// 32 M texels (8192 x 4096): larger headers are refused (12 bytes a texel here, and stb's own
// buffer), so that a lying header costs no more than ~0.8 GB
constexpr long kMaxTexels = 1L << 25;

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot);
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// stb_image's HDR reader takes a missing byte for a zero: reading through callbacks shows
// it asking for bytes after the end, which a complete file never makes it do.
struct HdrReader {
  const stbi_uc* data;
  size_t size, pos = 0;
  bool starved = false;
  static int read(void* user, char* out, int n) {
    auto* r = static_cast<HdrReader*>(user);
    const size_t k = std::min(size_t(n), r->size - r->pos);
    if (k == 0) r->starved = true;
    std::copy(r->data + r->pos, r->data + r->pos + k, out);
    r->pos += k;
    return int(k);
  }
  static void skip(void* user, int n) {
    auto* r = static_cast<HdrReader*>(user);
    r->pos = std::min(r->size, size_t(std::max(0L, long(r->pos) + n)));
  }
  static int eof(void* user) {
    auto* r = static_cast<HdrReader*>(user);
    return r->pos >= r->size;
  }
};

enum class HdrRuns { ok, truncated, corrupt };

// Walks the scanlines of a Radiance HDR as stb decodes them, before stb does: Debian's
// stb_image loops for ever on a literal run of length 0, which is also what it reads past
// the end of a truncated file (missing bytes read as 0), and decodes zeros for seconds
// under a lying header. stb reads scanlines of 8 to 32767 texels run-length encoded, others
// (and every scanline from the first that is not encoded) flat, 4 bytes a texel.
HdrRuns check_hdr_runs(const std::string& b, int w, int h) {
  size_t pos = b.find("\n\n");
  if (pos == std::string::npos || (pos = b.find('\n', pos + 2)) == std::string::npos)
    return HdrRuns::truncated;
  ++pos; // the first scanline, after the resolution line
  const auto flat_rest = [&](int y) {
    return b.size() - pos >= 4 * size_t(w) * size_t(h - y) ? HdrRuns::ok : HdrRuns::truncated;
  };
  if (w < 8 || w >= 32768) return flat_rest(0);
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(b[i]); };
  for (int y = 0; y < h; ++y) {
    if (pos + 4 > b.size()) return HdrRuns::truncated;
    if (byte(pos) != 2 || byte(pos + 1) != 2 || (byte(pos + 2) & 0x80)) return flat_rest(y);
    if (((byte(pos + 2) << 8) | byte(pos + 3)) != w) return HdrRuns::ok; // stb's own error
    pos += 4;
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < w;) {
        if (pos >= b.size()) return HdrRuns::truncated;
        int count = byte(pos++);
        const bool run = count > 128;
        if (run) count -= 128;
        if (count == 0) return HdrRuns::corrupt;
        if (count > w - i) return HdrRuns::ok; // stb's own error
        pos += run ? 1 : size_t(count);
        i += count;
      }
  }
  return HdrRuns::ok;
}

// The formats the docs promise (PNG, JPEG, Radiance HDR), by their signatures: stb reads
// others too (PNM, BMP, TGA, ...), and its 16-bit PNM path returned fewer bytes than asked.
bool known_stb_format(const std::string& b) {
  return b.rfind("\x89PNG\r\n\x1a\n", 0) == 0 || b.rfind("\xff\xd8\xff", 0) == 0 ||
         b.rfind("#?RADIANCE", 0) == 0 || b.rfind("#?RGBE", 0) == 0;
}

float* load_hdr(const stbi_uc* data, size_t len, int* w, int* h, int* ch, bool* truncated) {
  HdrReader r{data, len};
  const stbi_io_callbacks io{HdrReader::read, HdrReader::skip, HdrReader::eof};
  float* px = stbi_loadf_from_callbacks(&io, &r, w, h, ch, 3);
  *truncated = r.starved;
  return px;
}

// PNG, JPEG, HDR (and what else stb_image reads): 8- and 16-bit data sRGB-decoded unless
// raw, HDR as stored; grey images replicated, alpha dropped.
void load_with_stb(Texture* t, const std::string& path, bool raw, const std::string& where) {
  const auto fail = [&](const std::string& why) {
    throw SceneError(where + ": cannot read image '" + path + "': " + why);
  };
  std::ifstream f(path, std::ios::binary);
  if (!f) fail("cannot open it");
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.empty()) fail("empty file");
  if (bytes.size() > size_t(1) << 31) fail("file too large");
  if (!known_stb_format(bytes)) fail("not a PNG, JPEG or Radiance HDR file");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = int(bytes.size());
  int w = 0, h = 0, ch = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &ch))
    fail(std::string("not a supported image (") + stbi_failure_reason() + ")");
  if (w < 1 || h < 1 || long(w) * long(h) > kMaxTexels)
    fail("image size " + std::to_string(w) + " x " + std::to_string(h) +
         " out of range (at most 32 M texels)");
  const bool hdr = stbi_is_hdr_from_memory(data, len);
  const bool wide = stbi_is_16_bit_from_memory(data, len);
  std::unique_ptr<void, void (*)(void*)> pixels(nullptr, stbi_image_free);
  bool truncated = false;
  if (hdr) {
    const HdrRuns runs = check_hdr_runs(bytes, w, h);
    if (runs == HdrRuns::truncated) fail("truncated image");
    if (runs == HdrRuns::corrupt) fail("corrupt run-length data (a run of length 0)");
  }
  if (hdr)
    pixels.reset(load_hdr(data, bytes.size(), &w, &h, &ch, &truncated));
  else if (wide)
    pixels.reset(stbi_load_16_from_memory(data, len, &w, &h, &ch, 3));
  else
    pixels.reset(stbi_load_from_memory(data, len, &w, &h, &ch, 3));
  if (!pixels) fail(std::string("corrupt image (") + stbi_failure_reason() + ")");
  if (truncated) fail("truncated image");
  t->width = w, t->height = h;
  t->rgb.resize(size_t(w) * size_t(h) * 3);
  for (size_t i = 0; i < t->rgb.size(); ++i) {
    double v;
    if (hdr)
      v = static_cast<const float*>(pixels.get())[i];
    else if (wide)
      v = static_cast<const uint16_t*>(pixels.get())[i] / 65535.0;
    else
      v = static_cast<const stbi_uc*>(pixels.get())[i] / 255.0;
    if (!hdr && !raw) v = srgb_to_linear(v);
    t->rgb[i] = float(v);
  }
}

// The texel index for a wrapped integer coordinate.
int wrap(Texture::Wrap mode, long i, int n) {
  switch (mode) {
  case Texture::Wrap::repeat:
    return int(((i % n) + n) % n);
  case Texture::Wrap::clamp:
    return int(std::clamp(i, 0L, long(n) - 1));
  default: {
    const long m = ((i % (2L * n)) + 2L * n) % (2L * n);
    return int(m < n ? m : 2L * n - 1 - m);
  }
  }
}

// u brought into a bounded range that the wrap mode maps the same way (no integer overflow).
double reduce(Texture::Wrap mode, double u) {
  if (mode == Texture::Wrap::clamp) return std::clamp(u, -1.0, 2.0);
  const double period = mode == Texture::Wrap::repeat ? 1 : 2;
  return u - period * std::floor(u / period);
}

Rgb texel(const Texture& t, long x, long y) {
  const size_t i =
      (size_t(wrap(t.wrap, y, t.height)) * size_t(t.width) + size_t(wrap(t.wrap, x, t.width))) * 3;
  return {t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]};
}

} // namespace

void load_bitmap(Texture* t, const std::string& path, bool raw, const std::string& where) {
  t->kind = Texture::Kind::bitmap;
  const std::string ext = lower_extension(path);
  if (ext != ".exr" && ext != ".pfm") return load_with_stb(t, path, raw, where);
  Image im;
  try {
    im = read_image(path); // linear already
  } catch (const std::exception& e) {
    throw SceneError(where + ": " + e.what());
  }
  t->width = im.width, t->height = im.height, t->rgb = std::move(im.rgb);
  for (float v : t->rgb)
    if (!std::isfinite(v)) throw SceneError(where + ": image '" + path + "' has non-finite texels");
}

Rgb bitmap_eval(const Texture& t, double u, double v) {
  if (!(std::isfinite(u) && std::isfinite(v))) return Rgb(0);
  u = reduce(t.wrap, u), v = reduce(t.wrap, v);
  if (t.nearest) return texel(t, long(std::floor(u * t.width)), long(std::floor(v * t.height)));
  const double x = u * t.width - 0.5, y = v * t.height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  const long ix = long(x0), iy = long(y0);
  return (1 - fy) * ((1 - fx) * texel(t, ix, iy) + fx * texel(t, ix + 1, iy)) +
         fy * ((1 - fx) * texel(t, ix, iy + 1) + fx * texel(t, ix + 1, iy + 1));
}

} // namespace nusselt::render
