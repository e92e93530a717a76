/* The texture matrix (spec §2.11.2): glMatrixMode(GL_TEXTURE) with
 * rotation, scale and translation applied to explicit coordinates
 * ("transform"), a projective matrix whose q row is not (0 0 0 1)
 * ("projective"), and the texture matrix stack (push, change, pop) over
 * several quads, with glGet reading it back into the next one ("stack").
 * Where Mesa departs from the spec: llvmpipe draws the quad right after a
 * glPopMatrix of the texture stack with a stale matrix (glGet reads the
 * popped one; OSMesa probe, Mesa 22.3), so the program touches the matrix
 * with an identity glTranslatef after the pop; Candela's gl tests check
 * the pop alone. */
// conformance-class: filled
// conformance-case: 64x64 transform
// conformance-case: 64x64 projective
// conformance-case: 96x32 stack
#include "texture_common.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte texels[4 * 8 * 8];
  const GLubyte a[3] = {230, 60, 60}, b[3] = {60, 200, 230};
  texture_checker(texels, 8, 8, 2, a, b);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glMatrixMode(GL_TEXTURE);
  if (harness_variant(&h, "transform")) {
    glTranslatef(0.5f, 0.5f, 0);
    glRotatef(30, 0, 0, 1);
    glScalef(1.7f, 0.8f, 1);
    glTranslatef(-0.5f, -0.5f, 0);
    texture_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 1, 1);
  }
  if (harness_variant(&h, "projective")) {
    const GLfloat m[16] = {1, 0, 0, 0.6f, 0, 1, 0, 0.3f, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadMatrixf(m);
    texture_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 1.5f, 1.5f);
  }
  if (harness_variant(&h, "stack")) {
    glScalef(2, 2, 1);
    glPushMatrix();
    glRotatef(45, 0, 0, 1);
    texture_quad(-0.95f, -0.8f, -0.4f, 0.8f, 0, 0, 1, 1);
    glPopMatrix();
    glTranslatef(0, 0, 0); /* Mesa: see the header */
    texture_quad(-0.3f, -0.8f, 0.3f, 0.8f, 0, 0, 1, 1);
    GLfloat m[16];
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    m[12] = 0.25f;
    glLoadMatrixf(m);
    texture_quad(0.4f, -0.8f, 0.95f, 0.8f, 0, 0, 1, 1);
  }
  glMatrixMode(GL_MODELVIEW);
  return harness_finish(&h);
}
