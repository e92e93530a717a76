/* glDrawPixels at the current raster position (set by glRasterPos with
 * fractional coordinates away from .5, and by glWindowPos): every format of
 * an RGBA framebuffer (RGBA, RGB, BGRA, BGR, LUMINANCE, LUMINANCE_ALPHA,
 * RED, GREEN, BLUE, ALPHA, DEPTH_COMPONENT), the scalar and packed types
 * ("types"), the unpack modes ("unpack": row length, skips, alignment,
 * swapped bytes), depth images and colour images against the depth buffer
 * ("depth"), the scissor, colour mask and a display list ("state"), and
 * images cut by the window edges ("clip"), and the per-fragment operations
 * on their fragments: blending, alpha test, stencil test; stencil images
 * (GL_STENCIL_INDEX of bytes and floats, zoomed, through the scissor and
 * the stencil write mask, and glCopyPixels(GL_STENCIL)) shown by stencil
 * tests ("stencil"); ("fragment"; not
 * fog: Mesa does not fog pixel rectangles with the raster distance, as it
 * does not fog bitmaps, so the spec's fog is checked by Candela's gl tests). Stencil and
 * colour-index images are left out: Candela has no stencil buffer yet. Left out where Mesa departs
 * from the spec (§3.6.4): with GL_UNPACK_ROW_LENGTH 0, llvmpipe's glDrawPixels ignores
 * GL_UNPACK_ALIGNMENT (rows of 7 luminance bytes at alignment 4 are read 7 bytes apart, not 8;
 * OSMesa probe, Mesa 22.3), so the alignments here come with a row length; Candela's gl tests check
 * the spec's padding without one. */
// conformance-class: exact
// conformance-case: 64x64
// conformance-case: 96x64 types
// conformance-case: 64x48 unpack
// conformance-case: 72x72 depth
// conformance-case: 80x60 state
// conformance-case: 50x40 clip
// conformance-case: 80x64 fragment
// conformance-case: 64x64 stencil
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include <string.h>

#include "pixel_image.h"

static unsigned char image[4 * 12 * 10];

static void draw_formats(void) {
  static const GLenum formats[] = {
      GL_RGBA, GL_RGB,   GL_BGRA, GL_BGR,  GL_LUMINANCE, GL_LUMINANCE_ALPHA,
      GL_RED,  GL_GREEN, GL_BLUE, GL_ALPHA};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int i = 0; i < 10; ++i) {
    glRasterPos2f(2.3f + 13.0f * (float)(i % 4), 3.2f + 15.0f * (float)(i / 4));
    glDrawPixels(12, 10, formats[i], GL_UNSIGNED_BYTE, image);
  }
}

static void draw_types(void) {
  GLfloat floats[4 * 8 * 6];
  GLbyte bytes[4 * 8 * 6];
  GLushort ushorts[4 * 8 * 6], packed16[8 * 6];
  GLshort shorts[4 * 8 * 6];
  GLuint uints[4 * 8 * 6], packed32[8 * 6];
  GLint ints[4 * 8 * 6];
  GLubyte packed8[8 * 6];
  for (int i = 0; i < 4 * 8 * 6; ++i) {
    floats[i] = (float)(i % 29) / 20.0f - 0.2f; /* below 0 and above 1: clamped */
    bytes[i] = (GLbyte)(i * 11 - 100);
    ushorts[i] = (GLushort)(i * 1733);
    shorts[i] = (GLshort)(i * 911 - 30000);
    uints[i] = (GLuint)i * 89478485u;
    ints[i] = (GLint)((unsigned)i * 22369621u - 1000000000u);
  }
  for (int i = 0; i < 8 * 6; ++i) {
    packed8[i] = (GLubyte)(i * 37 + 5);
    packed16[i] = (GLushort)(i * 1361 + 77);
    packed32[i] = (GLuint)i * 0x05F3A1C7u + 0x12345678u;
  }
  struct {
    GLenum format, type;
    const void* data;
  } cases[] = {
      {GL_RGBA, GL_FLOAT, floats},
      {GL_RGBA, GL_BYTE, bytes},
      {GL_RGBA, GL_UNSIGNED_SHORT, ushorts},
      {GL_RGBA, GL_SHORT, shorts},
      {GL_RGBA, GL_UNSIGNED_INT, uints},
      {GL_RGBA, GL_INT, ints},
      {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, packed8},
      {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, packed8},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, packed16},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, packed16},
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, packed16},
      {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, packed16},
      {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, packed16},
      {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, packed16},
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, packed32},
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, packed32},
      {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, packed32},
      {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, packed32},
      {GL_LUMINANCE_ALPHA, GL_FLOAT, floats},
      {GL_BGR, GL_UNSIGNED_SHORT, ushorts},
  };
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int i = 0; i < 20; ++i) {
    glWindowPos2i(2 + 10 * (i % 9), 2 + 8 * (i / 9));
    glDrawPixels(8, 6, cases[i].format, cases[i].type, cases[i].data);
  }
}

