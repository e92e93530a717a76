// Throughput of the line drawers and the display stage (src/raster/
// bresenham, wu_line, display). Prints one JSON object per line, as
// DESIGN.md asks of every benchmark.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "core/image.hpp"
#include "json_lines.hpp"
#include "raster/bresenham.hpp"
#include "raster/display.hpp"
#include "raster/wu_line.hpp"

namespace {

using candela::Vec2;
using candela::Vec2i;
using Clock = std::chrono::steady_clock;

void report(const char* bench, const char* metric, double value, const char* unit) {
  candela::bench::print_json_line(bench, "candela", metric, value, unit);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main() {
  namespace raster = candela::raster;
  constexpr int kSize = 1024;
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int32_t> coord(-kSize / 2, kSize + kSize / 2);
  std::vector<Vec2i> ends(20000);
  for (Vec2i& p : ends) p = {coord(rng), coord(rng)};
  candela::Image<uint8_t> canvas(kSize, kSize);
  const raster::PixelRect bounds = raster::pixel_rect_of_size(kSize, kSize);

  auto start = Clock::now();
  double pixels = 0;
  for (int repeat = 0; repeat < 5; ++repeat)
    for (size_t i = 0; i + 1 < ends.size(); i += 2)
      raster::draw_line_bresenham(ends[i], ends[i + 1], bounds, [&](int32_t x, int32_t y) {
        canvas.at(x, y) = 255;
        ++pixels;
      });
  report("bresenham_clipped", "pixels_per_second", pixels / seconds_since(start), "pixel/s");

  start = Clock::now();
  double samples = 0;
  for (int repeat = 0; repeat < 5; ++repeat)
    for (size_t i = 0; i + 1 < ends.size(); i += 2)
      raster::draw_line_wu(Vec2(ends[i]), Vec2(ends[i + 1]), bounds,
                           [&](int32_t x, int32_t y, float coverage) {
                             canvas.at(x, y) = static_cast<uint8_t>(coverage * 255.0f);
                             ++samples;
                           });
  report("wu_line", "samples_per_second", samples / seconds_since(start), "sample/s");

  candela::ImageRgbaF image(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) image.at(x, y) = {x / float(kSize), y / float(kSize), 0.5f, 1};
  for (raster::Dither method :
       {raster::Dither::kNone, raster::Dither::kOrdered, raster::Dither::kFloydSteinberg}) {
    const raster::DisplayOptions options{{}, raster::PixelFormat::kRgb565, {method, 8}, {}};
    start = Clock::now();
    const candela::ImageRgba8 out = raster::display_image(image, options);
    const char* names[] = {"display_srgb_rgb565_none", "display_srgb_rgb565_bayer8",
                           "display_srgb_rgb565_floyd_steinberg"};
    report(names[static_cast<int>(method)], "megapixels_per_second",
           double(out.size()) / 1e6 / seconds_since(start), "Mpixel/s");
  }
  return canvas.at(0, 0) == 7 ? 1 : 0;  // keep the drawing observable
}
