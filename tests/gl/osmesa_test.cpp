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
  // Above the advertised version (GL_VERSION, gl/gl_version.hpp): refused.
  const int version15[] = {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(version15, nullptr), nullptr);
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
                         1,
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
  EXPECT_TRUE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_SHORT, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(rgba, p, GL_UNSIGNED_INT, 4, 4));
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

// Every OSMesa format × 13 types: accepted exactly where Mesa 22.3 accepts
// (OSMesa probe), with its channel bits and OSMESA_TYPE; the one deliberate
// difference is OSMESA_BGR with GL_UNSIGNED_BYTE (Mesa lacks the layout).
TEST(OsmesaMakeCurrent, AcceptsTheFormatTypePairsMesaAccepts) {
  const GLenum formats[] = {OSMESA_RGBA, OSMESA_BGRA,    OSMESA_ARGB,       OSMESA_RGB,
                            OSMESA_BGR,  OSMESA_RGB_565, OSMESA_COLOR_INDEX};
  const GLenum types[] = {GL_UNSIGNED_BYTE,
                          GL_BYTE,
                          GL_UNSIGNED_SHORT,
                          GL_SHORT,
                          GL_UNSIGNED_INT,
                          GL_INT,
                          GL_FLOAT,
                          GL_DOUBLE,
                          GL_UNSIGNED_SHORT_5_6_5,
                          GL_UNSIGNED_SHORT_5_6_5_REV,
                          GL_UNSIGNED_INT_8_8_8_8,
                          GL_UNSIGNED_SHORT_4_4_4_4,
                          0};
  std::vector<float> buffer(16 * 16 * 4);
  for (GLenum format : formats)
    for (GLenum type : types) {
      const bool four = format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB;
      const bool rgb = format == OSMESA_RGB;
      const bool expected = (type == GL_UNSIGNED_BYTE && (four || rgb || format == OSMESA_BGR)) ||
                            ((type == GL_UNSIGNED_SHORT || type == GL_FLOAT) && (four || rgb)) ||
                            (type == GL_UNSIGNED_SHORT_5_6_5 && format == OSMESA_RGB_565);
      OSMesaContext c = OSMesaCreateContextExt(format, 16, 0, 0, nullptr);
      if (format == OSMESA_COLOR_INDEX) {
        EXPECT_EQ(c, nullptr);  // Candela refuses colour index at creation
        continue;
      }
      ASSERT_NE(c, nullptr);
      const bool bound = OSMesaMakeCurrent(c, buffer.data(), type, 16, 16);
      EXPECT_EQ(bound, expected) << std::hex << format << " " << type;
      if (bound) {
        GLint bits[4] = {-1, -1, -1, -1}, reported_type = -1;
        glGetIntegerv(GL_RED_BITS, &bits[0]);
        glGetIntegerv(GL_GREEN_BITS, &bits[1]);
        glGetIntegerv(GL_BLUE_BITS, &bits[2]);
        glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
        OSMesaGetIntegerv(OSMESA_TYPE, &reported_type);
        const int channel = type == GL_UNSIGNED_SHORT ? 16 : type == GL_FLOAT ? 32 : 8;
        if (type != GL_UNSIGNED_SHORT_5_6_5) {
          EXPECT_EQ(bits[0], channel);
          EXPECT_EQ(bits[2], channel);
          EXPECT_EQ(bits[3], four ? channel : 0);
        }
        EXPECT_EQ(reported_type, static_cast<GLint>(type));
        GLint w = 0, h = 0, f = 0;
        void* memory = nullptr;
        EXPECT_TRUE(OSMesaGetColorBuffer(c, &w, &h, &f, &memory));
        EXPECT_EQ(f, static_cast<GLint>(format));
        EXPECT_EQ(memory, buffer.data());
      }
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(c);
    }
}

