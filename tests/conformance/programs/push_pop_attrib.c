/* glPushAttrib/glPopAttrib effects on rendering: state changed inside a
 * push (colour, shade model, enables, depth func, polygon mode, line width,
 * scissor, colour mask, viewport) is restored by the pop and the next draw
 * shows the restored state; a mask restores only its groups; nested pushes;
 * pops on an empty stack change nothing; glPushClientAttrib restores vertex
 * array state. */
// conformance-class: filled
// conformance-case: 64x64 all
// conformance-case: 128x96 all
// conformance-case: 64x64 partial
// conformance-case: 96x96 nested
// conformance-case: 96x96 client
#include "harness.h"

static void tri(float x, float y) {
  glBegin(GL_TRIANGLES);
  glVertex3f(x - 0.2f, y - 0.2f, 0.2f);
  glColor3f(0.2f, 1, 0.2f);
  glVertex3f(x + 0.2f, y - 0.2f, 0.2f);
  glColor3f(0.2f, 0.2f, 1);
  glVertex3f(x, y + 0.2f, 0.2f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 0, 0);
  if (harness_variant(&h, "all")) {
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, h.width / 2, h.height / 2);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 5, 5);
    glColor3f(1, 1, 0);
    tri(0.5f, 0.5f); /* culled */
    glPopAttrib();
    tri(-0.5f, -0.5f); /* red first vertex, smooth, filled, full viewport */
    tri(0.5f, 0.5f);
  } else if (harness_variant(&h, "partial")) {
    glPushAttrib(GL_LIGHTING_BIT); /* shade model is in LIGHTING_BIT */
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); /* POLYGON_BIT: not restored */
    glPopAttrib();
    tri(-0.5f, 0);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_FLAT); /* not restored by a POLYGON_BIT pop */
    glPopAttrib();
    glColor3f(1, 0, 0);
    glLineWidth(3);
    tri(0.5f, 0);
  } else if (harness_variant(&h, "nested")) {
    glEnable(GL_DEPTH_TEST);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    glPopAttrib();    /* depth test on again, colour red, func GREATER */
    tri(-0.5f, 0.5f); /* nothing: GREATER against the cleared 1.0 */
    glPopAttrib();    /* LESS */
    glColor3f(1, 0, 0);
    tri(0.5f, 0.5f);
    glPopAttrib(); /* empty: stack underflow, nothing changes */
    glColor3f(1, 0, 0);
    tri(0, -0.4f);
  } else {
    static const GLfloat a[] = {-0.9f, -0.9f, 0.1f, -0.9f, -0.4f, 0.1f};
    static const GLfloat b[] = {0.1f, 0.1f, 0.9f, 0.1f, 0.5f, 0.9f};
    static const GLfloat colours[] = {1, 1, 0, 0, 1, 1, 1, 0, 1};
    glVertexPointer(2, GL_FLOAT, 0, a);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, b);
    glColorPointer(3, GL_FLOAT, 0, colours);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3); /* b, coloured */
    glPopClientAttrib();
    glDrawArrays(GL_TRIANGLES, 0, 3); /* a, current colour */
  }
  return harness_finish(&h);
}
