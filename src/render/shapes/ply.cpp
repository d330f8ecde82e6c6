// A small PLY reader (see docs/renderer.md for why not Assimp): the header, then the body in
// ascii or binary of either byte order, read with every count checked against the bytes left.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "mesh_data.h"

namespace nusselt::render {
namespace {

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64, none };

Type type_of(const std::string& s) {
  if (s == "char" || s == "int8") return Type::i8;
  if (s == "uchar" || s == "uint8") return Type::u8;
  if (s == "short" || s == "int16") return Type::i16;
  if (s == "ushort" || s == "uint16") return Type::u16;
  if (s == "int" || s == "int32") return Type::i32;
  if (s == "uint" || s == "uint32") return Type::u32;
  if (s == "float" || s == "float32") return Type::f32;
  if (s == "double" || s == "float64") return Type::f64;
  return Type::none;
}

size_t size_of(Type t) {
  switch (t) {
  case Type::i8:
  case Type::u8:
    return 1;
  case Type::i16:
  case Type::u16:
    return 2;
  case Type::f64:
    return 8;
  default:
    return 4;
  }
}

struct Property {
  std::string name;
  Type type = Type::none;       // scalar, or the list's items
  Type count_type = Type::none; // lists only
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> props;
};

enum class Format { ascii, little, big };

struct Error {
  std::string msg;
};

// The body: values read one at a time, in the file's format, never past the end.
class Body {
public:
  Body(const std::string& b, size_t pos, Format f) : b_(b), pos_(pos), f_(f) {}
  size_t left() const { return b_.size() - pos_; }
  double read(Type t) {
    if (f_ == Format::ascii) return read_ascii(t);
    const size_t n = size_of(t);
    if (left() < n) throw Error{"truncated data"};
    unsigned char raw[8];
    std::memcpy(raw, b_.data() + pos_, n);
    pos_ += n;
    if (f_ == Format::big)
      for (size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    return decode(t, raw);
  }

private:
  template <class T>
  static double as(const unsigned char* r) {
    T v;
    std::memcpy(&v, r, sizeof v);
    return double(v);
  }
  static double decode(Type t, const unsigned char* r) {
    switch (t) {
    case Type::i8:
      return as<int8_t>(r);
    case Type::u8:
      return as<uint8_t>(r);
    case Type::i16:
      return as<int16_t>(r);
    case Type::u16:
      return as<uint16_t>(r);
    case Type::i32:
      return as<int32_t>(r);
    case Type::u32:
      return as<uint32_t>(r);
    case Type::f32:
      return as<float>(r);
    default:
      return as<double>(r);
    }
  }
  double read_ascii(Type t) {
    while (pos_ < b_.size() && std::isspace((unsigned char)b_[pos_])) ++pos_;
    if (pos_ >= b_.size()) throw Error{"truncated data"};
    const char* s = b_.c_str() + pos_; // null-terminated: strtod stops at the end
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    const size_t len = size_t(end - s);
    if (len == 0 || (pos_ + len < b_.size() && !std::isspace((unsigned char)s[len])))
      throw Error{"cannot parse '" + b_.substr(pos_, std::min<size_t>(32, b_.size() - pos_)) + "'"};
    pos_ += len;
    if (t != Type::f32 && t != Type::f64 && v != std::floor(v))
      throw Error{"integer property holds '" + std::string(s, std::min<size_t>(len, 32)) + "'"};
    return v;
  }
  const std::string& b_;
  size_t pos_;
  Format f_;
};

// The header, up to and including "end_header\n"; *body is the offset after it.
void read_header(const std::string& b, Format* fmt, std::vector<Element>* els, size_t* body) {
  const size_t end = b.find("end_header");
  if (b.compare(0, 3, "ply") != 0) throw Error{"not a PLY file (no 'ply' magic)"};
  if (end == std::string::npos || end > (1u << 20)) throw Error{"no end_header"};
  size_t nl = b.find('\n', end);
  if (nl == std::string::npos) throw Error{"no line break after end_header"};
  *body = nl + 1;
  std::istringstream in(b.substr(0, end));
  std::string line;
  bool have_format = false;
  std::getline(in, line); // "ply"
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      std::string f, ver;
      ls >> f >> ver;
      if (f == "ascii")
        *fmt = Format::ascii;
      else if (f == "binary_little_endian")
        *fmt = Format::little;
      else if (f == "binary_big_endian")
        *fmt = Format::big;
      else
        throw Error{"unknown format '" + f.substr(0, 32) + "'"};
      have_format = true;
    } else if (kw == "element") {
      Element e;
      std::string count;
      ls >> e.name >> count;
      char* cend = nullptr;
      const unsigned long long c = std::strtoull(count.c_str(), &cend, 10);
      if (e.name.empty() || count.empty() || *cend || count[0] == '-')
        throw Error{"malformed element line '" + line.substr(0, 64) + "'"};
      e.count = c;
      els->push_back(e);
    } else if (kw == "property") {
      if (els->empty()) throw Error{"property before any element"};
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        p.count_type = type_of(ct), p.type = type_of(it);
        if (p.count_type == Type::none || p.type == Type::none || p.count_type == Type::f32 ||
            p.count_type == Type::f64)
          throw Error{"bad list property '" + line.substr(0, 64) + "'"};
      } else {
        ls >> p.name;
        p.type = type_of(t);
        if (p.type == Type::none) throw Error{"unknown property type '" + t.substr(0, 32) + "'"};
      }
      if (p.name.empty()) throw Error{"property without a name"};
      els->back().props.push_back(p);
    } else {
      throw Error{"unknown header line '" + line.substr(0, 64) + "'"};
    }
  }
  if (!have_format) throw Error{"no format line"};
}

