// Light bounds (light.h, light_tree.h): pbrt-v4's cone and bounds unions and its importance
// function, and ours, a bound of the irradiance weights of a node's lights.
#include <algorithm>
#include <cmath>
#include <limits>

#include "light_tree.h"

namespace nusselt::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double safe_sqrt(double x) {
  return std::sqrt(std::max(0.0, x));
}
double safe_acos(double x) {
  return std::acos(std::clamp(x, -1.0, 1.0));
}

// cos and sin of max(0, a - b) from those of a and b (pbrt-v4's cosSubClamped and
// sinSubClamped).
double cos_sub_clamped(double sin_a, double cos_a, double sin_b, double cos_b) {
  return cos_a > cos_b ? 1 : cos_a * cos_b + sin_a * sin_b;
}
double sin_sub_clamped(double sin_a, double cos_a, double sin_b, double cos_b) {
  return cos_a > cos_b ? 0 : sin_a * cos_b - cos_a * sin_b;
}

V3 lo_of(const LightNode& n) {
  return {n.lo[0], n.lo[1], n.lo[2]};
}
V3 hi_of(const LightNode& n) {
  return {n.hi[0], n.hi[1], n.hi[2]};
}

} // namespace

DirectionCone cone_union(const DirectionCone& a, const DirectionCone& b) {
  if (std::isinf(a.cos_theta)) return b; // empty
  if (std::isinf(b.cos_theta)) return a;
  if (a.cos_theta <= -1) return a; // the whole sphere already
  if (b.cos_theta <= -1) return b;
  const double theta_a = safe_acos(a.cos_theta), theta_b = safe_acos(b.cos_theta);
  const double theta_d = safe_acos(dot(a.w, b.w));
  if (std::min(theta_d + theta_b, kPi) <= theta_a) return a;
  if (std::min(theta_d + theta_a, kPi) <= theta_b) return b;
  const double theta_o = (theta_a + theta_d + theta_b) / 2;
  if (theta_o >= kPi) return {V3(0, 0, 1), -1};
  // a's axis turned towards b's by theta_o - theta_a about a x b
  const V3 k = cross(a.w, b.w);
  const double kl = length(k);
  if (!(kl > 0)) return {V3(0, 0, 1), -1};
  const double theta_r = theta_o - theta_a;
  const V3 w = std::cos(theta_r) * a.w + std::sin(theta_r) * cross(k / kl, a.w);
  return {normalize(w), std::cos(theta_o)};
}

LightBounds bounds_union(const LightBounds& a, const LightBounds& b) {
  if (!(a.phi > 0)) return b;
  if (!(b.phi > 0)) return a;
  LightBounds u;
  u.lo = vmin(a.lo, b.lo), u.hi = vmax(a.hi, b.hi);
  const DirectionCone c = cone_union({a.w, a.cos_o}, {b.w, b.cos_o});
  u.w = c.w, u.cos_o = c.cos_theta;
  u.cos_e = std::min(a.cos_e, b.cos_e);
  u.two_sided = a.two_sided || b.two_sided;
  u.phi = a.phi + b.phi;
  u.emission = a.emission + b.emission;
  u.radiance = std::max(a.radiance, b.radiance);
  u.radiance_sum = a.radiance_sum + b.radiance_sum;
  return u;
}

