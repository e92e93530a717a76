#include "pipeline/framebuffer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "core/image.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::pipeline {

namespace {

constexpr int pixel_size(ColorFormat format) {
  switch (format) {
    case ColorFormat::kRgba8:
    case ColorFormat::kBgra8:
    case ColorFormat::kArgb8:
      return 4;
    case ColorFormat::kRgb8:
    case ColorFormat::kBgr8:
      return 3;
    case ColorFormat::kRgb565:
      return 2;
    case ColorFormat::kRgbaFloat:
      return 16;
    case ColorFormat::kRgba16:
      return 8;
    case ColorFormat::kRgb16:
      return 6;
    case ColorFormat::kRgbFloat:
      return 12;
  }
  return 4;
}

constexpr bool stores_alpha(ColorFormat format) {
  return format == ColorFormat::kRgba8 || format == ColorFormat::kBgra8 ||
         format == ColorFormat::kArgb8 || format == ColorFormat::kRgbaFloat ||
         format == ColorFormat::kRgba16;
}

}  // namespace

int bytes_per_pixel(ColorFormat format) {
  return pixel_size(format);
}

std::array<int, 4> color_channel_bits(ColorFormat format) {
  switch (format) {
    case ColorFormat::kRgb8:
    case ColorFormat::kBgr8:
      return {8, 8, 8, 0};
    case ColorFormat::kRgb565:
      return {5, 6, 5, 0};
    case ColorFormat::kRgbaFloat:
      return {32, 32, 32, 32};
    case ColorFormat::kRgbFloat:
      return {32, 32, 32, 0};
    case ColorFormat::kRgba16:
      return {16, 16, 16, 16};
    case ColorFormat::kRgb16:
      return {16, 16, 16, 0};
    case ColorFormat::kRgba8:
    case ColorFormat::kBgra8:
    case ColorFormat::kArgb8:
      return {8, 8, 8, 8};
  }
  return {8, 8, 8, 8};
}

