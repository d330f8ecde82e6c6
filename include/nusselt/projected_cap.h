// ProjectedCap: the renderer-facing object. Set up once per (shading point, light), then
// draw directions with the parallel or radial map (density cos(theta) / F, the projected
// solid angle) or with the uniform-cone baseline (density 1 / solid angle).
#pragma once
#include <cmath>

#include "cap_setup.h"
#include "cone.h"
#include "hybrid_map.h"
#include "map.h"
#include "parallel_map.h"
#include "radial_map.h"
#include "vec.h"

namespace nusselt {

template <class T>
struct DirectionSample {
  Vec3<T> direction; // unit direction, world space (the local frame for ProjectedCap::local)
  Vec3<T> local;     // the same in the local frame: z = normal, x towards the cap centre
  T pdf;             // with respect to solid angle; 0 when the cap is empty
};

// Orthonormal frame: z = shading normal, x towards the projection of the cap centre.
struct Frame {
  Vec3<double> x, y, z;
  NUSSELT_HOST_DEVICE Frame() : x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1} {}
  // Not written: for set-ups that write every axis on every path (ProjectedCap's).
  struct Unset {};
  NUSSELT_HOST_DEVICE explicit Frame(Unset) {}
  NUSSELT_HOST_DEVICE Vec3<double> to_world(Vec3<double> v) const {
    return v.x * x + v.y * y + v.z * z;
  }
  NUSSELT_HOST_DEVICE Vec3<double> to_local(Vec3<double> v) const {
    return {dot(v, x), dot(v, y), dot(v, z)};
  }
};

namespace detail {
// v / |v| for |v|^2 outside the comfortable range (normals of tiny or huge triangles): v is
// scaled first by its largest component so that |v| neither underflows nor overflows; the
// zero vector stays zero.
NUSSELT_HOST_DEVICE inline Vec3<double> normalized_scaled(Vec3<double> v) {
  const double m = max_of(::fabs(v.x), max_of(::fabs(v.y), ::fabs(v.z)));
  if (!(m > 0)) return {0, 0, 0};
  const Vec3<double> w{v.x / m, v.y / m, v.z / m}; // not (1 / m) v: 1 / m overflows for denormal m
  return (1 / ::sqrt(dot(w, w))) * w;
}

// A squared length whose square root and reciprocal neither under- nor overflow; false for
// inf and NaN (so a vector that passes has finite components).
NUSSELT_HOST_DEVICE NUSSELT_INLINE bool comfortable_length2(double l2) {
  return l2 >= 0x1p-900 && l2 <= 0x1p900;
}

// v / |v| (inline: a vector already unit to rounding costs no square root, inverse_length).
NUSSELT_HOST_DEVICE NUSSELT_INLINE Vec3<double> normalized(Vec3<double> v) {
  const double l2 = dot(v, v);
  if (comfortable_length2(l2)) return inverse_length(l2) * v;
  return normalized_scaled(v);
}

// Any unit vector orthogonal to unit n (Duff et al. 2017, branch on the sign of n.z).
NUSSELT_HOST_DEVICE inline Vec3<double> any_orthonormal(Vec3<double> n) {
  const double sign = n.z >= 0 ? 1.0 : -1.0;
  const double a = -1 / (sign + n.z);
  return {1 + sign * n.x * n.x * a, sign * n.x * n.y * a, -sign * n.x};
}
} // namespace detail

// A distant light's angular radius alpha with its sine and cosine: a light constant,
// computed once per light (as a renderer's cone sampler keeps 1 - cos(alpha)), so that
// ProjectedCap::distant evaluates no function of alpha per set-up. The same values as the
// set-up from the angle computes, so both give the same cap bit for bit; outside
// (0, pi/2] (where that set-up refuses alpha) sin and cos are 0.
struct AngularRadius {
  double alpha, sin, cos;
  NUSSELT_HOST_DEVICE explicit AngularRadius(double a) : alpha(a), sin(0), cos(0) {
    if (!(a > 0 && a <= kHalfPi)) return;
    const detail::SinCos sc = a <= 0.0625 ? detail::small_angle_sin_cos(a) : detail::sin_cos(a);
    sin = sc.sin, cos = sc.cos;
  }
};

