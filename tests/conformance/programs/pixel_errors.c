/* The errors and state of the accumulation buffer and pixel rectangles:
 * glAccum's bad operations (GL_INVALID_ENUM before the missing-buffer
 * GL_INVALID_OPERATION), glClear(GL_ACCUM_BUFFER_BIT) without a buffer (no
 * error), glDrawPixels' negative sizes, bad formats and types, packed types
 * of the wrong format, depth images without a depth buffer, glCopyPixels'
 * bad types, every one between glBegin and glEnd, inside display lists,
 * and the values of GL_ZOOM_X/Y and GL_ACCUM_*_BITS (NaN and infinite
 * zooms are stored as given), stencil images with and without a stencil
 * buffer. Left out: NULL images (Mesa records GL_OUT_OF_MEMORY, Candela
 * draws nothing), colour-index images (pixel_transfer.c draws them through
 * the I_TO_* maps), stencil images of GL_BITMAP type (llvmpipe loops printing
 * "Unsupported format/type"). Prints one line per check; the outputs must be identical. */
// conformance-class: text
// conformance-case: 16x16
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include <math.h>
#include <stdlib.h>

#include "error_report.h"
#include "harness.h"

static void report_state(const char* what) {
  GLfloat zoom[2];
  GLint bits[4];
  glGetFloatv(GL_ZOOM_X, &zoom[0]);
  glGetFloatv(GL_ZOOM_Y, &zoom[1]);
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
  glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
  fprintf(out, "%s: zoom %g %g accum bits %d %d %d %d\n", what, zoom[0], zoom[1], bits[0], bits[1],
          bits[2], bits[3]);
}

static void check_accum(void) {
  CHECK(glAccum(GL_ACCUM, 0.5f));
  CHECK(glAccum(GL_LOAD, NAN));
  CHECK(glAccum(GL_RETURN, INFINITY));
  CHECK(glAccum(GL_MULT, -1e30f));
  CHECK(glAccum(GL_ADD, 2.0f));
  CHECK(glAccum(GL_ACCUM_BUFFER_BIT, 1.0f));
  CHECK(glAccum(GL_RGBA, 1.0f));
  CHECK(glClear(GL_ACCUM_BUFFER_BIT));
  CHECK(glClearAccum(NAN, 2.0f, -3.0f, 0.5f));
  CHECK_IN_BEGIN(glAccum(GL_LOAD, 1.0f));
  CHECK_IN_BEGIN(glAccum(0x1234, 1.0f));
}

static void check_pixels(void) {
  static GLubyte data[64];
  CHECK(glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data));
  CHECK(glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, data));
  CHECK(glDrawPixels(2, -1, GL_RGBA, 0x1234, data));
  CHECK(glDrawPixels(2, 2, 0x1234, GL_UNSIGNED_BYTE, data));
  CHECK(glDrawPixels(2, 2, GL_RGBA, 0x1234, data));
  CHECK(glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, data));
  CHECK(glDrawPixels(2, 2, GL_LUMINANCE, GL_BITMAP, data));
  CHECK(glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, data));
  CHECK(glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, data));
  CHECK(glDrawPixels(2, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_6_5, data));
  CHECK(glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, data));
  CHECK(glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, data));
  CHECK(glCopyPixels(0, 0, 2, 2, GL_COLOR));
  CHECK(glCopyPixels(0, 0, 2, 2, GL_DEPTH));
  CHECK(glCopyPixels(0, 0, -2, 2, GL_COLOR));
  CHECK(glCopyPixels(0, 0, 2, 2, GL_RGBA));
  CHECK(glCopyPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT));
  CHECK(glCopyPixels(-100, -100, 1000, 1000, GL_COLOR));
  CHECK(glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data));
  CHECK(glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_FLOAT, data));
  CHECK(glCopyPixels(0, 0, 2, 2, GL_STENCIL));
  CHECK(glPixelZoom(NAN, INFINITY));
  report_state("after NaN zoom");
  CHECK(glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data));
  CHECK(glPixelZoom(-2.5f, 0.0f));
  report_state("after -2.5, 0 zoom");
  CHECK_IN_BEGIN(glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data));
  CHECK_IN_BEGIN(glCopyPixels(0, 0, 2, 2, GL_COLOR));
  CHECK_IN_BEGIN(glPixelZoom(3.0f, 3.0f));
  report_state("after zoom in Begin/End");
  /* Errors of listed commands are raised when the list executes. */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawPixels(2, 2, GL_RGBA, 0x1234, data);
  glCopyPixels(0, 0, 2, 2, GL_RGBA);
  glPixelZoom(4.0f, 5.0f);
  glEndList();
  report("glNewList … glDrawPixels/glCopyPixels bad type … glEndList");
  report_state("after compiling a zoom");
  CHECK(glCallList(list));
  report_state("after calling it");
  glDeleteLists(list, 1);
  glPixelZoom(1.0f, 1.0f);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  glWindowPos2i(1, 1);
  report_state("initial, no accumulation buffer");
  check_accum();
  check_pixels();
  /* The same buffer on a context with an accumulation buffer, no depth or stencil. */
  OSMesaDestroyContext(h.context);
  h.context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 16, NULL);
  if (!h.context || !OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, h.width, h.height))
    exit(3);
  report_state("with an accumulation buffer");
  check_accum();
  check_pixels();
  fclose(out);
  harness_end(&h);
  return 0;
}
