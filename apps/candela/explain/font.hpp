// Candela's diagram font: a 5×7 bitmap face (with two descender rows) for
// printable ASCII, designed for the explain pages. Consumes a character,
// produces its on/off pixels; canvas.hpp scales and draws them.
#pragma once

#include <cstdint>

namespace candela::explain {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;  // 7 rows above the baseline + 2 descender rows
inline constexpr int kGlyphAscent = 7;
inline constexpr int kGlyphAdvance = 6;  // one blank column between glyphs
inline constexpr int kLineHeight = 11;

// True when pixel (column, row) of the glyph for `c` is ink; row 0 is the top.
// Characters outside printable ASCII draw as a hollow box.
bool glyph_pixel(char c, int column, int row);

}  // namespace candela::explain