static void draw_unpacked(void) {
  /* The image as a 5×4 window inside it, 12 pixels a row. */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 12);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
  glWindowPos2i(3, 3);
  glDrawPixels(5, 4, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  /* RGB rows of 9 pixels (27 bytes) padded to 1, 2, 4 and 8 bytes; the
   * row length is given, as Mesa ignores the alignment without one. */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  for (int a = 0; a < 4; ++a) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1 << a);
    glWindowPos2i(12 + 12 * a, 12);
    glDrawPixels(7, 9, GL_RGB, GL_UNSIGNED_BYTE, image);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  /* 16-bit luminance–alpha, bytes swapped. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glWindowPos2i(6, 28);
  glDrawPixels(10, 8, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, image);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void draw_depth(const Harness* h) {
  GLfloat depths[16 * 16];
  for (int i = 0; i < 16 * 16; ++i) depths[i] = (float)((i * 7) % 16) / 15.0f;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.9f, 0.2f, 0.3f);
  glWindowPos3f(8, 8, 0.0f);
  glDrawPixels(16, 16, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glDepthFunc(GL_LESS);
  /* A tilted quad through the depth image, then colour images at two depths. */
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.7f, 0.3f);
  glVertex3f(4, 4, 0.9f);
  glVertex3f((float)h->width - 4, 4, 0.9f);
  glVertex3f((float)h->width - 4, (float)h->height - 4, -0.9f);
  glVertex3f(4, (float)h->height - 4, -0.9f);
  glEnd();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos3f(30.25f, 12.75f, 0.2f);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glRasterPos3f(20.6f, 40.4f, -0.6f);
  glDrawPixels(12, 10, GL_RGB, GL_UNSIGNED_BYTE, image);
}

static void draw_state(void) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glEndList();
  memset(image, 0, sizeof image); /* the list holds the pixels of compile time */
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 8, 40, 30);
  for (int i = 0; i < 5; ++i) {
    glRasterPos2f(3.7f + 9.0f * (float)i, 4.1f + 7.0f * (float)i);
    if (i == 2) glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (i == 3) glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glCallList(list);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
}

static void draw_clipped(const Harness* h) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int x[] = {-5, h->width - 7, -3, h->width - 4, 20};
  const int y[] = {-4, -6, h->height - 5, h->height - 8, -9};
  for (int i = 0; i < 5; ++i) {
    glWindowPos2i(x[i], y[i]);
    glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
  }
}

static void draw_fragment_ops(const Harness* h) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  /* Stencil 1 inside a diamond (colour masked off), then images where it is 1. */
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS);
  glVertex2f(20, 2);
  glVertex2f(38, 20);
  glVertex2f(20, 38);
  glVertex2f(2, 20);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glPixelZoom(3, 3);
  glWindowPos2i(2, 2);
  glDrawPixels(12, 10, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelZoom(1, 1);
  glDisable(GL_STENCIL_TEST);
  /* Blended over a quad, and alpha-tested. */
  glColor3f(0.8f, 0.8f, 0.8f);
  glRectf(42, 2, (float)h->width - 2, 30);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glWindowPos2i(46, 6);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_BLEND);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.7f);
  glWindowPos2i(62, 6);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_ALPHA_TEST);
}

static void draw_stencil(const Harness* h) {
  GLubyte indices[12 * 10];
  GLfloat float_indices[6 * 5];
  for (int i = 0; i < 12 * 10; ++i) indices[i] = (GLubyte)((i * 7 + i / 12) % 4);
  for (int i = 0; i < 6 * 5; ++i) float_indices[i] = (float)(i % 3) + 0.75f;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glPixelZoom(2, 2);
  glWindowPos2i(2, 2);
  glDrawPixels(12, 10, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, indices);
  glPixelZoom(-3, 2);
  glEnable(GL_SCISSOR_TEST);
  glScissor(30, 0, h->width - 36, h->height);
  glWindowPos2i(h->width - 2, 4);
  glDrawPixels(6, 5, GL_STENCIL_INDEX, GL_FLOAT, float_indices);
  glDisable(GL_SCISSOR_TEST);
  glPixelZoom(1, 1);
  glStencilMask(0x02);
  glWindowPos2i(4, h->height - 18);
  glCopyPixels(2, 2, 24, 16, GL_STENCIL);
  glStencilMask(0xFF);
  /* Each stencil value in its own colour. */
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  static const float colors[4][3] = {
      {0.2f, 0.2f, 0.3f}, {0.9f, 0.3f, 0.2f}, {0.2f, 0.9f, 0.3f}, {0.3f, 0.4f, 0.9f}};
  for (int v = 0; v < 4; ++v) {
    glStencilFunc(GL_EQUAL, v, 0xFF);
    glColor3fv(colors[v]);
    glRectf(0, 0, (float)h->width, (float)h->height);
  }
  glDisable(GL_STENCIL_TEST);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  pixel_window_projection(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  pixel_image_fill(image, 12, 10);
  if (harness_variant(&h, "types"))
    draw_types();
  else if (harness_variant(&h, "unpack"))
    draw_unpacked();
  else if (harness_variant(&h, "depth"))
    draw_depth(&h);
  else if (harness_variant(&h, "state"))
    draw_state();
  else if (harness_variant(&h, "clip"))
    draw_clipped(&h);
  else if (harness_variant(&h, "fragment"))
    draw_fragment_ops(&h);
  else if (harness_variant(&h, "stencil"))
    draw_stencil(&h);
  else
    draw_formats();
  return harness_finish(&h);
}