// T is the API type (float or double). All set-up and sampling arithmetic is done in
// double (elementary functions within 2.5 ulp of double, detail/fast_math.h) and rounded
// once at the end, so float results are the double ones rounded (docs/numerics.md).
template <class T>
class ProjectedCap {
public:
  // An invalid cap (Configuration::invalid): sample() returns world +z with pdf 0.
  NUSSELT_HOST_DEVICE ProjectedCap() : geo_{} {}

  // Every set-up takes the map that will sample the cap. Map::parallel and Map::cone leave
  // out what only the radial map reads (two arctangents of an ellipse+lune set-up, one of a
  // lune's: CapGeometry::radial_left_out), Map::hybrid the lune's; the default, Map::radial,
  // sets up everything.
  // Any map samples and inverts any of them, bit for bit alike: on a cap set up for another
  // map the radial map computes its fields for each call.

  // Local frame: alpha = half-angle, beta = elevation of the cap centre, in radians.
  NUSSELT_HOST_DEVICE static ProjectedCap local(T alpha, T beta, Map map = Map::radial) {
    ProjectedCap c(Unset{});
    c.frame_ = Frame{}; // the local frame is the world frame
    c.status_ = detail::set_up_local(c.geo_, double(alpha), double(beta), map);
    if (c.status_ != Status::ok) c.geo_ = CapGeometry{};
    c.check_representable();
    return c;
  }

  // Vectors are taken by reference here and below: passed by value, GCC moves them through
  // memory in pieces of another size than the stores that wrote them (a float triple packed
  // into registers, a double triple copied in 16-byte halves), which the processor cannot
  // forward; where the set-up was not inlined, that alone cost 26 ns of a 68 ns set-up and
  // sample (docs/performance.md, round 13).

  // A sphere light (centre, radius) seen from point p with unit normal n. A point inside
  // or on the sphere gets Configuration::inside: cosine-weighted hemisphere sampling.
  // Built from the vectors: sin(alpha) = r/d, cos(alpha) = sqrt((d - r)(d + r))/d, no angle.
  NUSSELT_HOST_DEVICE static ProjectedCap sphere(const Vec3<T>& center, T radius, const Vec3<T>& p,
                                                 const Vec3<T>& n, Map map = Map::radial) {
    ProjectedCap c(Unset{}); // one object, returned on every path (no copy of the geometry)
    const Vec3<double> nd = vec_cast<double>(n), cd = vec_cast<double>(center);
    const Vec3<double> pd = vec_cast<double>(p), v = cd - pd;
    const double r = double(radius);
    // The common case in one test: |n|^2 and |c - p|^2 in the comfortable range make every
    // component of n, c and p finite (an infinite or NaN one would make them inf or NaN),
    // and r in (0, max] is finite and positive. Everything else takes the checked path.
    if (detail::comfortable_length2(dot(nd, nd)) && detail::comfortable_length2(dot(v, v)) &&
        r > 0 && r <= kMaxDouble) {
      c.frame_.z = detail::normalized(nd);
      c.set_sphere(v, cd, pd, r, map);
    } else {
      c.set_sphere_checked(nd, cd, pd, r, map);
    }
    return c;
  }

  // A distant light of angular radius alpha in (0, pi/2] in direction dir (need not be unit).
  NUSSELT_HOST_DEVICE static ProjectedCap distant(const Vec3<T>& dir, T angular_radius,
                                                  const Vec3<T>& n, Map map = Map::radial) {
    return distant(dir, AngularRadius(double(angular_radius)), n, map);
  }
  // The same from the light's constant AngularRadius (no sine or cosine per set-up).
  NUSSELT_HOST_DEVICE static ProjectedCap distant(const Vec3<T>& dir, const AngularRadius& radius,
                                                  const Vec3<T>& n, Map map = Map::radial) {
    ProjectedCap c(Unset{});
    const Vec3<double> nd = vec_cast<double>(n), dd = vec_cast<double>(dir);
    const double a = radius.alpha;
    // as for the sphere: squared lengths in range mean finite, non-degenerate vectors
    if (detail::comfortable_length2(dot(nd, nd)) && detail::comfortable_length2(dot(dd, dd)) &&
        a > 0 && a <= kHalfPi) {
      c.frame_.z = detail::normalized(nd);
      c.set_distant(detail::normalized(dd), radius, map);
    } else {
      c.set_distant_checked(nd, dd, radius, map);
    }
    return c;
  }

