// Light trees (internal): one binary tree over the bounded lights, built at load time with
// pbrt-v4's split cost, walked two ways (docs/renderer.md, Many lights):
//   bvh   pbrt-v4's BVHLightSampler: a child is chosen by LightBounds::Importance, the
//         infinite lights apart with probability 1 / (infinite lights + 1) each;
//   tree  ours: a node is weighed by a bound of its lights' irradiance weights
//         (weight_bound), a cluster of up to kCluster lights by their exact weights (the
//         projected set-ups, as irradiance selection), the infinite lights by their exact
//         weights against the root's.
// select() is one stochastic descent; pmf() is the probability that select() picks a light
// at the same point, by the same walk (for MIS).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "lights/light.h"

namespace nusselt::render {

// One node: its LightBounds rounded outwards to floats, and its lights' range in the tree's
// order.
struct LightNode {
  float lo[3], hi[3];
  float w[3];
  float phi, cos_o, cos_e;
  float emission, radiance, radiance_sum;
  uint32_t first = 0, count = 0; // LightTree::order()[first, first + count)
  uint32_t second = 0;           // the second child (the first is the next node); 0: a leaf
  bool two_sided = false;
};

// pbrt-v4's LightBounds::Importance at o with normal n (its cosine bounds, the distance
// clamped to half the box's diagonal).
double pbrt_importance(const LightNode& node, V3 o, V3 n);
// Ours, two bounds at o with normal n: `sum`, of the sum of the irradiance weights of the
// node's lights (the least of sum(emission) min(1, 2 cos_max) / d_min^2 and
// pi sum(mean(Le)); at most 1e30); and `seen`, the node's weight in `tree`, of each light's
// weight and of what they give together seen through one another (also max mean(Le) F of
// the bounding sphere, so never above pi max mean(Le) for area lights; `sum` as the weight
// measured worse: docs/renderer.md). 0 only where the node's box lies wholly below the horizon. Not
// bounds for a node holding point lights with o in its box (there the lights are taken to
// be half its radius away: light_bounds.cpp).
struct NodeBounds {
  double sum = 0, seen = 0;
};
NodeBounds node_bounds(const LightNode& node, V3 o, V3 n);
// `seen`.
double weight_bound(const LightNode& node, V3 o, V3 n);

class LightTree {
public:
  enum class Mode { bvh, tree };
  static constexpr uint32_t kCluster = 8; // `tree`: lights weighed exactly below this many
  static constexpr uint32_t kNone = ~0u;

  LightTree() = default;
  LightTree(const std::vector<std::unique_ptr<Light>>& lights, Mode mode);

  // Picks a light from *u (rescaled for re-use); *p its probability. weight(i): light i's
  // irradiance weight at sp (only `tree` asks). False if nothing can be picked.
  template <class Weight>
  bool select(const ShadingPoint& sp, double* u, size_t* light, double* p, Weight&& weight) const;
  // The probability that select() at sp picks `light`.
  template <class Weight>
  double pmf(const ShadingPoint& sp, size_t light, Weight&& weight) const;

  const std::vector<LightNode>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }
  size_t bytes() const; // the tree's memory

private:
  bool is_leaf(const LightNode& n) const {
    return mode_ == Mode::bvh ? n.second == 0 : n.count <= kCluster;
  }
  template <class Weight>
  double importance(const LightNode& n, const ShadingPoint& sp, Weight& weight) const {
    if (mode_ == Mode::bvh) return pbrt_importance(n, sp.o, sp.n);
    if (n.count > kCluster) return weight_bound(n, sp.o, sp.n);
    double sum = 0;
    for (uint32_t k = n.first; k < n.first + n.count; ++k) sum += positive(weight(order_[k]));
    return sum;
  }
  // What the root level weighs: each infinite light (index < infinite_.size()), then the tree.
  template <class Weight>
  double root_weight(size_t i, const ShadingPoint& sp, Weight& weight) const {
    if (i == infinite_.size()) return nodes_.empty() ? 0 : tree_weight(sp, weight);
    return mode_ == Mode::bvh ? 1 : positive(weight(infinite_[i]));
  }
  template <class Weight>
  double tree_weight(const ShadingPoint& sp, Weight& weight) const {
    if (mode_ == Mode::bvh) return 1;
    return importance(nodes_[0], sp, weight);
  }
  static double positive(double w) { return w > 0 ? w : 0; }
  // Picks one of k items by weight(i) (summed in order), rescaling *x; k if none.
  template <class W>
  static size_t pick(size_t k, W&& w, double* x, double* p);
  uint32_t node_count(uint32_t first, uint32_t count) const;

