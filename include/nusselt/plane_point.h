// A point of the projected region, kept as offsets so that small caps stay exact.
#pragma once
#include <cmath>

#include "cap_geometry.h"
#include "vec.h"

namespace nusselt {

// (xe + dx, y) in the tangent plane; gap = sqrt(1 - y^2) - x >= 0, the horizontal distance
// to the unit circle, computed by each map without cancellation where it matters (the
// height above the horizon, z, is built from it: math.md §8).
struct PlanePoint {
  double dx, y, gap;
};

namespace detail {

// gap from the offsets alone: sqrt(1-y^2) - xe - dx = eps - g(y) - dx.
NUSSELT_HOST_DEVICE inline double gap_to_circle(const CapGeometry& g, double dx, double y) {
  return g.eps - circle_gap(y) - dx;
}

} // namespace detail

// Plane point -> unit direction in the local frame (z = normal, x towards the cap).
// z^2 = 1 - x^2 - y^2 = (c - x)(c + x) with c = sqrt(1 - y^2) and c - x = gap.
NUSSELT_HOST_DEVICE inline Vec3<double> plane_to_direction(const CapGeometry& g, PlanePoint p) {
  const double x = g.xe + p.dx;
  const double gap = ::fmax(0.0, p.gap); // rounding only: maps return gap >= 0 exactly
  const double z = ::sqrt(gap * ::fmax(0.0, gap + 2 * x));
  return {x, p.y, z};
}

// Local direction -> plane offsets. The gap to the circle comes from the height:
// gap = z^2 / (sqrt(1 - y^2) + x), exact however thin the region; dx = (eps - g(y)) - gap.
NUSSELT_HOST_DEVICE inline PlanePoint direction_to_plane(const CapGeometry& g, Vec3<double> w) {
  const double cy = ::sqrt((1 - w.y) * (1 + w.y));
  const double sum = cy + w.x;
  if (!(sum > 0.25)) return {w.x - g.xe, w.y, cy - w.x}; // far side of the disk: no thin region
  const double gap = w.z * w.z / sum;
  return {(g.eps - detail::circle_gap(w.y)) - gap, w.y, gap};
}

} // namespace nusselt
