// Per-draw state through Pipeline::draw: flat shading's provoking vertex,
// culling, depth test, scissor, colour mask, formats, polygon offset and
// stipple.
#include <gtest/gtest.h>

#include <cstring>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

constexpr Vec4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1}, kWhite{1, 1, 1, 1};

// A quad covering the whole 16×16 target as (count) vertices coloured
// black except `hot`, for the provoking-vertex tests.
std::vector<VertexInput> colored(std::vector<Vec2> points, size_t hot) {
  std::vector<VertexInput> v;
  for (size_t i = 0; i < points.size(); ++i)
    v.push_back(vertex(points[i].x, points[i].y, 0, i == hot ? kRed : Vec4{0, 0, 0, 1}));
  return v;
}

// Which vertex colours a flat primitive, found by lighting each in turn
// (the Mesa probe's method): the pixel at (x, y) is red only for that one.
int provoking_vertex(Primitive primitive, const std::vector<Vec2>& points, int x, int y) {
  int found = -1;
  for (size_t hot = 0; hot < points.size(); ++hot) {
    TestTarget target(16, 16);
    DrawState state = window_state(16, 16);
    state.shade_model = ShadeModel::kFlat;
    Pipeline pipeline(1);
    testing::draw(pipeline, state, primitive, colored(points, hot), target);
    if (target.red(x, y) == 255) {
      EXPECT_EQ(found, -1) << "two vertices colour the pixel";
      found = static_cast<int>(hot);
    }
  }
  return found;
}

TEST(FragmentTest, FlatShadingUsesTheSpecProvokingVertex) {
  const std::vector<Vec2> quad{{0, 0}, {16, 0}, {16, 16}, {0, 16}};
  EXPECT_EQ(provoking_vertex(Primitive::kQuads, quad, 12, 3), 3);
  EXPECT_EQ(provoking_vertex(Primitive::kQuads, quad, 3, 12), 3);
  EXPECT_EQ(provoking_vertex(Primitive::kPolygon, quad, 12, 3), 0);
  EXPECT_EQ(provoking_vertex(Primitive::kPolygon, quad, 3, 12), 0);
  EXPECT_EQ(provoking_vertex(Primitive::kTriangleFan, quad, 12, 3), 2);
  EXPECT_EQ(provoking_vertex(Primitive::kTriangleFan, quad, 3, 12), 3);
  const std::vector<Vec2> strip{{0, 0}, {16, 0}, {0, 16}, {16, 16}};
  EXPECT_EQ(provoking_vertex(Primitive::kTriangleStrip, strip, 3, 3), 2);
  EXPECT_EQ(provoking_vertex(Primitive::kTriangleStrip, strip, 12, 12), 3);
  EXPECT_EQ(provoking_vertex(Primitive::kQuadStrip, strip, 3, 3), 3);
  const std::vector<Vec2> triangles{{0, 0}, {16, 0}, {0, 16}, {16, 0}, {16, 16}, {0, 16}};
  EXPECT_EQ(provoking_vertex(Primitive::kTriangles, triangles, 3, 3), 2);
  EXPECT_EQ(provoking_vertex(Primitive::kTriangles, triangles, 12, 12), 5);
  // Lines: the second vertex of each segment; the closing segment of a
  // loop takes vertex 0.
  const std::vector<Vec2> lines{{0.5f, 2.5f}, {15.5f, 2.5f}, {2.5f, 0.5f}, {2.5f, 15.5f}};
  EXPECT_EQ(provoking_vertex(Primitive::kLines, lines, 8, 2), 1);
  EXPECT_EQ(provoking_vertex(Primitive::kLines, lines, 2, 8), 3);
  const std::vector<Vec2> loop{{0.5f, 2.5f}, {15.5f, 2.5f}, {15.5f, 12.5f}};
  EXPECT_EQ(provoking_vertex(Primitive::kLineLoop, loop, 8, 2), 1);
  EXPECT_EQ(provoking_vertex(Primitive::kLineLoop, loop, 15, 8), 2);
}

