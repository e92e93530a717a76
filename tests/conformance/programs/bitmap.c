/* glBitmap at the current raster position: glyph-like bitmaps placed by
 * glRasterPos (orthographic and perspective, with fractional origins and
 * moves), by glWindowPos, in the lit raster colour, through the unpack
 * modes (alignment, row length, skips, LSB first), from a display list,
 * against the depth buffer at the raster position's depth, cut by the
 * scissor and the window edges; a clipped glRasterPos makes the position
 * invalid, so the next bitmaps draw nothing and do not move it. */
// conformance-class: exact
// conformance-case: 64x64
// conformance-case: 128x96
// conformance-case: 97x61 depth
// conformance-case: 96x96 unpack
// conformance-case: 80x80 lit
// conformance-case: 96x64 scissor
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include "harness.h"

/* An 'A'-like 8×10 glyph, bottom row first, one byte per row. */
static const GLubyte kGlyph[10] = {0xC3, 0xC3, 0xC3, 0xFF, 0xFF, 0xC3, 0xC3, 0x66, 0x3C, 0x18};

/* A 13×7 bitmap whose rows take two bytes: checks bits beyond the first byte. */
static const GLubyte kWide[14] = {0xFF, 0xF8, 0x80, 0x08, 0xAA, 0xA8, 0x55,
                                  0x50, 0xAA, 0xA8, 0x80, 0x08, 0xFF, 0xF8};

static void draw_text_row(int count) {
  for (int i = 0; i < count; ++i) glBitmap(8, 10, 0.5f, 1.25f, 9.5f, 0.25f, kGlyph);
}

static void draw_unpacked(void) {
  /* The glyph inside a larger image: 4 rows, 3 pixels of skip, 32-pixel rows. */
  GLubyte image[4 * 20];
  for (int i = 0; i < 80; ++i) image[i] = (GLubyte)(0x5A ^ (i * 37));
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glRasterPos2f(-0.9f, 0.1f);
  glBitmap(29, 8, 0, 0, 0, 12, image);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glBitmap(29, 8, 0, 0, 0, 0, image);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  if (harness_variant(&h, "depth")) {
    /* A tilted quad in depth; bitmaps at z in front of and behind it. */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.6f, 0.2f);
    glVertex3f(-1, -1, -0.5f), glVertex3f(1, -1, -0.5f), glVertex3f(1, 1, 0.5f),
        glVertex3f(-1, 1, 0.5f);
    glEnd();
    for (int i = 0; i < 6; ++i) {
      glColor3f(1, 0.2f * i, 0);
      glRasterPos3f(-0.95f, -0.9f + 0.3f * i, -0.6f + 0.25f * i);
      draw_text_row(9);
    }
    return harness_finish(&h);
  }
  if (harness_variant(&h, "unpack")) {
    glColor3f(1, 1, 0);
    draw_unpacked();
    glColor3f(0, 1, 1);
    glRasterPos2f(0.1f, -0.8f);
    glBitmap(13, 7, 0, 0, 14, 9, kWide);
    glBitmap(13, 7, 0, 0, 14, 9, kWide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glBitmap(13, 7, 0, 0, 14, 9, kWide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    return harness_finish(&h);
  }
  if (harness_variant(&h, "lit")) {
    /* The raster colour is the lit colour of the raster position. */
    GLfloat position[4] = {1, 1, 2, 0}, diffuse[4] = {1, 0.5f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (int i = 0; i < 6; ++i) {
      glNormal3f(-1 + 0.4f * i, 0.3f, 1);
      glRasterPos2f(-0.9f, -0.9f + 0.3f * i);
      draw_text_row(7);
    }
    glDisable(GL_LIGHTING);
    return harness_finish(&h);
  }
  if (harness_variant(&h, "scissor")) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 8, h.width - 30, h.height - 20);
  }

  /* Orthographic rows, partly outside the right edge; glColor after
   * glRasterPos does not change the raster colour. */
  glColor3f(1, 1, 1);
  glRasterPos2f(-0.95f, 0.8f);
  glColor3f(1, 0, 0);
  draw_text_row(12);
  glRasterPos2i(0, 0);
  draw_text_row(3);
  /* Below and left of the window: the position is valid only inside the
   * view volume, so start inside and move out with glBitmap. */
  glColor3f(0, 1, 0);
  glRasterPos2f(-0.99f, -0.99f);
  glBitmap(0, 0, 0, 0, -5, -4, 0);
  draw_text_row(4);
  /* glWindowPos: window coordinates, outside the window too. */
  glColor3f(0.3f, 0.6f, 1);
  glWindowPos2f(-3.5f, (float)h.height * 0.55f);
  draw_text_row(3);
  glWindowPos2i(h.width - 12, h.height - 6);
  draw_text_row(2);
  /* Perspective raster positions. */
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(1, 0.5f, 0);
  glRasterPos3f(-0.5f, -0.3f, -2);
  draw_text_row(4);
  /* A display list holds the bits as unpacked when compiled. */
  GLubyte changing[10];
  for (int i = 0; i < 10; ++i) changing[i] = kGlyph[9 - i];
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBitmap(8, 10, 0, 0, 10, 0, changing);
  glEndList();
  changing[0] = changing[1] = 0;
  glColor3f(1, 0, 1);
  glRasterPos3f(-1.5f, -0.5f, -3);
  glCallList(list);
  glCallList(list);
  /* Clipped: invalid, these draw nothing and the position stays invalid. */
  glRasterPos3f(0, 0, 5);
  glColor3f(1, 1, 1);
  draw_text_row(5);
  glCallList(list);
  glDeleteLists(list, 1);
  return harness_finish(&h);
}
