// Mitsuba's spot light: a point light of intensity I along its local +z, full out to
// beam_width, falling linearly in angle to 0 at cutoff_angle, optionally through a
// projected texture (uv = 1/2 + (x, y) / (2 z tan(cutoff))).
#include <cmath>

#include "light.h"
#include "local_frame.h"

namespace nusselt::render {
namespace {

class SpotLight final : public Light {
public:
  SpotLight(const Scene& scene, const Emitter& e)
      : position_(e.position), I_(e.intensity), frame_(e.to_world), cutoff_(e.cutoff),
        beam_(e.beam), cos_cutoff_(std::cos(e.cutoff)), cos_beam_(std::cos(e.beam)),
        tan_cutoff_(std::tan(e.cutoff)),
        texture_(e.texture >= 0 ? &scene.textures[size_t(e.texture)] : nullptr) {
    // power: I times the solid angle weighted by the falloff (midpoint rule in theta)
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      const double th = (i + 0.5) * cutoff_ / n;
      beam_solid_angle_ += 2 * kPi * falloff(std::cos(th)) * std::sin(th) * cutoff_ / n;
    }
  }

  void prepare(const ShadingPoint& sp, bool, LightSetup* s) const override {
    s->begin();
    const V3 v = position_ - sp.o;
    const double d2 = dot(v, v), c = dot(v, sp.n);
    if (!(d2 > 0 && c > 0)) return;
    const double d = std::sqrt(d2);
    const double f = falloff(frame_.to_local(-v / d).z);
    s->usable = f > 0;
    s->weight = s->usable ? mean(I_) * f * c / (d2 * d) : 0;
  }
  bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double>,
              LightSample* out) const override {
    const V3 v = position_ - sp.o;
    const double dist = length(v);
    if (!s.usable || !(dist > 0)) return false;
    LightSample ls;
    ls.w = v / dist, ls.dist = dist, ls.pdf = 1, ls.delta = true;
    const V3 l = frame_.to_local(-ls.w);
    Rgb I = falloff(l.z) * I_;
    if (texture_)
      I = I * texture_->eval(0.5 + 0.5 * l.x / (l.z * tan_cutoff_),
                             0.5 + 0.5 * l.y / (l.z * tan_cutoff_));
    ls.Le = I / (dist * dist);
    *out = ls;
    return true;
  }
  double pdf(const ShadingPoint&, const LightSetup&, const V3&, const Hit*) const override {
    return 0;
  }
  double power() const override {
    return mean(I_) * beam_solid_angle_ * (texture_ ? mean(texture_->mean()) : 1);
  }
  bool is_delta() const override { return true; }
  // As pbrt-v4's spot: emission about the axis within the beam (theta_o) plus the falloff
  // (theta_e); the weight (prepare) is at most mean(I) cos / d^2, as a point light's.
  bool bounds(LightBounds* b) const override {
    b->lo = b->hi = position_;
    b->w = frame_.to_world(V3(0, 0, 1));
    b->cos_o = cos_beam_, b->cos_e = std::cos(cutoff_ - beam_), b->two_sided = false;
    b->phi = 4 * kPi * max_comp(I_) * (texture_ ? max_comp(vmax(texture_->mean(), Rgb(1))) : 1);
    b->emission = mean(I_);
    return true;
  }

private:
  // Mitsuba's profile at cos(theta) from the axis
  double falloff(double c) const {
    if (!(c > cos_cutoff_)) return 0;
    if (c >= cos_beam_) return 1;
    return (cutoff_ - std::acos(c)) / (cutoff_ - beam_);
  }

  V3 position_;
  Rgb I_;
  LocalFrame frame_;
  double cutoff_, beam_, cos_cutoff_, cos_beam_, tan_cutoff_;
  const Texture* texture_;
  double beam_solid_angle_ = 0;
};

} // namespace

std::unique_ptr<Light> make_spot_light(const Scene& scene, const Emitter& e) {
  return std::make_unique<SpotLight>(scene, e);
}

} // namespace nusselt::render
