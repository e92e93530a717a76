/* 3D textures (OpenGL 1.5 spec §3.8, GL 1.2): an 8 x 8 x 8 volume of
 * distinct texels sampled on slices through it. "nearest" and "linear":
 * four quads at constant r (between texel planes for NEAREST, across them
 * for LINEAR, which blends two images: the 2 x 2 x 2 trilinear filter) and
 * one slanted quad whose r runs through the volume. The wrap cases put
 * GL_TEXTURE_WRAP_R (S and T stay GL_REPEAT) to REPEAT, CLAMP,
 * CLAMP_TO_EDGE, CLAMP_TO_BORDER and MIRRORED_REPEAT on quads whose r runs
 * from -1.3 to 2.3 along y, GL_NEAREST on the left, GL_LINEAR on the
 * right. "precedence": GL_TEXTURE_2D and GL_TEXTURE_3D both enabled, the
 * 3D texture wins (§3.8.15); 3D disabled again, the 2D one shows. Left
 * out: border texels (Gallium's Mesa strips them, texture_wrap.c). */
// conformance-class: filled
// conformance-case: 96x96 nearest
// conformance-case: 96x96 linear
// conformance-case: 96x48 wrap_repeat
// conformance-case: 96x48 wrap_clamp
// conformance-case: 96x48 wrap_clamp_to_edge
// conformance-case: 96x48 wrap_clamp_to_border
// conformance-case: 96x48 wrap_mirrored_repeat
// conformance-case: 96x48 precedence
#define GL_GLEXT_PROTOTYPES 1
#include <string.h>

#include "texture_common.h"

enum { kSize = 8 };

static void make_volume(GLenum filter, GLenum wrap_r) {
  static GLubyte texels[kSize * kSize * kSize * 4];
  for (int k = 0; k < kSize; ++k)
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        GLubyte* t = texels + 4 * ((k * kSize + j) * kSize + i);
        t[0] = (GLubyte)(20 + 30 * i);
        t[1] = (GLubyte)(((i + j) & 1) ? 230 - 25 * j : 40 + 10 * j);
        t[2] = (GLubyte)(15 + 32 * k);
        t[3] = 255;
      }
  static const GLfloat border[4] = {0.9f, 0.8f, 0.1f, 1};
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, kSize, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, wrap_r);
  glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
}

/* A quad over [x0, x1] x [y0, y1] with s, t over [0, 1] and r from r0
 * at the bottom to r1 at the top. */
static void volume_quad(float x0, float y0, float x1, float y1, float r0, float r1) {
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, r0), glVertex2f(x0, y0);
  glTexCoord3f(1, 0, r0), glVertex2f(x1, y0);
  glTexCoord3f(1, 1, r1), glVertex2f(x1, y1);
  glTexCoord3f(0, 1, r1), glVertex2f(x0, y1);
  glEnd();
}

static void slices(GLenum filter) {
  make_volume(filter, GL_REPEAT);
  /* NEAREST: r inside texel planes; LINEAR: between two planes' centres. */
  const float r[4] = {0.07f, 0.33f, 0.58f, 0.91f};
  for (int q = 0; q < 4; ++q) {
    const float x = -0.96f + 0.49f * (float)q;
    volume_quad(x, 0.06f, x + 0.45f, 0.5f, r[q], r[q]);
  }
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glRotatef(7, 0, 0, 1);
  volume_quad(-0.9f, -0.93f, 0.9f, -0.05f, 0.02f, 0.97f);
  glPopMatrix();
  glBegin(GL_QUADS); /* one texel plane per eighth of x, r along x */
  glTexCoord3f(0.1f, 0.2f, 0.0f), glVertex2f(-0.97f, 0.55f);
  glTexCoord3f(0.1f, 0.2f, 1.0f), glVertex2f(0.97f, 0.55f);
  glTexCoord3f(0.9f, 0.7f, 1.0f), glVertex2f(0.97f, 0.97f);
  glTexCoord3f(0.9f, 0.7f, 0.0f), glVertex2f(-0.97f, 0.97f);
  glEnd();
}

static void wrap(GLenum mode) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_3D, names[0]);
  make_volume(GL_NEAREST, mode);
  volume_quad(-0.97f, -0.93f, -0.03f, 0.95f, -1.3f, 2.3f);
  glBindTexture(GL_TEXTURE_3D, names[1]);
  make_volume(GL_LINEAR, mode);
  volume_quad(0.03f, -0.93f, 0.97f, 0.95f, -1.3f, 2.3f);
}

static void precedence(void) {
  static GLubyte plane[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    plane[4 * i] = (GLubyte)(i * 16);
    plane[4 * i + 1] = 200;
    plane[4 * i + 2] = (GLubyte)(255 - i * 16);
    plane[4 * i + 3] = 255;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, plane);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  make_volume(GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  volume_quad(-0.97f, -0.93f, -0.03f, 0.95f, 0.3f, 0.8f);
  glDisable(GL_TEXTURE_3D);
  volume_quad(0.03f, -0.93f, 0.97f, 0.95f, 0.3f, 0.8f);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.15f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_3D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  if (harness_variant(&h, "nearest")) slices(GL_NEAREST);
  if (harness_variant(&h, "linear")) slices(GL_LINEAR);
  if (harness_variant(&h, "wrap_repeat")) wrap(GL_REPEAT);
  if (harness_variant(&h, "wrap_clamp")) wrap(GL_CLAMP);
  if (harness_variant(&h, "wrap_clamp_to_edge")) wrap(GL_CLAMP_TO_EDGE);
  if (harness_variant(&h, "wrap_clamp_to_border")) wrap(GL_CLAMP_TO_BORDER);
  if (harness_variant(&h, "wrap_mirrored_repeat")) wrap(GL_MIRRORED_REPEAT);
  if (harness_variant(&h, "precedence")) precedence();
  return harness_finish(&h);
}
