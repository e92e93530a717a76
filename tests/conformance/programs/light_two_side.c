/* Two-sided lighting (spec 2.1 §2.14.1: with LIGHT_MODEL_TWO_SIDE a back
 * face takes the back material and the negated normal): an open cylinder
 * cut away so its inside (back faces) shows, a grid seen from behind, a
 * clockwise front face with GL_FRONT_FACE = GL_CW; with TWO_SIDE off the back
 * faces get the front colour lit with the unnegated normal. */
// conformance-class: filled
// conformance-case: 64x64 on
// conformance-case: 128x128 on
// conformance-case: 128x128 off
// conformance-case: 160x120 cw
// conformance-case: 96x96 cull
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

/* Half a cylinder around the y axis (the half towards −z), outward normals,
 * counter-clockwise seen from outside: from the eye at +z we see its inside. */
static void half_cylinder(float cx, float cy, float cz, float r, float height) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 24; ++i) {
    const double u = LIT_PI + LIT_PI * i / 24; /* π … 2π: z = r sin u ≤ 0 */
    const float nx = (float)cos(u), nz = (float)sin(u);
    glNormal3f(nx, 0, nz);
    glVertex3f(cx + r * nx, cy, cz + r * nz);
    glVertex3f(cx + r * nx, cy + height, cz + r * nz);
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 1, 0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, !harness_variant(&h, "off"));
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  lit_material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 0.5f);
  lit_material4(GL_BACK, GL_AMBIENT, 0.1f, 0.3f, 0.1f, 1);
  lit_material4(GL_BACK, GL_SPECULAR, 1, 1, 1, 1);
  lit_material4(GL_BACK, GL_EMISSION, 0.1f, 0, 0.1f, 1);
  glMaterialf(GL_BACK, GL_SHININESS, 50);
  if (harness_variant(&h, "cw")) glFrontFace(GL_CW);
  if (harness_variant(&h, "cull")) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
  }
  half_cylinder(-1, -1, -4.5f, 0.9f, 2);
  lit_sphere(1.2f, 0.6f, -4, 0.6f, 24, 16); /* front faces */
  /* A grid turned away from the eye: its back face shows. */
  glPushMatrix();
  glTranslatef(1.2f, -0.9f, -4);
  glRotatef(140, 0, 1, 0);
  glRotatef(-20, 1, 0, 0);
  lit_grid(-0.7f, -0.5f, 0.7f, 0.5f, 0, 6);
  glPopMatrix();
  return harness_finish(&h);
}
