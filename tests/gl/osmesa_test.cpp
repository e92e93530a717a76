// OSMesa context creation, binding and queries, against Mesa 22's
// behaviour as probed (see src/gl/osmesa.cpp).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "gl/limits.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

GLint depth_bits_of(int depth, int stencil) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, nullptr);
  if (!c) return -1;
  std::vector<unsigned char> buffer(4 * 4 * 4);
  EXPECT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  GLint bits = -2;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  OSMesaDestroyContext(c);
  return bits;
}

TEST(OsmesaCreate, DepthBitsRoundLikeMesa) {
  EXPECT_EQ(depth_bits_of(0, 0), 0);
  EXPECT_EQ(depth_bits_of(15, 0), 0);
  EXPECT_EQ(depth_bits_of(16, 0), 16);
  EXPECT_EQ(depth_bits_of(17, 0), 16);
  EXPECT_EQ(depth_bits_of(24, 0), 24);
  EXPECT_EQ(depth_bits_of(32, 0), 24);
  EXPECT_EQ(depth_bits_of(16, 8), 24);  // Z24_S8
  EXPECT_EQ(depth_bits_of(0, 8), 0);
  EXPECT_EQ(depth_bits_of(-1, 0), -1);
  EXPECT_EQ(depth_bits_of(16, -1), -1);
}

TEST(OsmesaCreate, StencilAndAccumBits) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 16, 3, 5, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<unsigned char> buffer(4 * 4 * 3);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  GLint v[4];
  glGetIntegerv(GL_STENCIL_BITS, v);
  EXPECT_EQ(v[0], 8);
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, v);
  EXPECT_EQ(v[0], 16);
  glGetIntegerv(GL_ALPHA_BITS, v);
  EXPECT_EQ(v[0], 0);
  OSMesaDestroyContext(c);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OsmesaCreate, RefusesWhatCandelaCannotGive) {
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(0x1234, 16, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, -1, nullptr), nullptr);
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int bad_profile[] = {OSMESA_PROFILE, 0x1234, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(bad_profile, nullptr), nullptr);
  const int version2[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(version2, nullptr), nullptr);
  const int version0[] = {OSMESA_CONTEXT_MAJOR_VERSION, 0, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(version0, nullptr), nullptr);
  const int version16[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 6, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(version16, nullptr), nullptr);
  const int unknown[] = {0x999, 1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(unknown, nullptr), nullptr);
  const int negative_depth[] = {OSMESA_DEPTH_BITS, -1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(negative_depth, nullptr), nullptr);
}

TEST(OsmesaCreate, AttribsAcceptTheListOfTheHeader) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_BGRA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         1,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<unsigned char> buffer(8 * 8 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 8, 8));
  GLint value = 0;
  OSMesaGetIntegerv(OSMESA_FORMAT, &value);
  EXPECT_EQ(value, OSMESA_BGRA);
  glGetIntegerv(GL_DEPTH_BITS, &value);
  EXPECT_EQ(value, 24);
  OSMesaDestroyContext(c);
  OSMesaContext defaults = OSMesaCreateContextAttribs(nullptr, nullptr);
  EXPECT_NE(defaults, nullptr) << "null list: defaults";
  OSMesaDestroyContext(defaults);
}

TEST(OsmesaMakeCurrent, ValidatesFormatTypeAndSize) {
  OSMesaContext rgba = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  OSMesaContext rgb565 = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, nullptr);
  OSMesaContext bgr = OSMesaCreateContextExt(OSMESA_BGR, 0, 0, 0, nullptr);
  std::vector<float> buffer(64 * 64 * 4);
  void* p = buffer.data();
  EXPECT_TRUE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_TRUE(OSMesaMakeCurrent(rgba, p, GL_FLOAT, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_SHORT, 4, 4));
  EXPECT_TRUE(OSMesaMakeCurrent(rgb565, p, GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgb565, p, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_TRUE(OSMesaMakeCurrent(bgr, p, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(bgr, p, GL_FLOAT, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(nullptr, p, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, nullptr, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_BYTE, 0, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_BYTE, 4, -1));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_BYTE, kMaxBufferSize + 1, 1));
  // A failed call leaves the current context alone.
  EXPECT_EQ(OSMesaGetCurrentContext(), bgr);
  EXPECT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  OSMesaDestroyContext(rgba);
  OSMesaDestroyContext(rgb565);
  OSMesaDestroyContext(bgr);
}

TEST(OsmesaMakeCurrent, FirstBindingSetsViewportAndScissorOnly) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<unsigned char> buffer(40 * 30 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 20, 10));
  GLint box[4];
  glGetIntegerv(GL_VIEWPORT, box);
  EXPECT_EQ(box[2], 20);
  EXPECT_EQ(box[3], 10);
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[2], 20);
  EXPECT_EQ(box[3], 10);
  glViewport(1, 2, 3, 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 40, 30));
  glGetIntegerv(GL_VIEWPORT, box);
  EXPECT_EQ(box[0], 1);
  EXPECT_EQ(box[3], 4);
  // The depth buffer follows the size.
  GLint width = 0, height = 0, bytes = 0;
  void* depth = nullptr;
  ASSERT_TRUE(OSMesaGetDepthBuffer(c, &width, &height, &bytes, &depth));
  EXPECT_EQ(width, 40);
  EXPECT_EQ(height, 30);
  EXPECT_EQ(bytes, 4);
  EXPECT_NE(depth, nullptr);
  OSMesaDestroyContext(c);
}