TEST(FragmentTest, CullingByWindingAndFrontFace) {
  const std::vector<VertexInput> ccw{vertex(1, 1), vertex(15, 1), vertex(1, 15)};
  const std::vector<VertexInput> cw{vertex(1, 1), vertex(1, 15), vertex(15, 1)};
  for (raster::FrontFace front :
       {raster::FrontFace::kCounterClockwise, raster::FrontFace::kClockwise})
    for (raster::CullFace mode :
         {raster::CullFace::kBack, raster::CullFace::kFront, raster::CullFace::kFrontAndBack})
      for (bool enabled : {false, true})
        for (bool counter_clockwise : {true, false}) {
          TestTarget target(16, 16);
          DrawState state = window_state(16, 16);
          state.cull = {enabled, mode, front};
          Pipeline pipeline(1);
          testing::draw(pipeline, state, Primitive::kTriangles, counter_clockwise ? ccw : cw,
                        target);
          const bool front_facing =
              counter_clockwise == (front == raster::FrontFace::kCounterClockwise);
          const bool culled = enabled && (mode == raster::CullFace::kFrontAndBack ||
                                          (mode == raster::CullFace::kFront) == front_facing);
          EXPECT_EQ(target.lit(3, 3), !culled)
              << static_cast<int>(front) << " " << static_cast<int>(mode) << " " << enabled << " "
              << counter_clockwise;
        }
}

TEST(FragmentTest, PolygonModeFollowsFacing) {
  TestTarget target(16, 16);
  DrawState state = window_state(16, 16);
  state.polygon_mode_back = PolygonMode::kLine;
  Pipeline pipeline(1);
  // Clockwise = back: outlined, the interior stays clear.
  testing::draw(pipeline, state, Primitive::kTriangles,
                {vertex(1.5f, 1.5f), vertex(1.5f, 14.5f), vertex(14.5f, 1.5f)}, target);
  EXPECT_TRUE(target.lit(1, 8));
  EXPECT_TRUE(target.lit(8, 1));
  EXPECT_FALSE(target.lit(4, 4));
}

// Depth functions against a stored value, 16 and 24 bits: a fragment at
// window depth 0.5 over a buffer holding 0.25, 0.5 or 0.75.
TEST(FragmentTest, DepthFunctionsOnIntegerBuffers) {
  using raster::DepthFunc;
  struct Case {
    DepthFunc func;
    bool below, equal, above;  // passes when stored is 0.25 / 0.5 / 0.75
  };
  const Case cases[] = {
      {DepthFunc::kNever, false, false, false},      {DepthFunc::kLess, false, false, true},
      {DepthFunc::kEqual, false, true, false},       {DepthFunc::kLessEqual, false, true, true},
      {DepthFunc::kGreater, true, false, false},     {DepthFunc::kNotEqual, true, false, true},
      {DepthFunc::kGreaterEqual, true, true, false}, {DepthFunc::kAlways, true, true, true}};
  for (int bits : {16, 24})
    for (const Case& c : cases) {
      const bool expected[3] = {c.below, c.equal, c.above};
      const double stored[3] = {0.25, 0.5, 0.75};
      for (int k = 0; k < 3; ++k) {
        TestTarget target(16, 16, bits);
        Pipeline pipeline(1);
        ClearRequest clear;
        clear.depth = true;
        clear.depth_value = stored[k];
        clear.rect = target.framebuffer.bounds();
        pipeline.clear(clear, target.framebuffer);
        DrawState state = window_state(16, 16);
        state.depth_test_enabled = true;
        state.depth_func = c.func;
        // z = 0 in object space is window depth 0.5.
        testing::draw(pipeline, state, Primitive::kQuads,
                      {vertex(0, 0), vertex(16, 0), vertex(16, 16), vertex(0, 16)}, target);
        EXPECT_EQ(target.lit(5, 5), expected[k])
            << bits << " bits, func " << static_cast<int>(c.func) << " stored " << stored[k];
        const uint32_t max = (1u << bits) - 1u;
        const uint32_t half = quantize_depth(0.5f, bits);
        EXPECT_EQ(half, (max + 1) / 2);  // rne(0.5 · (2^n − 1)): the even neighbour
        if (expected[k]) {
          EXPECT_EQ(target.depth(5, 5), half);
        }
      }
    }
}

TEST(FragmentTest, DepthMaskOffKeepsTheBuffer) {
  TestTarget target(16, 16, 24);
  DrawState state = window_state(16, 16);
  state.depth_test_enabled = true;
  state.depth_mask = false;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles,
                {vertex(0, 0), vertex(16, 0), vertex(0, 16)}, target);
  EXPECT_TRUE(target.lit(2, 2));
  EXPECT_EQ(target.depth(2, 2), 0xFFFFFFu);
}

