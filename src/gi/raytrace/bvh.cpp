#include "gi/raytrace/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/thread_pool.hpp"

namespace candela::gi {

double Aabb::surface_area() const {
  if (empty()) return 0.0;
  const double dx = static_cast<double>(max.x) - min.x, dy = static_cast<double>(max.y) - min.y,
               dz = static_cast<double>(max.z) - min.z;
  return 2.0 * (dx * dy + dy * dz + dz * dx);
}

namespace {

// Deeper than this every node is a leaf, so the traversal stack (64) holds.
constexpr int kMaxDepth = 56;
constexpr int kMaxBins = 64;

struct BuildPrimitive {
  Aabb box;
  Vec3 center;
  uint32_t index;
};

struct Split {
  int axis = -1;
  int bin = 0;  // primitives in bins [0, bin] go left
  double cost = 0.0;
};

// Primitives [begin, end) of the build's array, their boxes' union and the
// box of their centres.
struct PrimitiveRange {
  uint32_t begin = 0, end = 0;
  Aabb bounds, centers;
};

// A range of primitives whose subtree is built apart (the parallel build).
struct SubtreeTask {
  PrimitiveRange range;
  int depth;
};

// The placeholder node of a deferred subtree: count and axis bits all set,
// which no built node has (the axis is 0–2).
constexpr uint32_t kDeferred = 0xffffffffu;

// Below this many primitives the build stays on the calling thread.
constexpr size_t kParallelBuildMinimum = 4096;

class Builder {
 public:
  Builder(std::vector<BuildPrimitive>& primitives, const BvhBuildOptions& options, Bvh& bvh)
      : primitives_(primitives), options_(options), bvh_(bvh) {
    options_.bin_count = std::clamp(options_.bin_count, 2, kMaxBins);
    options_.max_leaf_size = std::clamp(options_.max_leaf_size, 1, 255);
    options_.cost_block = std::clamp(options_.cost_block, 1, 64);
  }

  // Ranges of at most `size` primitives become deferred subtrees: a
  // placeholder node (offset: the index in `tasks`) the caller builds later.
  void defer_subtrees(uint32_t size, std::vector<SubtreeTask>* tasks) {
    defer_size_ = size;
    tasks_ = tasks;
  }

  void build(uint32_t begin, uint32_t end, int depth) { build(bounded_range(begin, end), depth); }

  // A range whose box and centre box are known: the partition that made it
  // accumulated them, so no level of the tree passes over its primitives
  // twice.
  void build(const PrimitiveRange& range, int depth) {
    const uint32_t node_index = static_cast<uint32_t>(bvh_.nodes.size());
    bvh_.nodes.emplace_back();
    const uint32_t begin = range.begin, end = range.end, count = end - begin;
    if (count <= defer_size_) {
      bvh_.nodes[node_index].offset = static_cast<uint32_t>(tasks_->size());
      bvh_.nodes[node_index].count_axis = kDeferred;
      tasks_->push_back({range, depth});
      return;
    }
    set_box(bvh_.nodes[node_index], range.bounds);
    const Split split = count > 1 && depth < kMaxDepth
                            ? find_split(begin, end, range.bounds, range.centers)
                            : Split{};
    const double leaf_cost = options_.intersection_cost * blocks(count);
    PrimitiveRange halves[2];
    if (split.axis >= 0 && (split.cost < leaf_cost || count > max_leaf_primitives())) {
      partition(range, split, halves);
    } else if (count > max_leaf_primitives() && depth < kMaxDepth) {
      // All centres coincide: halve by order.
      halves[0] = bounded_range(begin, begin + count / 2);
      halves[1] = bounded_range(begin + count / 2, end);
    } else {
      halves[0].end = end;  // no split
    }
    if (halves[0].end == begin || halves[0].end == end) {
      make_leaf(node_index, begin, count);
      return;
    }
    build(halves[0], depth + 1);
    const uint32_t second = static_cast<uint32_t>(bvh_.nodes.size());
    build(halves[1], depth + 1);
    const int axis = split.axis >= 0 ? split.axis : 0;
    bvh_.nodes[node_index].offset = second;
    bvh_.nodes[node_index].count_axis = static_cast<uint32_t>(axis) << 30;
  }

 private:
  // A leaf may exceed max_leaf_size when the SAH says so, up to this.
  uint32_t max_leaf_primitives() const { return static_cast<uint32_t>(options_.max_leaf_size) * 4; }

