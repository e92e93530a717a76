// glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries
// (spec §2.14, §6.1.3): stored values, eye-space transforms, errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;
using LightingApiTest = GlTest;

std::array<float, 4> get_light(GLenum light, GLenum pname) {
  std::array<float, 4> v{-7, -7, -7, -7};
  glGetLightfv(light, pname, v.data());
  return v;
}
std::array<float, 4> get_material(GLenum face, GLenum pname) {
  std::array<float, 4> v{-7, -7, -7, -7};
  glGetMaterialfv(face, pname, v.data());
  return v;
}

TEST_F(LightingApiTest, InitialValuesAreTheSpecs) {
  EXPECT_EQ(get_light(GL_LIGHT0, GL_DIFFUSE), (std::array<float, 4>{1, 1, 1, 1}));
  EXPECT_EQ(get_light(GL_LIGHT1, GL_DIFFUSE), (std::array<float, 4>{0, 0, 0, 1}));
  EXPECT_EQ(get_light(GL_LIGHT3, GL_POSITION), (std::array<float, 4>{0, 0, 1, 0}));
  EXPECT_EQ(get_light(GL_LIGHT7, GL_SPOT_CUTOFF)[0], 180.0f);
  EXPECT_EQ(get_material(GL_BACK, GL_AMBIENT), (std::array<float, 4>{0.2f, 0.2f, 0.2f, 1}));
  GLint i = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &i);
  EXPECT_EQ(i, 8);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &i);
  EXPECT_EQ(i, GL_AMBIENT_AND_DIFFUSE);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &i);
  EXPECT_EQ(i, GL_SINGLE_COLOR);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(LightingApiTest, PositionAndSpotDirectionAreTransformedByTheModelviewAtTheCall) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);  // x → y
  const float position[] = {1, 0, 0, 1};
  glLightfv(GL_LIGHT2, GL_POSITION, position);
  const float direction[] = {1, 0, 0};
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, direction);
  glLoadIdentity();  // later changes do not move the light
  const auto p = get_light(GL_LIGHT2, GL_POSITION);
  EXPECT_NEAR(p[0], 1, 1e-6);
  EXPECT_NEAR(p[1], 3, 1e-6);
  EXPECT_NEAR(p[2], 3, 1e-6);
  EXPECT_NEAR(p[3], 1, 1e-6);
  const auto d = get_light(GL_LIGHT2, GL_SPOT_DIRECTION);
  EXPECT_NEAR(d[0], 0, 1e-6);
  EXPECT_NEAR(d[1], 1, 1e-6);  // the translation does not apply to directions
  EXPECT_NEAR(d[2], 0, 1e-6);
}

TEST_F(LightingApiTest, ScalarAndIntegerFormsStore) {
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.5f);
  glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.25f);
  const GLint ambient[] = {INT32_MAX, 0, INT32_MAX, INT32_MAX};
  glLightiv(GL_LIGHT1, GL_AMBIENT, ambient);
  EXPECT_EQ(get_light(GL_LIGHT1, GL_SPOT_EXPONENT)[0], 12.5f);
  EXPECT_EQ(get_light(GL_LIGHT1, GL_SPOT_CUTOFF)[0], 45.0f);
  EXPECT_EQ(get_light(GL_LIGHT1, GL_QUADRATIC_ATTENUATION)[0], 0.25f);
  EXPECT_NEAR(get_light(GL_LIGHT1, GL_AMBIENT)[0], 1.0f, 1e-6);
  EXPECT_NEAR(get_light(GL_LIGHT1, GL_AMBIENT)[1], 0.0f, 1e-6);
  GLint iv[4] = {};
  glGetLightiv(GL_LIGHT1, GL_SPOT_EXPONENT, iv);
  EXPECT_EQ(iv[0], 12);  // truncated, as Mesa
  glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
  EXPECT_EQ(iv[0], INT32_MAX);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(LightingApiTest, LightErrors) {
  glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glLightf(GL_LIGHT0, GL_SHININESS, 1);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  for (float bad : {-1.0f, 128.5f}) {
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, bad);
    EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  }
  for (float bad : {-0.5f, 90.5f, 179.0f, 181.0f}) {
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, bad);
    EXPECT_EQ(take_error(), GL_INVALID_VALUE) << bad;
  }
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  for (GLenum pname : {GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}) {
    glLightf(GL_LIGHT0, pname, -0.01f);
    EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  }
  EXPECT_EQ(get_light(GL_LIGHT0, GL_CONSTANT_ATTENUATION)[0], 1.0f);  // no other effect
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, std::nanf(""));  // Mesa's range test lets NaN through
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  float v[4];
  glGetLightfv(GL_LIGHT0 - 1, GL_AMBIENT, v);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glBegin(GL_TRIANGLES);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1);
  glEnd();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
}

