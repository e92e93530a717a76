// The general per-fragment route (fragment_ops.hpp): the 8-bit blend
// arithmetic, the logic ops' truth tables, the stencil actions at the
// ends of their range, and the spec's order of the tests through
// Pipeline::draw.
#include "pipeline/fragment_ops.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

TEST(FragmentOps, EightBitProductIsLlvmpipesApproximation) {
  // Within one of round(x·y/255) everywhere; one less for 24 of the 65536
  // pairs, as in llvmpipe (which the blend conformance cases match exactly).
  int below = 0;
  for (uint32_t x = 0; x < 256; ++x)
    for (uint32_t y = 0; y < 256; ++y) {
      const auto exact = static_cast<int>(std::lround(x * y / 255.0));
      const int d = static_cast<int>(multiply_unorm8(x, y)) - exact;
      ASSERT_TRUE(d == 0 || d == -1) << x << " " << y;
      below += d == -1;
    }
  EXPECT_EQ(below, 24);
  EXPECT_EQ(multiply_unorm8(152, 229), 136u);  // 136.5… rounds to 137 exactly
  EXPECT_EQ(multiply_unorm8(255, 255), 255u);
  EXPECT_EQ(multiply_unorm8(255, 77), 77u);
}

TEST(FragmentOps, LogicOpsAreTheirTruthTables) {
  const uint32_t s = 0b1100, d = 0b1010;
  EXPECT_EQ(apply_logic_op(0x0, s, d) & 0xF, 0b0000u);         // CLEAR
  EXPECT_EQ(apply_logic_op(0x1, s, d) & 0xF, s & d);           // AND
  EXPECT_EQ(apply_logic_op(0x3, s, d) & 0xF, s);               // COPY
  EXPECT_EQ(apply_logic_op(0x5, s, d) & 0xF, d);               // NOOP
  EXPECT_EQ(apply_logic_op(0x6, s, d) & 0xF, s ^ d);           // XOR
  EXPECT_EQ(apply_logic_op(0x7, s, d) & 0xF, s | d);           // OR
  EXPECT_EQ(apply_logic_op(0x9, s, d) & 0xF, ~(s ^ d) & 0xF);  // EQUIV
  EXPECT_EQ(apply_logic_op(0xA, s, d) & 0xF, ~d & 0xF);        // INVERT
  EXPECT_EQ(apply_logic_op(0xC, s, d) & 0xF, ~s & 0xF);        // COPY_INVERTED
  EXPECT_EQ(apply_logic_op(0xE, s, d) & 0xF, ~(s & d) & 0xF);  // NAND
  EXPECT_EQ(apply_logic_op(0xF, s, d) & 0xF, 0b1111u);         // SET
}

// A full-target quad at depth z through `state` into `target`.
void cover(TestTarget& target, const DrawState& state, float z, Vec4 color) {
  Pipeline pipeline(1);
  const float w = static_cast<float>(target.framebuffer.width());
  const float h = static_cast<float>(target.framebuffer.height());
  testing::draw(pipeline, state, Primitive::kQuads,
                {vertex(0, 0, z, color), vertex(w, 0, z, color), vertex(w, h, z, color),
                 vertex(0, h, z, color)},
                target);
}

TestTarget stencil_target(uint8_t value) {
  TestTarget target(4, 4, 24);
  target.framebuffer.stencil = {std::vector<uint8_t>(16, value), 4, 4, 8};
  return target;
}

TEST(FragmentOps, StencilActionsSaturateOrWrap) {
  struct Case {
    StencilOp op;
    uint8_t start, expected;
  };
  for (const Case& c : {Case{StencilOp::kIncr, 255, 255}, Case{StencilOp::kIncrWrap, 255, 0},
                        Case{StencilOp::kDecr, 0, 0}, Case{StencilOp::kDecrWrap, 0, 255},
                        Case{StencilOp::kInvert, 0x0F, 0xF0}, Case{StencilOp::kReplace, 1, 77},
                        Case{StencilOp::kZero, 9, 0}, Case{StencilOp::kKeep, 9, 9}}) {
    TestTarget target = stencil_target(c.start);
    DrawState state = window_state(4, 4);
    state.stencil = {
        true, raster::DepthFunc::kAlways, 77, 0xFF, 0xFF, StencilOp::kKeep, StencilOp::kKeep, c.op};
    cover(target, state, 0, {1, 1, 1, 1});
    EXPECT_EQ(target.framebuffer.stencil.values[5], c.expected) << static_cast<int>(c.op);
  }
}

TEST(FragmentOps, AlphaTestComesBeforeStencilAndDepth) {
  // A fragment the alpha test discards takes no stencil action and writes
  // no depth (§4.1.4 precedes §4.1.5–6).
  TestTarget target = stencil_target(3);
  DrawState state = window_state(4, 4);
  state.depth_test_enabled = true;
  state.depth_func = raster::DepthFunc::kAlways;
  state.alpha_test = {true, raster::DepthFunc::kGreater, 0.5f};
  state.stencil = {true,
                   raster::DepthFunc::kAlways,
                   0,
                   0xFF,
                   0xFF,
                   StencilOp::kZero,
                   StencilOp::kZero,
                   StencilOp::kZero};
  const uint32_t far_depth = target.depth(1, 1);
  cover(target, state, 0.5f, {1, 0, 0, 0.25f});
  EXPECT_EQ(target.framebuffer.stencil.values[5], 3);
  EXPECT_EQ(target.depth(1, 1), far_depth);
  EXPECT_FALSE(target.lit(1, 1));
  cover(target, state, 0.5f, {1, 0, 0, 0.75f});
  EXPECT_EQ(target.framebuffer.stencil.values[5], 0);
  EXPECT_NE(target.depth(1, 1), far_depth);
  EXPECT_EQ(target.red(1, 1), 255);
}

TEST(FragmentOps, DepthFailAndPassActionsFollowTheDepthTest) {
  TestTarget target = stencil_target(0);
  DrawState state = window_state(4, 4);
  state.depth_test_enabled = true;
  cover(target, state, 0.0f, {0, 0, 1, 1});  // depth 0.5 everywhere
  state.stencil = {true,
                   raster::DepthFunc::kAlways,
                   0,
                   0xFF,
                   0x0F,
                   StencilOp::kKeep,
                   StencilOp::kIncr,
                   StencilOp::kInvert};
  cover(target, state, 0.5f, {1, 0, 0, 1});  // behind: depth fails
  EXPECT_EQ(target.framebuffer.stencil.values[0], 1);
  cover(target, state, -0.5f, {1, 0, 0, 1});  // in front: passes, invert through mask 0x0F
  EXPECT_EQ(target.framebuffer.stencil.values[0], 0x0E);
}

TEST(FragmentOps, BlendingIntoFloatBuffersIsUnclamped) {
  TestTarget target(2, 2, 0, ColorFormat::kRgbaFloat);
  DrawState state = window_state(2, 2);
  cover(target, state, 0, {0.75f, 0.5f, 0.25f, 1});
  state.blend.enabled = true;
  state.blend.src_rgb = state.blend.dst_rgb = BlendFactor::kOne;
  cover(target, state, 0, {0.75f, 0.5f, 0.25f, 1});
  EXPECT_FLOAT_EQ(target.color(0, 0).x, 1.5f);
  EXPECT_FLOAT_EQ(target.color(0, 0).z, 0.5f);
}

}  // namespace
}  // namespace candela::pipeline
