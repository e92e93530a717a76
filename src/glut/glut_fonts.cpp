// GLUT's text functions over the font data of glut_font.hpp: bitmap
// characters are glBitmap calls at the current raster position (which
// they advance), stroke characters are line strips in the current
// modelview space followed by a translation by the advance — what GLUT's
// documentation promises, so programs that position and scale text the
// usual way (glRasterPos then glutBitmapCharacter; glTranslate, glScale
// then glutStrokeCharacter) draw what they did with freeglut.
#include <cmath>
#include <cstring>

#include "glut/glut_font.hpp"
#include "glut/glut_state.hpp"

extern "C" {
// The font handles: programs pass their addresses (GLUT_BITMAP_9_BY_15 is
// &glutBitmap9By15 in freeglut's header); the values are never read.
void* glutStrokeRoman = nullptr;
void* glutStrokeMonoRoman = nullptr;
void* glutBitmap9By15 = nullptr;
void* glutBitmap8By13 = nullptr;
void* glutBitmapTimesRoman10 = nullptr;
void* glutBitmapTimesRoman24 = nullptr;
void* glutBitmapHelvetica10 = nullptr;
void* glutBitmapHelvetica12 = nullptr;
void* glutBitmapHelvetica18 = nullptr;
}

namespace candela::glut {
namespace {

// freeglut warns about an unknown font and draws nothing.
const BitmapFont* find_bitmap_font(const void* handle) {
  if (handle == &glutBitmap9By15) return &kBitmap9By15;
  if (handle == &glutBitmap8By13) return &kBitmap8By13;
  if (handle == &glutBitmapTimesRoman10) return &kBitmapTimesRoman10;
  if (handle == &glutBitmapTimesRoman24) return &kBitmapTimesRoman24;
  if (handle == &glutBitmapHelvetica10) return &kBitmapHelvetica10;
  if (handle == &glutBitmapHelvetica12) return &kBitmapHelvetica12;
  if (handle == &glutBitmapHelvetica18) return &kBitmapHelvetica18;
  warning("font %p not found", handle);
  return nullptr;
}

const StrokeFont* find_stroke_font(const void* handle) {
  if (handle == &glutStrokeRoman) return &kStrokeRoman;
  if (handle == &glutStrokeMonoRoman) return &kStrokeMonoRoman;
  warning("stroke font %p not found", handle);
  return nullptr;
}

const BitmapGlyph* bitmap_glyph(const BitmapFont& font, int character) {
  if (character < 0 || character > 255) return nullptr;
  const BitmapGlyph& glyph = font.glyphs[static_cast<size_t>(character)];
  return glyph.advance > 0 || glyph.width > 0 ? &glyph : nullptr;
}

const StrokeGlyph* stroke_glyph(const StrokeFont& font, int character) {
  if (character < 0 || character > 255) return nullptr;
  const StrokeGlyph& glyph = font.glyphs[static_cast<size_t>(character)];
  return glyph.advance > 0 ? &glyph : nullptr;
}

// The glyph's bitmap with the unpack state its layout needs, the
// program's unpack state restored after.
void draw_bitmap_glyph(const BitmapFont& font, const BitmapGlyph& glyph) {
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBitmap(glyph.width, glyph.height, glyph.x_origin, glyph.y_origin, glyph.advance, 0,
           font.bits + glyph.offset);
  glPopClientAttrib();
}

void draw_stroke_glyph(const StrokeFont& font, const StrokeGlyph& glyph) {
  for (uint32_t s = 0; s < glyph.strip_count; ++s) {
    const StrokeStrip& strip = font.strips[glyph.first_strip + s];
    glBegin(GL_LINE_STRIP);
    for (uint32_t p = 0; p < strip.point_count; ++p) {
      const StrokePoint& point = font.points[strip.first_point + p];
      glVertex2f(point.x, point.y);
    }
    glEnd();
  }
  glTranslatef(glyph.advance, 0, 0);
}

// The widest line of `string` (lines split at newlines, as freeglut
// measures), `advance(c)` being the width of character c.
template <class Advance>
float longest_line(const unsigned char* string, Advance advance) {
  float longest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    line = *c == '\n' ? 0 : line + advance(*c);
    longest = line > longest ? line : longest;
  }
  return longest;
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

void glutBitmapCharacter(void* font_handle, int character) {
  require_initialized("glutBitmapCharacter");
  const BitmapFont* font = find_bitmap_font(font_handle);
  if (!font) return;
  if (const BitmapGlyph* glyph = bitmap_glyph(*font, character)) draw_bitmap_glyph(*font, *glyph);
}

// A newline returns to the string's starting x, one line height down.
void glutBitmapString(void* font_handle, const unsigned char* string) {
  require_initialized("glutBitmapString");
  const BitmapFont* font = find_bitmap_font(font_handle);
  if (!font || !string) return;
  float line_advance = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glBitmap(0, 0, 0, 0, -line_advance, static_cast<float>(-font->line_height), nullptr);
      line_advance = 0;
    } else if (const BitmapGlyph* glyph = bitmap_glyph(*font, *c)) {
      draw_bitmap_glyph(*font, *glyph);
      line_advance += glyph->advance;
    }
  }
}

