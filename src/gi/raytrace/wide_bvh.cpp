#include "gi/raytrace/wide_bvh.hpp"

#include <algorithm>

namespace candela::gi {
namespace {

double node_area(const BvhNode& node) {
  const double dx = static_cast<double>(node.max[0]) - node.min[0];
  const double dy = static_cast<double>(node.max[1]) - node.min[1];
  const double dz = static_cast<double>(node.max[2]) - node.min[2];
  return 2.0 * (dx * dy + dy * dz + dz * dx);
}

uint32_t second_child(const BvhNode& node) {
  return node.offset;
}

// Fills wide node `wide_index` with up to kWidth descendants of binary node
// `binary_index`, then recurses into its interior children.
template <class Tree>
void collapse(const Bvh& bvh, uint32_t binary_index, uint32_t wide_index, Tree& out) {
  constexpr size_t kWidth = sizeof(out.nodes[0].child) / sizeof(uint32_t);
  const BvhNode& root = bvh.nodes[binary_index];
  std::vector<uint32_t> children;
  if (root.is_leaf()) {
    children.push_back(binary_index);
  } else {
    children = {binary_index + 1, second_child(root)};
    while (children.size() < kWidth) {
      // Open the interior child of largest area.
      int best = -1;
      double best_area = -1.0;
      for (size_t i = 0; i < children.size(); ++i) {
        const BvhNode& c = bvh.nodes[children[i]];
        if (!c.is_leaf() && node_area(c) > best_area)
          best = static_cast<int>(i), best_area = node_area(c);
      }
      if (best < 0) break;
      const uint32_t opened = children[static_cast<size_t>(best)];
      children[static_cast<size_t>(best)] = opened + 1;
      children.push_back(second_child(bvh.nodes[opened]));
    }
  }
  std::vector<std::pair<int, uint32_t>> interior;  // lane, binary node
  for (int lane = 0; lane < static_cast<int>(kWidth); ++lane) {
    auto& node = out.nodes[wide_index];
    if (static_cast<size_t>(lane) >= children.size()) {
      node.child[lane] = kEmptyChild, node.count[lane] = 0;
      node.min_x[lane] = node.min_y[lane] = node.min_z[lane] = kInfinity;
      node.max_x[lane] = node.max_y[lane] = node.max_z[lane] = -kInfinity;
      continue;
    }
    const BvhNode& c = bvh.nodes[children[static_cast<size_t>(lane)]];
    node.min_x[lane] = c.min[0], node.min_y[lane] = c.min[1], node.min_z[lane] = c.min[2];
    node.max_x[lane] = c.max[0], node.max_y[lane] = c.max[1], node.max_z[lane] = c.max[2];
    if (c.is_leaf()) {
      node.child[lane] = c.offset, node.count[lane] = c.count();
    } else {
      node.count[lane] = 0;
      interior.push_back({lane, children[static_cast<size_t>(lane)]});
    }
  }
  for (const auto& [lane, binary] : interior) {
    const uint32_t child_index = static_cast<uint32_t>(out.nodes.size());
    out.nodes.emplace_back();
    out.nodes[wide_index].child[lane] = child_index;
    collapse(bvh, binary, child_index, out);
  }
}

template <class Tree>
Tree collapse_tree(const Bvh& bvh, size_t reserve) {
  Tree out;
  if (bvh.nodes.empty()) return out;
  out.nodes.reserve(reserve);
  out.nodes.emplace_back();
  collapse(bvh, 0, 0, out);
  out.nodes.shrink_to_fit();
  return out;
}

}  // namespace

WideBvh collapse_to_wide(const Bvh& bvh) {
  return collapse_tree<WideBvh>(bvh, bvh.nodes.size() / 2 + 1);
}

WideBvh8 collapse_to_wide8(const Bvh& bvh) {
  return collapse_tree<WideBvh8>(bvh, bvh.nodes.size() / 4 + 1);
}

}  // namespace candela::gi
