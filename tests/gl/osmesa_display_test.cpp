// Candela's display attributes of OSMesaCreateContextAttribs:
// OSMESA_SRGB_CANDELA (an sRGB-capable framebuffer, GL_FRAMEBUFFER_SRGB,
// its state and the encoded clear) and OSMESA_DITHER_CANDELA (GL_DITHER
// dithers an OSMESA_RGB_565 buffer).
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "gl/gl_headers.hpp"

namespace candela::gl {
namespace {

TEST(GlDisplayAttributes, SrgbFramebufferEncodesWhileEnabled) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_SRGB_CANDELA, 1, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  ASSERT_NE(context, nullptr);
  std::vector<unsigned char> buffer(4 * 4 * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  GLboolean capable = GL_FALSE;
  glGetBooleanv(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT, &capable);
  EXPECT_EQ(capable, GL_TRUE);
  EXPECT_FALSE(glIsEnabled(GL_FRAMEBUFFER_SRGB));  // off initially
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(buffer[0], 128);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(buffer[0], 188);  // Mesa's encoded 0.5
  EXPECT_EQ(buffer[3], 128);  // alpha is not encoded
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_FRAMEBUFFER_SRGB));
  EXPECT_NE(std::string(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)))
                .find("GL_EXT_framebuffer_sRGB"),
            std::string::npos);
  OSMesaDestroyContext(context);
  // Without the attribute the framebuffer is not sRGB-capable: the flag
  // can be set but changes nothing.
  context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  glGetBooleanv(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT, &capable);
  EXPECT_EQ(capable, GL_FALSE);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(buffer[0], 128);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaDestroyContext(context);
}

TEST(GlDisplayAttributes, DitherAttributeDithersRgb565) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGB_565, OSMESA_DITHER_CANDELA, 1, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  ASSERT_NE(context, nullptr);
  std::vector<uint16_t> buffer(8 * 8, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_SHORT_5_6_5, 8, 8));
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 8, 0, 8, -1, 1);
  auto red_levels = [&] {
    glColor3f(0.4f, 0.4f, 0.4f);
    glRectf(0, 0, 8, 8);
    glFinish();
    std::set<int> levels;
    for (uint16_t pixel : buffer) levels.insert(pixel >> 11);
    return levels;
  };
  EXPECT_EQ(red_levels(), (std::set<int>{12, 13}));  // GL_DITHER is on by default
  glDisable(GL_DITHER);
  EXPECT_EQ(red_levels(), std::set<int>{12});
  OSMesaDestroyContext(context);
}

}  // namespace
}  // namespace candela::gl