namespace {

// The memory of window pixel (x, y): rows run bottom-up when y_up.
unsigned char* pixel_address(const ColorTarget& target, int x, int y) {
  int row = target.y_up ? y : target.height - 1 - y;
  int row_length = target.row_length > 0 ? target.row_length : target.width;
  size_t offset =
      (static_cast<size_t>(row) * static_cast<size_t>(row_length) + static_cast<size_t>(x)) *
      static_cast<size_t>(bytes_per_pixel(target.format));
  return static_cast<unsigned char*>(target.pixels) + offset;
}

// RGB565 as Mesa's OSMesa stores it, which differs between two paths: a
// rendered fragment is rounded to 8 bits per channel and then truncated to
// 5 or 6 (round(c·255) >> 3 matched 1001 of 1001 probed values), while a
// clear rounds the clear colour straight to 5 or 6 bits.
uint16_t pack_565_fragment(float r, float g, float b) {
  return static_cast<uint16_t>(((float_to_unorm(r, 8) >> 3) << 11) |
                               ((float_to_unorm(g, 8) >> 2) << 5) | (float_to_unorm(b, 8) >> 3));
}
uint16_t pack_565(Vec4 c) {
  return static_cast<uint16_t>((float_to_unorm(c.x, 5) << 11) | (float_to_unorm(c.y, 6) << 5) |
                               float_to_unorm(c.z, 5));
}

uint32_t depth_max(int bits) {
  return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u;
}

// Byte offsets of R, G, B, A in a pixel of an 8-bit-per-channel format
// (-1: the channel is not stored).
struct ByteLayout {
  int r, g, b, a, size;
};

constexpr ByteLayout byte_layout(ColorFormat format) {
  switch (format) {
    case ColorFormat::kRgba8:
      return {0, 1, 2, 3, 4};
    case ColorFormat::kBgra8:
      return {2, 1, 0, 3, 4};
    case ColorFormat::kArgb8:
      return {1, 2, 3, 0, 4};
    case ColorFormat::kRgb8:
      return {0, 1, 2, -1, 3};
    case ColorFormat::kBgr8:
      return {2, 1, 0, -1, 3};
    default:
      return {0, 1, 2, 3, 4};
  }
}

// A clear colour (already clamped for fixed-point layouts) as one pixel of
// the layout, written by a clear of the whole buffer with every stored
// channel unmasked: llvmpipe's own clear, whose conversion is not the
// fragments' (float_to_ubyte for 8 bits, 5/6-bit rounding for 565, and
// (int)(c · 65535 + 0.5) in float for 16 bits: OSMesa probes of 2000
// random and tie values, all identical; the fragment rounding differed on
// a third of them).
void store_clear_value(unsigned char* p, ColorFormat format, Vec4 c) {
  const float channel[4] = {c.x, c.y, c.z, c.w};
  switch (format) {
    case ColorFormat::kRgb565: {
      const uint16_t value = pack_565(c);
      std::memcpy(p, &value, 2);
      return;
    }
    case ColorFormat::kRgbaFloat:
    case ColorFormat::kRgbFloat:
      std::memcpy(p, channel, static_cast<size_t>(pixel_size(format)));
      return;
    case ColorFormat::kRgba16:
    case ColorFormat::kRgb16:
      for (int k = 0; k < pixel_size(format) / 2; ++k) {
        const float clamped = channel[k] > 0.0f ? std::min(channel[k], 1.0f) : 0.0f;  // NaN: 0
        const auto value = static_cast<uint16_t>(std::lround(clamped * 65535.0f));
        std::memcpy(p + 2 * k, &value, 2);
      }
      return;
    default: {
      const ByteLayout layout = byte_layout(format);
      const int offset[4] = {layout.r, layout.g, layout.b, layout.a};
      for (int k = 0; k < 4; ++k)
        if (offset[k] >= 0)
          p[offset[k]] = static_cast<unsigned char>(float_to_unorm(channel[k], 8));
      return;
    }
  }
}

template <ColorFormat kFormat, bool kAllChannels>
void store_pixel(unsigned char* p, const SpanColors& c, int i, const std::array<bool, 4>& mask) {
  constexpr int kChannels = stores_alpha(kFormat) ? 4 : 3;
  if constexpr (is_float_format(kFormat)) {
    const float values[4] = {c.r[i], c.g[i], c.b[i], c.a[i]};
    for (int k = 0; k < kChannels; ++k)
      if (kAllChannels || mask[static_cast<size_t>(k)]) std::memcpy(p + 4 * k, &values[k], 4);
  } else if constexpr (kFormat == ColorFormat::kRgba16 || kFormat == ColorFormat::kRgb16) {
    // The fragments' conversion (float_to_unorm), not the clear's.
    const float values[4] = {c.r[i], c.g[i], c.b[i], c.a[i]};
    for (int k = 0; k < kChannels; ++k)
      if (kAllChannels || mask[static_cast<size_t>(k)]) {
        const auto value = static_cast<uint16_t>(float_to_unorm(values[k], 16));
        std::memcpy(p + 2 * k, &value, 2);
      }
  } else if constexpr (kFormat == ColorFormat::kRgb565) {
    const uint16_t value = pack_565_fragment(c.r[i], c.g[i], c.b[i]);
    if constexpr (kAllChannels) {
      std::memcpy(p, &value, 2);
    } else {
      uint16_t old_value;
      std::memcpy(&old_value, p, 2);
      const auto keep = static_cast<uint16_t>((mask[0] ? 0 : 0xF800) | (mask[1] ? 0 : 0x07E0) |
                                              (mask[2] ? 0 : 0x001F));
      const auto merged = static_cast<uint16_t>((old_value & keep) | (value & ~keep));
      std::memcpy(p, &merged, 2);
    }
  } else {
    constexpr ByteLayout kLayout = byte_layout(kFormat);
    const float channel[4] = {c.r[i], c.g[i], c.b[i], c.a[i]};
    const int offset[4] = {kLayout.r, kLayout.g, kLayout.b, kLayout.a};
    for (int k = 0; k < 4; ++k)
      if (offset[k] >= 0 && (kAllChannels || mask[static_cast<size_t>(k)]))
        p[offset[k]] = static_cast<unsigned char>(float_to_unorm(channel[k], 8));
  }
}

// RGBA8 / BGRA8 with every channel written: pack the span in one pass the
// compiler vectorises, then store covered pixels (whole runs by memcpy).
template <ColorFormat kFormat>
void write_span_packed32(unsigned char* row, int count, uint64_t coverage,
                         const SpanColors& colors) {
  constexpr ByteLayout kLayout = byte_layout(kFormat);
  std::array<uint32_t, kMaxSpanPixels> packed;
  int i = 0;
#if defined(__SSE2__)
  // float_to_unorm(·, 8) four pixels at a time: clamp (max first, so NaN
  // becomes 0), × 255/256, + 2^15, keep the low 8 bits of the mantissa.
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128 scale = _mm_set1_ps(255.0f / 256.0f), bias = _mm_set1_ps(32768.0f);
  const __m128i low_byte = _mm_set1_epi32(0xFF);
  auto unorm8 = [&](const float* values) {
    const __m128 clamped = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(values), zero), one);
    return _mm_and_si128(_mm_castps_si128(_mm_add_ps(_mm_mul_ps(clamped, scale), bias)), low_byte);
  };
  for (; i + 4 <= count; i += 4) {
    const auto k = static_cast<size_t>(i);
    const __m128i value =
        _mm_or_si128(_mm_or_si128(_mm_slli_epi32(unorm8(&colors.r[k]), 8 * kLayout.r),
                                  _mm_slli_epi32(unorm8(&colors.g[k]), 8 * kLayout.g)),
                     _mm_or_si128(_mm_slli_epi32(unorm8(&colors.b[k]), 8 * kLayout.b),
                                  _mm_slli_epi32(unorm8(&colors.a[k]), 8 * kLayout.a)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(packed.data() + i), value);
  }
#endif
  for (; i < count; ++i) {
    const auto k = static_cast<size_t>(i);
    packed[k] = float_to_unorm(colors.r[k], 8) << (8 * kLayout.r) |
                float_to_unorm(colors.g[k], 8) << (8 * kLayout.g) |
                float_to_unorm(colors.b[k], 8) << (8 * kLayout.b) |
                float_to_unorm(colors.a[k], 8) << (8 * kLayout.a);
  }
  while (coverage != 0) {
    const int begin = std::countr_zero(coverage);
    const int length = std::countr_one(coverage >> begin);
    std::memcpy(row + 4 * static_cast<size_t>(begin), packed.data() + begin,
                4 * static_cast<size_t>(length));
    coverage = begin + length >= 64 ? 0 : coverage & ~((uint64_t{1} << (begin + length)) - 1);
  }
}

