/* glMaterial on GL_FRONT, GL_BACK and GL_FRONT_AND_BACK (spec 2.1 §2.14.2)
 * with two-sided lighting: each term (ambient, diffuse, specular, emission,
 * shininess, AMBIENT_AND_DIFFUSE) set on one face only leaves the other face
 * alone; the integer forms glMaterialiv / glMateriali map colours from the
 * integer range. A torus cut by a clip plane shows its inside (back faces)
 * next to its outside. */
// conformance-class: filled
// conformance-case: 64x64 front
// conformance-case: 128x128 front
// conformance-case: 128x96 back
// conformance-case: 128x128 both
// conformance-case: 96x96 ints
#include "harness.h"
#include "lit_mesh.h"

static void terms(GLenum face) {
  lit_material4(face, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1);
  lit_material4(face, GL_DIFFUSE, 0.2f, 0.7f, 0.4f, 1);
  lit_material4(face, GL_SPECULAR, 0.9f, 0.9f, 0.5f, 1);
  lit_material4(face, GL_EMISSION, 0.05f, 0, 0.15f, 1);
  glMaterialf(face, GL_SHININESS, 40);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT1, GL_POSITION, 0.5f, -0.5f, -3.5f, 1);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.4f, 0.9f, 1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  if (harness_variant(&h, "front")) terms(GL_FRONT);
  if (harness_variant(&h, "back")) terms(GL_BACK);
  if (harness_variant(&h, "both")) {
    terms(GL_FRONT_AND_BACK);
    lit_material4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.3f, 0.6f, 1);
  }
  if (harness_variant(&h, "ints")) {
    const GLint diffuse[4] = {0x7fffffff, 0x20000000, -0x40000000, 0x7fffffff};
    const GLint specular[4] = {0x60000000, 0x60000000, 0x60000000, 0x7fffffff};
    glMaterialiv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialiv(GL_BACK, GL_SPECULAR, specular);
    glMateriali(GL_BACK, GL_SHININESS, 20);
    glMateriali(GL_FRONT, GL_SHININESS, 3);
  }
  const GLdouble plane[4] = {0, 0, -1, 0}; /* the lower half of the tube: its inside shows */
  glPushMatrix();
  glTranslatef(-0.4f, 0, -4);
  glRotatef(-65, 1, 0, 0);
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  lit_torus(1, 0.4f, 40, 16);
  glDisable(GL_CLIP_PLANE0);
  glPopMatrix();
  lit_sphere(1.5f, 0.9f, -4.5f, 0.5f, 20, 12);
  return harness_finish(&h);
}
