// pipeline/primitive_capture: the primitives selection and feedback see,
// checked against hand-computed window coordinates, and the properties the
// clipped fans must have (every vertex inside the window, the clipped
// polygon's area kept).
#include "pipeline/primitive_capture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace candela::pipeline {
namespace {

constexpr int kWidth = 64, kHeight = 48;

struct Recorded {
  enum Kind { kPoint, kLine, kTriangle } kind;
  std::vector<CapturedVertex> vertices;
  bool reset = false;
};

class RecordingSink final : public PrimitiveSink {
 public:
  void point(const CapturedVertex& v) override { primitives.push_back({Recorded::kPoint, {v}}); }
  void line(const CapturedVertex& a, const CapturedVertex& b, bool reset) override {
    primitives.push_back({Recorded::kLine, {a, b}, reset});
  }
  void triangle(const CapturedVertex& a, const CapturedVertex& b,
                const CapturedVertex& c) override {
    primitives.push_back({Recorded::kTriangle, {a, b, c}});
  }
  std::vector<Recorded> primitives;
};

DrawState window_state() {
  DrawState state;
  state.viewport = {0, 0, kWidth, kHeight, 0.0, 1.0};
  return state;
}

std::vector<VertexInput> vertices_at(std::initializer_list<Vec2> positions) {
  std::vector<VertexInput> out;
  for (Vec2 p : positions) {
    VertexInput v;
    v.position = {p.x, p.y, 0, 1};
    out.push_back(v);
  }
  return out;
}

std::vector<Recorded> capture(const DrawState& state, Primitive primitive,
                              const std::vector<VertexInput>& vertices) {
  RecordingSink sink;
  capture_primitives(state, primitive, vertices, kHeight, sink);
  return sink.primitives;
}

void expect_window(const CapturedVertex& v, float x, float y) {
  EXPECT_FLOAT_EQ(v.window.x, x);
  EXPECT_FLOAT_EQ(v.window.y, y);
}

TEST(PrimitiveCapture, QuadsSplitAlongOneThree) {
  const auto out =
      capture(window_state(), Primitive::kQuads,
              vertices_at({{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}}));
  ASSERT_EQ(out.size(), 2u);
  // (0, 1, 3), (1, 2, 3)
  expect_window(out[0].vertices[0], 16, 12);
  expect_window(out[0].vertices[1], 48, 12);
  expect_window(out[0].vertices[2], 16, 36);
  expect_window(out[1].vertices[0], 48, 12);
  expect_window(out[1].vertices[1], 48, 36);
  expect_window(out[1].vertices[2], 16, 36);
}

TEST(PrimitiveCapture, PolygonFanHasItsFirstVertexLast) {
  const auto out =
      capture(window_state(), Primitive::kPolygon,
              vertices_at({{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}}));
  ASSERT_EQ(out.size(), 2u);
  expect_window(out[0].vertices[0], 48, 12);
  expect_window(out[0].vertices[1], 48, 36);
  expect_window(out[0].vertices[2], 16, 12);
  expect_window(out[1].vertices[2], 16, 12);
}

double fan_area(const std::vector<Recorded>& triangles) {
  double area = 0;
  for (const Recorded& t : triangles) {
    const Vec4 a = t.vertices[0].window, b = t.vertices[1].window, c = t.vertices[2].window;
    area += 0.5 *
            ((double{b.x} - a.x) * (double{c.y} - a.y) - (double{c.x} - a.x) * (double{b.y} - a.y));
  }
  return area;
}

// A quad twice the window's size in each direction, clipped by all four
// side planes: a fan covering the window exactly, every vertex on it.
TEST(PrimitiveCapture, ClippedPolygonIsAFanOverTheVisiblePart) {
  const auto out =
      capture(window_state(), Primitive::kQuads, vertices_at({{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}));
  ASSERT_FALSE(out.empty());
  for (const Recorded& t : out) {
    ASSERT_EQ(t.kind, Recorded::kTriangle);
    for (const CapturedVertex& v : t.vertices) {
      EXPECT_GE(v.window.x, 0.0f);
      EXPECT_LE(v.window.x, float{kWidth});
      EXPECT_GE(v.window.y, 0.0f);
      EXPECT_LE(v.window.y, float{kHeight});
    }
  }
  EXPECT_NEAR(fan_area(out), double{kWidth} * kHeight, 1e-3);
}

TEST(PrimitiveCapture, CulledTrianglesVanishAndFacingPicksPolygonMode) {
  DrawState state = window_state();
  state.cull.enabled = true;  // GL_BACK, GL_CCW by default
  const auto clockwise = vertices_at({{-0.5f, -0.5f}, {0.0f, 0.5f}, {0.5f, -0.5f}});
  EXPECT_TRUE(capture(state, Primitive::kTriangles, clockwise).empty());
  state.cull.enabled = false;
  state.polygon_mode_back = PolygonMode::kPoint;
  const auto points = capture(state, Primitive::kTriangles, clockwise);
  ASSERT_EQ(points.size(), 3u);
  for (const Recorded& p : points) EXPECT_EQ(p.kind, Recorded::kPoint);
}

// Outlines: edges 2→0, 0→1, 1→2 of each triangle with its edge flag; the
// stipple restarts at the first edge of the primitive only.
TEST(PrimitiveCapture, OutlinesFollowEdgeFlags) {
  DrawState state = window_state();
  state.polygon_mode_front = PolygonMode::kLine;
  auto triangle = vertices_at({{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}});
  triangle[1].edge_flag = false;  // no edge 1 → 2
  const auto out = capture(state, Primitive::kTriangles, triangle);
  ASSERT_EQ(out.size(), 2u);
  expect_window(out[0].vertices[0], 32, 36);  // 2 → 0
  expect_window(out[0].vertices[1], 16, 12);
  EXPECT_TRUE(out[0].reset);
  expect_window(out[1].vertices[0], 16, 12);  // 0 → 1
  expect_window(out[1].vertices[1], 48, 12);
  EXPECT_FALSE(out[1].reset);
}

// §3.4.2: the stipple restarts at glBegin and before every GL_LINES segment.
TEST(PrimitiveCapture, LinesCarryTheStippleRestarts) {
  const auto positions = vertices_at({{-0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}, {0.5f, -0.5f}});
  const auto lines = capture(window_state(), Primitive::kLines, positions);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0].reset);
  EXPECT_TRUE(lines[1].reset);
  const auto strip = capture(window_state(), Primitive::kLineStrip, positions);
  ASSERT_EQ(strip.size(), 3u);
  EXPECT_TRUE(strip[0].reset);
  EXPECT_FALSE(strip[1].reset);
  EXPECT_FALSE(strip[2].reset);
  const auto loop = capture(window_state(), Primitive::kLineLoop, positions);
  ASSERT_EQ(loop.size(), 4u);
  EXPECT_TRUE(loop[0].reset);
  EXPECT_FALSE(loop[3].reset);
  expect_window(loop[3].vertices[0], 48, 12);  // the closing segment, last → first
  expect_window(loop[3].vertices[1], 16, 12);
}

TEST(PrimitiveCapture, WindowDepthAndClipW) {
  DrawState state = window_state();
  state.viewport.depth_near = 0.25;
  state.viewport.depth_far = 0.75;
  std::vector<VertexInput> point(1);
  point[0].position = {0.2f, 0.3f, 0.4f, 2.0f};
  const auto out = capture(state, Primitive::kPoints, point);
  ASSERT_EQ(out.size(), 1u);
  expect_window(out[0].vertices[0], 32 + 0.1f * 32, 24 + 0.15f * 24);
  EXPECT_FLOAT_EQ(out[0].vertices[0].window.z, 0.5f + 0.2f * 0.25f);
  EXPECT_FLOAT_EQ(out[0].vertices[0].window.w, 2.0f);
  point[0].position = {1.5f, 0, 0, 1};  // outside: clipped away
  EXPECT_TRUE(capture(state, Primitive::kPoints, point).empty());
}

}  // namespace
}  // namespace candela::pipeline
