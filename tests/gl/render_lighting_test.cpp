// Lit colours through the whole path (glLight/glMaterial → make_draw_state →
// vertex stage → facing → framebuffer) against hand-computed values of the
// spec's equation (§2.14.1), on a float colour buffer so they are exact.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "osmesa_fixture.hpp"

namespace candela::gl {
namespace {

class LightingRenderTest : public testing::OsmesaTest {
 protected:
  LightingRenderTest() {
    create(OSMESA_RGBA, 24, GL_FLOAT, 4 * sizeof(float));
    const float black[] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);  // only the terms under test
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);  // directional from +z, white diffuse and specular
  }

  // A quad covering the viewport, counter-clockwise (front) unless `clockwise`.
  static void quad(Vec3 normal, bool clockwise = false, float half = 1.0f) {
    glNormal3f(normal.x, normal.y, normal.z);
    glBegin(GL_QUADS);
    const std::array<std::array<float, 2>, 4> corners{
        {{-half, -half}, {half, -half}, {half, half}, {-half, half}}};
    for (int i = 0; i < 4; ++i) {
      const auto& p = corners[static_cast<size_t>(clockwise ? 3 - i : i)];
      glVertex2f(p[0], p[1]);
    }
    glEnd();
  }

  Vec4 pixel(int x = kWidth / 2, int y = kHeight / 2) {
    glFinish();
    const float* p = reinterpret_cast<const float*>(buffer) + 4 * (y * kWidth + x);
    return {p[0], p[1], p[2], p[3]};
  }

  static void material(GLenum face, GLenum pname, Vec4 v) {
    const float values[] = {v.x, v.y, v.z, v.w};
    glMaterialfv(face, pname, values);
  }
};

void expect_color(Vec4 actual, Vec4 expected) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], 1e-5f) << "channel " << c;
}

TEST_F(LightingRenderTest, DirectionalDiffuseIsNDotLTimesDiffuse) {
  material(GL_FRONT, GL_DIFFUSE, {0.5f, 0.25f, 1.0f, 0.75f});
  quad({0.0f, 0.6f, 0.8f});  // n·l = 0.8
  expect_color(pixel(), {0.4f, 0.2f, 0.8f, 0.75f});
}

TEST_F(LightingRenderTest, LightingOffKeepsTheCurrentColour) {
  glDisable(GL_LIGHTING);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  quad({0.0f, 0.0f, 1.0f});
  expect_color(pixel(), {0.25f, 0.5f, 0.75f, 1.0f});
}

TEST_F(LightingRenderTest, NormalsUseTheInverseTransposeAndRescaleOrNormalize) {
  material(GL_FRONT, GL_DIFFUSE, {1, 1, 1, 1});
  glMatrixMode(GL_MODELVIEW);
  glScalef(2, 2, 2);  // eye normal (0, 0, 1/2): half the diffuse
  quad({0, 0, 1}, false, 0.5f);
  EXPECT_NEAR(pixel().x, 0.5f, 1e-5f);
  glEnable(GL_RESCALE_NORMAL);
  quad({0, 0, 1}, false, 0.5f);
  EXPECT_NEAR(pixel().x, 1.0f, 1e-5f);
  glDisable(GL_RESCALE_NORMAL);
  glEnable(GL_NORMALIZE);
  glScalef(1, 1, 0.25f);  // non-uniform: rescaling would not do, normalizing does
  quad({0, 0.6f, 0.8f}, false, 0.5f);
  // M = diag(2, 2, 0.5): n' ∝ (0, 0.3, 1.6), unit z = 1.6 / |n'|.
  EXPECT_NEAR(pixel().x, 1.6f / std::sqrt(0.09f + 2.56f), 1e-5f);
}

TEST_F(LightingRenderTest, TwoSidedLightingLightsBackFacesWithTheBackMaterial) {
  material(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1});
  material(GL_BACK, GL_DIFFUSE, {0, 1, 0, 1});
  // A clockwise (back-facing) quad whose normal points away from the light.
  quad({0, 0, -1}, true);
  expect_color(pixel(), {0, 0, 0, 1});  // one-sided: front material, n·l < 0
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  quad({0, 0, -1}, true);
  expect_color(pixel(), {0, 1, 0, 1});  // back material, −n faces the light
  glShadeModel(GL_FLAT);
  quad({0, 0, -1}, true);
  expect_color(pixel(), {0, 1, 0, 1});
  glShadeModel(GL_SMOOTH);
  quad({0, 0, 1}, false);  // front faces keep the front colour
  expect_color(pixel(), {1, 0, 0, 1});
}

TEST_F(LightingRenderTest, ColorMaterialSubstitutesTheCurrentColour) {
  const float ambient[] = {0.5f, 0.5f, 0.5f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_COLOR_MATERIAL);  // AMBIENT_AND_DIFFUSE, FRONT_AND_BACK
  glColor4f(0.0f, 0.5f, 0.25f, 0.5f);
  quad({0, 0, 1});
  // emission 0 + 0.5·c (global ambient) + 1·c (diffuse): 1.5·c; alpha = diffuse alpha.
  expect_color(pixel(), {0.0f, 0.75f, 0.375f, 0.5f});
  glColorMaterial(GL_FRONT, GL_EMISSION);  // ambient and diffuse keep the tracked colour
  glColor4f(0.25f, 0.0f, 0.0f, 1.0f);
  quad({0, 0, 1});
  // emission c + 0.5·(0, 0.5, 0.25) + (0, 0.5, 0.25); alpha 0.5 from the diffuse.
  expect_color(pixel(), {0.25f, 0.75f, 0.375f, 0.5f});
}

