#include "raster/painter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

constexpr int kWidth = 48;
constexpr int kHeight = 40;
constexpr PixelRect kViewport{0, 0, kWidth, kHeight};

ImageRgba8 painter_image(std::span<const DepthPolygon> polygons, std::span<const int> order) {
  ImageRgba8 image(kWidth, kHeight);
  draw_polygons_in_order(image, polygons, order);
  return image;
}

ImageRgba8 zbuffer_image(std::span<const DepthPolygon> polygons) {
  ImageRgba8 image(kWidth, kHeight);
  DepthBuffer depth(kWidth, kHeight, 1.0f);  // glClearDepth(1)
  draw_polygons_depth_buffered(image, depth, polygons, {DepthFunc::kLess, true});
  return image;
}

Rgba8 color_of(int index) {
  return {static_cast<uint8_t>(40 + 13 * index), static_cast<uint8_t>(200 - 7 * index),
          static_cast<uint8_t>(index), 255};
}

// A random star-shaped (generally concave) outline in the viewport and a bit
// beyond it, so clipping is exercised too.
std::vector<Vec2> random_outline(std::mt19937& rng) {
  std::uniform_real_distribution<float> centre_x(-4.0f, kWidth + 4.0f);
  std::uniform_real_distribution<float> centre_y(-4.0f, kHeight + 4.0f);
  std::uniform_real_distribution<float> radius(0.2f, 1.0f);
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  const int count = std::uniform_int_distribution<int>(3, 9)(rng);
  const float max_radius = std::uniform_real_distribution<float>(4.0f, 24.0f)(rng);
  const float cx = centre_x(rng), cy = centre_y(rng);
  std::vector<Vec2> outline;
  for (int i = 0; i < count; ++i) {
    const float angle = 2.0f * std::numbers::pi_v<float> * (static_cast<float>(i) + jitter(rng)) /
                        static_cast<float>(count);
    const float r = max_radius * radius(rng);
    outline.push_back({cx + r * std::cos(angle), cy + r * std::sin(angle)});
  }
  return outline;
}

// Non-interpenetrating, acyclic scenes: polygon i lives in its own depth
// slab [base_i, base_i + slab), tilted inside it when `tilted`, with slabs
// separated by gaps, so the z-buffer order is the same at every pixel.
std::vector<DepthPolygon> random_slab_scene(std::mt19937& rng, bool tilted) {
  const int count = std::uniform_int_distribution<int>(1, 12)(rng);
  std::vector<int> slabs(static_cast<size_t>(count));
  std::iota(slabs.begin(), slabs.end(), 0);
  std::shuffle(slabs.begin(), slabs.end(), rng);
  std::uniform_real_distribution<float> gradient(-0.0004f, 0.0004f);
  std::vector<DepthPolygon> scene;
  for (int i = 0; i < count; ++i) {
    DepthPolygon polygon;
    polygon.color = color_of(i);
    const float base = 0.05f + 0.07f * static_cast<float>(slabs[static_cast<size_t>(i)]);
    const float gx = tilted ? gradient(rng) : 0.0f, gy = tilted ? gradient(rng) : 0.0f;
    // Slab thickness: |g| * 2 * (24 px * 1.0 + 4) * 2 axes < 0.05 < 0.07.
    const std::vector<Vec2> outline = random_outline(rng);
    const Vec2 anchor = outline.front();
    for (Vec2 v : outline)
      polygon.vertices.push_back(
          {v.x, v.y, base + 0.025f + gx * (v.x - anchor.x) + gy * (v.y - anchor.y)});
    scene.push_back(polygon);
  }
  return scene;
}

int overlapping_pixels(std::span<const DepthPolygon> scene) {
  std::vector<int> count(kWidth * kHeight, 0);
  for (const DepthPolygon& polygon : scene) {
    Contour contour;
    for (Vec3 v : polygon.vertices) contour.push_back(v.xy());
    fill_polygon(std::span<const Vec2>(contour), FillRule::kNonZero, kViewport,
                 [&](int y, int x_begin, int x_end) {
                   for (int x = x_begin; x < x_end; ++x) ++count[y * kWidth + x];
                 });
  }
  return static_cast<int>(std::count_if(count.begin(), count.end(), [](int c) { return c > 1; }));
}

