// Mesh files: PLY (ascii, binary of both byte orders) and Mitsuba's serialized meshes, written
// here, load to the same triangles and normals as the same mesh from OBJ; smooth shading
// from vertex normals; shapegroup/instance; truncated and malformed files fail cleanly.
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <accel.h>
#include <render.h>
#include <scene.h>
#include <shapes/mesh_data.h>

namespace nr = nusselt::render;

namespace {

// A square pyramid without its base: 5 vertices, 4 triangles, with vertex normals and UVs.
struct Mesh {
  std::vector<float> p{0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0};
  std::vector<float> n{0,       0,        1, 0.7071f, 0, 0.7071f,  0,      0.7071f,
                       0.7071f, -0.7071f, 0, 0.7071f, 0, -0.7071f, 0.7071f};
  std::vector<float> uv{0.5f, 0.5f, 1, 0.5f, 0.5f, 1, 0, 0.5f, 0.5f, 0};
  std::vector<uint32_t> f{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1};
};

std::string dir() {
  return ::testing::TempDir();
}
void write(const std::string& name, const std::string& bytes) {
  std::ofstream(dir() + "/" + name, std::ios::binary) << bytes;
}

std::string obj(const Mesh& m) {
  std::ostringstream o;
  for (size_t i = 0; i < 5; ++i)
    o << "v " << m.p[3 * i] << " " << m.p[3 * i + 1] << " " << m.p[3 * i + 2] << "\n";
  for (size_t i = 0; i < 5; ++i)
    o << "vn " << m.n[3 * i] << " " << m.n[3 * i + 1] << " " << m.n[3 * i + 2] << "\n";
  for (size_t i = 0; i < 5; ++i) o << "vt " << m.uv[2 * i] << " " << m.uv[2 * i + 1] << "\n";
  for (size_t t = 0; t < 4; ++t) {
    o << "f";
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.f[3 * t + size_t(k)] + 1;
      o << " " << v << "/" << v << "/" << v;
    }
    o << "\n";
  }
  return o.str();
}

template <class T>
void put(std::string& s, T v, bool big) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  if (big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  s.append(raw, sizeof(T));
}

const char* kPlyVertexHeader =
    "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\nproperty float s\nproperty float t\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 3\nproperty list uchar int vertex_indices\nend_header\n";

// Faces: one triangle and one quad (the last two triangles as a fan 0 3 4 1).
std::string ply(const Mesh& m, const std::string& format) {
  std::string s =
      "ply\nformat " + format + " 1.0\ncomment written by the test\n" + kPlyVertexHeader;
  if (format == "ascii") {
    std::ostringstream o;
    for (size_t i = 0; i < 5; ++i)
      o << m.p[3 * i] << " " << m.p[3 * i + 1] << " " << m.p[3 * i + 2] << " " << m.n[3 * i] << " "
        << m.n[3 * i + 1] << " " << m.n[3 * i + 2] << " " << m.uv[2 * i] << " " << m.uv[2 * i + 1]
        << " 255 0 0\n";
    o << "3 0 1 2\n3 0 2 3\n4 0 3 4 1\n";
    return s + o.str();
  }
  const bool big = format == "binary_big_endian";
  for (size_t i = 0; i < 5; ++i) {
    for (int k = 0; k < 3; ++k) put(s, m.p[3 * i + size_t(k)], big);
    for (int k = 0; k < 3; ++k) put(s, m.n[3 * i + size_t(k)], big);
    for (int k = 0; k < 2; ++k) put(s, m.uv[2 * i + size_t(k)], big);
    s += std::string("\xff\x00\x00", 3);
  }
  for (const std::vector<int32_t>& face :
       {std::vector<int32_t>{0, 1, 2}, {0, 2, 3}, {0, 3, 4, 1}}) {
    put(s, uint8_t(face.size()), big);
    for (int32_t i : face) put(s, i, big);
  }
  return s;
}

// Mitsuba's serialized format: per mesh 0x041C, the version, a zlib stream; the offsets
// table and the count at the end.
std::string serialized_mesh(const Mesh& m, int version, bool dbl, const std::string& name) {
  std::string raw;
  put(raw, uint32_t(0x0001 | 0x0002 | (dbl ? 0x2000 : 0x1000)), false);
  if (version == 4) raw += name + std::string(1, '\0');
  put(raw, uint64_t(5), false);
  put(raw, uint64_t(4), false);
  auto reals = [&](const std::vector<float>& v) {
    for (float x : v) dbl ? put(raw, double(x), false) : put(raw, x, false);
  };
  reals(m.p), reals(m.n), reals(m.uv);
  for (uint32_t i : m.f) put(raw, i, false);
  uLongf len = compressBound(uLong(raw.size()));
  std::string z(len, '\0');
  EXPECT_EQ(compress(reinterpret_cast<Bytef*>(&z[0]), &len,
                     reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())),
            Z_OK);
  z.resize(len);
  std::string s;
  put(s, uint16_t(0x041C), false);
  put(s, uint16_t(version), false);
  return s + z;
}
std::string serialized(const std::vector<std::string>& meshes, int version) {
  std::string s;
  std::vector<uint64_t> offsets;
  for (const std::string& m : meshes) offsets.push_back(s.size()), s += m;
  for (uint64_t o : offsets) version == 4 ? put(s, o, false) : put(s, uint32_t(o), false);
  put(s, uint32_t(meshes.size()), false);
  return s;
}