TEST_F(LightingRenderTest, SpecularAtTheHalfVector) {
  material(GL_FRONT, GL_DIFFUSE, {0, 0, 0, 1});
  material(GL_FRONT, GL_SPECULAR, {1, 1, 1, 1});
  glMaterialf(GL_FRONT, GL_SHININESS, 2);
  // Light along (0, 0.6, 0.8), infinite viewer (0, 0, 1), n = z:
  // ĥ = normalize(0, 0.6, 1.8), (n·ĥ)² = 1.8² / (0.36 + 3.24) = 0.9.
  const float position[] = {0, 0.6f, 0.8f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  quad({0, 0, 1});
  EXPECT_NEAR(pixel().x, 0.9f, 1e-5f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  quad({0, 0, 1});  // the colour sum gives the same without texturing
  EXPECT_NEAR(pixel().x, 0.9f, 1e-5f);
}

// glMaterial between glBegin and glEnd (§2.14.2): each point takes the
// material current at its glVertex; the first uses the material at glBegin.
TEST_F(LightingRenderTest, MaterialBetweenBeginAndEndChangesTheFollowingVerticesOnly) {
  material(GL_FRONT, GL_DIFFUSE, {0.25f, 0, 0, 1});
  glBegin(GL_POINTS);
  glNormal3f(0, 0, 1);
  glVertex2f(-0.875f, 0);  // pixel (1, 4): the material at glBegin
  material(GL_FRONT, GL_DIFFUSE, {0, 0.5f, 0, 1});
  material(GL_FRONT, GL_EMISSION, {0, 0, 0.25f, 1});  // no vertex between: one entry
  glVertex2f(-0.625f, 0);                             // pixel (3, 4)
  glVertex2f(-0.375f, 0);                             // pixel (5, 4): the same
  material(GL_FRONT_AND_BACK, GL_DIFFUSE, {1, 1, 1, 0.5f});
  glVertex2f(-0.125f, 0);  // pixel (7, 4)
  glEnd();
  expect_color(pixel(1, 4), {0.25f, 0, 0, 1});
  expect_color(pixel(3, 4), {0, 0.5f, 0.25f, 1});
  expect_color(pixel(5, 4), {0, 0.5f, 0.25f, 1});
  expect_color(pixel(7, 4), {1, 1, 1, 0.5f});
  // After glEnd the material is the last one set.
  quad({0, 0, 1});
  expect_color(pixel(), {1, 1, 1, 0.5f});
  std::array<float, 4> diffuse{};
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, diffuse.data());
  EXPECT_EQ(diffuse, (std::array<float, 4>{1, 1, 1, 0.5f}));
}

// Per-vertex GL_BACK materials under two-sided lighting: the back colour of
// the provoking vertex (flat) uses all of the back diffuse (Mesa 22.3 keeps
// only its red channel: see tests/conformance/programs/material_begin_end.c).
TEST_F(LightingRenderTest, PerVertexBackMaterialLightsBackFaces) {
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  glShadeModel(GL_FLAT);
  material(GL_BACK, GL_AMBIENT, {0, 0, 0, 1});
  glBegin(GL_TRIANGLES);  // clockwise: back-facing, provoking vertex last
  glNormal3f(0, 0, -1);
  glVertex2f(-1, -1);
  glVertex2f(-1, 1);
  material(GL_BACK, GL_DIFFUSE, {0.5f, 0.25f, 0.125f, 1});
  glVertex2f(1, -1);
  material(GL_BACK, GL_DIFFUSE, {1, 1, 1, 1});  // after the last vertex: no effect on it
  glEnd();
  expect_color(pixel(2, 2), {0.5f, 0.25f, 0.125f, 1});
}

// Colour material "tracks the current color at all times" (§2.14.3): a pop
// that ends tracking keeps the last tracked colour (as glDisable), and a pop
// of GL_CURRENT_BIT while tracking makes the material follow the restored
// colour. (Mesa 22.3 keeps the last glColor's material there until the next
// glColor: light_push_attrib.c leaves that case out.)
TEST_F(LightingRenderTest, ColorMaterialThroughPushAndPopAttrib) {
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0, 0.5f, 0, 1);
  glPopAttrib();
  glColor4f(1, 0, 0, 1);  // not tracked any more
  quad({0, 0, 1});
  expect_color(pixel(), {0, 0.5f, 0, 1});
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0.25f, 0, 0, 1);
  glPushAttrib(GL_CURRENT_BIT);
  glColor4f(0, 0, 0.75f, 1);
  glPopAttrib();
  quad({0, 0, 1});
  expect_color(pixel(), {0.25f, 0, 0, 1});
  glPushAttrib(GL_LIGHTING_BIT);  // saves the tracked diffuse (0.25, 0, 0)
  glDisable(GL_COLOR_MATERIAL);
  material(GL_FRONT, GL_DIFFUSE, {0, 0, 1, 1});
  glPopAttrib();
  glDisable(GL_COLOR_MATERIAL);
  glColor4f(1, 1, 1, 1);
  quad({0, 0, 1});
  expect_color(pixel(), {0.25f, 0, 0, 1});
}

}  // namespace
}  // namespace candela::gl
