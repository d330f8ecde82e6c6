// Built-in shapes and OBJ files -> world-space triangles.
#include "parser_mesh.h"

#include <cmath>
#include <fstream>
#include <map>

#include <tiny_obj_loader.h>

namespace nusselt::render {

void add_mesh_triangles(Shape& s, const Mat4& m, const std::vector<V3>& pos,
                        const std::vector<unsigned>& idx) {
  const size_t base = s.positions.size();
  for (const V3& p : pos) s.positions.push_back(m.point(p));
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const V3 a = s.positions[base + idx[t]], b = s.positions[base + idx[t + 1]],
             c = s.positions[base + idx[t + 2]];
    const V3 cr = cross(b - a, c - a);
    const double l = length(cr);
    if (!(l > 0)) continue; // degenerate
    for (int k = 0; k < 3; ++k) s.indices.push_back(unsigned(base + idx[t + size_t(k)]));
    s.face_normals.push_back(cr / l);
  }
}

void add_rectangle(Shape& s, const Mat4& m) {
  add_mesh_triangles(s, m, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {0, 1, 2, 0, 2, 3});
  s.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}; // Mitsuba's: (x + 1) / 2, (y + 1) / 2
}

void add_disk(Shape& s, const Mat4& m) {
  std::vector<V3> pos{{0, 0, 0}};
  std::vector<unsigned> idx;
  const int segs = 96;
  for (int i = 0; i < segs; ++i) {
    const double a = 2 * kPi * i / segs;
    pos.push_back({std::cos(a), std::sin(a), 0});
    idx.insert(idx.end(), {0u, unsigned(1 + i), unsigned(1 + (i + 1) % segs)});
  }
  add_mesh_triangles(s, m, pos, idx);
}

namespace {
// Mitsuba's cube texture coordinates, face by face (its vertex table, as a rule).
std::array<double, 2> cube_uv(V3 p, int axis, int sign) {
  const auto h = [](double x) { return (x + 1) / 2; };
  if (axis == 0)
    return sign > 0 ? std::array<double, 2>{h(p.y), h(-p.z)}
                    : std::array<double, 2>{h(p.y), h(p.z)};
  if (axis == 1)
    return sign > 0 ? std::array<double, 2>{h(-p.x), h(-p.z)}
                    : std::array<double, 2>{h(p.z), h(p.x)};
  return sign > 0 ? std::array<double, 2>{h(p.y), h(p.x)} : std::array<double, 2>{h(-p.y), h(p.x)};
}
} // namespace

void add_cube(Shape& s, const Mat4& m) {
  std::vector<V3> pos;
  std::vector<unsigned> idx;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      V3 nn(0), u(0), v(0);
      nn[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, v);
      const unsigned b = unsigned(pos.size());
      pos.push_back(nn - u - v), pos.push_back(nn + u - v), pos.push_back(nn + u + v),
          pos.push_back(nn - u + v);
      for (size_t k = b; k < pos.size(); ++k) s.uvs.push_back(cube_uv(pos[k], axis, sign));
      idx.insert(idx.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
    }
  add_mesh_triangles(s, m, pos, idx);
}

void add_obj(Shape& s, const Mat4& m, const std::string& path, const std::string& where) {
  const auto fail = [&](const std::string& msg) { throw SceneError(where + ": " + msg); };
  {
    std::ifstream probe(path);
    if (!probe) fail("cannot open OBJ file '" + path + "'");
  }
  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = true;
  cfg.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, cfg)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    fail("cannot read OBJ file '" + path + "': " + err);
  }
  const auto& attrib = reader.GetAttrib();
  std::vector<V3> pos;
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    pos.push_back({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
  for (const V3& q : pos)
    if (!finite(q)) fail("OBJ file '" + path + "' has a non-finite vertex");
  std::vector<unsigned> idx;
  // with texture coordinates: one vertex per (position, uv) pair, v flipped (Mitsuba's
  // flip_tex_coords, on by default)
  const bool has_uv = !attrib.texcoords.empty();
  std::map<std::pair<int, int>, unsigned> welded;
  std::vector<V3> uv_pos;
  for (const auto& sh : reader.GetShapes())
    for (const auto& ix : sh.mesh.indices) {
      if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= pos.size())
        fail("OBJ file '" + path + "' has an invalid vertex index");
      if (!has_uv) {
        idx.push_back(unsigned(ix.vertex_index));
        continue;
      }
      const int t = ix.texcoord_index;
      if (t >= 0 && size_t(t) >= attrib.texcoords.size() / 2)
        fail("OBJ file '" + path + "' has an invalid texture coordinate index");
      const auto key = std::make_pair(ix.vertex_index, t);
      auto it = welded.find(key);
      if (it == welded.end()) {
        it = welded.emplace(key, unsigned(uv_pos.size())).first;
        uv_pos.push_back(pos[size_t(ix.vertex_index)]);
        s.uvs.push_back(t < 0 ? std::array<double, 2>{0, 0}
                              : std::array<double, 2>{attrib.texcoords[2 * size_t(t)],
                                                      1 - attrib.texcoords[2 * size_t(t) + 1]});
      }
      idx.push_back(it->second);
    }
  if (has_uv) pos = std::move(uv_pos);
  const size_t before = s.indices.size();
  add_mesh_triangles(s, m, pos, idx);
  if (s.indices.size() == before) fail("OBJ file '" + path + "' has no triangles");
}

void compute_area_cdf(Shape& sh) {
  double acc = 0;
  sh.area_cdf.clear();
  for (size_t t = 0; t < sh.face_normals.size(); ++t) {
    const V3 a = sh.positions[sh.indices[3 * t]], b = sh.positions[sh.indices[3 * t + 1]],
             c = sh.positions[sh.indices[3 * t + 2]];
    acc += 0.5 * length(cross(b - a, c - a));
    sh.area_cdf.push_back(acc);
  }
  sh.area = acc;
}

} // namespace nusselt::render
