// Image files: OpenEXR (float RGB), PFM and 8-bit sRGB PNG; all written atomically.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <stb/stb_image_write.h>

#include <common/array_io.h>

#include "render.h"

namespace nusselt::render {
namespace {

// OpenEXR output stream into memory, so the bytes go through write_file_atomic.
class MemoryOStream : public Imf::OStream {
public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (pos_ + size_t(n) > data_.size()) data_.resize(pos_ + size_t(n));
    std::memcpy(&data_[pos_], c, size_t(n));
    pos_ += size_t(n);
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = size_t(pos); }
  const std::string& data() const { return data_; }

private:
  std::string data_;
  size_t pos_ = 0;
};

void check(const Image& im, const std::string& path) {
  if (im.width <= 0 || im.height <= 0 || im.rgb.size() != size_t(im.width) * size_t(im.height) * 3)
    throw std::runtime_error(path + ": image has inconsistent size");
}

std::string exr_bytes(const Image& im) {
  Imf::Header header(im.width, im.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  const char* names[3] = {"R", "G", "B"};
  for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer fb;
  const size_t xs = 3 * sizeof(float), ys = xs * size_t(im.width);
  for (int c = 0; c < 3; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(im.rgb.data() + c), xs, ys));
  MemoryOStream os;
  {
    Imf::OutputFile file(os, header);
    file.setFrameBuffer(fb);
    file.writePixels(im.height);
  }
  return os.data();
}

std::string pfm_bytes(const Image& im) {
  std::string s = "PF\n" + std::to_string(im.width) + " " + std::to_string(im.height) + "\n-1.0\n";
  const size_t row = size_t(im.width) * 3;
  for (int y = im.height - 1; y >= 0; --y)
    s.append(reinterpret_cast<const char*>(im.rgb.data() + size_t(y) * row), row * sizeof(float));
  return s;
}

unsigned char to_srgb8(float v) {
  double x = std::isfinite(v) ? std::min(1.0, std::max(0.0, double(v))) : 0.0;
  x = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return (unsigned char)std::lround(x * 255);
}

void append_to_string(void* ctx, void* data, int size) {
  static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
}

std::string png_bytes(const Image& im, const std::string& path) {
  std::vector<unsigned char> px(im.rgb.size());
  for (size_t i = 0; i < px.size(); ++i) px[i] = to_srgb8(im.rgb[i]);
  std::string out;
  if (!stbi_write_png_to_func(append_to_string, &out, im.width, im.height, 3, px.data(),
                              im.width * 3))
    throw std::runtime_error(path + ": PNG encoding failed");
  return out;
}

Image read_pfm(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  f >> magic >> w >> h >> scale;
  f.get();
  if (!f || (magic != "PF" && magic != "Pf") || w <= 0 || h <= 0 || scale == 0)
    throw std::runtime_error(path + ": not a PFM file");
  if (long(w) * long(h) > (1L << 26)) throw std::runtime_error(path + ": PFM size out of range");
  const int ch = magic == "PF" ? 3 : 1;
  std::vector<float> data(size_t(w) * size_t(h) * size_t(ch));
  f.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size() * sizeof(float)));
  if (!f) throw std::runtime_error(path + ": truncated PFM file");
  if (scale > 0) { // big-endian
    for (float& v : data) {
      uint32_t u;
      std::memcpy(&u, &v, 4);
      u = __builtin_bswap32(u);
      std::memcpy(&v, &u, 4);
    }
  }
  Image im;
  im.width = w, im.height = h;
  im.rgb.resize(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        im.rgb[(size_t(y) * w + x) * 3 + c] =
            data[(size_t(h - 1 - y) * w + x) * size_t(ch) + size_t(ch == 3 ? c : 0)];
  return im;
}

Image read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    Image im;
    const long w = long(dw.max.x) - dw.min.x + 1, h = long(dw.max.y) - dw.min.y + 1;
    if (w < 1 || h < 1 || w * h > (1L << 26)) // 64 M texels: a damaged header here
      throw std::runtime_error("data window out of range");
    im.width = int(w), im.height = int(h);
    im.rgb.assign(size_t(im.width) * size_t(im.height) * 3, 0.f);
    const char* names[3] = {"R", "G", "B"};
    const bool has_rgb = file.header().channels().findChannel("R") != nullptr;
    const char* gray = file.header().channels().findChannel("Y") ? "Y" : "R";
    Imf::FrameBuffer fb;
    const size_t xs = 3 * sizeof(float), ys = xs * size_t(im.width);
    for (int c = 0; c < 3; ++c) {
      char* base = (char*)(im.rgb.data() + c) - dw.min.x * ptrdiff_t(xs) - dw.min.y * ptrdiff_t(ys);
      fb.insert(has_rgb ? names[c] : gray, Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, 0.0));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return im;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read EXR: " + e.what());
  }
}

} // namespace