  NUSSELT_HOST_DEVICE Status status() const { return status_; }
  NUSSELT_HOST_DEVICE bool valid() const { return status_ == Status::ok; }
  NUSSELT_HOST_DEVICE Configuration configuration() const { return geo_.config; }
  // Nothing to sample: invalid input, or the light is entirely below the horizon.
  NUSSELT_HOST_DEVICE bool empty() const { return !geo_.visible(); }
  NUSSELT_HOST_DEVICE T projected_solid_angle() const { return T(geo_.projected_solid_angle); }
  NUSSELT_HOST_DEVICE T solid_angle() const { return T(geo_.solid_angle); }
  NUSSELT_HOST_DEVICE const CapGeometry& geometry() const { return geo_; }
  NUSSELT_HOST_DEVICE const Frame& frame() const { return frame_; }

  // The map that samples and inverts this cap for `map` (nusselt::sampling_map). Every
  // projected map has the density cos(theta) / F, so pdf() is the same for all of them.
  NUSSELT_HOST_DEVICE Map sampling_map(Map map) const {
    return nusselt::sampling_map(map, geo_.config);
  }

  // Completes a cap set up for another map so that `map` samples it from fields of its own:
  // a set-up for Map::parallel or Map::cone leaves out the radial map's (two arctangents of
  // an ellipse+lune, one of a lune's), which the radial map otherwise computes at each call.
  // Afterwards the cap is, field for field, the one set up for `map`. For a renderer that
  // sets up every light for its weight (F) and samples only the one it picks.
  NUSSELT_HOST_DEVICE void complete_for(Map map) {
    if (lacks_fields_for(map)) detail::set_radial_fields(geo_);
  }
  // Whether complete_for(map) has anything to do. Only partial caps have the radial map's
  // own fields (one that check_representable made invisible keeps its radial_left_out).
  NUSSELT_HOST_DEVICE bool lacks_fields_for(Map map) const {
    const bool partial =
        geo_.config == Configuration::ellipse_lune || geo_.config == Configuration::lune;
    return partial && geo_.radial_left_out && sampling_map(map) == Map::radial;
  }

  // u in [0,1]^2 -> direction and its solid-angle pdf. An empty cap returns the normal with
  // pdf 0 (world +z when the normal itself was invalid: not finite or of zero length). Projected
  // maps: pdf = cos(theta) / F, so Le f cos / pdf = Le f F.
  NUSSELT_HOST_DEVICE NUSSELT_INLINE DirectionSample<T> sample(Map map, Vec2<T> u,
                                                               int* iterations = nullptr) const {
    Vec3<double> w{0, 0, 1};
    double pdf = 0;
    if (iterations) *iterations = 0;
    if (!empty()) {
      const double s = double(u.x), t = double(u.y);
      if (map == Map::cone) {
        w = cone_to_local(sample_uniform_cone(s, t, geo_.one_minus_cos_alpha));
        pdf = uniform_cone_pdf(geo_.one_minus_cos_alpha);
      } else {
        const PlanePoint pp = map == Map::parallel ? parallel_map(geo_, s, t, iterations)
                              : map == Map::hybrid ? hybrid_map(geo_, s, t, iterations)
                                                   : radial_map(geo_, s, t, iterations);
        w = plane_to_direction(geo_, pp);
        pdf = w.z / geo_.projected_solid_angle;
      }
    }
    return {vec_cast<T>(frame_.to_world(w)), vec_cast<T>(w), T(pdf)};
  }

  // Solid-angle pdf of world direction w (unit) under the given strategy: 0 outside the
  // cap, and for the projected maps also 0 below the horizon.
  NUSSELT_HOST_DEVICE T pdf(Map map, const Vec3<T>& w) const {
    return pdf_local(map, frame_.to_local(vec_cast<double>(w)));
  }
  NUSSELT_HOST_DEVICE T pdf_local(Map map, const Vec3<double>& w) const {
    if (empty() || !in_cap(w)) return T(0);
    if (map == Map::cone) return T(uniform_cone_pdf(geo_.one_minus_cos_alpha));
    return w.z > 0 ? T(w.z / geo_.projected_solid_angle) : T(0);
  }

