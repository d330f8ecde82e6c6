// Benchmark workload shared by nusselt_bench and nusselt_bench_profile (issue 3): the
// configuration classes, their fixed-seed tables, the uniform-cone baseline a renderer
// would use, and the one-iteration kernels (set-up + one sample to a world direction).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <nusselt/nusselt.h>

#include "common/rng.h"

namespace nusselt {
namespace bench {

enum class Strategy { cone, parallel, radial, hybrid };
enum class Class { ellipse, ellipse_lune, lune, sun_full, sun_horizon, large, mix };

constexpr Strategy kStrategies[] = {Strategy::cone, Strategy::parallel, Strategy::radial,
                                    Strategy::hybrid};
constexpr Class kClasses[] = {Class::ellipse,     Class::ellipse_lune, Class::lune, Class::sun_full,
                              Class::sun_horizon, Class::large,        Class::mix};

constexpr Map strategy_map(Strategy s) {
  return s == Strategy::cone       ? Map::cone
         : s == Strategy::parallel ? Map::parallel
         : s == Strategy::radial   ? Map::radial
                                   : Map::hybrid;
}
inline const char* strategy_name(Strategy s) {
  return map_name(strategy_map(s));
}
inline const char* class_name(Class c) {
  switch (c) {
  case Class::ellipse:
    return "ellipse";
  case Class::ellipse_lune:
    return "ellipse_lune";
  case Class::lune:
    return "lune";
  case Class::sun_full:
    return "sun_full";
  case Class::sun_horizon:
    return "sun_horizon";
  case Class::large:
    return "large";
  case Class::mix:
    return "mix";
  }
  return "?";
}
inline bool parse_class(const std::string& s, Class* c) {
  for (Class k : kClasses)
    if (s == class_name(k)) return *c = k, true;
  return false;
}
inline bool parse_strategy(const std::string& s, Strategy* out) {
  for (Strategy k : kStrategies)
    if (s == strategy_name(k)) return *out = k, true;
  return false;
}

constexpr double kSunAlpha = 0.00465;
constexpr size_t kTableSize = 4096;    // configurations per class (mix: 6 x 1024 = 6144)
constexpr size_t kUTableSize = 4099;   // (s, t) pairs, prime so it drifts against the table
constexpr uint64_t kSeed = 0x5eed2018; // fixed: every run and machine sees the same tables

// Local (alpha, beta) of one configuration, drawn from its class (issue 3's ranges).
struct Angles {
  double alpha, beta;
  bool sun;
};

inline Angles draw_angles(Class c, Pcg32& rng) {
  auto uni = [&rng](double a, double b) { return a + (b - a) * rng.next_double(); };
  // Open intervals: redraw the (measure-zero) endpoint.
  auto open = [&](double a, double b) {
    double x;
    do x = uni(a, b);
    while (!(x > a && x < b));
    return x;
  };
  switch (c) {
  case Class::ellipse: {
    const double a = uni(0.01, 1.2);
    return {a, uni(a, kHalfPi), false};
  }
  case Class::ellipse_lune: {
    const double a = uni(0.05, 1.5);
    double b;
    do b = uni(0, a);
    while (!(b < a));
    return {a, b, false};
  }
  case Class::lune: {
    const double a = uni(0.05, 1.5);
    return {a, open(-a, 0), false};
  }
  case Class::sun_full:
    return {kSunAlpha, uni(kSunAlpha, kHalfPi), true};
  case Class::sun_horizon:
    return {kSunAlpha, open(-kSunAlpha, kSunAlpha), true};
  case Class::large: {
    const double a = uni(1.2, 1.55);
    double b;
    do b = uni(-a, kHalfPi);
    while (!(b > -a));
    return {a, b, false};
  }
  case Class::mix:
    break;
  }
  return {0, 0, false};
}

// The fixed world-space scene: shading point and (unit) normal. Every configuration puts
// the light at elevation beta above this tangent plane, at a random azimuth.
template <class T>
struct Scene {
  Vec3<T> p{T(0.25), T(-0.5), T(1.0)};
  Vec3<T> n{T(0.36), T(0.48), T(0.8)}; // unit: 0.36^2 + 0.48^2 + 0.8^2 = 1
};

// One configuration, in the API type: a sphere light (centre pos, radius) or a sun (unit
// direction pos, radius 0). Of a sun, the light constants a renderer computes once per
// light: omc = 1 - cos(alpha) for its cone sampler, and for the projected set-up the angle
// with its sine and cosine (AngularRadius; a sphere's depend on the distance). Before round
// 13 the projected set-up of a sun took the angle and evaluated its sine and cosine.
template <class T>
struct Light {
  Vec3<T> pos;
  T radius;
  T sun_omc;
  bool sun;
  AngularRadius sun_radius{0};
};

template <class T>
Light<T> make_light(const Angles& a, Pcg32& rng) {
  const Scene<double> sc;
  const Vec3<double> n = sc.n;
  const Vec3<double> t1 = detail::any_orthonormal(n), t2 = cross(n, t1);
  const double phi = kTwoPi * rng.next_double();
  const Vec3<double> c = (std::cos(a.beta) * std::cos(phi)) * t1 +
                         (std::cos(a.beta) * std::sin(phi)) * t2 + std::sin(a.beta) * n;
  if (a.sun)
    return {vec_cast<T>(c), T(0), T(detail::one_minus_cos(a.alpha)), true,
            AngularRadius(double(T(a.alpha)))};
  const double r = 0.5 + rng.next_double(); // radius in [0.5, 1.5): scale must not matter
  const double d = r / std::sin(a.alpha);
  return {vec_cast<T>(sc.p + d * c), T(r), T(0), false};
}

inline std::vector<Angles> angle_table(Class c) {
  Pcg32 rng(kSeed, uint64_t(c) + 1);
  std::vector<Angles> out;
  if (c != Class::mix) {
    for (size_t i = 0; i < kTableSize; ++i) out.push_back(draw_angles(c, rng));
    return out;
  }
  // Equal weights: 1024 of each of the six classes, then a seeded Fisher-Yates shuffle.
  for (size_t i = 0; i < 6 * 1024; ++i) out.push_back(draw_angles(kClasses[i % 6], rng));
  for (size_t i = out.size() - 1; i > 0; --i) std::swap(out[i], out[rng.next_u32() % (i + 1)]);
  return out;
}

template <class T>
std::vector<Light<T>> light_table(Class c) {
  Pcg32 rng(kSeed ^ 0xabcdef, uint64_t(c) + 101);
  std::vector<Light<T>> out;
  for (const Angles& a : angle_table(c)) out.push_back(make_light<T>(a, rng));
  return out;
}

template <class T>
std::vector<Vec2<T>> u_table() {
  Pcg32 rng(kSeed, 999);
  std::vector<Vec2<T>> out(kUTableSize);
  for (auto& u : out) {
    if (sizeof(T) == 4)
      u = {T(rng.next_float()), T(rng.next_float())};
    else
      u = {T(rng.next_double()), T(rng.next_double())};
  }
  return out;
}

// ---- the baseline: uniform cone sampling as a renderer does it, in the API type --------
// (pbrt-v4 SphereLight / SampleUniformCone: axis to the centre, 1 - cos from sin^2, Duff
// et al. frame, one sincos; no projected geometry at all).
template <class T>
struct ConeSetup {
  Vec3<T> w, b1, b2;
  T omc; // 1 - cos(alpha)
  bool empty;
};

template <class T>
inline ConeSetup<T> cone_setup(const Light<T>& l, const Scene<T>& sc) {
  ConeSetup<T> c;
  T omc;
  Vec3<T> w;
  if (l.sun) {
    w = l.pos;
    omc = l.sun_omc;
  } else {
    const Vec3<T> v = l.pos - sc.p;
    const T d2 = dot(v, v);
    w = (T(1) / std::sqrt(d2)) * v;
    const T sin2 = l.radius * l.radius / d2;
    omc = sin2 / (1 + std::sqrt(std::max(T(0), 1 - sin2)));
  }
  const T sign = std::copysign(T(1), w.z);
  const T a = T(-1) / (sign + w.z), b = w.x * w.y * a;
  c.b1 = {1 + sign * w.x * w.x * a, sign * b, -sign * w.x};
  c.b2 = {b, sign + w.y * w.y * a, -w.y};
  c.w = w;
  c.omc = omc;
  c.empty = !(omc > 0);
  return c;
}

template <class T>
inline DirectionSample<T> cone_sample(const ConeSetup<T>& c, Vec2<T> u) {
  const T h = u.x * c.omc;
  const T sin_g = std::sqrt(std::max(T(0), h * (2 - h)));
  const T phi = T(kTwoPi) * u.y;
  const T cp = std::cos(phi), sp = std::sin(phi);
  const Vec3<T> d = (sin_g * cp) * c.b1 + (sin_g * sp) * c.b2 + (1 - h) * c.w;
  return {d, d, T(1) / (T(kTwoPi) * c.omc)};
}

// ---- the projected caps: world-space set-up through the public API ---------------------
// For the map that samples it, as a renderer knows its strategy when it sets up a light
// (the parallel map's set-up leaves out the radial map's own arctangents); Map::radial, the
// default, sets up for any map.
template <class T>
inline ProjectedCap<T> cap_setup(const Light<T>& l, const Scene<T>& sc, Map map = Map::radial) {
  return l.sun ? ProjectedCap<T>::distant(l.pos, l.sun_radius, sc.n, map)
               : ProjectedCap<T>::sphere(l.pos, l.radius, sc.p, sc.n, map);
}

// One renderer iteration: set-up for configuration l, one sample to a world direction.
// The strategy is a template argument so that the timed loop has no strategy branch.
template <Strategy S, class T>
inline DirectionSample<T> sample_once(const Light<T>& l, const Scene<T>& sc, Vec2<T> u,
                                      int* iterations = nullptr) {
  if (S == Strategy::cone) return cone_sample(cone_setup(l, sc), u);
  constexpr Map map = strategy_map(S);
  return cap_setup(l, sc, map).sample(map, u, iterations);
}

} // namespace bench
} // namespace nusselt