int glutBitmapWidth(void* font_handle, int character) {
  require_initialized("glutBitmapWidth");
  const BitmapFont* font = find_bitmap_font(font_handle);
  const BitmapGlyph* glyph = font ? bitmap_glyph(*font, character) : nullptr;
  return glyph ? glyph->advance : 0;
}

int glutBitmapLength(void* font_handle, const unsigned char* string) {
  require_initialized("glutBitmapLength");
  const BitmapFont* font = find_bitmap_font(font_handle);
  if (!font || !string) return 0;
  return static_cast<int>(longest_line(string, [font](unsigned char c) {
    const BitmapGlyph* glyph = bitmap_glyph(*font, c);
    return glyph ? static_cast<float>(glyph->advance) : 0.0f;
  }));
}

int glutBitmapHeight(void* font_handle) {
  require_initialized("glutBitmapHeight");
  const BitmapFont* font = find_bitmap_font(font_handle);
  return font ? font->line_height : 0;
}

void glutStrokeCharacter(void* font_handle, int character) {
  require_initialized("glutStrokeCharacter");
  const StrokeFont* font = find_stroke_font(font_handle);
  if (!font) return;
  if (const StrokeGlyph* glyph = stroke_glyph(*font, character)) draw_stroke_glyph(*font, *glyph);
}

void glutStrokeString(void* font_handle, const unsigned char* string) {
  require_initialized("glutStrokeString");
  const StrokeFont* font = find_stroke_font(font_handle);
  if (!font || !string) return;
  float line_advance = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glTranslatef(-line_advance, -font->height, 0);
      line_advance = 0;
    } else if (const StrokeGlyph* glyph = stroke_glyph(*font, *c)) {
      draw_stroke_glyph(*font, *glyph);
      line_advance += glyph->advance;
    }
  }
}

GLfloat glutStrokeWidthf(void* font_handle, int character) {
  require_initialized("glutStrokeWidth");
  const StrokeFont* font = find_stroke_font(font_handle);
  const StrokeGlyph* glyph = font ? stroke_glyph(*font, character) : nullptr;
  return glyph ? glyph->advance : 0.0f;
}

int glutStrokeWidth(void* font_handle, int character) {
  return static_cast<int>(std::lround(glutStrokeWidthf(font_handle, character)));
}

GLfloat glutStrokeLengthf(void* font_handle, const unsigned char* string) {
  require_initialized("glutStrokeLength");
  const StrokeFont* font = find_stroke_font(font_handle);
  if (!font || !string) return 0.0f;
  return longest_line(string, [font](unsigned char c) {
    const StrokeGlyph* glyph = stroke_glyph(*font, c);
    return glyph ? glyph->advance : 0.0f;
  });
}

int glutStrokeLength(void* font_handle, const unsigned char* string) {
  return static_cast<int>(std::lround(glutStrokeLengthf(font_handle, string)));
}

GLfloat glutStrokeHeight(void* font_handle) {
  require_initialized("glutStrokeHeight");
  const StrokeFont* font = find_stroke_font(font_handle);
  return font ? font->height : 0.0f;
}

}  // extern "C"
