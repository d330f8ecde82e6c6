// Mitsuba's envmap: a lat-long image around the scene, local +y up, u = atan2(x, -z) / 2 pi,
// v = theta / pi. Its radiance is Mitsuba's bilinear interpolant: column k at u = (k + 1/2)
// / W (periodic), row j at v = j / (H - 1), times `scale`. Light samples pick a cell of that
// grid by its largest corner luminance times its solid angle, then a direction uniform in
// solid angle within it: the pdf is constant per cell, positive wherever the radiance is.
#include <algorithm>
#include <cmath>
#include <vector>

#include "light.h"
#include "local_frame.h"

namespace nusselt::render {
namespace {

double luminance(Rgb c) {
  return 0.212671 * c.x + 0.715160 * c.y + 0.072169 * c.z;
}

class EnvmapLight final : public Light {
public:
  EnvmapLight(const Scene& scene, const Emitter& e)
      : map_(scene.textures[size_t(e.texture)]), frame_(e.to_world), scale_(e.scale),
        radius_(scene.scene_scale), w_(map_.width), h_(map_.height) {
    const int cells = w_ * (h_ - 1);
    cdf_.resize(size_t(cells));
    double total = 0;
    for (int j = 0; j + 1 < h_; ++j) {
      const double band = std::cos(kPi * j / (h_ - 1)) - std::cos(kPi * (j + 1) / (h_ - 1));
      for (int k = 0; k < w_; ++k) {
        double m = 0;
        for (int dj = 0; dj < 2; ++dj)
          for (int dk = 0; dk < 2; ++dk) m = std::max(m, luminance(node(k + dk, j + dj)));
        total += m * band * (2 * kPi / w_);
        cdf_[size_t(j * w_ + k)] = total;
      }
    }
    total_ = total;
    double mean_lum = 0;
    for (int j = 0; j < h_; ++j)
      for (int k = 0; k < w_; ++k) mean_lum += luminance(node(k, j)) / (w_ * h_);
    mean_ = scale_ * mean_lum;
  }

  void prepare(const ShadingPoint&, bool, LightSetup* s) const override {
    s->begin();
    s->usable = total_ > 0;
    s->weight = kPi * mean_; // an estimate of F (the whole hemisphere at the mean)
  }
  bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double> u,
              LightSample* out) const override {
    if (!s.usable) return false;
    const double x = u.x * total_;
    const size_t c = std::min(size_t(std::upper_bound(cdf_.begin(), cdf_.end(), x) - cdf_.begin()),
                              cdf_.size() - 1);
    const double lo = c ? cdf_[c - 1] : 0, wc = cdf_[c] - lo;
    if (!(wc > 0)) return false;
    const double r = std::clamp((x - lo) / wc, 0.0, 1.0); // reused for cos(theta)
    const int j = int(c) / w_, k = int(c) % w_;
    const double c0 = std::cos(kPi * j / (h_ - 1)), c1 = std::cos(kPi * (j + 1) / (h_ - 1));
    const double ct = c0 + r * (c1 - c0), st = std::sqrt(std::max(0.0, 1 - ct * ct));
    const double phi = 2 * kPi * (k + 0.5 + u.y) / w_;
    const V3 w = frame_.to_world(V3(std::sin(phi) * st, ct, -std::cos(phi) * st));
    if (!(dot(w, sp.n) > 0)) return false;
    LightSample ls;
    ls.w = w, ls.pdf = pdf(sp, s, w, nullptr), ls.Le = radiance_escaped(w);
    if (!(ls.pdf > 0)) return false;
    *out = ls;
    return true;
  }
  double pdf(const ShadingPoint&, const LightSetup& s, const V3& w, const Hit*) const override {
    if (!s.usable) return 0;
    int j, k;
    double u, v;
    coordinates(w, &u, &v);
    cell(u, v, &k, &j);
    const size_t c = size_t(j * w_ + k);
    const double wc = cdf_[c] - (c ? cdf_[c - 1] : 0);
    const double band = std::cos(kPi * j / (h_ - 1)) - std::cos(kPi * (j + 1) / (h_ - 1));
    return wc / (total_ * band * (2 * kPi / w_));
  }
  Rgb radiance_escaped(const V3& w) const override {
    double u, v;
    coordinates(w, &u, &v);
    // grid coordinates: columns at (k + 1/2) / W, rows at j / (H - 1)
    double x = (u - 0.5 / w_) * w_;
    x -= w_ * std::floor(x / w_);
    const double y = v * (h_ - 1);
    const int k = std::min(int(x), w_ - 1), j = std::min(int(y), h_ - 2);
    const double fx = x - k, fy = y - j;
    const Rgb top = (1 - fx) * node(k, j) + fx * node(k + 1, j);
    const Rgb bottom = (1 - fx) * node(k, j + 1) + fx * node(k + 1, j + 1);
    return scale_ * ((1 - fy) * top + fy * bottom);
  }
  double power() const override { return mean_ * kPi * 4 * kPi * radius_ * radius_; }
  bool is_infinite() const override { return true; }
  bool normal_only() const override { return true; }

private:
  Rgb node(int k, int j) const { // texel (k mod W, j)
    const size_t i = (size_t(j) * size_t(w_) + size_t(k % w_)) * 3;
    return {map_.rgb[i], map_.rgb[i + 1], map_.rgb[i + 2]};
  }
  void coordinates(V3 w, double* u, double* v) const {
    const V3 l = frame_.to_local(w);
    double a = std::atan2(l.x, -l.z) / (2 * kPi);
    *u = a - std::floor(a);
    *v = std::acos(std::clamp(l.y, -1.0, 1.0)) / kPi;
  }
  // The sampling cell holding (u, v): between columns k and k + 1, rows j and j + 1.
  void cell(double u, double v, int* k, int* j) const {
    double x = (u - 0.5 / w_) * w_;
    x -= w_ * std::floor(x / w_);
    *k = std::clamp(int(x), 0, w_ - 1);
    *j = std::clamp(int(v * (h_ - 1)), 0, h_ - 2);
  }

  const Texture& map_;
  LocalFrame frame_;
  double scale_, radius_;
  int w_, h_;
  std::vector<double> cdf_;
  double total_ = 0, mean_ = 0;
};

} // namespace

std::unique_ptr<Light> make_envmap_light(const Scene& scene, const Emitter& e) {
  return std::make_unique<EnvmapLight>(scene, e);
}

} // namespace nusselt::render
