// Area light on an analytic sphere: its cap of directions, by projected solid angle.
#include <cmath>

#include "cap_light.h"

namespace nusselt::render {
namespace {

class SphereLight final : public CapLight {
public:
  SphereLight(const Scene& scene, const Emitter& e, Map map)
      : CapLight(map, e.radiance), shape_index_(e.shape),
        center_(scene.shapes[size_t(e.shape)].center),
        radius_(scene.shapes[size_t(e.shape)].radius),
        flip_normals_(scene.shapes[size_t(e.shape)].flip_normals) {}

  void prepare(const ShadingPoint& sp, bool need_weight, LightSetup* s) const override {
    s->begin();
    if (sp.shape == shape_index_) return; // a convex light does not light itself
    const V3 c = center_;
    const double r = radius_;
    if (map_ != Map::cone) {
      if (need_weight && weigh_from_outside(sp, s)) return;
      // the core's own set-up, which finds inside or outside itself (inside: the hemisphere)
      build_projected(sp, need_weight, s);
      s->inside = s->cap.configuration() == Configuration::inside;
      if (faces(s->inside))
        finish_projected(need_weight, s);
      else
        s->configuration = int(s->inside ? Configuration::inside : Configuration::invisible);
      return;
    }
    const V3 v = c - sp.o;
    const double d = length(v);
    s->inside = !(d > r);
    if (!faces(s->inside)) {
      s->configuration = int(s->inside ? Configuration::inside : Configuration::invisible);
      return;
    }
    if (s->inside) { // the hemisphere, from the core
      build(sp, s);
      finish_projected(need_weight, s);
      return;
    }
    // the cone's: its axis and 1 - cos(alpha), nothing the projected maps would use
    const double sin_a = r / d, cos_a = std::sqrt((d - r) * (d + r)) / d;
    prepare_cap(sp, v / d, sin_a, sin_a * sin_a / (1 + cos_a), need_weight, s);
  }

  bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double> u,
              LightSample* out) const override {
    // every field of *out in place (LightSample)
    if (!sample_direction(s, u, &out->w, &out->pdf)) return false;
    out->dist = sphere_distance(center_, radius_, sp.o, out->w);
    out->Le = Le_, out->delta = false;
    return true;
  }

  double pdf(const ShadingPoint&, const LightSetup& s, const V3& w, const Hit*) const override {
    return direction_pdf(s, w);
  }

  Rgb radiance_at(const Hit& h, const V3& w) const override {
    return dot(w, h.n) < 0 ? Le_ : Rgb(0);
  }

  double power() const override { return mean(Le_) * kPi * 4 * kPi * radius_ * radius_; }

  // pbrt-v4's for a diffuse area light on a sphere: normals in every direction (theta_o =
  // pi), each emitting into its hemisphere (theta_e = pi/2), phi = max(Le) pi area. Ours:
  // F <= pi sin^2(alpha) = pi r^2 / d^2, and the cap lies within any sphere holding the box.
  bool bounds(LightBounds* b) const override {
    const double r = radius_;
    b->lo = center_ - V3(r), b->hi = center_ + V3(r);
    b->w = V3(0, 0, 1), b->cos_o = -1, b->cos_e = 0, b->two_sided = false;
    b->phi = max_comp(Le_) * kPi * 4 * kPi * r * r;
    b->emission = mean(Le_) * kPi * r * r;
    b->radiance = b->radiance_sum = mean(Le_);
    return true;
  }

private:
  ProjectedCap<double> make_cap(const ShadingPoint& sp, Map map) const override {
    return ProjectedCap<double>::sphere(to_core(center_), radius_, to_core(sp.o), to_core(sp.n),
                                        map);
  }

  // The irradiance weight of a fully visible sphere seen from outside, before any cap.
  bool weigh_from_outside(const ShadingPoint& sp, LightSetup* s) const {
    const V3 v = center_ - sp.o;
    const double d = length(v), r = radius_;
    if (!(d > r) || !faces(false)) return false;
    return weigh_fully_visible(r / d, dot(v, sp.n) / d, s);
  }

  // From outside, the first hit is on the outward-facing side; from inside, the inward.
  bool faces(bool inside) const { return inside == flip_normals_; }

  int shape_index_;
  // the shape's, here: a light tree weighs a cluster of lights whose shapes lie far apart
  V3 center_;
  double radius_;
  bool flip_normals_;
};

} // namespace

std::unique_ptr<Light> make_sphere_light(const Scene& scene, const Emitter& e, Map map) {
  return std::make_unique<SphereLight>(scene, e, map);
}

} // namespace nusselt::render
