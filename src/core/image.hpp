// Images: a width × height grid of pixels stored row by row, row 0 at the
// top (the order PNG stores). GL's bottom-up framebuffers flip at the edge
// (read-back and PNG export), not here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace candela {

struct Rgba8 {
  uint8_t r = 0, g = 0, b = 0, a = 0;
  friend constexpr bool operator==(Rgba8, Rgba8) = default;
};

template <class Pixel>
class Image {
 public:
  Image() = default;
  Image(int width, int height, Pixel fill = Pixel{})
      : width_(width > 0 ? width : 0),
        height_(height > 0 ? height : 0),
        pixels_(static_cast<size_t>(width_) * static_cast<size_t>(height_), fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  Pixel& at(int x, int y) { return pixels_[index(x, y)]; }
  const Pixel& at(int x, int y) const { return pixels_[index(x, y)]; }
  Pixel* row(int y) { return pixels_.data() + index(0, y); }
  const Pixel* row(int y) const { return pixels_.data() + index(0, y); }
  Pixel* data() { return pixels_.data(); }
  const Pixel* data() const { return pixels_.data(); }
  size_t size() const { return pixels_.size(); }

  // Writes a pixel if it lies inside the image; drawing code that may stray
  // outside (explain diagrams, debug overlays) uses this instead of at().
  void set_clipped(int x, int y, Pixel value) {
    if (contains(x, y)) at(x, y) = value;
  }
  void fill(Pixel value) { pixels_.assign(pixels_.size(), value); }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<Pixel> pixels_;
};

using ImageRgba8 = Image<Rgba8>;
using ImageRgbaF = Image<Vec4>;  // linear float RGBA
using DepthBuffer = Image<float>;

template <class Pixel>
Image<Pixel> flipped_vertically(const Image<Pixel>& image) {
  Image<Pixel> out(image.width(), image.height());
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) out.at(x, image.height() - 1 - y) = image.at(x, y);
  return out;
}

// Float [0, 1] colour to 8 bits by rounding, clamping out-of-range and NaN
// (NaN becomes 0).
uint8_t to_unorm8(float value);
Rgba8 to_rgba8(Vec4 color);
Vec4 to_float(Rgba8 color);
ImageRgba8 to_rgba8(const ImageRgbaF& image);

}  // namespace candela
