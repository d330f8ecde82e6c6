// The scene parser's meshes (internal): the built-in shapes (rectangle, cube, disk) and mesh
// files (OBJ here; PLY and serialized in shapes/), as world-space triangles with one geometric
// normal each and optional per-vertex normals.
#pragma once
#include <string>
#include <vector>

#include "scene.h"
#include "shapes/mesh_data.h"

namespace nusselt::render {

// Appends the triangles idx (3 per triangle, into pos) transformed by m; drops degenerate
// ones.
void add_mesh_triangles(Shape& s, const Mat4& m, const std::vector<V3>& pos,
                        const std::vector<unsigned>& idx);

void add_rectangle(Shape& s, const Mat4& m); // [-1, 1]^2 in z = 0, normal +z
void add_disk(Shape& s, const Mat4& m);      // unit disk in z = 0, 96 triangles, normal +z
void add_cube(Shape& s, const Mat4& m);      // [-1, 1]^3, outward normals

// Appends a mesh read from a file, transformed by m; its vertex normals (unless
// face_normals) become Shape::normals, for smooth shading.
void add_mesh(Shape& s, const Mat4& m, const MeshData& d, bool face_normals);

// Reads an OBJ file (triangulated); throws SceneError "where: ..." on failure.
MeshData read_obj(const std::string& path, const std::string& where);

// Mesh area lights: the cumulative triangle areas and the total.
void compute_area_cdf(Shape& s);

} // namespace nusselt::render