  // The SIMD tests a leaf of `count` primitives takes.
  double blocks(uint32_t count) const {
    const uint32_t block = static_cast<uint32_t>(options_.cost_block);
    const uint32_t tests = (count + block - 1) / block;
    return static_cast<double>(tests);
  }

  static void set_box(BvhNode& node, const Aabb& box) {
    for (int axis = 0; axis < 3; ++axis)
      node.min[axis] = box.min[axis], node.max[axis] = box.max[axis];
  }

  void make_leaf(uint32_t node_index, uint32_t begin, uint32_t count) {
    bvh_.nodes[node_index].offset = begin;
    bvh_.nodes[node_index].count_axis = count;
  }

  int bin_of(float center, float low, float scale) const {
    const int bin = static_cast<int>((center - low) * scale);
    return std::clamp(bin, 0, options_.bin_count - 1);
  }

  // The cheapest plane between bins on any axis, by the SAH:
  // cost = C_trav + C_isect · (A_left·N_left + A_right·N_right) / A_parent.
  // One pass over the primitives bins all three axes.
  Split find_split(uint32_t begin, uint32_t end, const Aabb& bounds, const Aabb& centers) const {
    Split best;
    const int bins = options_.bin_count;
    const double parent_area = bounds.surface_area();
    if (!(parent_area > 0.0)) return best;
    float low[3], scale[3];
    bool usable[3];
    for (int axis = 0; axis < 3; ++axis) {
      low[axis] = centers.min[axis];
      const float extent = centers.max[axis] - low[axis];
      usable[axis] = extent > 0.0f && std::isfinite(extent);
      scale[axis] = usable[axis] ? static_cast<float>(bins) / extent : 0.0f;
    }
    std::array<std::array<Aabb, kMaxBins>, 3> bin_boxes{};
    std::array<std::array<uint32_t, kMaxBins>, 3> bin_counts{};
    for (uint32_t i = begin; i < end; ++i) {
      const BuildPrimitive& p = primitives_[i];
      for (int axis = 0; axis < 3; ++axis) {
        const size_t bin = static_cast<size_t>(bin_of(p.center[axis], low[axis], scale[axis]));
        bin_boxes[static_cast<size_t>(axis)][bin].extend(p.box);
        ++bin_counts[static_cast<size_t>(axis)][bin];
      }
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (!usable[axis]) continue;
      const auto& boxes = bin_boxes[static_cast<size_t>(axis)];
      const auto& counts = bin_counts[static_cast<size_t>(axis)];
      // Sweep from the right, then from the left.
      std::array<double, kMaxBins> right_area{};
      std::array<uint32_t, kMaxBins> right_count{};
      Aabb sweep;
      uint32_t sweep_count = 0;
      for (int bin = bins - 1; bin > 0; --bin) {
        sweep.extend(boxes[static_cast<size_t>(bin)]);
        sweep_count += counts[static_cast<size_t>(bin)];
        right_area[static_cast<size_t>(bin)] = sweep.surface_area();
        right_count[static_cast<size_t>(bin)] = sweep_count;
      }
      sweep = Aabb{};
      sweep_count = 0;
      for (int bin = 0; bin < bins - 1; ++bin) {
        sweep.extend(boxes[static_cast<size_t>(bin)]);
        sweep_count += counts[static_cast<size_t>(bin)];
        const uint32_t right = right_count[static_cast<size_t>(bin) + 1];
        if (sweep_count == 0 || right == 0) continue;
        const double cost = options_.traversal_cost +
                            options_.intersection_cost *
                                (sweep.surface_area() * blocks(sweep_count) +
                                 right_area[static_cast<size_t>(bin) + 1] * blocks(right)) /
                                parent_area;
        if (best.axis < 0 || cost < best.cost) best = {axis, bin, cost};
      }
    }
    return best;
  }

  PrimitiveRange bounded_range(uint32_t begin, uint32_t end) const {
    PrimitiveRange range{begin, end, {}, {}};
    for (uint32_t i = begin; i < end; ++i) {
      range.bounds.extend(primitives_[i].box);
      range.centers.extend(primitives_[i].center);
    }
    return range;
  }