  // Inverse of sample(): world direction inside the visible cap -> u. Outside it, the
  // result is clamped to [0,1]^2 and meaningless (check pdf() first).
  NUSSELT_HOST_DEVICE Vec2<T> invert(Map map, const Vec3<T>& w) const {
    return invert_local(map, frame_.to_local(vec_cast<double>(w)));
  }
  NUSSELT_HOST_DEVICE Vec2<T> invert_local(Map map, const Vec3<double>& local) const {
    if (empty()) return {T(0.5), T(0.5)};
    // A direction rounded to T is off the unit sphere by up to an ulp of T; the plane
    // point takes y and the height z from it, so near a cusp or the horizon that ulp would
    // move x by many ulps. Back onto the sphere first, in double.
    const Vec3<double> w = detail::normalized(local);
    Vec2<double> u;
    if (map == Map::cone) {
      u = invert_uniform_cone_sample(local_to_cone(w), geo_.one_minus_cos_alpha);
    } else {
      const PlanePoint pp = direction_to_plane(geo_, w);
      u = map == Map::parallel ? parallel_map_inverse(geo_, pp)
          : map == Map::hybrid ? hybrid_map_inverse(geo_, pp)
                               : radial_map_inverse(geo_, pp);
    }
    return {T(u.x), T(u.y)};
  }

  // Is local direction w inside the cap (ignoring the horizon)? 1 - w.c <= 1 - cos(alpha),
  // as the chord |w - c| <= 2 sin(alpha/2), with a slack of 8 ulps of T (absolute): a
  // direction on the rim, rounded to T or rotated to world space, still counts as inside.
  NUSSELT_HOST_DEVICE bool in_cap(const Vec3<double>& w) const {
    if (geo_.config == Configuration::inside) return true;
    const Vec3<double> d = w - Vec3<double>{geo_.cos_beta, 0, geo_.sin_beta};
    const double ulp = sizeof(T) == 4 ? 1.1920928955078125e-07 : 2.220446049250313e-16;
    const double chord = ::sqrt(2 * geo_.one_minus_cos_alpha) + 8 * ulp;
    return dot(d, d) <= chord * chord;
  }

private:
  // The set-ups' start: the geometry not yet written (every set-up path writes all of it,
  // through build_cap_geometry or fail(); see CapGeometry).
  struct Unset {};
  NUSSELT_HOST_DEVICE explicit ProjectedCap(Unset) : frame_(Frame::Unset{}) {}

  // Records a refused set-up. The frame is kept: sample() on it returns the normal.
  NUSSELT_HOST_DEVICE NUSSELT_COLD void fail(Status s) {
    status_ = s;
    geo_ = CapGeometry{};
  }

  // The normal comes first, so that every refused set-up with a valid normal still returns
  // that normal from sample(). Its own failure is reported only where the other inputs pass
  // (a not-finite light outranks a degenerate normal).
  NUSSELT_HOST_DEVICE NUSSELT_INLINE bool set_normal(Vec3<double> nd) {
    if (!is_finite(nd)) return fail(Status::not_finite), false;
    const Vec3<double> un = detail::normalized(nd);
    if (!(dot(un, un) > 0.25)) return fail(Status::degenerate_normal), false;
    frame_.z = un;
    return true;
  }

  // The set-ups' checked paths, for input the single test of the common case did not pass:
  // every check in order, so that each refusal names its first problem.
  NUSSELT_HOST_DEVICE NUSSELT_COLD void set_sphere_checked(Vec3<double> nd, Vec3<double> cd,
                                                           Vec3<double> pd, double r, Map map) {
    frame_ = Frame{}; // kept as it is where the normal is refused
    const bool normal_ok = set_normal(nd);
    if (!is_finite(cd) || !is_finite(pd) || !is_finite(r)) {
      fail(Status::not_finite);
    } else if (!(r > 0)) {
      fail(Status::nonpositive_radius);
    } else if (normal_ok) {
      set_sphere(cd - pd, cd, pd, r, map);
    }
  }

