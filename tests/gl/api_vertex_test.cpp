// The per-vertex commands and glBegin/glEnd through the C API: current
// state, vertex capture, errors, and what reaches the pipeline.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gl/component_conversion.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;
using VertexTest = GlTest;

Vec4 color(const Context& context) {
  return context.state.current.color;
}

TEST_F(VertexTest, ColorTypesStoreWhatMesaStores) {
  // Mesa's values, read back with glGetFloatv(GL_CURRENT_COLOR).
  glColor4b(-128, -1, 0, 127);
  EXPECT_EQ(color(context), Vec4(-1.0f, -0.00392156886f, 0.00392156886f, 1.0f));
  glColor4s(-32768, -1, 0, 32767);
  EXPECT_EQ(color(context), Vec4(-1.0f, -1.52590219e-05f, 1.52590219e-05f, 1.0f));
  glColor4i(std::numeric_limits<GLint>::min(), -1, 0, std::numeric_limits<GLint>::max());
  EXPECT_EQ(color(context), Vec4(-1.0f, -2.32830644e-10f, 2.32830644e-10f, 1.0f));
  glColor4ub(0, 1, 128, 255);
  EXPECT_EQ(color(context), Vec4(0.0f, 0.00392156886f, 0.501960814f, 1.0f));
  glColor4us(0, 1, 32768, 65535);
  EXPECT_EQ(color(context), Vec4(0.0f, 1.52590219e-05f, 0.500007629f, 1.0f));
  glColor4ui(0, 1, 0x80000000u, 0xFFFFFFFFu);
  EXPECT_EQ(color(context), Vec4(0.0f, 2.32830644e-10f, 0.5f, 1.0f));
  glColor3b(1, 2, 3);
  EXPECT_EQ(color(context), Vec4(0.011764707f, 0.0196078438f, 0.0274509825f, 1.0f));
  glColor4f(2, -1, 0.5f, 7);  // floats are not clamped when stored
  EXPECT_EQ(color(context), Vec4(2, -1, 0.5f, 7));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, EveryColorEntryPointNormalises) {
  const GLbyte b[4] = {-5, 6, 7, 8};
  const GLshort s[4] = {-500, 600, 700, 800};
  const GLint i[4] = {-50000, 60000, 70000, 80000};
  const GLubyte ub[4] = {5, 6, 7, 8};
  const GLushort us[4] = {500, 600, 700, 800};
  const GLuint ui[4] = {50000, 60000, 70000, 80000};
  const GLfloat f[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  const GLdouble d[4] = {0.5, 0.6, 0.7, 0.8};
  auto expect4 = [&](auto* v) {
    EXPECT_EQ(color(context), Vec4(normalized_to_float(v[0]), normalized_to_float(v[1]),
                                   normalized_to_float(v[2]), normalized_to_float(v[3])));
  };
  auto expect3 = [&](auto* v) {
    EXPECT_EQ(color(context), Vec4(normalized_to_float(v[0]), normalized_to_float(v[1]),
                                   normalized_to_float(v[2]), 1.0f));
  };
  // clang-format off
  glColor4bv(b); expect4(b);   glColor3bv(b); expect3(b);
  glColor4sv(s); expect4(s);   glColor3sv(s); expect3(s);
  glColor4iv(i); expect4(i);   glColor3iv(i); expect3(i);
  glColor4ubv(ub); expect4(ub); glColor3ubv(ub); expect3(ub);
  glColor4usv(us); expect4(us); glColor3usv(us); expect3(us);
  glColor4uiv(ui); expect4(ui); glColor3uiv(ui); expect3(ui);
  glColor4fv(f); expect4(f);   glColor3fv(f); expect3(f);
  glColor4dv(d); expect4(d);   glColor3dv(d); expect3(d);
  glColor4b(b[0], b[1], b[2], b[3]); expect4(b);   glColor3b(b[0], b[1], b[2]); expect3(b);
  glColor4s(s[0], s[1], s[2], s[3]); expect4(s);   glColor3s(s[0], s[1], s[2]); expect3(s);
  glColor4i(i[0], i[1], i[2], i[3]); expect4(i);   glColor3i(i[0], i[1], i[2]); expect3(i);
  glColor4ub(ub[0], ub[1], ub[2], ub[3]); expect4(ub); glColor3ub(ub[0], ub[1], ub[2]); expect3(ub);
  glColor4us(us[0], us[1], us[2], us[3]); expect4(us); glColor3us(us[0], us[1], us[2]); expect3(us);
  glColor4ui(ui[0], ui[1], ui[2], ui[3]); expect4(ui); glColor3ui(ui[0], ui[1], ui[2]); expect3(ui);
  glColor4f(f[0], f[1], f[2], f[3]); expect4(f);   glColor3f(f[0], f[1], f[2]); expect3(f);
  glColor4d(d[0], d[1], d[2], d[3]); expect4(d);   glColor3d(d[0], d[1], d[2]); expect3(d);
  // clang-format on
}

TEST_F(VertexTest, NormalTypesStoreWhatMesaStores) {
  glNormal3b(-128, 0, 127);
  EXPECT_EQ(context.state.current.normal, Vec3(-1.0f, 0.00392156886f, 1.0f));
  glNormal3s(-32768, 0, 32767);
  EXPECT_EQ(context.state.current.normal, Vec3(-1.0f, 1.52590219e-05f, 1.0f));
  glNormal3i(std::numeric_limits<GLint>::min(), 0, std::numeric_limits<GLint>::max());
  EXPECT_EQ(context.state.current.normal, Vec3(-1.0f, 2.32830644e-10f, 1.0f));
  glNormal3b(1, -1, 2);
  EXPECT_EQ(context.state.current.normal, Vec3(0.011764707f, -0.00392156886f, 0.0196078438f));
  const GLshort s[3] = {100, -200, 300};
  glNormal3sv(s);
  EXPECT_EQ(context.state.current.normal,
            Vec3(normalized_to_float(s[0]), normalized_to_float(s[1]), normalized_to_float(s[2])));
  const GLdouble d[3] = {3, -4, 5};  // not normalised to unit length either
  glNormal3dv(d);
  EXPECT_EQ(context.state.current.normal, Vec3(3, -4, 5));
  glNormal3f(0.25f, 0.5f, 2);
  EXPECT_EQ(context.state.current.normal, Vec3(0.25f, 0.5f, 2));
  const GLbyte b[3] = {-1, 0, 1};
  glNormal3bv(b);
  EXPECT_EQ(context.state.current.normal.x, -0.00392156886f);
  const GLint i[3] = {0, 0, -1};
  glNormal3iv(i);
  EXPECT_EQ(context.state.current.normal.z, -2.32830644e-10f);
}

TEST_F(VertexTest, TexCoordsFillMissingComponents) {
  glTexCoord1s(3);
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(3, 0, 0, 1));
  glTexCoord2i(4, 5);
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(4, 5, 0, 1));
  const GLdouble d[3] = {1.5, 2.5, 3.5};
  glTexCoord3dv(d);
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(1.5f, 2.5f, 3.5f, 1));
  glTexCoord4f(1, 2, 3, 4);
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(1, 2, 3, 4));
  const GLshort s[2] = {-7, 300};  // not normalised
  glTexCoord2sv(s);
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(-7, 300, 0, 1));
}

