// Directional emitters: a sun disk of angular radius alpha (sampled by projected solid
// angle, sharing the cap code with sphere lights) or, without an angle, a delta light.
#include <cmath>
#include <limits>

#include "cap_light.h"

namespace nusselt::render {
namespace {

class SunLight final : public CapLight {
public:
  SunLight(const Scene& scene, const Emitter& e, Map map)
      : CapLight(map, e.radiance), to_light_(e.to_light), sin_alpha_(std::sin(e.half_angle)),
        one_minus_cos_(2 * std::sin(e.half_angle / 2) * std::sin(e.half_angle / 2)),
        cap_radius_(e.half_angle), irradiance_(e.irradiance), radius_(scene.scene_scale) {}

  void prepare(const ShadingPoint& sp, bool need_weight, LightSetup* s) const override {
    s->begin();
    prepare_cap(sp, to_light_, sin_alpha_, one_minus_cos_, need_weight, s);
  }

  bool sample(const ShadingPoint&, const LightSetup& s, Vec2<double> u,
              LightSample* out) const override {
    // every field of *out in place (LightSample)
    if (!sample_direction(s, u, &out->w, &out->pdf)) return false;
    out->Le = Le_, out->dist = std::numeric_limits<double>::infinity(), out->delta = false;
    return true;
  }

  double pdf(const ShadingPoint&, const LightSetup& s, const V3& w, const Hit*) const override {
    return direction_pdf(s, w);
  }

  // The same chord test as the cone pdf: a direction on the rim is in the disk for both.
  Rgb radiance_escaped(const V3& w) const override {
    const V3 d = w - to_light_;
    return dot(d, d) <= 2 * one_minus_cos_ ? Le_ : Rgb(0);
  }

  double power() const override { return mean(irradiance_) * kPi * radius_ * radius_; }
  bool is_infinite() const override { return true; }
  bool normal_only() const override { return true; }

private:
  ProjectedCap<double> make_cap(const ShadingPoint& sp, Map map) const override {
    return ProjectedCap<double>::distant(to_core(to_light_), cap_radius_, to_core(sp.n), map);
  }

  V3 to_light_;
  double sin_alpha_, one_minus_cos_;
  AngularRadius cap_radius_; // its sine and cosine for the projected set-up, once
  Rgb irradiance_;
  double radius_;
};

// A delta directional light: irradiance E from one direction.
class DirectionalLight final : public Light {
public:
  DirectionalLight(const Scene& scene, const Emitter& e)
      : to_light_(e.to_light), E_(e.irradiance), radius_(scene.scene_scale) {}

  void prepare(const ShadingPoint& sp, bool, LightSetup* s) const override {
    s->begin();
    const double c = dot(to_light_, sp.n);
    s->usable = c > 0;
    s->weight = s->usable ? mean(E_) * c : 0;
  }
  bool sample(const ShadingPoint&, const LightSetup& s, Vec2<double>,
              LightSample* out) const override {
    if (!s.usable) return false;
    LightSample ls;
    ls.w = to_light_, ls.pdf = 1, ls.delta = true, ls.Le = E_;
    *out = ls;
    return true;
  }
  double pdf(const ShadingPoint&, const LightSetup&, const V3&, const Hit*) const override {
    return 0;
  }
  double power() const override { return mean(E_) * kPi * radius_ * radius_; }
  bool is_delta() const override { return true; }
  bool is_infinite() const override { return true; }
  bool normal_only() const override { return true; }

private:
  V3 to_light_;
  Rgb E_;
  double radius_;
};

} // namespace

std::unique_ptr<Light> make_sun_light(const Scene& scene, const Emitter& e, Map map) {
  if (e.half_angle > 0) return std::make_unique<SunLight>(scene, e, map);
  return std::make_unique<DirectionalLight>(scene, e);
}

} // namespace nusselt::render
