// GL_WIN_phong_shading through the GL API: glShadeModel(GL_PHONG_WIN) state,
// queries and errors, and what per-fragment lighting shows that Gouraud
// shading does not (a highlight inside a large triangle), and does not show
// where it should not (a finely tessellated sphere looks the same).
// Mesa has no Phong mode, so these are not differential tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "geom/sphere.hpp"
#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {
namespace {

constexpr int kSize = 64;

class PhongTest : public ::testing::Test {
 protected:
  PhongTest() : pixels(kSize * kSize * 4, 0) {
    handle = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_NE(handle, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(handle, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  }
  ~PhongTest() override { OSMesaDestroyContext(handle); }

  GLint get_integer(GLenum pname) {
    GLint values[4] = {};
    glGetIntegerv(pname, values);
    return values[0];
  }

  // The frame as RGB floats, read back with glReadPixels after glFinish.
  std::vector<float> frame() {
    std::vector<unsigned char> bytes(kSize * kSize * 4);
    glFinish();
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    std::vector<float> rgb;
    for (size_t i = 0; i < bytes.size(); ++i)
      if (i % 4 != 3) rgb.push_back(static_cast<float>(bytes[i]) / 255.0f);
    return rgb;
  }

  static void material(GLenum face, GLenum pname, float r, float g, float b) {
    const float v[] = {r, g, b, 1.0f};
    glMaterialfv(face, pname, v);
  }

  OSMesaContext handle = nullptr;
  std::vector<unsigned char> pixels;
};

TEST_F(PhongTest, ShadeModelAcceptsPhongAndQueriesIt) {
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_SMOOTH);
  glShadeModel(GL_PHONG_WIN);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);
  EXPECT_EQ(make_draw_state(*current_context()).shade_model, pipeline::ShadeModel::kPhong);
  glShadeModel(GL_PHONG_HINT_WIN);  // a hint target, not a shade model
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glShadeModel(0x1234);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);  // the bad calls changed nothing
  glBegin(GL_TRIANGLES);
  glShadeModel(GL_FLAT);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);
  GLfloat as_float = 0;
  glGetFloatv(GL_SHADE_MODEL, &as_float);
  EXPECT_EQ(as_float, static_cast<GLfloat>(GL_PHONG_WIN));
}

TEST_F(PhongTest, PushAttribLightingBitRestoresPhong) {
  glShadeModel(GL_PHONG_WIN);
  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_FLAT);
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_FLAT);
  glPopAttrib();
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);
  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_SMOOTH);
  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_PHONG_WIN);
  glPopAttrib();
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_SMOOTH);
  glPopAttrib();
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(PhongTest, DisplayListsRecordThePhongShadeModel) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glShadeModel(GL_PHONG_WIN);
  glEndList();
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_SMOOTH);  // compiled, not executed
  glCallList(list);
  EXPECT_EQ(get_integer(GL_SHADE_MODEL), GL_PHONG_WIN);
  glDeleteLists(list, 1);
}

TEST_F(PhongTest, PhongHintIsAcceptedQueriedAndSavedWithTheHintBit) {
  EXPECT_EQ(get_integer(GL_PHONG_HINT_WIN), GL_DONT_CARE);
  glHint(GL_PHONG_HINT_WIN, GL_NICEST);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(get_integer(GL_PHONG_HINT_WIN), GL_NICEST);
  glHint(GL_PHONG_HINT_WIN, GL_PHONG_WIN);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glPushAttrib(GL_HINT_BIT);
  glHint(GL_PHONG_HINT_WIN, GL_FASTEST);
  EXPECT_EQ(get_integer(GL_PHONG_HINT_WIN), GL_FASTEST);
  glPopAttrib();
  EXPECT_EQ(get_integer(GL_PHONG_HINT_WIN), GL_NICEST);
}

TEST_F(PhongTest, ExtensionStringNamesIt) {
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(extensions.find("GL_WIN_phong_shading"), std::string::npos) << extensions;
}

