// glEnable / glDisable / glIsEnabled over every capability of the table.
#include <gtest/gtest.h>

#include "gl/capabilities.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using StateTest = OsmesaTest;

TEST_F(StateTest, InitialEnablesAreTheSpecs) {
  // Spec tables 6.x: everything starts disabled but GL_DITHER and GL_MULTISAMPLE.
  for (const Capability& capability : capabilities()) {
    bool expected = capability.name == GL_DITHER || capability.name == GL_MULTISAMPLE;
    EXPECT_EQ(glIsEnabled(capability.name), expected ? GL_TRUE : GL_FALSE)
        << std::hex << capability.name;
  }
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(StateTest, EveryCapabilityTogglesAloneAndQueriesThroughGet) {
  for (const Capability& capability : capabilities()) {
    bool initial = glIsEnabled(capability.name);
    glEnable(capability.name);
    EXPECT_TRUE(glIsEnabled(capability.name)) << std::hex << capability.name;
    GLboolean b = GL_FALSE;
    glGetBooleanv(capability.name, &b);
    EXPECT_TRUE(b) << std::hex << capability.name;
    // No other capability moved.
    int enabled = 0;
    for (const Capability& other : capabilities()) enabled += glIsEnabled(other.name);
    EXPECT_EQ(enabled, 2 + (initial ? 0 : 1)) << std::hex << capability.name;
    glDisable(capability.name);
    EXPECT_FALSE(glIsEnabled(capability.name));
    if (initial) glEnable(capability.name);
  }
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(StateTest, FlagsLandInTheirGroups) {
  glEnable(GL_CULL_FACE);
  glEnable(GL_CLIP_PLANE3);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glEnable(GL_LIGHT5);
  glEnable(GL_VERTEX_ARRAY);  // Mesa's legacy glEnable of client arrays
  EXPECT_TRUE(context().state.polygon.cull_face);
  EXPECT_EQ(context().state.transform.clip_plane_enabled, 1u << 3);
  EXPECT_TRUE(context().state.polygon.offset.line);
  EXPECT_EQ(context().state.lighting.lights_enabled, 1u << 5);
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  glDisable(GL_VERTEX_ARRAY);
  EXPECT_FALSE(context().client.arrays.vertex.enabled);
}

TEST_F(StateTest, TextureEnablesFollowTheActiveUnit) {
  context().active_texture = GL_TEXTURE1;  // glActiveTexture is the texture helper's
  glEnable(GL_TEXTURE_2D);
  EXPECT_TRUE(context().state.texture.units[1].texture_2d);
  EXPECT_FALSE(context().state.texture.units[0].texture_2d);
  context().active_texture = GL_TEXTURE0;
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_2D));
}

TEST_F(StateTest, Errors) {
  glEnable(0x1234);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glDisable(GL_CLIP_PLANE0 + 8);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glEnable(GL_LIGHT0 + 8);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  EXPECT_FALSE(glIsEnabled(0x1234));
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  context().begin_end.active = true;
  glEnable(GL_DEPTH_TEST);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  context().begin_end.active = true;
  glIsEnabled(GL_DEPTH_TEST);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
}

TEST_F(StateTest, ErrorsAreRecordedOnceUntilRead) {
  glEnable(0x1234);
  glPointSize(-1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  EXPECT_EQ(error(), GL_NO_ERROR);
  // glGetError between glBegin and glEnd is itself an error, reported next.
  context().begin_end.active = true;
  EXPECT_EQ(error(), GL_NO_ERROR);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
}

}  // namespace
}  // namespace candela::gl::testing