void expect_painter_matches_zbuffer(bool tilted, uint32_t seed) {
  std::mt19937 rng(seed);
  int scenes_with_overlap = 0;
  int input_order_wrong = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::vector<DepthPolygon> scene = random_slab_scene(rng, tilted);
    const ImageRgba8 reference = zbuffer_image(scene);
    ASSERT_EQ(painter_image(scene, depth_sort_far_to_near(scene, DepthSortKey::kFarthestVertex)),
              reference)
        << "trial " << trial;
    ASSERT_EQ(painter_image(scene, depth_sort_far_to_near(scene, DepthSortKey::kCentroid)),
              reference)
        << "trial " << trial;
    const NewellSortResult newell = depth_sort_newell(scene, kViewport);
    ASSERT_EQ(painter_image(scene, newell.order), reference) << "trial " << trial;
    EXPECT_TRUE(newell.conflicts.empty()) << "trial " << trial;
    // The comparison has teeth: drawing in input order is often wrong.
    std::vector<int> input_order(scene.size());
    std::iota(input_order.begin(), input_order.end(), 0);
    if (painter_image(scene, input_order) != reference) ++input_order_wrong;
    if (overlapping_pixels(scene) > 0) ++scenes_with_overlap;
  }
  EXPECT_GT(scenes_with_overlap, 100);
  EXPECT_GT(input_order_wrong, 50);
}

TEST(Painter, ScreenParallelScenesMatchZBuffer) {
  expect_painter_matches_zbuffer(false, 11);
}

TEST(Painter, TiltedSlabScenesMatchZBuffer) {
  expect_painter_matches_zbuffer(true, 12);
}

DepthPolygon quad(float x0, float y0, float x1, float y1, float z_left, float z_right, int color) {
  return {{{x0, y0, z_left}, {x1, y0, z_right}, {x1, y1, z_right}, {x0, y1, z_left}},
          color_of(color)};
}

TEST(Painter, NewellRepairsWrongSimpleSort) {
  // A long tilted quad (z 0.2 at the left, 0.9 at the right) lies in front
  // of a small quad at z = 0.6 near its left end. By farthest vertex the long
  // quad sorts first and the small one wrongly covers it.
  const std::vector<DepthPolygon> scene{quad(2, 4, 40, 20, 0.2f, 0.9f, 0),
                                        quad(4, 8, 14, 16, 0.6f, 0.6f, 1)};
  const ImageRgba8 reference = zbuffer_image(scene);
  EXPECT_EQ(reference.at(8, 12), color_of(0));
  const std::vector<int> simple = depth_sort_far_to_near(scene, DepthSortKey::kFarthestVertex);
  EXPECT_EQ(simple, (std::vector<int>{0, 1}));
  EXPECT_NE(painter_image(scene, simple), reference);
  const NewellSortResult newell = depth_sort_newell(scene, kViewport);
  EXPECT_EQ(newell.order, (std::vector<int>{1, 0}));
  EXPECT_EQ(newell.moves, 1);
  EXPECT_TRUE(newell.conflicts.empty());
  EXPECT_EQ(painter_image(scene, newell.order), reference);
  // The trace shows the move, then both draws, with the same outcome.
  const NewellSortResult traced = trace_depth_sort_newell(scene, kViewport);
  EXPECT_EQ(traced.order, newell.order);
  ASSERT_EQ(traced.steps.size(), 4u);
  EXPECT_EQ(traced.steps[0].action, NewellAction::kMovedQ);
  EXPECT_EQ(traced.steps[0].p, 0);
  EXPECT_EQ(traced.steps[0].q, 1);
  EXPECT_EQ(traced.steps[1].action, NewellAction::kPassed);  // 1 before 0 is fine
  EXPECT_EQ(traced.steps[1].test, NewellTest::kPBehindQPlane);
  EXPECT_EQ(traced.steps[2].action, NewellAction::kDrawn);
  EXPECT_EQ(traced.steps[2].p, 1);
  EXPECT_EQ(traced.steps[3].action, NewellAction::kDrawn);
  EXPECT_EQ(traced.steps[3].p, 0);
  EXPECT_TRUE(newell.steps.empty());
}

