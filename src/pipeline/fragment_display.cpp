#include "pipeline/fragment_display.hpp"

#include <bit>

#include "raster/display.hpp"

namespace candela::pipeline {
namespace {

const raster::BayerMatrix& bayer4() {
  static const raster::BayerMatrix kBayer4 = raster::make_bayer_matrix(4);
  return kBayer4;
}

}  // namespace

void encode_srgb_span(uint64_t mask, SpanColors& colors) {
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const auto i = static_cast<size_t>(std::countr_zero(bits));
    colors.r[i] = raster::srgb_encode(colors.r[i]);
    colors.g[i] = raster::srgb_encode(colors.g[i]);
    colors.b[i] = raster::srgb_encode(colors.b[i]);
  }
}

Vec4 encode_srgb_color(Vec4 linear) {
  return {raster::srgb_encode(linear.x), raster::srgb_encode(linear.y),
          raster::srgb_encode(linear.z), linear.w};
}

Vec4 decode_srgb_color(Vec4 encoded) {
  return {raster::srgb_decode(encoded.x), raster::srgb_decode(encoded.y),
          raster::srgb_decode(encoded.z), encoded.w};
}

void dither_span(const std::array<int, 4>& bits, int y, int x0, uint64_t mask, SpanColors& colors) {
  const raster::BayerMatrix& matrix = bayer4();
  std::array<float*, 4> channels{colors.r.data(), colors.g.data(), colors.b.data(),
                                 colors.a.data()};
  for (uint64_t covered = mask; covered != 0; covered &= covered - 1) {
    const int i = std::countr_zero(covered);
    const float threshold = matrix.threshold(x0 + i, y);
    for (size_t c = 0; c < 4; ++c) {
      if (bits[c] <= 0) continue;
      float& value = channels[c][static_cast<size_t>(i)];
      value = raster::dequantize_unorm(raster::quantize_unorm(value, bits[c], threshold), bits[c]);
    }
  }
}

}  // namespace candela::pipeline
