// The evaluators through the C API (spec 1.5 §5.1), white-box: which
// vertices reach the pipeline, with which attributes, and the spec's rules
// where Mesa departs from them (the current values after an evaluation,
// the QUAD_STRIP rows of glEvalMesh2), plus the limits that keep hostile
// arguments from hanging or crashing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;
using EvaluatorTest = GlTest;

constexpr float kLine[2][3] = {{0, 0, 0}, {4, 8, 0}};

void expect_near(Vec4 actual, Vec4 expected, float tolerance = 1e-6f) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

TEST_F(EvaluatorTest, CurrentValuesAreNotChangedByEvaluation) {
  const float colors[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 0.5f}};
  const float normals[2][3] = {{1, 0, 0}, {0, 1, 0}};
  const float texcoords[2][1] = {{2}, {6}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &kLine[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &colors[0][0]);
  glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &normals[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, &texcoords[0][0]);
  for (GLenum map : {GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1})
    glEnable(map);
  glColor4f(0.2f, 0.3f, 0.4f, 0.6f);
  glNormal3f(0, 0.6f, 0.8f);
  glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
  glBegin(GL_LINES);
  glEvalCoord1f(0.25f);
  glVertex3f(9, 9, 9);  // takes the current values, not the evaluated ones
  glEnd();
  glMapGrid1f(4, 0, 1);
  glEvalMesh1(GL_LINE, 0, 4);
  ASSERT_EQ(draws.size(), 2u);
  const pipeline::VertexInput& evaluated = draws[0].vertices[0];
  expect_near(evaluated.position, {1, 2, 0, 1});
  expect_near(evaluated.color, {0.75f, 0, 0.25f, 0.875f});
  EXPECT_EQ(evaluated.normal, Vec3(0.75f, 0.25f, 0));  // not normalized
  expect_near(evaluated.texcoords[0], {3, 0, 0, 1});
  const pipeline::VertexInput& plain = draws[0].vertices[1];
  EXPECT_EQ(plain.color, Vec4(0.2f, 0.3f, 0.4f, 0.6f));
  EXPECT_EQ(plain.normal, Vec3(0, 0.6f, 0.8f));
  EXPECT_EQ(plain.texcoords[0], Vec4(0.1f, 0.2f, 0.3f, 0.4f));
  // Mesa changes the current colour and texture coordinates here.
  EXPECT_EQ(context.state.current.color, Vec4(0.2f, 0.3f, 0.4f, 0.6f));
  EXPECT_EQ(context.state.current.normal, Vec3(0, 0.6f, 0.8f));
  EXPECT_EQ(context.state.current.texcoords[0], Vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(EvaluatorTest, NoVertexMapMeansNoVertex) {
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &kLine[0][0]);
  glEnable(GL_MAP1_COLOR_4);  // enabled, but without a vertex map nothing is issued
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEvalPoint1(0);
  glEnd();
  EXPECT_TRUE(draws.empty());
}

TEST_F(EvaluatorTest, Vertex4OverridesVertex3AndTheWidestTextureMapWins) {
  const float homogeneous[2][4] = {{0, 0, 0, 1}, {2, 2, 2, 2}};
  const float tc2[2][2] = {{5, 5}, {5, 5}};
  const float tc4[2][4] = {{0, 0.5f, 1, 1}, {1, 0.5f, 0, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &kLine[0][0]);
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, &homogeneous[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, &tc2[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_4, 0, 1, 4, 2, &tc4[0][0]);
  for (GLenum map :
       {GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_4})
    glEnable(map);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  expect_near(draws[0].vertices[0].position, {1, 1, 1, 1.5f});
  expect_near(draws[0].vertices[0].texcoords[0], {0.5f, 0.5f, 0.5f, 1});
}

TEST_F(EvaluatorTest, AutoNormalIsTheUnitSurfaceNormalAndOverridesTheNormalMap) {
  // The plane z = 0 spanned by u → +x (length 3) and v → +y (length 2).
  const float plane[2][2][3] = {{{0, 0, 0}, {0, 2, 0}}, {{3, 0, 0}, {3, 2, 0}}};
  const float normal[3] = {1, 0, 0};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 0, 1, 3, 1, normal);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnable(GL_AUTO_NORMAL);  // an error inside glBegin: still off
  glEnd();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEnable(GL_AUTO_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  // Reversed u domain: derivatives are taken in the map's [0, 1] (Mesa's
  // choice), so the normal keeps its direction.
  glMap2f(GL_MAP2_VERTEX_3, 1, 0, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  ASSERT_EQ(draws.size(), 3u);
  EXPECT_EQ(draws[0].vertices[0].normal, Vec3(1, 0, 0));
  EXPECT_EQ(draws[1].vertices[0].normal, Vec3(0, 0, 1));
  expect_near(draws[1].vertices[0].position, {1.5f, 1, 0, 1});
  EXPECT_EQ(draws[2].vertices[0].normal, Vec3(0, 0, 1));
}

TEST_F(EvaluatorTest, AutoNormalOfARationalSurfaceIsTheNormalOfTheProjectedSurface) {
  // The plane z = x / 2 with weights growing along u: p/w stays on it.
  const float points[2][2][4] = {{{0, 0, 0, 1}, {0, 1, 0, 1}}, {{2, 0, 1, 2}, {2, 2, 1, 2}}};
  glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 2, 0, 1, 4, 2, &points[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  glEnable(GL_AUTO_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.3f, 0.6f);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  const Vec3 n = draws[0].vertices[0].normal;
  const float s = 1 / std::sqrt(1.25f);  // (-1/2, 0, 1) normalized
  EXPECT_NEAR(n.x, -0.5f * s, 1e-6f);
  EXPECT_NEAR(n.y, 0, 1e-6f);
  EXPECT_NEAR(n.z, s, 1e-6f);
}

TEST_F(EvaluatorTest, FillMeshIsTheSpecsQuadStripsWithExactEndPoints) {
  const float plane[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(3, 0, 0.7f, 2, 0, 1);
  glEvalMesh2(GL_FILL, 1, 3, 0, 2);
  // Split like Mesa's triangle strips while drawn (pipeline::DrawState::
  // evaluator_mesh), and an ordinary glBegin(GL_QUAD_STRIP) afterwards.
  EXPECT_FALSE(context.begin_end.evaluator_mesh);
  ASSERT_EQ(draws.size(), 2u);  // rows j = 0, 1
  for (int row = 0; row < 2; ++row) {
    EXPECT_EQ(draws[static_cast<size_t>(row)].primitive, pipeline::Primitive::kQuadStrip);
    const auto& v = draws[static_cast<size_t>(row)].vertices;
    ASSERT_EQ(v.size(), 6u);
    // (u_i, v_j), (u_i, v_j+1) for i = 1 … 3; u_3 = 0.7 exactly (i = n).
    EXPECT_FLOAT_EQ(v[0].position.x, 0.7f / 3);
    EXPECT_EQ(v[4].position.x, 0.7f);
    EXPECT_EQ(v[0].position.y, 0.5f * static_cast<float>(row));
    EXPECT_EQ(v[1].position.y, 0.5f * static_cast<float>(row + 1));
  }
}

TEST_F(EvaluatorTest, LineMeshDrawsRowsThenColumnsAndPointMeshOnePrimitive) {
  const float plane[2][2][3] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(4, 0, 1, 2, 0, 1);
  glEvalMesh2(GL_LINE, 0, 4, 0, 2);
  ASSERT_EQ(draws.size(), 3u + 5u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(draws[k].vertices.size(), 5u);  // along u
  for (size_t k = 3; k < 8; ++k) EXPECT_EQ(draws[k].vertices.size(), 3u);  // along v
  EXPECT_EQ(draws[0].primitive, pipeline::Primitive::kLineStrip);
  draws.clear();
  glEvalMesh2(GL_POINT, 0, 4, 0, 2);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].primitive, pipeline::Primitive::kPoints);
  EXPECT_EQ(draws[0].vertices.size(), 15u);
}

TEST_F(EvaluatorTest, HugeMeshesAreOutOfMemoryNotAHang) {
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &kLine[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEvalMesh1(GL_POINT, std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::max());
  EXPECT_EQ(take_error(), GL_OUT_OF_MEMORY);
  glEvalMesh2(GL_FILL, 0, std::numeric_limits<GLint>::max(), 0, std::numeric_limits<GLint>::max());
  EXPECT_EQ(take_error(), GL_OUT_OF_MEMORY);
  glEvalMesh2(GL_POINT, 0, 1 << 11, 0, 1 << 11);  // (2^11 + 1)^2 > 2^22 points
  EXPECT_EQ(take_error(), GL_OUT_OF_MEMORY);
  EXPECT_TRUE(draws.empty());
}

TEST_F(EvaluatorTest, NonFiniteArgumentsNeitherCrashNorError) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  glMap1f(GL_MAP1_VERTEX_3, nan, 1, 3, 2, &kLine[0][0]);  // NaN != 1: accepted
  glMapGrid1f(3, -inf, inf);
  glEnable(GL_MAP1_VERTEX_3);
  glBegin(GL_LINE_STRIP);
  glEvalCoord1f(nan);
  glEvalCoord1f(inf);
  glEnd();
  glEvalMesh1(GL_LINE, 0, 3);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(EvaluatorTest, NullPointersAreRejectedOrIgnored) {
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);  // Mesa accepts it, without points
  GLint order[2] = {0, 0};
  glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
  EXPECT_EQ(order[0], 1);
  glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, nullptr);
  glEvalCoord2fv(nullptr);
  glEvalCoord1dv(nullptr);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(EvaluatorTest, CompiledMapKeepsItsPointsAndReportsErrorsWhenCalled) {
  float line[2][3] = {{0, 0, 0}, {4, 8, 0}};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &line[0][0]);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, &line[0][0]);  // stride < 3
  glEndList();
  line[1][0] = 100;
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glCallList(list);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  GLfloat coefficients[6];
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coefficients);
  EXPECT_EQ(coefficients[3], 4);  // the value at compile time
}

TEST_F(EvaluatorTest, EvalBitSavesGridsAndEnablesButNotMaps) {
  glMapGrid2f(5, 1, 2, 6, 3, 4);
  glEnable(GL_MAP2_VERTEX_4);
  glPushAttrib(GL_EVAL_BIT);
  glMapGrid2f(1, 0, 1, 1, 0, 1);
  glDisable(GL_MAP2_VERTEX_4);
  glMap1f(GL_MAP1_VERTEX_3, 2, 3, 3, 2, &kLine[0][0]);
  glPopAttrib();
  const EvalState& e = context.state.eval;
  EXPECT_EQ(e.map2_grid_u_segments, 5);
  EXPECT_EQ(e.map2_grid_v2, 4);
  EXPECT_TRUE(glIsEnabled(GL_MAP2_VERTEX_4));
  EXPECT_EQ(context.evaluator_maps.curve(MapTarget::kVertex3).u1, 2);  // maps are not attributes
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl
