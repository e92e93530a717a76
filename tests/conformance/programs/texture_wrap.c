/* Texture wrap modes (spec §3.8.7): GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
 * GL_CLAMP_TO_BORDER and GL_MIRRORED_REPEAT, one per case, on quads whose
 * coordinates run from -1.3 to 2.3 so every side of the texture shows; a
 * 4 x 4 texture of distinct texels, GL_NEAREST on the left quad, GL_LINEAR
 * on the right (GL_CLAMP and CLAMP_TO_BORDER blend with the border colour
 * there), a different mode on s and t in the "mixed" case, and a rotated
 * view in "rotated". Left out: border texels (glTexImage's border = 1):
 * Gallium's Mesa strips them and samples the border colour instead, where
 * the spec samples the border texels; Candela's gl tests check them. */
// conformance-class: filled
// conformance-case: 96x48 repeat
// conformance-case: 96x48 clamp
// conformance-case: 96x48 clamp_to_edge
// conformance-case: 96x48 clamp_to_border
// conformance-case: 96x48 mirrored_repeat
// conformance-case: 96x48 mixed
// conformance-case: 96x48 rotated
#define GL_GLEXT_PROTOTYPES 1
#include "texture_common.h"

static const struct {
  const char* name;
  GLenum s, t;
} kCases[] = {
    {"repeat", GL_REPEAT, GL_REPEAT},
    {"clamp", GL_CLAMP, GL_CLAMP},
    {"clamp_to_edge", GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE},
    {"clamp_to_border", GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER},
    {"mirrored_repeat", GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT},
    {"mixed", GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE},
    {"rotated", GL_REPEAT, GL_CLAMP},
};

static void make_texture(GLuint name, GLenum filter, GLenum wrap_s, GLenum wrap_t) {
  static const GLubyte texels[4 * 16] = {
      250, 30, 30,  255, 30,  220, 40,  255, 40,  60,  240, 255, 240, 230, 40,  255,
      200, 40, 210, 255, 40,  210, 210, 255, 120, 120, 120, 255, 250, 140, 20,  255,
      20,  20, 20,  255, 250, 250, 250, 255, 140, 60,  20,  255, 60,  140, 60,  255,
      100, 20, 160, 255, 220, 180, 180, 255, 30,  90,  160, 255, 180, 240, 120, 255};
  static const GLfloat border[4] = {0.9f, 0.8f, 0.1f, 1};
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.15f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  GLuint names[2];
  glGenTextures(2, names);
  for (size_t i = 0; i < sizeof kCases / sizeof kCases[0]; ++i) {
    if (!harness_variant(&h, kCases[i].name)) continue;
    make_texture(names[0], GL_NEAREST, kCases[i].s, kCases[i].t);
    make_texture(names[1], GL_LINEAR, kCases[i].s, kCases[i].t);
    if (harness_variant(&h, "rotated")) glRotatef(9, 0, 0, 1);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    texture_quad(-0.97f, -0.93f, -0.03f, 0.95f, -1.3f, -1.3f, 2.3f, 2.3f);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    texture_quad(0.03f, -0.93f, 0.97f, 0.95f, -1.3f, -1.3f, 2.3f, 2.3f);
  }
  return harness_finish(&h);
}
