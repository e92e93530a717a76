#include "explain/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "explain/font.hpp"
#include "raster/bresenham.hpp"
#include "raster/polygon_fill.hpp"
#include "raster/wu_line.hpp"

namespace candela::explain {
namespace {

// Lines may reach a little outside the image (thick brushes); the walk is
// bounded to this margin so off-canvas lines cost nothing.
constexpr int kBrushMargin = 16;

// Float diagram coordinates to the pixel containing them, clamped far
// outside any canvas so the int conversion is defined for every finite input.
Vec2i pixel_of(Vec2 p) {
  auto to_int = [](float v) {
    return static_cast<int32_t>(std::clamp(std::floor(v), -1e8f, 1e8f));
  };
  return {to_int(p.x), to_int(p.y)};
}

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

Rgba8 mix(Rgba8 a, Rgba8 b, float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  auto channel = [t](uint8_t u, uint8_t v) {
    return static_cast<uint8_t>(
        std::lround(static_cast<float>(u) * (1 - t) + static_cast<float>(v) * t));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b), channel(a.a, b.a)};
}

Canvas::Canvas(int width, int height, Rgba8 background) : image_(width, height, background) {}

void Canvas::blend(int x, int y, Rgba8 color, float coverage) {
  if (!image_.contains(x, y) || !(coverage > 0)) return;
  Rgba8& pixel = image_.at(x, y);
  pixel = mix(pixel, color, coverage * static_cast<float>(color.a) / 255.0f);
  pixel.a = 255;
}

void Canvas::fill_rect(int x, int y, int width, int height, Rgba8 color) {
  int x0 = std::max(x, 0), y0 = std::max(y, 0);
  int x1 = std::min(x + width, image_.width()), y1 = std::min(y + height, image_.height());
  for (int row = y0; row < y1; ++row)
    for (int column = x0; column < x1; ++column) image_.at(column, row) = color;
}

void Canvas::stroke_rect(int x, int y, int width, int height, Rgba8 color, int thickness) {
  fill_rect(x, y, width, thickness, color);
  fill_rect(x, y + height - thickness, width, thickness, color);
  fill_rect(x, y, thickness, height, color);
  fill_rect(x + width - thickness, y, thickness, height, color);
}

void Canvas::brush(int x, int y, Rgba8 color, int thickness) {
  int half = (thickness - 1) / 2;
  fill_rect(x - half, y - half, thickness, thickness, color);
}

void Canvas::line(Vec2 from, Vec2 to, Rgba8 color, int thickness) {
  if (!finite(from) || !finite(to)) return;
  thickness = std::clamp(thickness, 1, kBrushMargin);
  raster::PixelRect bounds{-kBrushMargin, -kBrushMargin, width() + kBrushMargin,
                           height() + kBrushMargin};
  raster::draw_line_bresenham(pixel_of(from), pixel_of(to), bounds,
                              [&](int32_t x, int32_t y) { brush(x, y, color, thickness); });
}

void Canvas::smooth_line(Vec2 from, Vec2 to, Rgba8 color) {
  raster::draw_line_wu(from, to, raster::pixel_rect_of_size(width(), height()),
                       [&](int32_t x, int32_t y, float coverage) { blend(x, y, color, coverage); });
}

void Canvas::dashed_line(Vec2 from, Vec2 to, Rgba8 color, int thickness, float dash, float gap) {
  float dx = to.x - from.x, dy = to.y - from.y;
  float length = std::sqrt(dx * dx + dy * dy);
  if (!(length > 0) || !std::isfinite(length) || !(dash > 0) || !(gap >= 0)) return;
  for (float start = 0; start < length; start += dash + gap) {
    float end = std::min(start + dash, length);
    line({from.x + dx * start / length, from.y + dy * start / length},
         {from.x + dx * end / length, from.y + dy * end / length}, color, thickness);
  }
}

void Canvas::arrow(Vec2 from, Vec2 to, Rgba8 color, int thickness, float head) {
  float dx = to.x - from.x, dy = to.y - from.y;
  float length = std::sqrt(dx * dx + dy * dy);
  if (!(length > 0) || !std::isfinite(length)) return;
  float ux = dx / length, uy = dy / length;
  Vec2 base{to.x - ux * head, to.y - uy * head};
  line(from, base, color, thickness);
  Vec2 tip[3] = {to,
                 {base.x - uy * head * 0.5f, base.y + ux * head * 0.5f},
                 {base.x + uy * head * 0.5f, base.y - ux * head * 0.5f}};
  fill_polygon(tip, color);
}

void Canvas::disc(Vec2 centre, float radius, Rgba8 color) {
  if (!finite(centre) || !(radius > 0) || radius > 1e4f) return;
  int x0 = static_cast<int>(std::floor(centre.x - radius - 1));
  int x1 = static_cast<int>(std::ceil(centre.x + radius + 1));
  int y0 = static_cast<int>(std::floor(centre.y - radius - 1));
  int y1 = static_cast<int>(std::ceil(centre.y + radius + 1));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      float distance = std::hypot(static_cast<float>(x) + 0.5f - centre.x,
                                  static_cast<float>(y) + 0.5f - centre.y);
      blend(x, y, color, std::clamp(radius + 0.5f - distance, 0.0f, 1.0f));
    }
}

