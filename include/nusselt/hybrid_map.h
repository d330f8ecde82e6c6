// The hybrid map: per configuration the cheaper of the two exact maps (docs/performance.md,
// round 9): the radial map's halves where the region holds the ellipse's centre (the whole
// ellipse, the ellipse+lune, the inside disk), the parallel map's on a lune. Both sample
// the density cos(theta) / F and are area-preserving, so the hybrid map is too; the
// configuration, decided once at set-up, picks one of them for the whole cap, so stratified
// and low-discrepancy points stay stratified within every cap.
#pragma once

#include "parallel_map.h"
#include "radial_map.h"

namespace nusselt {
namespace detail {

// sweep_map's M: one configuration switch for both maps' halves.
struct HybridHalves {
  NUSSELT_HOST_DEVICE NUSSELT_INLINE static PlanePoint whole(const CapGeometry& g, double s,
                                                             SweepTarget t, int* it) {
    return RadialHalves::whole(g, s, t, it);
  }
  NUSSELT_HOST_DEVICE static PlanePoint ellipse_lune(const CapGeometry& g, double s, SweepTarget t,
                                                     int* it) {
    return RadialHalves::ellipse_lune(g, s, t, it);
  }
  NUSSELT_HOST_DEVICE static PlanePoint lune(const CapGeometry& g, double s, SweepTarget t,
                                             int* it) {
    return ParallelHalves::lune(g, s, t, it);
  }
};

} // namespace detail

// (s, t) in [0,1]^2 -> point of the projected region, uniformly (Jacobian F).
NUSSELT_HOST_DEVICE NUSSELT_INLINE PlanePoint hybrid_map(const CapGeometry& g, double s, double t,
                                                         int* iterations = nullptr) {
  return detail::sweep_map<detail::HybridHalves>(g, s, t, iterations);
}

// Inverse of hybrid_map for a point of the region: (s, t) in [0, 1]^2.
NUSSELT_HOST_DEVICE inline Vec2<double> hybrid_map_inverse(const CapGeometry& g, PlanePoint p) {
  return sampling_map(Map::hybrid, g.config) == Map::parallel ? parallel_map_inverse(g, p)
                                                              : radial_map_inverse(g, p);
}

} // namespace nusselt
