// The pixel transfer operations (spec 1.5 §3.6.5): what glDrawPixels,
// glReadPixels (§4.3.2), glCopyPixels (§4.3.3) and the texture image
// commands (§3.8.1–3.8.2) do to a pixel group between unpacking (or
// reading) and the final conversion, with the state of
// gl/pixel_transfer_state.hpp.
//
// Consumes: spans of unpacked groups: RGBA floats, colour or stencil
// indices, depths. Produces: the same spans transferred in place (colour
// indices become RGBA), clamped as the final conversion clamps.
//
// Each function decides once per call which steps apply (the common
// identity state costs one clamp pass, or nothing where the caller knows
// the values are in range), never per pixel.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec.hpp"
#include "gl/pixel_transfer_state.hpp"

namespace candela::gl {

// No scale, no bias and no GL_MAP_COLOR: RGBA groups pass unchanged.
bool color_transfer_is_identity(const PixelTransferState& state);
// No depth scale or bias.
bool depth_transfer_is_identity(const PixelTransferState& state);
// No index shift or offset and no GL_MAP_STENCIL.
bool stencil_transfer_is_identity(const PixelTransferState& state);

// RGBA groups: scale and bias, then the RGBA-to-RGBA lookup when
// GL_MAP_COLOR (each component clamped to [0, 1], index round(c · (size −
// 1)), as Mesa rounds: to nearest even), then the final clamp to [0, 1]
// (NaN to 0).
void transfer_colors(const PixelTransferState& state, std::span<Vec4> colors);

// Colour-index groups in an RGBA context: index shift and offset, then the
// index-to-RGBA lookup (each map indexed by the index masked to its size −
// 1). No scale, bias or RGBA lookup follows: the groups started as indices
// (Mesa's order; §3.6.5 applies those to RGBA groups). `colors` has the
// size of `indices`.
void indices_to_colors(const PixelTransferState& state, std::span<const uint32_t> indices,
                       std::span<Vec4> colors);

// Depth groups: scale and bias, then clamped to [0, 1].
void transfer_depths(const PixelTransferState& state, std::span<float> depths);

// Stencil indices: shift and offset, then the S_TO_S lookup when
// GL_MAP_STENCIL (the index masked to the map's size − 1; a map value is
// truncated toward zero). `bits` < 32 keeps only that many bits after each
// step, as Mesa does where the indices come from the 8-bit stencil buffer
// (glReadPixels, glCopyPixels); unpacked indices keep 32.
void transfer_stencil(const PixelTransferState& state, std::span<uint32_t> indices, int bits = 32);

// Index shift and offset of one index (§3.6.5: a left shift for a positive
// shift, right for a negative one, then the offset added, modulo 2^32).
uint32_t shift_and_offset(uint32_t index, int shift, int offset);

}  // namespace candela::gl
