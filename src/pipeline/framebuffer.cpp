#include "pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/image.hpp"

namespace candela::pipeline {

int bytes_per_pixel(ColorFormat format) {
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
  }
  return 4;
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

// RGB565 channel quantisation, rounding to nearest (as Mesa's packers).
uint16_t pack_565(Vec4 c) {
  auto q = [](float v, int max) {
    return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * static_cast<float>(max)));
  };
  return static_cast<uint16_t>((q(c.x, 31) << 11) | (q(c.y, 63) << 5) | q(c.z, 31));
}

void write_color(const ColorTarget& target, int x, int y, Vec4 c, const std::array<bool, 4>& mask) {
  unsigned char* p = pixel_address(target, x, y);
  Rgba8 v = to_rgba8(c);
  auto put = [&](int byte, uint8_t value, int channel) {
    if (mask[static_cast<size_t>(channel)]) p[byte] = value;
  };
  switch (target.format) {
    case ColorFormat::kRgba8:
      put(0, v.r, 0), put(1, v.g, 1), put(2, v.b, 2), put(3, v.a, 3);
      break;
    case ColorFormat::kBgra8:
      put(0, v.b, 2), put(1, v.g, 1), put(2, v.r, 0), put(3, v.a, 3);
      break;
    case ColorFormat::kArgb8:
      put(0, v.a, 3), put(1, v.r, 0), put(2, v.g, 1), put(3, v.b, 2);
      break;
    case ColorFormat::kRgb8:
      put(0, v.r, 0), put(1, v.g, 1), put(2, v.b, 2);
      break;
    case ColorFormat::kBgr8:
      put(0, v.b, 2), put(1, v.g, 1), put(2, v.r, 0);
      break;
    case ColorFormat::kRgb565: {
      uint16_t old_value;
      std::memcpy(&old_value, p, 2);
      uint16_t new_value = pack_565(c);
      uint16_t keep = static_cast<uint16_t>((mask[0] ? 0 : 0xF800) | (mask[1] ? 0 : 0x07E0) |
                                            (mask[2] ? 0 : 0x001F));
      uint16_t merged = static_cast<uint16_t>((old_value & keep) | (new_value & ~keep));
      std::memcpy(p, &merged, 2);
      break;
    }
    case ColorFormat::kRgbaFloat: {
      float values[4] = {c.x, c.y, c.z, c.w};
      for (int i = 0; i < 4; ++i)
        if (mask[static_cast<size_t>(i)]) std::memcpy(p + 4 * i, &values[i], 4);
      break;
    }
  }
}

uint32_t depth_max(int bits) {
  return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u;
}

}  // namespace

Vec4 read_color(const ColorTarget& target, int x, int y) {
  const unsigned char* p = pixel_address(target, x, y);
  constexpr float k = 1.0f / 255.0f;
  switch (target.format) {
    case ColorFormat::kRgba8:
      return {p[0] * k, p[1] * k, p[2] * k, p[3] * k};
    case ColorFormat::kBgra8:
      return {p[2] * k, p[1] * k, p[0] * k, p[3] * k};
    case ColorFormat::kArgb8:
      return {p[1] * k, p[2] * k, p[3] * k, p[0] * k};
    case ColorFormat::kRgb8:
      return {p[0] * k, p[1] * k, p[2] * k, 1.0f};
    case ColorFormat::kBgr8:
      return {p[2] * k, p[1] * k, p[0] * k, 1.0f};
    case ColorFormat::kRgb565: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return {static_cast<float>(v >> 11) / 31.0f, static_cast<float>((v >> 5) & 63) / 63.0f,
              static_cast<float>(v & 31) / 31.0f, 1.0f};
    }
    case ColorFormat::kRgbaFloat: {
      float values[4];
      std::memcpy(values, p, 16);
      return {values[0], values[1], values[2], values[3]};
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

void clear_framebuffer(Framebuffer& framebuffer, const ClearRequest& request) {
  raster::PixelRect rect = raster::intersect(request.rect, framebuffer.bounds());
  if (rect.empty()) return;
  if (request.color && framebuffer.color.pixels) {
    for (int y = rect.y_begin; y < rect.y_end; ++y)
      for (int x = rect.x_begin; x < rect.x_end; ++x)
        write_color(framebuffer.color, x, y, request.color_value, request.color_mask);
  }
  DepthTarget& depth = framebuffer.depth;
  if (request.depth && request.depth_mask && depth.bits > 0 && !depth.values.empty()) {
    double clamped = std::clamp(request.depth_value, 0.0, 1.0);
    auto value =
        static_cast<uint32_t>(std::llround(clamped * static_cast<double>(depth_max(depth.bits))));
    raster::PixelRect depth_rect =
        raster::intersect(rect, raster::pixel_rect_of_size(depth.width, depth.height));
    for (int y = depth_rect.y_begin; y < depth_rect.y_end; ++y)
      std::fill_n(
          depth.values.begin() + static_cast<ptrdiff_t>(y) * depth.width + depth_rect.x_begin,
          depth_rect.x_end - depth_rect.x_begin, value);
  }
}

}  // namespace candela::pipeline
