// An emitter's to_world for directions, and its inverse (internal; spot and envmap).
#pragma once
#include "../geom.h"

namespace nusselt::render {

struct LocalFrame {
  double fwd[3][3], inv[3][3];
  explicit LocalFrame(const Mat4& m) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) fwd[i][j] = m.m[i][j];
    const double d = m.det3();
    // the adjugate over the determinant (to_world is checked to be invertible)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, e = (i + 2) % 3;
        inv[i][j] = (fwd[a][c] * fwd[b][e] - fwd[a][e] * fwd[b][c]) / d;
      }
  }
  V3 to_world(V3 v) const { return normalize(apply(fwd, v)); }
  V3 to_local(V3 v) const { return normalize(apply(inv, v)); }

private:
  static V3 apply(const double (&r)[3][3], V3 v) {
    return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
            r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
            r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
  }
};

} // namespace nusselt::render
