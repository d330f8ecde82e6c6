// The sensors (perspective pinhole, orthographic) with Mitsuba's film crop window, and the
// pixel reconstruction filters (internal).
#pragma once
#include "scene.h"

namespace nusselt::render {

struct Camera {
  Mat4 m;
  V3 origin;          // perspective: the pinhole
  V3 forward;         // unit camera +z in world space
  double tx, ty;      // perspective: tan of the half field of view; orthographic: half extent
  int fw, fh;         // the full film
  int cx = 0, cy = 0; // the crop window's offset in the film
  double near_clip;
  bool ortho;
  // The film is width x height; crop: the scene's crop window is the image.
  Camera(const Scene& s, int width, int height, bool crop);
  // Image position (x, y) in pixels of the crop window, (0,0) = its top-left corner -> the
  // camera ray (origin on the near clip plane, unit direction).
  void ray(double x, double y, V3* o, V3* d) const {
    const double nx = 2 * (x + cx) / fw - 1, ny = 1 - 2 * (y + cy) / fh;
    if (ortho) {
      *o = m.point(V3(-nx * tx, ny * ty, near_clip));
      *d = forward;
      return;
    }
    const V3 local(-nx * tx, ny * ty, 1);
    *d = normalize(m.vector(local));
    *o = origin + (near_clip * length(local)) * *d; // near / cos(off-axis angle)
  }
};

// Mitsuba's far clip: a camera ray's hit beyond the plane far_clip ahead of the camera is a
// miss (the ray sees what lies behind it: the environment).
inline bool beyond_far_clip(const Scene& s, const V3& p) {
  return dot(p - s.camera_origin, s.camera_forward) > s.far_clip;
}

// Mitsuba's field of view along x for a film of the given aspect (width / height), from
// the scene's fov and fov_axis (x, y, diagonal, smaller, larger). Degrees.
double fov_x(const Scene& s, double aspect);
// A focal length in mm on 35 mm film (36 x 24 mm) -> Mitsuba's diagonal field of view.
double focal_length_to_diagonal_fov(double mm);

// Offset from the pixel centre, importance-sampled from the reconstruction filter.
Vec2<double> filter_offset(FilterKind f, Vec2<double> u);
// The filter's support radius in pixels, rounded up (box 1, tent 1, gaussian 2).
int filter_radius(FilterKind f);

} // namespace nusselt::render
