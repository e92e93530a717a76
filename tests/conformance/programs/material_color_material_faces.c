/* glColorMaterial face selection under two-sided lighting (spec 2.1
 * §2.14.3): tracking FRONT leaves the back material alone and vice versa,
 * FRONT_AND_BACK changes both; shown on a sphere (front faces), the inside
 * of a half cylinder and a grid seen from behind (back faces). Each face
 * variant with the DIFFUSE and the EMISSION mode.
 *
 * Mesa bug worked around on the oracle side only: Mesa 22.3 lights back
 * faces wrongly when a material term is per-vertex for GL_BACK alone
 * (glColorMaterial(GL_BACK, …), or glMaterial(GL_BACK, …) between glBegin
 * and glEnd): the back diffuse colour keeps only its red channel (llvmpipe
 * saturates green and blue, softpipe zeroes them); FRONT_AND_BACK is right.
 * So the oracle tracks FRONT_AND_BACK while it draws back faces only (the
 * front material cannot show there) and draws the front-facing sphere with
 * tracking off and the front material restored, which is what the spec
 * gives for GL_BACK tracking. Candela runs the GL_BACK path itself. */
// conformance-class: filled
// conformance-case: 96x96 front_diffuse
// conformance-case: 96x96 back_diffuse
// conformance-case: 128x128 both_diffuse
// conformance-case: 96x96 front_emission
// conformance-case: 128x96 back_emission
// conformance-case: 96x96 both_ambient
#include <math.h>
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

static void half_cylinder(float cx, float cy, float cz, float r, float height) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 24; ++i) {
    const double u = LIT_PI + LIT_PI * i / 24;
    const float nx = (float)cos(u), nz = (float)sin(u);
    glColor3f(0.5f + 0.5f * nx, 0.3f, 0.8f - 0.02f * (float)i);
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
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  lit_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 1, 0);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1);
  lit_material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1);
  lit_material4(GL_BACK, GL_AMBIENT, 0.1f, 0.3f, 0.1f, 1);
  const GLenum face = strncmp(h.variant, "front", 5) == 0  ? GL_FRONT
                      : strncmp(h.variant, "back", 4) == 0 ? GL_BACK
                                                           : GL_FRONT_AND_BACK;
  const GLenum mode = strstr(h.variant, "emission")  ? GL_EMISSION
                      : strstr(h.variant, "ambient") ? GL_AMBIENT
                                                     : GL_DIFFUSE;
  int oracle_workaround = 0;
#ifdef CONFORMANCE_ORACLE_IS_MESA
  oracle_workaround = face == GL_BACK;
#endif
  glColorMaterial(oracle_workaround ? GL_FRONT_AND_BACK : face, mode);
  glEnable(GL_COLOR_MATERIAL);
  half_cylinder(-1, -1, -4.5f, 0.9f, 2);
  glColor3f(0.3f, 0.9f, 0.4f);
  if (oracle_workaround) {
    glDisable(GL_COLOR_MATERIAL);
    lit_material4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1);
    lit_material4(GL_FRONT, GL_EMISSION, 0, 0, 0, 1);
  }
  lit_sphere(1.2f, 0.6f, -4, 0.6f, 24, 16);
  if (oracle_workaround) glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.9f, 0.9f, 0.2f);
  glPushMatrix();
  glTranslatef(1.2f, -0.9f, -4);
  glRotatef(140, 0, 1, 0);
  lit_grid(-0.7f, -0.5f, 0.7f, 0.5f, 0, 6);
  glPopMatrix();
  return harness_finish(&h);
}