template <ColorFormat kFormat, bool kAllChannels>
void write_span(const ColorTarget& target, int y, int x0, int count, uint64_t coverage,
                const SpanColors& colors, const std::array<bool, 4>& mask) {
  if (count < kMaxSpanPixels) coverage &= (uint64_t{1} << count) - 1;
  unsigned char* row = pixel_address(target, x0, y);
  if constexpr (kAllChannels && std::endian::native == std::endian::little &&
                (kFormat == ColorFormat::kRgba8 || kFormat == ColorFormat::kBgra8 ||
                 kFormat == ColorFormat::kArgb8)) {
    write_span_packed32<kFormat>(row, count, coverage, colors);
    return;
  }
  constexpr auto kSize = static_cast<size_t>(pixel_size(kFormat));
  while (coverage != 0) {
    const int i = std::countr_zero(coverage);
    coverage &= coverage - 1;
    store_pixel<kFormat, kAllChannels>(row + static_cast<size_t>(i) * kSize, colors, i, mask);
  }
}

void write_nothing(const ColorTarget&, int, int, int, uint64_t, const SpanColors&,
                   const std::array<bool, 4>&) {}

template <ColorFormat kFormat>
ColorSpanWriter writer_for(const std::array<bool, 4>& mask) {
  const bool all = mask[0] && mask[1] && mask[2] && mask[3];
  const bool none = !mask[0] && !mask[1] && !mask[2] && !mask[3];
  if (none) return write_nothing;
  return all ? write_span<kFormat, true> : write_span<kFormat, false>;
}

}  // namespace

