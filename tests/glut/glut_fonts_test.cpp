// GLUT's fonts: the generated tables against what the fonts are (fixed
// fonts have one advance; every printable ASCII character has a glyph;
// bitmaps are inside their tables; strokes inside the glyph cell), and the
// metric functions over them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "glut/glut_font.hpp"
#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

const std::vector<const BitmapFont*> kAllBitmapFonts = {
    &kBitmap9By15,       &kBitmap8By13,       &kBitmapTimesRoman10, &kBitmapTimesRoman24,
    &kBitmapHelvetica10, &kBitmapHelvetica12, &kBitmapHelvetica18};

TEST(GlutFonts, FixedFontsHaveOneAdvanceAndTheirCellHeight) {
  for (int c = 32; c < 127; ++c) {
    EXPECT_EQ(kBitmap9By15.glyphs[size_t(c)].advance, 9) << c;
    EXPECT_EQ(kBitmap8By13.glyphs[size_t(c)].advance, 8) << c;
  }
  EXPECT_EQ(kBitmap9By15.line_height, 15);
  EXPECT_EQ(kBitmap8By13.line_height, 13);
}

TEST(GlutFonts, EveryPrintableCharacterHasAGlyphAndControlsHaveNone) {
  for (const BitmapFont* font : kAllBitmapFonts) {
    for (int c = 33; c < 127; ++c) {
      const BitmapGlyph& g = font->glyphs[size_t(c)];
      EXPECT_GT(g.advance, 0) << font->name << " " << c;
      EXPECT_GT(g.width * g.height, 0) << font->name << " " << c << " has no pixels";
    }
    for (int c : {0, 10, 31, 127, 159}) EXPECT_EQ(font->glyphs[size_t(c)].advance, 0) << c;
    EXPECT_GT(font->glyphs[0xE9].advance, 0) << font->name << ": Latin-1 e acute";
  }
}

TEST(GlutFonts, LetterShapesSitOnTheBaseline) {
  for (const BitmapFont* font : kAllBitmapFonts) {
    // 'x' has no descender: its bitmap's lowest set row is the baseline row.
    const BitmapGlyph& x = font->glyphs['x'];
    const int row_bytes = (x.width + 7) / 8;
    int lowest = -1;
    for (int row = 0; row < x.height && lowest < 0; ++row)
      for (int b = 0; b < row_bytes; ++b)
        if (font->bits[x.offset + size_t(row * row_bytes + b)]) lowest = row;
    EXPECT_EQ(lowest - x.y_origin, 0) << font->name;
    // 'g' descends below it.
    EXPECT_GT(font->glyphs['g'].y_origin, 0) << font->name;
  }
}

TEST(GlutFonts, StrokeGlyphsFitGlutsCell) {
  for (const StrokeFont* font : {&kStrokeRoman, &kStrokeMonoRoman}) {
    EXPECT_NEAR(font->height, 152.381f, 1e-3f);
    for (int c = 33; c < 127; ++c) {
      const StrokeGlyph& g = font->glyphs[size_t(c)];
      ASSERT_GT(g.strip_count, 0u) << c;
      for (uint32_t s = 0; s < g.strip_count; ++s) {
        const StrokeStrip& strip = font->strips[g.first_strip + s];
        EXPECT_GE(strip.point_count, 2u);
        for (uint32_t p = 0; p < strip.point_count; ++p) {
          const StrokePoint& point = font->points[strip.first_point + p];
          EXPECT_GE(point.x, -1e-3f) << c;
          EXPECT_LE(point.x, g.advance + 1e-3f) << c;
          EXPECT_LE(point.y, 119.05f + 1e-2f) << c;
          EXPECT_GE(point.y, -33.34f) << c;
        }
      }
    }
  }
  // Capitals are 100 units tall, standing on the baseline.
  float top = -1e9f, bottom = 1e9f;
  const StrokeGlyph& e = kStrokeRoman.glyphs['E'];
  for (uint32_t s = 0; s < e.strip_count; ++s) {
    const StrokeStrip& strip = kStrokeRoman.strips[e.first_strip + s];
    for (uint32_t p = 0; p < strip.point_count; ++p) {
      top = std::max(top, kStrokeRoman.points[strip.first_point + p].y);
      bottom = std::min(bottom, kStrokeRoman.points[strip.first_point + p].y);
    }
  }
  EXPECT_NEAR(top, 100.0f, 1e-3f);
  EXPECT_NEAR(bottom, 0.0f, 1e-3f);
}

class GlutFontApi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (state().initialized) return;
    int argc = 1;
    char name[] = "glut_fonts_test";
    char* argv[] = {name, nullptr};
    glutInit(&argc, argv);
  }
};

TEST_F(GlutFontApi, MetricsOfCharactersAndStrings) {
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_9_BY_15, 'W'), 9);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_8_BY_13), 13);
  const auto* text = reinterpret_cast<const unsigned char*>("abc\nlonger line\nx");
  EXPECT_EQ(glutBitmapLength(GLUT_BITMAP_8_BY_13, text), 8 * 11) << "the longest line";
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_9_BY_15, -1), 0);
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_9_BY_15, 300), 0);
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_9_BY_15, '\n'), 0);
  EXPECT_NEAR(glutStrokeWidthf(GLUT_STROKE_MONO_ROMAN, 'i'), 104.762f, 1e-3f);
  EXPECT_EQ(glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'W'), 105);
  EXPECT_LT(glutStrokeWidthf(GLUT_STROKE_ROMAN, 'i'), glutStrokeWidthf(GLUT_STROKE_ROMAN, 'W'));
  EXPECT_NEAR(glutStrokeLengthf(GLUT_STROKE_MONO_ROMAN, text), 11 * 104.762f, 1e-2f);
  EXPECT_NEAR(glutStrokeHeight(GLUT_STROKE_ROMAN), 152.381f, 1e-3f);
}

TEST_F(GlutFontApi, UnknownFontsWarnAndMeasureNothing) {
  int not_a_font = 0;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(glutBitmapWidth(&not_a_font, 'a'), 0);
  EXPECT_EQ(glutStrokeWidth(&not_a_font, 'a'), 0);
  glutBitmapCharacter(&not_a_font, 'a');  // no window, no context: must not draw or crash
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("not found"), std::string::npos) << err;
}

}  // namespace
}  // namespace candela::glut
