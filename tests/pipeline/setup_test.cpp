// The viewport transformation of pipeline/setup: window coordinates with
// llvmpipe's fused rounding, and the line set-up's own y.
#include "pipeline/setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace candela::pipeline {
namespace {

ClipSpaceVertex clip_vertex(float x, float y, float w) {
  ClipSpaceVertex v;
  v.position = {x, y, 0.0f, w};
  return v;
}

// Every coordinate is ndc · scale + offset rounded once (an FMA), and that
// is not what two roundings give for a fair share of values at a viewport
// whose scale is not a power of two.
TEST(SetupTest, WindowCoordinatesRoundOnceAsLlvmpipesFusedMultiplyAdd) {
  const WindowTransform t = make_window_transform({0, 0, 45, 45, 0.0, 1.0});
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> ndc(-1.0f, 1.0f);
  int unfused_differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const float x = ndc(rng), y = ndc(rng);
    const WindowVertex v = to_window(t, clip_vertex(x, y, 1.0f));
    ASSERT_EQ(v.x, std::fma(x, t.scale_x, t.offset_x)) << x;
    ASSERT_EQ(v.y, std::fma(y, t.scale_y, t.offset_y)) << y;
    const volatile float product = x * t.scale_x;  // two roundings, kept apart
    unfused_differs += v.x != product + t.offset_x;
  }
  EXPECT_GT(unfused_differs, 20);
}

// By default lines see the GL y; flipped, line_y is computed from NDC with
// the flipped transformation, which is not always height − y.
TEST(SetupTest, LineYComesFromTheFlippedTransformationNotFromHeightMinusY) {
  WindowTransform t = make_window_transform({0, 0, 96, 96, 0.0, 1.0});
  const WindowVertex plain = to_window(t, clip_vertex(0.3f, -0.7f, 2.0f));
  EXPECT_EQ(plain.line_y, plain.y);
  t.line_scale_y = -t.scale_y;
  t.line_offset_y = 96.0f - t.offset_y;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> ndc(-1.0f, 1.0f);
  int differs_from_flip = 0;
  for (int i = 0; i < 2000; ++i) {
    const float y = ndc(rng);
    const WindowVertex v = to_window(t, clip_vertex(0.0f, y, 1.0f));
    ASSERT_EQ(v.line_y, std::fma(y, -48.0f, 48.0f));
    differs_from_flip += v.line_y != 96.0f - v.y;
  }
  EXPECT_GT(differs_from_flip, 0);
  // 1/w first, as llvmpipe: (x · (1/w)) then the FMA.
  const WindowVertex w3 = to_window(t, clip_vertex(1.0f, 1.0f, 3.0f));
  EXPECT_EQ(w3.x, std::fma(1.0f * (1.0f / 3.0f), 48.0f, 48.0f));
  EXPECT_EQ(w3.inverse_w, 1.0f / 3.0f);
}

}  // namespace
}  // namespace candela::pipeline