TEST_F(VertexTest, MultiTexCoordSetsTheNamedUnitAndIgnoresOthers) {
  glMultiTexCoord2f(GL_TEXTURE2, 0.5f, 0.25f);
  EXPECT_EQ(context.state.current.texcoords[2], Vec4(0.5f, 0.25f, 0, 1));
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(0, 0, 0, 1));
  const GLint v[4] = {1, 2, 3, 4};
  glMultiTexCoord4ivARB(GL_TEXTURE3, v);
  EXPECT_EQ(context.state.current.texcoords[3], Vec4(1, 2, 3, 4));
  glMultiTexCoord1d(GL_TEXTURE1, 9);
  EXPECT_EQ(context.state.current.texcoords[1], Vec4(9, 0, 0, 1));
  // Beyond our units, or not a unit: ignored without an error (as Mesa).
  glMultiTexCoord2f(GL_TEXTURE0 + pipeline::kMaxTextureUnits, 7, 7);
  glMultiTexCoord2f(0x1234, 7, 7);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  for (const Vec4& t : context.state.current.texcoords) EXPECT_NE(t.x, 7.0f);
}

TEST_F(VertexTest, VertexCapturesTheCurrentAttributes) {
  glBegin(GL_POINTS);
  glColor3f(1, 0, 0);
  glNormal3f(0, 1, 0);
  glTexCoord2f(0.5f, 0.5f);
  glMultiTexCoord3f(GL_TEXTURE1, 1, 2, 3);
  glEdgeFlag(GL_FALSE);
  glVertex2f(1, 2);
  glColor4ub(0, 255, 0, 128);
  const GLboolean flag = GL_TRUE;
  glEdgeFlagv(&flag);
  glVertex3f(3, 4, 5);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  const auto& v = draws[0].vertices;
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].position, Vec4(1, 2, 0, 1));
  EXPECT_EQ(v[0].color, Vec4(1, 0, 0, 1));
  EXPECT_EQ(v[0].normal, Vec3(0, 1, 0));
  EXPECT_EQ(v[0].texcoords[0], Vec4(0.5f, 0.5f, 0, 1));
  EXPECT_EQ(v[0].texcoords[1], Vec4(1, 2, 3, 1));
  EXPECT_FALSE(v[0].edge_flag);
  EXPECT_EQ(v[1].position, Vec4(3, 4, 5, 1));
  EXPECT_EQ(v[1].color,
            Vec4(0, 1, normalized_to_float(GLubyte{0}), normalized_to_float(GLubyte{128})));
  EXPECT_TRUE(v[1].edge_flag);
  EXPECT_EQ(v[1].normal, Vec3(0, 1, 0));  // still current
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, EveryVertexEntryPointGivesItsPosition) {
  const GLshort s[4] = {1, 2, 3, 4};
  const GLint i[4] = {5, 6, 7, 8};
  const GLfloat f[4] = {0.5f, 1.5f, 2.5f, 3.5f};
  const GLdouble d[4] = {-1, -2, -3, -4};
  glBegin(GL_POINTS);
  // clang-format off
  glVertex2s(s[0], s[1]); glVertex3s(s[0], s[1], s[2]); glVertex4s(s[0], s[1], s[2], s[3]);
  glVertex2sv(s); glVertex3sv(s); glVertex4sv(s);
  glVertex2i(i[0], i[1]); glVertex3i(i[0], i[1], i[2]); glVertex4i(i[0], i[1], i[2], i[3]);
  glVertex2iv(i); glVertex3iv(i); glVertex4iv(i);
  glVertex2f(f[0], f[1]); glVertex3f(f[0], f[1], f[2]); glVertex4f(f[0], f[1], f[2], f[3]);
  glVertex2fv(f); glVertex3fv(f); glVertex4fv(f);
  glVertex2d(d[0], d[1]); glVertex3d(d[0], d[1], d[2]); glVertex4d(d[0], d[1], d[2], d[3]);
  glVertex2dv(d); glVertex3dv(d); glVertex4dv(d);
  // clang-format on
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  const auto& v = draws[0].vertices;
  ASSERT_EQ(v.size(), 24u);
  auto expected = [](auto* p, int size) {
    return Vec4(static_cast<float>(p[0]), static_cast<float>(p[1]),
                size > 2 ? static_cast<float>(p[2]) : 0.0f,
                size > 3 ? static_cast<float>(p[3]) : 1.0f);
  };
  for (int k = 0; k < 6; ++k) {
    const int size = 2 + k % 3;
    EXPECT_EQ(v[k].position, expected(s, size)) << k;
    EXPECT_EQ(v[6 + k].position, expected(i, size)) << k;
    EXPECT_EQ(v[12 + k].position, expected(f, size)) << k;
    EXPECT_EQ(v[18 + k].position, expected(d, size)) << k;
  }
}

