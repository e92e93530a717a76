/* The colour sum after texturing (spec 1.5 §3.9, GL 1.2 separate specular):
 * with GL_SEPARATE_SPECULAR_COLOR the texture function (GL_MODULATE here,
 * GL_REPLACE in one case) applies to the primary colour only and the
 * secondary (specular) colour is added after it, so highlights stay white
 * on a dark texture; with GL_SINGLE_COLOR the highlight is modulated too.
 * Lit spheres, a torus and a grid, textured by object-linear texgen with a
 * checker; smooth and flat shading; two-sided lighting seen from the back. */
// conformance-class: filled
// conformance-case: 96x96 separate
// conformance-case: 96x96 single
// conformance-case: 96x72 separate_flat
// conformance-case: 96x72 separate_replace
// conformance-case: 96x72 separate_two_sided
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"
#include "texture_common.h"

static void checker_texture(void) {
  static const GLubyte dark[3] = {40, 30, 90}, mid[3] = {120, 150, 60};
  static GLubyte texels[4 * 16 * 16];
  texture_checker(texels, 16, 16, 4, dark, mid);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  static const GLfloat s_plane[4] = {1.5f, 0, 0.3f, 0}, t_plane[4] = {0, 1.5f, 0.2f, 0};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  checker_texture();
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
            strstr(h.variant, "replace") ? GL_REPLACE : GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, strncmp(h.variant, "separate", 8) == 0
                                                  ? GL_SEPARATE_SPECULAR_COLOR
                                                  : GL_SINGLE_COLOR);
  if (strstr(h.variant, "flat")) glShadeModel(GL_FLAT);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
  lit_light4(GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
  lit_material4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.9f, 0.8f, 0.7f, 1);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  if (strstr(h.variant, "two_sided")) {
    /* The grid turned away from the eye: its back faces, lit by the back
     * material with the normal reversed. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit_material4(GL_BACK, GL_DIFFUSE, 0.3f, 0.9f, 0.6f, 1);
    glPushMatrix();
    glTranslatef(0, 0, -6);
    glRotatef(160, 0, 1, 0);
    lit_grid(-3, -2, 3, 2, 0, 10);
    glPopMatrix();
  } else {
    lit_sphere(-0.7f, 0.3f, -4, 1, 28, 18);
    glPushMatrix();
    glTranslatef(1.1f, -0.5f, -4);
    glRotatef(60, 1, 0.3f, 0);
    lit_torus(0.5f, 0.2f, 28, 12);
    glPopMatrix();
    lit_grid(-4, -3, 4, 3, -7, 10);
  }
  return harness_finish(&h);
}
