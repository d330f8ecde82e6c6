// Sphere and sun lights (internal): both are a spherical cap of directions seen from the
// shading point, sampled with the projected maps (nusselt::ProjectedCap) or, for the cone
// baseline, with a cheap cone set-up of their own. This is their shared code.
#pragma once
#include "light.h"

namespace nusselt::render {

class CapLight : public Light {
protected:
  CapLight(Map map, Rgb Le) : map_(map), Le_(Le) {}

  // Finishes a set-up from the cap's axis (unit, towards the light), sin(alpha) and
  // 1 - cos(alpha); make_cap() builds the projected cap for the map in use (called only
  // where it is needed: always for the projected maps, for the cone only for an irradiance
  // weight, where the set-up for Map::cone gives F without the radial map's own fields).
  template <class MakeCap>
  void prepare_cap(const ShadingPoint& sp, V3 axis, double sin_alpha, double one_minus_cos,
                   bool need_weight, const MakeCap& make_cap, LightSetup* s) const {
    s->ready = true;
    if (map_ == Map::cone) {
      const double sb = dot(axis, sp.n); // sin(beta)
      s->cone = true;
      s->cone_setup.frame = Basis(axis);
      s->cone_setup.one_minus_cos = one_minus_cos;
      s->usable = sb > -sin_alpha && one_minus_cos > 0;
      s->configuration = int(sb >= sin_alpha ? Configuration::ellipse
                             : sb >= 0       ? Configuration::ellipse_lune
                             : s->usable     ? Configuration::lune
                                             : Configuration::invisible);
      if (need_weight && s->usable) {
        s->build_cap(make_cap);
        s->weight = mean(Le_) * s->cap.projected_solid_angle();
      }
      return;
    }
    s->cone = false;
    s->build_cap(make_cap);
    finish_projected(need_weight, s);
  }
  // A set-up whose cap is already built (and sampled with the map in use).
  void finish_projected(bool need_weight, LightSetup* s) const {
    s->ready = true;
    s->configuration = int(s->cap.configuration());
    s->usable = !s->cap.empty();
    s->weight = need_weight && s->usable ? mean(Le_) * s->cap.projected_solid_angle() : 0;
  }

  // A direction from the set-up and its solid-angle pdf.
  bool sample_direction(const LightSetup& s, Vec2<double> u, V3* w, double* pdf) const {
    if (!s.usable) return false;
    if (s.cone) {
      *w = from_core(s.cone_setup.sample(u));
      *pdf = 1 / (2 * kPi * s.cone_setup.one_minus_cos);
      return true;
    }
    const auto ds = s.cap.sample(map_, Vec2<double>{u.x, u.y});
    if (!(ds.pdf > 0)) return false;
    *w = from_core(ds.direction); // unit to 4 ulps (nusselt selftest, not_unit), as the cone's
    *pdf = ds.pdf;
    return true;
  }
  double direction_pdf(const LightSetup& s, V3 w) const {
    if (!s.usable) return 0;
    return s.cone ? s.cone_setup.pdf(w) : s.cap.pdf(map_, to_core(w));
  }

  Map map_;
  Rgb Le_;
};

} // namespace nusselt::render
