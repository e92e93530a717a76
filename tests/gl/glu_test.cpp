// The GLU subset: matrices against their GLU 1.3 definitions, project /
// unproject round trips, strings, and the quadrics' geometry (every vertex
// on the surface, normals facing the chosen orientation, errors through the
// GLU_ERROR callback). Pixel agreement with Mesa's GLU is the conformance
// suite's job (tests/conformance/programs/glu_*.c).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gl/glu_quadric.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl {
namespace {

using testing::OsmesaTest;

struct Drawn {
  pipeline::Primitive primitive;
  std::vector<pipeline::VertexInput> vertices;
};

class GluTest : public OsmesaTest {
 protected:
  GluTest() {
    context().draw_observer = [this](pipeline::Primitive p,
                                     std::span<const pipeline::VertexInput> v) {
      drawn.push_back({p, {v.begin(), v.end()}});
    };
  }
  std::vector<double> matrix(GLenum which) {
    std::vector<double> m(16);
    glGetDoublev(which, m.data());
    return m;
  }
  size_t vertex_count() const {
    size_t n = 0;
    for (const Drawn& d : drawn) n += d.vertices.size();
    return n;
  }
  std::vector<Drawn> drawn;
};

GLenum last_quadric_error = 0;
void GLAPIENTRY record_quadric_error(GLenum error) {
  last_quadric_error = error;
}

TEST_F(GluTest, PerspectiveIsTheGluMatrix) {
  glMatrixMode(GL_PROJECTION);
  gluPerspective(90.0, 2.0, 1.0, 11.0);
  const std::vector<double> m = matrix(GL_PROJECTION_MATRIX);
  const double expected[16] = {0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1.2, -1, 0, 0, -2.2, 0};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i], expected[i], 1e-6) << i;
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST_F(GluTest, DegeneratePerspectiveLeavesTheMatrix) {
  glMatrixMode(GL_PROJECTION);
  gluPerspective(0.0, 1.0, 1.0, 10.0);
  gluPerspective(60.0, 0.0, 1.0, 10.0);
  gluPerspective(60.0, 1.0, 5.0, 5.0);
  const std::vector<double> m = matrix(GL_PROJECTION_MATRIX);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(m[i], i % 5 == 0 ? 1.0 : 0.0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

// The eye goes to the origin, the centre onto −z, and up into the y ≥ 0 half
// of the x = 0 plane.
TEST_F(GluTest, LookAtMapsTheViewToTheAxes) {
  gluLookAt(3, 4, 5, 1, 1, 1, 0, 1, 0);
  double projection[16], identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::copy(identity, identity + 16, projection);
  const GLint viewport[4] = {0, 0, 2, 2};  // window = eye x, y + 1
  const std::vector<double> model = matrix(GL_MODELVIEW_MATRIX);
  double x, y, z;
  ASSERT_TRUE(gluProject(3, 4, 5, model.data(), projection, viewport, &x, &y, &z));
  EXPECT_NEAR(x, 1.0, 1e-5);
  EXPECT_NEAR(y, 1.0, 1e-5);
  EXPECT_NEAR(z, 0.5, 1e-5);
  ASSERT_TRUE(gluProject(1, 1, 1, model.data(), projection, viewport, &x, &y, &z));
  const double distance = std::sqrt(4.0 + 9.0 + 16.0);
  EXPECT_NEAR(x, 1.0, 1e-5);
  EXPECT_NEAR(y, 1.0, 1e-5);
  EXPECT_NEAR((z - 0.5) * 2.0, -distance, 1e-5);
  ASSERT_TRUE(gluProject(3, 5, 5, model.data(), projection, viewport, &x, &y, &z));
  EXPECT_NEAR(x, 1.0, 1e-5);
  EXPECT_GT(y, 1.0);
}

TEST_F(GluTest, Ortho2DIsOrthoWithUnitDepth) {
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(-2, 6, 1, 5);
  const std::vector<double> m = matrix(GL_PROJECTION_MATRIX);
  EXPECT_NEAR(m[0], 0.25, 1e-7);
  EXPECT_NEAR(m[5], 0.5, 1e-7);
  EXPECT_NEAR(m[10], -1.0, 1e-7);
  EXPECT_NEAR(m[12], -0.5, 1e-7);
  EXPECT_NEAR(m[13], -1.5, 1e-7);
  EXPECT_NEAR(m[14], 0.0, 1e-7);
}

// The pick region's corners land on the corners of clip space.
TEST_F(GluTest, PickMatrixMapsTheRegionOntoClipSpace) {
  GLint viewport[4] = {10, 20, 200, 100};
  glMatrixMode(GL_PROJECTION);
  gluPickMatrix(60, 70, 20, 10, viewport);
  const std::vector<double> m = matrix(GL_PROJECTION_MATRIX);
  auto to_clip = [&](double wx, double wy, int axis) {
    // Window → NDC of the unpicked viewport, then through the pick matrix.
    const double nx = (wx - viewport[0]) / viewport[2] * 2 - 1;
    const double ny = (wy - viewport[1]) / viewport[3] * 2 - 1;
    return axis == 0 ? m[0] * nx + m[12] : m[5] * ny + m[13];
  };
  EXPECT_NEAR(to_clip(50, 65, 0), -1.0, 1e-5);
  EXPECT_NEAR(to_clip(70, 75, 0), 1.0, 1e-5);
  EXPECT_NEAR(to_clip(50, 65, 1), -1.0, 1e-5);
  EXPECT_NEAR(to_clip(70, 75, 1), 1.0, 1e-5);
  gluPickMatrix(60, 70, 0, 10, viewport);  // an empty region changes nothing
  EXPECT_EQ(matrix(GL_PROJECTION_MATRIX), m);
}

TEST_F(GluTest, UnProjectInvertsProject) {
  glMatrixMode(GL_PROJECTION);
  gluPerspective(50.0, 1.5, 0.5, 40.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(1, 2, 8, 0, 0, 0, 0, 1, 0);
  glRotatef(30, 1, 1, 0);
  const std::vector<double> model = matrix(GL_MODELVIEW_MATRIX);
  const std::vector<double> projection = matrix(GL_PROJECTION_MATRIX);
  const GLint viewport[4] = {5, 7, 320, 200};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const double p[3] = {coordinate(random), coordinate(random), coordinate(random)};
    double w[3], back[3];
    ASSERT_TRUE(gluProject(p[0], p[1], p[2], model.data(), projection.data(), viewport, &w[0],
                           &w[1], &w[2]));
    ASSERT_TRUE(gluUnProject(w[0], w[1], w[2], model.data(), projection.data(), viewport, &back[0],
                             &back[1], &back[2]));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], p[i], 1e-6);
    double four[4];
    const double depth = 0.25 + 0.5 * w[2];  // the same depth in a range [0.25, 0.75]
    ASSERT_TRUE(gluUnProject4(w[0], w[1], depth, 1.0, model.data(), projection.data(), viewport,
                              0.25, 0.75, &four[0], &four[1], &four[2], &four[3]));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(four[i] / four[3], p[i], 1e-6);
  }
}