double pbrt_importance(const LightNode& b, V3 p, V3 n) {
  const V3 lo = lo_of(b), hi = hi_of(b), pc = 0.5 * (lo + hi);
  const V3 v = p - pc;
  const double dist2 = dot(v, v);
  const double d2 = std::max(dist2, 0.5 * length(hi - lo));
  const V3 wi = dist2 > 0 ? v / std::sqrt(dist2) : n;
  const V3 w{b.w[0], b.w[1], b.w[2]};
  double cos_w = dot(w, wi);
  if (b.two_sided) cos_w = std::abs(cos_w);
  const double sin_w = safe_sqrt(1 - cos_w * cos_w);
  // the cone of directions from p that the box's bounding sphere subtends
  const V3 r = hi - pc;
  const double r2 = dot(r, r);
  const double cos_b = dist2 < r2 ? -1 : safe_sqrt(1 - r2 / dist2);
  const double sin_b = safe_sqrt(1 - cos_b * cos_b);
  const double cos_o = b.cos_o, sin_o = safe_sqrt(1 - cos_o * cos_o);
  const double cos_x = cos_sub_clamped(sin_w, cos_w, sin_o, cos_o);
  const double sin_x = sin_sub_clamped(sin_w, cos_w, sin_o, cos_o);
  const double cos_p = cos_sub_clamped(sin_x, cos_x, sin_b, cos_b);
  if (cos_p <= b.cos_e) return 0;
  double importance = b.phi * cos_p / d2;
  const double cos_i = std::abs(dot(wi, n)), sin_i = safe_sqrt(1 - cos_i * cos_i);
  importance *= cos_sub_clamped(sin_i, cos_i, sin_b, cos_b);
  return std::max(importance, 0.0);
}

// From o, the node's bounding sphere (centre c, radius R) is a cap of half-angle alpha at
// elevation beta above the horizon. Every light of the node lies in it, so each light's
// directions have cos(n, w) <= cos_max = sin(min(pi/2, beta + alpha)) (0: wholly below), and
// F(cap) <= min(pi, solid angle x cos_max). Each light's weight is at most
// emission min(1, 2 cos_max) / d_min^2 (light.h): the sum over the node is the sum of the
// emissions over that, and each area light's weight at most pi mean(Le). Lights seen
// through one another give at most max(radiance) F(cap): `seen`, a bound of each light's
// weight, not of their sum.
NodeBounds node_bounds(const LightNode& b, V3 o, V3 n) {
  const V3 lo = lo_of(b), hi = hi_of(b), c = 0.5 * (lo + hi);
  // the box wholly below the tangent plane: so is every light
  double support = 0;
  for (int k = 0; k < 3; ++k) support += ((n[k] > 0 ? hi[k] : lo[k]) - o[k]) * n[k];
  if (!(support > 0)) return {0, 0};
  const V3 rv = hi - c, v = c - o;
  const double r2 = dot(rv, rv), d2 = dot(v, v);
  double cos_max = 1, F = kPi;
  if (d2 > r2) {
    const double d = std::sqrt(d2), sa = std::sqrt(r2) / d, ca = safe_sqrt(1 - sa * sa);
    const double sb = std::clamp(dot(v, n) / d, -1.0, 1.0), cb = safe_sqrt(1 - sb * sb);
    const double sin_sum = sb * ca + cb * sa, cos_sum = cb * ca - sb * sa;
    if (!(sin_sum > 0)) return {0, 0};
    cos_max = cos_sum <= 0 ? 1 : std::min(1.0, sin_sum);
    F = std::min(kPi, 2 * kPi * (sa * sa / (1 + ca)) * cos_max);
  }
  double dm2 = 0; // squared distance from o to the box
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({0.0, lo[k] - o[k], o[k] - hi[k]});
    dm2 += e * e;
  }
  // A point light's weight has no bound as o nears it. With o in the box of a node holding
  // point lights (radiance_sum inf), the lights are taken to be at least half the bounding
  // sphere's radius away: no longer a bound there, but finite, so that the node does not
  // take every descent.
  if (!(dm2 > 0) && std::isinf(b.radiance_sum)) dm2 = 0.25 * r2;
  NodeBounds r;
  const double by_distance = dm2 > 0 ? double(b.emission) * std::min(1.0, 2 * cos_max) / dm2 : kInf;
  const double by_count = double(b.radiance_sum) * kPi; // each area light: F <= pi
  // coincident point lights with o among them: a large weight (the descent needs finite ones)
  r.sum = std::min({by_distance, by_count, 1e30});
  r.seen = std::isinf(b.radiance) ? r.sum : std::min(r.sum, double(b.radiance) * F);
  return r;
}

double weight_bound(const LightNode& b, V3 o, V3 n) {
  return node_bounds(b, o, n).seen;
}

} // namespace nusselt::render
