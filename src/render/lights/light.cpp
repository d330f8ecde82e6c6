// What every light shares: the cone set-up, shadow-ray lengths and the factory.
#include "light.h"

#include <cmath>

namespace nusselt::render {

Vec3<double> ConeSetup::sample(Vec2<double> u) const {
  // cos(theta) = 1 - u (1 - cos alpha); sin^2 from the same product, without cancellation.
  const double t = u.x * one_minus_cos;
  const double cos_t = 1 - t, sin_t = std::sqrt(std::max(0.0, t * (2 - t)));
  const double phi = 2 * kPi * u.y;
  return to_core(frame.to_world(V3(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t)));
}

double ConeSetup::pdf(V3 w) const {
  // |w - axis|^2 = 2 (1 - cos theta): exact for tiny cones, where 1 - dot(w, axis) is not.
  const V3 d = w - frame.n;
  if (!(one_minus_cos > 0) || dot(d, d) > 2 * one_minus_cos * (1 + 1e-12) + 1e-15) return 0;
  return 1 / (2 * kPi * one_minus_cos);
}

double shadow_tmax(double dist, const V3& q) {
  return dist * (1 - 1e-6) - 1e-6 * max_comp(vmax(q, -q));
}

std::vector<std::unique_ptr<Light>> make_lights(const Scene& scene, Map map) {
  std::vector<std::unique_ptr<Light>> lights;
  for (const Emitter& e : scene.emitters) {
    switch (e.kind) {
    case Emitter::Kind::sphere_area:
      lights.push_back(make_sphere_light(scene, e, map));
      break;
    case Emitter::Kind::mesh_area:
      lights.push_back(make_mesh_area_light(scene, e));
      break;
    case Emitter::Kind::point:
      lights.push_back(make_point_light(scene, e));
      break;
    case Emitter::Kind::directional:
      lights.push_back(make_sun_light(scene, e, map));
      break;
    case Emitter::Kind::constant:
      lights.push_back(make_constant_light(scene, e));
      break;
    case Emitter::Kind::spot:
      lights.push_back(make_spot_light(scene, e));
      break;
    case Emitter::Kind::envmap:
      lights.push_back(make_envmap_light(scene, e));
      break;
    }
  }
  return lights;
}

} // namespace nusselt::render
