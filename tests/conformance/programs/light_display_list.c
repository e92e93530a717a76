/* Lighting inside display lists (spec 2.1 §5.4: glLight, glLightModel,
 * glMaterial, glColorMaterial, glShadeModel and the lighting enables are
 * compiled): a list that sets up the lights and materials and draws, called
 * under different modelview matrices (a light position in the list is
 * transformed by the matrix at playback), glMaterial between glBegin and
 * glEnd inside a list (see the comment there for a Mesa bug avoided), glColorMaterial and glColor
 * in a list, and GL_COMPILE_AND_EXECUTE. */
// conformance-class: filled
// conformance-case: 64x64 setup
// conformance-case: 128x128 setup
// conformance-case: 128x96 position
// conformance-case: 96x96 begin_end
// conformance-case: 128x128 color_material
// conformance-case: 96x96 compile_and_execute
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  const GLuint list = glGenLists(2);
  if (harness_variant(&h, "setup") || harness_variant(&h, "compile_and_execute")) {
    glNewList(list, harness_variant(&h, "setup") ? GL_COMPILE : GL_COMPILE_AND_EXECUTE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    lit_light4(GL_LIGHT1, GL_POSITION, 1, 1, 1, 0);
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.7f, 0.3f, 1);
    lit_light4(GL_LIGHT1, GL_SPECULAR, 1, 1, 1, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    lit_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    lit_sphere(-0.8f, 0.3f, -4, 0.8f, 24, 16);
    glEndList();
    glDisable(GL_LIGHTING); /* the list's glEnable turns it on again */
    glCallList(list);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1);
    lit_sphere(1.1f, -0.2f, -4, 0.6f, 20, 12);
  } else if (harness_variant(&h, "position")) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNewList(list, GL_COMPILE);
    lit_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1.5f, 1); /* 1.5 in front of the sphere's centre */
    lit_sphere(0, 0, 0, 0.6f, 20, 12);
    glEndList();
    for (int k = 0; k < 3; ++k) {
      glPushMatrix();
      glTranslatef(-1.4f + 1.4f * (float)k, 0.2f * (float)k, -4.5f);
      glRotatef(-60.0f + 60.0f * (float)k, 0, 1, 0);
      glCallList(list);
      glPopMatrix();
    }
  } else if (harness_variant(&h, "begin_end")) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    glNormal3f(0, 0, 1);
    /* Both material terms appear before the first vertex: Mesa 22.3's
     * display-list compiler drops the strip's first triangle when a
     * glMaterial term is first set after the first vertex (its vertex
     * format "upgrade"; immediate mode is right). */
    lit_material4(GL_FRONT, GL_AMBIENT, 0, 0, 0.3f, 1);
    for (int i = 0; i <= 10; ++i) {
      lit_material4(GL_FRONT, GL_DIFFUSE, 0.1f * (float)i, 1 - 0.1f * (float)i, 0.5f, 1);
      glVertex3f(-2 + 0.4f * (float)i, 0.8f, -4);
      lit_material4(GL_FRONT, GL_AMBIENT, 0.05f * (float)i, 0, 0.3f, 1);
      glVertex3f(-2 + 0.4f * (float)i, -0.8f, -4);
    }
    glEnd();
    glEndList();
    glCallList(list);
    lit_sphere(0, -1.3f, -5, 0.4f, 16, 10); /* the list's last material */
  } else {                                  /* color_material */
    glNewList(list, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.3f, 0.2f);
    glEndList();
    glNewList(list + 1, GL_COMPILE);
    lit_sphere(0, 0, 0, 0.6f, 20, 12);
    glColor3f(0.2f, 0.8f, 0.3f);
    glEndList();
    glCallList(list);
    glTranslatef(-1.2f, 0, -4);
    glCallList(list + 1);
    glTranslatef(1.2f, 0, 0);
    glCallList(list + 1);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0, 0, 1);
    glTranslatef(1.2f, 0, 0);
    glCallList(list + 1); /* colour material off again: green latched */
  }
  return harness_finish(&h);
}
