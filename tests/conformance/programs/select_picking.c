/* Selection (spec 1.5 §5.2) as the Red Book picks: gluPickMatrix over a
 * 3 × 3 grid of squares named row then column (glLoadName, glPushName),
 * picks at several points and pick sizes; overlapping rectangles at three
 * depths (the hit's depth range); nested names with hits under each
 * prefix; hits under perspective and a user clip plane (after clipping);
 * back faces culled, polygon mode LINE, points and lines; a valid raster
 * position (glRasterPos, glWindowPos) hits and glBitmap / glDrawPixels / glCopyPixels do not; name
 * commands compiled into a display list; a buffer too small (-1, the
 * values that fit); and that nothing reaches the framebuffer. Prints every
 * hit record: names, min and max z (as the 2^32 − 1 scaled integers), the
 * names.
 *
 * Left out: a hit at window z = 1 exactly, where Mesa's float product
 * 4294967296.0f leaves the unsigned range and its cast gives 0; the spec's
 * 2^32 − 1 there is tests/gl/api_select_feedback_test.cpp's. Erroneous name
 * commands with a pending hit: Mesa writes the record before it reports the
 * overflow, the spec ignores the command (the same test). A text program. */
// conformance-class: text
// conformance-case: 96x96
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include <GL/glu.h>
#include <string.h>

#include "harness.h"

static FILE* out;
static GLuint buffer[512];

static void print_hits(const char* label, GLint hits) {
  fprintf(out, "%s: %d hits\n", label, hits);
  GLint n = hits < 0 ? 0 : hits;
  const GLuint* p = buffer;
  for (GLint i = 0; i < n; ++i) {
    GLuint names = *p++;
    GLuint z1 = *p++, z2 = *p++;
    fprintf(out, "  names %u z %u %u (%.6f %.6f):", names, z1, z2, z1 / 4294967295.0,
            z2 / 4294967295.0);
    for (GLuint k = 0; k < names; ++k) fprintf(out, " %u", *p++);
    fprintf(out, "\n");
  }
}

/* The Red Book's picksquare: squares of 1 × 1 at (i, j), i and j in 0..2,
 * named i then j. */
static void draw_squares(void) {
  for (int i = 0; i < 3; ++i) {
    glLoadName((GLuint)i);
    for (int j = 0; j < 3; ++j) {
      glPushName((GLuint)j);
      glColor3f(i / 3.0f, j / 3.0f, 0.5f);
      glRecti(i, j, i + 1, j + 1);
      glPopName();
    }
  }
}

static void pick_squares(const Harness* h, double x, double y, double size) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(512, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix(x, (double)h->height - y, size, size, viewport);
  gluOrtho2D(0.0, 3.0, 0.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  draw_squares();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  char label[64];
  snprintf(label, sizeof label, "pick %.1f %.1f size %.1f", x, y, size);
  print_hits(label, glRenderMode(GL_RENDER));
}

/* The Red Book's pickdepth: three overlapping rectangles at z 0, -1, -2
 * under glOrtho(0, 5, 0, 5, -0.5, 2.5), each its own name. */
static void pick_depths(const Harness* h, double x, double y) {
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(512, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix(x, (double)h->height - y, 5.0, 5.0, viewport);
  glOrtho(0.0, 5.0, 0.0, 5.0, -0.5, 2.5);
  glMatrixMode(GL_MODELVIEW);
  const float rects[3][5] = {{2.0f, 0.0f, 3.0f, 1.0f, 0.0f},
                             {2.0f, 1.0f, 3.0f, 5.0f, -1.0f},
                             {1.0f, 2.0f, 4.0f, 3.0f, -2.0f}};
  for (int k = 0; k < 3; ++k) {
    glLoadName((GLuint)(k + 1));
    glBegin(GL_QUADS);
    glVertex3f(rects[k][0], rects[k][1], rects[k][4]);
    glVertex3f(rects[k][2], rects[k][1], rects[k][4]);
    glVertex3f(rects[k][2], rects[k][3], rects[k][4]);
    glVertex3f(rects[k][0], rects[k][3], rects[k][4]);
    glEnd();
  }
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  char label[64];
  snprintf(label, sizeof label, "depths at %.1f %.1f", x, y);
  print_hits(label, glRenderMode(GL_RENDER));
}

static void triangle(float z0, float z1, float z2) {
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, z0);
  glVertex3f(0.5f, -0.5f, z1);
  glVertex3f(0.0f, 0.5f, z2);
  glEnd();
}

/* Hits under one name per primitive kind and state. */
static void pick_primitives(void) {
  glSelectBuffer(512, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  triangle(-0.5f, 0.25f, 0.75f); /* z 0.25 … 0.875 */
  glLoadName(2);
  glBegin(GL_TRIANGLES); /* outside the view volume: no hit */
  glVertex3f(2.0f, 2.0f, 0.0f);
  glVertex3f(3.0f, 2.0f, 0.0f);
  glVertex3f(2.0f, 3.0f, 0.0f);
  glEnd();
  glLoadName(3); /* clipped at x = 1: the crossing's z (not the far plane: z = 1) */
  glBegin(GL_LINES);
  glVertex3f(0.0f, 0.0f, 0.5f);
  glVertex3f(3.0f, 0.0f, 0.9f);
  glEnd();
  glLoadName(4);
  glBegin(GL_POINTS);
  glVertex3f(0.25f, 0.25f, -0.25f);
  glVertex3f(1.5f, 0.0f, -0.75f); /* clipped */
  glEnd();
  glLoadName(5); /* clockwise: culled */
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0.0f);
  glVertex3f(0.0f, 0.5f, 0.0f);
  glVertex3f(0.5f, -0.5f, 0.0f);
  glEnd();
  glLoadName(6); /* counter-clockwise: kept */
  triangle(0.1f, 0.2f, 0.3f);
  glDisable(GL_CULL_FACE);
  glLoadName(7); /* a user clip plane keeps x <= 0: the clipped z range */
  const GLdouble plane[4] = {-1.0, 0.0, 0.0, 0.0};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_LINES);
  glVertex3f(-0.5f, 0.0f, -0.5f);
  glVertex3f(0.5f, 0.0f, 0.5f);
  glEnd();
  glLoadName(8); /* entirely on the other side */
  glBegin(GL_POINTS);
  glVertex3f(0.5f, 0.0f, 0.0f);
  glEnd();
  glDisable(GL_CLIP_PLANE0);
  glLoadName(9);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  triangle(-0.25f, -0.25f, 0.5f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLoadName(10); /* a valid raster position hits at its z */
  glRasterPos3f(0.0f, 0.0f, 0.5f);
  glLoadName(11); /* an invalid one does not */
  glRasterPos3f(4.0f, 0.0f, 0.5f);
  glLoadName(14); /* glWindowPos hits at its z too */
  glWindowPos3f(3.0f, 4.0f, 0.25f);
  glLoadName(12); /* pixel commands never hit */
  glRasterPos3f(0.0f, 0.0f, 0.0f);
  glPopName();
  glPushName(12);
  /* 8 rows of one byte padded to GL_UNPACK_ALIGNMENT (4): 29 bytes read. */
  GLubyte bits[32];
  memset(bits, 0xff, sizeof bits);
  glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, bits);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glLoadName(13);
  glRectf(-0.25f, -0.25f, 0.25f, 0.25f); /* z = 0: window 0.5 */
  print_hits("primitives", glRenderMode(GL_RENDER));
  GLfloat raster[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
  fprintf(out, "raster position after glBitmap: %.3f %.3f\n", raster[0], raster[1]);
}

/* Nested names: hits under a, a b, a b c, a, then a perspective view with
 * a primitive through the near plane. */
static void pick_nested(void) {
  glSelectBuffer(512, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(100);
  triangle(0.0f, 0.0f, 0.0f);
  glPushName(200);
  triangle(-0.5f, -0.5f, -0.5f);
  glPushName(300);
  triangle(0.5f, 0.5f, 0.5f);
  glPopName();
  glPopName();
  triangle(0.25f, 0.25f, 0.25f);
  glPopName();
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glPushName(400);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, -2.0f);
  glVertex3f(0.5f, -0.5f, -4.0f);
  glVertex3f(0.0f, 0.5f, -8.0f);
  glEnd();
  glLoadName(401); /* a vertex in front of the near plane: clipped there, min z 0 */
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.25f, -0.25f, -0.5f);
  glVertex3f(0.25f, -0.25f, -3.0f);
  glVertex3f(0.0f, 0.25f, -3.0f);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  print_hits("nested", glRenderMode(GL_RENDER));
}