// Window depth: the depth range maps z_ndc ∈ [−1, 1] to [n, f] and the
// quantisation is llvmpipe's (rne of z·(2^n − 1) in float).
TEST(FragmentTest, DepthRangeAndQuantisation) {
  for (int bits : {16, 24}) {
    TestTarget target(8, 8, bits);
    DrawState state = window_state(8, 8);
    state.viewport.depth_near = 0.2;
    state.viewport.depth_far = 0.6;
    state.depth_test_enabled = true;
    state.depth_func = raster::DepthFunc::kAlways;
    Pipeline pipeline(1);
    const float z_ndc = 0.3f;  // window z = 0.4 + 0.2 · 0.3 = 0.46
    testing::draw(
        pipeline, state, Primitive::kQuads,
        {vertex(0, 0, z_ndc), vertex(8, 0, z_ndc), vertex(8, 8, z_ndc), vertex(0, 8, z_ndc)},
        target);
    const float window_z = z_ndc * 0.2f + 0.4f;
    EXPECT_EQ(target.depth(3, 3), quantize_depth(window_z, bits)) << bits;
  }
  EXPECT_EQ(quantize_depth(1.0f, 16), 65535u);
  EXPECT_EQ(quantize_depth(2.0f, 24), 16777215u);
  EXPECT_EQ(quantize_depth(-1.0f, 24), 0u);
}

TEST(FragmentTest, ScissorLimitsFragments) {
  TestTarget target(32, 32);
  DrawState state = window_state(32, 32);
  state.scissor_enabled = true;
  state.scissor = {4, 6, 20, 9};
  Pipeline pipeline(2);
  testing::draw(pipeline, state, Primitive::kQuads,
                {vertex(0, 0), vertex(32, 0), vertex(32, 32), vertex(0, 32)}, target);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) EXPECT_EQ(target.lit(x, y), state.scissor.contains(x, y));
}

TEST(FragmentTest, ColorMaskKeepsChannels) {
  TestTarget target(8, 8);
  Pipeline pipeline(1);
  ClearRequest clear;
  clear.color = true;
  clear.color_value = {0.2f, 0.4f, 0.6f, 0.8f};
  clear.rect = target.framebuffer.bounds();
  pipeline.clear(clear, target.framebuffer);
  DrawState state = window_state(8, 8);
  state.color_mask = {true, false, true, false};
  testing::draw(pipeline, state, Primitive::kQuads,
                {vertex(0, 0, 0, kWhite), vertex(8, 0, 0, kWhite), vertex(8, 8, 0, kWhite),
                 vertex(0, 8, 0, kWhite)},
                target);
  const auto* p = target.memory.data() + 4 * (3 * 8 + 3);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 102);  // 0.4 · 255
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3], 204);
}

// Every colour format, y up and down, rows longer than the width: the pixel
// lands where read_color finds it and nothing else is written.
TEST(FragmentTest, EveryFormatLayoutAndRowLength) {
  for (ColorFormat format :
       {ColorFormat::kRgba8, ColorFormat::kBgra8, ColorFormat::kArgb8, ColorFormat::kRgb8,
        ColorFormat::kBgr8, ColorFormat::kRgb565, ColorFormat::kRgbaFloat, ColorFormat::kRgba16,
        ColorFormat::kRgb16, ColorFormat::kRgbFloat})
    for (bool y_up : {true, false}) {
      TestTarget target(10, 6, 0, format, 13, y_up);
      DrawState state = window_state(10, 6);
      Pipeline pipeline(1);
      // One pixel (7, 4): a small triangle around its centre.
      testing::draw(pipeline, state, Primitive::kTriangles,
                    {vertex(7.2f, 4.2f, 0, kGreen), vertex(7.9f, 4.2f, 0, kGreen),
                     vertex(7.2f, 4.9f, 0, kGreen)},
                    target);
      const Vec4 c = target.color(7, 4);
      EXPECT_EQ(c.y, 1.0f) << static_cast<int>(format) << " " << y_up;
      EXPECT_EQ(c.x, 0.0f);
      const int bpp = bytes_per_pixel(format);
      const int row = y_up ? 4 : 6 - 1 - 4;
      size_t nonzero_bytes = 0;
      for (size_t i = 0; i < target.memory.size(); ++i) {
        if (target.memory[i] == 0) continue;
        ++nonzero_bytes;
        EXPECT_EQ(static_cast<int>(i) / bpp, row * 13 + 7) << "stray byte " << i;
      }
      EXPECT_GT(nonzero_bytes, 0u);
    }
}