TEST_F(VertexTest, VertexOutsideBeginEndDoesNothing) {
  glVertex3f(1, 2, 3);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_TRUE(context.begin_end.vertices.empty());
  glBegin(GL_POINTS);
  glEnd();
  EXPECT_TRUE(draws.empty());  // an empty primitive draws nothing
}

TEST_F(VertexTest, EveryPrimitiveModeReachesThePipeline) {
  for (GLenum mode = GL_POINTS; mode <= GL_POLYGON; ++mode) {
    draws.clear();
    glBegin(mode);
    for (int k = 0; k < 7; ++k) glVertex2i(k, static_cast<GLint>(mode));
    glEnd();
    ASSERT_EQ(draws.size(), 1u) << mode;
    EXPECT_EQ(static_cast<GLenum>(draws[0].primitive), mode);
    ASSERT_EQ(draws[0].vertices.size(), 7u);
    for (int k = 0; k < 7; ++k) EXPECT_EQ(draws[0].vertices[k].position, Vec4(k, mode, 0, 1));
    EXPECT_FALSE(context.begin_end.active);
  }
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, BeginEndErrors) {
  glBegin(GL_TRIANGLES + 100);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  EXPECT_FALSE(context.begin_end.active);
  glEnd();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);

  glBegin(GL_LINES);
  glVertex2f(0, 0);
  glBegin(GL_TRIANGLES);  // nested: error, the first primitive goes on
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glBegin(0x1234);  // inside: GL_INVALID_OPERATION wins over the bad mode (Mesa)
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glVertex2f(1, 1);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].primitive, pipeline::Primitive::kLines);
  EXPECT_EQ(draws[0].vertices.size(), 2u);
  glEnd();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
}

