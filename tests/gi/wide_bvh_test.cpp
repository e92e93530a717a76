#include "gi/raytrace/wide_bvh.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_worlds.hpp"

namespace candela::gi {
namespace {

using testing::random_boxes;

TEST(WideBvh, NodesAre128BytesAndEveryLeafSlotAppearsOnce) {
  EXPECT_EQ(sizeof(WideBvhNode), 128u);
  for (const int count : {1, 3, 17, 4000}) {
    const std::vector<Aabb> boxes = random_boxes(count, static_cast<uint32_t>(count), 0.7f);
    const Bvh binary = build_bvh(boxes);
    const WideBvh wide = collapse_to_wide(binary);
    ASSERT_FALSE(wide.nodes.empty());
    std::vector<int> seen(binary.primitive_order.size(), 0);
    for (const WideBvhNode& node : wide.nodes)
      for (int lane = 0; lane < 4; ++lane) {
        if (node.child[lane] == kEmptyChild) continue;
        if (node.count[lane] == 0) {
          ASSERT_LT(node.child[lane], wide.nodes.size());
          continue;
        }
        for (uint32_t slot = node.child[lane]; slot < node.child[lane] + node.count[lane]; ++slot) {
          ASSERT_LT(slot, seen.size());
          ++seen[slot];
          const Aabb& box = boxes[binary.primitive_order[slot]];
          EXPECT_LE(node.min_x[lane], box.min.x);
          EXPECT_GE(node.max_z[lane], box.max.z);
        }
      }
    for (size_t slot = 0; slot < seen.size(); ++slot) EXPECT_EQ(seen[slot], 1) << slot;
    // Four-wide: far fewer nodes than the binary tree.
    if (count > 100) {
      EXPECT_LT(wide.nodes.size() * 2, binary.nodes.size());
    }
  }
}

// The eight-wide collapse: the same invariants, and fewer nodes than the
// four-wide tree.
TEST(WideBvh8, NodesAre256BytesAndEveryLeafSlotAppearsOnce) {
  EXPECT_EQ(sizeof(WideBvh8Node), 256u);
  for (const int count : {1, 5, 33, 4000}) {
    const std::vector<Aabb> boxes = random_boxes(count, static_cast<uint32_t>(count) + 1, 0.7f);
    const Bvh binary = build_bvh(boxes);
    const WideBvh8 wide = collapse_to_wide8(binary);
    ASSERT_FALSE(wide.nodes.empty());
    std::vector<int> seen(binary.primitive_order.size(), 0);
    std::vector<int> referenced(wide.nodes.size(), 0);
    for (const WideBvh8Node& node : wide.nodes)
      for (int lane = 0; lane < 8; ++lane) {
        if (node.child[lane] == kEmptyChild) {
          EXPECT_EQ(node.count[lane], 0u);
          EXPECT_GT(node.min_x[lane], node.max_x[lane]);  // an empty box
          continue;
        }
        if (node.count[lane] == 0) {
          ASSERT_LT(node.child[lane], wide.nodes.size());
          ++referenced[node.child[lane]];
          continue;
        }
        for (uint32_t slot = node.child[lane]; slot < node.child[lane] + node.count[lane]; ++slot) {
          ASSERT_LT(slot, seen.size());
          ++seen[slot];
          const Aabb& box = boxes[binary.primitive_order[slot]];
          EXPECT_LE(node.min_y[lane], box.min.y);
          EXPECT_GE(node.max_x[lane], box.max.x);
        }
      }
    for (size_t slot = 0; slot < seen.size(); ++slot) EXPECT_EQ(seen[slot], 1) << slot;
    // Every node but the root is some node's child, once.
    EXPECT_EQ(referenced[0], 0);
    for (size_t i = 1; i < referenced.size(); ++i) EXPECT_EQ(referenced[i], 1) << i;
    if (count > 100) {
      EXPECT_LT(wide.nodes.size(), collapse_to_wide(binary).nodes.size());
    }
  }
}

TEST(WideBvh, TraversalVisitsEveryBoxTheRayEnters) {
  const std::vector<Aabb> boxes = random_boxes(3000, 21, 0.7f);
  const Bvh binary = build_bvh(boxes);
  const WideBvh wide = collapse_to_wide(binary);
  std::mt19937 random(22);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 origin{unit(random) * 15, unit(random) * 15, unit(random) * 15};
    // Some rays parallel to an axis (a zero direction component).
    Vec3 direction{unit(random), unit(random), unit(random)};
    if (trial % 5 == 0) direction.y = 0.0f;
    const RayBoxSetup setup = setup_ray_box(origin, direction);
    std::vector<int> visited(boxes.size(), 0);
    float t_max = kInfinity;
    traverse_wide_bvh(wide, setup, 0.0f, t_max, [&](uint32_t slot, float&) {
      ++visited[binary.primitive_order[slot]];
      return false;
    });
    for (size_t i = 0; i < boxes.size(); ++i) {
      BvhNode box{};
      for (int axis = 0; axis < 3; ++axis)
        box.min[axis] = boxes[i].min[axis], box.max[axis] = boxes[i].max[axis];
      const int expected = ray_enters_node(setup, box, 0.0f, kInfinity) ? 1 : 0;
      if (expected == 1) {
        EXPECT_EQ(visited[i], 1) << "trial " << trial << " box " << i;
      }
      EXPECT_LE(visited[i], 1);
    }
  }
}

}  // namespace
}  // namespace candela::gi
