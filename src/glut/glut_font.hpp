// GLUT's standard fonts as data (glutBitmapCharacter, glutStrokeCharacter).
//
// The data is generated at build time from the fonts GLUT always named
// (src/glut/font_generator/): the bitmap fonts are X11's core fonts — the
// misc-fixed 9x15 and 8x13 (Debian xfonts-base) and Adobe's 75-dpi Times
// Roman 10/24 and Helvetica 10/12/18 (xfonts-75dpi), all ISO 8859-1 — and
// the stroke fonts are Hershey's Roman Simplex (Debian hershey-fonts-data,
// futural.jhf), proportional and monospaced, scaled as GLUT's are: capitals
// 100 units tall, 119.05 above the baseline to 33.33 below.
//
// The Hershey Fonts were originally created by Dr. A. V. Hershey while
// working at the U. S. National Bureau of Standards. The format of the Font
// data in this distribution was originally created by James Hurt,
// Cognition, Inc., 900 Technology Park Drive, Billerica, MA 01821.
#pragma once

#include <array>
#include <cstdint>

namespace candela::glut {

// One character of a bitmap font: a glBitmap call.
struct BitmapGlyph {
  uint8_t width = 0, height = 0;      // of the bitmap; 0 × 0 for a blank or missing glyph
  int8_t x_origin = 0, y_origin = 0;  // glBitmap's xorig, yorig: pen position in the bitmap
  uint8_t advance = 0;                // glBitmap's xmove (0: the font has no such character)
  uint32_t offset = 0;  // first byte in BitmapFont::bits: rows bottom first, MSB first,
                        // (width + 7) / 8 bytes each (GL_UNPACK_ALIGNMENT 1)
};

struct BitmapFont {
  const char* name;
  int line_height;  // glutBitmapHeight: the font's ascent + descent
  std::array<BitmapGlyph, 256> glyphs;
  const uint8_t* bits;
};

// One character of a stroke font: line strips in font units, pen at the
// origin on the baseline, then the pen moves `advance` to the right.
struct StrokePoint {
  float x, y;
};
struct StrokeStrip {
  uint32_t first_point;
  uint32_t point_count;
};
struct StrokeGlyph {
  float advance = 0;
  uint32_t first_strip = 0;
  uint32_t strip_count = 0;
};

struct StrokeFont {
  const char* name;
  float height;  // glutStrokeHeight: from the lowest descender to the top of the tallest glyph
  std::array<StrokeGlyph, 256> glyphs;
  const StrokeStrip* strips;
  const StrokePoint* points;
};

// Defined by the generated glut_font_data.cpp.
extern const BitmapFont kBitmap9By15, kBitmap8By13, kBitmapTimesRoman10, kBitmapTimesRoman24,
    kBitmapHelvetica10, kBitmapHelvetica12, kBitmapHelvetica18;
extern const StrokeFont kStrokeRoman, kStrokeMonoRoman;

}  // namespace candela::glut
