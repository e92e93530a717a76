/* Feedback (spec 1.5 §5.3): one scene fed back in each of GL_2D, GL_3D,
 * GL_3D_COLOR, GL_3D_COLOR_TEXTURE and GL_4D_COLOR_TEXTURE: points (one
 * clipped away), lines, line strips and loops, every polygon primitive,
 * triangles clipped by the view volume, the near plane under perspective
 * and a user plane, culling, polygon modes LINE and POINT,
 * flat shading, lighting (two-sided, a back face), a viewport and a depth
 * range; texture coordinates through a texture matrix on an enabled
 * texture; glBitmap, glDrawPixels, glCopyPixels tokens with a valid and an
 * invalid raster position, glPassThrough (also from a display list);
 * glRenderMode's value count, -1 on overflow with the values that fit;
 * and that nothing reaches the framebuffer. Prints the tokens by name with
 * their values (%.4f: clipped vertices are interpolated in another order
 * than Mesa's, which can move the last bit).
 *
 * Left out, where Mesa departs from the spec (tests/gl/api_select_feedback_
 * test.cpp checks the spec there): GL_LINE_TOKEN and GL_LINE_RESET_TOKEN
 * are both printed LINE, since Mesa writes the reset token for polygon
 * outlines only and never where a line's stipple restarts (§3.4.2: at
 * glBegin and before each GL_LINES segment). With texturing off Mesa feeds
 * back the current texture coordinates instead of each vertex's, so the
 * untextured scene keeps one current coordinate. Edge flags: after a
 * glEdgeFlag(GL_FALSE) in feedback mode Mesa 22.3 loses the rest of that
 * draw and the next, and a later feedback pass returns stale vertices of
 * earlier draws, so no edge flag is cleared here. A text program. */
// conformance-class: text
// conformance-case: 64x48
#include <math.h>

#include "harness.h"

static FILE* out;
static GLfloat values[4096];

static int vertex_size(GLenum type) {
  switch (type) {
    case GL_2D:
      return 2;
    case GL_3D:
      return 3;
    case GL_3D_COLOR:
      return 7;
    case GL_3D_COLOR_TEXTURE:
      return 11;
    default:
      return 12;
  }
}

static int print_vertex(const GLfloat* v, GLenum type) {
  int n = vertex_size(type);
  fprintf(out, " (");
  for (int i = 0; i < n; ++i) {
    /* At the printed precision, so that -1e-8 (Mesa's unsnapped clipped z)
     * and 0 both read 0.0000. */
    float rounded = roundf(v[i] * 10000.0f) / 10000.0f;
    if (rounded == 0.0f) rounded = 0.0f;
    fprintf(out, "%s%.4f", i ? " " : "", rounded);
  }
  fprintf(out, ")");
  return n;
}

static void print_feedback(const char* label, GLint count, GLenum type) {
  fprintf(out, "%s: %d values\n", label, count);
  int i = 0;
  while (i < count) {
    const int token = (int)values[i++];
    switch (token) {
      case GL_POINT_TOKEN:
        fprintf(out, "  POINT");
        i += print_vertex(values + i, type);
        break;
      case GL_LINE_TOKEN:
      case GL_LINE_RESET_TOKEN:
        fprintf(out, "  LINE");
        i += print_vertex(values + i, type);
        i += print_vertex(values + i, type);
        break;
      case GL_POLYGON_TOKEN: {
        const int n = (int)values[i++];
        fprintf(out, "  POLYGON %d", n);
        for (int k = 0; k < n; ++k) i += print_vertex(values + i, type);
        break;
      }
      case GL_BITMAP_TOKEN:
      case GL_DRAW_PIXEL_TOKEN:
      case GL_COPY_PIXEL_TOKEN:
        fprintf(out, "  %s",
                token == GL_BITMAP_TOKEN       ? "BITMAP"
                : token == GL_DRAW_PIXEL_TOKEN ? "DRAW_PIXEL"
                                               : "COPY_PIXEL");
        i += print_vertex(values + i, type);
        break;
      case GL_PASS_THROUGH_TOKEN:
        fprintf(out, "  PASS_THROUGH %.4f", values[i++]);
        break;
      default:
        fprintf(out, "  unknown token %.4f\n", values[i - 1]);
        return;
    }
    fprintf(out, "\n");
  }
}

static void vertex2(float x, float y) {
  glVertex2f(x, y);
}

static void basic_primitives(void) {
  glBegin(GL_POINTS);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glVertex4f(0.2f, 0.3f, 0.4f, 2.0f);
  glVertex2f(1.5f, 0.0f); /* clipped away */
  glColor3f(1.0f, 0.5f, 0.25f);
  glVertex3f(-0.5f, 0.25f, -0.5f);
  glEnd();
  glBegin(GL_LINES);
  vertex2(-0.5f, -0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  vertex2(0.5f, 0.5f);
  vertex2(-1.5f, 0.5f); /* clipped by x = -w */
  vertex2(0.5f, -0.5f);
  glEnd();
  glBegin(GL_LINE_STRIP);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  glColor3f(0.0f, 0.0f, 1.0f);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.25f);
  glColor3f(1.0f, 1.0f, 0.0f);
  vertex2(0.0f, 0.75f);
  glEnd();
}

