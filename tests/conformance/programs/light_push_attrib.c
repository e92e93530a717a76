/* glPushAttrib / glPopAttrib with the lighting state (spec 2.1 §6.1.14:
 * GL_LIGHTING_BIT holds the lights, light model, materials, colour-material
 * mode, shade model and the LIGHTING / LIGHTi / COLOR_MATERIAL enables;
 * GL_ENABLE_BIT holds the enables too): a pop that turns GL_COLOR_MATERIAL
 * off keeps the last tracked colour in the material (as glDisable does); a
 * pop that turns it on tracks the current colour at once; popping
 * GL_LIGHTING_BIT restores lights moved inside; GL_CURRENT_BIT restores the
 * colour that colour material follows; GL_TRANSFORM_BIT restores
 * GL_NORMALIZE.
 *
 * Left out, where Mesa 22.3 departs from the spec ("the material parameters
 * track the current color at all times", §2.14.3): after a glPopAttrib that
 * restores the current colour (GL_CURRENT_BIT) or the colour-material state
 * (GL_LIGHTING_BIT) while tracking stays on, Mesa keeps the material of the
 * last glColor until the next glColor; Candela tracks the restored colour
 * (tests/gl/api_lighting_test.cpp checks that). Here a glColor follows such
 * pops before anything is drawn. */
// conformance-class: filled
// conformance-case: 64x64 enable_off
// conformance-case: 128x96 enable_off
// conformance-case: 96x96 enable_on
// conformance-case: 128x96 lighting
// conformance-case: 96x96 lighting_track
// conformance-case: 128x96 current
// conformance-case: 96x96 transform
#include "harness.h"
#include "lit_mesh.h"

static void ball(int k) {
  lit_sphere(-1.8f + 1.2f * (float)(k % 4), k < 4 ? 0.6f : -0.6f, -4.5f, 0.5f, 16, 10);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  if (harness_variant(&h, "enable_off")) {
    glColor3f(0.9f, 0.1f, 0.1f);
    ball(0); /* default diffuse */
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.9f, 0.1f);
    ball(1);       /* green */
    glPopAttrib(); /* colour material off: diffuse stays green */
    glColor3f(0.1f, 0.1f, 0.9f);
    ball(2);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glPopAttrib(); /* tracked blue for an instant, then latched */
    glColor3f(1, 1, 0);
    ball(3);
  } else if (harness_variant(&h, "enable_on")) {
    glEnable(GL_COLOR_MATERIAL);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.9f, 0.1f);
    ball(0);       /* the default white colour was latched: white diffuse */
    glPopAttrib(); /* on again: green at once */
    ball(1);
  } else if (harness_variant(&h, "lighting")) {
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1);
    glPushAttrib(GL_LIGHTING_BIT);
    lit_light4(GL_LIGHT0, GL_POSITION, 1, -1, 0.5f, 0);
    glEnable(GL_LIGHT1);
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.2f, 0.2f, 1);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.2f, 1);
    glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    ball(0);
    glPopAttrib();
    ball(1);
    glPushAttrib(GL_LIGHTING_BIT);
    glDisable(GL_LIGHTING);
    ball(2);
    glPopAttrib();
    ball(3);
  } else if (harness_variant(&h, "lighting_track")) {
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1);
    glPushAttrib(GL_LIGHTING_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.5f, 0.1f);
    ball(0);
    glPopAttrib(); /* material and the enable restored: blue again */
    ball(1);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.2f, 0.9f, 0.2f);
    glPushAttrib(GL_LIGHTING_BIT);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor3f(0.3f, 0, 0.3f);
    ball(2);
    glPopAttrib(); /* DIFFUSE mode again, tracking the current colour */
    glColor3f(0.9f, 0.9f, 0.3f);
    ball(3);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1, 1, 1);
    ball(4);
  } else if (harness_variant(&h, "current")) {
    glColor3f(0.9f, 0.2f, 0.2f);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.2f, 0.9f, 0.2f);
    ball(0);                     /* tracking off: the default material */
    glPopAttrib();               /* red again */
    glEnable(GL_COLOR_MATERIAL); /* diffuse red at once */
    ball(1);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.2f, 0.2f, 0.9f);
    ball(2);                      /* blue */
    glDisable(GL_COLOR_MATERIAL); /* latched blue */
    glPopAttrib();                /* current colour red, material stays blue */
    ball(3);
  } else { /* transform */
    glPushAttrib(GL_TRANSFORM_BIT);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glScalef(1, 1, 0.4f);
    glTranslatef(0, 0, -4.5f / 0.4f + 4.5f);
    ball(0);
    glPopAttrib();
    ball(1); /* unnormalised normals */
    glPopMatrix();
  }
  lit_grid(-4, -3, 4, 3, -7, 8);
  return harness_finish(&h);
}