ColorSpanWriter color_span_writer(ColorFormat format, const std::array<bool, 4>& mask) {
  switch (format) {
    case ColorFormat::kRgba8:
      return writer_for<ColorFormat::kRgba8>(mask);
    case ColorFormat::kBgra8:
      return writer_for<ColorFormat::kBgra8>(mask);
    case ColorFormat::kArgb8:
      return writer_for<ColorFormat::kArgb8>(mask);
    case ColorFormat::kRgb8:
      return writer_for<ColorFormat::kRgb8>(mask);
    case ColorFormat::kBgr8:
      return writer_for<ColorFormat::kBgr8>(mask);
    case ColorFormat::kRgb565:
      return writer_for<ColorFormat::kRgb565>(mask);
    case ColorFormat::kRgbaFloat:
      return writer_for<ColorFormat::kRgbaFloat>(mask);
    case ColorFormat::kRgba16:
      return writer_for<ColorFormat::kRgba16>(mask);
    case ColorFormat::kRgb16:
      return writer_for<ColorFormat::kRgb16>(mask);
    case ColorFormat::kRgbFloat:
      return writer_for<ColorFormat::kRgbFloat>(mask);
  }
  return write_nothing;
}

std::array<uint8_t, 4> read_unorm8(const ColorTarget& target, int x, int y) {
  const unsigned char* p = pixel_address(target, x, y);
  switch (target.format) {
    case ColorFormat::kBgra8:
      return {p[2], p[1], p[0], p[3]};
    case ColorFormat::kArgb8:
      return {p[1], p[2], p[3], p[0]};
    case ColorFormat::kRgb8:
      return {p[0], p[1], p[2], 255};
    case ColorFormat::kBgr8:
      return {p[2], p[1], p[0], 255};
    default:
      return {p[0], p[1], p[2], p[3]};
  }
}

Vec4 read_color(const ColorTarget& target, int x, int y) {
  const unsigned char* p = pixel_address(target, x, y);
  constexpr float kInverse255 = 1.0f / 255.0f;
  switch (target.format) {
    case ColorFormat::kRgba8:
      return {p[0] * kInverse255, p[1] * kInverse255, p[2] * kInverse255, p[3] * kInverse255};
    case ColorFormat::kBgra8:
      return {p[2] * kInverse255, p[1] * kInverse255, p[0] * kInverse255, p[3] * kInverse255};
    case ColorFormat::kArgb8:
      return {p[1] * kInverse255, p[2] * kInverse255, p[3] * kInverse255, p[0] * kInverse255};
    case ColorFormat::kRgb8:
      return {p[0] * kInverse255, p[1] * kInverse255, p[2] * kInverse255, 1.0f};
    case ColorFormat::kBgr8:
      return {p[2] * kInverse255, p[1] * kInverse255, p[0] * kInverse255, 1.0f};
    case ColorFormat::kRgb565: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      // Times the reciprocal, as Mesa's unpacking (not a division: the
      // float read back differs in the last bit for some values).
      constexpr float k5 = 1.0f / 31.0f, k6 = 1.0f / 63.0f;
      return {static_cast<float>(v >> 11) * k5, static_cast<float>((v >> 5) & 63) * k6,
              static_cast<float>(v & 31) * k5, 1.0f};
    }
    case ColorFormat::kRgbaFloat:
    case ColorFormat::kRgbFloat: {
      float values[4] = {0, 0, 0, 1};
      std::memcpy(values, p, static_cast<size_t>(pixel_size(target.format)));
      return {values[0], values[1], values[2], values[3]};
    }
    case ColorFormat::kRgba16:
    case ColorFormat::kRgb16: {
      uint16_t values[4] = {0, 0, 0, 65535};
      std::memcpy(values, p, static_cast<size_t>(pixel_size(target.format)));
      constexpr float k16 = 1.0f / 65535.0f;
      return {values[0] * k16, values[1] * k16, values[2] * k16, values[3] * k16};
    }
  }
  return {};
}

float read_depth(const DepthTarget& target, int x, int y) {
  if (target.bits == 0 || target.values.empty()) return 0.0f;
  uint32_t v = target.values[static_cast<size_t>(y) * static_cast<size_t>(target.width) +
                             static_cast<size_t>(x)];
  return static_cast<float>(static_cast<double>(v) / static_cast<double>(depth_max(target.bits)));
}

