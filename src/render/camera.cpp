#include "camera.h"

#include <cmath>
#include <string>

namespace nusselt::render {

double focal_length_to_diagonal_fov(double mm) {
  return 2 * std::atan(std::sqrt(36.0 * 36 + 24 * 24) / (2 * mm)) * 180 / kPi;
}

// Mitsuba's parse_fov: every axis converted to x through the film's aspect.
double fov_x(const Scene& s, double aspect) {
  std::string axis = s.fov_axis;
  if (axis == "smaller") axis = aspect > 1 ? "y" : "x";
  if (axis == "larger") axis = aspect > 1 ? "x" : "y";
  const double t = std::tan(s.fov * kPi / 360);
  double tx = t; // "x"
  if (axis == "y") tx = t * aspect;
  if (axis == "diagonal") tx = t / std::sqrt(1 + 1 / (aspect * aspect));
  return 2 * std::atan(tx) * 180 / kPi;
}

Camera::Camera(const Scene& s, int width, int height, bool crop)
    : m(s.camera_to_world), fw(width), fh(height), near_clip(s.near_clip),
      ortho(s.sensor == SensorKind::orthographic) {
  origin = m.point(V3(0));
  forward = normalize(m.vector(V3(0, 0, 1)));
  const double aspect = double(fw) / fh;
  if (ortho) {
    tx = 1, ty = 1 / aspect; // camera space [-1, 1] across the film's width
  } else {
    tx = std::tan(fov_x(s, aspect) * kPi / 360), ty = tx / aspect;
  }
  if (crop) cx = s.crop_x, cy = s.crop_y;
}

Vec2<double> filter_offset(FilterKind f, Vec2<double> u) {
  switch (f) {
  case FilterKind::box:
    return {u.x - 0.5, u.y - 0.5};
  case FilterKind::tent: {
    auto tent = [](double v) { return v < 0.5 ? std::sqrt(2 * v) - 1 : 1 - std::sqrt(2 - 2 * v); };
    return {tent(u.x), tent(u.y)};
  }
  default: { // Gaussian, stddev 0.5, truncated at radius 2 (radially)
    const double s = 0.5, R = 2;
    const double r = s * std::sqrt(-2 * std::log(1 - u.x * (1 - std::exp(-R * R / (2 * s * s)))));
    const double phi = 2 * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi)};
  }
  }
}

int filter_radius(FilterKind f) {
  return f == FilterKind::gaussian ? 2 : 1;
}

} // namespace nusselt::render
