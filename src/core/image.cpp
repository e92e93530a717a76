#include "core/image.hpp"

#include <cmath>

namespace candela {

uint8_t to_unorm8(float value) {
  if (!(value > 0.0f)) return 0;  // also catches NaN
  if (value >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lround(value * 255.0f));
}

Rgba8 to_rgba8(Vec4 color) {
  return {to_unorm8(color.x), to_unorm8(color.y), to_unorm8(color.z), to_unorm8(color.w)};
}

Vec4 to_float(Rgba8 color) {
  constexpr float kScale = 1.0f / 255.0f;
  return {color.r * kScale, color.g * kScale, color.b * kScale, color.a * kScale};
}

ImageRgba8 to_rgba8(const ImageRgbaF& image) {
  ImageRgba8 out(image.width(), image.height());
  for (size_t i = 0; i < image.size(); ++i) out.data()[i] = to_rgba8(image.data()[i]);
  return out;
}

}  // namespace candela