std::shared_ptr<const nr::Scene> load(const std::string& body) {
  return nr::load_scene_string("<scene version=\"3.0.0\">\n" + body + "\n</scene>\n", "t.xml", {},
                               dir());
}
std::string shape(const std::string& type, const std::string& file, const std::string& extra = "") {
  return "<shape type=\"" + type + "\"><string name=\"filename\" value=\"" + file + "\"/>" + extra +
         "<transform name=\"to_world\"><scale x=\"2\" y=\"1\" z=\"0.5\"/><rotate z=\"1\" "
         "angle=\"30\"/><translate x=\"1\"/></transform></shape>";
}

// The triangles of s as (position, normal) per corner, in order.
std::vector<nr::V3> corners(const nr::Shape& s) {
  std::vector<nr::V3> out;
  for (unsigned i : s.indices) {
    out.push_back(s.positions[i]);
    out.push_back(s.normals.empty() ? nr::V3(9) : s.normals[i]);
  }
  return out;
}

TEST(Meshes, PlyAndSerializedEqualObj) {
  const Mesh m;
  write("nusselt_pyr.obj", obj(m));
  write("nusselt_pyr_a.ply", ply(m, "ascii"));
  write("nusselt_pyr_le.ply", ply(m, "binary_little_endian"));
  write("nusselt_pyr_be.ply", ply(m, "binary_big_endian"));
  write("nusselt_pyr3.serialized", serialized({serialized_mesh(m, 3, false, "")}, 3));
  Mesh other;
  for (float& x : other.p) x *= 3;
  write("nusselt_pyr4.serialized",
        serialized({serialized_mesh(other, 4, false, "first"), serialized_mesh(m, 4, true, "pyr")},
                   4));
  const auto s = load(shape("obj", "nusselt_pyr.obj") + shape("ply", "nusselt_pyr_a.ply") +
                      shape("ply", "nusselt_pyr_le.ply") + shape("ply", "nusselt_pyr_be.ply") +
                      shape("serialized", "nusselt_pyr3.serialized") +
                      shape("serialized", "nusselt_pyr4.serialized",
                            "<integer name=\"shape_index\" value=\"1\"/>"));
  ASSERT_EQ(s->shapes.size(), 6u);
  const std::vector<nr::V3> ref = corners(s->shapes[0]);
  ASSERT_EQ(ref.size(), 24u);
  EXPECT_EQ(s->shapes[0].normals.size(), s->shapes[0].positions.size());
  for (size_t k = 1; k < 6; ++k) {
    const std::vector<nr::V3> c = corners(s->shapes[k]);
    ASSERT_EQ(c.size(), ref.size()) << k;
    for (size_t i = 0; i < c.size(); ++i)
      EXPECT_LT(nr::length(c[i] - ref[i]), 1e-6) << k << " " << i;
    for (size_t t = 0; t < 4; ++t)
      EXPECT_LT(nr::length(s->shapes[k].face_normals[t] - s->shapes[0].face_normals[t]), 1e-6);
  }
  // The normals are the file's, transformed as normals (inverse transpose), unit length.
  const nr::Shape& o = s->shapes[0];
  for (size_t t = 0; t < 4; ++t) // each vertex normal leans to the face's side
    EXPECT_GT(nr::dot(o.normals[o.indices[3 * t + 1]], o.face_normals[t]), 0.5);
  // The UVs come back from the readers (for Shape::uvs).
  nr::MeshData d;
  std::string err;
  ASSERT_TRUE(nr::read_ply(ply(m, "binary_big_endian"), &d, &err)) << err;
  ASSERT_EQ(d.uvs.size(), 5u);
  EXPECT_EQ(d.uvs[2].y, 1.0);
  ASSERT_TRUE(nr::read_serialized(serialized({serialized_mesh(m, 3, true, "")}, 3), 0, &d, &err));
}

