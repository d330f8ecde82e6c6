// libFuzzer target: the mesh file readers (PLY, Mitsuba serialized) fed arbitrary bytes. The
// first byte picks the reader (even: PLY, odd: serialized, its upper bits the shape_index).
// Invariant: a reader returns true (a checked mesh) or false with a non-empty message; a
// crash, a sanitizer report, an exception or a hang is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "shapes/mesh_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  nusselt::render::MeshData mesh;
  std::string error;
  const bool ok = data[0] % 2 == 0
                      ? nusselt::render::read_ply(bytes, &mesh, &error)
                      : nusselt::render::read_serialized(bytes, data[0] / 2 % 4, &mesh, &error);
  if (!ok && error.empty()) {
    std::fprintf(stderr, "fuzz_mesh: a reader failed without a message\n");
    std::abort();
  }
  if (ok)
    for (unsigned i : mesh.indices)
      if (i >= mesh.positions.size()) {
        std::fprintf(stderr, "fuzz_mesh: an index out of range passed the checks\n");
        std::abort();
      }
  return 0;
}