TEST_F(GluTest, ProjectAndUnProjectRefuseWhatHasNoAnswer) {
  const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const double singular[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
  const double zero_w[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
  const GLint viewport[4] = {0, 0, 10, 10};
  double x = 7, y = 7, z = 7;
  EXPECT_FALSE(gluProject(1, 2, 3, identity, zero_w, viewport, &x, &y, &z));
  EXPECT_FALSE(gluUnProject(1, 2, 0.5, identity, singular, viewport, &x, &y, &z));
  EXPECT_EQ(x, 7.0);  // outputs untouched on failure
  EXPECT_FALSE(gluProject(1, 2, 3, nullptr, identity, viewport, &x, &y, &z));
}

TEST(GluStrings, ErrorStringsVersionAndExtensions) {
  auto text = [](GLenum code) {
    const GLubyte* s = gluErrorString(code);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
  };
  EXPECT_EQ(text(GL_NO_ERROR), "no error");
  EXPECT_EQ(text(GL_INVALID_ENUM), "invalid enumerant");
  EXPECT_EQ(text(GL_STACK_UNDERFLOW), "stack underflow");
  EXPECT_EQ(text(GLU_INVALID_VALUE), "invalid value");
  EXPECT_EQ(text(GLU_INCOMPATIBLE_GL_VERSION), "incompatible gl version");
  EXPECT_EQ(text(GLU_TESS_ERROR6), "need combine callback");
  EXPECT_EQ(text(GLU_NURBS_ERROR37), "NURBS error 37");
  EXPECT_EQ(text(12345), "(null)");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluGetString(GLU_VERSION)), "1.3");
  EXPECT_EQ(gluGetString(GL_VENDOR), nullptr);
  auto check = [](const char* name, const char* list) {
    return gluCheckExtension(reinterpret_cast<const GLubyte*>(name),
                             reinterpret_cast<const GLubyte*>(list));
  };
  EXPECT_TRUE(check("GL_A", "GL_B GL_A"));
  EXPECT_TRUE(check("GL_B", "GL_B  GL_A "));
  EXPECT_FALSE(check("GL_", "GL_B GL_A"));
  EXPECT_FALSE(check("GL_A GL_B", "GL_A GL_B"));
  EXPECT_FALSE(check("", ""));
  EXPECT_FALSE(check(nullptr, "GL_A"));
}

