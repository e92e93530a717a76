/* Display lists: GL_COMPILE records without drawing, GL_COMPILE_AND_EXECUTE
 * draws while recording, lists capture state changes (colour, matrices,
 * shade model) and replay them, glCallList nests lists, a list calling an
 * undefined list is harmless, glDeleteLists removes, glNewList of an
 * existing list replaces it. */
// conformance-class: filled
// conformance-case: 64x64 compile
// conformance-case: 64x64 compile_and_execute
// conformance-case: 128x96 nested
// conformance-case: 128x96 replace
#include "harness.h"

static void square(void) {
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0), glVertex2f(-0.2f, -0.2f);
  glColor3f(0, 1, 0), glVertex2f(0.2f, -0.2f);
  glColor3f(0, 0, 1), glVertex2f(0.2f, 0.2f);
  glColor3f(1, 1, 0), glVertex2f(-0.2f, 0.2f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint base = glGenLists(4);
  GLenum mode = harness_variant(&h, "compile_and_execute") ? GL_COMPILE_AND_EXECUTE : GL_COMPILE;
  glTranslatef(0, 1.2f, 0); /* COMPILE_AND_EXECUTE draws the first list up here */
  glNewList(base, mode);
  glTranslatef(-0.6f, -0.6f, 0); /* executed too under COMPILE_AND_EXECUTE */
  square();
  glEndList();
  glNewList(base + 1, GL_COMPILE);
  glShadeModel(GL_FLAT);
  glTranslatef(0.6f, 0, 0);
  glCallList(base);
  glCallList(base + 3); /* undefined: nothing */
  glEndList();
  glNewList(base + 2, GL_COMPILE);
  glPushMatrix();
  glRotatef(30, 0, 0, 1);
  glCallList(base + 1); /* nested two deep */
  glPopMatrix();
  glShadeModel(GL_SMOOTH);
  glEndList();
  if (harness_variant(&h, "replace")) {
    glNewList(base, GL_COMPILE); /* replaces the first list */
    glColor3f(0.5f, 0.5f, 1);
    glRectf(-0.1f, -0.1f, 0.1f, 0.1f);
    glEndList();
    glDeleteLists(base + 3, 1);
  }
  glLoadIdentity();
  if (harness_variant(&h, "nested") || harness_variant(&h, "replace")) {
    glCallList(base + 2);
    glTranslatef(0.7f, 0.7f, 0);
    glCallList(base + 2);
  } else {
    glCallList(base);
    glLoadIdentity();
    glTranslatef(0, 1.2f, 0);
    glCallList(base + 1);
  }
  glDeleteLists(base, 4);
  glLoadIdentity();
  glCallList(base); /* deleted: nothing */
  return harness_finish(&h);
}
