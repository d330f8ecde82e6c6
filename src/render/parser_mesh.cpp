// Built-in shapes and OBJ files -> world-space triangles.
#include "parser_mesh.h"

#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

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
      idx.insert(idx.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
    }
  add_mesh_triangles(s, m, pos, idx);
}

// Normals transform by the inverse transpose: (n.x (b x c) + n.y (c x a) + n.z (a x b)) / det
// for the columns a, b, c of m.
static V3 transform_normal(const Mat4& m, V3 n) {
  const V3 a = m.vector({1, 0, 0}), b = m.vector({0, 1, 0}), c = m.vector({0, 0, 1});
  const V3 r = (n.x * cross(b, c) + n.y * cross(c, a) + n.z * cross(a, b)) / m.det3();
  const double l = length(r);
  return l > 0 ? r / l : V3(0); // 0: the hit falls back to the geometric normal
}

void add_mesh(Shape& s, const Mat4& m, const MeshData& d, bool face_normals) {
  const size_t base = s.positions.size();
  add_mesh_triangles(s, m, d.positions, d.indices);
  // d.uvs (one per d.positions[i], now s.positions[base + i]) are for Shape::uvs: wire
  // them here, before the early return below.
  const bool smooth = !face_normals && !d.normals.empty();
  if (!smooth && s.normals.empty()) return;
  s.normals.resize(base, V3(0)); // earlier meshes of the shape without normals: flat
  for (size_t i = 0; i < d.positions.size(); ++i)
    s.normals.push_back(smooth ? transform_normal(m, d.normals[i]) : V3(0));
}

// OBJ through tinyobjloader; with normals or UVs, each distinct (position, normal, UV)
// triple becomes a vertex (as Mitsuba's OBJ loader does).
MeshData read_obj(const std::string& path, const std::string& where) {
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
  const auto& at = reader.GetAttrib();
  const size_t nv = at.vertices.size() / 3, nn = at.normals.size() / 3,
               nt = at.texcoords.size() / 2;
  MeshData d;
  std::map<std::tuple<int, int, int>, unsigned> ids;
  for (const auto& sh : reader.GetShapes())
    for (const auto& ix : sh.mesh.indices) {
      if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= nv)
        fail("OBJ file '" + path + "' has an invalid vertex index");
      const int vn = ix.normal_index >= 0 && size_t(ix.normal_index) < nn ? ix.normal_index : -1;
      const int vt =
          ix.texcoord_index >= 0 && size_t(ix.texcoord_index) < nt ? ix.texcoord_index : -1;
      const auto key = std::make_tuple(ix.vertex_index, vn, vt);
      auto it = ids.find(key);
      if (it == ids.end()) {
        it = ids.emplace(key, unsigned(d.positions.size())).first;
        const size_t v = size_t(ix.vertex_index);
        d.positions.push_back({at.vertices[3 * v], at.vertices[3 * v + 1], at.vertices[3 * v + 2]});
        const size_t n = size_t(std::max(vn, 0)), u = size_t(std::max(vt, 0));
        d.normals.push_back(
            vn < 0 ? V3(0) : V3(at.normals[3 * n], at.normals[3 * n + 1], at.normals[3 * n + 2]));
        d.uvs.push_back(vt < 0 ? Vec2<double>{0, 0}
                               : Vec2<double>{at.texcoords[2 * u], at.texcoords[2 * u + 1]});
      }
      d.indices.push_back(it->second);
    }
  if (nn == 0) d.normals.clear();
  if (nt == 0) d.uvs.clear();
  for (const V3& q : d.positions)
    if (!finite(q)) fail("OBJ file '" + path + "' has a non-finite vertex");
  for (const V3& q : d.normals)
    if (!finite(q)) fail("OBJ file '" + path + "' has a non-finite normal");
  return d;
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
