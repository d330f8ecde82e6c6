// Point light: a delta light of intensity I, irradiance I / d^2.
#include "light.h"

namespace nusselt::render {
namespace {

class PointLight final : public Light {
public:
  explicit PointLight(const Emitter& e) : position_(e.position), I_(e.intensity) {}

  void prepare(const ShadingPoint& sp, bool, LightSetup* s) const override {
    s->begin();
    const V3 v = position_ - sp.o;
    const double d2 = dot(v, v), c = dot(v, sp.n);
    s->usable = d2 > 0 && c > 0;
    s->weight = s->usable ? mean(I_) * c / (d2 * std::sqrt(d2)) : 0;
  }
  bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double>,
              LightSample* out) const override {
    const V3 d = position_ - sp.o;
    const double dist = length(d);
    if (!s.usable || !(dist > 0)) return false;
    LightSample ls;
    ls.w = d / dist, ls.dist = dist, ls.pdf = 1, ls.delta = true;
    ls.Le = I_ / (dist * dist);
    *out = ls;
    return true;
  }
  double pdf(const ShadingPoint&, const LightSetup&, const V3&, const Hit*) const override {
    return 0;
  }
  double power() const override { return mean(I_) * 4 * kPi; }
  bool is_delta() const override { return true; }
  // pbrt-v4's: a point emitting everywhere (theta_o = pi, theta_e = pi/2), phi = 4 pi max(I).
  // Ours: weight = mean(I) cos / d^2.
  bool bounds(LightBounds* b) const override {
    b->lo = b->hi = position_;
    b->w = V3(0, 0, 1), b->cos_o = -1, b->cos_e = 0, b->two_sided = false;
    b->phi = 4 * kPi * max_comp(I_);
    b->emission = mean(I_);
    return true;
  }

private:
  V3 position_;
  Rgb I_;
};

} // namespace

std::unique_ptr<Light> make_point_light(const Scene&, const Emitter& e) {
  return std::make_unique<PointLight>(e);
}

} // namespace nusselt::render