// A large triangle whose vertex normals all lean away from the viewer's
// half vector: per vertex the highlight (shininess 60) is nearly zero, so
// Gouraud interpolates it away; per fragment the interpolated normal passes
// through the half vector inside the triangle and the highlight appears.
TEST_F(PhongTest, HighlightInsideALargeTriangleAppearsOnlyUnderPhong) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);  // directional from +z, white; infinite viewer: ĥ = +z
  material(GL_FRONT, GL_DIFFUSE, 0.2f, 0.2f, 0.6f);
  material(GL_FRONT, GL_SPECULAR, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 60);
  auto draw = [] {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    const float corners[3][2] = {{-1, -1}, {1, -1}, {0, 1}};
    for (const auto& c : corners) {
      glNormal3f(c[0], c[1], 0.8f);  // normalised by nobody: the equation sees it as given
      glVertex2f(c[0], c[1]);
    }
    glEnd();
  };
  glEnable(GL_NORMALIZE);  // the vertex normals unit, for Gouraud's sake
  glShadeModel(GL_SMOOTH);
  draw();
  const std::vector<float> gouraud = frame();
  glShadeModel(GL_PHONG_WIN);
  draw();
  const std::vector<float> phong = frame();
  // The brightest Phong pixel (sum of RGB) and the same pixel under Gouraud.
  size_t best = 0;
  for (size_t p = 0; p < phong.size() / 3; ++p)
    if (phong[3 * p] + phong[3 * p + 1] + phong[3 * p + 2] >
        phong[3 * best] + phong[3 * best + 1] + phong[3 * best + 2])
      best = p;
  EXPECT_GT(phong[3 * best], 0.9f);  // white highlight on a blue surface
  EXPECT_GT(phong[3 * best + 1], 0.9f);
  EXPECT_LT(gouraud[3 * best], 0.4f);
  const float gouraud_max_red = *std::max_element(gouraud.begin(), gouraud.end());
  EXPECT_LT(gouraud_max_red, 0.7f);  // nowhere in the Gouraud triangle
  // The highlight sits inside, away from the edges (centre region).
  const int x = static_cast<int>(best % kSize), y = static_cast<int>(best / kSize);
  EXPECT_GT(x, kSize / 4);
  EXPECT_LT(x, 3 * kSize / 4);
  EXPECT_GT(y, kSize / 8);
  EXPECT_LT(y, 3 * kSize / 4);
}

// The mean |Phong − Gouraud| over the frame of a lit sphere with exact
// vertex normals (geom/sphere.hpp) at subdivision `level`.
float sphere_difference(int level) {
  const Result<geom::Mesh> mesh =
      geom::subdivide_sphere(geom::SphereBase::kTetrahedron, level, geom::SphereNormals::kSmooth);
  EXPECT_TRUE(mesh.ok());
  auto draw = [&] {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (const geom::Triangle& t : mesh.value().triangles)
      for (uint32_t i : t) {
        const Vec3 n = mesh.value().normals[i], p = mesh.value().positions[i];
        glNormal3f(n.x, n.y, n.z);
        glVertex3f(p.x, p.y, p.z);
      }
    glEnd();
  };
  std::vector<unsigned char> a(kSize * kSize * 4), b(kSize * kSize * 4);
  glShadeModel(GL_SMOOTH);
  draw();
  glFinish();
  glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, a.data());
  glShadeModel(GL_PHONG_WIN);
  draw();
  glFinish();
  glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, b.data());
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(int{a[i]} - int{b[i]});
  return static_cast<float>(sum / static_cast<double>(a.size()) / 255.0);
}

TEST_F(PhongTest, FinelyTessellatedSphereLooksTheSameUnderPhongAndGouraud) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float light[] = {1, 1, 2, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  material(GL_FRONT, GL_DIFFUSE, 0.7f, 0.3f, 0.2f);
  material(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -3);
  const float coarse = sphere_difference(1);
  const float fine = sphere_difference(5);
  EXPECT_LT(fine, 0.5f / 255.0f) << "coarse " << coarse * 255 << "/255";
  EXPECT_GT(coarse, 4.0f * fine);  // the measure tells tessellations apart
}

TEST_F(PhongTest, TwoSidedPhongLightsBackFacesWithTheBackMaterial) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float black[] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  material(GL_FRONT, GL_DIFFUSE, 1, 0, 0);
  material(GL_BACK, GL_DIFFUSE, 0, 1, 0);
  glShadeModel(GL_PHONG_WIN);
  auto quad = [](bool clockwise, float nz) {
    glClear(GL_COLOR_BUFFER_BIT);
    glNormal3f(0, 0, nz);
    glBegin(GL_QUADS);
    const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; ++i) glVertex2fv(c[clockwise ? 3 - i : i]);
    glEnd();
  };
  auto centre = [&] {
    const std::vector<float> f = frame();
    const size_t p = 3 * (kSize / 2 * kSize + kSize / 2);
    return std::array<float, 3>{f[p], f[p + 1], f[p + 2]};
  };
  quad(true, -1);                                        // back-facing, normal away from the light
  EXPECT_EQ(centre(), (std::array<float, 3>{0, 0, 0}));  // one-sided: front material, n·l < 0
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  quad(true, -1);
  EXPECT_EQ(centre(), (std::array<float, 3>{0, 1, 0}));  // back material with −n
  quad(false, 1);
  EXPECT_EQ(centre(), (std::array<float, 3>{1, 0, 0}));  // front faces keep the front
}

}  // namespace
}  // namespace candela::gl
