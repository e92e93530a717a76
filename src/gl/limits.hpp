// Implementation limits reported by glGet (spec 1.5 table 6.34ff), next to
// the stack depths of gl/server_state.hpp. Where the spec gives freedom the
// values are Mesa llvmpipe's (22.3, probed with glGetIntegerv/glGetFloatv),
// so programs that size things from them behave the same on both.
#pragma once

namespace candela::gl {

inline constexpr int kMaxNameStackDepth = 64;
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxTextureSize = 16384;
inline constexpr int kMax3dTextureSize = 2048;
inline constexpr int kMaxCubeMapTextureSize = 16384;
inline constexpr int kMaxEvalOrder = 30;
inline constexpr int kMaxPixelMapTable = 256;
inline constexpr int kSubpixelBits = 8;
inline constexpr int kMaxElementsVertices = 3000;
inline constexpr int kMaxElementsIndices = 3000;
inline constexpr float kMaxTextureLodBias = 16.0f;

// Point sizes and line widths: the ranges the rasterizer supports; larger
// requests are stored as given and clamped when drawn (spec §3.3, §3.4).
inline constexpr float kMinPointSize = 1.0f, kMaxPointSize = 255.0f;
inline constexpr float kPointSizeGranularity = 0.1f;
inline constexpr float kMinLineWidth = 1.0f, kMaxLineWidth = 255.0f;
inline constexpr float kLineWidthGranularity = 0.1f;

// glViewport clamps x and y to this range, as Mesa does (its
// GL_VIEWPORT_BOUNDS_RANGE), so x + width never overflows downstream.
inline constexpr int kViewportBoundsMin = -32768, kViewportBoundsMax = 32767;

// OSMesa: the largest buffer OSMesaMakeCurrent accepts (OSMESA_MAX_WIDTH).
inline constexpr int kMaxBufferSize = 16384;

}  // namespace candela::gl
