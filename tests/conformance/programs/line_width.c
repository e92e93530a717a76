/* glLineWidth: aliased wide lines (widths 1-7 and fractional), x-major and
 * y-major at several slopes; wide aliased lines extend perpendicular to the
 * major axis (§3.4.2). Smooth colour along each line. The border variant
 * draws wide lines along and across the window edges, and lines whose
 * centre line lies just outside (clipped away whole). */
// conformance-class: lines
// conformance-case: 64x64
// conformance-case: 128x128
// conformance-case: 128x96 fractional
// conformance-case: 64x48 border
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 1, 0, 1, -1, 1);
  if (harness_variant(&h, "border")) {
    glLineWidth(5);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0), glVertex2f(0.1f, 0.003f), glVertex2f(0.9f, 0.003f); /* on the edge */
    glColor3f(0, 1, 0), glVertex2f(0.1f, -0.01f), glVertex2f(0.9f, -0.01f); /* just out */
    glColor3f(0, 0, 1), glVertex2f(0.004f, 0.1f), glVertex2f(0.004f, 0.9f);
    glColor3f(1, 1, 0), glVertex2f(-0.3f, 0.2f), glVertex2f(0.5f, 1.2f); /* across */
    glColor3f(0, 1, 1), glVertex2f(0.99f, 0.1f), glVertex2f(1.05f, 0.9f);
    glEnd();
    return harness_finish(&h);
  }
  int fractional = harness_variant(&h, "fractional");
  for (int k = 0; k < 7; ++k) {
    glLineWidth(fractional ? 0.7f + k * 0.8f : 1.0f + k);
    float a = 0.2f + k * 0.21f;
    float cx = 0.5f, cy = 0.5f;
    glBegin(GL_LINES);
    glColor3f(1, k / 6.0f, 0);
    glVertex2f(cx + 0.12f * cosf(a), cy + 0.12f * sinf(a));
    glColor3f(0, k / 6.0f, 1);
    glVertex2f(cx + 0.47f * cosf(a), cy + 0.47f * sinf(a));
    glColor3f(0.5f, 1, 0.5f); /* the mirror in the lower half */
    glVertex2f(cx - 0.12f * cosf(a), cy - 0.12f * sinf(a));
    glVertex2f(cx - 0.47f * cosf(a), cy - 0.45f * sinf(a));
    glEnd();
  }
  return harness_finish(&h);
}
