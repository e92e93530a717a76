/* The immediate-mode commands in every type: glColor{3,4}{b,s,i,f,d,ub,us,
 * ui}[v] with the spec's normalisation of integer colours (table 2.9:
 * unsigned c/(2^b-1), signed (2c+1)/(2^b-1)), including negative and
 * out-of-range values that clamp; glVertex{2,3,4}{s,i,f,d}[v] (w != 1 for
 * the 4-component forms); glTexCoord/glNormal in between (ignored without
 * lighting and texturing, but must not disturb anything). Each colour
 * command fills one cell of a grid with a flat rect. Each glColor3* is
 * preceded by a glColor4f with alpha 1: Mesa 22.3 sometimes keeps the
 * previous alpha after glColor4* then glColor3* (its vbo attribute-size
 * shortcut; the spec sets alpha to 1), and the reset makes the spec's and
 * Mesa's answers the same, leaving the 3-component normalisation tested. */
// conformance-class: exact
// conformance-case: 64x64 color
// conformance-case: 64x64 vertex
// conformance-case: 96x72 color
#include "harness.h"

static int cell = 0;
static void next_cell(void) {
  int x = cell % 8, y = cell / 8;
  ++cell;
  glBegin(GL_QUADS);
  glVertex2i(x, y), glVertex2i(x + 1, y), glVertex2i(x + 1, y + 1), glVertex2i(x, y + 1);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  if (harness_variant(&h, "color")) {
    glOrtho(0, 8, 0, 8, -1, 1);
    glShadeModel(GL_FLAT);
    const GLbyte b[4] = {127, -128, 0, 64};
    const GLshort s[4] = {32767, -32768, 16384, -1};
    const GLint i[4] = {2147483647, 0, 1073741824, -5};
    const GLubyte ub[4] = {255, 128, 1, 200};
    const GLushort us[4] = {65535, 32768, 257, 0};
    const GLuint ui[4] = {4294967295u, 2147483648u, 16777216u, 0};
    const GLfloat f[4] = {0.25f, 2.0f, -1.0f, 0.6f};
    const GLdouble dd[4] = {0.75, 0.5, 0.125, 1};
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3b(b[0], b[1], b[2]), next_cell();
    glColor4b(b[3], b[0], b[3], b[1]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3bv(b + 1), next_cell();
    glColor4bv(b), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3s(s[0], s[2], s[1]), next_cell();
    glColor4s(s[2], s[3], s[0], s[2]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3sv(s + 1), next_cell();
    glColor4sv(s), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3i(i[0], i[2], i[1]), next_cell();
    glColor4i(i[2], i[3], i[0], i[2]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3iv(i + 1), next_cell();
    glColor4iv(i), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3ub(ub[0], ub[2], ub[1]), next_cell();
    glColor4ub(ub[3], ub[1], ub[2], ub[1]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3ubv(ub + 1), next_cell();
    glColor4ubv(ub), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3us(us[0], us[2], us[1]), next_cell();
    glColor4us(us[2], us[1], us[0], us[1]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3usv(us + 1), next_cell();
    glColor4usv(us), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3ui(ui[0], ui[2], ui[1]), next_cell();
    glColor4ui(ui[2], ui[1], ui[0], ui[1]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3uiv(ui + 1), next_cell();
    glColor4uiv(ui), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3f(f[0], f[1], f[2]), next_cell();
    glColor4f(f[3], f[0], f[1], f[0]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3fv(f + 1), next_cell();
    glColor4fv(f), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3d(dd[0], dd[1], dd[2]), next_cell();
    glColor4d(dd[2], dd[0], dd[1], dd[1]), next_cell();
    glColor4f(0, 0, 0, 1); /* see the header */
    glColor3dv(dd + 1), next_cell();
    glColor4dv(dd), next_cell();
    glNormal3b(1, 2, 3), glTexCoord1i(4), next_cell(); /* colour unchanged */
    return harness_finish(&h);
  }
  glOrtho(0, 16, 0, 16, -1, 1);
  const GLshort vs[4] = {1, 1, 0, 1};
  const GLint vi[4] = {6, 1, 0, 1};
  const GLfloat vf[4] = {2.2f, 1.4f, 0.5f, 0.5f}; /* w = 0.5: doubled */
  const GLdouble vd[4] = {5.5, 0.25, -0.5, 0.5};
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2s(vs[0], vs[1]), glVertex2i(vi[0], vi[1]), glVertex2f(3.5f, 5.0f);
  glColor3f(0, 1, 0);
  glVertex2sv(vs), glVertex2iv(vi), glVertex2fv(vf);
  glColor3f(0, 0, 1);
  glVertex2d(8.0, 1.0), glVertex2dv(vd), glVertex3s(9, 6, 0);
  glColor3f(1, 1, 0);
  glVertex3i(12, 1, 0), glVertex3f(15.0f, 1.5f, 0.2f), glVertex3d(13.5, 6.0, -0.2);
  glColor3f(0, 1, 1);
  glVertex3sv(vs), glVertex3iv(vi), glVertex3fv(vf);
  glColor3f(1, 0, 1);
  glTexCoord2f(0.5f, 0.5f), glNormal3f(0, 0, 1);
  glVertex4s(2, 16, 0, 2), glVertex4i(14, 16, 0, 2), glVertex4f(4.0f, 4.5f, 0, 0.5f);
  glColor3f(1, 1, 1);
  glVertex4d(1.0, 14.0, 0, 1), glVertex4fv(vf), glVertex4dv(vd);
  glColor3f(1, 0.5f, 0);
  const GLshort v4s[4] = {24, 20, 0, 2};
  const GLint v4i[4] = {30, 30, 0, 2};
  glVertex4sv(v4s), glVertex4iv(v4i), glVertex3dv(vd);
  glEnd();
  return harness_finish(&h);
}
