/* Clipping against each frustum side plane (§2.12): smooth triangles and a
 * polygon that cross the left, right, bottom or top plane (or all four),
 * under a perspective projection so the clipped colours are interpolated in
 * clip space; plus triangles entirely outside one plane (nothing). */
// conformance-class: filled
// conformance-case: 64x64 left
// conformance-case: 64x64 right
// conformance-case: 64x64 bottom
// conformance-case: 64x64 top
// conformance-case: 128x96 all
// conformance-case: 96x128 all
// conformance-case: 256x200 all
#include "harness.h"

static void tri(float ax, float ay, float az, float bx, float by, float bz, float cx, float cy,
                float cz) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex3f(ax, ay, az);
  glColor3f(0, 1, 0), glVertex3f(bx, by, bz);
  glColor3f(0, 0, 1), glVertex3f(cx, cy, cz);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -2);
  int all = harness_variant(&h, "all");
  if (all) /* a triangle crossing all four planes at once, under the others */
    tri(-6.0f, -5.0f, 0.0f, 7.0f, -4.0f, 0.5f, 0.5f, 8.0f, -0.5f);
  for (int side = 0; side < 4; ++side) {
    if (!all && !harness_variant(&h, (const char*[]){"left", "right", "bottom", "top"}[side]))
      continue;
    glPushMatrix();
    glRotatef(90.0f * side, 0, 0, 1); /* side 0 crosses x = -w; rotate for the others */
    tri(-4.0f, -0.6f, -1.0f, 0.2f, -1.1f, 0.5f, -1.0f, 1.2f, 0.0f); /* one vertex out */
    tri(-3.0f, 1.3f, -0.5f, -0.6f, 1.6f, 0.0f, -2.8f, 1.9f, 0.4f);  /* entirely out */
    glBegin(GL_POLYGON);                                            /* two out */
    glColor3f(1, 1, 0), glVertex3f(-0.5f, -0.2f, 0);
    glColor3f(0, 1, 1), glVertex3f(-2.5f, -0.5f, 0.3f);
    glColor3f(1, 0, 1), glVertex3f(-2.7f, 0.5f, -0.2f);
    glColor3f(1, 1, 1), glVertex3f(-0.4f, 0.3f, 0);
    glEnd();
    glPopMatrix();
  }
  return harness_finish(&h);
}
