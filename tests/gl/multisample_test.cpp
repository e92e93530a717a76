// Multisampling through the GL API: the OSMESA_SAMPLES_CANDELA attribute
// (accepted counts and their rounding), the state queries, glSampleCoverage
// (clamping, errors, display lists, GL_MULTISAMPLE_BIT), and the commands
// that write around the pipeline (glAccum's RETURN, stencil glDrawPixels),
// which must reach every sample.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {
namespace {

OSMesaContext create_with_samples(int samples, int accum_bits = 0) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_ACCUM_BITS,
                            accum_bits,
                            OSMESA_SAMPLES_CANDELA,
                            samples,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

// A current multisampled context on an 8 × 8 RGBA8 buffer.
struct MultisampledContext {
  explicit MultisampledContext(int samples, int accum_bits = 0)
      : handle(create_with_samples(samples, accum_bits)), buffer(8 * 8 * 4, 0) {
    if (handle) OSMesaMakeCurrent(handle, buffer.data(), GL_UNSIGNED_BYTE, 8, 8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 8, 0, 8, -1, 1);
  }
  ~MultisampledContext() {
    if (handle) OSMesaDestroyContext(handle);
  }
  int red(int x, int y) {
    glFinish();
    return buffer[static_cast<size_t>((y * 8 + x) * 4)];
  }
  OSMesaContext handle;
  std::vector<unsigned char> buffer;
};

GLint get_integer(GLenum name) {
  GLint value = -1;
  glGetIntegerv(name, &value);
  return value;
}

TEST(GlMultisample, AttributeAcceptsCountsUpToEightAndRoundsUp) {
  for (const auto& [asked, given] : std::array<std::pair<int, int>, 7>{
           {{0, 0}, {1, 0}, {2, 4}, {4, 4}, {5, 8}, {7, 8}, {8, 8}}}) {
    MultisampledContext context(asked);
    ASSERT_NE(context.handle, nullptr) << asked;
    EXPECT_EQ(get_integer(GL_SAMPLES), given) << asked;
    EXPECT_EQ(get_integer(GL_SAMPLE_BUFFERS), given > 0 ? 1 : 0) << asked;
  }
  for (int bad : {-1, 9, 16, 1 << 30}) EXPECT_EQ(create_with_samples(bad), nullptr) << bad;
}

TEST(GlMultisample, SampleCoverageStateClampsAndErrors) {
  MultisampledContext context(4);
  GLfloat value = -1;
  GLboolean invert = GL_TRUE;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &invert);
  EXPECT_EQ(value, 1.0f);
  EXPECT_EQ(invert, GL_FALSE);
  for (const auto& [given, stored] : std::array<std::pair<float, float>, 5>{
           {{0.25f, 0.25f}, {-3.0f, 0.0f}, {7.0f, 1.0f}, {NAN, 0.0f}, {INFINITY, 1.0f}}}) {
    glSampleCoverage(given, GL_TRUE);
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
    EXPECT_EQ(value, stored) << given;
  }
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &invert);
  EXPECT_EQ(invert, GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glBegin(GL_TRIANGLES);
  glSampleCoverage(0.5f, GL_FALSE);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f);  // unchanged by the rejected call
}

TEST(GlMultisample, PushPopAndDisplayListsKeepTheState) {
  MultisampledContext context(4);
  glSampleCoverage(0.5f, GL_TRUE);
  glPushAttrib(GL_MULTISAMPLE_BIT);
  glSampleCoverage(0.75f, GL_FALSE);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glPopAttrib();
  GLfloat value = 0;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.5f);
  EXPECT_TRUE(glIsEnabled(GL_MULTISAMPLE));
  EXPECT_FALSE(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE));
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(0.125f, GL_FALSE);
  glEndList();
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.5f);  // compiled, not executed
  glCallList(list);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.125f);
}

TEST(GlMultisample, EdgesResolveAndSampleCoverageApplies) {
  MultisampledContext context(4);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glRectf(0, 0, 4.5f, 8);  // splits column 4's samples 2 : 2
  EXPECT_EQ(context.red(3, 3), 255);
  EXPECT_EQ(context.red(4, 3), 128);
  EXPECT_EQ(context.red(5, 3), 0);
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.25f, GL_FALSE);
  glRectf(5, 0, 8, 8);
  EXPECT_EQ(context.red(6, 3), 64);
  // Without GL_MULTISAMPLE the coverage mask does not apply (§4.1.3).
  glDisable(GL_MULTISAMPLE);
  glRectf(7, 0, 8, 8);
  EXPECT_EQ(context.red(7, 3), 255);
}

TEST(GlMultisample, AccumReturnAndStencilPixelsReachEverySample) {
  MultisampledContext context(4, 16);
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(context.red(2, 2), 128);
  // A later draw re-resolves the tile: the samples must hold the returned
  // colour too, or the untouched pixels would go back to black.
  glColor3f(1, 1, 1);
  glRectf(7, 7, 8, 8);
  EXPECT_EQ(context.red(2, 2), 128);

  // Stencil indices drawn with glDrawPixels reach every sample: the stencil
  // test then passes for all four samples of the pixel, not only sample 0.
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  std::vector<GLubyte> ones(64, 1);
  glWindowPos2i(0, 0);
  glDrawPixels(8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ones.data());
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glRectf(0, 0, 8, 8);
  EXPECT_EQ(context.red(4, 4), 255);
}

TEST(GlMultisample, ReadPixelsSeesTheResolvedImageAndSampleZerosDepth) {
  MultisampledContext context(8);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  glVertex3f(0, 0, 0), glVertex3f(8, 0, 0), glVertex3f(0, 8, 0);
  glEnd();
  std::array<GLubyte, 4> pixel{};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
  EXPECT_EQ(pixel[0], 255);
  // The diagonal pixel (3, 4) is cut by x + y = 8: some of its samples.
  glReadPixels(3, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
  EXPECT_GT(pixel[0], 0);
  EXPECT_LT(pixel[0], 255);
  GLfloat depth = 0;
  glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_NEAR(depth, 0.5f, 1e-6f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace candela::gl