TEST_F(GluTest, SphereVerticesLieOnTheSphereWithOutwardNormals) {
  GLUquadric* q = gluNewQuadric();
  gluSphere(q, 2.0, 12, 7);
  ASSERT_FALSE(drawn.empty());
  // Two polar fans (1 + 13 vertices each) and five bands of 2 × 13.
  EXPECT_EQ(vertex_count(), 2u * 14 + 5u * 26);
  EXPECT_EQ(drawn.front().primitive, pipeline::Primitive::kTriangleFan);
  for (const Drawn& d : drawn)
    for (const pipeline::VertexInput& v : d.vertices) {
      const Vec3 p{v.position.x, v.position.y, v.position.z};
      EXPECT_NEAR(length(p), 2.0f, 1e-5f);
      EXPECT_GT(dot(v.normal, p), 1.9f);  // unit, along the radius
    }
  drawn.clear();
  gluQuadricOrientation(q, GLU_INSIDE);
  gluQuadricTexture(q, GL_TRUE);  // no fans: every stack is a band
  gluSphere(q, 1.0, 6, 4);
  EXPECT_EQ(vertex_count(), 4u * 14);
  for (const Drawn& d : drawn) {
    EXPECT_EQ(d.primitive, pipeline::Primitive::kQuadStrip);
    for (const pipeline::VertexInput& v : d.vertices) {
      const Vec3 p{v.position.x, v.position.y, v.position.z};
      EXPECT_LT(dot(v.normal, p), -0.99f);
      EXPECT_GE(v.texcoords[0].x, 0.0f);
      EXPECT_LE(v.texcoords[0].y, 1.0f);
    }
  }
  gluDeleteQuadric(q);
}

TEST_F(GluTest, CylinderAndDiskStayOnTheirSurfaces) {
  GLUquadric* q = gluNewQuadric();
  gluCylinder(q, 1.0, 0.5, 2.0, 10, 3);
  EXPECT_EQ(vertex_count(), 3u * 22);
  for (const Drawn& d : drawn)
    for (const pipeline::VertexInput& v : d.vertices) {
      const float r = std::hypot(v.position.x, v.position.y);
      EXPECT_NEAR(r, 1.0f - 0.25f * v.position.z, 1e-5f);
      EXPECT_GE(v.position.z, 0.0f);
      EXPECT_LE(v.position.z, 2.0f);
    }
  drawn.clear();
  gluPartialDisk(q, 0.5, 1.5, 8, 2, 45.0, -90.0);
  for (const Drawn& d : drawn)
    for (const pipeline::VertexInput& v : d.vertices) {
      const float r = std::hypot(v.position.x, v.position.y);
      EXPECT_GE(r, 0.5f - 1e-5f);
      EXPECT_LE(r, 1.5f + 1e-5f);
      EXPECT_EQ(v.position.z, 0.0f);
      EXPECT_EQ(v.normal.z, 1.0f);
      // The arc runs from −45° to 45° measured from +y towards +x.
      EXPECT_GE(v.position.y, std::fabs(v.position.x) - 1e-5f);
    }
  drawn.clear();
  gluDisk(q, 0.0, 1.0, 6, 3);  // a fan in the middle, then two rings
  ASSERT_EQ(drawn.size(), 3u);
  EXPECT_EQ(drawn[0].primitive, pipeline::Primitive::kTriangleFan);
  gluDeleteQuadric(q);
}