TEST_F(VertexTest, FirstErrorIsKept) {
  glEnd();
  glBegin(0x1234);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, AttributeCommandsAreLegalInsideBeginEnd) {
  glBegin(GL_POINTS);
  glColor3f(1, 1, 1);
  glNormal3f(1, 0, 0);
  glTexCoord1f(1);
  glMultiTexCoord1f(GL_TEXTURE1, 1);
  glEdgeFlag(GL_TRUE);
  glIndexi(3);
  glIndexfv(nullptr);  // a NULL vector is ignored
  glVertex2f(0, 0);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(context.state.current.index, 3.0f);  // kept in an RGBA context (§2.7)
}

TEST_F(VertexTest, RectIsAQuadOfFourCornersAsInMesa) {
  glColor3f(0, 0, 1);
  glRectf(1, 2, 3, 4);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].primitive, pipeline::Primitive::kQuads);
  const auto& v = draws[0].vertices;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].position, Vec4(1, 2, 0, 1));
  EXPECT_EQ(v[1].position, Vec4(3, 2, 0, 1));
  EXPECT_EQ(v[2].position, Vec4(3, 4, 0, 1));
  EXPECT_EQ(v[3].position, Vec4(1, 4, 0, 1));
  EXPECT_EQ(v[0].color, Vec4(0, 0, 1, 1));

  const GLshort a[2] = {-1, -2}, b[2] = {5, 6};
  glRectsv(a, b);
  const GLdouble c[2] = {0.5, 0.5}, d[2] = {1.5, 2.5};
  glRectdv(c, d);
  glRecti(1, 1, 2, 2);
  glRectd(0, 0, -1, -1);  // clockwise corners are kept as given
  const GLint ia[2] = {-1, -2}, ib[2] = {5, 6};
  glRectiv(ia, ib);
  glRects(1, 2, 3, 4);
  const GLfloat e[2] = {0, 0}, f[2] = {1, 1};
  glRectfv(e, f);
  ASSERT_EQ(draws.size(), 8u);
  EXPECT_EQ(draws[1].vertices[2].position, Vec4(5, 6, 0, 1));
  EXPECT_EQ(draws[2].vertices[1].position, Vec4(1.5f, 0.5f, 0, 1));
  EXPECT_EQ(draws[4].vertices[2].position, Vec4(-1, -1, 0, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, RectInsideBeginEndIsAnError) {
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glRectf(0, 0, 1, 1);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(context.begin_end.vertices.size(), 1u);
  EXPECT_EQ(context.begin_end.primitive, pipeline::Primitive::kTriangles);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, NonFiniteCoordinatesAreStoredNotRejected) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  glBegin(GL_TRIANGLES);
  glColor4f(nan, inf, -inf, 1e30f);
  glVertex3f(nan, inf, 1e30f);
  glVertex4d(1e300, -1e300, 0, 0);
  glVertex2f(0, 0);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_TRUE(std::isnan(draws[0].vertices[0].position.x));
  EXPECT_TRUE(std::isinf(draws[0].vertices[1].position.x));  // the double overflows to inf
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(VertexTest, NoCurrentContextIsHarmless) {
  set_current_context(nullptr);
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glColor3f(1, 1, 1);
  glEnd();
  glRectf(0, 0, 1, 1);
  set_current_context(&context);
  EXPECT_FALSE(context.begin_end.active);
  EXPECT_TRUE(draws.empty());
}

}  // namespace
}  // namespace candela::gl
