/* glGet{Boolean,Integer,Float,Double}v and glIsEnabled for the state the
 * issue's setters touch: the initial values, then the values after each
 * group of setters. Every query is printed through all four getters, so the
 * spec's conversions (§6.1.2: colours and depth ranges to integers map [-1,1]
 * to the full integer range, floats round to the nearest integer, non-zero
 * is GL_TRUE) are compared too. A text program. */
// conformance-class: text
// conformance-case: 40x30
#include "harness.h"

static FILE* out;

typedef struct {
  const char* name;
  GLenum pname;
  int count;
  int matrix; /* integers and booleans not compared: see below */
} Query;

#define Q(pname, count) \
  { #pname, pname, count, 0 }
/* Matrices are read through glGetFloatv/glGetDoublev only: Mesa converts a
 * matrix to integers as if it were a colour (1.0 -> 2^31-1) and reports its
 * booleans from the identity, both departing from §6.1.2, and Candela follows
 * the spec there. */
#define MATRIX(pname) \
  { #pname, pname, 16, 1 }
static const Query kQueries[] = {
    Q(GL_MATRIX_MODE, 1),
    Q(GL_MODELVIEW_STACK_DEPTH, 1),
    Q(GL_PROJECTION_STACK_DEPTH, 1),
    Q(GL_TEXTURE_STACK_DEPTH, 1),
    MATRIX(GL_MODELVIEW_MATRIX),
    MATRIX(GL_PROJECTION_MATRIX),
    MATRIX(GL_TEXTURE_MATRIX),
    Q(GL_VIEWPORT, 4),
    Q(GL_DEPTH_RANGE, 2),
    Q(GL_SHADE_MODEL, 1),
    Q(GL_POLYGON_MODE, 2),
    Q(GL_CULL_FACE, 1),
    Q(GL_CULL_FACE_MODE, 1),
    Q(GL_FRONT_FACE, 1),
    Q(GL_POINT_SIZE, 1),
    Q(GL_LINE_WIDTH, 1),
    Q(GL_LINE_STIPPLE, 1),
    Q(GL_LINE_STIPPLE_PATTERN, 1),
    Q(GL_LINE_STIPPLE_REPEAT, 1),
    Q(GL_POLYGON_STIPPLE, 1),
    Q(GL_POLYGON_OFFSET_FACTOR, 1),
    Q(GL_POLYGON_OFFSET_UNITS, 1),
    Q(GL_POLYGON_OFFSET_FILL, 1),
    Q(GL_POLYGON_OFFSET_LINE, 1),
    Q(GL_POLYGON_OFFSET_POINT, 1),
    Q(GL_DEPTH_TEST, 1),
    Q(GL_DEPTH_FUNC, 1),
    Q(GL_DEPTH_WRITEMASK, 1),
    Q(GL_DEPTH_CLEAR_VALUE, 1),
    Q(GL_COLOR_CLEAR_VALUE, 4),
    Q(GL_COLOR_WRITEMASK, 4),
    Q(GL_SCISSOR_TEST, 1),
    Q(GL_SCISSOR_BOX, 4),
    Q(GL_CURRENT_COLOR, 4),
    Q(GL_CURRENT_NORMAL, 3),
    Q(GL_CURRENT_TEXTURE_COORDS, 4),
    Q(GL_EDGE_FLAG, 1),
    Q(GL_CLIP_PLANE0, 1),
    Q(GL_CLIP_PLANE5, 1),
    Q(GL_LIST_BASE, 1),
    Q(GL_LIST_INDEX, 1),
    Q(GL_LIST_MODE, 1),
    Q(GL_VERTEX_ARRAY, 1),
    Q(GL_VERTEX_ARRAY_SIZE, 1),
    Q(GL_VERTEX_ARRAY_TYPE, 1),
    Q(GL_VERTEX_ARRAY_STRIDE, 1),
    Q(GL_COLOR_ARRAY, 1),
    Q(GL_COLOR_ARRAY_SIZE, 1),
    Q(GL_COLOR_ARRAY_TYPE, 1),
    Q(GL_COLOR_ARRAY_STRIDE, 1),
    Q(GL_NORMAL_ARRAY, 1),
    Q(GL_NORMAL_ARRAY_TYPE, 1),
    Q(GL_NORMAL_ARRAY_STRIDE, 1),
    Q(GL_TEXTURE_COORD_ARRAY, 1),
    Q(GL_TEXTURE_COORD_ARRAY_SIZE, 1),
    Q(GL_TEXTURE_COORD_ARRAY_TYPE, 1),
    Q(GL_EDGE_FLAG_ARRAY, 1),
    Q(GL_EDGE_FLAG_ARRAY_STRIDE, 1),
    Q(GL_PACK_ALIGNMENT, 1),
    Q(GL_PACK_ROW_LENGTH, 1),
    Q(GL_PACK_SKIP_ROWS, 1),
    Q(GL_PACK_SKIP_PIXELS, 1),
    Q(GL_PACK_LSB_FIRST, 1),
    Q(GL_PACK_SWAP_BYTES, 1),
    Q(GL_UNPACK_ALIGNMENT, 1),
    Q(GL_UNPACK_ROW_LENGTH, 1),
    Q(GL_READ_BUFFER, 1),
    Q(GL_DRAW_BUFFER, 1),
    Q(GL_ATTRIB_STACK_DEPTH, 1),
    Q(GL_CLIENT_ATTRIB_STACK_DEPTH, 1),
    Q(GL_PERSPECTIVE_CORRECTION_HINT, 1),
    Q(GL_POINT_SMOOTH_HINT, 1),
    Q(GL_LINE_SMOOTH_HINT, 1),
    Q(GL_POLYGON_SMOOTH_HINT, 1),
    Q(GL_FOG_HINT, 1),
    Q(GL_RED_BITS, 1),
    Q(GL_GREEN_BITS, 1),
    Q(GL_BLUE_BITS, 1),
    Q(GL_ALPHA_BITS, 1),
    Q(GL_DEPTH_BITS, 1),
    Q(GL_STENCIL_BITS, 1),
    Q(GL_DOUBLEBUFFER, 1),
    Q(GL_RGBA_MODE, 1),
};

static void dump(const char* phase) {
  fprintf(out, "== %s\n", phase);
  for (size_t q = 0; q < sizeof kQueries / sizeof kQueries[0]; ++q) {
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    const Query* query = &kQueries[q];
    glGetIntegerv(query->pname, iv);
    glGetFloatv(query->pname, fv);
    glGetDoublev(query->pname, dv);
    glGetBooleanv(query->pname, bv);
    fprintf(out, "%s:", query->name);
    for (int k = 0; k < query->count; ++k)
      query->matrix ? fprintf(out, " -") : fprintf(out, " %d", iv[k]);
    fprintf(out, " |");
    for (int k = 0; k < query->count; ++k)
      fprintf(out, " %.5g", fv[k] + 0.0f); /* + 0: -0 prints as 0 */
    fprintf(out, " |");
    for (int k = 0; k < query->count; ++k) fprintf(out, " %.5g", dv[k] + 0.0);
    fprintf(out, " |");
    for (int k = 0; k < query->count; ++k)
      query->matrix ? fprintf(out, " -") : fprintf(out, " %d", bv[k]);
    fprintf(out, "  err 0x%04x\n", glGetError());
  }
  static const GLenum caps[] = {
      GL_CULL_FACE,           GL_DEPTH_TEST,          GL_SCISSOR_TEST,        GL_LINE_STIPPLE,
      GL_POLYGON_STIPPLE,     GL_POLYGON_OFFSET_FILL, GL_CLIP_PLANE0,         GL_CLIP_PLANE3,
      GL_VERTEX_ARRAY,        GL_COLOR_ARRAY,         GL_NORMAL_ARRAY,        GL_EDGE_FLAG_ARRAY,
      GL_TEXTURE_COORD_ARRAY, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
  fprintf(out, "glIsEnabled:");
  for (size_t k = 0; k < sizeof caps / sizeof caps[0]; ++k)
    fprintf(out, " %d", glIsEnabled(caps[k]));
  fprintf(out, "  err 0x%04x\n", glGetError());
  GLdouble plane[4];
  glGetClipPlane(GL_CLIP_PLANE0, plane);
  fprintf(out, "glGetClipPlane(0): %.5g %.5g %.5g %.5g  err 0x%04x\n", plane[0], plane[1], plane[2],
          plane[3], glGetError());
  /* glGetPolygonStipple packs through the pack state; read it with the
   * defaults (the state under test is restored by the pop) into a buffer
   * with room to spare, and print a checksum of all 128 bytes */
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_LSB_FIRST, 0);
  GLubyte stipple[1024] = {0};
  glGetPolygonStipple(stipple);
  unsigned sum = 0;
  for (int k = 0; k < 128; ++k) sum = sum * 31 + stipple[k];
  fprintf(out, "glGetPolygonStipple: %02x %02x %02x %02x ... %02x sum %08x  err 0x%04x\n",
          stipple[0], stipple[1], stipple[2], stipple[3], stipple[127], sum, glGetError());
  glPopClientAttrib();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  dump("initial");

  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 2, -0.5, 0.75, 1.5, 20);
  glPushMatrix();
  glMatrixMode(GL_TEXTURE);
  glScalef(2, 3, 4);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glPushMatrix();
  glTranslatef(1, 2, 3);
  glRotatef(30, 1, 1, 0);
  glScalef(0.5f, -2, 1);
  glViewport(3, 4, 17, 9);
  glDepthRange(0.25, 0.8);
  glShadeModel(GL_FLAT);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  glFrontFace(GL_CW);
  glPointSize(3.5f);
  glLineWidth(2.25f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(3, 0xA5C3);
  glEnable(GL_POLYGON_STIPPLE);
  GLubyte pattern[128];
  for (int k = 0; k < 128; ++k) pattern[k] = (GLubyte)(k * 7);
  glPolygonStipple(pattern);
  glPolygonOffset(1.5f, -2);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GEQUAL);
  glDepthMask(GL_FALSE);
  glClearDepth(0.375);
  glClearColor(0.1f, -0.5f, 1.5f, 0.75f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(-2, 5, 30, 0);
  glColor4f(0.25f, 0.5f, -0.75f, 2);
  glNormal3f(0.5f, 0.25f, 3);
  glTexCoord3f(1, 2, 3);
  glEdgeFlag(GL_FALSE);
  static const GLdouble eq[4] = {1, 2, 3, 4};
  glClipPlane(GL_CLIP_PLANE0, eq);
  glEnable(GL_CLIP_PLANE3);
  glListBase(42);
  static GLfloat data[64];
  glVertexPointer(3, GL_SHORT, 12, data);
  glColorPointer(4, GL_UNSIGNED_BYTE, 8, data);
  glNormalPointer(GL_BYTE, 6, data);
  glTexCoordPointer(1, GL_DOUBLE, 0, data);
  glEdgeFlagPointer(2, data);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glPixelStorei(GL_PACK_ROW_LENGTH, 11);
  glPixelStorei(GL_PACK_SKIP_ROWS, 3);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 5);
  glPixelStorei(GL_PACK_LSB_FIRST, 1);
  glPixelStoref(GL_UNPACK_ALIGNMENT, 8.0f);
  glPixelStoref(GL_UNPACK_ROW_LENGTH, 4.6f);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_FOG_HINT, GL_FASTEST);
  glPushAttrib(GL_LINE_BIT);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glNewList(77, GL_COMPILE);
  dump("after setters (inside glNewList 77)");
  glEndList();

  glPopClientAttrib();
  glPopAttrib();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glOrtho(-1, 1, -2, 2, -3, 3);
  glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, data);
  dump("after glPop*Attrib, glOrtho on the modelview, glInterleavedArrays");
  fclose(out);
  harness_end(&h);
  return 0;
}
