// glPushAttrib / glPopAttrib: each group restores its own state and only
// it; stack limits as Mesa's.
#include <gtest/gtest.h>

#include <functional>

#include "gl/capabilities.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using AttribTest = OsmesaTest;

struct Group {
  GLbitfield bit;
  std::function<void()> change;           // alters state of this group
  std::function<bool(Context&)> changed;  // true while the change is visible
  GLbitfield also_restored_by = 0;        // enables belong to two groups
};

TEST_F(AttribTest, EachGroupRestoresItsStateAndOnlyIt) {
  const GLdouble plane[4] = {1, 2, 3, 4};
  const GLubyte stipple[128] = {1};
  const Group groups[] = {
      {GL_CURRENT_BIT, [] {}, [](Context& c) { return c.state.current.color.x != 1.0f; }},
      {GL_POINT_BIT, [] { glPointSize(3); }, [](Context& c) { return c.state.point.size == 3; }},
      {GL_LINE_BIT, [] { glLineWidth(4); }, [](Context& c) { return c.state.line.width == 4; }},
      {GL_POLYGON_BIT, [] { glCullFace(GL_FRONT); },
       [](Context& c) { return c.state.polygon.cull_face_mode == GL_FRONT; }},
      {GL_POLYGON_STIPPLE_BIT, [&] { glPolygonStipple(stipple); },
       [](Context& c) { return c.state.polygon_stipple_pattern[0] != 0xFFFFFFFFu; }},
      {GL_PIXEL_MODE_BIT, [] { glReadBuffer(GL_BACK); },
       [](Context& c) { return c.state.pixel.read_buffer == GL_BACK; }},
      {GL_LIGHTING_BIT, [] { glShadeModel(GL_FLAT); },
       [](Context& c) { return c.state.lighting.shade_model == GL_FLAT; }},
      {GL_DEPTH_BUFFER_BIT, [] { glDepthFunc(GL_EQUAL); },
       [](Context& c) { return c.state.depth.func == GL_EQUAL; }},
      {GL_VIEWPORT_BIT, [] { glDepthRange(0.5, 0.5); },
       [](Context& c) { return c.state.viewport.depth_near == 0.5; }},
      {GL_TRANSFORM_BIT, [&] { glClipPlane(GL_CLIP_PLANE1, plane); },
       [](Context& c) { return c.state.transform.clip_planes[1].x == 1; }},
      {GL_ENABLE_BIT, [] { glEnable(GL_LIGHT7); },
       [](Context& c) { return c.state.lighting.lights_enabled != 0; }, GL_LIGHTING_BIT},
      {GL_COLOR_BUFFER_BIT, [] { glClearColor(1, 0, 0, 0); },
       [](Context& c) { return c.state.color_buffer.clear_value.x == 1; }},
      {GL_HINT_BIT, [] { glHint(GL_LINE_SMOOTH_HINT, GL_NICEST); },
       [](Context& c) { return c.state.hints.line_smooth == GL_NICEST; }},
      {GL_SCISSOR_BIT, [] { glScissor(1, 2, 3, 4); },
       [](Context& c) { return c.state.scissor.x == 1; }},
      {GL_LIST_BIT, [] {}, [](Context& c) { return c.lists.list_base == 9; }},
      {GL_TEXTURE_BIT, [] {}, [](Context& c) { return c.active_texture == GL_TEXTURE3; }},
  };
  for (const Group& pushed : groups) {
    glPushAttrib(pushed.bit);
    for (const Group& g : groups) g.change();
    context().state.current.color = {0.5f, 0, 0, 1};
    context().lists.list_base = 9;
    context().active_texture = GL_TEXTURE3;
    glPopAttrib();
    ASSERT_EQ(error(), GL_NO_ERROR);
    for (const Group& g : groups) {
      bool expect_changed = g.bit != pushed.bit && !(g.also_restored_by & pushed.bit);
      EXPECT_EQ(g.changed(context()), expect_changed)
          << "pushed " << std::hex << pushed.bit << ", group " << g.bit;
    }
    // Back to the initial state for the next round.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPopAttrib();
    destroy();
    create(OSMESA_RGBA, 24, GL_UNSIGNED_BYTE, 4);
  }
}

TEST_F(AttribTest, EnableBitRestoresEveryFlagOfTheTable) {
  glPushAttrib(GL_ENABLE_BIT);
  for (const Capability& capability : capabilities())
    if (capability.scope != CapabilityScope::kClient) glEnable(capability.name);
  context().active_texture = GL_TEXTURE2;
  glEnable(GL_TEXTURE_2D);
  context().active_texture = GL_TEXTURE0;
  glPopAttrib();
  for (const Capability& capability : capabilities()) {
    if (capability.scope == CapabilityScope::kClient) continue;
    bool initial = capability.name == GL_DITHER || capability.name == GL_MULTISAMPLE;
    EXPECT_EQ(glIsEnabled(capability.name), initial) << std::hex << capability.name;
  }
  EXPECT_FALSE(context().state.texture.units[2].texture_2d) << "every unit is restored";
}

TEST_F(AttribTest, AllAttribBitsRestoresEverything) {
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glEnable(GL_DEPTH_TEST);
  glViewport(1, 1, 1, 1);
  glColorMask(0, 0, 0, 0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(get_integer(GL_POLYGON_MODE), GL_FILL);
  EXPECT_EQ(context().state.viewport.width, kWidth);
  EXPECT_TRUE(context().state.color_buffer.mask[0]);
}

TEST_F(AttribTest, NestedPushesPopInOrder) {
  glLineWidth(2);
  glPushAttrib(GL_LINE_BIT);
  glLineWidth(3);
  glPushAttrib(GL_LINE_BIT);
  glLineWidth(4);
  glPopAttrib();
  EXPECT_EQ(get_float(GL_LINE_WIDTH), 3);
  glPopAttrib();
  EXPECT_EQ(get_float(GL_LINE_WIDTH), 2);
}

TEST_F(AttribTest, OverflowAndUnderflowAtMesasDepth) {
  glPopAttrib();
  EXPECT_EQ(error(), GL_STACK_UNDERFLOW);
  for (int i = 0; i < 16; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(error(), GL_NO_ERROR);
  EXPECT_EQ(get_integer(GL_ATTRIB_STACK_DEPTH), 16);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(error(), GL_STACK_OVERFLOW);
  for (int i = 0; i < 16; ++i) glPopAttrib();
  EXPECT_EQ(error(), GL_NO_ERROR);
  glPopAttrib();
  EXPECT_EQ(error(), GL_STACK_UNDERFLOW);
  glPushAttrib(0x12345678);  // Mesa: unknown bits are no error
  EXPECT_EQ(error(), GL_NO_ERROR);
  context().begin_end.active = true;
  glPopAttrib();
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_integer(GL_ATTRIB_STACK_DEPTH), 1);
}

}  // namespace
}  // namespace candela::gl::testing
