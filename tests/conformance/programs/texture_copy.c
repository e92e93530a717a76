/* glCopyTexImage2D / glCopyTexSubImage2D and the 1D forms (spec §3.8.2):
 * a scene drawn, copied into a texture (the whole of it, a part, a part
 * reaching past the window's edge, whose texels the spec leaves undefined
 * and which is therefore cleared over afterwards by a sub-image copy from
 * inside), then the window cleared and the texture drawn on quads; the
 * copied internal formats RGB, RGBA and LUMINANCE ("formats"); a 1D copy of
 * one row ("1d"); sub-image copies into a glTexImage2D texture at offsets
 * ("sub"). */
// conformance-class: filled
// conformance-case: 64x64 whole
// conformance-case: 64x64 formats
// conformance-case: 64x64 1d
// conformance-case: 64x64 sub
#include "texture_common.h"

static void scene(void) {
  glClearColor(0.1f, 0.2f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.2f, 0.1f), glVertex2f(-0.9f, -0.8f);
  glColor3f(0.1f, 1, 0.3f), glVertex2f(0.8f, -0.6f);
  glColor4f(0.2f, 0.3f, 1, 0.5f), glVertex2f(-0.2f, 0.9f);
  glEnd();
  glColor3f(1, 1, 1);
}

static void draw_copy(float x0, float y0, float x1, float y1) {
  glEnable(GL_TEXTURE_2D);
  texture_quad(x0, y0, x1, y1, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  scene();
  if (harness_variant(&h, "whole")) {
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 64, 64, 0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_copy(-1, -1, 0, 0); /* the whole window at half size */
    draw_copy(0.1f, 0.1f, 0.9f, 0.9f);
  }
  if (harness_variant(&h, "formats")) {
    GLuint names[3];
    glGenTextures(3, names);
    const GLenum formats[3] = {GL_RGB, GL_RGBA, GL_LUMINANCE};
    for (int i = 0; i < 3; ++i) {
      glBindTexture(GL_TEXTURE_2D, names[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glCopyTexImage2D(GL_TEXTURE_2D, 0, formats[i], 8 + 12 * i, 10, 16, 32, 0);
    }
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int i = 0; i < 3; ++i) {
      glBindTexture(GL_TEXTURE_2D, names[i]);
      draw_copy(-0.943f + 0.65f * i, -0.9f, -0.41f + 0.65f * i, 0.9f);
    }
  }
  if (harness_variant(&h, "1d")) {
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 20, 64, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 8, 10, 50, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_1D);
    texture_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 1, 1);
  }
  if (harness_variant(&h, "sub")) {
    static GLubyte texels[4 * 32 * 32];
    texture_gradient(texels, 32, 32);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 6, 10, 10, 12, 9);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 20, 0, 40, 30, 12, 32);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 24, 60, 60, 8, 8); /* past the edge: undefined */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 24, 30, 30, 8, 8); /* … replaced */
    glClear(GL_COLOR_BUFFER_BIT);
    draw_copy(-0.9f, -0.9f, 0.9f, 0.9f);
  }
  return harness_finish(&h);
}
