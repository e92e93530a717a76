/* Texture environments (spec §3.8.13, tables 3.22–3.23): GL_MODULATE,
 * GL_DECAL, GL_REPLACE, GL_BLEND and GL_ADD, one per case, each over the
 * six base formats (ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB,
 * RGBA) in columns, on smooth-shaded quads whose colour and alpha vary,
 * blended over a striped background so the fragment alpha shows; the
 * environment colour for GL_BLEND. DECAL is defined for RGB and RGBA only
 * (its other columns are left empty). The texture is a 4 x 4 gradient
 * magnified with GL_LINEAR. */
// conformance-class: filled
// conformance-case: 96x40 modulate
// conformance-case: 96x40 decal
// conformance-case: 96x40 replace
// conformance-case: 96x40 blend
// conformance-case: 96x40 add
#define GL_GLEXT_PROTOTYPES 1
#include "texture_common.h"

static const struct {
  const char* name;
  GLenum mode;
} kModes[] = {{"modulate", GL_MODULATE},
              {"decal", GL_DECAL},
              {"replace", GL_REPLACE},
              {"blend", GL_BLEND},
              {"add", GL_ADD}};
static const GLenum kFormats[6] = {GL_ALPHA,     GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                   GL_INTENSITY, GL_RGB,       GL_RGBA};

static void background(void) {
  glBegin(GL_QUADS);
  for (int i = 0; i < 8; ++i) {
    const float x = -1 + 0.25f * i;
    glColor3f(i & 1 ? 0.8f : 0.1f, 0.3f, i & 1 ? 0.2f : 0.6f);
    glVertex2f(x, -1), glVertex2f(x + 0.25f, -1), glVertex2f(x + 0.25f, 1), glVertex2f(x, 1);
  }
  glEnd();
}

static void shaded_quad(float x0, float x1) {
  glBegin(GL_QUADS);
  glColor4f(1, 0.9f, 0.2f, 1), glTexCoord2f(0, 0), glVertex2f(x0, -0.9f);
  glColor4f(0.2f, 1, 0.9f, 0.7f), glTexCoord2f(1, 0), glVertex2f(x1, -0.9f);
  glColor4f(0.9f, 0.3f, 1, 0.3f), glTexCoord2f(1, 1), glVertex2f(x1, 0.9f);
  glColor4f(0.6f, 0.6f, 0.6f, 0.8f), glTexCoord2f(0, 1), glVertex2f(x0, 0.9f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glShadeModel(GL_SMOOTH);
  background();
  GLubyte texels[4 * 4 * 4];
  texture_gradient(texels, 4, 4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const GLfloat env_color[4] = {0.2f, 0.4f, 0.9f, 0.6f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_TEXTURE_2D);
  for (size_t m = 0; m < sizeof kModes / sizeof kModes[0]; ++m) {
    if (!harness_variant(&h, kModes[m].name)) continue;
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, kModes[m].mode);
    for (int f = 0; f < 6; ++f) {
      if (kModes[m].mode == GL_DECAL && f < 4) continue;
      glTexImage2D(GL_TEXTURE_2D, 0, kFormats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      shaded_quad(-0.97f + f * (1.94f / 6), -0.97f + (f + 0.85f) * (1.94f / 6));
    }
  }
  return harness_finish(&h);
}
