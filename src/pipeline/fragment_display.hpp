// The display stage of the fragment pipeline, just before the colour write:
// sRGB encoding (EXT_framebuffer_sRGB, GL 3.0 §4.1.8: with
// GL_FRAMEBUFFER_SRGB on and an sRGB-capable buffer, R, G and B are encoded
// with the sRGB transfer function, alpha is not, and blending works on
// decoded destination colours) and ordered dithering (§4.1.9, GL_DITHER:
// each channel quantised to the buffer's bits against a 4 × 4 Bayer
// threshold, so a colour between two levels spreads over both in the right
// proportion instead of banding).
//
// Consumes: a span's colours after blending, the buffer's channel bits.
// Produces: the colours the writer stores, exactly on the buffer's levels
//   when dithered (the writer's rounding then keeps them).
//
// The transfer function and the Bayer matrix are the CLI's display stage
// (raster/display.hpp). Mesa encodes sRGB the same way (its blending of
// sRGB buffers decodes too; OSMesa probe through an sRGB framebuffer
// object) and never dithers, so dithering is off unless the buffer asks
// for it (OSMESA_DITHER_CANDELA).
#pragma once

#include <array>
#include <cstdint>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"

namespace candela::pipeline {

// R, G and B of the fragments of `mask` from linear to sRGB.
void encode_srgb_span(uint64_t mask, SpanColors& colors);

// One colour from linear to sRGB and back (alpha unchanged).
Vec4 encode_srgb_color(Vec4 linear);
Vec4 decode_srgb_color(Vec4 encoded);

// The fragments of `mask` (row y from x0) quantised to `bits` per channel
// (R, G, B, A; 0 leaves a channel alone) with the 4 × 4 Bayer threshold of
// their pixel.
void dither_span(const std::array<int, 4>& bits, int y, int x0, uint64_t mask, SpanColors& colors);

}  // namespace candela::pipeline
