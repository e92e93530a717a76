// Tests for the triangle rasterizer (raster/triangle*.hpp): exact coverage
// against an independent integer reference, watertightness of random
// triangulations, order independence, tile / whole-box agreement,
// barycentrics and robustness.
#include "raster/triangle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace candela::raster {
namespace {

using Pixel = std::pair<int, int>;  // (x, y)
using Triangle = std::array<Vec2, 3>;

// ---------------------------------------------------------------------------
// Reference: written from the definitions, sharing nothing with setup but the
// snapping function. Orders the snapped vertices counter-clockwise, then a
// centre is inside when it is strictly left of every directed edge, or on an
// edge that is a left edge (going down, dy < 0) or the horizontal edge below
// the interior (going right, dy == 0, dx > 0) — the top-left rule in the
// y-down memory view, which is what llvmpipe does for GL.
struct Fixed {
  int64_t x, y;
};

std::array<Fixed, 3> snapped(const Triangle& t) {
  std::array<Fixed, 3> p;
  for (int i = 0; i < 3; ++i) p[i] = {*snap_to_fixed(t[i].x), *snap_to_fixed(t[i].y)};
  return p;
}

int64_t cross(Fixed p, Fixed q, Fixed s) {
  return (q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x);
}

bool reference_covers(std::array<Fixed, 3> p, int px, int py) {
  if (cross(p[0], p[1], p[2]) < 0) std::swap(p[1], p[2]);
  const Fixed s{int64_t{px} * 256 + 128, int64_t{py} * 256 + 128};
  for (int i = 0; i < 3; ++i) {
    const Fixed from = p[i], to = p[(i + 1) % 3];
    const int64_t side = cross(from, to, s);
    const int64_t dx = to.x - from.x, dy = to.y - from.y;
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    if (side < 0 || (side == 0 && !top_left)) return false;
  }
  return true;
}

std::vector<Pixel> reference_pixels(const Triangle& t, PixelRect clip) {
  std::vector<Pixel> out;
  const std::array<Fixed, 3> p = snapped(t);
  if (cross(p[0], p[1], p[2]) == 0) return out;
  // Only the pixels within a pixel of the vertices can be inside.
  const auto floor_pixel = [](int64_t f) { return static_cast<int>(f >> 8); };
  clip = intersect(clip, {floor_pixel(std::min({p[0].x, p[1].x, p[2].x})) - 1,
                          floor_pixel(std::min({p[0].y, p[1].y, p[2].y})) - 1,
                          floor_pixel(std::max({p[0].x, p[1].x, p[2].x})) + 2,
                          floor_pixel(std::max({p[0].y, p[1].y, p[2].y})) + 2});
  for (int y = clip.y_begin; y < clip.y_end; ++y)
    for (int x = clip.x_begin; x < clip.x_end; ++x)
      if (reference_covers(p, x, y)) out.push_back({x, y});
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------
// The four ways of running traversal, each returning pixels sorted by (x, y).
enum class Mode { kPixels, kSpans, kBlocks, kTilePixels };

std::vector<Pixel> rasterized(const Triangle& t, PixelRect clip, Mode mode = Mode::kPixels) {
  std::vector<Pixel> out;
  const std::optional<TriangleSetup> setup = setup_triangle(t[0], t[1], t[2], clip);
  if (!setup) return out;
  auto add = [&](int x, int y) { out.push_back({x, y}); };
  switch (mode) {
    case Mode::kPixels:
      rasterize_triangle_pixels(*setup, add);
      break;
    case Mode::kSpans:
      rasterize_triangle_spans(*setup, [&](int y, int x0, int x1) {
        EXPECT_LT(x0, x1);
        EXPECT_EQ(x0 >> kTileSizeLog2, (x1 - 1) >> kTileSizeLog2) << "span crosses a tile";
        for (int x = x0; x < x1; ++x) add(x, y);
      });
      break;
    case Mode::kBlocks:
      rasterize_triangle_blocks(*setup, [&](const CoverageBlock& block) {
        EXPECT_NE(block.mask, 0u);
        for (int bit = 0; bit < 64; ++bit)
          if ((block.mask >> bit) & 1) add(block.x + bit % 8, block.y + bit / 8);
      });
      break;
    case Mode::kTilePixels: {
      // Explicit binning: enumerate tiles, rasterize each one on its own.
      const TileRange range = tiles_overlapped(*setup);
      for (int ty = range.y0; ty < range.y1; ++ty)
        for (int tx = range.x0; tx < range.x1; ++tx)
          rasterize_tile_pixels(*setup, TileCoord{tx, ty}, [&](int x, int y) {
            EXPECT_TRUE(tile_pixels({tx, ty}).contains(x, y));
            add(x, y);
          });
      break;
    }
  }
  for (const Pixel& p : out) EXPECT_TRUE(setup->bounds.contains(p.first, p.second));
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------
// Random triangulations of [x0, x1] × [y0, y1]: two triangles, then random
// points each splitting the triangle that strictly contains it (in snapped
// fixed point, so the snapped triangles tile the rectangle exactly). Points
// are uniform, on pixel centres, on pixel edges or on half-pixel lattices;
// many insertions make slivers and tiny triangles.
std::vector<Triangle> random_triangulation(Vec2 low, Vec2 high, int points, std::mt19937& rng) {
  std::vector<Triangle> tris = {Triangle{low, Vec2{high.x, low.y}, high},
                                Triangle{low, high, Vec2{low.x, high.y}}};
  std::uniform_real_distribution<float> ux(low.x, high.x), uy(low.y, high.y);
  std::uniform_int_distribution<int> kind(0, 3);
  for (int n = 0; n < points; ++n) {
    Vec2 p{ux(rng), uy(rng)};
    switch (kind(rng)) {
      case 1:
        p = {std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f};
        break;  // pixel centre
      case 2:
        p = {std::floor(p.x), std::floor(p.y)};
        break;  // pixel corner
      case 3:
        p = {std::round(p.x * 2) / 2, p.y};
        break;  // on a column line
      default:
        break;
    }
    const Fixed s{*snap_to_fixed(p.x), *snap_to_fixed(p.y)};
    for (size_t i = 0; i < tris.size(); ++i) {
      std::array<Fixed, 3> f = snapped(tris[i]);
      if (cross(f[0], f[1], s) > 0 && cross(f[1], f[2], s) > 0 && cross(f[2], f[0], s) > 0) {
        const Triangle t = tris[i];
        tris[i] = {t[0], t[1], p};
        tris.push_back({t[1], t[2], p});
        tris.push_back({t[2], t[0], p});
        break;
      }
    }
  }
  return tris;
}

// Random rotation and winding of the vertex order.
Triangle shuffled(const Triangle& t, std::mt19937& rng) {
  const int rotation = static_cast<int>(rng() % 3);
  Triangle r{t[rotation], t[(rotation + 1) % 3], t[(rotation + 2) % 3]};
  if (rng() & 1) std::swap(r[1], r[2]);
  return r;
}

// Rasterizes all triangles into a counter image over `clip` and checks each
// pixel of `filled` is covered once and every other pixel never.
void expect_exactly_once(const std::vector<Triangle>& tris, PixelRect clip, PixelRect filled,
                         std::mt19937& rng, Mode mode = Mode::kPixels) {
  const int width = clip.x_end - clip.x_begin, height = clip.y_end - clip.y_begin;
  std::vector<int> count(static_cast<size_t>(width) * height, 0);
  for (const Triangle& t : tris) {
    const std::vector<Pixel> pixels = rasterized(shuffled(t, rng), clip, mode);
    ASSERT_EQ(pixels, reference_pixels(t, clip));
    for (const Pixel& p : pixels)
      ++count[static_cast<size_t>(p.second - clip.y_begin) * width + (p.first - clip.x_begin)];
  }
  int errors = 0;
  for (int y = clip.y_begin; y < clip.y_end; ++y)
    for (int x = clip.x_begin; x < clip.x_end; ++x) {
      const int expected = filled.contains(x, y) ? 1 : 0;
      const int got = count[static_cast<size_t>(y - clip.y_begin) * width + (x - clip.x_begin)];
      if (got != expected && ++errors <= 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") covered " << got << " times";
    }
  EXPECT_EQ(errors, 0);
}

TEST(TriangleWatertight, RandomTriangulationsCoverEachPixelOnce) {
  std::mt19937 rng(1234);
  for (int trial = 0; trial < 6; ++trial) {
    const float w = 70.0f + 40.0f * trial, h = 150.0f - 15.0f * trial;
    const std::vector<Triangle> tris = random_triangulation({0, 0}, {w, h}, 150, rng);
    EXPECT_GT(tris.size(), 250u);  // most insertions succeed, each adds two triangles
    expect_exactly_once(tris, {-8, -8, static_cast<int>(w) + 8, static_cast<int>(h) + 8},
                        {0, 0, static_cast<int>(w), static_cast<int>(h)}, rng,
                        static_cast<Mode>(trial % 4));
  }
}

TEST(TriangleWatertight, TinyTrianglesCoverEachPixelOnce) {
  std::mt19937 rng(99);
  const std::vector<Triangle> tris = random_triangulation({3, 5}, {9, 8}, 400, rng);
  expect_exactly_once(tris, {0, 0, 16, 16}, {3, 5, 9, 8}, rng);
}

TEST(TriangleWatertight, RectangleThroughPixelCentresFollowsTopLeftRule) {
  // Corners on pixel centres: the left column (x = 2.5) and the lower row
  // (y = 4.5, "top" in memory order) are owned, the right column (x = 30.5)
  // and the upper row (y = 20.5) are not.
  std::mt19937 rng(7);
  const std::vector<Triangle> tris = random_triangulation({2.5f, 4.5f}, {30.5f, 20.5f}, 80, rng);
  expect_exactly_once(tris, {0, 0, 40, 30}, {2, 4, 30, 20}, rng);
}

TEST(TriangleWatertight, FanAroundAVertexCoversEachPixelOnce) {
  // Centre on a pixel centre, boundary points all around the rectangle
  // [0, 96] × [0, 80] (corners included), some on pixel centres' lines.
  std::mt19937 rng(5);
  for (const Vec2 centre : {Vec2{40.5f, 33.5f}, Vec2{48.0f, 40.0f}, Vec2{10.25f, 70.75f}}) {
    std::vector<Vec2> ring;
    for (float x = 0; x < 96; x += 7.5f) ring.push_back({x, 0});
    for (float y = 0; y < 80; y += 5.5f) ring.push_back({96, y});
    for (float x = 96; x > 0; x -= 9.25f) ring.push_back({x, 80});
    for (float y = 80; y > 0; y -= 3.5f) ring.push_back({0, y});
    std::vector<Triangle> tris;
    for (size_t i = 0; i < ring.size(); ++i)
      tris.push_back({centre, ring[i], ring[(i + 1) % ring.size()]});
    expect_exactly_once(tris, {-4, -4, 100, 84}, {0, 0, 96, 80}, rng);
  }
}

TEST(TriangleWatertight, HugeTrianglesClippedToTheRectangle) {
  // A guard-band-sized square in two triangles and a fan, clipped to a small
  // rectangle that crosses tile boundaries at negative coordinates.
  std::mt19937 rng(11);
  const float big = kGuardBandPixels;
  const std::vector<Triangle> square = {
      Triangle{Vec2{-big, -big}, Vec2{big, -big}, Vec2{big, big}},
      Triangle{Vec2{-big, -big}, Vec2{big, big}, Vec2{-big, big}}};
  const PixelRect clip{-70, -40, 130, 90};
  expect_exactly_once(square, clip, clip, rng);
  const std::vector<Triangle> fan = {Triangle{Vec2{3.5f, 7.5f}, Vec2{-big, -big}, Vec2{big, -big}},
                                     Triangle{Vec2{3.5f, 7.5f}, Vec2{big, -big}, Vec2{big, big}},
                                     Triangle{Vec2{3.5f, 7.5f}, Vec2{big, big}, Vec2{-big, big}},
                                     Triangle{Vec2{3.5f, 7.5f}, Vec2{-big, big}, Vec2{-big, -big}}};
  expect_exactly_once(fan, clip, clip, rng, Mode::kBlocks);
}

// ---------------------------------------------------------------------------
// Exactness against the reference, order independence, traversal agreement.

Triangle random_triangle(std::mt19937& rng, float extent) {
  std::uniform_real_distribution<float> u(-extent * 0.1f, extent * 1.1f);
  std::uniform_int_distribution<int> kind(0, 2);
  Triangle t;
  for (Vec2& v : t) {
    v = {u(rng), u(rng)};
    if (kind(rng) == 1) v = {std::floor(v.x) + 0.5f, std::floor(v.y) + 0.5f};
    if (kind(rng) == 2) v = {std::round(v.x), v.y};
  }
  return t;
}

TEST(TriangleCoverage, MatchesIntegerReferenceInEveryMode) {
  std::mt19937 rng(42);
  const PixelRect clip{0, 0, 150, 140};
  for (int n = 0; n < 300; ++n) {
    const Triangle t = random_triangle(rng, n % 3 == 0 ? 12.0f : 150.0f);
    const std::vector<Pixel> expected = reference_pixels(t, clip);
    for (Mode mode : {Mode::kPixels, Mode::kSpans, Mode::kBlocks, Mode::kTilePixels})
      ASSERT_EQ(rasterized(t, clip, mode), expected) << "triangle " << n << " mode " << int(mode);
    // Untiled: every pixel of the whole box tested with the setup's edges.
    if (const auto setup = setup_triangle(t[0], t[1], t[2], clip)) {
      std::vector<Pixel> untiled;
      for (int x = setup->bounds.x_begin; x < setup->bounds.x_end; ++x)
        for (int y = setup->bounds.y_begin; y < setup->bounds.y_end; ++y)
          if (setup->covers_pixel(x, y)) untiled.push_back({x, y});
      ASSERT_EQ(untiled, expected) << "triangle " << n;
    }
  }
}

TEST(TriangleCoverage, IndependentOfVertexOrderAndWinding) {
  std::mt19937 rng(3);
  const PixelRect clip{-20, -20, 120, 120};
  for (int n = 0; n < 150; ++n) {
    const Triangle t = random_triangle(rng, 100.0f);
    const std::vector<Pixel> expected = rasterized(t, clip);
    const std::array<std::array<int, 3>, 6> orders = {
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    for (const auto& o : orders) {
      const Triangle permuted{t[o[0]], t[o[1]], t[o[2]]};
      ASSERT_EQ(rasterized(permuted, clip), expected) << "triangle " << n;
    }
  }
}

TEST(TriangleCoverage, EdgesThroughPixelCentresMatchLlvmpipe) {
  // Two right triangles sharing a diagonal, all edges through rows and
  // columns of pixel centres. Expected pixels read back from Mesa 22.3
  // OSMesa with GALLIUM_DRIVER=llvmpipe (glOrtho(0, 12, 0, 12), same
  // vertices, glReadPixels): A owns its left leg x = 2.5 and its lower leg
  // y = 2.5; B owns the shared diagonal but neither its upper leg y = 6.5
  // nor its right leg x = 6.5.
  const PixelRect clip{0, 0, 12, 12};
  const std::vector<Pixel> a =
      rasterized({Vec2{2.5f, 2.5f}, Vec2{6.5f, 2.5f}, Vec2{2.5f, 6.5f}}, clip);
  const std::vector<Pixel> expected_a = {{2, 2}, {2, 3}, {2, 4}, {2, 5}, {3, 2},
                                         {3, 3}, {3, 4}, {4, 2}, {4, 3}, {5, 2}};
  EXPECT_EQ(a, expected_a);
  const std::vector<Pixel> b =
      rasterized({Vec2{6.5f, 6.5f}, Vec2{2.5f, 6.5f}, Vec2{6.5f, 2.5f}}, clip);
  const std::vector<Pixel> expected_b = {{3, 5}, {4, 4}, {4, 5}, {5, 3}, {5, 4}, {5, 5}};
  EXPECT_EQ(b, expected_b);
}

TEST(TriangleSetup, ReportsOrientationAndArea) {
  const PixelRect clip{0, 0, 64, 64};
  const auto ccw = setup_triangle({1, 1}, {11, 1}, {1, 21}, clip);
  const auto cw = setup_triangle({1, 1}, {1, 21}, {11, 1}, clip);
  ASSERT_TRUE(ccw && cw);
  EXPECT_TRUE(ccw->counter_clockwise());
  EXPECT_FALSE(cw->counter_clockwise());
  EXPECT_DOUBLE_EQ(ccw->signed_area_pixels(), 100.0);
  EXPECT_DOUBLE_EQ(cw->signed_area_pixels(), -100.0);
  EXPECT_EQ(ccw->bounds, (PixelRect{1, 1, 11, 21}));
}

TEST(TriangleTiles, EnumeratesTilesOfTheClippedBox) {
  const auto setup = setup_triangle({-100, 10}, {200.5f, 10}, {70, 150}, {0, 0, 1024, 1024});
  ASSERT_TRUE(setup);
  const TileRange range = tiles_overlapped(*setup);
  EXPECT_EQ(range.x0, 0);
  EXPECT_EQ(range.x1, 4);  // pixels 0..200 → tiles 0..3
  EXPECT_EQ(range.y0, 0);
  EXPECT_EQ(range.y1, 3);  // rows 10..149 → tiles 0..2
  int visited = 0;
  for_each_tile(*setup, [&](TileCoord) { ++visited; });
  EXPECT_EQ(visited, range.count());
  // A tile outside the box reports nothing.
  int outside = 0;
  rasterize_tile_pixels(*setup, TileCoord{7, 7}, [&](int, int) { ++outside; });
  rasterize_tile_pixels(*setup, TileCoord{-1, 0}, [&](int, int) { ++outside; });
  EXPECT_EQ(outside, 0);
}

// ---------------------------------------------------------------------------
// Barycentrics.

TEST(TriangleBarycentrics, SumToOneAndReproducePositions) {
  std::mt19937 rng(21);
  const PixelRect clip{-50, -50, 300, 300};
  for (int n = 0; n < 100; ++n) {
    const Triangle t = random_triangle(rng, 250.0f);
    const auto setup = setup_triangle(t[0], t[1], t[2], clip);
    if (!setup) continue;
    // The snapped vertices, which the barycentrics refer to.
    std::array<Vec2, 3> v;
    for (int i = 0; i < 3; ++i)
      v[i] = {setup->vertices[i].x / 256.0f, setup->vertices[i].y / 256.0f};
    rasterize_triangle_pixels(*setup, [&](int x, int y) {
      const Vec3 l = screen_barycentrics(*setup, x, y);
      ASSERT_NEAR(l.x + l.y + l.z, 1.0f, 1e-6f);
      ASSERT_GE(std::min({l.x, l.y, l.z}), -1e-6f);
      ASSERT_NEAR(interpolate(l, {v[0].x, v[1].x, v[2].x}), x + 0.5f, 2e-3f);
      ASSERT_NEAR(interpolate(l, {v[0].y, v[1].y, v[2].y}), y + 0.5f, 2e-3f);
    });
  }
}

TEST(TriangleBarycentrics, AreExactAtVerticesOnPixelCentres) {
  const auto setup = setup_triangle({2.5f, 3.5f}, {40.5f, 9.5f}, {11.5f, 30.5f}, {0, 0, 64, 64});
  ASSERT_TRUE(setup);
  EXPECT_EQ(screen_barycentrics(*setup, 2, 3), Vec3(1, 0, 0));
  EXPECT_EQ(screen_barycentrics(*setup, 40, 9), Vec3(0, 1, 0));
  EXPECT_EQ(screen_barycentrics(*setup, 11, 30), Vec3(0, 0, 1));
}

TEST(TriangleBarycentrics, SteppingAlongSpansMatchesDirectEvaluation) {
  std::mt19937 rng(17);
  const PixelRect clip{0, 0, 256, 256};
  for (int n = 0; n < 30; ++n) {
    const Triangle t = random_triangle(rng, 230.0f);
    const auto setup = setup_triangle(t[0], t[1], t[2], clip);
    if (!setup || setup->twice_area() < 256 * 256 * 200) continue;  // >= 100 px²
    rasterize_triangle_spans(*setup, [&](int y, int x0, int x1) {
      const BarycentricRow row = screen_barycentrics_along_row(*setup, x0, y);
      Vec3 l = row.at;
      for (int x = x0; x < x1; ++x) {
        const Vec3 direct = screen_barycentrics(*setup, x, y);
        ASSERT_NEAR(l.x, direct.x, 2e-5f);
        ASSERT_NEAR(l.y, direct.y, 2e-5f);
        ASSERT_NEAR(l.z, direct.z, 2e-5f);
        l = l + row.per_pixel_x;
      }
    });
  }
}

TEST(TriangleBarycentrics, DepthIsLinearInScreenSpace) {
  const auto setup = setup_triangle({3, 2}, {120, 17}, {40, 99}, {0, 0, 128, 128});
  ASSERT_TRUE(setup);
  auto plane = [](float x, float y) { return 0.25f + 0.003f * x - 0.002f * y; };
  const Vec3 z{plane(3, 2), plane(120, 17), plane(40, 99)};
  int pixels = 0;
  rasterize_triangle_pixels(*setup, [&](int x, int y) {
    ++pixels;
    EXPECT_NEAR(interpolate_depth(screen_barycentrics(*setup, x, y), z), plane(x + 0.5f, y + 0.5f),
                1e-6f);
  });
  EXPECT_GT(pixels, 4000);
}

// Solves Σ β_i (X_i − s_x W_i) = 0, Σ β_i (Y_i − s_y W_i) = 0, Σ β_i = 1 in
// double: the exact weights of the clip-space point that projects onto s.
Vec3d exact_perspective_weights(const std::array<Vec4d, 3>& clip, double sx, double sy) {
  std::array<Vec3d, 3> col;
  for (int i = 0; i < 3; ++i)
    col[i] = {clip[i].x - sx * clip[i].w, clip[i].y - sy * clip[i].w, 1.0};
  auto det = [](Vec3d a, Vec3d b, Vec3d c) {
    return a.x * (b.y * c.z - b.z * c.y) - b.x * (a.y * c.z - a.z * c.y) +
           c.x * (a.y * b.z - a.z * b.y);
  };
  const Vec3d rhs{0, 0, 1};
  const double d = det(col[0], col[1], col[2]);
  return {det(rhs, col[1], col[2]) / d, det(col[0], rhs, col[2]) / d, det(col[0], col[1], rhs) / d};
}

TEST(TriangleBarycentrics, PerspectiveCorrectRecoversLinearFunctionOfClipPosition) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), depth(0.5, 6.0);
  const double size = 256.0;
  int checked = 0;
  for (int n = 0; n < 40; ++n) {
    std::array<Vec4d, 3> clip;
    Triangle window;
    for (int i = 0; i < 3; ++i) {
      const double w = depth(rng);
      clip[i] = {pos(rng) * w, pos(rng) * w, pos(rng) * w, w};
      // Viewport transform of the projected point (spec §2.11.1).
      window[i] = {static_cast<float>((clip[i].x / w + 1) * size / 2),
                   static_cast<float>((clip[i].y / w + 1) * size / 2)};
    }
    const auto setup = setup_triangle(window[0], window[1], window[2], {0, 0, 256, 256});
    if (!setup || std::abs(setup->signed_area_pixels()) < 500) continue;
    auto f = [](Vec4d p) { return 0.7 * p.w + 0.3 * p.x - 1.2 * p.y + 2.0 * p.z; };  // linear
    const Vec3 values{static_cast<float>(f(clip[0])), static_cast<float>(f(clip[1])),
                      static_cast<float>(f(clip[2]))};
    const Vec3 inverse_w{static_cast<float>(1 / clip[0].w), static_cast<float>(1 / clip[1].w),
                         static_cast<float>(1 / clip[2].w)};
    rasterize_triangle_pixels(*setup, [&](int x, int y) {
      const Vec3 b = perspective_barycentrics(screen_barycentrics(*setup, x, y), inverse_w);
      ASSERT_NEAR(b.x + b.y + b.z, 1.0f, 1e-5f);
      // Window centre back to NDC, then the exact weights of the point seen there.
      const Vec3d beta =
          exact_perspective_weights(clip, (x + 0.5) / (size / 2) - 1, (y + 0.5) / (size / 2) - 1);
      Vec4d point{0, 0, 0, 0};
      for (int i = 0; i < 3; ++i) point = point + clip[i] * beta[i];
      // Tolerance covers the 1/512-pixel snapping of the window vertices.
      ASSERT_NEAR(interpolate(b, values), f(point), 2e-3 * (1 + std::abs(f(point))));
      ++checked;
    });
  }
  EXPECT_GT(checked, 10000);
}

TEST(TriangleBarycentrics, PerspectiveFallsBackWhenWeightsVanish) {
  const Vec3 screen{0.2f, 0.3f, 0.5f};
  EXPECT_EQ(perspective_barycentrics(screen, {0, 0, 0}), screen);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(perspective_barycentrics(screen, {nan, 1, 1}), screen);
  EXPECT_EQ(perspective_barycentrics(screen, {1, 1, 1}), screen);
}

// ---------------------------------------------------------------------------
// Robustness: nothing crashes, hangs or strays outside the rectangle.

TEST(TriangleRobustness, RejectsNonFiniteAndOutOfRangeCoordinates) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const PixelRect clip{0, 0, 64, 64};
  for (float bad : {nan, inf, -inf, 1e30f, -1e30f, kGuardBandPixels + 1.0f,
                    -kGuardBandPixels - 1.0f, std::numeric_limits<float>::max()}) {
    EXPECT_FALSE(setup_triangle({bad, 1}, {10, 1}, {1, 10}, clip)) << bad;
    EXPECT_FALSE(setup_triangle({1, 1}, {10, bad}, {1, 10}, clip)) << bad;
    EXPECT_FALSE(setup_triangle({1, 1}, {10, 1}, {bad, bad}, clip)) << bad;
    EXPECT_FALSE(snap_to_fixed(bad));
  }
  EXPECT_EQ(snap_to_fixed(kGuardBandPixels), kGuardBandLimit * 256);
  EXPECT_EQ(snap_to_fixed(-kGuardBandPixels), -kGuardBandLimit * 256);
  EXPECT_EQ(snap_to_fixed(1.5f / 256), 2);    // half rounds up
  EXPECT_EQ(snap_to_fixed(-1.5f / 256), -1);  // floor(x + 0.5)
  // The guard band itself is accepted.
  EXPECT_TRUE(setup_triangle({-kGuardBandPixels, -kGuardBandPixels},
                             {kGuardBandPixels, -kGuardBandPixels}, {0, kGuardBandPixels}, clip));
}

TEST(TriangleRobustness, RejectsDegenerateAndEmpty) {
  const PixelRect clip{0, 0, 64, 64};
  EXPECT_FALSE(setup_triangle({1, 1}, {1, 1}, {1, 1}, clip));            // a point
  EXPECT_FALSE(setup_triangle({1, 1}, {5, 5}, {9, 9}, clip));            // collinear
  EXPECT_FALSE(setup_triangle({1, 1}, {5, 1.001f}, {9, 1}, clip));       // collinear once snapped
  EXPECT_FALSE(setup_triangle({1, 1}, {20, 1}, {1, 20}, {5, 5, 5, 9}));  // empty rectangle
  EXPECT_FALSE(setup_triangle({1, 1}, {20, 1}, {1, 20}, {30, 30, 64, 64}));  // outside it
  EXPECT_FALSE(
      setup_triangle({1.1f, 1.1f}, {1.4f, 1.1f}, {1.1f, 1.4f}, clip));  // misses all centres
}

TEST(TriangleRobustness, ExtremeRectanglesAndTrianglesStayInside) {
  // An unbounded rectangle is clamped to the guard band; a huge triangle
  // with a small rectangle only visits that rectangle's tiles.
  const PixelRect everything{std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
                             std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  const auto clamped = setup_triangle({-5, -5}, {40000, -5}, {-5, 40000}, everything);
  EXPECT_FALSE(clamped);  // 40000 is beyond the guard band
  const auto big = setup_triangle({-32000, -32000}, {32000, -31000}, {-31000, 32000}, everything);
  ASSERT_TRUE(big);
  EXPECT_GE(big->bounds.x_begin, -kGuardBandLimit);
  EXPECT_LE(big->bounds.x_end, kGuardBandLimit);
  const PixelRect small{32700, -32768, 32768, -32700};  // a corner of the band
  const auto corner = setup_triangle({-32768, -32768}, {32768, -32768}, {32768, 32768}, small);
  ASSERT_TRUE(corner);
  EXPECT_EQ(tiles_overlapped(*corner).count(), 4);
  int covered = 0;
  rasterize_triangle_pixels(*corner, [&](int x, int y) {
    ++covered;
    EXPECT_TRUE(small.contains(x, y));
  });
  EXPECT_EQ(covered, 68 * 68);  // the rectangle lies wholly below the diagonal y = x
}

TEST(TriangleRobustness, TilesFarOutsideReportNothing) {
  const auto setup = setup_triangle({1, 1}, {300, 1}, {1, 300}, {0, 0, 512, 512});
  ASSERT_TRUE(setup);
  int visits = 0;
  for (TileCoord tile : {TileCoord{std::numeric_limits<int>::max(), 0},
                         TileCoord{0, std::numeric_limits<int>::min()}, TileCoord{-40000000, 3}}) {
    rasterize_tile_pixels(*setup, tile, [&](int, int) { ++visits; });
    rasterize_tile_blocks(*setup, tile, [&](const CoverageBlock&) { ++visits; });
  }
  EXPECT_EQ(visits, 0);
}

TEST(TriangleCoverage, NarrowAndWideTrianglesAtTheGuardBandMatchReference) {
  // Extents just inside and outside the int32 narrow path, at the far
  // corners of the guard band where absolute edge values are largest.
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  const float edge = kGuardBandPixels;
  for (const Vec2 corner :
       {Vec2{edge - 70, edge - 70}, Vec2{-edge, -edge}, Vec2{-edge, edge - 70}}) {
    for (int n = 0; n < 12; ++n) {
      const float extent = (n % 2 == 0) ? 64.0f : 64.0f + 3.0f * jitter(rng);
      const Triangle t = {Vec2{corner.x + jitter(rng), corner.y + extent * jitter(rng)},
                          Vec2{corner.x + extent, corner.y + jitter(rng)},
                          Vec2{corner.x + extent * jitter(rng), corner.y + extent}};
      const PixelRect clip{static_cast<int>(corner.x) - 2, static_cast<int>(corner.y) - 2,
                           static_cast<int>(corner.x) + 70, static_cast<int>(corner.y) + 70};
      const std::vector<Pixel> expected =
          reference_pixels(t, intersect(clip, {-32768, -32768, 32768, 32768}));
      EXPECT_GT(expected.size(), 100u);
      for (Mode mode : {Mode::kPixels, Mode::kSpans, Mode::kBlocks, Mode::kTilePixels})
        ASSERT_EQ(rasterized(t, clip, mode), expected) << "corner " << corner.x << " n " << n;
    }
  }
}

TEST(TriangleTiles, TileTestAgreesWithCoverage) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-50.0f, 600.0f);
  const PixelRect clip{0, 0, 512, 512};
  int outside = 0, inside = 0;
  for (int n = 0; n < 60; ++n) {
    const auto setup = setup_triangle({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, clip);
    if (!setup) continue;
    for_each_tile(*setup, [&](TileCoord tile) {
      int64_t covered = 0;
      rasterize_tile_pixels(*setup, tile, [&](int, int) { ++covered; });
      const PixelRect region = intersect(setup->bounds, tile_pixels(tile));
      const int64_t area = int64_t{region.x_end - region.x_begin} * (region.y_end - region.y_begin);
      switch (test_tile(*setup, tile)) {
        case RegionTest::kOutside:
          ++outside;
          EXPECT_EQ(covered, 0);
          break;
        case RegionTest::kInside:
          ++inside;
          EXPECT_EQ(covered, area);
          break;
        case RegionTest::kPartial:
          EXPECT_LE(covered, area);
          break;
      }
    });
  }
  EXPECT_GT(outside, 10);
  EXPECT_GT(inside, 10);
}

}  // namespace
}  // namespace candela::raster
