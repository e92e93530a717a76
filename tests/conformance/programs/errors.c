/* The glGetError sequence of bad calls (spec §2.5): wrong enums, negative
 * sizes and counts, calls between glBegin and glEnd, matrix/attribute/
 * client-attribute stack overflow and underflow, glEndList without
 * glNewList, nested glNewList, list errors at compile vs execute time, NaN
 * and infinite arguments (no error, no crash), and that only the first
 * error is kept until glGetError reads it. Prints one line per check; Mesa's
 * and Candela's outputs must be identical. */
// conformance-class: text
// conformance-case: 32x32
#include <math.h>

#include "error_report.h"
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  GLint i4[4];
  GLfloat f16[16];
  GLubyte bytes[64] = {0};
  GLfloat verts[12] = {0};
  const float nan = nanf(""), inf = INFINITY;
  report("initial");

  /* wrong enums */
  CHECK(glBegin(0x1234));
  CHECK(glBegin(0x0100)); /* GL_POLYGON + 1 would be GL_LINES_ADJACENCY, valid in GL 3.2 */
  CHECK(glEnable(0x1234));
  CHECK(glDisable(0x1234));
  CHECK(glIsEnabled(0x1234));
  CHECK(glMatrixMode(0x1234));
  CHECK(glShadeModel(GL_LINE));
  CHECK(glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES));
  CHECK(glPolygonMode(0x1234, GL_LINE));
  CHECK(glCullFace(GL_LINE));
  CHECK(glFrontFace(GL_FRONT));
  CHECK(glDepthFunc(GL_FRONT));
  CHECK(glHint(GL_PERSPECTIVE_CORRECTION_HINT, 0x1234));
  CHECK(glHint(0x1234, GL_NICEST));
  CHECK(glGetIntegerv(0x1234, i4));
  CHECK(glGetFloatv(0x1234, f16));
  CHECK(glEnableClientState(0x1234));
  CHECK(glDisableClientState(GL_TRIANGLES));
  /* Mesa has 8 clip planes, Candela 6: PLANE0 + 8 is out of range for both */
  CHECK(glClipPlane(GL_CLIP_PLANE0 + 8, (const GLdouble[4]){1, 0, 0, 0}));
  CHECK(glGetString(0x1234));
  CHECK(glReadBuffer(0x1234));
  CHECK(glReadBuffer(GL_AUX0));
  CHECK(glDrawBuffer(0x1234));
  CHECK(glDrawBuffer(GL_AUX3));
  CHECK(glPixelStorei(0x1234, 1));
  CHECK(glNewList(1, 0x1234));
  CHECK(glCallLists(2, 0x1234, bytes));
  CHECK(glInterleavedArrays(0x1234, 0, verts));

  /* bad values */
  CHECK(glClear(0x00000001));
  CHECK(glClear(GL_COLOR_BUFFER_BIT | 0x00010000));
  CHECK(glViewport(0, 0, -1, 10));
  CHECK(glViewport(0, 0, 10, -1));
  CHECK(glScissor(0, 0, -5, 5));
  CHECK(glLineWidth(0));
  CHECK(glLineWidth(-1));
  CHECK(glPointSize(0));
  CHECK(glPointSize(-2));
  CHECK(glLineStipple(0, 0xFFFF));
  CHECK(glLineStipple(300, 0xFFFF));
  CHECK(glFrustum(-1, 1, -1, 1, 0, 10));
  CHECK(glFrustum(-1, 1, -1, 1, -1, 10));
  CHECK(glFrustum(1, 1, -1, 1, 1, 10));
  CHECK(glFrustum(-1, 1, 2, 2, 1, 10));
  CHECK(glFrustum(-1, 1, -1, 1, 5, 5));
  CHECK(glOrtho(1, 1, -1, 1, -1, 1));
  CHECK(glOrtho(-1, 1, 0, 0, -1, 1));
  CHECK(glOrtho(-1, 1, -1, 1, 3, 3));
  glLoadIdentity();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  CHECK(glNewList(0, GL_COMPILE));
  CHECK(glGenLists(-1));
  CHECK(glDeleteLists(1, -1));
  CHECK(glCallLists(-1, GL_UNSIGNED_BYTE, bytes));
  CHECK(glVertexPointer(1, GL_FLOAT, 0, verts));
  CHECK(glVertexPointer(5, GL_FLOAT, 0, verts));
  CHECK(glVertexPointer(2, GL_UNSIGNED_BYTE, 0, verts));
  CHECK(glVertexPointer(2, GL_FLOAT, -4, verts));
  CHECK(glColorPointer(2, GL_FLOAT, 0, verts));
  CHECK(glColorPointer(3, GL_FLOAT, -1, verts));
  CHECK(glColorPointer(4, 0x1234, 0, verts));
  CHECK(glNormalPointer(GL_UNSIGNED_BYTE, 0, verts));
  CHECK(glNormalPointer(GL_FLOAT, -1, verts));
  CHECK(glTexCoordPointer(5, GL_FLOAT, 0, verts));
  CHECK(glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, verts));
  CHECK(glEdgeFlagPointer(-1, bytes));
  CHECK(glInterleavedArrays(GL_V2F, -1, verts));
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glEnableClientState(GL_VERTEX_ARRAY);
  CHECK(glDrawArrays(0x1234, 0, 3));
  CHECK(glDrawArrays(GL_TRIANGLES, 0, -1));
  CHECK(glDrawArrays(GL_TRIANGLES, 0, 0));
  CHECK(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, bytes));
  CHECK(glDrawElements(GL_TRIANGLES, 3, GL_BYTE, bytes));
  CHECK(glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, bytes));
  CHECK(glDrawElements(0x1234, 3, GL_UNSIGNED_BYTE, bytes));
  CHECK(glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_BYTE, bytes));
  CHECK(glDrawRangeElements(GL_TRIANGLES, 0, 5, -3, GL_UNSIGNED_BYTE, bytes));
  CHECK(glDrawRangeElements(GL_TRIANGLES, 0, 5, 3, GL_INT, bytes));
  glDisableClientState(GL_VERTEX_ARRAY);
  CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 3));
  CHECK(glPixelStorei(GL_UNPACK_ALIGNMENT, 0));
  CHECK(glPixelStorei(GL_PACK_ROW_LENGTH, -1));
  CHECK(glPixelStorei(GL_PACK_SKIP_ROWS, -1));
  CHECK(glPixelStoref(GL_PACK_ALIGNMENT, 8.0f));
  CHECK(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes));
  CHECK(glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, bytes));
  CHECK(glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, bytes));
  CHECK(glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, bytes));
  CHECK(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, bytes));
  CHECK(glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, bytes));
  CHECK(glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f16));

  /* between glBegin and glEnd */
  CHECK_IN_BEGIN(glEnable(GL_DEPTH_TEST));
  CHECK_IN_BEGIN(glDisable(GL_DEPTH_TEST));
  CHECK_IN_BEGIN(glIsEnabled(GL_DEPTH_TEST));
  CHECK_IN_BEGIN(glMatrixMode(GL_PROJECTION));
  CHECK_IN_BEGIN(glPushMatrix());
  CHECK_IN_BEGIN(glPopMatrix());
  CHECK_IN_BEGIN(glLoadIdentity());
  CHECK_IN_BEGIN(glRotatef(10, 0, 0, 1));
  CHECK_IN_BEGIN(glTranslatef(1, 0, 0));
  CHECK_IN_BEGIN(glOrtho(-1, 1, -1, 1, -1, 1));
  CHECK_IN_BEGIN(glViewport(0, 0, 4, 4));
  CHECK_IN_BEGIN(glDepthRange(0, 1));
  CHECK_IN_BEGIN(glClear(GL_COLOR_BUFFER_BIT));
  CHECK_IN_BEGIN(glClearColor(1, 0, 0, 1));
  CHECK_IN_BEGIN(glShadeModel(GL_FLAT));
  CHECK_IN_BEGIN(glLineWidth(2));
  CHECK_IN_BEGIN(glPointSize(2));
  CHECK_IN_BEGIN(glDepthFunc(GL_LESS));
  CHECK_IN_BEGIN(glScissor(0, 0, 1, 1));
  CHECK_IN_BEGIN(glPolygonMode(GL_FRONT, GL_LINE));
  CHECK_IN_BEGIN(glCullFace(GL_BACK));
  CHECK_IN_BEGIN(glBegin(GL_LINES));
  CHECK_IN_BEGIN(glNewList(5, GL_COMPILE));
  CHECK_IN_BEGIN(glEndList());
  CHECK_IN_BEGIN(glGenLists(1));
  CHECK_IN_BEGIN(glDeleteLists(1, 1));
  CHECK_IN_BEGIN(glIsList(1));
  CHECK_IN_BEGIN(glPushAttrib(GL_ALL_ATTRIB_BITS));
  CHECK_IN_BEGIN(glPopAttrib());
  CHECK_IN_BEGIN(glFlush());
  CHECK_IN_BEGIN(glFinish());
  CHECK_IN_BEGIN(glGetIntegerv(GL_VIEWPORT, i4));
  CHECK_IN_BEGIN(glGetError());
  CHECK_IN_BEGIN(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes));
  CHECK_IN_BEGIN(glRectf(0, 0, 1, 1));
  CHECK_IN_BEGIN(glDrawArrays(GL_POINTS, 0, 1));
  CHECK_IN_BEGIN(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  CHECK_IN_BEGIN(glClipPlane(GL_CLIP_PLANE0, (const GLdouble[4]){1, 0, 0, 0}));
  CHECK_IN_BEGIN(glPolygonOffset(1, 1));
  CHECK_IN_BEGIN(glLineStipple(1, 0xF0F0));
  CHECK_IN_BEGIN(glColorMask(1, 1, 1, 1));
  CHECK_IN_BEGIN(glDepthMask(GL_TRUE));
  CHECK_IN_BEGIN(glHint(GL_FOG_HINT, GL_NICEST));
  CHECK_IN_BEGIN(glListBase(3));
  /* legal between glBegin and glEnd */
  CHECK_IN_BEGIN(glColor3f(1, 1, 1));
  CHECK_IN_BEGIN(glNormal3f(0, 0, 1));
  CHECK_IN_BEGIN(glTexCoord2f(0, 0));
  CHECK_IN_BEGIN(glEdgeFlag(GL_FALSE));
  CHECK_IN_BEGIN(glVertex2f(0, 0));
  CHECK_IN_BEGIN(glCallList(12345));
  glEdgeFlag(GL_TRUE);
  CHECK(glEnd());

  /* stacks */
  for (int k = 0; k < 31; ++k) glPushMatrix();
  report("31 glPushMatrix (modelview full)");
  CHECK(glPushMatrix());
  for (int k = 0; k < 31; ++k) glPopMatrix();
  report("31 glPopMatrix");
  CHECK(glPopMatrix());
  glMatrixMode(GL_PROJECTION);
  CHECK(glPopMatrix());
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, i4);
  for (int k = 1; k < i4[0]; ++k) glPushMatrix();
  report("projection pushed to its maximum");
  CHECK(glPushMatrix());
  for (int k = 1; k < i4[0]; ++k) glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  CHECK(glPopMatrix());
  glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, i4);
  for (int k = 1; k < i4[0]; ++k) glPushMatrix();
  report("texture pushed to its maximum");
  CHECK(glPushMatrix());
  for (int k = 1; k < i4[0]; ++k) glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  CHECK(glPopAttrib());
  glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, i4);
  for (int k = 0; k < i4[0]; ++k) glPushAttrib(GL_CURRENT_BIT);
  report("attrib stack full");
  CHECK(glPushAttrib(GL_CURRENT_BIT));
  for (int k = 0; k < i4[0]; ++k) glPopAttrib();
  report("attrib stack emptied");
  CHECK(glPopClientAttrib());
  glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, i4);
  for (int k = 0; k < i4[0]; ++k) glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  report("client attrib stack full");
  CHECK(glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
  for (int k = 0; k < i4[0]; ++k) glPopClientAttrib();
  report("client attrib stack emptied");

  /* display lists */
  CHECK(glEndList());
  CHECK(glNewList(7, GL_COMPILE));
  CHECK(glNewList(8, GL_COMPILE));
  CHECK(glShadeModel(0x1234)); /* compiled: an error at compile time or at execution? */
  CHECK(glEndList());
  CHECK(glCallList(7));
  CHECK(glIsList(7));
  CHECK(glIsList(8));
  CHECK(glDeleteLists(7, 1));
  CHECK(glIsList(7));
  CHECK(glCallList(7));
  GLuint self = glGenLists(1);
  glNewList(self, GL_COMPILE);
  glCallList(self);
  glEndList();
  CHECK(glCallList(self)); /* recursion: stops at the nesting limit */
  CHECK(glNewList(9, GL_COMPILE_AND_EXECUTE));
  CHECK(glEnable(0x1234));
  CHECK(glEndList());

  /* the first error is kept */
  glEnable(0x1234);
  glLineWidth(-1);
  glPopAttrib();
  report("INVALID_ENUM then INVALID_VALUE then STACK_UNDERFLOW");

  /* NaN, infinite and huge arguments: no error, no crash */
  CHECK(glVertex2f(nan, nan));
  CHECK(glColor4f(nan, inf, -inf, nan));
  CHECK(glClearColor(nan, inf, -inf, nan));
  CHECK(glClearDepth(nan));
  CHECK(glDepthRange(nan, inf));
  glDepthRange(0, 1);
  CHECK(glLineWidth(nan));
  CHECK(glLineWidth(inf));
  CHECK(glPointSize(nan));
  CHECK(glPointSize(1e30f));
  glLineWidth(1);
  glPointSize(1);
  CHECK(glPolygonOffset(nan, inf));
  CHECK(glRotatef(nan, 0, 0, 1));
  CHECK(glRotatef(30, 0, 0, 0));
  CHECK(glTranslatef(inf, 0, 0));
  CHECK(glScalef(1e30f, 1e30f, 1e30f));
  glLoadIdentity();
  CHECK(glFrustum(nan, 1, -1, 1, 1, 10));
  CHECK(glOrtho(-1, 1, nan, 1, -1, 1));
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  CHECK(glViewport(0, 0, 1 << 30, 1 << 30));
  CHECK(glScissor(-1000000, -1000000, 1 << 30, 1 << 30));
  CHECK(glBegin(GL_TRIANGLES); glVertex2f(nan, 0); glVertex2f(1e30f, 1); glVertex2f(0, inf);
        glEnd());
  CHECK(glFinish());
  fclose(out);
  harness_end(&h);
  return 0;
}
