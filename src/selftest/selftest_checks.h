// Invariant checks of one sample of a ProjectedCap, shared by `nusselt selftest`, the tests and
// the libFuzzer targets (fuzz/). Header-only; the reference is computed in long double from the
// very inputs the cap was built from, so it does not share the core's arithmetic.
//
// For each (cap, map, u) it checks:
//   nan / inf     any component of direction, local or pdf
//   outside       angle(direction, centre) > alpha + tol      (long double)
//   below         projected maps: local z < 0, or direction . n < -tol (world space)
//   not_unit      | |direction| - 1 | > tol
//   pdf_zero      pdf <= 0 while the direction is strictly above the horizon
//   pdf_mismatch  |pdf - cap.pdf(direction)| > tol
//   inverse       |invert(direction) - u| > tol(u), tol scaled by the map's local
//                 conditioning (1 / smallest singular value of d direction / d u), and,
//                 where u is not determined by the direction (the map is not one-to-one
//                 there), the backward error: |sample(invert(direction)) - direction| >
//                 64 (eps_T + 1e-15) + 4 x how far 64 T-ulps of u move the sample there
// and measures the area-preservation error | |dw/ds x dw/dt| pdf - 1 | by finite differences
// (double caps, interior u only).
#pragma once
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include <nusselt/nusselt.h>