// BGRA with GL_UNSIGNED_SHORT is R, G, B, A in memory as in Mesa; the
// whole-buffer clear and the fragments round as llvmpipe's two paths
// (probed: 0.3 clears to 19661 and draws as 19660), and glReadPixels
// reads the 16-bit values back as Mesa does.
TEST(OsmesaMakeCurrent, SixteenBitBufferMatchesMesasValues) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, nullptr);
  std::vector<uint16_t> memory(8 * 4 * 4, 0x5A5A);
  ASSERT_TRUE(OSMesaMakeCurrent(c, memory.data(), GL_UNSIGNED_SHORT, 8, 4));
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  glColor4f(0.3f, 0.6f, 0.9f, 0.7f);
  glVertex2f(-1 + 0.25f * 3 + 0.125f, -1 + 0.25f);  // pixel (3, 0)
  glEnd();
  glFinish();
  const uint16_t* cleared = &memory[4 * (1 * 8 + 5)];
  EXPECT_EQ(std::vector<uint16_t>(cleared, cleared + 4),
            (std::vector<uint16_t>{6554, 13107, 19661, 26214}));
  const uint16_t* drawn = &memory[4 * 3];
  EXPECT_EQ(std::vector<uint16_t>(drawn, drawn + 4),
            (std::vector<uint16_t>{19660, 39321, 58982, 45874}));
  float f[4];
  glReadPixels(3, 1, 1, 1, GL_RGBA, GL_FLOAT, f);
  EXPECT_EQ(f[2], 19661.0f * (1.0f / 65535.0f));
  uint8_t b[4];
  glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
  EXPECT_EQ(std::vector<int>(b, b + 4), (std::vector<int>{26, 51, 77, 102}));
  uint16_t s[4];
  glReadPixels(3, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, s);
  EXPECT_EQ(std::vector<uint16_t>(s, s + 4), (std::vector<uint16_t>{19660, 39321, 58982, 45874}));
  GLint v[4];
  glReadPixels(3, 0, 1, 1, GL_RGBA, GL_INT, v);
  EXPECT_EQ(v[0], (19660 << 15) | (19660 >> 1));  // unorm16 → snorm32 replicates bits
  // The 5_5_5_1 type packs from bytes: 45440 → 177 → 22 (21 straight from 16 bits).
  glClearColor(45440.0f / 65535.0f, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  uint16_t packed = 0;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, &packed);
  EXPECT_EQ(memory[0], 45440);
  EXPECT_EQ(packed >> 11, 22);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaDestroyContext(c);
}

// An RGB float buffer: three floats a pixel, the clear not clamped,
// reads clamped to [0, 1] with alpha 1, integer types rounded as Mesa's
// _mesa_float_to_unorm (round to nearest even in float: 0.3 is 76).
TEST(OsmesaMakeCurrent, RgbFloatBufferMatchesMesasValues) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, nullptr);
  std::vector<float> memory(4 * 2 * 3, -7.0f);
  ASSERT_TRUE(OSMesaMakeCurrent(c, memory.data(), GL_FLOAT, 4, 2));
  glClearColor(1.7f, -0.5f, 0.3f, 3.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(std::vector<float>(memory.begin() + 21, memory.end()),
            (std::vector<float>{1.7f, -0.5f, 0.3f}));
  float f[4];
  glReadPixels(3, 1, 1, 1, GL_RGBA, GL_FLOAT, f);
  EXPECT_EQ(std::vector<float>(f, f + 4), (std::vector<float>{1.0f, 0.0f, 0.3f, 1.0f}));
  uint8_t b[4];
  glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
  EXPECT_EQ(std::vector<int>(b, b + 4), (std::vector<int>{255, 0, 76, 255}));
  GLuint u[4];
  glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_INT, u);
  EXPECT_EQ(u[0], 0u);  // 1.0 · (2^32 − 1) is 2^32 in float: Mesa stores 0
  EXPECT_EQ(u[2], 0x4CCCCD00u);
  uint16_t packed;
  glClearColor(0.0743577406f, 0.460784316f, 0.833333313f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &packed);
  EXPECT_EQ(packed, 0x17DF);  // blue 12.5 rounds up in the packed types
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaDestroyContext(c);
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
