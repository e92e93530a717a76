#include "raster/cull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

TEST(Cull, SignedAreaOfKnownPolygons) {
  const std::vector<Vec2> ccw_square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(polygon_signed_area(std::span<const Vec2>(ccw_square)), 4.0);
  std::vector<Vec2> cw_square(ccw_square.rbegin(), ccw_square.rend());
  EXPECT_EQ(polygon_signed_area(std::span<const Vec2>(cw_square)), -4.0);
  // Concave "L" (area 3), and translation invariance far from the origin.
  const std::vector<Vec2> ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(polygon_signed_area(std::span<const Vec2>(ell)), 3.0);
  std::vector<Vec3> far_ell;
  for (Vec2 v : ell) far_ell.push_back({v.x + 4096.0f, v.y - 8192.0f, 0.3f});
  EXPECT_EQ(polygon_signed_area(std::span<const Vec3>(far_ell)), 3.0);
  // Degenerate inputs have zero area.
  EXPECT_EQ(polygon_signed_area(std::span<const Vec2>()), 0.0);
  const std::vector<Vec2> line{{0, 0}, {3, 3}, {6, 6}};
  EXPECT_EQ(polygon_signed_area(std::span<const Vec2>(line)), 0.0);
}

TEST(Cull, SignedAreaMatchesShoelaceOnRandomStars) {
  // Star-shaped polygons around the origin: the area is the sum of the fan
  // triangles' areas, each positive when the angles increase (CCW).
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> radius(0.5f, 10.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 12;
    std::vector<Vec2> star;
    for (int i = 0; i < n; ++i) {
      const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
      const float r = radius(rng);
      star.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
    double fan = 0;
    for (int i = 0; i < n; ++i) {
      const Vec2 p = star[i], q = star[(i + 1) % n];
      fan += 0.5 * (static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y);
    }
    const double area = polygon_signed_area(std::span<const Vec2>(star));
    EXPECT_GT(area, 0);
    EXPECT_NEAR(area, fan, 1e-9 * std::abs(fan));
    std::reverse(star.begin(), star.end());
    EXPECT_NEAR(polygon_signed_area(std::span<const Vec2>(star)), -area, 1e-9 * std::abs(fan));
  }
}

TEST(Cull, DecisionTable) {
  const std::vector<Vec2> ccw{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Vec2> cw{{0, 0}, {0, 1}, {1, 0}};
  struct Case {
    FrontFace front;
    CullFace mode;
    bool cull_ccw, cull_cw;
  };
  const Case cases[] = {
      {FrontFace::kCounterClockwise, CullFace::kBack, false, true},
      {FrontFace::kCounterClockwise, CullFace::kFront, true, false},
      {FrontFace::kCounterClockwise, CullFace::kFrontAndBack, true, true},
      {FrontFace::kClockwise, CullFace::kBack, true, false},
      {FrontFace::kClockwise, CullFace::kFront, false, true},
      {FrontFace::kClockwise, CullFace::kFrontAndBack, true, true},
  };
  for (const Case& c : cases) {
    const CullState state{true, c.mode, c.front};
    EXPECT_EQ(should_cull(std::span<const Vec2>(ccw), state), c.cull_ccw);
    EXPECT_EQ(should_cull(std::span<const Vec2>(cw), state), c.cull_cw);
    // Disabled culling never culls.
    EXPECT_FALSE(should_cull(std::span<const Vec2>(ccw), CullState{false, c.mode, c.front}));
    EXPECT_FALSE(should_cull(std::span<const Vec2>(cw), CullState{false, c.mode, c.front}));
  }
  EXPECT_TRUE(is_front_facing(1.0, FrontFace::kCounterClockwise));
  EXPECT_FALSE(is_front_facing(1.0, FrontFace::kClockwise));
  EXPECT_TRUE(is_front_facing(-1.0, FrontFace::kClockwise));
}

TEST(Cull, GlEnumValues) {
  EXPECT_EQ(static_cast<uint32_t>(FrontFace::kClockwise), 0x0900u);
  EXPECT_EQ(static_cast<uint32_t>(FrontFace::kCounterClockwise), 0x0901u);
  EXPECT_EQ(static_cast<uint32_t>(CullFace::kFront), 0x0404u);
  EXPECT_EQ(static_cast<uint32_t>(CullFace::kBack), 0x0405u);
  EXPECT_EQ(static_cast<uint32_t>(CullFace::kFrontAndBack), 0x0408u);
  const CullState initial;
  EXPECT_FALSE(initial.enabled);
  EXPECT_EQ(initial.mode, CullFace::kBack);
  EXPECT_EQ(initial.front_face, FrontFace::kCounterClockwise);
}

TEST(Cull, ZeroAreaAndNonFiniteAreBackFacing) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::vector<Vec2>> degenerate{{},
                                                  {{1, 1}},
                                                  {{0, 0}, {1, 1}, {2, 2}},
                                                  {{0, 0}, {nan, 1}, {1, 0}},
                                                  {{0, 0}, {inf, 1}, {1, 0}}};
  for (const std::vector<Vec2>& polygon : degenerate) {
    for (FrontFace front : {FrontFace::kCounterClockwise, FrontFace::kClockwise}) {
      EXPECT_TRUE(should_cull(std::span<const Vec2>(polygon), {true, CullFace::kBack, front}));
      EXPECT_FALSE(should_cull(std::span<const Vec2>(polygon), {true, CullFace::kFront, front}));
    }
  }
  // Huge but finite coordinates keep their sign.
  const std::vector<Vec2> huge{{-1e30f, -1e30f}, {1e30f, -1e30f}, {0, 1e30f}};
  EXPECT_GT(polygon_signed_area(std::span<const Vec2>(huge)), 0);
}

}  // namespace
}  // namespace candela::raster