TEST(Meshes, SmoothShadingFromVertexNormals) {
  // One triangle in z = 0 with vertex normals tilted towards +x, +y and -x.
  write("nusselt_tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 1\nvn 0 1 1\nvn -1 0 1\n"
                           "f 1//1 2//2 3//3\n");
  const auto s = load(R"(<shape type="obj"><string name="filename" value="nusselt_tri.obj"/></shape>
<shape type="obj"><string name="filename" value="nusselt_tri.obj"/><boolean name="face_normals" value="true"/>
  <transform name="to_world"><translate z="-1"/></transform></shape>
<shape type="obj"><string name="filename" value="nusselt_tri.obj"/><boolean name="flip_normals" value="true"/>
  <transform name="to_world"><translate z="-2"/></transform></shape>)");
  nr::Hit h;
  const double u = 0.2, v = 0.3; // p = (1-u-v) p0 + u p1 + v p2
  ASSERT_TRUE(nr::intersect(*s, {u, v, 1}, {0, 0, -1}, &h));
  EXPECT_EQ(h.shape, 0);
  const nr::V3 n0 = nr::normalize({1, 0, 1}), n1 = nr::normalize({0, 1, 1}),
               n2 = nr::normalize({-1, 0, 1});
  const nr::V3 want = nr::normalize((1 - u - v) * n0 + u * n1 + v * n2);
  EXPECT_LT(nr::length(h.ns - want), 1e-5);
  EXPECT_LT(nr::length(h.n - nr::V3(0, 0, 1)), 1e-12); // the geometric normal stays
  // face_normals="true": flat.
  ASSERT_TRUE(nr::intersect(*s, {u, v, -0.5}, {0, 0, -1}, &h));
  EXPECT_EQ(h.shape, 1);
  EXPECT_LT(nr::length(h.ns - h.n), 1e-12);
  // flip_normals flips both.
  ASSERT_TRUE(nr::intersect(*s, {u, v, -1.5}, {0, 0, -1}, &h));
  EXPECT_EQ(h.shape, 2);
  EXPECT_LT(nr::length(h.ns + want), 1e-5);
  EXPECT_LT(nr::length(h.n - nr::V3(0, 0, -1)), 1e-12);
}

TEST(Meshes, ShapegroupInstances) {
  const auto s = load(R"(<shape type="shapegroup" id="g">
  <shape type="rectangle"><transform name="to_world"><translate z="1"/></transform></shape>
  <shape type="sphere"><float name="radius" value="0.5"/></shape></shape>
<shape type="instance"><ref id="g"/><transform name="to_world"><translate x="10"/></transform></shape>
<shape type="instance"><ref id="g"/><transform name="to_world"><scale value="2"/></transform></shape>)");
  ASSERT_EQ(s->shapes.size(), 4u);
  EXPECT_NEAR(s->shapes[0].positions[0].x, 9, 1e-12);
  EXPECT_NEAR(s->shapes[0].positions[0].z, 1, 1e-12);
  EXPECT_NEAR(s->shapes[1].center.x, 10, 1e-12);
  EXPECT_NEAR(s->shapes[2].positions[0].z, 2, 1e-12);
  EXPECT_NEAR(s->shapes[3].radius, 1, 1e-12);
  EXPECT_THROW(load(R"(<shape type="instance"><ref id="nope"/></shape>)"), nr::SceneError);
}

// Every truncation and a set of corruptions: false with a message, never a crash or hang.
TEST(Meshes, MalformedFilesFailCleanly) {
  const Mesh m;
  const std::vector<std::string> files = {ply(m, "ascii"), ply(m, "binary_little_endian"),
                                          ply(m, "binary_big_endian")};
  nr::MeshData d;
  std::string err;
  for (const std::string& f : files)
    for (size_t n = 0; n + 1 < f.size(); ++n) {
      d = {}, err.clear();
      const bool ok = nr::read_ply(f.substr(0, n), &d, &err);
      EXPECT_TRUE(ok || !err.empty());
    }
  const std::string ser = serialized({serialized_mesh(m, 4, false, "x")}, 4);
  for (size_t n = 0; n + 1 < ser.size(); ++n) {
    d = {}, err.clear();
    const bool ok = nr::read_serialized(ser.substr(0, n), 0, &d, &err);
    EXPECT_TRUE(ok || !err.empty());
  }
  for (size_t i = 4; i < ser.size(); ++i) { // flipped bits in the compressed stream
    std::string bad = ser;
    bad[i] = char(bad[i] ^ 0x5a);
    d = {}, err.clear();
    const bool ok = nr::read_serialized(bad, 0, &d, &err);
    EXPECT_TRUE(ok || !err.empty());
  }
  // Huge counts are refused before anything is allocated.
  std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                     "property float x\nproperty float y\nproperty float z\nend_header\n";
  EXPECT_FALSE(nr::read_ply(huge, &d, &err));
  EXPECT_NE(err.find("more than the file holds"), std::string::npos) << err;
  std::string bad_format = ply(m, "ascii");
  bad_format.replace(bad_format.find("ascii"), 5, "utf16");
  EXPECT_FALSE(nr::read_ply(bad_format, &d, &err));
  EXPECT_NE(err.find("unknown format"), std::string::npos) << err;
  std::string bad_index = ply(m, "ascii");
  bad_index.replace(bad_index.find("3 0 1 2"), 7, "3 0 1 9");
  EXPECT_FALSE(nr::read_ply(bad_index, &d, &err));
  EXPECT_NE(err.find("out of range"), std::string::npos) << err;
  EXPECT_FALSE(nr::read_serialized(ser, 1, &d, &err));
  EXPECT_NE(err.find("out of range"), std::string::npos) << err;
  // In a scene: file:line, the file and what is wrong.
  write("nusselt_trunc.ply", files[1].substr(0, files[1].size() - 7));
  try {
    load(R"(<shape type="ply"><string name="filename" value="nusselt_trunc.ply"/></shape>)");
    ADD_FAILURE();
  } catch (const nr::SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("t.xml:2: PLY file '", 0), 0u) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  }
}

} // namespace
