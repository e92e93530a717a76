#include "gi/raytrace/bvh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "test_worlds.hpp"

namespace candela::gi {
namespace {

using testing::random_boxes;

bool contains(const BvhNode& outer, const BvhNode& inner) {
  for (int axis = 0; axis < 3; ++axis)
    if (inner.min[axis] < outer.min[axis] || inner.max[axis] > outer.max[axis]) return false;
  return true;
}

// Every primitive sits in exactly one leaf; children lie inside parents;
// leaf boxes hold their primitives.
void expect_well_formed(const Bvh& bvh, const std::vector<Aabb>& boxes, size_t expected_count) {
  ASSERT_FALSE(bvh.nodes.empty());
  std::vector<int> seen(boxes.size(), 0);
  size_t leaf_slots = 0;
  for (size_t i = 0; i < bvh.nodes.size(); ++i) {
    const BvhNode& node = bvh.nodes[i];
    if (node.is_leaf()) {
      for (uint32_t slot = node.offset; slot < node.offset + node.count(); ++slot) {
        ASSERT_LT(slot, bvh.primitive_order.size());
        const uint32_t primitive = bvh.primitive_order[slot];
        ++seen[primitive];
        ++leaf_slots;
        const Aabb& box = boxes[primitive];
        for (int axis = 0; axis < 3; ++axis) {
          EXPECT_LE(node.min[axis], box.min[axis]);
          EXPECT_GE(node.max[axis], box.max[axis]);
        }
      }
    } else {
      ASSERT_LT(i + 1, bvh.nodes.size());
      ASSERT_LT(node.offset, bvh.nodes.size());
      ASSERT_GT(node.offset, i + 1);
      EXPECT_TRUE(contains(node, bvh.nodes[i + 1]));
      EXPECT_TRUE(contains(node, bvh.nodes[node.offset]));
    }
  }
  EXPECT_EQ(leaf_slots, expected_count);
  EXPECT_EQ(bvh.primitive_order.size(), expected_count);
  for (int count : seen) EXPECT_LE(count, 1);
}

int tree_depth(const Bvh& bvh, uint32_t index) {
  const BvhNode& node = bvh.nodes[index];
  if (node.is_leaf()) return 1;
  return 1 + std::max(tree_depth(bvh, index + 1), tree_depth(bvh, node.offset));
}

TEST(Bvh, NodeIs32Bytes) {
  EXPECT_EQ(sizeof(BvhNode), 32u);
}

TEST(Bvh, RandomBoxesGiveAWellFormedTree) {
  const std::vector<Aabb> boxes = random_boxes(5000, 7);
  const Bvh bvh = build_bvh(boxes);
  expect_well_formed(bvh, boxes, boxes.size());
  // A balanced tree: logarithmic depth, small leaves.
  EXPECT_LT(tree_depth(bvh, 0), 40);
  for (const BvhNode& node : bvh.nodes)
    if (node.is_leaf()) {
      EXPECT_LE(node.count(), 16u);
    }
}

// The parallel build joins its subtrees in depth-first order: the very
// same nodes and primitive order as the build on one thread.
TEST(Bvh, ParallelBuildGivesTheSameTreeForAnyThreadCount) {
  std::vector<Aabb> boxes = random_boxes(8000, 9);
  boxes[17] = Aabb{};  // an empty box, left out by every build
  const Bvh serial = build_bvh(boxes);
  ASSERT_GT(serial.nodes.size(), 1000u);
  for (const int threads : {2, 5}) {
    BvhBuildOptions options;
    options.threads = threads;
    const Bvh parallel = build_bvh(boxes, options);
    ASSERT_EQ(parallel.nodes.size(), serial.nodes.size()) << threads;
    EXPECT_EQ(parallel.primitive_order, serial.primitive_order) << threads;
    size_t different = 0;
    for (size_t i = 0; i < serial.nodes.size(); ++i)
      different += std::memcmp(&parallel.nodes[i], &serial.nodes[i], sizeof(BvhNode)) != 0;
    EXPECT_EQ(different, 0u) << threads;
  }
}

// Counting primitives in blocks of four (the SIMD triangle groups) makes
// fuller leaves: fewer nodes, still a well-formed tree.
TEST(Bvh, CostBlocksMakeFullerLeaves) {
  const std::vector<Aabb> boxes = random_boxes(5000, 10, 0.3f);
  BvhBuildOptions options;
  options.cost_block = 4;
  const Bvh blocked = build_bvh(boxes, options);
  expect_well_formed(blocked, boxes, boxes.size());
  const Bvh plain = build_bvh(boxes);
  EXPECT_LT(blocked.nodes.size() * 3, plain.nodes.size() * 2);
}

TEST(Bvh, EmptyAndNonFiniteBoxesAreLeftOut) {
  std::vector<Aabb> boxes = random_boxes(100, 3);
  boxes[5] = Aabb{};
  boxes[17].max.x = kInfinity;
  boxes[42].min.y = std::nanf("");
  const Bvh bvh = build_bvh(boxes);
  expect_well_formed(bvh, boxes, boxes.size() - 3);
  for (uint32_t primitive : bvh.primitive_order) {
    EXPECT_NE(primitive, 5u);
    EXPECT_NE(primitive, 17u);
    EXPECT_NE(primitive, 42u);
  }
  EXPECT_TRUE(build_bvh(std::vector<Aabb>{}).empty());
}

TEST(Bvh, CoincidentBoxesAndHugeCoordinatesBuild) {
  std::vector<Aabb> same(1000);
  for (Aabb& box : same) box.extend({1, 1, 1}), box.extend({2, 2, 2});
  const Bvh bvh = build_bvh(same);
  expect_well_formed(bvh, same, same.size());
  std::vector<Aabb> huge = random_boxes(200, 11);
  for (Aabb& box : huge) box.min = box.min * 1e29f, box.max = box.max * 1e29f;
  expect_well_formed(build_bvh(huge), huge, huge.size());
}

TEST(Bvh, TraversalVisitsEveryBoxTheRayEnters) {
  const std::vector<Aabb> boxes = random_boxes(2000, 5);
  const Bvh bvh = build_bvh(boxes);
  std::mt19937 random(9);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 origin{unit(random) * 15, unit(random) * 15, unit(random) * 15};
    const Vec3 direction{unit(random), unit(random), unit(random)};
    const RayBoxSetup setup = setup_ray_box(origin, direction);
    std::vector<int> visited(boxes.size(), 0);
    float t_max = kInfinity;
    traverse_bvh(bvh, setup, 0.0f, t_max, [&](uint32_t slot, float&) {
      ++visited[bvh.primitive_order[slot]];
      return false;
    });
    for (size_t i = 0; i < boxes.size(); ++i) {
      BvhNode leaf{};
      for (int axis = 0; axis < 3; ++axis)
        leaf.min[axis] = boxes[i].min[axis], leaf.max[axis] = boxes[i].max[axis];
      const int expected = ray_enters_node(setup, leaf, 0.0f, kInfinity) ? 1 : 0;
      if (expected == 1) {
        EXPECT_EQ(visited[i], 1) << i;
      }
    }
  }
}

}  // namespace
}  // namespace candela::gi