// The smallest number of bytes one item of e can take in the body.
uint64_t min_item_bytes(const Element& e, Format f) {
  uint64_t n = 0;
  for (const Property& p : e.props)
    n += f == Format::ascii ? 2 : size_of(p.count_type != Type::none ? p.count_type : p.type);
  return n;
}

int find(const Element& e, std::initializer_list<const char*> names) {
  for (const char* n : names)
    for (size_t i = 0; i < e.props.size(); ++i)
      if (e.props[i].name == n && e.props[i].count_type == Type::none) return int(i);
  return -1;
}

void read_vertices(Body& body, const Element& e, MeshData* m) {
  const int px = find(e, {"x"}), py = find(e, {"y"}), pz = find(e, {"z"});
  if (px < 0 || py < 0 || pz < 0) throw Error{"vertex element without x, y, z"};
  const int nx = find(e, {"nx"}), ny = find(e, {"ny"}), nz = find(e, {"nz"});
  const int u = find(e, {"u", "s", "texture_u", "texture_s"});
  const int v = find(e, {"v", "t", "texture_v", "texture_t"});
  const bool normals = nx >= 0 && ny >= 0 && nz >= 0, uvs = u >= 0 && v >= 0;
  m->positions.reserve(size_t(e.count));
  if (normals) m->normals.reserve(size_t(e.count));
  if (uvs) m->uvs.reserve(size_t(e.count));
  std::vector<double> vals(e.props.size());
  for (uint64_t k = 0; k < e.count; ++k) {
    for (size_t i = 0; i < e.props.size(); ++i) {
      const Property& p = e.props[i];
      if (p.count_type != Type::none) { // a list on a vertex: skipped
        const double n = body.read(p.count_type);
        if (!(n >= 0 && n <= double(body.left()))) throw Error{"bad list length"};
        for (uint64_t j = 0; j < uint64_t(n); ++j) body.read(p.type);
      } else {
        vals[i] = body.read(p.type);
      }
    }
    m->positions.push_back({vals[size_t(px)], vals[size_t(py)], vals[size_t(pz)]});
    if (normals) m->normals.push_back({vals[size_t(nx)], vals[size_t(ny)], vals[size_t(nz)]});
    if (uvs) m->uvs.push_back({vals[size_t(u)], vals[size_t(v)]});
  }
}

