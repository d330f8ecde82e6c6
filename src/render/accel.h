// Ray casts through Embree 3 (internal). Meshes are Embree triangles; spheres are an exact
// user geometry intersected in double precision. Hit distances are refined in double.
#pragma once
#include "scene.h"

namespace nusselt::render {

struct Hit {
  double t = 0;
  int shape = -1;
  V3 p; // hit point
  V3 n; // geometric normal (after flip_normals): the emitting / front side
  int prim = 0;
  // shading normal: the vertex normals interpolated (after flip_normals), else n
  V3 ns;
};

bool intersect(const Scene& s, const V3& o, const V3& d, Hit* hit);
bool occluded(const Scene& s, const V3& o, const V3& d, double tmax);

// Distance along unit d from o to the sphere (nearest root > 0); the closest-approach
// distance when d grazes the rim in rounding.
double sphere_distance(const V3& c, double r, const V3& o, const V3& d);

} // namespace nusselt::render
