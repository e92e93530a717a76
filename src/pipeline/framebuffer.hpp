// The framebuffer the pipeline draws into: a colour buffer that belongs to
// the caller (OSMesa renders straight into the application's memory) and a
// depth buffer that belongs to the context.
//
// Consumes: the caller's pixel memory and its layout.
// Produces: pixel reads and writes in window coordinates (x right, y up,
// (0, 0) the bottom-left pixel), whatever the memory layout.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::pipeline {

// The colour layouts OSMesa offers (OSMESA_RGBA … OSMESA_RGB_565, with
// GL_UNSIGNED_BYTE, or RGBA with GL_FLOAT).
enum class ColorFormat : uint8_t { kRgba8, kBgra8, kArgb8, kRgb8, kBgr8, kRgb565, kRgbaFloat };

int bytes_per_pixel(ColorFormat format);

struct ColorTarget {
  void* pixels = nullptr;  // not owned
  int width = 0, height = 0;
  int row_length = 0;  // in pixels, >= width (OSMESA_ROW_LENGTH; 0 means width)
  bool y_up = true;    // OSMESA_Y_UP: row 0 of memory is the bottom row
  ColorFormat format = ColorFormat::kRgba8;
};

struct DepthTarget {
  std::vector<uint32_t> values;  // width × height, row 0 = bottom; unorm of `bits` bits
  int width = 0, height = 0;
  int bits = 0;  // 0 = no depth buffer; 16, 24 or 32
};

struct Framebuffer {
  ColorTarget color;
  DepthTarget depth;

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
  raster::PixelRect rect;  // window coordinates, already intersected with the buffer
};

void clear_framebuffer(Framebuffer& framebuffer, const ClearRequest& request);

// Reads one pixel as float RGBA (window coordinates; must be inside).
Vec4 read_color(const ColorTarget& target, int x, int y);
// Depth in [0, 1] (window coordinates; must be inside; 0 bits reads 0).
float read_depth(const DepthTarget& target, int x, int y);

}  // namespace candela::pipeline