  NUSSELT_HOST_DEVICE NUSSELT_COLD void set_distant_checked(Vec3<double> nd, Vec3<double> dd,
                                                            const AngularRadius& radius, Map map) {
    const double a = radius.alpha;
    frame_ = Frame{}; // kept as it is where the normal is refused
    const bool normal_ok = set_normal(nd);
    const Vec3<double> ud = detail::normalized(dd);
    if (!is_finite(dd) || !is_finite(a)) {
      fail(Status::not_finite);
    } else if (!(a > 0)) {
      fail(Status::nonpositive_radius);
    } else if (!(a <= kHalfPi)) {
      fail(Status::alpha_out_of_range);
    } else if (!(dot(ud, ud) > 0.25)) {
      fail(Status::degenerate_direction);
    } else if (normal_ok) {
      set_distant(ud, radius, map);
    }
  }

  // A distant light in unit direction u, angular radius in (0, pi/2].
  NUSSELT_HOST_DEVICE void set_distant(const Vec3<double>& u, const AngularRadius& radius,
                                       Map map) {
    set_direction(u, 1, radius.sin, radius.cos, radius.cos * radius.cos, map);
  }

  // Sphere of radius r at offset v = c - p (finite inputs, r > 0). The set-ups take their
  // vectors by reference and copy none on the common path: GCC passes and copies a Vec3<double>
  // by value through memory in 16-byte loads, which the processor cannot forward from the
  // 8-byte stores that have just written it; each such load waits for those stores to retire
  // (docs/performance.md, round 13: 17 ns of a 58 ns set-up and sample).
  NUSSELT_HOST_DEVICE void set_sphere(const Vec3<double>& v, const Vec3<double>& cd,
                                      const Vec3<double>& pd, double r, Map map) {
    const double d2 = dot(v, v);
    if (detail::comfortable_length2(d2))
      set_sphere_at(v, d2, r, map);
    else
      set_sphere_scaled(v, cd, pd, r, map);
  }

  // In units of m = max |c - p|: d^2 - r^2 can neither over- nor underflow (unscaled,
  // (d - r)(d + r) underflows for d ~ 1e-200). Halved only if c - p overflows (halving
  // loses the bits of denormals).
  NUSSELT_HOST_DEVICE NUSSELT_COLD void set_sphere_scaled(Vec3<double> v, const Vec3<double>& cd,
                                                          const Vec3<double>& pd, double r,
                                                          Map map) {
    if (!is_finite(v)) v = 0.5 * cd - 0.5 * pd, r = 0.5 * r;
    const double m = detail::max_of(::fabs(v.x), detail::max_of(::fabs(v.y), ::fabs(v.z)));
    if (m > 0) v = Vec3<double>{v.x / m, v.y / m, v.z / m}, r /= m;
    set_sphere_at(v, dot(v, v), r, map); // d^2 in [1, 3] unless m = 0
  }

  // d2 = |v|^2, neither under- nor overflowing with d^2 - r^2.
  NUSSELT_HOST_DEVICE NUSSELT_INLINE void set_sphere_at(const Vec3<double>& v, double d2, double rs,
                                                        Map map) {
    const double d = ::sqrt(d2);
    if (!(d > rs)) {
      detail::set_up_inside(geo_);
      frame_.x = detail::any_orthonormal(frame_.z);
      frame_.y = cross(frame_.z, frame_.x);
      return;
    }
    // sin(alpha) = r/d; cos(alpha) d = sqrt((d - r)(d + r)), exact near pi/2.
    const double inv = 1 / d, dd = (d - rs) * (d + rs);
    set_direction(v, inv, rs * inv, ::sqrt(dd) * inv, dd * (inv * inv), map);
  }

