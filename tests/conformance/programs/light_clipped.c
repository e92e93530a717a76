/* Lit primitives clipped by the frustum and user planes (spec 2.1 §2.12,
 * §2.14.8: clipping interpolates the lit colours, front and back, at the new
 * vertices): a sphere through the near plane (seen from inside: back faces
 * under two-sided lighting), spheres and grids across the left, right, top
 * and bottom planes, a user clip plane through a lit torus, flat shading of
 * clipped polygons (the provoking vertex's colour survives). */
// conformance-class: filled
// conformance-case: 64x64 near
// conformance-case: 128x128 near
// conformance-case: 128x96 sides
// conformance-case: 128x128 user_plane
// conformance-case: 96x96 flat_sides
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT1, GL_POSITION, 0.5f, -0.3f, -1, 1);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  lit_material4(GL_BACK, GL_DIFFUSE, 0.9f, 0.8f, 0.2f, 1);
  if (harness_variant(&h, "flat_sides")) glShadeModel(GL_FLAT);
  if (harness_variant(&h, "near")) {
    lit_sphere(0.3f, 0.1f, -1.2f, 0.6f, 32, 20); /* crosses z = -1 */
    lit_sphere(-0.5f, -0.3f, -2.5f, 0.5f, 24, 16);
  } else if (harness_variant(&h, "user_plane")) {
    const GLdouble plane[4] = {1, 0.3, 0, 0.2};
    glPushMatrix();
    glTranslatef(0, 0, -4);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRotatef(50, 1, 0, 0);
    lit_torus(1.1f, 0.35f, 40, 16);
    glPopMatrix();
    lit_sphere(-1.2f, 0.8f, -4, 0.5f, 24, 16);
  } else {
    lit_sphere(-2.0f, 0, -4, 0.9f, 24, 16);
    lit_sphere(2.1f, 0.5f, -4, 0.9f, 24, 16);
    lit_sphere(0, 2.1f, -4.5f, 0.8f, 24, 16);
    lit_sphere(0.4f, -2.0f, -4, 0.7f, 24, 16);
    lit_grid(-8, -6, 8, 6, -9, 10);
  }
  return harness_finish(&h);
}