TEST_F(LightingApiTest, LightModel) {
  const float ambient[] = {0.1f, 0.2f, 0.3f, 0.4f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  float f[4];
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  EXPECT_EQ(f[2], 0.3f);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
  EXPECT_EQ(b, GL_TRUE);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
  EXPECT_EQ(b, GL_TRUE);
  GLint i = 0;
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &i);
  EXPECT_EQ(i, GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glLightModeli(GL_SHININESS, 1);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
}

TEST_F(LightingApiTest, MaterialFacesAndErrors) {
  const float red[] = {1, 0, 0, 1};
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 64);
  EXPECT_EQ(get_material(GL_BACK, GL_DIFFUSE), (std::array<float, 4>{1, 0, 0, 1}));
  EXPECT_EQ(get_material(GL_BACK, GL_AMBIENT), (std::array<float, 4>{1, 0, 0, 1}));
  EXPECT_EQ(get_material(GL_FRONT, GL_DIFFUSE), (std::array<float, 4>{0.8f, 0.8f, 0.8f, 1}));
  EXPECT_EQ(get_material(GL_FRONT, GL_SHININESS)[0], 64.0f);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  for (float bad : {-1.0f, 129.0f}) {
    glMaterialf(GL_FRONT, GL_SHININESS, bad);
    EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  }
  EXPECT_EQ(get_material(GL_FRONT, GL_SHININESS)[0], 64.0f);
  glMaterialfv(GL_LEFT, GL_DIFFUSE, red);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glMaterialfv(GL_FRONT, GL_POSITION, red);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  float v[4];
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, v);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  const float indexes[] = {1, 2, 3};
  glMaterialfv(GL_BACK, GL_COLOR_INDEXES, indexes);
  EXPECT_EQ(get_material(GL_BACK, GL_COLOR_INDEXES)[2], 3.0f);
  EXPECT_EQ(get_material(GL_FRONT, GL_COLOR_INDEXES)[2], 1.0f);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  // Legal between glBegin and glEnd.
  glBegin(GL_POINTS);
  glMaterialf(GL_FRONT, GL_SHININESS, 3);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_EQ(get_material(GL_FRONT, GL_SHININESS)[0], 3.0f);
}

TEST_F(LightingApiTest, MaterialIsRecordedInDisplayLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMaterialf(GL_FRONT, GL_SHININESS, 7);
  glEndList();
  EXPECT_EQ(get_material(GL_FRONT, GL_SHININESS)[0], 0.0f);
  glCallList(list);
  EXPECT_EQ(get_material(GL_FRONT, GL_SHININESS)[0], 7.0f);
}

TEST_F(LightingApiTest, ColorMaterialTracksTheCurrentColour) {
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  GLint i = 0;
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, &i);
  EXPECT_EQ(i, GL_FRONT);
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0, 1, 0, 1);
  EXPECT_EQ(get_material(GL_FRONT, GL_DIFFUSE), (std::array<float, 4>{0, 1, 0, 1}));
  EXPECT_EQ(get_material(GL_BACK, GL_DIFFUSE), (std::array<float, 4>{0.8f, 0.8f, 0.8f, 1}));
  const float red[] = {1, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);  // tracked: ignored, as Mesa
  glDisable(GL_COLOR_MATERIAL);             // the material keeps the last tracked colour (Mesa)
  glColor4f(1, 1, 1, 1);
  EXPECT_EQ(get_material(GL_FRONT, GL_DIFFUSE), (std::array<float, 4>{0, 1, 0, 1}));
  EXPECT_EQ(get_material(GL_FRONT, GL_AMBIENT), (std::array<float, 4>{0.2f, 0.2f, 0.2f, 1}));
  glColorMaterial(GL_FRONT, GL_SHININESS);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
}

TEST_F(LightingApiTest, PushPopLightingBit) {
  glPushAttrib(GL_LIGHTING_BIT);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2);
  glMaterialf(GL_BACK, GL_SHININESS, 9);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  glEnable(GL_LIGHT5);
  glPopAttrib();
  EXPECT_EQ(get_light(GL_LIGHT0, GL_LINEAR_ATTENUATION)[0], 0.0f);
  EXPECT_EQ(get_material(GL_BACK, GL_SHININESS)[0], 0.0f);
  EXPECT_FALSE(glIsEnabled(GL_LIGHT5));
  GLboolean b = GL_TRUE;
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
  EXPECT_EQ(b, GL_FALSE);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl
