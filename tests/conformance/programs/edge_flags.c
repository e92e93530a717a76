/* Edge flags (glEdgeFlag, glEdgeFlagv, glEdgeFlagPointer) under
 * glPolygonMode GL_LINE and GL_POINT: a quad split into two triangles whose
 * shared diagonal is flagged off draws as one outline; a polygon with every
 * other edge off; the flag array drives glDrawArrays. Fill mode ignores the
 * flags. Connected primitives (strips, fans) ignore the flag by the spec
 * (2.1 §2.6.2), but Mesa 22.3 honours a FALSE flag on a strip and drops its
 * edges: the strip here is drawn with the flag TRUE so both sides agree, and
 * the spec's behaviour belongs to Candela's own gl tests. */
// conformance-class: lines
// conformance-case: 64x64 line
// conformance-case: 128x128 line
// conformance-case: 96x96 point
// conformance-case: 64x64 fill
// conformance-case: 96x96 array
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLenum mode = harness_variant(&h, "point")  ? GL_POINT
                : harness_variant(&h, "fill") ? GL_FILL
                                              : GL_LINE;
  glPolygonMode(GL_FRONT_AND_BACK, mode);
  glPointSize(3);
  if (harness_variant(&h, "array")) {
    static const GLfloat v[] = {-0.9f, -0.9f, 0.9f, -0.9f, 0.9f, 0.9f, -0.9f,
                                0.9f,  -0.5f, 0.0f, 0.5f,  0.0f, 0.0f, 0.6f};
    static const GLboolean flags[] = {GL_TRUE,  GL_FALSE, GL_TRUE, GL_FALSE,
                                      GL_FALSE, GL_TRUE,  GL_TRUE};
    glVertexPointer(2, GL_FLOAT, 0, v);
    glEdgeFlagPointer(0, flags);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glColor3f(1, 1, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glColor3f(0, 1, 1);
    glDrawArrays(GL_TRIANGLES, 4, 3);
    return harness_finish(&h);
  }
  glBegin(GL_TRIANGLES); /* a quad as two triangles, diagonal hidden */
  glColor3f(1, 0, 0);
  glEdgeFlag(GL_TRUE), glVertex2f(-0.9f, -0.9f);
  glEdgeFlag(GL_TRUE), glVertex2f(-0.1f, -0.9f);
  glEdgeFlag(GL_FALSE), glVertex2f(-0.1f, -0.1f);
  glColor3f(0, 1, 0);
  glEdgeFlag(GL_TRUE), glVertex2f(-0.1f, -0.1f);
  glEdgeFlag(GL_TRUE), glVertex2f(-0.9f, -0.1f);
  glEdgeFlag(GL_FALSE), glVertex2f(-0.9f, -0.9f);
  glEnd();
  GLboolean on = GL_TRUE, off = GL_FALSE;
  glBegin(GL_POLYGON); /* every other edge */
  for (int k = 0; k < 8; ++k) {
    static const float xy[8][2] = {{0.3f, 0.1f}, {0.7f, 0.1f}, {0.9f, 0.3f}, {0.9f, 0.7f},
                                   {0.7f, 0.9f}, {0.3f, 0.9f}, {0.1f, 0.7f}, {0.1f, 0.3f}};
    glColor3f(k / 7.0f, 0.5f, 1 - k / 7.0f);
    glEdgeFlagv((k & 1) ? &off : &on);
    glVertex2fv(xy[k]);
  }
  glEnd();
  glEdgeFlag(GL_TRUE);
  glBegin(GL_QUADS); /* flags change mid-quad */
  glColor3f(1, 1, 1);
  glVertex2f(0.1f, -0.9f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(0.9f, -0.9f);
  glVertex2f(0.9f, -0.1f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(0.1f, -0.1f);
  glEnd();
  glEdgeFlag(GL_TRUE); /* see the header: FALSE here is where Mesa departs */
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(1, 0.5f, 0);
  glVertex2f(-0.9f, 0.1f), glVertex2f(-0.9f, 0.9f), glVertex2f(-0.5f, 0.1f),
      glVertex2f(-0.4f, 0.9f), glVertex2f(-0.1f, 0.2f);
  glEnd();
  return harness_finish(&h);
}