  // The cap centre in direction c = inv v (|c| = 1 to rounding): builds x, y and the local
  // geometry, given the sine and cosine of alpha. The world-space sines and cosines are the
  // master copy, and the differences of angles come from them: a cap centred exactly on
  // the normal has cos(beta) = 0 here, and no angle is ever formed (docs/numerics.md).
  // v unscaled lets the dot products start before 1 / |v| is known; ca2 = cos^2(alpha), known
  // before the square root that gives ca (the unit-circle corrections below are computed
  // beside the square roots, not after them: they are on the path to every sample).
  NUSSELT_HOST_DEVICE void set_direction(const Vec3<double>& v, double inv, double sa, double ca,
                                         double ca2, Map map) {
    // cos(beta) |v| is the length of the tangential part of v, |v x n|, and x its direction,
    // n x (v x n) (subtracting (v.n) n from v would leave rounding noise along n; n x m is
    // orthogonal to n to an ulp whatever the noise in m). Both come from n and v alone, so
    // cos(beta) is on the path to the samples without the tangent basis below.
    const Vec3<double> n = frame_.z;
    const Vec3<double> m = cross(v, n);
    const double m2 = dot(m, m), m2s = m2 * (inv * inv); // m2s = cos^2(beta)
    const double sb0 = detail::max_of(-1.0, detail::min_of(1.0, dot(n, v) * inv));
    double cb0 = 0, cb2 = m2s;
    if (m2 >= 0x1p-1000 && m2s >= 0x1p-1000) {
      cb0 = ::sqrt(m2) * inv;
      // normalised by its own length: 1 / |m| would leave |x| a few ulps off 1 (and world
      // directions with it)
      const Vec3<double> xv = cross(n, m);
      frame_.x = (1 / ::sqrt(dot(xv, xv))) * xv;
    } else {
      // tangential part below 2^-500 of |v| (or of a tiny |v|): in a basis (t1, t2, n)
      // orthonormal to rounding, from the unit centre (exact 0 when it lies along n)
      const Vec3<double> t1 = detail::any_orthonormal(n), t2 = cross(n, t1);
      const double a = dot(v, t1) * inv, b = dot(v, t2) * inv;
      cb2 = a * a + b * b;
      if (cb2 >= 0x1p-1000) {
        cb0 = ::sqrt(cb2);
        const Vec3<double> xv = a * t1 + b * t2;
        frame_.x = (1 / ::sqrt(dot(xv, xv))) * xv;
      } else if (a != 0 || b != 0) { // a, b may be denormal
        cb0 = ::hypot(a, b);
        frame_.x = detail::normalized(a * t1 + b * t2);
      } else {
        frame_.x = t1;
      }
    }
    frame_.y = cross(n, frame_.x);
    // (sin, cos) of beta and of alpha normalised to the unit circle (both are unit to a few
    // ulps: near_unit_inverse_length, no square root and no test)
    const double nb = detail::near_unit_inverse_length(sb0 * sb0 + cb2); // cb2 = cb0^2, rounded
    const double na = detail::near_unit_inverse_length(sa * sa + ca2);
    const double sb = sb0 * nb, cb = cb0 * nb, sna = sa * na, cna = ca * na;
    detail::build_cap_geometry(geo_, sna, cna, sb, cb, detail::sin_difference(sna, cna, sb, cb),
                               map);
    check_representable();
  }

  // A cap whose projected solid angle is below T's smallest normal number contributes
  // nothing T can hold, and 1/F would overflow: it is reported as invisible (empty).
  // Then every pdf, cos/F and 1/solid angle is finite in T.
  NUSSELT_HOST_DEVICE void check_representable() {
    const double tiny = sizeof(T) == 4 ? 1.1754943508222875e-38 : 2.2250738585072014e-308;
    if (geo_.visible() && geo_.config != Configuration::inside &&
        !(geo_.projected_solid_angle >= tiny)) {
      geo_.config = Configuration::invisible;
      geo_.projected_solid_angle = 0;
    }
  }

  // Cone frame about the cap centre c = (cos b, 0, sin b): e1 = y, e2 = (-sin b, 0, cos b).
  NUSSELT_HOST_DEVICE Vec3<double> cone_to_local(Vec3<double> v) const {
    return {v.z * geo_.cos_beta - v.y * geo_.sin_beta, v.x,
            v.z * geo_.sin_beta + v.y * geo_.cos_beta};
  }
  NUSSELT_HOST_DEVICE Vec3<double> local_to_cone(Vec3<double> w) const {
    return {w.y, w.z * geo_.cos_beta - w.x * geo_.sin_beta,
            w.x * geo_.cos_beta + w.z * geo_.sin_beta};
  }

  CapGeometry geo_; // written by every constructor and set-up (no zero fill first)
  Frame frame_{};
  Status status_ = Status::ok;
};

} // namespace nusselt
