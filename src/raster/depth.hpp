// The depth buffer test (z-buffer, Catmull 1974) with OpenGL's eight compare
// functions, OpenGL 1.x spec §4.1.6 ("Depth Buffer Test").
//
// Consumes: an incoming fragment's window depth z, the stored depth at its
//   pixel, a compare function and the depth write mask (glDepthMask).
// Produces: whether the fragment passes; a depth-buffered write updates the
//   DepthBuffer (core/image.hpp, one float per pixel) when it passes and the
//   mask allows.
//
// Enabling/disabling GL_DEPTH_TEST is the pipeline's business: with the test
// disabled GL neither tests nor writes depth, which is not a compare function.
// Comparisons are IEEE: a NaN on either side fails every function except
// kNotEqual and kAlways (the pipeline clamps window z to [0, 1] before this).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/image.hpp"

namespace candela::raster {

// Values are GL's (GL_NEVER = 0x0200 ... GL_ALWAYS = 0x0207), in its order.
enum class DepthFunc : uint32_t {
  kNever = 0x0200,
  kLess = 0x0201,
  kEqual = 0x0202,
  kLessEqual = 0x0203,
  kGreater = 0x0204,
  kNotEqual = 0x0205,
  kGreaterEqual = 0x0206,
  kAlways = 0x0207,
};

struct DepthFuncInfo {
  DepthFunc func;
  std::string_view gl_name;
};

// One table for the enum's values and names (the gl/ layer validates with it).
inline constexpr std::array<DepthFuncInfo, 8> kDepthFuncs{{
    {DepthFunc::kNever, "GL_NEVER"},
    {DepthFunc::kLess, "GL_LESS"},
    {DepthFunc::kEqual, "GL_EQUAL"},
    {DepthFunc::kLessEqual, "GL_LEQUAL"},
    {DepthFunc::kGreater, "GL_GREATER"},
    {DepthFunc::kNotEqual, "GL_NOTEQUAL"},
    {DepthFunc::kGreaterEqual, "GL_GEQUAL"},
    {DepthFunc::kAlways, "GL_ALWAYS"},
}};

// The DepthFunc for a GL enum value, or nullopt (GL_INVALID_ENUM upstream).
constexpr std::optional<DepthFunc> depth_func_from_gl(uint32_t gl_enum) {
  for (const DepthFuncInfo& info : kDepthFuncs)
    if (static_cast<uint32_t>(info.func) == gl_enum) return info.func;
  return std::nullopt;
}

std::string_view depth_func_name(DepthFunc func);

// §4.1.6: "the fragment passes if its z compares to the stored value as
// func says" (incoming on the left: kLess passes when incoming < stored).
constexpr bool passes_depth_test(DepthFunc func, float incoming, float stored) {
  switch (func) {
    case DepthFunc::kNever:
      return false;
    case DepthFunc::kLess:
      return incoming < stored;
    case DepthFunc::kEqual:
      return incoming == stored;
    case DepthFunc::kLessEqual:
      return incoming <= stored;
    case DepthFunc::kGreater:
      return incoming > stored;
    case DepthFunc::kNotEqual:
      return incoming != stored;
    case DepthFunc::kGreaterEqual:
      return incoming >= stored;
    case DepthFunc::kAlways:
      return true;
  }
  return false;  // a value outside the enum never passes
}

struct DepthState {
  DepthFunc func = DepthFunc::kLess;  // GL's initial glDepthFunc
  bool write_mask = true;             // glDepthMask, initially GL_TRUE
};

// Tests a fragment at (x, y) against the buffer and, if it passes and the
// mask is set, stores its depth. Returns whether the fragment passes (the
// caller then writes colour). Pixels outside the buffer fail and write nothing.
bool depth_test_and_write(DepthBuffer& depth, int x, int y, float incoming, DepthState state);

}  // namespace candela::raster
