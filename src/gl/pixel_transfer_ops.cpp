#include "gl/pixel_transfer_ops.hpp"

#include <cmath>

namespace candela::gl {
namespace {

float clamp_unit(float v) {
  return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN → 0
}

// The entry of a colour map for a component in [0, 1].
float lookup(const PixelMap& map, float component) {
  const float scaled = clamp_unit(component) * static_cast<float>(map.size - 1);
  return map.values[static_cast<size_t>(std::nearbyint(scaled))];
}

// A map entry as an index: truncated toward zero, modulo 2^32 (what x86
// gives Mesa's (GLuint) cast of a float; out of range as 0).
uint32_t entry_as_index(float value) {
  if (!(std::fabs(value) < 9.2e18f)) return 0;
  return static_cast<uint32_t>(static_cast<int64_t>(value));
}

uint32_t keep_bits(uint32_t value, int bits) {
  return bits >= 32 ? value : value & ((1u << bits) - 1u);
}

}  // namespace

bool color_transfer_is_identity(const PixelTransferState& s) {
  return !s.map_color && s.scale == std::array<float, 4>{1, 1, 1, 1} &&
         s.bias == std::array<float, 4>{0, 0, 0, 0};
}

bool depth_transfer_is_identity(const PixelTransferState& s) {
  return s.depth_scale == 1.0f && s.depth_bias == 0.0f;
}

bool stencil_transfer_is_identity(const PixelTransferState& s) {
  return !s.map_stencil && s.index_shift == 0 && s.index_offset == 0;
}

uint32_t shift_and_offset(uint32_t index, int shift, int offset) {
  uint32_t shifted = index;
  if (shift >= 32 || shift <= -32)
    shifted = 0;
  else if (shift > 0)
    shifted = index << shift;
  else if (shift < 0)
    shifted = index >> -shift;
  return shifted + static_cast<uint32_t>(offset);
}

void transfer_colors(const PixelTransferState& s, std::span<Vec4> colors) {
  const bool scale_bias =
      s.scale != std::array<float, 4>{1, 1, 1, 1} || s.bias != std::array<float, 4>{0, 0, 0, 0};
  if (scale_bias)
    for (Vec4& c : colors)
      for (int k = 0; k < 4; ++k)
        c[k] = c[k] * s.scale[static_cast<size_t>(k)] + s.bias[static_cast<size_t>(k)];
  if (s.map_color) {
    const std::array<const PixelMap*, 4> maps{
        &s.map(PixelMapIndex::kRToR), &s.map(PixelMapIndex::kGToG), &s.map(PixelMapIndex::kBToB),
        &s.map(PixelMapIndex::kAToA)};
    for (Vec4& c : colors)
      for (int k = 0; k < 4; ++k) c[k] = lookup(*maps[static_cast<size_t>(k)], c[k]);
  }
  for (Vec4& c : colors) c = {clamp_unit(c.x), clamp_unit(c.y), clamp_unit(c.z), clamp_unit(c.w)};
}

void indices_to_colors(const PixelTransferState& s, std::span<const uint32_t> indices,
                       std::span<Vec4> colors) {
  const PixelMap& r = s.map(PixelMapIndex::kIToR);
  const PixelMap& g = s.map(PixelMapIndex::kIToG);
  const PixelMap& b = s.map(PixelMapIndex::kIToB);
  const PixelMap& a = s.map(PixelMapIndex::kIToA);
  // The sizes are powers of two (glPixelMap checks), so size − 1 masks.
  const auto mask = [](const PixelMap& m) { return static_cast<uint32_t>(m.size - 1); };
  const uint32_t rm = mask(r), gm = mask(g), bm = mask(b), am = mask(a);
  for (size_t i = 0; i < indices.size() && i < colors.size(); ++i) {
    const uint32_t index = shift_and_offset(indices[i], s.index_shift, s.index_offset);
    colors[i] = {r.values[index & rm], g.values[index & gm], b.values[index & bm],
                 a.values[index & am]};
  }
}

void transfer_depths(const PixelTransferState& s, std::span<float> depths) {
  const bool scale_bias = !depth_transfer_is_identity(s);
  for (float& d : depths) d = clamp_unit(scale_bias ? d * s.depth_scale + s.depth_bias : d);
}

void transfer_stencil(const PixelTransferState& s, std::span<uint32_t> indices, int bits) {
  if (s.index_shift != 0 || s.index_offset != 0)
    for (uint32_t& index : indices)
      index = keep_bits(shift_and_offset(index, s.index_shift, s.index_offset), bits);
  if (!s.map_stencil) return;
  const PixelMap& map = s.map(PixelMapIndex::kSToS);
  const auto mask = static_cast<uint32_t>(map.size - 1);
  for (uint32_t& index : indices) index = keep_bits(entry_as_index(map.values[index & mask]), bits);
}

}  // namespace candela::gl