TEST_F(GluTest, QuadricErrorsGoToTheCallbackAndDrawNothing) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&record_quadric_error));
  const struct {
    void (*call)(GLUquadric*);
    GLenum expected;
  } cases[] = {
      {[](GLUquadric* o) { gluSphere(o, -1.0, 8, 8); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluSphere(o, NAN, 8, 8); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluSphere(o, 1.0, 1, 8); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluCylinder(o, 1.0, 1.0, -2.0, 8, 1); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluCylinder(o, 0.0, 0.0, 0.0, 8, 1); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluDisk(o, 2.0, 1.0, 8, 1); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluDisk(o, 0.0, 1.0, 8, 0); }, GLU_INVALID_VALUE},
      {[](GLUquadric* o) { gluQuadricDrawStyle(o, GL_LINE); }, GLU_INVALID_ENUM},
      {[](GLUquadric* o) { gluQuadricNormals(o, GL_SMOOTH); }, GLU_INVALID_ENUM},
      {[](GLUquadric* o) { gluQuadricOrientation(o, 0); }, GLU_INVALID_ENUM},
  };
  for (const auto& c : cases) {
    last_quadric_error = 0;
    c.call(q);
    EXPECT_EQ(last_quadric_error, c.expected);
  }
  EXPECT_TRUE(drawn.empty());
  EXPECT_EQ(q->draw_style, GLenum(GLU_FILL));  // bad enums changed nothing
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));     // GLU errors are not GL errors
  gluSphere(nullptr, 1.0, 8, 8);               // no object: nothing happens
  gluDeleteQuadric(q);
}

TEST_F(GluTest, QuadricsCompileIntoDisplayLists) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricDrawStyle(q, GLU_LINE);
  gluSphere(q, 1.0, 9, 5);
  const size_t immediate = vertex_count();
  drawn.clear();
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  gluSphere(q, 1.0, 9, 5);
  glEndList();
  EXPECT_TRUE(drawn.empty());
  glCallList(list);
  EXPECT_EQ(vertex_count(), immediate);
  EXPECT_EQ(drawn.front().primitive, pipeline::Primitive::kLineStrip);
  gluDeleteQuadric(q);
}

TEST(GluUnimplemented, ConstructorsReturnNull) {
  EXPECT_EQ(gluNewTess(), nullptr);
  EXPECT_EQ(gluNewNurbsRenderer(), nullptr);
  gluTessVertex(nullptr, nullptr, nullptr);  // accepted, does nothing
}

// gluBuild3DMipmaps* (glu_mipmap_3d.cpp): GLU's error codes, and the
// levels down to 1 × 1 × 1 (their texels are the conformance program
// texture_3d_mipmap's, against Mesa's GLU).
TEST_F(GluTest, Build3DMipmapsChecksAndLoadsEveryLevel) {
  std::vector<unsigned char> pixels(4 * 4 * 2 * 4, 100);
  EXPECT_EQ(
      gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data()),
      GLU_INVALID_VALUE);
  EXPECT_EQ(
      gluBuild3DMipmaps(GL_TEXTURE_2D, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data()),
      GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 1, 1, 1, GL_RGBA, GL_RGBA, pixels.data()),
            GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5,
                              pixels.data()),
            GLU_INVALID_OPERATION);
  EXPECT_EQ(gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0,
                                   3, pixels.data()),
            GLU_INVALID_VALUE);  // a 4 × 4 × 2 volume has levels 0 … 2
  ASSERT_EQ(
      gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data()),
      0);
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
  const int expected[3][3] = {{4, 4, 2}, {2, 2, 1}, {1, 1, 1}};
  for (int level = 0; level < 3; ++level) {
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &d);
    EXPECT_EQ(w, expected[level][0]);
    EXPECT_EQ(h, expected[level][1]);
    EXPECT_EQ(d, expected[level][2]);
  }
  unsigned char last[4] = {};
  glGetTexImage(GL_TEXTURE_3D, 2, GL_RGBA, GL_UNSIGNED_BYTE, last);
  EXPECT_EQ(last[0], 100);  // a constant volume stays constant
}

}  // namespace
}  // namespace candela::gl
