// The demo: four labelled panels, each drawn by the raster/ algorithms
// themselves: line clipping (Cohen-Sutherland and Liang-Barsky agree),
// Bresenham vs Wu, a star under both fill rules, and z-buffer vs painter's.
#include "demo/demo.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "cli_output.hpp"
#include "explain/canvas.hpp"
#include "explain/hidden_surface_scene.hpp"
#include "explain/layout.hpp"
#include "raster/bresenham.hpp"
#include "raster/clip2d.hpp"
#include "raster/polygon_fill.hpp"
#include "raster/wu_line.hpp"

namespace candela::demo {
namespace {

using explain::Align;
using explain::Canvas;
namespace colors = explain::colors;

constexpr int kPanelWidth = 570, kPanelHeight = 340;

// Segments through and around a window, clipped both ways: the picture
// shows the Cohen-Sutherland result, with Liang-Barsky's as a thin overlay.
void clipping_panel(Canvas& canvas, int x, int y) {
  int top = explain::draw_panel(canvas, x, y, kPanelWidth, kPanelHeight,
                                "Line clipping: Cohen-Sutherland (thick) and Liang-Barsky (thin)");
  raster::ClipWindow window{160, 60, 410, 250};
  auto map = [&](Vec2 p) {
    return Vec2{static_cast<float>(x) + p.x, static_cast<float>(top) + 290 - p.y};
  };
  canvas.fill_rect(static_cast<int>(map({160, 250}).x), static_cast<int>(map({160, 250}).y), 250,
                   190, colors::kWhite);
  canvas.stroke_rect(static_cast<int>(map({160, 250}).x), static_cast<int>(map({160, 250}).y), 251,
                     191, colors::kInk, 2);
  for (int i = 0; i < 14; ++i) {
    double angle = 0.45 * i;
    Vec2 centre{285.0f + 150.0f * static_cast<float>(std::cos(angle * 1.7)),
                155.0f + 40.0f * static_cast<float>(std::sin(angle))};
    Vec2 a{centre.x - 260 * static_cast<float>(std::cos(angle)),
           centre.y - 200 * static_cast<float>(std::sin(angle))};
    Vec2 b{centre.x + 260 * static_cast<float>(std::cos(angle)),
           centre.y + 200 * static_cast<float>(std::sin(angle))};
    // The unclipped line, itself clipped to the panel (by Liang-Barsky).
    if (auto shown = raster::clip_line_liang_barsky({a, b}, {0, 0, kPanelWidth - 1, 290}))
      canvas.dashed_line(map(shown->p0), map(shown->p1), colors::kMuted, 1);
    if (auto cs = raster::clip_line_cohen_sutherland({a, b}, window))
      canvas.line(map(cs->p0), map(cs->p1), colors::kGreen, 4);
    if (auto lb = raster::clip_line_liang_barsky({a, b}, window))
      canvas.line(map(lb->p0), map(lb->p1), colors::kInk, 1);
  }
}

// The same fan of lines stepped by Bresenham (left) and Wu (right), in a
// small pixel image enlarged so the pixels show.
void lines_panel(Canvas& canvas, int x, int y) {
  int top = explain::draw_panel(canvas, x, y, kPanelWidth, kPanelHeight,
                                "Bresenham (aliased) vs Wu (antialiased), pixels enlarged 4x");
  constexpr int kSize = 64, kZoom = 4;
  ImageRgba8 aliased(kSize, kSize, colors::kWhite), smooth(kSize, kSize, colors::kWhite);
  raster::PixelRect bounds = raster::pixel_rect_of_size(kSize, kSize);
  for (int i = 0; i < 9; ++i) {
    double angle = 0.18 * i;
    Vec2i end{2 + static_cast<int>(58 * std::cos(angle)),
              2 + static_cast<int>(58 * std::sin(angle))};
    raster::draw_line_bresenham({2, 2}, end, bounds, [&](int32_t px, int32_t py) {
      aliased.at(px, kSize - 1 - py) = colors::kInk;
    });
    raster::draw_line_wu({2.5f, 2.5f},
                         {static_cast<float>(end.x) + 0.5f, static_cast<float>(end.y) + 0.5f},
                         bounds, [&](int32_t px, int32_t py, float coverage) {
                           Rgba8& pixel = smooth.at(px, kSize - 1 - py);
                           pixel = explain::mix(pixel, colors::kInk, coverage);
                         });
  }
  canvas.blit(aliased, x + 20, top + 6, kZoom);
  canvas.blit(smooth, x + 40 + kSize * kZoom, top + 6, kZoom);
}

// A five-pointed star filled by the scan converter under each rule.
void fill_panel(Canvas& canvas, int x, int y) {
  int top = explain::draw_panel(canvas, x, y, kPanelWidth, kPanelHeight,
                                "Scan conversion of a star: even-odd (left) and non-zero (right)");
  constexpr int kSize = 56, kZoom = 4;
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) {
    double angle = 1.5707963 + i * 2.5132741;  // 144 degrees: every second point of a pentagon
    star.push_back({28 + 26 * static_cast<float>(std::cos(angle)),
                    27 + 26 * static_cast<float>(std::sin(angle))});
  }
  raster::FillRule rules[2] = {raster::FillRule::kEvenOdd, raster::FillRule::kNonZero};
  Rgba8 fills[2] = {colors::kBlue, colors::kGreen};
  for (int r = 0; r < 2; ++r) {
    ImageRgba8 image(kSize, kSize, colors::kWhite);
    raster::fill_polygon(std::span<const Vec2>(star), rules[r], {0, 0, kSize, kSize},
                         [&](int row, int x_begin, int x_end) {
                           for (int px = x_begin; px < x_end; ++px)
                             image.at(px, kSize - 1 - row) = fills[r];
                         });
    canvas.blit(image, x + 30 + r * (kSize * kZoom + 40), top + 10, kZoom);
  }
}

void hidden_surface_panel(Canvas& canvas, int x, int y) {
  int top =
      explain::draw_panel(canvas, x, y, kPanelWidth, kPanelHeight,
                          "Painter's algorithm (left) fails where the z-buffer (right) does not");
  explain::HiddenSurfaceImages images = explain::render_hidden_surface_scene(colors::kWhite);
  constexpr int kShownWidth = 265, kShownHeight = 166;  // the 160x100 scene enlarged 1.66x
  canvas.blit(
      cli::fit_image(flipped_vertically(images.painter), kShownWidth, kShownHeight, colors::kWhite),
      x + 12, top + 6);
  canvas.blit(
      cli::fit_image(flipped_vertically(images.zbuffer), kShownWidth, kShownHeight, colors::kWhite),
      x + 24 + kShownWidth, top + 6);
  canvas.text(x + 12, top + kShownHeight + 16,
              "Three bars overlap in a cycle and two triangles pierce each other:\n"
              "no order of whole polygons draws them right. Newell's tests report\n" +
                  std::to_string(images.sort.conflicts.size()) +
                  " conflicts; the z-buffer resolves depth per pixel.",
              colors::kInk, 1);
}

}  // namespace

ImageRgba8 render_demo() {
  Canvas canvas(1200, 820, kDemoBackground);
  canvas.text(600, 14, "Candela: the raster algorithms", colors::kInk, 3, Align::kCenter);
  canvas.text(600, 46,
              "every pixel below comes from src/raster (clip2d, bresenham, wu_line, "
              "polygon_fill, painter, depth)",
              colors::kMuted, 1, Align::kCenter);
  clipping_panel(canvas, 20, 70);
  lines_panel(canvas, 610, 70);
  fill_panel(canvas, 20, 430);
  hidden_surface_panel(canvas, 610, 430);
  return canvas.take_image();
}

}  // namespace candela::demo