void Canvas::ring(Vec2 centre, float radius, Rgba8 color, float thickness) {
  if (!finite(centre) || !(radius > 0) || radius > 1e4f) return;
  float outer = radius + thickness * 0.5f;
  int x0 = static_cast<int>(std::floor(centre.x - outer - 1));
  int x1 = static_cast<int>(std::ceil(centre.x + outer + 1));
  int y0 = static_cast<int>(std::floor(centre.y - outer - 1));
  int y1 = static_cast<int>(std::ceil(centre.y + outer + 1));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      float distance = std::hypot(static_cast<float>(x) + 0.5f - centre.x,
                                  static_cast<float>(y) + 0.5f - centre.y);
      float from_edge = std::fabs(distance - radius);
      blend(x, y, color, std::clamp(thickness * 0.5f + 0.5f - from_edge, 0.0f, 1.0f));
    }
}

void Canvas::fill_polygon(std::span<const Vec2> points, Rgba8 color, float opacity) {
  // Scan-converted by raster/polygon_fill at kSubsamples × kSubsamples per
  // pixel, over the polygon's bounding box; the count of covered subsamples
  // is the pixel's coverage.
  constexpr int kSubsamples = 4;
  if (points.size() < 3) return;
  float min_x = points[0].x, max_x = points[0].x, min_y = points[0].y, max_y = points[0].y;
  for (Vec2 p : points) {
    if (!finite(p)) return;
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  int x0 = std::max(0, static_cast<int>(std::floor(min_x)));
  int y0 = std::max(0, static_cast<int>(std::floor(min_y)));
  int x1 = std::min(width(), static_cast<int>(std::ceil(max_x)) + 1);
  int y1 = std::min(height(), static_cast<int>(std::ceil(max_y)) + 1);
  if (x0 >= x1 || y0 >= y1) return;
  int box_width = x1 - x0;
  std::vector<Vec2> scaled;
  scaled.reserve(points.size());
  for (Vec2 p : points)
    scaled.push_back({(p.x - static_cast<float>(x0)) * kSubsamples,
                      (p.y - static_cast<float>(y0)) * kSubsamples});
  raster::PixelRect rect{0, 0, box_width * kSubsamples, (y1 - y0) * kSubsamples};
  std::vector<int> covered(static_cast<size_t>(box_width) * static_cast<size_t>(y1 - y0), 0);
  auto cell = [&](int x, int y) -> int& {
    return covered[static_cast<size_t>(y) * static_cast<size_t>(box_width) +
                   static_cast<size_t>(x)];
  };
  raster::fill_polygon(std::span<const Vec2>(scaled), raster::FillRule::kEvenOdd, rect,
                       [&](int y, int x_begin, int x_end) {
                         for (int x = x_begin; x < x_end; ++x)
                           ++cell(x / kSubsamples, y / kSubsamples);
                       });
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (int count = cell(x - x0, y - y0); count > 0)
        blend(x, y, color, opacity * static_cast<float>(count) / (kSubsamples * kSubsamples));
}

void Canvas::stroke_polygon(std::span<const Vec2> points, Rgba8 color, int thickness) {
  for (size_t i = 0; i < points.size(); ++i)
    line(points[i], points[(i + 1) % points.size()], color, thickness);
}

int Canvas::text_width(std::string_view text, int scale) {
  size_t widest = 0, current = 0;
  for (char c : text) {
    current = c == '\n' ? 0 : current + 1;
    widest = std::max(widest, current);
  }
  if (widest == 0) return 0;
  return (static_cast<int>(widest) * kGlyphAdvance - 1) * scale;
}

int Canvas::text_height(std::string_view text, int scale) {
  int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return ((lines - 1) * kLineHeight + kGlyphHeight) * scale;
}

int Canvas::text(int x, int y, std::string_view text, Rgba8 color, int scale, Align align) {
  scale = std::clamp(scale, 1, 64);
  int widest = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line_text = text.substr(start, end - start);
    int line_width = text_width(line_text, scale);
    widest = std::max(widest, line_width);
    int left = align == Align::kLeft     ? x
               : align == Align::kCenter ? x - line_width / 2
                                         : x - line_width;
    for (size_t i = 0; i < line_text.size(); ++i)
      for (int row = 0; row < kGlyphHeight; ++row)
        for (int column = 0; column < kGlyphWidth; ++column)
          if (glyph_pixel(line_text[i], column, row))
            fill_rect(left + (static_cast<int>(i) * kGlyphAdvance + column) * scale,
                      y + row * scale, scale, scale, color);
    y += kLineHeight * scale;
    start = end + 1;
  }
  return widest;
}

