// The framebuffer the pipeline draws into: a colour buffer that belongs to
// the caller (OSMesa renders straight into the application's memory) and a
// depth buffer that belongs to the context.
//
// Consumes: the caller's pixel memory and its layout.
// Produces: pixel reads and writes in window coordinates (x right, y up,
// (0, 0) the bottom-left pixel), whatever the memory layout.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::pipeline {

// The colour layouts OSMesa offers: OSMESA_RGBA … OSMESA_RGB_565 with
// GL_UNSIGNED_BYTE; 16-bit unsigned normalised channels (GL_UNSIGNED_SHORT)
// and 32-bit float channels (GL_FLOAT), four (R, G, B, A in memory order,
// whatever the OSMesa format asked, as Mesa's Gallium OSMesa stores them)
// or three (R, G, B).
enum class ColorFormat : uint8_t {
  kRgba8,
  kBgra8,
  kArgb8,
  kRgb8,
  kBgr8,
  kRgb565,
  kRgbaFloat,
  kRgba16,
  kRgb16,
  kRgbFloat,
};

int bytes_per_pixel(ColorFormat format);

// Bits of each channel (R, G, B, A) a layout stores: 0 for a channel it
// lacks, 32 for float (what glGet(GL_RED_BITS …) reports).
std::array<int, 4> color_channel_bits(ColorFormat format);

// Float channels: stored as given (not clamped, not quantised).
constexpr bool is_float_format(ColorFormat format) {
  return format == ColorFormat::kRgbaFloat || format == ColorFormat::kRgbFloat;
}

struct ColorTarget {
  void* pixels = nullptr;  // not owned
  int width = 0, height = 0;
  int row_length = 0;  // in pixels, >= width (OSMESA_ROW_LENGTH; 0 means width)
  bool y_up = true;    // OSMESA_Y_UP: row 0 of memory is the bottom row
  ColorFormat format = ColorFormat::kRgba8;
  // The display stage (fragment_display.hpp): the buffer holds sRGB-encoded
  // colours when the draw enables GL_FRAMEBUFFER_SRGB (OSMESA_SRGB_CANDELA),
  // and honours GL_DITHER (OSMESA_DITHER_CANDELA; Mesa never dithers).
  bool srgb = false;
  bool dither = false;
};

struct DepthTarget {
  std::vector<uint32_t> values;  // width × height, row 0 = bottom; unorm of `bits` bits
  int width = 0, height = 0;
  int bits = 0;  // 0 = no depth buffer; 16, 24 or 32
};

struct StencilTarget {
  std::vector<uint8_t> values;  // width × height, row 0 = bottom
  int width = 0, height = 0;
  int bits = 0;  // 0 = no stencil buffer, else 8
};

class SampleBuffers;

struct Framebuffer {
  ColorTarget color;
  DepthTarget depth;
  StencilTarget stencil;
  // Multisampling (multisample.hpp): the samples' buffers, owned by whoever
  // owns the framebuffer, or null. With them, `color` is the resolved image
  // and `depth` and `stencil` are sample 0's.
  SampleBuffers* samples = nullptr;

  int width() const { return color.width; }
  int height() const { return color.height; }
  raster::PixelRect bounds() const { return raster::pixel_rect_of_size(color.width, color.height); }
};

// Clear (glClear): the rectangle is the scissor box when scissoring, else
// the whole buffer; the colour mask applies per channel (spec §4.2.3).
struct ClearRequest {
  bool color = false, depth = false;
  Vec4 color_value{0, 0, 0, 0};  // glClearColor, already clamped to [0,1]
  double depth_value = 1.0;      // glClearDepth, clamped to [0,1]
  std::array<bool, 4> color_mask{true, true, true, true};
  bool depth_mask = true;
  bool stencil = false;
  int stencil_value = 0;        // glClearStencil, masked to the buffer's bits
  uint32_t stencil_mask = ~0u;  // glStencilMask
  raster::PixelRect rect;       // window coordinates, already intersected with the buffer
};

void clear_framebuffer(Framebuffer& framebuffer, const ClearRequest& request);

// Reads one pixel as float RGBA (window coordinates; must be inside).
Vec4 read_color(const ColorTarget& target, int x, int y);
// The stored channels of an 8-bit-per-channel layout (R, G, B, A; A = 255
// where the layout has none), for blending and logic ops in integers.
constexpr bool is_unorm8_format(ColorFormat format) {
  return format == ColorFormat::kRgba8 || format == ColorFormat::kBgra8 ||
         format == ColorFormat::kArgb8 || format == ColorFormat::kRgb8 ||
         format == ColorFormat::kBgr8;
}
std::array<uint8_t, 4> read_unorm8(const ColorTarget& target, int x, int y);
// Depth in [0, 1] (window coordinates; must be inside; 0 bits reads 0).
float read_depth(const DepthTarget& target, int x, int y);

// --- Fast paths for the fragment stage (one call per span of <= 64 pixels).

inline constexpr int kMaxSpanPixels = 64;

// Colours of a span's pixels, structure of arrays, in [0, 1].
struct SpanColors {
  std::array<float, kMaxSpanPixels> r, g, b, a;
};

// Writes pixels x0 + i of window row y for every bit i set in `coverage`,
// converting to the target's format and keeping channels the colour mask
// (glColorMask) protects. One writer per format and mask kind, chosen once
// per draw by color_span_writer().
using ColorSpanWriter = void (*)(const ColorTarget& target, int y, int x0, int count,
                                 uint64_t coverage, const SpanColors& colors,
                                 const std::array<bool, 4>& color_mask);
ColorSpanWriter color_span_writer(ColorFormat format, const std::array<bool, 4>& color_mask);

// Float [0, 1] to an unsigned normalised integer of `bits` <= 16 bits as
// llvmpipe converts colours (lp_build_clamped_float_to_unsigned_norm: the
// value times (2^n - 1) / 2^n, plus 2^(23 - n) so the result lands in the
// low mantissa bits, rounded to nearest even). Clamps; NaN gives 0.
inline uint32_t float_to_unorm(float value, int bits) {
  // Written as max then min so the compiler emits maxss / minss (and
  // vectorises loops over spans); NaN fails the first test and becomes 0.
  float clamped = value > 0.0f ? value : 0.0f;
  clamped = clamped < 1.0f ? clamped : 1.0f;
  const auto one = static_cast<float>(1u << bits);
  const float scaled = clamped * ((one - 1.0f) / one) + static_cast<float>(1u << (23 - bits));
  return std::bit_cast<uint32_t>(scaled) & ((1u << bits) - 1u);
}

// The integer a depth buffer of `bits` bits stores for window depth z: what
// llvmpipe stores for OSMesaCreateContextExt(…, 16 or 24, …), round to
// nearest even of z · (2^bits − 1) computed in float (checked by an OSMesa
// probe over 4000 depths each for 16 and 24 bits: identical); 32 bits in double.
inline uint32_t quantize_depth(float z, int bits) {
  const float clamped = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
  if (bits >= 32)
    return static_cast<uint32_t>(std::llrint(static_cast<double>(clamped) * 4294967295.0));
  const float scaled = clamped * static_cast<float>((1u << bits) - 1u);
#if defined(__SSE__)
  // cvtss2si rounds by the current mode (nearest even), as lrint, inline.
  return static_cast<uint32_t>(_mm_cvt_ss2si(_mm_set_ss(scaled)));
#else
  return static_cast<uint32_t>(std::lrint(scaled));
#endif
}

}  // namespace candela::pipeline