// Three strips along the sides of a triangle, each near (z 0.2) at its tail
// and far (z 0.8) at its head, the tail of one lying over the head of the
// next: 0 covers 1 at corner 1, 1 covers 2 at corner 2, 2 covers 0 at corner 0.
std::vector<DepthPolygon> pinwheel(std::vector<Vec2>& corners) {
  corners.clear();
  for (int i = 0; i < 3; ++i) {
    const float angle = std::numbers::pi_v<float> / 2 + 2 * std::numbers::pi_v<float> * i / 3;
    corners.push_back({24.0f + 16.0f * std::cos(angle), 20.0f + 16.0f * std::sin(angle)});
  }
  std::vector<DepthPolygon> strips;
  for (int i = 0; i < 3; ++i) {
    const Vec2 head = corners[static_cast<size_t>(i)];
    const Vec2 tail = corners[static_cast<size_t>((i + 1) % 3)];
    const Vec2 along = normalize(tail - head);
    const Vec2 across{-along.y * 2.5f, along.x * 2.5f};
    const Vec2 h = head - along * 3.0f, t = tail + along * 3.0f;
    const Vec2 outline[] = {h - across, t - across, t + across, h + across};
    const float depth[] = {0.8f, 0.2f, 0.2f, 0.8f};
    DepthPolygon strip{{}, color_of(i)};
    for (int k = 0; k < 4; ++k) strip.vertices.push_back({outline[k].x, outline[k].y, depth[k]});
    strips.push_back(strip);
  }
  return strips;
}

TEST(Painter, CyclicOverlapDefeatsEveryOrder) {
  std::vector<Vec2> corners;
  const std::vector<DepthPolygon> scene = pinwheel(corners);
  const ImageRgba8 reference = zbuffer_image(scene);
  // At corner i + 1 strip i is in front.
  for (int i = 0; i < 3; ++i) {
    const Vec2 corner = corners[static_cast<size_t>((i + 1) % 3)];
    EXPECT_EQ(reference.at(static_cast<int>(corner.x), static_cast<int>(corner.y)), color_of(i))
        << "corner " << (i + 1) % 3;
  }
  // No order of the three is right.
  std::vector<int> order{0, 1, 2};
  do {
    EXPECT_NE(painter_image(scene, order), reference);
  } while (std::next_permutation(order.begin(), order.end()));
  const NewellSortResult newell = depth_sort_newell(scene, kViewport);
  EXPECT_NE(painter_image(scene, newell.order), reference);
  EXPECT_FALSE(newell.conflicts.empty());  // reported, not silently wrong
  EXPECT_EQ(newell.order.size(), 3u);
}

TEST(Painter, NewellDetectsCycleOfPairwiseSeparableTriangles) {
  // Found by random search: every pair is ordered by one of its own planes
  // (no straddle), yet the three obscure each other in a cycle.
  const std::vector<DepthPolygon> scene{
      {{{17, 25, 0.45f}, {35, 35, 0.7f}, {9, 15, 0.15f}}, color_of(0)},
      {{{32, 34, 0.25f}, {32, 18, 0.75f}, {17, 5, 0.7f}}, color_of(1)},
      {{{22, 4, 0.3f}, {9, 22, 0.4f}, {9, 4, 0.4f}}, color_of(2)},
  };
  const NewellSortResult newell = depth_sort_newell(scene, kViewport);
  ASSERT_EQ(newell.conflicts.size(), 1u);
  EXPECT_EQ(newell.conflicts[0].problem, OrderingProblem::kCycle);
  std::vector<int> involved = newell.conflicts[0].polygons;
  std::sort(involved.begin(), involved.end());
  EXPECT_EQ(involved, (std::vector<int>{0, 1, 2}));
  const ImageRgba8 reference = zbuffer_image(scene);
  std::vector<int> order{0, 1, 2};
  do {
    EXPECT_NE(painter_image(scene, order), reference);
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(Painter, InterpenetratingTrianglesDefeatPainter) {
  // A flat triangle at z = 0.5 pierced by one tilted from 0.2 (left) to 0.8.
  const std::vector<DepthPolygon> scene{
      {{{4, 4, 0.5f}, {44, 4, 0.5f}, {24, 36, 0.5f}}, color_of(0)},
      {{{2, 6, 0.2f}, {46, 6, 0.8f}, {24, 34, 0.5f}}, color_of(1)},
  };
  const ImageRgba8 reference = zbuffer_image(scene);
  EXPECT_EQ(reference.at(10, 8), color_of(1));  // left: the tilted one is nearer
  EXPECT_EQ(reference.at(38, 8), color_of(0));  // right: the flat one is nearer
  for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}})
    EXPECT_NE(painter_image(scene, order), reference);
  const NewellSortResult newell = depth_sort_newell(scene, kViewport);
  ASSERT_EQ(newell.conflicts.size(), 1u);
  EXPECT_EQ(newell.conflicts[0].problem, OrderingProblem::kStraddle);
  EXPECT_NE(painter_image(scene, newell.order), reference);
}

