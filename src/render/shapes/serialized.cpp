// Mitsuba's serialized meshes: per mesh a 0x041C format word and a version (3 or 4), then a
// zlib stream of flags, (v4) a name, the vertex and triangle counts (64 bit), positions,
// normals, UVs and colours (float or double) and uint32 indices; at the file's end the
// meshes' offsets (64 bit in v4, 32 bit in v3) and their count (32 bit). Little endian.
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "mesh_data.h"

namespace nusselt::render {
namespace {

constexpr uint16_t kFormat = 0x041C;
enum Flags : uint32_t {
  kNormals = 0x0001,
  kUvs = 0x0002,
  kColors = 0x0008,
  kSingle = 0x1000,
  kDouble = 0x2000
};
constexpr uint64_t kMaxRatio = 1100; // deflate expands at most ~1032:1

struct Error {
  std::string msg;
};

template <class T>
T load_le(const std::string& b, size_t at) {
  if (at > b.size() || b.size() - at < sizeof(T)) throw Error{"truncated file"};
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, b.data() + at, sizeof(T));
  T v = 0;
  for (size_t i = 0; i < sizeof(T); ++i) v |= T(T(raw[i]) << (8 * i));
  return v;
}

// The inflated stream, pulled on demand; never more than the compressed bytes allow.
class Inflater {
public:
  Inflater(const std::string& b, size_t at) {
    std::memset(&z_, 0, sizeof(z_));
    if (inflateInit(&z_) != Z_OK) throw Error{"zlib cannot start"};
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(b.data() + at));
    z_.avail_in = uInt(std::min<size_t>(b.size() - at, 0x7fffffff));
    compressed_ = z_.avail_in;
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
  // The most bytes this stream can still produce (a bound for counts).
  uint64_t max_output() const { return uint64_t(compressed_) * kMaxRatio + 64; }
  void read(void* dst, size_t n) {
    z_.next_out = static_cast<Bytef*>(dst);
    while (n > 0) {
      const uInt chunk = uInt(std::min<size_t>(n, 1u << 30));
      z_.avail_out = chunk;
      const int r = inflate(&z_, Z_NO_FLUSH);
      const size_t got = chunk - z_.avail_out;
      n -= got;
      if (n == 0) break;
      if (r == Z_STREAM_END || r == Z_BUF_ERROR) // ended, or no progress possible
        throw Error{"truncated compressed data"};
      if (r != Z_OK && r != Z_BUF_ERROR)
        throw Error{std::string("corrupt compressed data (zlib: ") + (z_.msg ? z_.msg : "?") + ")"};
    }
  }
  template <class T>
  T value() {
    unsigned char raw[sizeof(T)];
    read(raw, sizeof(T));
    T v = 0;
    for (size_t i = 0; i < sizeof(T); ++i) v |= T(T(raw[i]) << (8 * i));
    return v;
  }
  // n little-endian floats (or doubles), pulled in chunks: memory grows only with the data
  // the stream really holds.
  std::vector<double> reals(size_t n, bool dbl) {
    const size_t w = dbl ? 8 : 4, chunk = size_t(1) << 16;
    std::vector<unsigned char> raw;
    std::vector<double> out;
    for (size_t done = 0; done < n;) {
      const size_t k = std::min(chunk, n - done);
      raw.resize(k * w);
      read(raw.data(), raw.size());
      for (size_t i = 0; i < k; ++i) {
        uint64_t u = 0;
        for (size_t b = 0; b < w; ++b) u |= uint64_t(raw[i * w + b]) << (8 * b);
        double v;
        if (dbl) {
          std::memcpy(&v, &u, 8);
        } else {
          const uint32_t u32 = uint32_t(u);
          float f;
          std::memcpy(&f, &u32, 4);
          v = f;
        }
        out.push_back(v);
      }
      done += k;
    }
    return out;
  }

private:
  z_stream z_;
  size_t compressed_ = 0;
};

// Where mesh shape_index starts (after its format word and version): from the table at
// the end of the file.
size_t mesh_offset(const std::string& b, int version, int shape_index) {
  if (shape_index == 0) return 0;
  const size_t size = b.size();
  if (size < 4) throw Error{"truncated file"};
  const uint32_t count = load_le<uint32_t>(b, size - 4);
  if (uint64_t(shape_index) >= count)
    throw Error{"shape_index " + std::to_string(shape_index) + " is out of range (the file holds " +
                std::to_string(count) + " meshes)"};
  const uint64_t entry = version == 4 ? 8 : 4;
  const uint64_t back = entry * (count - uint64_t(shape_index)) + 4;
  if (back > size) throw Error{"truncated offset table"};
  const uint64_t off = version == 4 ? load_le<uint64_t>(b, size_t(size - back))
                                    : load_le<uint32_t>(b, size_t(size - back));
  if (off + 4 > size) throw Error{"mesh offset past the end of the file"};
  return size_t(off);
}

void read_mesh(const std::string& b, int shape_index, MeshData* m) {
  if (load_le<uint16_t>(b, 0) != kFormat)
    throw Error{"not a Mitsuba serialized file (bad format word)"};
  const int version = load_le<uint16_t>(b, 2);
  if (version != 3 && version != 4)
    throw Error{"unsupported version " + std::to_string(version) + " (3 or 4)"};
  const size_t at = mesh_offset(b, version, shape_index);
  if (load_le<uint16_t>(b, at) != kFormat || load_le<uint16_t>(b, at + 2) != version)
    throw Error{"mesh " + std::to_string(shape_index) + " has a bad header"};
  Inflater z(b, at + 4);
  const uint32_t flags = z.value<uint32_t>();
  if (version == 4) // the mesh's name, null-terminated
    for (size_t i = 0;; ++i) {
      if (i > 4096) throw Error{"mesh name longer than 4096 bytes"};
      if (z.value<uint8_t>() == 0) break;
    }
  const uint64_t nv = z.value<uint64_t>(), nf = z.value<uint64_t>();
  const bool dbl = (flags & kDouble) != 0;
  if (dbl && (flags & kSingle)) throw Error{"both single and double precision flags"};
  const uint64_t real = dbl ? 8 : 4;
  const uint64_t per_vertex =
      real * (3 + (flags & kNormals ? 3 : 0) + (flags & kUvs ? 2 : 0) + (flags & kColors ? 3 : 0));
  // Bound the counts by what the compressed bytes can hold before allocating.
  const uint64_t budget = z.max_output();
  if (nv > budget / per_vertex || nf > budget / 12 || nv * per_vertex + nf * 12 > budget)
    throw Error{"counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                " triangles) exceed what the file can hold"};
  if (nv > 0xFFFFFFFFull) throw Error{"more than 2^32 vertices"};
  const size_t n = size_t(nv);
  const std::vector<double> pos = z.reals(3 * n, dbl);
  for (size_t i = 0; i < n; ++i)
    m->positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
  if (flags & kNormals) {
    const std::vector<double> nr = z.reals(3 * n, dbl);
    for (size_t i = 0; i < n; ++i) m->normals.push_back({nr[3 * i], nr[3 * i + 1], nr[3 * i + 2]});
  }
  if (flags & kUvs) {
    const std::vector<double> uv = z.reals(2 * n, dbl);
    for (size_t i = 0; i < n; ++i) m->uvs.push_back({uv[2 * i], uv[2 * i + 1]});
  }
  if (flags & kColors) z.reals(3 * n, dbl); // colours: not used
  std::vector<unsigned char> raw;
  for (uint64_t done = 0; done < 3 * nf;) { // uint32 indices, in chunks
    const size_t k = size_t(std::min<uint64_t>(1 << 16, 3 * nf - done));
    raw.resize(4 * k);
    z.read(raw.data(), raw.size());
    for (size_t i = 0; i < k; ++i)
      m->indices.push_back(unsigned(raw[4 * i]) | unsigned(raw[4 * i + 1]) << 8 |
                           unsigned(raw[4 * i + 2]) << 16 | unsigned(raw[4 * i + 3]) << 24);
    done += k;
  }
}

} // namespace

bool read_serialized(const std::string& bytes, int shape_index, MeshData* out, std::string* error) {
  *out = MeshData();
  try {
    if (shape_index < 0) throw Error{"shape_index must be non-negative"};
    read_mesh(bytes, shape_index, out);
    return check_mesh(*out, error);
  } catch (const Error& e) {
    *error = e.msg;
    return false;
  }
}

} // namespace nusselt::render
