// The pixel transfer state of GL_PIXEL_MODE_BIT (spec 1.5 §3.6.3, tables
// 6.17 and 6.18): glPixelTransfer's switches, shifts, scales and biases,
// and the ten glPixelMap tables. Plain values; glPopAttrib of
// GL_PIXEL_MODE_BIT restores all but the maps, which belong to no
// attribute group (table 6.20). The operations that use them are
// gl/pixel_transfer_ops.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gl/gl_headers.hpp"
#include "gl/limits.hpp"

namespace candela::gl {

// The maps in enum order: GL_PIXEL_MAP_I_TO_I + index (and their _SIZE
// queries GL_PIXEL_MAP_I_TO_I_SIZE + index).
enum class PixelMapIndex : uint8_t {
  kIToI,
  kSToS,
  kIToR,
  kIToG,
  kIToB,
  kIToA,
  kRToR,
  kGToG,
  kBToB,
  kAToA
};
inline constexpr size_t kPixelMapCount = 10;

// One table: `size` entries, initially one entry of 0 (table 6.18). Colour
// maps hold values clamped to [0, 1]; index maps the values as given
// (S_TO_S rounded to integers, as Mesa stores them).
struct PixelMap {
  int size = 1;
  std::array<float, kMaxPixelMapTable> values{};
};

struct PixelTransferState {
  bool map_color = false, map_stencil = false;
  int index_shift = 0, index_offset = 0;
  std::array<float, 4> scale{1, 1, 1, 1};  // GL_RED_SCALE … GL_ALPHA_SCALE
  std::array<float, 4> bias{0, 0, 0, 0};   // GL_RED_BIAS … GL_ALPHA_BIAS
  float depth_scale = 1, depth_bias = 0;
  std::array<PixelMap, kPixelMapCount> maps{};

  const PixelMap& map(PixelMapIndex which) const { return maps[static_cast<size_t>(which)]; }
};

// The initial state: every operation the identity (GLU's own image
// conversions, which are no GL pixel commands, use it).
inline const PixelTransferState kIdentityPixelTransfer{};

}  // namespace candela::gl