void write_image(const std::string& path, const Image& image) {
  check(image, path);
  const std::string ext = file_extension(path);
  std::string bytes;
  if (ext == ".exr") {
    try {
      bytes = exr_bytes(image);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": EXR encoding failed: " + e.what());
    }
  } else if (ext == ".pfm") {
    bytes = pfm_bytes(image);
  } else if (ext == ".png") {
    bytes = png_bytes(image, path);
  } else {
    throw std::runtime_error(path + ": unknown image format '" + ext +
                             "' (use .exr, .pfm or .png)");
  }
  try {
    write_file_atomic(path, bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
}

double rmse(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
    throw std::invalid_argument("rmse: image sizes differ (" + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ")");
  double s = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = double(a.rgb[i]) - double(b.rgb[i]);
    s += d * d;
  }
  return a.rgb.empty() ? 0 : std::sqrt(s / double(a.rgb.size()));
}

double rmse_masked(const Image& a, const Image& ref, double threshold, double* kept) {
  rmse(a, ref); // size check
  const int w = ref.width, h = ref.height;
  std::vector<char> bright(size_t(w) * size_t(h), 0);
  for (size_t i = 0; i < bright.size(); ++i)
    for (int c = 0; c < 3; ++c) bright[i] |= !(ref.rgb[3 * i + size_t(c)] <= threshold);
  double s = 0;
  size_t n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool skip = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && xx < w && yy >= 0 && yy < h) skip |= bright[size_t(yy) * w + xx] != 0;
        }
      if (skip) continue;
      ++n;
      for (int c = 0; c < 3; ++c) {
        const size_t i = (size_t(y) * w + x) * 3 + size_t(c);
        const double d = double(a.rgb[i]) - double(ref.rgb[i]);
        s += d * d;
      }
    }
  if (kept) *kept = bright.empty() ? 0 : double(n) / double(bright.size());
  return n ? std::sqrt(s / double(3 * n)) : 0;
}

double rmse_unmasked(const Image& a, const Image& ref, const std::vector<bool>& mask,
                     double* kept) {
  rmse(a, ref); // size check
  const size_t pixels = size_t(ref.width) * size_t(ref.height);
  if (mask.size() != pixels)
    throw std::invalid_argument("rmse_unmasked: the mask has " + std::to_string(mask.size()) +
                                " entries for " + std::to_string(pixels) + " pixels");
  double s = 0;
  size_t n = 0;
  for (size_t i = 0; i < pixels; ++i) {
    if (mask[i]) continue;
    ++n;
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(a.rgb[3 * i + c]) - double(ref.rgb[3 * i + c]);
      s += d * d;
    }
  }
  if (kept) *kept = pixels ? double(n) / double(pixels) : 0;
  return n ? std::sqrt(s / double(3 * n)) : 0;
}

std::vector<bool> emitter_mask(const std::vector<PixelClass>& cls, int w, int h, int radius) {
  if (cls.size() != size_t(w) * size_t(h))
    throw std::invalid_argument("emitter_mask: the pass has " + std::to_string(cls.size()) +
                                " entries for a " + std::to_string(w) + "x" + std::to_string(h) +
                                " image");
  std::vector<bool> mask(cls.size(), false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (cls[size_t(y) * size_t(w) + size_t(x)] != PixelClass::emitter) continue;
      for (int yy = std::max(0, y - radius); yy <= std::min(h - 1, y + radius); ++yy)
        for (int xx = std::max(0, x - radius); xx <= std::min(w - 1, x + radius); ++xx)
          mask[size_t(yy) * size_t(w) + size_t(xx)] = true;
    }
  return mask;
}

Image read_image(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext == ".exr") return read_exr(path);
  if (ext == ".pfm") return read_pfm(path);
  throw std::runtime_error(path + ": cannot read images of type '" + ext + "' (use .exr or .pfm)");
}

} // namespace nusselt::render
