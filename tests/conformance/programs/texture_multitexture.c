/* Multitexture (GL 1.3 §2.7, §3.8.15): glActiveTexture and
 * glMultiTexCoord with two units (a base checker MODULATEd by a light-map
 * gradient, "two"), four units with different targets, environments and
 * texture matrices, unit 2 1D and unit 3 generated coordinates ("four"),
 * a unit whose texture is incomplete (passes the colour through, "incomplete")
 * and glClientActiveTexture vertex arrays feeding two units ("arrays"). */
// conformance-class: filled
// conformance-case: 64x64 two
// conformance-case: 64x64 four
// conformance-case: 64x64 incomplete
// conformance-case: 64x64 arrays
#define GL_GLEXT_PROTOTYPES 1
#include "texture_common.h"

static void setup_unit(GLenum unit, GLuint name, GLenum target, GLenum mode, int kind) {
  GLubyte texels[4 * 16 * 16];
  const GLubyte a[3] = {220, 200, 180}, b[3] = {90, 40, 30};
  if (kind == 0)
    texture_checker(texels, 16, 16, 4, a, b);
  else
    texture_gradient(texels, 16, 16);
  glActiveTexture(unit);
  glBindTexture(target, name);
  if (target == GL_TEXTURE_1D)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  else
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
  glEnable(target);
}

static void quad(int units) {
  static const float corners[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    const float s = corners[i][0] > 0 ? 1.0f : 0.0f, t = corners[i][1] > 0 ? 1.0f : 0.0f;
    glColor3f(0.6f + 0.4f * s, 0.9f - 0.3f * t, 0.7f);
    for (int u = 0; u < units; ++u)
      glMultiTexCoord2f(GL_TEXTURE0 + u, s * (u + 1), t * (2 - u % 2));
    glVertex2f(corners[i][0], corners[i][1]);
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint names[4];
  glGenTextures(4, names);
  if (harness_variant(&h, "two")) {
    setup_unit(GL_TEXTURE0, names[0], GL_TEXTURE_2D, GL_MODULATE, 0);
    setup_unit(GL_TEXTURE1, names[1], GL_TEXTURE_2D, GL_MODULATE, 1);
    quad(2);
  }
  if (harness_variant(&h, "four")) {
    setup_unit(GL_TEXTURE0, names[0], GL_TEXTURE_2D, GL_REPLACE, 0);
    setup_unit(GL_TEXTURE1, names[1], GL_TEXTURE_2D, GL_ADD, 1);
    glMatrixMode(GL_TEXTURE);
    glRotatef(20, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    setup_unit(GL_TEXTURE2, names[2], GL_TEXTURE_1D, GL_MODULATE, 1);
    setup_unit(GL_TEXTURE3, names[3], GL_TEXTURE_2D, GL_BLEND, 0);
    const GLfloat plane[4] = {0.7f, 0.2f, 0, 0.5f}, color[4] = {0.2f, 0.8f, 0.3f, 1};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    quad(3);
  }
  if (harness_variant(&h, "incomplete")) {
    setup_unit(GL_TEXTURE0, names[0], GL_TEXTURE_2D, GL_MODULATE, 0);
    setup_unit(GL_TEXTURE1, names[1], GL_TEXTURE_2D, GL_REPLACE, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    quad(2);
  }
  if (harness_variant(&h, "arrays")) {
    setup_unit(GL_TEXTURE0, names[0], GL_TEXTURE_2D, GL_MODULATE, 0);
    setup_unit(GL_TEXTURE1, names[1], GL_TEXTURE_2D, GL_MODULATE, 1);
    static const GLfloat vertices[8] = {-0.9f, -0.9f, 0.9f, -0.9f, 0.9f, 0.9f, -0.9f, 0.9f};
    static const GLfloat unit0[8] = {0, 0, 2, 0, 2, 2, 0, 2};
    static const GLfloat unit1[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, vertices);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, unit0);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, unit1);
    glColor3f(1, 0.9f, 0.8f);
    glDrawArrays(GL_QUADS, 0, 4);
  }
  return harness_finish(&h);
}
