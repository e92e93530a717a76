/* glPolygonMode for front and back faces separately (GL_POINT, GL_LINE,
 * GL_FILL): a front-facing and a back-facing copy of each primitive type,
 * so each variant's (front, back) pair shows on its own half. Outlines and
 * vertices take the primitive's per-vertex colours. */
// conformance-class: lines
// conformance-case: 64x64 line_fill
// conformance-case: 64x64 fill_line
// conformance-case: 96x96 point_line
// conformance-case: 96x96 line_point
// conformance-case: 128x96 line_line
// conformance-case: 128x96 line_line_cull
#include "harness.h"

static void shapes(float x0, int reversed) {
  float s = reversed ? -1.0f : 1.0f;
  glPushMatrix();
  glTranslatef(x0, 0, 0);
  glScalef(s, 1, 1); /* the mirror flips the winding */
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex2f(-0.4f, 0.3f);
  glColor3f(0, 1, 0), glVertex2f(0.4f, 0.35f);
  glColor3f(0, 0, 1), glVertex2f(0.0f, 0.9f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0), glVertex2f(-0.4f, -0.3f);
  glColor3f(0, 1, 1), glVertex2f(0.4f, -0.3f);
  glColor3f(1, 0, 1), glVertex2f(0.35f, 0.2f);
  glColor3f(1, 1, 1), glVertex2f(-0.35f, 0.2f);
  glEnd();
  glBegin(GL_POLYGON);
  for (int k = 0; k < 6; ++k) {
    static const float xy[6][2] = {{-0.2f, -0.9f}, {0.2f, -0.9f},  {0.4f, -0.65f},
                                   {0.2f, -0.4f},  {-0.2f, -0.4f}, {-0.4f, -0.65f}};
    glColor3f(k / 5.0f, 1 - k / 5.0f, 0.5f);
    glVertex2fv(xy[k]);
  }
  glEnd();
  glPopMatrix();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLenum modes[3] = {GL_POINT, GL_LINE, GL_FILL};
  static const char* names[3] = {"point", "line", "fill"};
  GLenum front = GL_FILL, back = GL_FILL;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      char name[32];
      snprintf(name, sizeof name, "%s_%s", names[i], names[j]);
      if (harness_variant(&h, name)) front = modes[i], back = modes[j];
    }
  if (harness_variant(&h, "line_line_cull")) {
    front = back = GL_LINE;
    glEnable(GL_CULL_FACE); /* culling happens before the polygon mode */
  }
  glPolygonMode(GL_FRONT, front);
  glPolygonMode(GL_BACK, back);
  glPointSize(2);
  shapes(-0.5f, 0);
  shapes(0.5f, 1);
  return harness_finish(&h);
}
