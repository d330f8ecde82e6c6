// A triangle mesh as a file reader returns it (internal): object-space vertices with optional
// per-vertex normals and UVs, 3 indices per triangle. The readers check everything they
// return (indices in range, finite numbers) and bound every count by the file's size.
#pragma once
#include <string>
#include <vector>

#include "geom.h"

namespace nusselt::render {

struct MeshData {
  std::vector<V3> positions;
  std::vector<V3> normals;       // one per position, or empty
  std::vector<Vec2<double>> uvs; // one per position, or empty
  std::vector<unsigned> indices; // 3 per triangle, into positions
};

// PLY (ascii, binary little and big endian): the `vertex` element's x, y, z, nx, ny, nz and
// UVs (u/v, s/t, texture_u/texture_v or texture_s/texture_t), the `face` element's
// vertex_indices (polygons as fans); other properties (colours) and elements are skipped.
// False with *error (what is wrong, one line) on malformed or truncated input. *out is
// replaced.
bool read_ply(const std::string& bytes, MeshData* out, std::string* error);

// Mitsuba's serialized format (versions 3 and 4, zlib-compressed, float or double), mesh
// number shape_index of the file. False with *error on malformed or truncated input.
bool read_serialized(const std::string& bytes, int shape_index, MeshData* out, std::string* error);

// Triangles with an index out of range, NaN or infinite coordinates: false with *error.
bool check_mesh(const MeshData& m, std::string* error);

} // namespace nusselt::render
