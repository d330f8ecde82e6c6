// Constant environment: radiance Le from every direction, cosine-weighted sampling.
#include <cmath>

#include "light.h"

namespace nusselt::render {
namespace {

class ConstantLight final : public Light {
public:
  ConstantLight(const Scene& scene, const Emitter& e)
      : Le_(e.radiance), radius_(scene.scene_scale) {}

  void prepare(const ShadingPoint& sp, bool, LightSetup* s) const override {
    s->begin();
    s->usable = true;
    s->cone_setup.frame = Basis(sp.n);
    s->weight = kPi * mean(Le_); // F of the whole hemisphere
  }
  bool sample(const ShadingPoint&, const LightSetup& s, Vec2<double> u,
              LightSample* out) const override {
    const double r = std::sqrt(u.x), phi = 2 * kPi * u.y;
    const V3 wl{r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - u.x))};
    if (!(wl.z > 0)) return false;
    LightSample ls;
    ls.w = s.cone_setup.frame.to_world(wl), ls.pdf = wl.z * kInvPi, ls.Le = Le_;
    *out = ls;
    return true;
  }
  double pdf(const ShadingPoint& sp, const LightSetup&, const V3& w, const Hit*) const override {
    return std::max(0.0, dot(w, sp.n)) * kInvPi;
  }
  Rgb radiance_escaped(const V3&) const override { return Le_; }
  double power() const override { return mean(Le_) * kPi * 4 * kPi * radius_ * radius_; }
  bool is_infinite() const override { return true; }
  bool normal_only() const override { return true; }

private:
  Rgb Le_;
  double radius_;
};

} // namespace

std::unique_ptr<Light> make_constant_light(const Scene& scene, const Emitter& e) {
  return std::make_unique<ConstantLight>(scene, e);
}

} // namespace nusselt::render
