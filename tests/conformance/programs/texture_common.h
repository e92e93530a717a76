/* Shared helpers of the texture_*.c programs (issue 9): procedural texture
 * images (checkers, gradients, one colour per mipmap level), a perspective
 * floor whose texture recedes into minification, and a screen-aligned quad.
 * Images are made in code, small (<= 64 x 64), the same on both sides. */
#ifndef CANDELA_CONFORMANCE_TEXTURE_COMMON_H
#define CANDELA_CONFORMANCE_TEXTURE_COMMON_H

#include <stdlib.h>

#include "harness.h"

/* A w x h RGBA checker of cells `cell` texels wide in colours a and b,
 * with a gradient in alpha so alpha-using modes show something. */
static inline void texture_checker(GLubyte* rgba, int w, int h, int cell, const GLubyte a[3],
                                   const GLubyte b[3]) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const GLubyte* c = ((x / cell + y / cell) & 1) ? b : a;
      GLubyte* p = rgba + 4 * (y * w + x);
      p[0] = c[0], p[1] = c[1], p[2] = c[2];
      p[3] = (GLubyte)(64 + (191 * x) / (w > 1 ? w - 1 : 1));
    }
}

/* A smooth RGBA image: red along x, green along y, blue a diagonal, alpha
 * a radial falloff; texel values avoid exact halves. */
static inline void texture_gradient(GLubyte* rgba, int w, int h) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      GLubyte* p = rgba + 4 * (y * w + x);
      p[0] = (GLubyte)(20 + 215 * x / (w > 1 ? w - 1 : 1));
      p[1] = (GLubyte)(30 + 200 * y / (h > 1 ? h - 1 : 1));
      p[2] = (GLubyte)(((x + y) * 37) & 0xFF);
      p[3] = (GLubyte)(255 - (abs(2 * x - w) + abs(2 * y - h)) * 100 / (w + h));
    }
}

/* A checker texture of `size` (a power of two) with every mipmap level
 * specified by glTexImage2D: level n a checker in colour n of a fixed list,
 * so which levels minification picks and blends shows in the image. */
static inline void texture_level_colors(int size) {
  static const GLubyte colors[][3] = {{230, 40, 40},  {40, 200, 60},  {50, 80, 230},
                                      {230, 210, 40}, {200, 60, 210}, {40, 210, 210},
                                      {240, 140, 30}, {250, 250, 250}};
  static const GLubyte dark[3] = {20, 20, 30};
  static GLubyte texels[4 * 64 * 64];
  int level = 0;
  for (int s = size; s >= 1; s /= 2, ++level) {
    texture_checker(texels, s, s, s >= 8 ? s / 8 : 1, colors[level % 8], dark);
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  }
}

/* A floor from z = -1 to z = -16 under a frustum, turned 23 degrees about
 * the vertical so no window row has one texture coordinate t (rows of
 * samples exactly on a texel edge would flip as a whole between two
 * renderers' rounding), texture repeated `repeat` times across and along
 * it. Sets and leaves the projection. */
static inline void texture_floor(float repeat) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.4, 0.4, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);
  glRotatef(23, 0, 1, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0), glVertex3f(-5, -1, 5);
  glTexCoord2f(repeat, 0), glVertex3f(5, -1, 5);
  glTexCoord2f(repeat, repeat * 2), glVertex3f(5, -1, -10);
  glTexCoord2f(0, repeat * 2), glVertex3f(-5, -1, -10);
  glEnd();
}

/* A quad over [x0, x1] x [y0, y1] in NDC with texture coordinates
 * [s0, s1] x [t0, t1], the matrices left as they are. */
static inline void texture_quad(float x0, float y0, float x1, float y1, float s0, float t0,
                                float s1, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0), glVertex2f(x0, y0);
  glTexCoord2f(s1, t0), glVertex2f(x1, y0);
  glTexCoord2f(s1, t1), glVertex2f(x1, y1);
  glTexCoord2f(s0, t1), glVertex2f(x0, y1);
  glEnd();
}

#endif