TEST(FragmentTest, ColorConversionRoundsToNearestEvenAsLlvmpipe) {
  EXPECT_EQ(float_to_unorm(0.5f, 8), 128u);
  EXPECT_EQ(float_to_unorm(1.0f, 8), 255u);
  EXPECT_EQ(float_to_unorm(-0.1f, 8), 0u);
  EXPECT_EQ(float_to_unorm(2.0f, 8), 255u);
  EXPECT_EQ(float_to_unorm(std::nanf(""), 8), 0u);
  EXPECT_EQ(float_to_unorm(1.0f, 5), 31u);
  EXPECT_EQ(float_to_unorm(1.0f, 6), 63u);
  for (int i = 0; i <= 255; ++i)
    EXPECT_EQ(float_to_unorm(static_cast<float>(i) / 255.0f, 8), static_cast<uint32_t>(i));
}

// glPolygonOffset(factor, units) with llvmpipe's units: r = 2 / (2^n − 1).
// Values recorded from llvmpipe: a quad at window z 0.5, slope 1/64 per
// pixel in x, read at pixel (5, 5) of a 16 × 16 buffer.
TEST(FragmentTest, PolygonOffsetMatchesLlvmpipe) {
  struct Case {
    int bits;
    float factor, units;
    bool sloped;
    uint32_t expected;
  };
  const Case cases[] = {
      {16, 0, 1, false, 32770},   {16, 1, 0, true, 39423},     {16, 1, 1, true, 39425},
      {16, 0, -1, false, 32766},  {16, 0, 10, false, 32788},   {24, 0, 1, false, 8388609},
      {24, 1, 0, true, 10092543}, {24, 1, 10, true, 10092563}, {24, 0, -1, false, 8388606}};
  for (const Case& c : cases) {
    TestTarget target(16, 16, c.bits);
    DrawState state;
    state.viewport = {0, 0, 16, 16, 0.0, 1.0};
    state.depth_test_enabled = true;
    state.depth_func = raster::DepthFunc::kAlways;
    state.polygon_offset = {c.factor, c.units, false, false, true};
    Pipeline pipeline(1);
    const float z1 = c.sloped ? 0.5f : 0.0f;
    testing::draw(pipeline, state, Primitive::kQuads,
                  {vertex(-1, -1, 0), vertex(1, -1, z1), vertex(1, 1, z1), vertex(-1, 1, 0)},
                  target);
    EXPECT_EQ(target.depth(5, 5), c.expected)
        << c.bits << " bits, factor " << c.factor << " units " << c.units;
  }
}

TEST(FragmentTest, PolygonStippleMasksByWindowPosition) {
  TestTarget target(64, 40);
  DrawState state = window_state(64, 40);
  state.polygon_stipple.enabled = true;
  for (int r = 0; r < 32; ++r)
    state.polygon_stipple.rows[static_cast<size_t>(r)] = 0x80000001u >> (r % 3);
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kQuads,
                {vertex(0, 0), vertex(64, 0), vertex(64, 40), vertex(0, 40)}, target);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x) {
      const uint32_t row = state.polygon_stipple.rows[static_cast<size_t>(y % 32)];
      const bool on = ((row >> (31 - x % 32)) & 1u) != 0;
      EXPECT_EQ(target.lit(x, y), on) << x << "," << y;
    }
}

}  // namespace
}  // namespace candela::pipeline

namespace candela::pipeline {
namespace {

// The vectorised span writers round exactly as the scalar conversion: a flat row
// of 40 pixels (SIMD body and scalar tail) for values around the ties.
TEST(FragmentTest, SpanWritersRoundAsTheScalarConversion) {
  for (ColorFormat format : {ColorFormat::kRgba8, ColorFormat::kBgra8, ColorFormat::kArgb8,
                             ColorFormat::kRgb8, ColorFormat::kRgb565})
    for (int k = 0; k < 255; k += 7) {
      const float v = (static_cast<float>(k) + 0.5f) / 255.0f;
      const Vec4 color{v, std::nextafter(v, 0.0f), std::nextafter(v, 1.0f), v};
      testing::TestTarget target(40, 2, 0, format);
      DrawState state = testing::window_state(40, 2);
      state.shade_model = ShadeModel::kFlat;
      Pipeline pipeline(1);
      testing::draw(pipeline, state, Primitive::kQuads,
                    {testing::vertex(0, 0, 0, color), testing::vertex(40, 0, 0, color),
                     testing::vertex(40, 2, 0, color), testing::vertex(0, 2, 0, color)},
                    target);
      const int bits = format == ColorFormat::kRgb565 ? 5 : 8;
      const int green_bits = format == ColorFormat::kRgb565 ? 6 : 8;
      const auto max = static_cast<float>((1u << bits) - 1u);
      const auto green_max = static_cast<float>((1u << green_bits) - 1u);
      // Each channel is rounded to 8 bits; RGB565 then keeps the high bits,
      // as Mesa's OSMesa stores it (the conformance suite's osmesa_formats).
      auto expected = [](float value, int channel_bits) {
        return static_cast<long>(float_to_unorm(value, 8) >> (8 - channel_bits));
      };
      for (int x = 0; x < 40; ++x) {
        const Vec4 c = target.color(x, 1);
        EXPECT_EQ(std::lround(c.x * max), expected(color.x, bits)) << x;
        EXPECT_EQ(std::lround(c.y * green_max), expected(color.y, green_bits)) << x;
        EXPECT_EQ(std::lround(c.z * max), expected(color.z, bits))
            << static_cast<int>(format) << " k " << k << " x " << x;
      }
    }
}

}  // namespace
}  // namespace candela::pipeline

