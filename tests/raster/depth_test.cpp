#include "raster/depth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

namespace candela::raster {
namespace {

TEST(Depth, EnumMatchesGlValuesAndOrder) {
  // GL_NEVER .. GL_ALWAYS are 0x0200 .. 0x0207 (gl.h).
  for (size_t i = 0; i < kDepthFuncs.size(); ++i) {
    EXPECT_EQ(static_cast<uint32_t>(kDepthFuncs[i].func), 0x0200u + i);
    EXPECT_EQ(depth_func_from_gl(0x0200u + static_cast<uint32_t>(i)), kDepthFuncs[i].func);
  }
  EXPECT_EQ(depth_func_from_gl(0x0208u), std::nullopt);
  EXPECT_EQ(depth_func_from_gl(0x01FFu), std::nullopt);
  EXPECT_EQ(depth_func_name(DepthFunc::kLessEqual), "GL_LEQUAL");
  EXPECT_EQ(depth_func_name(static_cast<DepthFunc>(7)), "invalid");
}

TEST(Depth, EveryFunctionForLessEqualAndGreater) {
  struct Case {
    DepthFunc func;
    bool when_less, when_equal, when_greater;  // incoming vs stored
  };
  const Case cases[] = {
      {DepthFunc::kNever, false, false, false},      {DepthFunc::kLess, true, false, false},
      {DepthFunc::kEqual, false, true, false},       {DepthFunc::kLessEqual, true, true, false},
      {DepthFunc::kGreater, false, false, true},     {DepthFunc::kNotEqual, true, false, true},
      {DepthFunc::kGreaterEqual, false, true, true}, {DepthFunc::kAlways, true, true, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(depth_func_name(c.func));
    EXPECT_EQ(passes_depth_test(c.func, 0.25f, 0.5f), c.when_less);
    EXPECT_EQ(passes_depth_test(c.func, 0.5f, 0.5f), c.when_equal);
    EXPECT_EQ(passes_depth_test(c.func, 0.75f, 0.5f), c.when_greater);
    // Equal at the ends of the depth range and across signed zeros.
    EXPECT_EQ(passes_depth_test(c.func, 1.0f, 1.0f), c.when_equal);
    EXPECT_EQ(passes_depth_test(c.func, 0.0f, -0.0f), c.when_equal);
    // The smallest step still orders.
    EXPECT_EQ(passes_depth_test(c.func, 0.5f, std::nextafter(0.5f, 1.0f)), c.when_less);
  }
  EXPECT_FALSE(passes_depth_test(static_cast<DepthFunc>(0x0300), 0.0f, 1.0f));
}

TEST(Depth, NanFailsAllButNotEqualAndAlways) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const DepthFuncInfo& info : kDepthFuncs) {
    const bool expected = info.func == DepthFunc::kNotEqual || info.func == DepthFunc::kAlways;
    EXPECT_EQ(passes_depth_test(info.func, nan, 0.5f), expected) << info.gl_name;
    EXPECT_EQ(passes_depth_test(info.func, 0.5f, nan), expected) << info.gl_name;
  }
}

TEST(Depth, WriteHonoursTestAndMask) {
  DepthBuffer depth(4, 3, 1.0f);
  EXPECT_TRUE(depth_test_and_write(depth, 1, 2, 0.5f, {}));
  EXPECT_EQ(depth.at(1, 2), 0.5f);
  EXPECT_FALSE(depth_test_and_write(depth, 1, 2, 0.5f, {DepthFunc::kLess, true}));
  EXPECT_FALSE(depth_test_and_write(depth, 1, 2, 0.7f, {DepthFunc::kLess, true}));
  EXPECT_EQ(depth.at(1, 2), 0.5f);
  EXPECT_TRUE(depth_test_and_write(depth, 1, 2, 0.5f, {DepthFunc::kLessEqual, true}));
  // Passing with the mask off leaves the stored depth.
  EXPECT_TRUE(depth_test_and_write(depth, 1, 2, 0.1f, {DepthFunc::kLess, false}));
  EXPECT_EQ(depth.at(1, 2), 0.5f);
  EXPECT_TRUE(depth_test_and_write(depth, 1, 2, 0.9f, {DepthFunc::kAlways, true}));
  EXPECT_EQ(depth.at(1, 2), 0.9f);
  EXPECT_FALSE(depth_test_and_write(depth, 1, 2, 0.0f, {DepthFunc::kNever, true}));
  EXPECT_EQ(depth.at(1, 2), 0.9f);
  // Only the addressed pixel changed.
  int changed = 0;
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) changed += depth.at(x, y) != 1.0f;
  EXPECT_EQ(changed, 1);
  // Outside the buffer: fails, no write, no crash.
  for (auto [x, y] : {std::pair{-1, 0}, {4, 0}, {0, 3}, {0, -1}})
    EXPECT_FALSE(depth_test_and_write(depth, x, y, 0.0f, {DepthFunc::kAlways, true}));
  DepthBuffer empty;
  EXPECT_FALSE(depth_test_and_write(empty, 0, 0, 0.0f, {DepthFunc::kAlways, true}));
}

}  // namespace
}  // namespace candela::raster