static void polygon_primitives(void) {
  glColor3f(0.75f, 0.5f, 0.25f);
  glBegin(GL_TRIANGLES);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.0f, 0.5f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(-0.5f, 0.5f);
  vertex2(0.5f, 0.5f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex2(0.0f, 0.0f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glBegin(GL_QUADS);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  vertex2(-0.5f, -0.5f);
  vertex2(-0.5f, 0.5f);
  vertex2(0.0f, -0.5f);
  vertex2(0.0f, 0.5f);
  vertex2(0.5f, -0.25f);
  vertex2(0.5f, 0.25f);
  glEnd();
  glBegin(GL_POLYGON);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  vertex2(-0.75f, 0.0f);
  glEnd();
  glRectf(-0.25f, -0.25f, 0.25f, 0.5f);
}

static void clipped_polygons(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  vertex2(-1.5f, -0.5f); /* x = -w */
  glColor3f(0.0f, 1.0f, 0.0f);
  vertex2(0.5f, -0.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  vertex2(0.0f, 0.5f);
  vertex2(-0.5f, -0.5f); /* x = w and y = w */
  vertex2(1.5f, -0.5f);
  vertex2(0.0f, 1.5f);
  vertex2(-2.0f, -2.0f); /* four planes */
  vertex2(2.0f, -0.5f);
  vertex2(0.0f, 2.0f);
  glEnd();
  glBegin(GL_QUADS); /* a big quad: the window's corners */
  vertex2(-3.0f, -3.0f);
  vertex2(3.0f, -3.0f);
  vertex2(3.0f, 3.0f);
  vertex2(-3.0f, 3.0f);
  glEnd();
  const GLdouble plane[4] = {1.0, 1.0, 0.0, 0.0}; /* keeps x + y >= 0 */
  glClipPlane(GL_CLIP_PLANE1, plane);
  glEnable(GL_CLIP_PLANE1);
  glBegin(GL_POLYGON);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glDisable(GL_CLIP_PLANE1);
  /* Perspective: through the near plane. */
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glBegin(GL_TRIANGLES);
  vertex2(0.0f, 0.0f); /* z = 0: in front of the near plane */
  glVertex3f(0.5f, -0.5f, -3.0f);
  glVertex3f(0.0f, 0.5f, -4.0f);
  glVertex3f(-0.5f, -0.5f, -2.0f);
  glVertex3f(0.5f, -0.5f, -3.0f);
  glVertex3f(0.0f, 0.5f, -4.0f);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

static void polygon_state(void) {
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  vertex2(-0.5f, -0.5f); /* clockwise: culled */
  vertex2(0.0f, 0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(-0.5f, -0.5f); /* kept */
  vertex2(0.5f, -0.5f);
  vertex2(0.0f, 0.5f);
  glEnd();
  glCullFace(GL_FRONT);
  glBegin(GL_TRIANGLES);
  vertex2(-0.5f, -0.5f); /* now the clockwise one is kept */
  vertex2(0.0f, 0.5f);
  vertex2(0.5f, -0.5f);
  glEnd();
  glCullFace(GL_BACK);
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glBegin(GL_QUADS);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glBegin(GL_TRIANGLES);
  vertex2(-1.5f, -0.5f); /* clipped outline: no edge along x = -w */
  vertex2(0.5f, -0.5f);
  vertex2(0.0f, 0.5f);
  vertex2(-0.5f, -0.5f); /* back-facing: points */
  vertex2(0.0f, 0.5f);
  vertex2(0.5f, -0.5f);
  glEnd();
  glBegin(GL_POLYGON);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_FLAT); /* each vertex keeps its own colour in feedback */
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  vertex2(-0.5f, -0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  vertex2(0.5f, -0.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  vertex2(0.0f, 0.5f);
  glEnd();
  glShadeModel(GL_SMOOTH);
}

static void lit_primitives(void) {
  const GLfloat back[4] = {0.0f, 0.25f, 1.0f, 1.0f};
  const GLfloat light[4] = {0.0f, 0.5f, 1.0f, 0.0f};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  vertex2(-0.5f, -0.5f); /* front */
  vertex2(0.5f, -0.5f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  vertex2(0.0f, 0.5f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  vertex2(-0.5f, -0.5f); /* back: the back material, the normal reversed */
  vertex2(0.0f, 0.5f);
  vertex2(0.5f, -0.5f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(0.25f, 0.25f);
  glEnd();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glDisable(GL_LIGHTING);
}

static void scene(void) {
  basic_primitives();
  polygon_primitives();
  clipped_polygons();
  polygon_state();
  lit_primitives();
}

static void feed_back_scene(GLenum type, const char* name) {
  glFeedbackBuffer(4096, type, values);
  glRenderMode(GL_FEEDBACK);
  scene();
  print_feedback(name, glRenderMode(GL_RENDER), type);
}

static void textured(void) {
  static const GLubyte texels[16] = {255, 0, 0,   255, 0,   255, 0,   255,
                                     0,   0, 255, 255, 255, 255, 255, 255};
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.25f, 0.0f);
  glScalef(2.0f, 3.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  const GLenum types[2] = {GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
  for (int k = 0; k < 2; ++k) {
    glFeedbackBuffer(4096, types[k], values);
    glRenderMode(GL_FEEDBACK);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f);
    vertex2(-1.5f, -0.5f); /* clipped: interpolated coordinates */
    glTexCoord2f(1.0f, 0.0f);
    vertex2(0.5f, -0.5f);
    glTexCoord4f(0.5f, 1.0f, 0.25f, 2.0f);
    vertex2(0.0f, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    glTexCoord2f(0.25f, 0.75f);
    vertex2(-0.5f, 0.0f);
    glTexCoord2f(0.75f, 0.25f);
    vertex2(0.5f, 0.0f);
    glEnd();
    glBegin(GL_POINTS);
    glTexCoord3f(0.125f, 0.5f, 0.75f);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    print_feedback(k == 0 ? "textured 3D_COLOR_TEXTURE" : "textured 4D_COLOR_TEXTURE",
                   glRenderMode(GL_RENDER), types[k]);
  }
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &texture);
}

static void pixel_tokens(void) {
  /* 8 rows of one byte, each padded to GL_UNPACK_ALIGNMENT (4): glBitmap
   * reads 29 bytes whatever the render mode. */
  static const GLubyte bits[32] = {0xff, 0, 0, 0, 0x81, 0, 0, 0, 0x81, 0, 0, 0, 0x81, 0, 0, 0,
                                   0x81, 0, 0, 0, 0x81, 0, 0, 0, 0x81, 0, 0, 0, 0xff, 0, 0, 0};
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(42.0f);
  glEndList();
  glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, values);
  glRenderMode(GL_FEEDBACK);
  glColor4f(0.5f, 0.25f, 1.0f, 0.75f);
  glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
  glRasterPos3f(0.25f, 0.5f, 0.5f);
  glPassThrough(1.0f);
  glBitmap(8, 8, 0.0f, 0.0f, 2.0f, 3.0f, bits);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glPassThrough(-2.5f);
  glCallList(list);
  glRasterPos3f(5.0f, 0.5f, 0.5f); /* invalid: no tokens */
  glBitmap(8, 8, 0.0f, 0.0f, 2.0f, 3.0f, bits);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  print_feedback("pixel tokens", glRenderMode(GL_RENDER), GL_4D_COLOR_TEXTURE);
  glDeleteLists(list, 1);
  /* glPassThrough outside feedback mode writes nothing. */
  glPassThrough(3.0f);
}

static void four_points(void) {
  glBegin(GL_POINTS);
  vertex2(-0.5f, -0.5f);
  vertex2(0.5f, 0.5f);
  vertex2(-0.5f, 0.5f);
  vertex2(0.5f, -0.5f);
  glEnd();
}

/* Points (3 values each in GL_2D), so every token printed raw is Mesa's. */
static void overflow(void) {
  for (int i = 0; i < 12; ++i) values[i] = -7.0f;
  glFeedbackBuffer(8, GL_2D, values);
  glRenderMode(GL_FEEDBACK);
  four_points();
  fprintf(out, "overflow: %d values, buffer:", glRenderMode(GL_RENDER));
  for (int i = 0; i < 12; ++i) fprintf(out, " %.1f", values[i]);
  fprintf(out, "\n");
  glFeedbackBuffer(12, GL_2D, values); /* exactly full */
  glRenderMode(GL_FEEDBACK);
  four_points();
  fprintf(out, "exactly full: %d values\n", glRenderMode(GL_RENDER));
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glTexCoord4f(0.25f, 0.5f, 0.0f, 1.0f);

  feed_back_scene(GL_2D, "2D");
  feed_back_scene(GL_3D, "3D");
  feed_back_scene(GL_3D_COLOR, "3D_COLOR");
  feed_back_scene(GL_3D_COLOR_TEXTURE, "3D_COLOR_TEXTURE");
  glViewport(4, 6, 48, 36);
  glDepthRange(0.25, 0.75);
  feed_back_scene(GL_4D_COLOR_TEXTURE, "4D_COLOR_TEXTURE viewport depth range");
  glViewport(0, 0, h.width, h.height);
  glDepthRange(0.0, 1.0);
  textured();
  pixel_tokens();
  overflow();

  glFinish();
  GLubyte pixel[4] = {1, 2, 3, 4};
  glReadPixels(32, 24, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  fprintf(out, "framebuffer after feedback: %u %u %u %u\n", pixel[0], pixel[1], pixel[2], pixel[3]);
  fprintf(out, "error 0x%x\n", glGetError());
  fclose(out);
  harness_end(&h);
  return 0;
}