namespace {

// Whether llvmpipe clears with its own clear (the whole buffer, no stored
// channel masked) or, as Mesa's state tracker does for a scissored or
// masked clear, by drawing a quad whose fragments convert the colour as
// any fragment (OSMesa probes: 565 and 16-bit buffers round differently
// on the two paths; a scissor box covering the buffer counts as whole).
bool clears_whole_buffer(const ColorTarget& target, const raster::PixelRect& rect,
                         const std::array<bool, 4>& mask) {
  const std::array<int, 4> bits = color_channel_bits(target.format);
  for (size_t k = 0; k < 4; ++k)
    if (bits[k] > 0 && !mask[k]) return false;
  return rect.x_begin == 0 && rect.y_begin == 0 && rect.x_end == target.width &&
         rect.y_end == target.height;
}

void clear_color_whole(const ColorTarget& target, Vec4 value) {
  // One pixel converted, then copied along the first row, then that row
  // copied to the others.
  store_clear_value(pixel_address(target, 0, 0), target.format, value);
  const auto size = static_cast<size_t>(bytes_per_pixel(target.format));
  const auto width = static_cast<size_t>(target.width);
  unsigned char* first = pixel_address(target, 0, 0);
  for (size_t i = 1; i < width; ++i) std::memcpy(first + i * size, first, size);
  for (int y = 1; y < target.height; ++y)
    std::memcpy(pixel_address(target, 0, y), first, width * size);
}

// The quad path: the fragment stage's span writer over the rectangle.
void clear_color_as_fragments(const ColorTarget& target, const raster::PixelRect& rect, Vec4 value,
                              const std::array<bool, 4>& mask) {
  const ColorSpanWriter write = color_span_writer(target.format, mask);
  SpanColors colors;
  colors.r.fill(value.x), colors.g.fill(value.y), colors.b.fill(value.z), colors.a.fill(value.w);
  for (int y = rect.y_begin; y < rect.y_end; ++y)
    for (int x0 = rect.x_begin; x0 < rect.x_end; x0 += kMaxSpanPixels) {
      const int count = std::min(kMaxSpanPixels, rect.x_end - x0);
      const uint64_t coverage = count >= 64 ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
      write(target, y, x0, count, coverage, colors, mask);
    }
}

}  // namespace

void clear_framebuffer(Framebuffer& framebuffer, const ClearRequest& request) {
  raster::PixelRect rect = raster::intersect(request.rect, framebuffer.bounds());
  if (rect.empty()) return;
  if (request.color && framebuffer.color.pixels) {
    const ColorTarget& target = framebuffer.color;
    if (clears_whole_buffer(target, rect, request.color_mask))
      clear_color_whole(target, request.color_value);
    else
      clear_color_as_fragments(target, rect, request.color_value, request.color_mask);
  }
  DepthTarget& depth = framebuffer.depth;
  if (request.depth && request.depth_mask && depth.bits > 0 && !depth.values.empty()) {
    // Round half to even of z · (2^n − 1) in double: what llvmpipe stores
    // for glClearDepth (OSMesa probe, 1000 values each for 16 and 24 bits,
    // many exact ties: identical; llround differs on the ties).
    const double clamped = std::clamp(request.depth_value, 0.0, 1.0);
    const auto value =
        static_cast<uint32_t>(std::llrint(clamped * static_cast<double>(depth_max(depth.bits))));
    raster::PixelRect depth_rect =
        raster::intersect(rect, raster::pixel_rect_of_size(depth.width, depth.height));
    for (int y = depth_rect.y_begin; y < depth_rect.y_end; ++y)
      std::fill_n(
          depth.values.begin() + static_cast<ptrdiff_t>(y) * depth.width + depth_rect.x_begin,
          depth_rect.x_end - depth_rect.x_begin, value);
  }
  StencilTarget& stencil = framebuffer.stencil;
  if (request.stencil && stencil.bits > 0 && !stencil.values.empty()) {
    const raster::PixelRect stencil_rect =
        raster::intersect(rect, raster::pixel_rect_of_size(stencil.width, stencil.height));
    const auto keep = static_cast<uint8_t>(~request.stencil_mask);
    const auto value = static_cast<uint8_t>(request.stencil_value & request.stencil_mask);
    for (int y = stencil_rect.y_begin; y < stencil_rect.y_end; ++y) {
      uint8_t* row = stencil.values.data() + static_cast<size_t>(y) * stencil.width;
      for (int x = stencil_rect.x_begin; x < stencil_rect.x_end; ++x)
        row[x] = static_cast<uint8_t>((row[x] & keep) | value);
    }
  }
}

}  // namespace candela::pipeline
