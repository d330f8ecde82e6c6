// Area light on a triangle mesh: uniform by area, one-sided (emits on the normal side).
#include <algorithm>
#include <cmath>

#include "light.h"

namespace nusselt::render {
namespace {

class MeshAreaLight final : public Light {
public:
  MeshAreaLight(const Scene& scene, const Emitter& e)
      : shape_(scene.shapes[size_t(e.shape)]), Le_(e.radiance),
        texture_(e.texture >= 0 ? &scene.textures[size_t(e.texture)] : nullptr) {
    // For the irradiance weight: the area-weighted centroid, a bounding radius about it,
    // and the one-sided projected areas along +-x, +-y, +-z.
    const size_t tris = shape_.indices.size() / 3;
    double area = 0;
    for (size_t t = 0; t < tris; ++t) {
      const V3 a = vertex(t, 0), b = vertex(t, 1), c = vertex(t, 2);
      const double ta = 0.5 * length(cross(b - a, c - a));
      centroid_ += (ta / 3) * (a + b + c);
      area += ta;
      const V3 n = shape_.face_normals[t];
      for (int k = 0; k < 3; ++k) {
        projected_[2 * k] += ta * std::max(0.0, n[k]);
        projected_[2 * k + 1] += ta * std::max(0.0, -n[k]);
      }
    }
    if (area > 0) centroid_ = centroid_ / area;
    for (const V3& q : shape_.positions) bound_ = std::max(bound_, length(q - centroid_));
    for (size_t t = 0; t < tris; ++t) normals_ = cone_union(normals_, {shape_.face_normals[t], 1});
  }

  void prepare(const ShadingPoint& sp, bool need_weight, LightSetup* s) const override {
    s->begin();
    s->usable = shape_.area > 0 && !shape_.area_cdf.empty();
    if (!s->usable || !need_weight) return;
    // An estimate of F: projected area seen from o times the largest cosine over the
    // bounding sphere, over d^2, at most pi. Kept positive wherever the light can reach the
    // point (a selection probability of 0 there would be bias), 0 only if the bounding
    // sphere lies wholly below the horizon.
    const V3 v = centroid_ - sp.o;
    const double d2 = dot(v, v), d = std::sqrt(d2);
    double F = kPi;
    if (d > bound_) {
      const V3 u = v / d; // towards the light
      const double beta = std::asin(std::clamp(dot(u, sp.n), -1.0, 1.0));
      const double alpha = std::asin(bound_ / d);
      if (beta + alpha <= 0) return (void)(s->usable = false);
      const double cos_max = std::sin(std::min(kPi / 2, beta + alpha));
      double a = 0.05 * shape_.area; // non-planar meshes: some side may face o
      for (int k = 0; k < 3; ++k) a += std::abs(u[k]) * projected_[2 * k + (u[k] > 0 ? 1 : 0)];
      F = std::min(kPi, a * cos_max / d2);
    }
    s->weight = mean(Le_) * F;
  }

  bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double> u,
              LightSample* out) const override {
    if (!s.usable) return false;
    const double x = u.x * shape_.area;
    const auto it = std::lower_bound(shape_.area_cdf.begin(), shape_.area_cdf.end(), x);
    const size_t t = std::min(size_t(it - shape_.area_cdf.begin()), shape_.area_cdf.size() - 1);
    const double lo = t ? shape_.area_cdf[t - 1] : 0, ta = shape_.area_cdf[t] - lo;
    const double ux = std::min(1.0, std::max(0.0, (x - lo) / ta));
    const double su = std::sqrt(ux);
    const V3 q = (1 - su) * vertex(t, 0) + su * (1 - u.y) * vertex(t, 1) + su * u.y * vertex(t, 2);
    const V3 d = q - sp.o;
    const double dist = length(d);
    if (!(dist > 0)) return false;
    LightSample ls;
    ls.w = d / dist;
    const double cl = -dot(ls.w, shape_.face_normals[t]);
    if (cl <= 0) return false;
    ls.pdf = dist * dist / (cl * shape_.area);
    ls.dist = dist;
    ls.Le = texture_ ? textured(t, su * (1 - u.y), su * u.y) : Le_;
    *out = ls;
    return true;
  }

  double pdf(const ShadingPoint&, const LightSetup& s, const V3& w, const Hit* hit) const override {
    if (!hit || !s.usable) return 0;
    const double cl = std::abs(dot(w, hit->n));
    return cl > 0 ? hit->t * hit->t / (cl * shape_.area) : 0;
  }

  Rgb radiance_at(const Hit& h, const V3& w) const override {
    if (!(dot(w, h.n) < 0)) return Rgb(0);
    if (!texture_) return Le_;
    double u, v;
    surface_uv(shape_, h, &u, &v);
    return texture_->eval(u, v);
  }

  double power() const override { return mean(Le_) * kPi * shape_.area; }

  // pbrt-v4's for a one-sided diffuse area light: the cone of its face normals, each
  // emitting into its hemisphere, phi = max(Le) pi area. The box also holds the bounding
  // sphere that the weight uses (about the centroid), so that the weight's own cosine bound
  // stays within the tree's. Ours: weight <= mean(Le) 1.05 area cos_max / d^2 (the
  // projected area seen along any direction is at most the area), and at most pi mean(Le).
  bool bounds(LightBounds* b) const override {
    b->lo = centroid_ - V3(bound_), b->hi = centroid_ + V3(bound_);
    for (const V3& q : shape_.positions) b->lo = vmin(b->lo, q), b->hi = vmax(b->hi, q);
    b->w = normals_.w, b->cos_o = std::max(-1.0, std::min(1.0, normals_.cos_theta));
    b->cos_e = 0, b->two_sided = false;
    b->phi = max_comp(Le_) * kPi * shape_.area;
    b->emission = mean(Le_) * 1.05 * shape_.area;
    b->radiance_sum = mean(Le_); // its weight is an estimate of F, not F: no radiance bound
    return true;
  }

private:
  V3 vertex(size_t t, int k) const { return shape_.positions[shape_.indices[3 * t + size_t(k)]]; }
  // The radiance texture at barycentrics (b1, b2) of triangle t.
  Rgb textured(size_t t, double b1, double b2) const {
    double u, v;
    triangle_uv(shape_, t, b1, b2, &u, &v);
    return texture_->eval(u, v);
  }

  const Shape& shape_;
  Rgb Le_;
  const Texture* texture_; // radiance texture, or null
  V3 centroid_;
  double bound_ = 0;
  double projected_[6] = {0, 0, 0, 0, 0, 0};
  DirectionCone normals_;
};

} // namespace

std::unique_ptr<Light> make_mesh_area_light(const Scene& scene, const Emitter& e) {
  return std::make_unique<MeshAreaLight>(scene, e);
}

} // namespace nusselt::render