  Mode mode_ = Mode::bvh;
  std::vector<LightNode> nodes_;
  std::vector<uint32_t> order_;    // light indices in the tree's order
  std::vector<uint32_t> position_; // light -> its place in order_ (kNone: not in the tree)
  std::vector<uint32_t> infinite_; // the infinite lights
};

template <class W>
size_t LightTree::pick(size_t k, W&& w, double* x, double* p) {
  double total = 0;
  for (size_t i = 0; i < k; ++i) total += w(i);
  if (!(total > 0)) return k;
  const double t = *x * total;
  size_t chosen = k;
  double lo = 0, wc = 0, acc = 0;
  for (size_t i = 0; i < k; ++i) {
    const double wi = w(i);
    if (!(wi > 0)) continue;
    chosen = i, lo = acc, wc = wi;
    acc += wi;
    if (t < acc) break; // else rounding: the last positive one
  }
  *p = wc / total;
  *x = std::min(std::max(0.0, (t - lo) / wc), 1 - 0x1p-53);
  return chosen;
}

template <class Weight>
bool LightTree::select(const ShadingPoint& sp, double* u, size_t* light, double* p,
                       Weight&& weight) const {
  const size_t ni = infinite_.size();
  double pr = 1;
  const size_t top = pick(
      ni + 1, [&](size_t i) { return root_weight(i, sp, weight); }, u, &pr);
  if (top > ni) return false;
  if (top < ni) return *light = infinite_[top], *p = pr, true;
  uint32_t k = 0;
  while (!is_leaf(nodes_[k])) {
    const uint32_t a = k + 1, b = nodes_[k].second;
    const double ia = importance(nodes_[a], sp, weight), ib = importance(nodes_[b], sp, weight);
    const double tot = ia + ib;
    if (!(tot > 0)) return false;
    const double t = *u * tot;
    const bool left = !(ib > 0) || (ia > 0 && t < ia);
    pr *= (left ? ia : ib) / tot;
    *u = std::min(std::max(0.0, left ? t / ia : (t - ia) / ib), 1 - 0x1p-53);
    k = left ? a : b;
  }
  const LightNode& leaf = nodes_[k];
  if (mode_ == Mode::bvh) {
    if (k == 0 && !(pbrt_importance(leaf, sp.o, sp.n) > 0)) return false;
    return *light = order_[leaf.first], *p = pr, true;
  }
  double pc = 0;
  const size_t c = pick(
      leaf.count, [&](size_t i) { return positive(weight(order_[leaf.first + i])); }, u, &pc);
  if (c >= leaf.count) return false;
  return *light = order_[leaf.first + c], *p = pr * pc, true;
}

template <class Weight>
double LightTree::pmf(const ShadingPoint& sp, size_t light, Weight&& weight) const {
  const size_t ni = infinite_.size();
  const uint32_t pos = light < position_.size() ? position_[light] : kNone;
  size_t top = ni; // the tree
  if (pos == kNone) {
    for (top = 0; top < ni && infinite_[top] != light; ++top) {
    }
    if (top == ni) return 0; // neither infinite nor in the tree (phi 0)
  }
  double total = 0;
  for (size_t i = 0; i <= ni; ++i) total += root_weight(i, sp, weight);
  const double w_top = root_weight(top, sp, weight);
  if (!(total > 0) || !(w_top > 0)) return 0;
  double pr = w_top / total;
  if (top < ni) return pr;
  uint32_t k = 0;
  while (!is_leaf(nodes_[k])) {
    const uint32_t a = k + 1, b = nodes_[k].second;
    const double ia = importance(nodes_[a], sp, weight), ib = importance(nodes_[b], sp, weight);
    const bool left = pos < nodes_[b].first;
    const double side = left ? ia : ib, tot = ia + ib;
    if (!(side > 0)) return 0;
    pr *= side / tot;
    k = left ? a : b;
  }
  const LightNode& leaf = nodes_[k];
  if (mode_ == Mode::bvh) return k == 0 && !(pbrt_importance(leaf, sp.o, sp.n) > 0) ? 0 : pr;
  double sum = 0;
  for (uint32_t i = leaf.first; i < leaf.first + leaf.count; ++i)
    sum += positive(weight(order_[i]));
  const double wl = positive(weight(light));
  return sum > 0 ? pr * wl / sum : 0;
}

} // namespace nusselt::render
