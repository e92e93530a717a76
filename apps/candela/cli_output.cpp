#include "cli_output.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>

#include "core/png_io.hpp"

namespace candela::cli {
namespace {

// A side of WxH: decimal digits, perhaps with a sign (a negative side is
// out of range, not malformed). Too large for long long reads as the largest.
bool parse_side(std::string_view text, long long& value) {
  if (text.empty()) return false;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return false;
  if (error == std::errc::result_out_of_range) value = text.front() == '-' ? -1 : LLONG_MAX;
  return error == std::errc{} || error == std::errc::result_out_of_range;
}

// Average of the source pixels under the destination pixel's footprint when
// shrinking; bilinear when enlarging (footprint smaller than a source pixel).
Vec4 sample(const ImageRgba8& image, float x0, float y0, float x1, float y1) {
  if (x1 - x0 <= 1 && y1 - y0 <= 1) {
    float x = std::clamp((x0 + x1) * 0.5f - 0.5f, 0.0f, static_cast<float>(image.width() - 1));
    float y = std::clamp((y0 + y1) * 0.5f - 0.5f, 0.0f, static_cast<float>(image.height() - 1));
    int ix = std::min(static_cast<int>(x), image.width() - 2 < 0 ? 0 : image.width() - 2);
    int iy = std::min(static_cast<int>(y), image.height() - 2 < 0 ? 0 : image.height() - 2);
    int jx = std::min(ix + 1, image.width() - 1), jy = std::min(iy + 1, image.height() - 1);
    float fx = x - static_cast<float>(ix), fy = y - static_cast<float>(iy);
    auto lerp = [](Vec4 a, Vec4 b, float t) {
      return Vec4{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t,
                  a.w + (b.w - a.w) * t};
    };
    Vec4 top = lerp(to_float(image.at(ix, iy)), to_float(image.at(jx, iy)), fx);
    Vec4 bottom = lerp(to_float(image.at(ix, jy)), to_float(image.at(jx, jy)), fx);
    return lerp(top, bottom, fy);
  }
  int ix0 = static_cast<int>(x0), iy0 = static_cast<int>(y0);
  int ix1 = std::max(ix0 + 1, std::min(image.width(), static_cast<int>(std::ceil(x1))));
  int iy1 = std::max(iy0 + 1, std::min(image.height(), static_cast<int>(std::ceil(y1))));
  Vec4 sum{};
  for (int y = iy0; y < iy1; ++y)
    for (int x = ix0; x < ix1; ++x) {
      Vec4 c = to_float(image.at(x, y));
      sum = {sum.x + c.x, sum.y + c.y, sum.z + c.z, sum.w + c.w};
    }
  float n = static_cast<float>((ix1 - ix0) * (iy1 - iy0));
  return {sum.x / n, sum.y / n, sum.z / n, sum.w / n};
}

}  // namespace

Result<Vec2i> parse_size(std::string_view text) {
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "'" + string.
  std::string quoted("'");
  quoted.append(text).append("'");
  const size_t x = text.find('x');
  long long width = 0, height = 0;
  if (x == std::string_view::npos || !parse_side(text.substr(0, x), width) ||
      !parse_side(text.substr(x + 1), height))
    return Error{quoted + " is not a size WxH (e.g. 1280x720)"};
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    return Error{quoted + " is out of range (expected each side from 1 to " +
                 std::to_string(kMaxImageSide) + ")"};
  if (width * height > kMaxImagePixels)
    return Error{quoted + " is " + std::to_string(width * height) + " pixels (expected at most " +
                 std::to_string(kMaxImagePixels) + ", e.g. 8192x8192)"};
  return Vec2i{static_cast<int>(width), static_cast<int>(height)};
}

int write_result(const std::string& path, const ImageRgba8& image, std::string_view what,
                 std::chrono::steady_clock::time_point started) {
  Status status = write_png(path, image);
  if (!status) {
    std::fprintf(stderr, "candela: error: %s\n", status.error().c_str());
    return kExitInternalError;
  }
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "candela: wrote %s (%dx%d, %.*s) in %.1f ms\n", path.c_str(), image.width(),
               image.height(), static_cast<int>(what.size()), what.data(), ms);
  return kExitSuccess;
}

ImageRgba8 fit_image(const ImageRgba8& image, int width, int height, Rgba8 background) {
  ImageRgba8 out(width, height, background);
  if (image.empty() || out.empty()) return out;
  float scale = std::min(static_cast<float>(width) / static_cast<float>(image.width()),
                         static_cast<float>(height) / static_cast<float>(image.height()));
  int fitted_w = std::clamp(static_cast<int>(std::lround(image.width() * scale)), 1, width);
  int fitted_h = std::clamp(static_cast<int>(std::lround(image.height() * scale)), 1, height);
  int left = (width - fitted_w) / 2, top = (height - fitted_h) / 2;
  float step_x = static_cast<float>(image.width()) / static_cast<float>(fitted_w);
  float step_y = static_cast<float>(image.height()) / static_cast<float>(fitted_h);
  for (int y = 0; y < fitted_h; ++y)
    for (int x = 0; x < fitted_w; ++x) {
      float sx = static_cast<float>(x) * step_x, sy = static_cast<float>(y) * step_y;
      out.at(left + x, top + y) = to_rgba8(sample(image, sx, sy, sx + step_x, sy + step_y));
    }
  return out;
}

}  // namespace candela::cli