namespace nusselt::selftest {

enum Flag : unsigned {
  kNan = 1u << 0,
  kInf = 1u << 1,
  kOutside = 1u << 2,
  kBelow = 1u << 3,
  kNotUnit = 1u << 4,
  kPdfZero = 1u << 5,
  kPdfMismatch = 1u << 6,
  kInverse = 1u << 7,
  kHorizonPdf = 1u << 8, // informational: pdf 0 on the horizon (cos / F underflows in T)
  kConeBelow = 1u << 9,  // informational: the cone baseline samples below the horizon
};
constexpr int kFlagCount = 10;
inline const char* flag_name(int i) {
  static const char* names[kFlagCount] = {"nan",          "inf",       "outside",      "below",
                                          "not_unit",     "pdf_zero",  "pdf_mismatch", "inverse",
                                          "horizon_pdf0", "cone_below"};
  return names[i];
}
// Flags that make the selftest fail.
constexpr unsigned kFailureFlags =
    kNan | kInf | kOutside | kBelow | kNotUnit | kPdfZero | kPdfMismatch | kInverse;

using ld = long double;

struct LVec {
  ld x, y, z;
};
inline ld ldot(LVec a, LVec b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline LVec lcross(LVec a, LVec b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline ld llen(LVec a) {
  return std::sqrt(ldot(a, a));
}
inline LVec lnorm(LVec a) {
  const ld l = llen(a);
  return {a.x / l, a.y / l, a.z / l};
}
template <class T>
LVec lvec(Vec3<T> v) {
  return {ld(v.x), ld(v.y), ld(v.z)};
}
// Angle between unit-ish vectors, well conditioned for all angles.
inline ld langle(LVec a, LVec b) {
  return std::atan2(llen(lcross(a, b)), ldot(a, b));
}

// The light as the caller described it, in the frame `direction` is expressed in.
struct Reference {
  LVec centre{1, 0, 0};    // unit direction to the cap centre
  ld alpha = 0;            // half-angle
  LVec normal{0, 0, 1};    // unit shading normal
  bool hemisphere = false; // point inside the sphere: any direction above the horizon
  bool world = false;      // checks use `direction` and `normal`, not `local`
  // Conditioning of the set-up itself: the core computes in double, so a world-space cap is
  // only determined to ~eps_double in the centre and to eps_double tan(alpha) in alpha
  // (alpha = asin(r / d) with d rounded); added to the inside-the-cap tolerance.
  ld setup_tol = 0;
};

// Reference of ProjectedCap<T>::local(alpha, beta). The documented reading of angles within
// 1e-7 beyond +-pi/2 (float's nearest pi/2 lies 4.4e-8 above it) as +-pi/2 is part of the
// contract: a cap of radius 1e-125 at beta = pi/2 + 9e-8 is the cap at pi/2 (fuzz_core
// regress-clamp-zenith).
template <class T>
Reference local_reference(T alpha, T beta) {
  Reference r;
  const ld b = std::max<ld>(-ld(kHalfPi), std::min<ld>(ld(beta), ld(kHalfPi)));
  r.centre = {std::cos(b), 0, std::sin(b)};
  r.alpha = std::min<ld>(ld(alpha), ld(kHalfPi));
  return r;
}

// Reference of ProjectedCap<T>::sphere(c, radius, p, n). core_inside: the cap's own verdict
// (Configuration::inside), accepted where d and r agree to rounding (a point on the sphere).
template <class T>
Reference sphere_reference(Vec3<T> c, T radius, Vec3<T> p, Vec3<T> n, bool core_inside) {
  Reference r;
  const LVec v{ld(c.x) - ld(p.x), ld(c.y) - ld(p.y), ld(c.z) - ld(p.z)};
  const ld d = llen(v);
  r.world = true;
  r.normal = lnorm(lvec(n));
  if (d <= ld(radius) || (core_inside && d <= ld(radius) * (1 + 1e-14L))) {
    r.hemisphere = true;
    return r;
  }
  r.centre = {v.x / d, v.y / d, v.z / d};
  r.alpha = std::asin(ld(radius) / d);
  const ld cot = std::sqrt((d - ld(radius)) * (d + ld(radius))); // d cos(alpha)
  const ld tan_a = cot > 0 ? ld(radius) / cot : 1e300L;
  r.setup_tol = std::min<ld>(1, 16 * ld(2.220446049250313e-16) * (1 + tan_a));
  return r;
}

// Reference of ProjectedCap<T>::distant(dir, angular_radius, n).
template <class T>
Reference distant_reference(Vec3<T> dir, T angular_radius, Vec3<T> n) {
  Reference r;
  r.world = true;
  r.normal = lnorm(lvec(n));
  r.centre = lnorm(lvec(dir));
  r.alpha = ld(angular_radius);
  r.setup_tol = 16 * ld(2.220446049250313e-16);
  return r;
}

struct CheckResult {
  unsigned flags = 0;
  double outside_excess = 0; // (angle - alpha) / eps_T when positive
  double inverse_error = 0;  // max |invert(w) - u| (with wrap-around in t where periodic)
  double inverse_ratio = 0;  // inverse_error / its tolerance
  double pdf_rel_error = 0;
  double area_error = -1; // < 0: not measured
};

// Direction of sample(map, u) of the double twin, for the finite differences: in the local
// frame, since the rotation to world space preserves areas and singular values but its
// rounding (1e-16 absolute) would swamp the differences of tiny caps.
inline Vec3<double> twin_dir(const ProjectedCap<double>& twin, Map map, double s, double t) {
  return twin.sample(map, {s, t}).local;
}

struct Jacobian {
  Vec3<double> ds, dt;
  bool resolved = true; // both columns well above the rounding of the directions
};

// d direction / d u by differences, local to the point: the step is 2^-20, or a quarter of
// the distance to the nearest edge of that coordinate (the maps have square-root behaviour
// at some edges, so a wider stencil would not be local); one-sided at an edge.
// side_s, side_t: 0 central (where it fits), +1 forward, -1 backward.
inline Jacobian fd_jacobian(const ProjectedCap<double>& twin, Map map, double s, double t,
                            double h0, int side_s, int side_t) {
  Jacobian j;
  auto diff = [&](int side, bool along_s) {
    const double x = along_s ? s : t;
    const double dist = std::min(x, 1 - x);
    double h = h0;
    if (dist > 0 && dist < 4 * h0) h = dist / 4;
    if (h < 0x1p-40) j.resolved = false;
    double lo = x, hi = x;
    if (side >= 0) hi = std::min(1.0, x + h);
    if (side <= 0) lo = std::max(0.0, x - h);
    if (hi == lo) hi = std::min(1.0, x + h), lo = std::max(0.0, x - h);
    const Vec3<double> a = along_s ? twin_dir(twin, map, hi, t) : twin_dir(twin, map, s, hi);
    const Vec3<double> b = along_s ? twin_dir(twin, map, lo, t) : twin_dir(twin, map, s, lo);
    const Vec3<double> d = a - b;
    if (std::sqrt(dot(d, d)) < 1024 * 2.220446049250313e-16) j.resolved = false;
    return (1 / (hi - lo)) * d;
  };
  j.ds = diff(side_s, true);
  j.dt = diff(side_t, false);
  return j;
}

// Smallest singular value of the 3x2 matrix [a b].
inline double sigma_min(const Jacobian& j) {
  const double aa = dot(j.ds, j.ds), bb = dot(j.dt, j.dt);
  const Vec3<double> c = cross(j.ds, j.dt);
  const double det = dot(c, c); // = aa bb - (a.b)^2
  const double tr = aa + bb;
  const double lmax = (tr + std::sqrt(std::max(0.0, tr * tr - 4 * det))) / 2;
  return lmax > 0 ? std::sqrt(det / lmax) : 0.0;
}

inline bool periodic_t(const CapGeometry& g, Map map) {
  if (map == Map::cone) return true;
  // Radial: t = 0 and t = 1 both reach the far end of the ellipse on y = 0, except for the
  // lune, whose two ends are the cusps (xl, -yl) and (xl, yl).
  return sampling_map(map, g.config) == Map::radial && g.config != Configuration::lune;
}

// Backward error of the inverse at direction w (of a cap of type T, machine epsilon eps).
// Where the map is not one-to-one (a zero-width chord at t = 0 or 1, the radial centre
// s = 0, a cusp), u is not a function of the direction: any preimage is a correct inverse.
// Then v = invert(w) must be within 64 ulps of T (in u: the inverse returns T) of a
// preimage of w: |sample(v) - w| must not exceed what moving v by 64 T-ulps does to
// sample(v) (reach), plus the rounding of w to T. In the double twin: the core computes
// in double, T only rounds the result.
struct BackwardError {
  double error, tolerance;
};
inline BackwardError inverse_backward_error(const ProjectedCap<double>& twin, Map map,
                                            Vec3<double> w, double eps) {
  const Vec2<double> v = twin.invert(map, w);
  const Vec3<double> wv = twin.sample(map, v).direction;
  const double du = 64 * eps;
  double reach = 0;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Vec2<double> n = v;
      double& c = axis == 0 ? n.x : n.y;
      c = std::min(1.0, std::max(0.0, c + sign * du));
      const Vec3<double> d = twin.sample(map, n).direction - wv;
      reach = std::max(reach, std::sqrt(dot(d, d)));
    }
  const Vec3<double> back = wv - w;
  return {std::sqrt(dot(back, back)), 64 * (eps + 1e-15) + 4 * reach};
}

// Checks one sample. `twin` is ProjectedCap<double> built from the same (double-converted)
// inputs as `cap` (the core computes in double, so it has the same geometry); `area` asks
// for the area-preservation measurement.
template <class T>
CheckResult check_sample(const ProjectedCap<T>& cap, const ProjectedCap<double>& twin,
                         const Reference& ref, Map map, Vec2<T> u, bool area = false) {
  CheckResult r;
  const ld eps = std::numeric_limits<T>::epsilon();
  const DirectionSample<T> ds = cap.sample(map, u);
  const T vals[7] = {ds.direction.x, ds.direction.y, ds.direction.z, ds.local.x,
                     ds.local.y,     ds.local.z,     ds.pdf};
  for (T v : vals) {
    if (std::isnan(v))
      r.flags |= kNan;
    else if (std::isinf(v))
      r.flags |= kInf;
  }
  if (r.flags) return r;
  if (cap.empty()) return r; // nothing to sample: normal with pdf 0 is the contract

  const bool projected = map != Map::cone;
  const LVec w = lvec(ref.world ? ds.direction : ds.local);
  const ld len = llen(w);
  if (std::fabs(len - 1) > 4 * eps) r.flags |= kNotUnit;
  const LVec wn{w.x / len, w.y / len, w.z / len};

  // Inside the cap.
  if (!ref.hemisphere) {
    const ld ang = langle(wn, ref.centre);
    const ld tol = 4 * eps + 4 * eps * ref.alpha + ref.setup_tol;
    if (ang > ref.alpha + tol) {
      r.flags |= kOutside;
      r.outside_excess = double((ang - ref.alpha) / eps);
    }
  }
  // Above the horizon.
  const ld elev = ref.world ? ldot(wn, ref.normal) : ld(ds.local.z);
  const bool below = ref.world ? elev < -4 * eps : ds.local.z < 0;
  if (below) r.flags |= projected ? kBelow : kConeBelow;

  // pdf.
  const double pdf = double(ds.pdf);
  if (!(pdf > 0)) {
    // on the horizon, or so near it that cos(theta) / F underflows in T: pdf 0 is the
    // correctly rounded value of the double pdf (the twin's: the core computes in double)
    const double exact = twin.sample(map, {double(u.x), double(u.y)}).pdf;
    if (projected && (ds.local.z == 0 || T(exact) == 0))
      r.flags |= kHorizonPdf;
    else
      r.flags |= kPdfZero;
  }
  const double pdf2 = double(cap.pdf(map, ds.direction));
  const double scale = pdf + (projected ? 1 / double(cap.geometry().projected_solid_angle) : 0);
  const double pdf_err = std::fabs(pdf2 - pdf);
  r.pdf_rel_error = pdf > 0 ? pdf_err / pdf : 0;
  if (pdf > 0 && pdf_err > 16 * double(eps) * scale) r.flags |= kPdfMismatch;

  // Inverse round trip, for directions the cap itself accepts (outside, the inverse is
  // documented as meaningless; that case is already a pdf mismatch).
  if (!(pdf2 > 0)) return r;
  const Vec2<T> v = cap.invert(map, ds.direction);
  double es = std::fabs(double(v.x) - double(u.x));
  double et = std::fabs(double(v.y) - double(u.y));
  if (periodic_t(cap.geometry(), map)) et = std::min(et, 1 - et);
  r.inverse_error = std::max(es, et);
  const double base_tol = 64 * double(eps);
  if (r.inverse_error > base_tol || area) {
    const double s = double(u.x), t = double(u.y), h = 0x1p-20;
    const Jacobian j = fd_jacobian(twin, map, s, t, h, 0, 0);
    // Where the directions cannot resolve the map (tiny caps, u within 2^-38 of a singular
    // edge) the inverse is not determined by the direction: not checked.
    const double sm = j.resolved ? sigma_min(j) : 0.0;
    // Direction error: the rounding of the result to T (and of u to T) plus the double
    // arithmetic of the inverse; du ~ dw / sigma_min.
    double tol = base_tol + 64 * (double(eps) + 1e-15) / std::max(sm, 1e-300);
    if (r.inverse_error > tol) {
      // Where the map is not one-to-one or too steep for differences to resolve: the
      // backward error (inverse_backward_error).
      const BackwardError b =
          inverse_backward_error(twin, map, vec_cast<double>(ds.direction), double(eps));
      r.inverse_error = b.error; // now a direction error
      tol = b.tolerance;
    }
    r.inverse_ratio = r.inverse_error / tol;
    if (r.inverse_error > tol) r.flags |= kInverse;
    if (area && std::is_same<T, double>::value && j.resolved) {
      auto err = [&](const Jacobian& jj) {
        const Vec3<double> c = cross(jj.ds, jj.dt);
        return std::fabs(std::sqrt(dot(c, c)) * pdf - 1);
      };
      double e = err(j);
      // A kink of the map (switch line) inside the stencil: try the one-sided stencils.
      if (e > 1e-6)
        for (int a = -1; a <= 1; a += 2)
          for (int b = -1; b <= 1; b += 2)
            e = std::min(e, err(fd_jacobian(twin, map, s, t, h, a, b)));
      r.area_error = e;
    }
  }
  return r;
}

} // namespace nusselt::selftest
