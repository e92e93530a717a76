// glTexParameter, glTexEnv, glTexGen, glPushAttrib(GL_TEXTURE_BIT), display
// lists of texture commands and the GLU mipmap builders, through the C API
// with the state checked in the context (white-box).
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <vector>

#include "core/transform.hpp"
#include "gl/texture_objects.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using TextureParametersTest = testing::GlTest;

const TextureUnitState& unit_state(const Context& c, int unit) {
  return c.state.texture.unit_state[static_cast<size_t>(unit)];
}

TEST_F(TextureParametersTest, ParametersAreStoredClampedAndQueried) {
  const GLfloat border[4] = {-1, 0.5f, 2, 0.25f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const TextureParameters& p = bound_texture(context, 0, TextureBindingTarget::k2d).parameters;
  EXPECT_EQ(p.border_color, Vec4(0, 0.5f, 1, 0.25f));
  EXPECT_EQ(p.priority, 1.0f);
  EXPECT_EQ(p.wrap_t, GLenum{GL_CLAMP_TO_BORDER});
  GLint color[4] = {};
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, color);
  EXPECT_EQ(color[2], 2147483647);
  EXPECT_EQ(color[1], 1073741823);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  EXPECT_EQ(p.mag_filter, GLenum{GL_LINEAR});
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
}

TEST_F(TextureParametersTest, EnvIsPerUnit) {
  glActiveTexture(GL_TEXTURE3);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 3);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  EXPECT_EQ(unit_state(context, 3).env.mode, GLenum{GL_ADD});
  EXPECT_EQ(unit_state(context, 3).env.rgb_scale, 4.0f);
  EXPECT_EQ(unit_state(context, 3).env.alpha_scale, 1.0f);
  EXPECT_EQ(unit_state(context, 0).env.mode, GLenum{GL_MODULATE});
  glActiveTexture(GL_TEXTURE0 + pipeline::kMaxTextureUnits);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  EXPECT_EQ(context.active_texture, GLenum{GL_TEXTURE3});
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0 + pipeline::kMaxTextureUnits);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
}

TEST_F(TextureParametersTest, EyePlanesAreStoredTimesTheInverseModelview) {
  glTranslatef(1, 2, 3);
  const GLfloat plane[4] = {1, 0, 0, 0};  // s = x_eye
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  // A point at object (0, 0, 0) is at eye x = 1: the stored plane gives
  // s = plane' · p_eye with p_eye = M p_object, whatever M is later.
  const Vec4 stored = unit_state(context, 0).texgen[0].eye_plane;
  EXPECT_EQ(stored, Vec4(1, 0, 0, -1));
  GLdouble back[4] = {};
  glGetTexGendv(GL_S, GL_EYE_PLANE, back);
  EXPECT_EQ(back[3], -1.0);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_EQ(unit_state(context, 0).texgen[2].mode, GLenum{GL_REFLECTION_MAP});
}

TEST_F(TextureParametersTest, PushAttribRestoresBindingsEnvTexgenAndBoundParameters) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // not bound at the push
  glActiveTexture(GL_TEXTURE1);
  glPopAttrib();
  EXPECT_EQ(context.active_texture, GLenum{GL_TEXTURE0});
  EXPECT_EQ(unit_state(context, 0).bindings[1], names[0]);
  EXPECT_EQ(unit_state(context, 0).env.mode, GLenum{GL_MODULATE});
  EXPECT_EQ(unit_state(context, 0).texgen[0].mode, GLenum{GL_EYE_LINEAR});
  EXPECT_EQ(bound_texture(context, 0, TextureBindingTarget::k2d).parameters.min_filter,
            GLenum{GL_NEAREST});
  EXPECT_EQ(context.textures.named.at(names[1])->parameters.min_filter, GLenum{GL_LINEAR});
  // A texture deleted while pushed: the pop binds the default texture.
  glPushAttrib(GL_TEXTURE_BIT);
  glDeleteTextures(1, names);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glPopAttrib();
  EXPECT_EQ(unit_state(context, 0).bindings[1], 0u);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

TEST_F(TextureParametersTest, DisplayListsHoldTextureCommandsAndTheirTexels) {
  GLuint name = 0;
  glGenTextures(1, &name);
  const GLuint list = glGenLists(1);
  std::vector<uint8_t> texels(4 * 4, 200);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glEndList();
  EXPECT_EQ(unit_state(context, 0).bindings[1], 0u);  // compiled, not executed
  GLint proxy_width = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &proxy_width);
  EXPECT_EQ(proxy_width, 8);                   // proxies run at once (§5.4)
  std::fill(texels.begin(), texels.end(), 7);  // the list holds its own copy
  glCallList(list);
  const TextureObject& object = bound_texture(context, 0, TextureBindingTarget::k2d);
  EXPECT_EQ(unit_state(context, 0).bindings[1], name);
  EXPECT_EQ(object.parameters.min_filter, GLenum{GL_NEAREST});
  EXPECT_EQ(object.image->levels[0].texels[0], 0xC8C8C8C8u);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

TEST_F(TextureParametersTest, GluBuild2DMipmapsLoadsEveryLevel) {
  std::vector<uint8_t> texels(6 * 3 * 4);
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<uint8_t>(i * 5);
  // 6 x 3 is scaled to 8 x 4 (SGI's nearest power), then halved to 1 x 1.
  EXPECT_EQ(
      gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 6, 3, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()), 0);
  const TextureObject& object = bound_texture(context, 0, TextureBindingTarget::k2d);
  ASSERT_EQ(object.image->levels.size(), 4u);
  EXPECT_EQ(object.image->levels[0].width, 8);
  EXPECT_EQ(object.image->levels[0].height, 4);
  EXPECT_EQ(object.image->levels[3].width, 1);
  EXPECT_EQ(object.image->levels[3].height, 1);
  EXPECT_EQ(complete_max_level(object), 3);
  EXPECT_EQ(
      gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 3, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()),
      GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, 0x1234, GL_UNSIGNED_BYTE, texels.data()),
            GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5,
                              texels.data()),
            GLU_INVALID_OPERATION);
  EXPECT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 1, 5,
                                   texels.data()),
            GLU_INVALID_VALUE);  // max level past the chain
}

TEST_F(TextureParametersTest, GluScaleImageBoxFiltersAndKeepsLuminance) {
  const uint8_t in[4] = {0, 100, 200, 40};  // 2 x 2 luminance
  uint8_t out[1] = {};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, in, 1, 1, GL_UNSIGNED_BYTE, out),
            0);
  EXPECT_EQ(out[0], 85);  // (0 + 100 + 200 + 40) / 4, rounded
  uint8_t wide[4] = {};
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, in, 4, 1, GL_UNSIGNED_BYTE, wide),
            0);
  // Enlarging: each output pixel averages the input pixel-wide box at its
  // centre (0.75 → 3/4 of pixel 0, 1/4 of pixel 1), wrapping at the edges.
  EXPECT_EQ(wide[1], 25);
  EXPECT_EQ(wide[2], 75);
  EXPECT_EQ(wide[0], 25);
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, -1, 1, GL_UNSIGNED_BYTE, in, 4, 1, GL_UNSIGNED_BYTE, wide),
            GLU_INVALID_VALUE);
}

}  // namespace
}  // namespace candela::gl
