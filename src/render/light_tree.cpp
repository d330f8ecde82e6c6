// Building the light tree (light_tree.h) with pbrt-v4's split cost: for each axis, 12
// buckets of the lights' box centres, and the split that minimises
//   sum over the two sides of phi M_omega Kr area(box)
// (BVHLightSampler::EvaluateCost: M_omega the orientation measure of the cone of emission,
// Kr the node's largest extent over its extent along the axis). One light a leaf.
#include <algorithm>
#include <array>
#include <cmath>

#include "light_tree.h"

namespace nusselt::render {
namespace {

constexpr int kBuckets = 12;
constexpr int kMaxCostDepth = 64; // deeper: median splits, so that no input recurses deeply

struct Item {
  LightBounds b;
  V3 centre; // of the box
  uint32_t light;
};

V3 centre(const LightBounds& b) {
  return 0.5 * (b.lo + b.hi);
}

// bounds_union(into, b) in place, without the cone's trigonometry where either cone is the
// whole sphere (spheres and points): the builder's inner loop.
void grow(LightBounds& into, const LightBounds& b) {
  if (!(b.phi > 0)) return;
  if (!(into.phi > 0)) return (void)(into = b);
  if (into.cos_o > -1 || b.cos_o > -1) return (void)(into = bounds_union(into, b));
  into.lo = vmin(into.lo, b.lo), into.hi = vmax(into.hi, b.hi);
  into.cos_e = std::min(into.cos_e, b.cos_e);
  into.two_sided = into.two_sided || b.two_sided;
  into.phi += b.phi, into.emission += b.emission;
  into.radiance = std::max(into.radiance, b.radiance);
  into.radiance_sum += b.radiance_sum;
}

// pbrt-v4's M_omega: 4 pi for a cone of normals in every direction (theta_o = pi).
double orientation_measure(const LightBounds& b) {
  if (b.cos_o <= -1) return 4 * kPi;
  const double theta_o = std::acos(std::clamp(b.cos_o, -1.0, 1.0));
  const double theta_e = std::acos(std::clamp(b.cos_e, -1.0, 1.0));
  const double theta_w = std::min(theta_o + theta_e, kPi);
  const double sin_o = std::sqrt(std::max(0.0, 1 - b.cos_o * b.cos_o));
  return 2 * kPi * (1 - b.cos_o) + kPi / 2 *
                                       (2 * theta_w * sin_o - std::cos(theta_o - 2 * theta_w) -
                                        2 * theta_o * sin_o + b.cos_o);
}

double cost(const LightBounds& b, V3 node_diag, int dim) {
  if (!(b.phi > 0)) return 0;
  const double m_omega = orientation_measure(b);
  const double kr = max_comp(node_diag) / node_diag[dim];
  const V3 d = b.hi - b.lo;
  const double area = 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
  return b.phi * m_omega * kr * area;
}

float down(double x) {
  const float f = float(x);
  return double(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float up(double x) {
  const float f = float(x);
  return double(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

LightNode make_node(const LightBounds& b, uint32_t first, uint32_t count) {
  LightNode n;
  for (int k = 0; k < 3; ++k)
    n.lo[k] = down(b.lo[k]), n.hi[k] = up(b.hi[k]), n.w[k] = float(b.w[k]);
  n.phi = float(b.phi);
  n.cos_o = down(b.cos_o), n.cos_e = down(b.cos_e); // wider cones
  n.emission = up(b.emission), n.radiance = up(b.radiance), n.radiance_sum = up(b.radiance_sum);
  n.first = first, n.count = count, n.two_sided = b.two_sided;
  return n;
}

class Builder {
public:
  Builder(std::vector<Item>& items, std::vector<LightNode>& nodes) : items_(items), nodes_(nodes) {}

  // Builds the subtree of items [start, end); returns its node.
  uint32_t build(size_t start, size_t end, int depth) {
    LightBounds all;
    V3 clo(std::numeric_limits<double>::infinity()), chi(-std::numeric_limits<double>::infinity());
    for (size_t i = start; i < end; ++i) {
      grow(all, items_[i].b);
      clo = vmin(clo, items_[i].centre), chi = vmax(chi, items_[i].centre);
    }
    const uint32_t index = uint32_t(nodes_.size());
    nodes_.push_back(make_node(all, uint32_t(start), uint32_t(end - start)));
    if (end - start == 1) return index;
    const size_t mid = split(start, end, depth, all, clo, chi);
    build(start, mid, depth + 1); // the next node
    const uint32_t second = build(mid, end, depth + 1);
    nodes_[index].second = second;
    return index;
  }

private:
  // pbrt-v4's bucketed split; where it finds none (point lights: boxes of area 0, or past
  // kMaxCostDepth), the median along the widest axis of the centres (pbrt: the middle of
  // the list as it stands).
  size_t split(size_t start, size_t end, int depth, const LightBounds& all, V3 clo, V3 chi) {
    const V3 ext = chi - clo;
    const size_t mid = depth > kMaxCostDepth ? start : cost_split(start, end, all, clo, ext);
    if (mid != start && mid != end) return mid;
    const size_t middle = (start + end) / 2;
    const int dim = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    std::nth_element(items_.begin() + long(start), items_.begin() + long(middle),
                     items_.begin() + long(end), [dim](const Item& a, const Item& b) {
                       return a.centre[dim] < b.centre[dim] ||
                              (a.centre[dim] == b.centre[dim] && a.light < b.light);
                     });
    return middle;
  }

  // The split of least cost: the first item of the second side (start if none).
  size_t cost_split(size_t start, size_t end, const LightBounds& all, V3 clo, V3 ext) {
    const V3 diag = all.hi - all.lo;
    double best = std::numeric_limits<double>::infinity();
    int best_dim = -1, best_bucket = -1;
    for (int dim = 0; dim < 3; ++dim) {
      if (!(ext[dim] > 0)) continue;
      std::array<LightBounds, kBuckets> bucket{};
      for (size_t i = start; i < end; ++i) {
        grow(bucket[size_t(bucket_of(items_[i].centre, dim, clo, ext))], items_[i].b);
      }
      // the cost of buckets [0, s] and of (s, kBuckets), by a sweep from each end
      std::array<double, kBuckets> below{}, above{};
      LightBounds b0, b1;
      for (int k = 0; k < kBuckets - 1; ++k) {
        grow(b0, bucket[size_t(k)]);
        below[size_t(k)] = cost(b0, diag, dim);
        grow(b1, bucket[size_t(kBuckets - 1 - k)]);
        above[size_t(kBuckets - 2 - k)] = cost(b1, diag, dim);
      }
      for (int s = 0; s < kBuckets - 1; ++s) {
        const double c = below[size_t(s)] + above[size_t(s)];
        if (c > 0 && c < best) best = c, best_dim = dim, best_bucket = s;
      }
    }
    if (best_dim < 0) return start;
    const auto it = std::partition(
        items_.begin() + long(start), items_.begin() + long(end),
        [&](const Item& a) { return bucket_of(a.centre, best_dim, clo, ext) <= best_bucket; });
    return size_t(it - items_.begin());
  }

  static int bucket_of(V3 c, int dim, V3 clo, V3 ext) {
    const int k = int(kBuckets * ((c[dim] - clo[dim]) / ext[dim]));
    return std::clamp(k, 0, kBuckets - 1);
  }

  std::vector<Item>& items_;
  std::vector<LightNode>& nodes_;
};

} // namespace

LightTree::LightTree(const std::vector<std::unique_ptr<Light>>& lights, Mode mode)
    : mode_(mode), position_(lights.size(), kNone) {
  std::vector<Item> items;
  for (size_t i = 0; i < lights.size(); ++i) {
    if (lights[i]->is_infinite()) {
      infinite_.push_back(uint32_t(i));
      continue;
    }
    LightBounds b;
    if (lights[i]->bounds(&b) && b.phi > 0) items.push_back({b, centre(b), uint32_t(i)});
  }
  if (items.empty()) return;
  nodes_.reserve(2 * items.size() - 1);
  Builder(items, nodes_).build(0, items.size(), 0);
  order_.resize(items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    order_[k] = items[k].light;
    position_[items[k].light] = uint32_t(k);
  }
}

size_t LightTree::bytes() const {
  return nodes_.capacity() * sizeof(LightNode) +
         (order_.capacity() + position_.capacity() + infinite_.capacity()) * sizeof(uint32_t);
}

} // namespace nusselt::render