void read_faces(Body& body, const Element& e, MeshData* m) {
  int list = -1;
  for (size_t i = 0; i < e.props.size(); ++i)
    if (e.props[i].count_type != Type::none &&
        (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
      list = int(i);
  if (list < 0) throw Error{"face element without a vertex_indices list"};
  std::vector<unsigned> poly;
  for (uint64_t k = 0; k < e.count; ++k)
    for (size_t i = 0; i < e.props.size(); ++i) {
      const Property& p = e.props[i];
      if (p.count_type == Type::none) {
        body.read(p.type);
        continue;
      }
      const double n = body.read(p.count_type);
      if (!(n >= 0 && n <= double(body.left()))) throw Error{"bad list length"};
      poly.clear();
      for (uint64_t j = 0; j < uint64_t(n); ++j) {
        const double idx = body.read(p.type);
        if (int(i) == list) {
          if (!(idx >= 0 && idx < double(m->positions.size())))
            throw Error{"face " + std::to_string(k) + " has a vertex index out of range"};
          poly.push_back(unsigned(idx));
        }
      }
      for (size_t j = 2; j < poly.size(); ++j) // a fan
        m->indices.insert(m->indices.end(), {poly[0], poly[j - 1], poly[j]});
    }
}

void skip(Body& body, const Element& e) {
  for (uint64_t k = 0; k < e.count; ++k)
    for (const Property& p : e.props) {
      if (p.count_type == Type::none) {
        body.read(p.type);
        continue;
      }
      const double n = body.read(p.count_type);
      if (!(n >= 0 && n <= double(body.left()))) throw Error{"bad list length"};
      for (uint64_t j = 0; j < uint64_t(n); ++j) body.read(p.type);
    }
}

} // namespace

bool read_ply(const std::string& bytes, MeshData* out, std::string* error) {
  *out = MeshData();
  try {
    Format fmt = Format::ascii;
    std::vector<Element> els;
    size_t start = 0;
    read_header(bytes, &fmt, &els, &start);
    Body body(bytes, start, fmt);
    bool have_vertices = false;
    for (const Element& e : els) {
      // Bound the count by the bytes left before anything is allocated for it.
      const uint64_t per = std::max<uint64_t>(1, min_item_bytes(e, fmt));
      if (e.count > (body.left() + 1) / per) // +1: an ascii file's last value needs no space
        throw Error{"element '" + e.name.substr(0, 32) + "' claims " + std::to_string(e.count) +
                    " items, more than the file holds"};
      if (e.name == "vertex") {
        if (have_vertices) throw Error{"two vertex elements"};
        read_vertices(body, e, out);
        have_vertices = true;
      } else if (e.name == "face") {
        if (!have_vertices) throw Error{"face element before the vertex element"};
        read_faces(body, e, out);
      } else {
        skip(body, e);
      }
    }
    if (!have_vertices) throw Error{"no vertex element"};
    return check_mesh(*out, error);
  } catch (const Error& e) {
    *error = e.msg;
    return false;
  }
}

bool check_mesh(const MeshData& m, std::string* error) {
  for (const V3& p : m.positions)
    if (!finite(p)) return *error = "a vertex position is NaN or infinite", false;
  for (const V3& n : m.normals)
    if (!finite(n)) return *error = "a vertex normal is NaN or infinite", false;
  for (const Vec2<double>& t : m.uvs)
    if (!std::isfinite(t.x) || !std::isfinite(t.y))
      return *error = "a UV is NaN or infinite", false;
  for (unsigned i : m.indices)
    if (i >= m.positions.size()) return *error = "a vertex index is out of range", false;
  if (m.indices.empty()) return *error = "no triangles", false;
  return true;
}

} // namespace nusselt::render