void Canvas::blit(const ImageRgba8& source, int x, int y, int scale) {
  scale = std::max(scale, 1);
  for (int row = 0; row < source.height(); ++row)
    for (int column = 0; column < source.width(); ++column)
      fill_rect(x + column * scale, y + row * scale, scale, scale, source.at(column, row));
}

void draw_grid(Canvas& canvas, const GridView& grid, int label_every) {
  for (int i = 0; i <= grid.columns; ++i)
    canvas.fill_rect(grid.left + i * grid.cell, grid.top, 1, grid.height() + 1, colors::kGridLine);
  for (int j = 0; j <= grid.rows; ++j)
    canvas.fill_rect(grid.left, grid.top + j * grid.cell, grid.width() + 1, 1, colors::kGridLine);
  if (label_every <= 0) return;
  for (int i = 0; i < grid.columns; i += label_every)
    canvas.text(grid.left + i * grid.cell + grid.cell / 2, grid.top + grid.height() + 4,
                std::to_string(grid.first_x + i), colors::kMuted, 1, Align::kCenter);
  for (int j = 0; j < grid.rows; j += label_every)
    canvas.text(grid.left - 4, grid.top + (grid.rows - 1 - j) * grid.cell + grid.cell / 2 - 3,
                std::to_string(grid.first_y + j), colors::kMuted, 1, Align::kRight);
}

void fill_cell(Canvas& canvas, const GridView& grid, int x, int y, Rgba8 color, int inset) {
  if (!grid.contains(x, y)) return;
  Vec2i corner = grid.cell_corner(x, y);
  canvas.fill_rect(corner.x + inset, corner.y + inset, grid.cell - 2 * inset + 1,
                   grid.cell - 2 * inset + 1, color);
}

}  // namespace candela::explain
