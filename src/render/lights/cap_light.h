// Sphere and sun lights (internal): both are a spherical cap of directions seen from the
// shading point, sampled with the projected maps (nusselt::ProjectedCap) or, for the cone
// baseline, with a cheap cone set-up of their own. This is their shared code.
#pragma once
#include "light.h"

namespace nusselt::render {

class CapLight : public Light {
public:
  void complete(const ShadingPoint& sp, LightSetup* s) const final {
    if (!s->deferred) return;
    if (s->cap_for_weight)
      s->cap.complete_for(map_); // the same cap as build()'s, field for field
    else
      build(sp, s);
    s->deferred = false, s->cap_for_weight = false;
    s->usable = !s->cap.empty();
  }

protected:
  CapLight(Map map, Rgb Le) : map_(map), Le_(Le) {}

  // The light's projected cap seen from sp, set up for `map` (Map::cone: the geometry
  // without the radial map's own fields, for F).
  virtual ProjectedCap<double> make_cap(const ShadingPoint& sp, Map map) const = 0;
  // Builds it in s for the map in use (in place: LightSetup::build_cap).
  void build(const ShadingPoint& sp, LightSetup* s) const {
    s->build_cap([&] { return make_cap(sp, map_); });
  }
  // The cap of a projected map's set-up; with a weight, set up for the parallel map, which
  // leaves out the radial map's own fields (an ellipse+lune's two arctangents and sector
  // area, ~200 instructions): irradiance selection weighs every light and samples one, and
  // complete() adds them to the one it samples or asks a pdf. Only partial caps have them.
  void build_projected(const ShadingPoint& sp, bool need_weight, LightSetup* s) const {
    if (!need_weight) return build(sp, s);
    s->build_cap([&] { return make_cap(sp, Map::parallel); });
    s->cap_for_weight = s->cap.lacks_fields_for(map_);
    s->deferred = s->cap_for_weight;
  }

  // Irradiance selection asks every light for its weight mean(Le) F at every shading point
  // and samples one of them. A fully visible cap's F is its ellipse's area,
  // pi ax ay = pi sin^2(alpha) sin(beta): the weight needs no cap, which the projected maps
  // build only when the light is sampled or its pdf is asked (complete()) and the cone never
  // needs. Partial caps (and those within 1e-9 of it) take the full set-up: their F has the
  // lune. True where the set-up is done.
  bool weigh_fully_visible(double sin_alpha, double sin_beta, LightSetup* s) const {
    if (!(sin_beta > sin_alpha * (1 + 1e-9))) return false;
    const double F = kPi * sin_alpha * sin_alpha * sin_beta;
    if (!(F >= 1e-300)) return false; // the core decides what is too small to sample
    s->usable = true;
    s->configuration = int(Configuration::ellipse);
    s->weight = mean(Le_) * F;
    s->deferred = !s->cone;
    return true;
  }

  // Finishes a set-up from the cap's axis (unit, towards the light), sin(alpha) and
  // 1 - cos(alpha). The projected cap is built only where it is needed: for the projected
  // maps always (deferred for a fully visible weight), for the cone only for the irradiance
  // weight of a partial cap.
  void prepare_cap(const ShadingPoint& sp, V3 axis, double sin_alpha, double one_minus_cos,
                   bool need_weight, LightSetup* s) const {
    s->ready = true;
    const double sb = dot(axis, sp.n); // sin(beta)
    if (map_ == Map::cone) {
      s->cone = true;
      s->cone_setup.frame = Basis(axis);
      s->cone_setup.one_minus_cos = one_minus_cos;
      s->usable = sb > -sin_alpha && one_minus_cos > 0;
      s->configuration = int(sb >= sin_alpha ? Configuration::ellipse
                             : sb >= 0       ? Configuration::ellipse_lune
                             : s->usable     ? Configuration::lune
                                             : Configuration::invisible);
      if (need_weight && s->usable && !weigh_fully_visible(sin_alpha, sb, s)) {
        build(sp, s);
        s->weight = mean(Le_) * s->cap.projected_solid_angle();
      }
      return;
    }
    s->cone = false;
    if (need_weight && weigh_fully_visible(sin_alpha, sb, s)) return;
    build_projected(sp, need_weight, s);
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
