/* glCallLists with every type (BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT,
 * INT, UNSIGNED_INT, FLOAT, 2_BYTES, 3_BYTES, 4_BYTES) and glListBase; each
 * list draws one cell and moves right, so the image spells which lists ran.
 * Also nesting deeper than GL_MAX_LIST_NESTING (a self-calling list stops). */
// conformance-class: filled
// conformance-case: 64x64 BYTE
// conformance-case: 64x64 UNSIGNED_BYTE
// conformance-case: 64x64 SHORT
// conformance-case: 64x64 UNSIGNED_SHORT
// conformance-case: 64x64 INT
// conformance-case: 64x64 UNSIGNED_INT
// conformance-case: 64x64 FLOAT
// conformance-case: 64x64 2_BYTES
// conformance-case: 64x64 3_BYTES
// conformance-case: 64x64 4_BYTES
// conformance-case: 100x100 recursion
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 8, 0, 8, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  /* lists 300..307 and 1..8 draw a cell of their own colour, then step */
  for (int k = 0; k < 8; ++k) {
    float r = (k & 1) ? 1.0f : 0.25f, g = (k & 2) ? 1.0f : 0.25f, b = (k & 4) ? 1.0f : 0.25f;
    glNewList(300 + k, GL_COMPILE);
    glColor3f(r, g, b);
    glRectf(0.1f, 0.1f, 0.9f, 0.9f);
    glTranslatef(1, 0, 0);
    glEndList();
    glNewList(1 + k, GL_COMPILE);
    glColor3f(r * 0.5f, g * 0.5f, b);
    glRectf(0.2f, 0.2f, 0.8f, 0.8f);
    glTranslatef(1, 0, 0);
    glEndList();
  }
  if (harness_variant(&h, "recursion")) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE); /* calls itself: stops at the nesting limit */
    glTranslatef(0.05f, 0.05f, 0);
    glColor3f(1, 1, 1);
    glRectf(0, 0, 0.2f, 0.2f);
    glCallList(list);
    glEndList();
    glCallList(list);
    return harness_finish(&h);
  }
  static const GLbyte b[] = {0, 3, -5, 7}; /* -5: list 295, undefined */
  static const GLubyte ub[] = {0, 3, 5, 7};
  static const GLshort s[] = {0, 3, 5, 7};
  static const GLushort us[] = {0, 3, 5, 7};
  static const GLint i[] = {0, 3, 5, 7};
  static const GLuint ui[] = {0, 3, 5, 7};
  static const GLfloat f[] = {0.0f, 3.0f, 5.0f, 7.0f};
  /* 2/3/4_BYTES encode 0,1,2,3 big-endian (offset from list base 300) */
  static const GLubyte b2[] = {0, 0, 0, 1, 0, 2, 0, 3};
  static const GLubyte b3[] = {0, 0, 4, 0, 0, 1, 0, 0, 6, 0, 0, 3};
  static const GLubyte b4[] = {0, 0, 0, 7, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 5};
  for (int row = 0; row < 2; ++row) {
    glLoadIdentity();
    glTranslatef(0, 1 + row * 3, 0);
    glListBase(row == 0 ? 300 : 1); /* second row: the other lists */
    const char* v = h.variant;
    if (harness_variant(&h, "BYTE")) glCallLists(4, GL_BYTE, b);
    if (harness_variant(&h, "UNSIGNED_BYTE")) glCallLists(4, GL_UNSIGNED_BYTE, ub);
    if (harness_variant(&h, "SHORT")) glCallLists(4, GL_SHORT, s);
    if (harness_variant(&h, "UNSIGNED_SHORT")) glCallLists(4, GL_UNSIGNED_SHORT, us);
    if (harness_variant(&h, "INT")) glCallLists(4, GL_INT, i);
    if (harness_variant(&h, "UNSIGNED_INT")) glCallLists(4, GL_UNSIGNED_INT, ui);
    if (harness_variant(&h, "FLOAT")) glCallLists(4, GL_FLOAT, f);
    if (harness_variant(&h, "2_BYTES")) glCallLists(4, GL_2_BYTES, b2);
    if (harness_variant(&h, "3_BYTES")) glCallLists(4, GL_3_BYTES, b3);
    if (harness_variant(&h, "4_BYTES")) glCallLists(4, GL_4_BYTES, b4);
    (void)v;
  }
  /* a list that calls lists through CallLists sees the ListBase at run time */
  glNewList(500, GL_COMPILE);
  glCallLists(2, GL_UNSIGNED_BYTE, ub + 1);
  glEndList();
  glLoadIdentity();
  glTranslatef(0, 6.5f, 0);
  glListBase(300);
  glCallList(500);
  return harness_finish(&h);
}
