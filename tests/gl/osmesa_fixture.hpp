// A real OSMesa context made current on a malloc'd colour buffer for one
// test, as an application would create it; white-box tests reach the
// context behind the handle through gl::current_context().
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl::testing {

class OsmesaTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 16, kHeight = 8;

  OsmesaTest() { create(OSMESA_RGBA, 24, GL_UNSIGNED_BYTE, 4); }
  ~OsmesaTest() override { destroy(); }

  void create(GLenum format, int depth_bits, GLenum type, size_t bytes_per_pixel) {
    destroy();
    handle = OSMesaCreateContextExt(format, depth_bits, 0, 0, nullptr);
    buffer_bytes = kWidth * kHeight * bytes_per_pixel;
    buffer = static_cast<unsigned char*>(std::malloc(buffer_bytes));
    std::memset(buffer, 0xAB, buffer_bytes);
    ASSERT_NE(handle, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(handle, buffer, type, kWidth, kHeight));
  }
  void destroy() {
    if (handle) OSMesaDestroyContext(handle);
    std::free(buffer);
    handle = nullptr;
    buffer = nullptr;
  }

  Context& context() { return *current_context(); }

  // Every pending error, in order, then GL_NO_ERROR consumed.
  GLenum error() { return glGetError(); }

  GLint get_integer(GLenum pname) {
    GLint values[16] = {};
    glGetIntegerv(pname, values);
    return values[0];
  }
  GLfloat get_float(GLenum pname) {
    GLfloat values[16] = {};
    glGetFloatv(pname, values);
    return values[0];
  }

  OSMesaContext handle = nullptr;
  unsigned char* buffer = nullptr;
  size_t buffer_bytes = 0;
};

}  // namespace candela::gl::testing