/* Names compiled into a display list, run in selection mode. */
static void pick_display_list(void) {
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glInitNames();
  glPushName(7);
  glPushName(8);
  triangle(0.0f, 0.0f, 0.0f);
  glLoadName(9);
  triangle(0.5f, 0.5f, 0.5f);
  glPopName();
  glEndList();
  glSelectBuffer(512, buffer);
  glRenderMode(GL_SELECT);
  glCallList(list);
  print_hits("display list", glRenderMode(GL_RENDER));
  glDeleteLists(list, 1);
}

/* A buffer of 10: the first records fit, then -1 and the values that fit. */
static void overflow(void) {
  for (int i = 0; i < 16; ++i) buffer[i] = 0xdeadbeefu;
  glSelectBuffer(10, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  for (GLuint k = 0; k < 3; ++k) {
    glPushName(k + 1);
    triangle(0.0f, 0.0f, 0.0f);
  }
  GLint hits = glRenderMode(GL_RENDER);
  fprintf(out, "overflow: %d hits, buffer:", hits);
  for (int i = 0; i < 12; ++i) fprintf(out, " %u", buffer[i]);
  fprintf(out, "\n");
  /* Exactly full is not an overflow. */
  glSelectBuffer(4, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(5);
  triangle(0.0f, 0.0f, 0.0f);
  fprintf(out, "exactly full: %d hits\n", glRenderMode(GL_RENDER));
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const double points[][3] = {{16, 16, 5},  {48, 48, 5},  {80, 16, 5}, {32, 32, 5},
                              {32, 32, 40}, {48, 48, 96}, {95, 95, 3}, {100, 100, 5}};
  for (size_t i = 0; i < sizeof points / sizeof points[0]; ++i)
    pick_squares(&h, points[i][0], points[i][1], points[i][2]);
  pick_depths(&h, 48, 80);
  pick_depths(&h, 48, 48); /* where rectangles 2 and 3 overlap */
  pick_depths(&h, 48, 90);
  pick_depths(&h, 5, 5); /* none */
  pick_primitives();
  pick_nested();
  pick_display_list();
  overflow();

  /* Selection drew nothing. */
  glFinish();
  GLubyte pixel[4] = {1, 2, 3, 4};
  glReadPixels(48, 48, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  fprintf(out, "framebuffer after selection: %u %u %u %u\n", pixel[0], pixel[1], pixel[2],
          pixel[3]);
  fprintf(out, "error 0x%x\n", glGetError());
  harness_end(&h);
  fclose(out);
  return 0;
}
