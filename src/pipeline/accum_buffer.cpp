#include "pipeline/accum_buffer.hpp"

#include <algorithm>
#include <cmath>

namespace candela::pipeline {
namespace {

// A float as C's (GLshort) cast compiles on x86 (cvttss2si to 32 bits,
// then the low 16 bits), which is what Mesa's accumulation code does:
// truncation toward zero, wrapping beyond 16 bits; NaN and values beyond
// 32 bits give the "integer indefinite" 0x80000000, whose low bits are 0.
int16_t truncate_to_short(float value) {
  if (!(std::fabs(value) < 2147483648.0f)) return 0;
  const auto wide = static_cast<int64_t>(value);
  return static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint64_t>(wide) & 0xFFFFu));
}

// A 16-bit sum that wraps as Mesa's `acc += (GLshort) x` does.
int16_t wrap_add(int16_t a, int16_t b) {
  return static_cast<int16_t>(
      static_cast<uint16_t>(static_cast<uint16_t>(a) + static_cast<uint16_t>(b)));
}

size_t pixel_index(const AccumBuffer& accum, int x, int y) {
  return 4 * (static_cast<size_t>(y) * static_cast<size_t>(accum.width) + static_cast<size_t>(x));
}

// GL_ACCUM and GL_LOAD: the colour buffer's values, scaled, added or stored.
void accumulate_colors(AccumBuffer& accum, bool load, float value, const raster::PixelRect& rect,
                       const ColorTarget& color) {
  const float scale = value * 32767.0f;
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x = rect.x_begin; x < rect.x_end; ++x) {
      const Vec4 c = read_color(color, x, y);
      int16_t* acc = &accum.values[pixel_index(accum, x, y)];
      for (int i = 0; i < 4; ++i) {
        const int16_t term = truncate_to_short(c[i] * scale);
        acc[i] = load ? term : wrap_add(acc[i], term);
      }
    }
}

// GL_MULT and GL_ADD: every channel scaled by, or offset by, the value.
void scale_or_bias(AccumBuffer& accum, bool multiply, float value, const raster::PixelRect& rect) {
  const int16_t increment = truncate_to_short(value * 32767.0f);
  for (int y = rect.y_begin; y < rect.y_end; ++y) {
    int16_t* acc = &accum.values[pixel_index(accum, rect.x_begin, y)];
    const size_t count = 4 * static_cast<size_t>(rect.x_end - rect.x_begin);
    for (size_t i = 0; i < count; ++i)
      acc[i] = multiply ? truncate_to_short(static_cast<float>(acc[i]) * value)
                        : wrap_add(acc[i], increment);
  }
}

// GL_RETURN: value · acc / 32767, clamped, into the colour buffer in spans
// through the colour mask, with the framebuffer's own conversion.
void return_colors(const AccumBuffer& accum, float value, const raster::PixelRect& rect,
                   const ColorTarget& color, const std::array<bool, 4>& color_mask) {
  const ColorSpanWriter write = color_span_writer(color.format, color_mask);
  const float scale = value / 32767.0f;
  auto clamp = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };  // NaN → 0
  SpanColors span;
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x0 = rect.x_begin; x0 < rect.x_end; x0 += kMaxSpanPixels) {
      const int count = std::min(kMaxSpanPixels, rect.x_end - x0);
      const int16_t* acc = &accum.values[pixel_index(accum, x0, y)];
      for (size_t i = 0; i < static_cast<size_t>(count); ++i) {
        span.r[i] = clamp(acc[4 * i] * scale);
        span.g[i] = clamp(acc[4 * i + 1] * scale);
        span.b[i] = clamp(acc[4 * i + 2] * scale);
        span.a[i] = clamp(acc[4 * i + 3] * scale);
      }
      const uint64_t coverage = count == 64 ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
      write(color, y, x0, count, coverage, span, color_mask);
    }
}

}  // namespace

void resize_accum_buffer(AccumBuffer& accum, int width, int height) {
  if (accum.width == width && accum.height == height) return;
  accum.width = std::max(width, 0);
  accum.height = std::max(height, 0);
  accum.values.assign(4 * static_cast<size_t>(accum.width) * static_cast<size_t>(accum.height), 0);
}

void clear_accum_buffer(AccumBuffer& accum, const Vec4& value, const raster::PixelRect& rect) {
  std::array<int16_t, 4> stored;
  for (int i = 0; i < 4; ++i) {
    const float v = std::clamp(value[i], -1.0f, 1.0f);
    stored[static_cast<size_t>(i)] =
        static_cast<int16_t>((static_cast<int32_t>(65535.0f * v) - 1) / 2);
  }
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x = rect.x_begin; x < rect.x_end; ++x)
      std::copy(stored.begin(), stored.end(), &accum.values[pixel_index(accum, x, y)]);
}

void apply_accum(AccumBuffer& accum, AccumOp op, float value, const raster::PixelRect& rect,
                 const ColorTarget& color, const std::array<bool, 4>& color_mask) {
  if (rect.empty()) return;
  switch (op) {
    case AccumOp::kAccum:
    case AccumOp::kLoad:
      return accumulate_colors(accum, op == AccumOp::kLoad, value, rect, color);
    case AccumOp::kMult:
    case AccumOp::kAdd:
      return scale_or_bias(accum, op == AccumOp::kMult, value, rect);
    case AccumOp::kReturn:
      return return_colors(accum, value, rect, color, color_mask);
  }
}

}  // namespace candela::pipeline