TEST(Painter, PlaneEquation) {
  const std::vector<Vec3> tilted{{0, 0, 0.1f}, {10, 0, 0.6f}, {10, 10, 0.6f}, {0, 10, 0.1f}};
  const std::optional<Plane> plane = polygon_plane(tilted);
  ASSERT_TRUE(plane.has_value());
  EXPECT_GT(plane->c, 0);  // normal towards larger z
  EXPECT_NEAR(*plane_depth_at(*plane, 5, 3), 0.35, 1e-6);
  EXPECT_NEAR(*plane_depth_at(*plane, 20, 3), 1.1, 1e-6);  // extrapolates
  EXPECT_GT(plane->signed_distance({5, 5, 0.9f}), 0);      // behind
  EXPECT_LT(plane->signed_distance({5, 5, 0.0f}), 0);      // in front
  // Reversed winding gives the same oriented plane.
  std::vector<Vec3> reversed(tilted.rbegin(), tilted.rend());
  EXPECT_NEAR(polygon_plane(reversed)->c, plane->c, 1e-12);
  // Edge-on, degenerate and non-finite polygons.
  const std::vector<Vec3> edge_on{{0, 0, 0}, {10, 0, 0}, {10, 0, 1}, {0, 0, 1}};
  ASSERT_TRUE(polygon_plane(edge_on).has_value());
  EXPECT_FALSE(plane_depth_at(*polygon_plane(edge_on), 1, 1).has_value());
  const std::vector<Vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  EXPECT_FALSE(polygon_plane(line).has_value());
  const std::vector<Vec3> bad{
      {0, 0, 0}, {1, 0, std::numeric_limits<float>::quiet_NaN()}, {0, 1, 0}};
  EXPECT_FALSE(polygon_plane(bad).has_value());
}

TEST(Painter, RobustToDegenerateAndNonFinitePolygons) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<DepthPolygon> scene{
      {{}, color_of(0)},
      {{{1, 1, 0.5f}}, color_of(1)},
      {{{0, 0, nan}, {40, 0, 0.5f}, {20, 30, 0.5f}}, color_of(2)},
      {{{0, 0, 0.5f}, {inf, 0, 0.5f}, {20, 30, 0.5f}}, color_of(3)},
      {{{-1e30f, -1e30f, 0.9f}, {1e30f, -1e30f, 0.9f}, {0, 1e30f, 0.9f}}, color_of(4)},
      {{{5, 5, 0.3f}, {20, 5, 0.3f}, {12, 18, 0.3f}}, color_of(5)},
  };
  const ImageRgba8 reference = zbuffer_image(scene);
  EXPECT_EQ(reference.at(0, 0), color_of(4));   // the huge one covers everything
  EXPECT_EQ(reference.at(12, 8), color_of(5));  // the small near one wins
  const NewellSortResult newell = depth_sort_newell(scene, kViewport);
  EXPECT_EQ(newell.order.size(), scene.size());
  EXPECT_EQ(painter_image(scene, newell.order), reference);
  EXPECT_EQ(painter_image(scene, depth_sort_far_to_near(scene, DepthSortKey::kCentroid)),
            reference);
  // Out-of-range indices in an order are ignored.
  const std::vector<int> odd_order{-1, 99, 4, 5};
  EXPECT_EQ(painter_image(scene, odd_order), reference);
}

}  // namespace
}  // namespace candela::raster