  // Splits the range at the plane between bins (left: bins [0, split.bin]),
  // each side's boxes accumulated on the way.
  void partition(const PrimitiveRange& range, const Split& split, PrimitiveRange halves[2]) {
    const int axis = split.axis;
    const float low = range.centers.min[axis];
    const float scale = static_cast<float>(options_.bin_count) / (range.centers.max[axis] - low);
    PrimitiveRange& left = halves[0];
    PrimitiveRange& right = halves[1];
    left = {range.begin, range.begin, {}, {}};
    right = {range.end, range.end, {}, {}};
    uint32_t i = range.begin, j = range.end;
    while (i < j) {
      BuildPrimitive& p = primitives_[i];
      if (bin_of(p.center[axis], low, scale) <= split.bin) {
        left.bounds.extend(p.box), left.centers.extend(p.center);
        ++i;
      } else {
        std::swap(p, primitives_[--j]);
        right.bounds.extend(primitives_[j].box), right.centers.extend(primitives_[j].center);
      }
    }
    left.end = right.begin = i;
  }

  std::vector<BuildPrimitive>& primitives_;
  BvhBuildOptions options_;
  Bvh& bvh_;
  uint32_t defer_size_ = 0;
  std::vector<SubtreeTask>* tasks_ = nullptr;
};

// Copies the top tree's node `index` and its descendants into `out` in
// depth-first order, each deferred placeholder replaced by its subtree.
void join_subtrees(const Bvh& top, uint32_t index, const std::vector<Bvh>& subtrees,
                   std::vector<BvhNode>& out) {
  const BvhNode& node = top.nodes[index];
  if (node.count_axis == kDeferred) {
    // Its interior offsets were relative to its own first node.
    const uint32_t base = static_cast<uint32_t>(out.size());
    for (BvhNode n : subtrees[node.offset].nodes) {
      if (!n.is_leaf()) n.offset += base;
      out.push_back(n);
    }
    return;
  }
  out.push_back(node);
  if (node.is_leaf()) return;
  const size_t self = out.size() - 1;
  join_subtrees(top, index + 1, subtrees, out);
  out[self].offset = static_cast<uint32_t>(out.size());
  join_subtrees(top, node.offset, subtrees, out);
}

// The parallel build: the top on this thread down to ranges of about
// 1/(16 × threads) of the primitives, those subtrees on the pool.
void build_parallel(std::vector<BuildPrimitive>& primitives, const BvhBuildOptions& options,
                    Bvh& bvh) {
  const uint32_t count = static_cast<uint32_t>(primitives.size());
  std::vector<SubtreeTask> tasks;
  Bvh top;
  Builder top_builder(primitives, options, top);
  top_builder.defer_subtrees(count / (16u * static_cast<uint32_t>(options.threads)), &tasks);
  top_builder.build(0, count, 0);
  std::vector<Bvh> subtrees(tasks.size());
  ThreadPool pool(options.threads);
  // Each task partitions only its own range of `primitives`.
  pool.parallel_for(static_cast<int64_t>(tasks.size()), [&](int64_t i) {
    const SubtreeTask& task = tasks[static_cast<size_t>(i)];
    Bvh& subtree = subtrees[static_cast<size_t>(i)];
    Builder builder(primitives, options, subtree);
    builder.build(task.range, task.depth);
  });
  size_t total = top.nodes.size();
  for (const Bvh& subtree : subtrees) total += subtree.nodes.size();
  bvh.nodes.reserve(total);
  join_subtrees(top, 0, subtrees, bvh.nodes);
}

bool is_finite_box(const Aabb& box) {
  return !box.empty() && std::isfinite(box.min.x) && std::isfinite(box.min.y) &&
         std::isfinite(box.min.z) && std::isfinite(box.max.x) && std::isfinite(box.max.y) &&
         std::isfinite(box.max.z);
}

}  // namespace

Bvh build_bvh(std::span<const Aabb> boxes, const BvhBuildOptions& options) {
  std::vector<BuildPrimitive> primitives;
  primitives.reserve(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i)
    if (is_finite_box(boxes[i]))
      primitives.push_back({boxes[i], boxes[i].center(), static_cast<uint32_t>(i)});
  Bvh bvh;
  if (primitives.empty()) return bvh;
  bvh.nodes.reserve(
      2 * primitives.size() / static_cast<size_t>(std::max(1, options.max_leaf_size)) + 1);
  if (options.threads > 1 && primitives.size() >= kParallelBuildMinimum) {
    BvhBuildOptions parallel = options;
    parallel.threads = std::min(options.threads, 256);
    build_parallel(primitives, parallel, bvh);
  } else {
    Builder builder(primitives, options, bvh);
    builder.build(0, static_cast<uint32_t>(primitives.size()), 0);
  }
  bvh.primitive_order.resize(primitives.size());
  for (size_t i = 0; i < primitives.size(); ++i) bvh.primitive_order[i] = primitives[i].index;
  bvh.nodes.shrink_to_fit();
  return bvh;
}

}  // namespace candela::gi
