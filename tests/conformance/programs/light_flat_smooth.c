/* GL_FLAT against GL_SMOOTH on the same lit meshes (spec 2.1 §2.14.7: the
 * lit colour of the provoking vertex fills the primitive under GL_FLAT):
 * quad-strip spheres (the provoking vertex is the last of each quad),
 * triangle fans and strips, separate triangles and a polygon (its first
 * vertex), with a specular highlight, and under two-sided lighting. */
// conformance-class: filled
// conformance-case: 64x64 flat
// conformance-case: 64x64 smooth
// conformance-case: 128x128 flat
// conformance-case: 128x128 smooth
// conformance-case: 160x120 flat_two_side
// conformance-case: 160x120 smooth_two_side
#include <math.h>
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

static void fan_disc(float cx, float cy, float cz, float r) {
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0, 0, 1);
  glVertex3f(cx, cy, cz + 0.3f);
  for (int i = 0; i <= 16; ++i) {
    const double a = 2 * LIT_PI * i / 16;
    glNormal3f((float)cos(a) * 0.7f, (float)sin(a) * 0.7f, 0.7f);
    glVertex3f(cx + r * (float)cos(a), cy + r * (float)sin(a), cz);
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glShadeModel(strncmp(h.variant, "flat", 4) == 0 ? GL_FLAT : GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  if (strstr(h.variant, "two_side")) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  lit_material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  lit_sphere(-1.2f, 0.5f, -4.5f, 0.8f, 16, 10);
  fan_disc(1.2f, 0.6f, -4.5f, 0.7f);
  /* Separate triangles and a polygon with a normal per vertex. */
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 4; ++i) {
    const float x = -1.6f + 0.8f * (float)i;
    glNormal3f(-0.5f, 0, 1), glVertex3f(x, -1.4f, -4);
    glNormal3f(0.5f, 0.2f, 1), glVertex3f(x + 0.6f, -1.4f, -4);
    glNormal3f(0, 0.8f, 0.6f), glVertex3f(x + 0.3f, -0.7f, -4);
  }
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * LIT_PI * i / 6;
    glNormal3f((float)cos(a), (float)sin(a), 1);
    glVertex3f(1.8f + 0.4f * (float)cos(a), -0.6f + 0.4f * (float)sin(a), -4);
  }
  glEnd();
  /* A torus seen partly from inside under two-sided lighting. */
  glPushMatrix();
  glTranslatef(0, 0, -5);
  glRotatef(80, 1, 0, 0);
  lit_torus(0.6f, 0.2f, 24, 10);
  glPopMatrix();
  return harness_finish(&h);
}
