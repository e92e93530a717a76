// Matrix modes and stacks against core/transform.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/transform.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using MatrixTest = OsmesaTest;

Mat4 get_matrix(GLenum name) {
  GLfloat m[16];
  glGetFloatv(name, m);
  return Mat4::from_column_major(m);
}

void expect_near(const Mat4& a, const Mat4& b, float tolerance = 1e-5f) {
  for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(a.elements[i], b.elements[i], tolerance) << i;
}

TEST_F(MatrixTest, TransformsCompose) {
  glTranslatef(1, 2, 3);
  glRotatef(30, 0, 0, 2);
  glScaled(2, 3, 4);
  Mat4 expected = translate({1, 2, 3}) * rotate(30, {0, 0, 1}) * scale({2, 3, 4});
  expect_near(get_matrix(GL_MODELVIEW_MATRIX), expected);
  expect_near(get_matrix(GL_TRANSPOSE_MODELVIEW_MATRIX), transpose(expected));
  EXPECT_EQ(get_matrix(GL_PROJECTION_MATRIX), Mat4::identity());
}

TEST_F(MatrixTest, LoadAndMultiplyInEveryForm) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(-3, 3);
  Mat4 a, b;
  for (size_t i = 0; i < 16; ++i) a.elements[i] = value(random), b.elements[i] = value(random);
  GLdouble ad[16], bd[16];
  for (size_t i = 0; i < 16; ++i) ad[i] = a.elements[i], bd[i] = b.elements[i];

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(a.data());
  glMultMatrixd(bd);
  expect_near(get_matrix(GL_PROJECTION_MATRIX), a * b, 1e-4f);
  Mat4 at = transpose(a), bt = transpose(b);
  glLoadTransposeMatrixf(at.data());
  GLdouble btd[16];
  for (size_t i = 0; i < 16; ++i) btd[i] = bt.elements[i];
  glMultTransposeMatrixd(btd);
  expect_near(get_matrix(GL_PROJECTION_MATRIX), a * b, 1e-4f);
  glLoadMatrixd(ad);
  glMultTransposeMatrixf(bt.data());
  expect_near(get_matrix(GL_PROJECTION_MATRIX), a * b, 1e-4f);
  glLoadTransposeMatrixd(btd);
  expect_near(get_matrix(GL_PROJECTION_MATRIX), b);
  glLoadIdentity();
  EXPECT_EQ(get_matrix(GL_PROJECTION_MATRIX), Mat4::identity());
  EXPECT_EQ(get_matrix(GL_MODELVIEW_MATRIX), Mat4::identity());
}

TEST_F(MatrixTest, FrustumAndOrtho) {
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 2, -3, 4, 0.5, 10);
  expect_near(get_matrix(GL_PROJECTION_MATRIX), frustum(-1, 2, -3, 4, 0.5f, 10));
  glLoadIdentity();
  glOrtho(-1, 2, -3, 4, -5, 6);
  expect_near(get_matrix(GL_PROJECTION_MATRIX), ortho(-1, 2, -3, 4, -5, 6));
  EXPECT_EQ(error(), GL_NO_ERROR);
  Mat4 before = get_matrix(GL_PROJECTION_MATRIX);
  const double bad_frustums[][6] = {{0, 1, 0, 1, 0, 1}, {0, 1, 0, 1, 1, 1},  {0, 0, 0, 1, 1, 2},
                                    {0, 1, 2, 2, 1, 2}, {0, 1, 0, 1, -1, 2}, {0, 1, 0, 1, 1, -2}};
  for (const auto& f : bad_frustums) {
    glFrustum(f[0], f[1], f[2], f[3], f[4], f[5]);
    EXPECT_EQ(error(), GL_INVALID_VALUE);
  }
  glFrustum(0, 1, 0, 1, 2, 1);  // near > far is allowed
  EXPECT_EQ(error(), GL_NO_ERROR);
  glLoadMatrixf(before.data());
  const double bad_orthos[][6] = {{0, 1, 0, 1, 1, 1}, {1, 1, 0, 1, 0, 1}, {0, 1, 3, 3, 0, 1}};
  for (const auto& o : bad_orthos) {
    glOrtho(o[0], o[1], o[2], o[3], o[4], o[5]);
    EXPECT_EQ(error(), GL_INVALID_VALUE);
  }
  EXPECT_EQ(get_matrix(GL_PROJECTION_MATRIX), before) << "an erroneous call has no effect";
}

TEST_F(MatrixTest, StacksOverflowAndUnderflowAtMesasDepths) {
  struct Case {
    GLenum mode, depth_name;
    int max_depth;
  };
  for (Case c : {Case{GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, 32},
                 Case{GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, 32},
                 Case{GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, 10}}) {
    glMatrixMode(c.mode);
    glPopMatrix();
    EXPECT_EQ(error(), GL_STACK_UNDERFLOW);
    glTranslatef(1, 0, 0);
    for (int depth = 1; depth < c.max_depth; ++depth) {
      glPushMatrix();
      glTranslatef(1, 0, 0);
    }
    EXPECT_EQ(error(), GL_NO_ERROR);
    EXPECT_EQ(get_integer(c.depth_name), c.max_depth);
    glPushMatrix();
    EXPECT_EQ(error(), GL_STACK_OVERFLOW);
    EXPECT_EQ(get_integer(c.depth_name), c.max_depth);
    for (int depth = c.max_depth; depth > 1; --depth) glPopMatrix();
    EXPECT_EQ(error(), GL_NO_ERROR);
    GLfloat m[16];
    glGetFloatv(c.mode == GL_MODELVIEW    ? GL_MODELVIEW_MATRIX
                : c.mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                          : GL_TEXTURE_MATRIX,
                m);
    EXPECT_EQ(m[12], 1.0f) << "the bottom matrix is back";
  }
}

TEST_F(MatrixTest, TextureStackIsPerUnit) {
  glMatrixMode(GL_TEXTURE);
  context().active_texture = GL_TEXTURE2;
  glScalef(2, 2, 2);
  context().active_texture = GL_TEXTURE0;
  EXPECT_EQ(get_matrix(GL_TEXTURE_MATRIX), Mat4::identity());
  EXPECT_EQ(context().texture_matrices[2].top(), scale({2, 2, 2}));
}

TEST_F(MatrixTest, Errors) {
  glMatrixMode(GL_COLOR);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glMatrixMode(GL_TEXTURE + 1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  EXPECT_EQ(get_integer(GL_MATRIX_MODE), GL_MODELVIEW);
  context().begin_end.active = true;
  glTranslatef(1, 2, 3);
  glPushMatrix();
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_matrix(GL_MODELVIEW_MATRIX), Mat4::identity());
  EXPECT_EQ(get_integer(GL_MODELVIEW_STACK_DEPTH), 1);
}

TEST_F(MatrixTest, NonFiniteArgumentsDoNotCrash) {
  float inf = INFINITY, nan = NAN;
  glRotatef(nan, 1, 0, 0);
  glRotatef(45, 0, 0, 0);
  glTranslatef(inf, nan, 1e30f);
  glScalef(1e30f, -inf, 0);
  glFrustum(-inf, inf, nan, 1, 1, 2);
  glOrtho(nan, nan, 0, 1, 0, 1);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl::testing
