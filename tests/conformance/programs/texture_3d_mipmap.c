/* Mipmapped 3D textures (OpenGL 1.5 spec §3.8.8: λ from the 3D scale
 * factor, ρ with the r term ∂w/∂x = d · ∂r/∂x; 3D mipmap levels halve the
 * depth too) on a floor at a slant whose r runs along its depth as well.
 * "nearest" (NEAREST_MIPMAP_NEAREST) and "trilinear" (LINEAR_MIPMAP_LINEAR)
 * on a 16 x 16 x 16 texture whose levels each have one colour, r spanning
 * 12 repeats of the depth so the r term decides λ; "flat_r" the same with
 * r constant (the 2D λ); "generate": GL_GENERATE_MIPMAP from a glTexImage3D
 * of a checker volume; "glu": gluBuild3DMipmaps of a 16 x 8 x 4 checker
 * volume; "glu_npot": of a 12 x 10 x 6 one, which GLU scales to 16 x 8 x 8
 * first; "glu_levels": gluBuild3DMipmapLevels loading levels 1-4 of an
 * 8 x 8 x 8 volume given as level 1, with GL_TEXTURE_BASE_LEVEL 1.
 * Left out: GL_NEAREST_MIPMAP_* with a GL_LINEAR magnification filter
 * at λ in (0, 0.5]: §3.8.9 sets the magnification threshold c to 0.5
 * there, and llvmpipe, which keeps c = 0.5 for 2D textures (the
 * texture_filters program), minifies from λ > 0 for 3D ones (a probe:
 * level 0 and 1 blended 61 : 39 where λ ≈ 0.39). Candela follows the
 * spec for both; tests/pipeline/texture_sample_3d_test.cpp checks it. */
// conformance-class: filled
// conformance-case: 96x72 nearest
// conformance-case: 96x72 trilinear
// conformance-case: 96x72 flat_r
// conformance-case: 96x72 generate
// conformance-case: 96x72 glu
// conformance-case: 96x72 glu_npot
// conformance-case: 96x72 glu_levels
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glu.h>
#include <stdlib.h>

#include "texture_common.h"

/* One colour per level of a size³ texture (levels 0 … log2 size). */
static void level_colors(int size) {
  static const GLubyte colors[][3] = {{230, 40, 40},  {40, 210, 60},  {50, 80, 240},
                                      {240, 220, 40}, {200, 60, 220}, {40, 220, 220},
                                      {250, 250, 250}};
  GLubyte* texels = malloc((size_t)size * size * size * 4);
  for (int level = 0, s = size; s >= 1; ++level, s /= 2) {
    for (int i = 0; i < s * s * s; ++i) {
      texels[4 * i] = colors[level][0];
      texels[4 * i + 1] = colors[level][1];
      texels[4 * i + 2] = colors[level][2];
      texels[4 * i + 3] = 255;
    }
    glTexImage3D(GL_TEXTURE_3D, level, GL_RGB, s, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  }
  free(texels);
}

/* A w x h x d checker volume, cells of `cell` texels, two colours mixed
 * with a gradient along r. */
static GLubyte* checker_volume(int w, int h, int d, int cell) {
  GLubyte* texels = malloc((size_t)w * h * d * 4);
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        GLubyte* t = texels + 4 * (((size_t)k * h + j) * w + i);
        const int odd = (i / cell + j / cell + k / cell) & 1;
        t[0] = (GLubyte)(odd ? 240 : 30);
        t[1] = (GLubyte)(odd ? 200 - 7 * k : 60 + 5 * j);
        t[2] = (GLubyte)(odd ? 20 + 9 * i : 230);
        t[3] = 255;
      }
  return texels;
}

/* texture_floor with r running from 0 to r_repeat along the depth. */
static void volume_floor(float repeat, float r_repeat) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.4, 0.4, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);
  glRotatef(23, 0, 1, 0);
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, 0), glVertex3f(-5, -1, 5);
  glTexCoord3f(repeat, 0, 0), glVertex3f(5, -1, 5);
  glTexCoord3f(repeat, repeat * 2, r_repeat), glVertex3f(5, -1, -10);
  glTexCoord3f(0, repeat * 2, r_repeat), glVertex3f(-5, -1, -10);
  glEnd();
}

static void filters(GLenum min_filter) {
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, min_filter);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.15f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_3D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  if (harness_variant(&h, "nearest") || harness_variant(&h, "trilinear") ||
      harness_variant(&h, "flat_r")) {
    level_colors(16);
    filters(harness_variant(&h, "nearest") ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
    volume_floor(1.3f, harness_variant(&h, "flat_r") ? 0.0f : 12.0f);
  }
  if (harness_variant(&h, "generate")) {
    GLubyte* texels = checker_volume(16, 16, 16, 2);
    glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    free(texels);
    filters(GL_LINEAR_MIPMAP_LINEAR);
    volume_floor(3.0f, 2.0f);
  }
  if (harness_variant(&h, "glu")) {
    GLubyte* texels = checker_volume(16, 8, 4, 2);
    gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 16, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    free(texels);
    filters(GL_LINEAR_MIPMAP_LINEAR);
    volume_floor(3.0f, 2.0f);
  }
  if (harness_variant(&h, "glu_npot")) {
    GLubyte* texels = checker_volume(12, 10, 6, 3);
    gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 12, 10, 6, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    free(texels);
    filters(GL_LINEAR_MIPMAP_LINEAR);
    volume_floor(3.0f, 2.0f);
  }
  if (harness_variant(&h, "glu_levels")) {
    GLubyte* texels = checker_volume(8, 8, 8, 1);
    gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 4,
                           texels);
    free(texels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, 1);
    filters(GL_LINEAR_MIPMAP_NEAREST);
    volume_floor(3.0f, 2.0f);
  }
  return harness_finish(&h);
}
