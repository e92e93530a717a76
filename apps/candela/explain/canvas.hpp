// A drawing surface for teaching diagrams (not the renderer): filled and
// outlined rectangles, lines, discs, arrows, polygons and bitmap text on an
// RGBA8 image. Coordinates are diagram pixels with y DOWN (row 0 at the top,
// as the PNG is stored); pages that show window coordinates (y up) map them
// through a GridView. Lines are stepped by Candela's own raster/ line
// algorithms, so the diagrams are drawn with the code they explain.
#pragma once

#include <span>
#include <string_view>

#include "core/image.hpp"
#include "core/vec.hpp"

namespace candela::explain {

namespace colors {
inline constexpr Rgba8 kWhite{255, 255, 255, 255};
inline constexpr Rgba8 kPaper{250, 249, 245, 255};
inline constexpr Rgba8 kInk{30, 32, 38, 255};
inline constexpr Rgba8 kMuted{120, 124, 132, 255};
inline constexpr Rgba8 kGridLine{212, 214, 220, 255};
inline constexpr Rgba8 kPanel{238, 239, 243, 255};
inline constexpr Rgba8 kBlue{38, 110, 210, 255};
inline constexpr Rgba8 kLightBlue{170, 200, 245, 255};
inline constexpr Rgba8 kRed{215, 48, 39, 255};
inline constexpr Rgba8 kLightRed{250, 190, 180, 255};
inline constexpr Rgba8 kGreen{26, 150, 65, 255};
inline constexpr Rgba8 kLightGreen{180, 230, 180, 255};
inline constexpr Rgba8 kOrange{240, 140, 20, 255};
inline constexpr Rgba8 kPurple{120, 70, 170, 255};
inline constexpr Rgba8 kYellow{250, 220, 90, 255};
}  // namespace colors

enum class Align { kLeft, kCenter, kRight };

class Canvas {
 public:
  Canvas(int width, int height, Rgba8 background = colors::kWhite);

  int width() const { return image_.width(); }
  int height() const { return image_.height(); }
  const ImageRgba8& image() const { return image_; }
  ImageRgba8 take_image() { return std::move(image_); }

  // Single pixels; blend() mixes `color` over the pixel by `coverage` in [0, 1].
  void plot(int x, int y, Rgba8 color) { image_.set_clipped(x, y, color); }
  void blend(int x, int y, Rgba8 color, float coverage);

  void fill_rect(int x, int y, int width, int height, Rgba8 color);
  void stroke_rect(int x, int y, int width, int height, Rgba8 color, int thickness = 1);

  // Aliased line between the pixels containing `from` and `to`, stepped by
  // raster/bresenham, `thickness` pixels wide (a square brush).
  void line(Vec2 from, Vec2 to, Rgba8 color, int thickness = 1);
  // Antialiased one-pixel line stepped by raster/wu_line (pixel centres at +0.5).
  void smooth_line(Vec2 from, Vec2 to, Rgba8 color);
  void dashed_line(Vec2 from, Vec2 to, Rgba8 color, int thickness = 1, float dash = 6,
                   float gap = 4);
  // A line with a filled triangular head at `to`.
  void arrow(Vec2 from, Vec2 to, Rgba8 color, int thickness = 1, float head = 8);

  // Antialiased filled disc and ring (circle outline) centred at `centre`.
  void disc(Vec2 centre, float radius, Rgba8 color);
  void ring(Vec2 centre, float radius, Rgba8 color, float thickness = 1);

  // Filled polygon (even-odd, antialiased by 4×4 subsamples through
  // raster/polygon_fill), with `opacity` in [0, 1] for overlays.
  void fill_polygon(std::span<const Vec2> points, Rgba8 color, float opacity = 1);
  void stroke_polygon(std::span<const Vec2> points, Rgba8 color, int thickness = 1);

  // Bitmap text: `y` is the top of the line; `scale` multiplies the 5×7 glyphs.
  // '\n' starts a new line. Returns the width drawn.
  int text(int x, int y, std::string_view text, Rgba8 color, int scale = 1,
           Align align = Align::kLeft);
  static int text_width(std::string_view text, int scale = 1);
  static int text_height(std::string_view text, int scale = 1);

  // Copies `source` with its top-left corner at (x, y), scaled up by an
  // integer factor (nearest neighbour, so pixels stay crisp).
  void blit(const ImageRgba8& source, int x, int y, int scale = 1);

 private:
  void brush(int x, int y, Rgba8 color, int thickness);

  ImageRgba8 image_;
};

// Maps a window-coordinate pixel grid (x right, y up, cells of `cell`
// diagram pixels) onto a canvas area whose top-left corner is (left, top).
// Column 0 shows window pixel x = first_x, row 0 (the bottom) y = first_y.
struct GridView {
  int left = 0, top = 0;
  int columns = 1, rows = 1;
  int cell = 16;
  int first_x = 0, first_y = 0;

  // Diagram position of window point (x, y).
  Vec2 to_canvas(Vec2 window) const {
    return {static_cast<float>(left) +
                (window.x - static_cast<float>(first_x)) * static_cast<float>(cell),
            static_cast<float>(top) +
                (static_cast<float>(rows + first_y) - window.y) * static_cast<float>(cell)};
  }
  // Diagram position of the centre of window pixel (x, y).
  Vec2 centre(int x, int y) const {
    return to_canvas({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
  }
  // Top-left diagram corner of the cell of window pixel (x, y).
  Vec2i cell_corner(int x, int y) const {
    return {left + (x - first_x) * cell, top + (rows - 1 - (y - first_y)) * cell};
  }
  bool contains(int x, int y) const {
    return x >= first_x && y >= first_y && x < first_x + columns && y < first_y + rows;
  }
  int width() const { return columns * cell; }
  int height() const { return rows * cell; }
};

// Draws the grid lines and, every `label_every` cells, the coordinate labels.
void draw_grid(Canvas& canvas, const GridView& grid, int label_every = 1);
// Fills the cell of window pixel (x, y).
void fill_cell(Canvas& canvas, const GridView& grid, int x, int y, Rgba8 color, int inset = 1);

// Mixes two colours: t = 0 gives a, t = 1 gives b.
Rgba8 mix(Rgba8 a, Rgba8 b, float t);

}  // namespace candela::explain