TEST(OsmesaQueries, GetIntegervPixelStoreAndBuffers) {
  GLint value = -7;
  OSMesaGetIntegerv(OSMESA_WIDTH, &value);
  EXPECT_EQ(value, 0) << "no current context";
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &value);
  EXPECT_EQ(value, kMaxBufferSize);

  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  std::vector<float> buffer(6 * 5 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_FLOAT, 6, 5));
  const GLint names[] = {OSMESA_WIDTH,      OSMESA_HEIGHT, OSMESA_FORMAT,    OSMESA_TYPE,
                         OSMESA_ROW_LENGTH, OSMESA_Y_UP,   OSMESA_MAX_HEIGHT};
  const GLint expected[] = {6, 5, OSMESA_RGBA, GL_FLOAT, 0, 1, kMaxBufferSize};
  for (size_t i = 0; i < std::size(names); ++i) {
    value = -7;
    OSMesaGetIntegerv(names[i], &value);
    EXPECT_EQ(value, expected[i]) << i;
  }
  value = -7;
  OSMesaGetIntegerv(0x999, &value);
  EXPECT_EQ(value, -7);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 8);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);  // ignored
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &value);
  EXPECT_EQ(value, 8);
  OSMesaGetIntegerv(OSMESA_Y_UP, &value);
  EXPECT_EQ(value, 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);

  GLint width, height, format;
  void* pixels;
  ASSERT_TRUE(OSMesaGetColorBuffer(c, &width, &height, &format, &pixels));
  EXPECT_EQ(pixels, buffer.data());
  EXPECT_EQ(width, 6);
  EXPECT_EQ(format, OSMESA_RGBA);
  GLint bytes;
  EXPECT_FALSE(OSMesaGetDepthBuffer(c, &width, &height, &bytes, &pixels)) << "no depth buffer";
  OSMesaContext unbound = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  EXPECT_FALSE(OSMesaGetColorBuffer(unbound, &width, &height, &format, &pixels));
  EXPECT_FALSE(OSMesaGetDepthBuffer(unbound, &width, &height, &bytes, &pixels));
  OSMesaDestroyContext(unbound);
  OSMesaDestroyContext(c);
}

TEST(OsmesaQueries, ProcAddressComesFromTheEntryPointTable) {
  EXPECT_EQ(OSMesaGetProcAddress("glEnable"), reinterpret_cast<OSMESAproc>(&glEnable));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"),
            reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("glBogus"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
}

// Two contexts in two threads: each thread's current context is its own,
// and each clears its own buffer.
TEST(OsmesaThreads, ContextsInTwoThreadsAreIndependent) {
  auto run = [](float red, std::vector<unsigned char>* out, OSMesaContext* seen) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    out->assign(8 * 8 * 4, 0);
    OSMesaMakeCurrent(c, out->data(), GL_UNSIGNED_BYTE, 8, 8);
    for (int i = 0; i < 200; ++i) {
      glClearColor(red, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glFinish();
    }
    *seen = OSMesaGetCurrentContext() == c ? c : nullptr;
    OSMesaDestroyContext(c);
  };
  std::vector<unsigned char> a, b;
  OSMesaContext seen_a = nullptr, seen_b = nullptr;
  std::thread ta(run, 1.0f, &a, &seen_a), tb(run, 0.0f, &b, &seen_b);
  ta.join();
  tb.join();
  EXPECT_NE(seen_a, nullptr);
  EXPECT_NE(seen_b, nullptr);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr) << "the main thread has none";
  for (size_t i = 0; i < a.size(); i += 4) {
    ASSERT_EQ(a[i], 255);
    ASSERT_EQ(b[i], 0);
    ASSERT_EQ(a[i + 3], 255);
  }
}

}  // namespace
}  // namespace candela::gl::testing
