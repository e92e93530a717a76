// Rasterization state setters: values, errors, stipple unpacking.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "gl/draw_state_builder.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using RasterStateTest = OsmesaTest;

TEST_F(RasterStateTest, SettersStoreAndQuery) {
  glShadeModel(GL_FLAT);
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_FLAT);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  GLint modes[2];
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_LINE);
  EXPECT_EQ(modes[1], GL_POINT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[1], GL_FILL);
  glCullFace(GL_FRONT_AND_BACK);
  EXPECT_EQ(get_integer(GL_CULL_FACE_MODE), GL_FRONT_AND_BACK);
  glFrontFace(GL_CW);
  EXPECT_EQ(get_integer(GL_FRONT_FACE), GL_CW);
  glPointSize(1000);  // stored as given (Mesa too); clamped when drawn
  EXPECT_EQ(get_float(GL_POINT_SIZE), 1000.0f);
  glLineWidth(2.5f);
  EXPECT_EQ(get_float(GL_LINE_WIDTH), 2.5f);
  glLineStipple(0, 0xF0F0);
  EXPECT_EQ(get_integer(GL_LINE_STIPPLE_REPEAT), 1);
  EXPECT_EQ(get_integer(GL_LINE_STIPPLE_PATTERN), 0xF0F0);
  glLineStipple(1000, 0x1234);
  EXPECT_EQ(get_integer(GL_LINE_STIPPLE_REPEAT), 256);
  glPolygonOffset(2, 3);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 2.0f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 3.0f);
  glHint(GL_FOG_HINT, GL_NICEST);
  glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
  EXPECT_EQ(get_integer(GL_FOG_HINT), GL_NICEST);
  EXPECT_EQ(get_integer(GL_GENERATE_MIPMAP_HINT), GL_FASTEST);
  EXPECT_EQ(error(), GL_NO_ERROR);

  pipeline::DrawState d = make_draw_state(context());
  EXPECT_EQ(d.shade_model, pipeline::ShadeModel::kFlat);
  EXPECT_EQ(d.line_stipple.factor, 256);
  EXPECT_EQ(d.polygon_offset.units, 3.0f);
}

TEST_F(RasterStateTest, Errors) {
  glShadeModel(GL_LINE);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glPolygonMode(GL_LEFT, GL_FILL);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glPolygonMode(GL_FRONT, GL_FRONT);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glCullFace(GL_CW);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glFrontFace(GL_FRONT);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  for (float bad : {0.0f, -1.0f, -INFINITY}) {
    glPointSize(bad);
    EXPECT_EQ(error(), GL_INVALID_VALUE);
    glLineWidth(bad);
    EXPECT_EQ(error(), GL_INVALID_VALUE);
  }
  glHint(GL_FOG_HINT, GL_RGBA);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glHint(GL_RGBA, GL_NICEST);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  EXPECT_EQ(get_float(GL_POINT_SIZE), 1.0f);
  // NaN is not <= 0, so the spec (and Mesa) store it without an error; it
  // draws as size 1.
  glPointSize(NAN);
  glLineWidth(NAN);
  EXPECT_EQ(error(), GL_NO_ERROR);
  EXPECT_TRUE(std::isnan(get_float(GL_POINT_SIZE)));
  glPointSize(1.0f);
  glLineWidth(1.0f);
  context().begin_end.active = true;
  glShadeModel(GL_FLAT);
  glPolygonOffset(1, 1);
  glLineStipple(2, 2);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(get_integer(GL_LINE_STIPPLE_REPEAT), 1);
}

TEST_F(RasterStateTest, PolygonStippleStartsSolidAndRoundTrips) {
  EXPECT_EQ(context().state.polygon_stipple_pattern[7], 0xFFFFFFFFu);
  std::array<GLubyte, 128> mask{};
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = static_cast<GLubyte>(i * 37 + 1);
  glPolygonStipple(mask.data());
  // Row 0 is bytes 0–3, MSB first: pixel 0 is the top bit of byte 0.
  EXPECT_EQ(context().state.polygon_stipple_pattern[0],
            uint32_t{mask[0]} << 24 | uint32_t{mask[1]} << 16 | uint32_t{mask[2]} << 8 | mask[3]);
  std::array<GLubyte, 128> back{};
  glGetPolygonStipple(back.data());
  EXPECT_EQ(back, mask);
}

TEST_F(RasterStateTest, PolygonStippleUsesTheUnpackModes) {
  // Rows of 8 bytes (row length 64 pixels), skip one row and 8 pixels,
  // least significant bit first.
  std::array<GLubyte, 8 * 33> memory{};
  for (int row = 0; row < 32; ++row) memory[static_cast<size_t>((row + 1) * 8 + 1)] = 0x01;
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPolygonStipple(memory.data());
  for (int row = 0; row < 32; ++row)
    EXPECT_EQ(context().state.polygon_stipple_pattern[static_cast<size_t>(row)], 0x80000000u);
  // Pack with an alignment of 8 and 33-pixel rows: 8 bytes a row.
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 33);
  std::array<GLubyte, 8 * 32> packed;
  packed.fill(0x5A);
  glGetPolygonStipple(packed.data());
  EXPECT_EQ(packed[0], 0x80);
  EXPECT_EQ(packed[1], 0x00);
  EXPECT_EQ(packed[4], 0x5A) << "bits past pixel 32 of the row are untouched";
  EXPECT_EQ(packed[8], 0x80);
}

}  // namespace
}  // namespace candela::gl::testing
