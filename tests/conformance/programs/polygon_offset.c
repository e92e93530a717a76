/* glPolygonOffset with GL_POLYGON_OFFSET_FILL / _LINE: a sloped surface
 * drawn twice (the second time as a triangle on the same plane), the second
 * pulled forward (factor and units, or the slope factor alone) or pushed
 * back, and offset lines over the filled surface. Without an offset the
 * coplanar draw ties, and how ties round is free (the quad and the triangle
 * split the plane differently), so there is no "none" case. */
// conformance-class: filled
// conformance-case: 64x64 factor
// conformance-case: 64x64 fill
// conformance-case: 128x96 fill
// conformance-case: 128x96 negative
// conformance-case: 96x96 line
#include "harness.h"

static void surface(float r, float g, float b) {
  glBegin(GL_QUADS);
  glColor3f(r, g, b);
  glVertex3f(-0.9f, -0.9f, -0.8f), glVertex3f(0.9f, -0.9f, 0.3f);
  glVertex3f(0.9f, 0.9f, 0.9f), glVertex3f(-0.9f, 0.9f, -0.2f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  surface(0.2f, 0.4f, 1);
  if (harness_variant(&h, "fill")) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1, -1); /* pulls the second copy forward */
  } else if (harness_variant(&h, "factor")) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-2, 0); /* the slope alone pulls it forward */
  } else if (harness_variant(&h, "negative")) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2, 4); /* pushes it back: hidden */
  } else if (harness_variant(&h, "line")) {
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1, -2);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  }
  glPushMatrix();
  glLoadIdentity();
  glBegin(GL_TRIANGLES); /* exactly on the surface plane */
  glColor3f(1, 0.6f, 0);
  glVertex3f(-0.9f, -0.9f, -0.8f), glVertex3f(0.9f, -0.9f, 0.3f), glVertex3f(0.9f, 0.9f, 0.9f);
  glEnd();
  glPopMatrix();
  return harness_finish(&h);
}
