// glBitmap (spec 1.5 §3.7): a rectangle of bits drawn at the current raster
// position, each set bit one fragment with the raster colour, depth and
// texture coordinates; then the raster position moves by (xmove, ymove).
// Bitmap fonts (GLUT's glutBitmapCharacter) are made of these calls.
//
// The fragments go through the one rasterizer: every run of set bits in a
// row becomes an axis-aligned window-space rectangle whose edges lie on
// pixel boundaries, so it covers exactly the run's pixel centres, drawn with
// make_window_space_draw_state (the context's per-fragment state, no
// transformation). So scissor, depth test, masks and, as they land, the
// other per-fragment operations apply to bitmaps as to any primitive.
#include <cmath>
#include <memory>
#include <vector>

#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/render_mode.hpp"

namespace candela::gl {
namespace {

// A bitmap unpacked from client memory: one byte per pixel, rows bottom
// (the first in memory) to top.
struct Bitmap {
  int width = 0, height = 0;
  bool too_large = false;
  std::vector<uint8_t> bits;
  bool bit(int column, int row) const {
    return bits[static_cast<size_t>(row) * static_cast<size_t>(width) +
                static_cast<size_t>(column)] != 0;
  }
};

// Larger bitmaps record GL_OUT_OF_MEMORY instead of allocating without
// bound (64 Mi pixels: 16384 × 4096, far beyond any framebuffer's need).
constexpr int64_t kMaxBitmapPixels = int64_t{1} << 26;

// Unpacked when the command is issued, with that moment's unpack modes, so
// a display list holds the bits (spec §5.4).
std::shared_ptr<const Bitmap> unpack_bitmap(GLsizei width, GLsizei height, const GLubyte* data,
                                            const PixelStoreModes& modes) {
  auto bitmap = std::make_shared<Bitmap>();
  if (!data || width <= 0 || height <= 0) return bitmap;
  if (int64_t{width} * height > kMaxBitmapPixels) {
    bitmap->too_large = true;
    return bitmap;
  }
  bitmap->width = width;
  bitmap->height = height;
  bitmap->bits.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int row = 0; row < height; ++row)
    for (int column = 0; column < width; ++column) {
      const BitAddress a = bitmap_address(modes, width, row, column);
      bitmap->bits[static_cast<size_t>(row) * static_cast<size_t>(width) +
                   static_cast<size_t>(column)] = (data[a.byte] >> a.bit) & 1u;
    }
  return bitmap;
}

// Mesa's glBitmap adds this to the raster position before taking the floor
// (main/drawpix.c), so a position a rounding error below an integer does
// not move the bitmap a whole pixel; we match it.
constexpr double kPositionEpsilon = 0.0001;

// The window-space rectangles of the set bits, lower-left pixel (x0, y0),
// cut to the framebuffer (so no coordinate is ever huge).
void append_bit_runs(const Bitmap& bitmap, int64_t x0, int64_t y0, int width, int height,
                     const pipeline::VertexInput& prototype,
                     std::vector<pipeline::VertexInput>& quads) {
  auto vertex = [&](int64_t x, int64_t y) {
    pipeline::VertexInput v = prototype;
    v.position.x = static_cast<float>(x);
    v.position.y = static_cast<float>(y);
    return v;
  };
  for (int row = 0; row < bitmap.height; ++row) {
    const int64_t y = y0 + row;
    if (y < 0 || y >= height) continue;
    for (int column = 0; column < bitmap.width;) {
      if (!bitmap.bit(column, row)) {
        ++column;
        continue;
      }
      int end = column;
      while (end < bitmap.width && bitmap.bit(end, row)) ++end;
      const int64_t left = std::max<int64_t>(x0 + column, 0);
      const int64_t right = std::min<int64_t>(x0 + end, width);
      if (left < right) {
        quads.push_back(vertex(left, y));
        quads.push_back(vertex(right, y));
        quads.push_back(vertex(right, y + 1));
        quads.push_back(vertex(left, y + 1));
      }
      column = end;
    }
  }
}

void draw_bitmap_fragments(Context& c, const Bitmap& bitmap, float xorig, float yorig) {
  const CurrentState& current = c.state.current;
  const double x = std::floor(double{current.raster_position.x} - xorig + kPositionEpsilon);
  const double y = std::floor(double{current.raster_position.y} - yorig + kPositionEpsilon);
  const int width = c.framebuffer.width(), height = c.framebuffer.height();
  // Entirely outside the framebuffer (also NaN): no fragment.
  if (!(x < width && y < height && x + bitmap.width > 0 && y + bitmap.height > 0)) return;
  pipeline::VertexInput prototype;
  prototype.position = {0, 0, current.raster_position.z, 1};
  prototype.color = current.raster_color;
  prototype.texcoords = current.raster_texcoords;
  prototype.fog_coord = current.raster_distance;
  std::vector<pipeline::VertexInput> quads;
  append_bit_runs(bitmap, static_cast<int64_t>(x), static_cast<int64_t>(y), width, height,
                  prototype, quads);
  if (quads.empty()) return;
  c.pipeline.draw(make_window_space_draw_state(c), pipeline::Primitive::kQuads, quads,
                  c.framebuffer);
}

void bitmap(Context& c, GLsizei width, GLsizei height, float xorig, float yorig, float xmove,
            float ymove, const Bitmap& bits) {
  if (reject_inside_begin_end(c)) return;
  if (width < 0 || height < 0) return record_error(c, GL_INVALID_VALUE);
  CurrentState& current = c.state.current;
  if (!current.raster_position_valid) return;  // ignored, the position stays (§3.7)
  if (bits.too_large) return record_error(c, GL_OUT_OF_MEMORY);
  // Selection and feedback draw nothing; the position still moves (§5.2, §5.3).
  if (!capture_pixel_command(c, GL_BITMAP_TOKEN) && !bits.bits.empty())
    draw_bitmap_fragments(c, bits, xorig, yorig);
  current.raster_position.x += xmove;
  current.raster_position.y += ymove;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
              GLfloat ymove, const GLubyte* data) {
  Context* context = entry_context();
  if (!context) return;
  std::shared_ptr<const Bitmap> bits =
      unpack_bitmap(width, height, data, context->client.pixel_store.unpack);
  submit([=](Context& c) { bitmap(c, width, height, xorig, yorig, xmove, ymove, *bits); });
}

}  // extern "C"
