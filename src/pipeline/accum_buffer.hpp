// The accumulation buffer (spec 1.5 §4.2.4): a second RGBA buffer of
// signed 16-bit channels (what Mesa gives llvmpipe for OSMesa's accumBits:
// GL_ACCUM_RED_BITS = 16, values v / 32767 in [-1, 1]) that glAccum adds
// scaled colour-buffer contents into, scales, and returns to the colour
// buffer. The Red Book's jittered antialiasing, depth of field and motion
// blur are sums of frames made this way.
//
// Consumes: the colour buffer (ColorTarget), an operation and its value,
// the rectangle the operation is restricted to (the scissor box, or the
// whole buffer), the colour mask for GL_RETURN.
// Produces: the updated accumulation buffer, or colour-buffer pixels.
//
// Arithmetic as Mesa's main/accum.c for its 16-bit signed format, found by
// an OSMesa probe (GL_LOAD, GL_ACCUM, GL_MULT, GL_ADD, GL_RETURN over
// several values): products are truncated toward zero to 16 bits, sums wrap
// (no saturation: 1.0 + 1.0 accumulated returns 0), GL_RETURN clamps to
// [0, 1] before the colour buffer's conversion.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::pipeline {

struct AccumBuffer {
  std::vector<int16_t> values;  // R, G, B, A per pixel, row 0 = bottom
  int width = 0, height = 0;
};

enum class AccumOp : uint8_t { kAccum, kLoad, kReturn, kMult, kAdd };

// Gives the buffer the colour buffer's size; contents become zero when the
// size changes (the spec leaves them undefined after a resize).
void resize_accum_buffer(AccumBuffer& accum, int width, int height);

// glClear(GL_ACCUM_BUFFER_BIT) inside `rect` (already within the buffer):
// each channel of `value` (glClearAccum, in [-1, 1]) as Mesa's
// FLOAT_TO_SHORT stores it, (int(65535 v) - 1) / 2.
void clear_accum_buffer(AccumBuffer& accum, const Vec4& value, const raster::PixelRect& rect);

// glAccum(op, value) over `rect` (already within both buffers, which have
// the same size). GL_RETURN writes the colour buffer through `color_mask`.
void apply_accum(AccumBuffer& accum, AccumOp op, float value, const raster::PixelRect& rect,
                 const ColorTarget& color, const std::array<bool, 4>& color_mask);

}  // namespace candela::pipeline
