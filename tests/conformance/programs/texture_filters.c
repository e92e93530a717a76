/* Texture filters (spec §3.8.8–3.8.9): GL_NEAREST and GL_LINEAR at
 * magnification (an 8 x 8 gradient over most of the window, a rotated
 * quad so texel edges cross pixels at an angle), and every minification
 * filter (NEAREST, LINEAR and the four mipmap modes) on a perspective
 * floor whose checker levels have one colour each, so the level choice and
 * the blend between levels show. The texture is RGBA8 from
 * GL_UNSIGNED_BYTE, with GL_REPEAT wraps. */
// conformance-class: filled
// conformance-case: 64x64 mag_nearest
// conformance-case: 64x64 mag_linear
// conformance-case: 96x72 nearest
// conformance-case: 96x72 linear
// conformance-case: 96x72 nearest_mipmap_nearest
// conformance-case: 96x72 linear_mipmap_nearest
// conformance-case: 96x72 nearest_mipmap_linear
// conformance-case: 96x72 linear_mipmap_linear
#include <stdlib.h>

#include "texture_common.h"

static const struct {
  const char* name;
  GLenum filter;
} kMinFilters[] = {
    {"nearest", GL_NEAREST},
    {"linear", GL_LINEAR},
    {"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
    {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
};

static void magnification(GLenum filter) {
  GLubyte texels[4 * 8 * 8];
  texture_gradient(texels, 8, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glRotatef(17, 0, 0, 1);
  texture_quad(-0.8f, -0.8f, 0.8f, 0.8f, 0.05f, 0.1f, 0.95f, 1.9f);
}

static void minification(GLenum filter) {
  texture_level_colors(64);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  texture_floor(3);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  if (harness_variant(&h, "mag_nearest")) magnification(GL_NEAREST);
  if (harness_variant(&h, "mag_linear")) magnification(GL_LINEAR);
  for (size_t i = 0; i < sizeof kMinFilters / sizeof kMinFilters[0]; ++i)
    if (harness_variant(&h, kMinFilters[i].name)) minification(kMinFilters[i].filter);
  return harness_finish(&h);
}
