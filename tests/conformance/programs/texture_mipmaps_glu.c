/* GLU's mipmap builders (GLU 1.3 §3.1) and GL_GENERATE_MIPMAP (GL 1.4
 * §3.8.8): every level drawn at its own size, side by side in window
 * pixels with GL_NEAREST_MIPMAP_NEAREST, so each block shows one level
 * texel for texel (level n of a 64 x 64 texture on a 64/2^n square has a
 * LOD of exactly n). gluBuild2DMipmaps of a power-of-two RGBA gradient
 * ("rgba"); of a 40 x 24 luminance-alpha image, which GLU scales to 32 x 32
 * first ("npot"); gluBuild2DMipmapLevels loading levels 1-3 only, with
 * GL_TEXTURE_BASE_LEVEL 1 ("levels"); gluBuild1DMipmaps ("1d");
 * gluScaleImage of a 20 x 12 image to 32 x 16, drawn at 1:1 ("scale");
 * GL_GENERATE_MIPMAP from a glTexImage2D ("generate"). */
// conformance-class: filled
// conformance-case: 128x72 rgba
// conformance-case: 128x72 npot
// conformance-case: 128x72 levels
// conformance-case: 128x72 1d
// conformance-case: 128x72 scale
// conformance-case: 128x72 generate
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glu.h>
#include <stdlib.h>

#include "texture_common.h"

/* Level n of a `size` texture at its own size, left to right from x. */
static void draw_levels(int size, int first_level, float t0) {
  float x = 2;
  for (int s = size >> first_level; s >= 1; s /= 2) {
    texture_quad(x, 2, x + s, 2 + s, 0, t0, 1, 1);
    x += s + 2;
  }
}

static void pixel_space(const Harness* h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, h->width, 0, h->height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.2f, 0.1f, 0.25f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_space(&h);
  static GLubyte texels[4 * 64 * 64];
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  int status = 0;
  if (harness_variant(&h, "rgba")) {
    texture_gradient(texels, 64, 64);
    status = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    draw_levels(64, 0, 0);
  }
  if (harness_variant(&h, "npot")) {
    static GLubyte rgba[4 * 40 * 24];
    texture_gradient(rgba, 40, 24);
    for (int i = 0; i < 40 * 24; ++i)
      texels[2 * i] = rgba[4 * i], texels[2 * i + 1] = rgba[4 * i + 3];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    status = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE_ALPHA, 40, 24, GL_LUMINANCE_ALPHA,
                               GL_UNSIGNED_BYTE, texels);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw_levels(32, 0, 0);
  }
  if (harness_variant(&h, "levels")) {
    texture_gradient(texels, 32, 32);
    status = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1,
                                    3, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    draw_levels(64, 1, 0);
  }
  if (harness_variant(&h, "1d")) {
    texture_gradient(texels, 64, 1);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    status = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 64, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    draw_levels(64, 0, 0);
  }
  if (harness_variant(&h, "scale")) {
    static GLubyte small[4 * 20 * 12];
    texture_gradient(small, 20, 12);
    status =
        gluScaleImage(GL_RGBA, 20, 12, GL_UNSIGNED_BYTE, small, 32, 16, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    texture_quad(4, 4, 36, 20, 0, 0, 1, 1);
    status |=
        gluScaleImage(GL_RGBA, 20, 12, GL_UNSIGNED_BYTE, small, 60, 40, GL_UNSIGNED_BYTE, texels);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 60, 40, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    texture_quad(44, 4, 104, 44, 0, 0, 1, 1);
  }
  if (harness_variant(&h, "generate")) {
    texture_gradient(texels, 64, 64);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    draw_levels(64, 0, 0);
  }
  if (status != 0) fprintf(stderr, "GLU returned %d\n", status);
  return harness_finish(&h);
}