namespace candela::pipeline {
namespace {

// glClearDepth stores round-half-even of z · (2^n − 1) (llvmpipe, by probe).
TEST(FramebufferTest, ClearDepthRoundsHalfToEven) {
  struct Case {
    int bits;
    double z;
    uint32_t expected;
  };
  const Case cases[] = {{16, 0.5 / 65535, 0},           {16, 1.5 / 65535, 2}, {16, 2.5 / 65535, 2},
                        {16, 240.5 / 65535, 240},       {24, 0.5, 8388608},   {24, 1.0, 16777215},
                        {16, 0.009315632867933167, 611}};
  for (const Case& c : cases) {
    testing::TestTarget target(4, 4, c.bits);
    ClearRequest clear;
    clear.depth = true;
    clear.depth_value = c.z;
    clear.rect = target.framebuffer.bounds();
    clear_framebuffer(target.framebuffer, clear);
    EXPECT_EQ(target.depth(1, 2), c.expected) << c.bits << " " << c.z;
  }
}

// Clears fill exactly the rectangle, in every format and layout, with or
// without a colour mask.
TEST(FramebufferTest, ClearFillsTheRectangleOnly) {
  for (ColorFormat format :
       {ColorFormat::kRgba8, ColorFormat::kRgb8, ColorFormat::kRgb565, ColorFormat::kRgbaFloat})
    for (bool y_up : {true, false})
      for (bool masked : {false, true}) {
        testing::TestTarget target(9, 7, 0, format, 11, y_up);
        ClearRequest clear;
        clear.color = true;
        clear.color_value = {1, 1, 1, 1};
        clear.color_mask = {true, !masked, true, true};
        clear.rect = {2, 1, 7, 5};
        clear_framebuffer(target.framebuffer, clear);
        for (int y = 0; y < 7; ++y)
          for (int x = 0; x < 9; ++x) {
            const Vec4 c = target.color(x, y);
            const bool inside = clear.rect.contains(x, y);
            EXPECT_EQ(c.x, inside ? 1.0f : 0.0f) << x << "," << y;
            EXPECT_EQ(c.y, inside && !masked ? 1.0f : 0.0f) << x << "," << y;
          }
      }
}

}  // namespace
}  // namespace candela::pipeline

namespace candela::pipeline {
namespace {

TEST(FragmentTest, PolygonStippleSparesLinesAndOutlines) {
  for (bool outline : {false, true}) {
    testing::TestTarget target(32, 8);
    DrawState state = testing::window_state(32, 8);
    state.polygon_stipple.enabled = true;  // all-zero pattern: fills draw nothing
    Pipeline pipeline(1);
    if (outline) {
      state.polygon_mode_front = PolygonMode::kLine;
      testing::draw(pipeline, state, Primitive::kQuads,
                    {testing::vertex(1.5f, 1.5f), testing::vertex(30.5f, 1.5f),
                     testing::vertex(30.5f, 6.5f), testing::vertex(1.5f, 6.5f)},
                    target);
    } else {
      testing::draw(pipeline, state, Primitive::kLines,
                    {testing::vertex(1.5f, 1.5f), testing::vertex(30.5f, 1.5f)}, target);
    }
    EXPECT_TRUE(target.lit(10, 1)) << outline;
    EXPECT_FALSE(target.lit(10, 3)) << outline;
  }
}

}  // namespace
}  // namespace candela::pipeline
