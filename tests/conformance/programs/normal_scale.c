/* Normals under scaled modelview matrices (spec 2.1 §2.11.3: n' = n·M⁻¹, the
 * inverse transpose, then GL_RESCALE_NORMAL multiplies by 1 / |third row of
 * M⁻¹| and GL_NORMALIZE makes n' unit; the lighting equation uses n' as it
 * is): non-uniform scales without either (the unnormalised normal brightens
 * or darkens diffuse and specular), with GL_NORMALIZE, with
 * GL_RESCALE_NORMAL (exact for a uniform scale, not for a non-uniform one),
 * with both (NORMALIZE wins), uniform scales, and non-unit normals given by
 * the program. */
// conformance-class: filled
// conformance-case: 64x64 none
// conformance-case: 128x128 none
// conformance-case: 96x96 normalize
// conformance-case: 128x128 normalize
// conformance-case: 128x96 rescale
// conformance-case: 96x96 both
// conformance-case: 128x128 uniform_rescale
// conformance-case: 96x96 uniform_none
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_model_ambient(0.1f, 0.1f, 0.1f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  if (strstr(h.variant, "normalize") || harness_variant(&h, "both")) glEnable(GL_NORMALIZE);
  if (strstr(h.variant, "rescale") || harness_variant(&h, "both")) glEnable(GL_RESCALE_NORMAL);
  const int uniform = strncmp(h.variant, "uniform", 7) == 0;
  glPushMatrix();
  glTranslatef(-1.1f, 0.3f, -4.5f);
  glRotatef(30, 0, 0, 1);
  if (uniform)
    glScalef(0.5f, 0.5f, 0.5f);
  else
    glScalef(1.6f, 0.5f, 0.9f);
  lit_sphere(0, 0, 0, 1, 24, 16);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.0f, 0.2f, -4);
  if (uniform)
    glScalef(2.5f, 2.5f, 2.5f);
  else
    glScalef(0.4f, 1.8f, 0.3f);
  glRotatef(60, 1, 0.5f, 0);
  lit_torus(0.25f, 0.1f, 24, 10);
  glPopMatrix();
  /* Non-unit normals from the program: length 0.5 and 2. */
  glPushMatrix();
  glTranslatef(0, -1.2f, -4);
  if (uniform) glScalef(3, 3, 3);
  glBegin(GL_QUADS);
  glNormal3f(0, 0, 0.5f);
  glVertex3f(-1.2f, -0.3f, 0);
  glVertex3f(-0.2f, -0.3f, 0);
  glNormal3f(0.4f, 0.4f, 2);
  glVertex3f(-0.2f, 0.3f, 0);
  glVertex3f(-1.2f, 0.3f, 0);
  glEnd();
  glPopMatrix();
  return harness_finish(&h);
}
