/* GL_COMBINE (GL 1.3 §3.8.13, tables 3.24–3.26; GL 1.4's crossbar): each
 * combiner function for RGB (REPLACE, MODULATE, ADD, ADD_SIGNED,
 * INTERPOLATE, SUBTRACT, DOT3_RGB, DOT3_RGBA) with a different function
 * for alpha, in columns; sources TEXTURE, PRIMARY_COLOR, CONSTANT and
 * PREVIOUS with every operand, RGB_SCALE 2 and ALPHA_SCALE 4
 * ("operands"); two units, the second reading GL_TEXTURE0 through the
 * crossbar ("crossbar"). Smooth-shaded quads, blended over a background. */
// conformance-class: filled
// conformance-case: 128x32 functions
// conformance-case: 96x32 operands
// conformance-case: 64x32 crossbar
#define GL_GLEXT_PROTOTYPES 1
#include "texture_common.h"

static void shaded_quad(float x0, float x1) {
  glBegin(GL_QUADS);
  glColor4f(1, 0.8f, 0.2f, 1), glMultiTexCoord2f(GL_TEXTURE0, 0, 0),
      glMultiTexCoord2f(GL_TEXTURE1, 0, 0), glVertex2f(x0, -0.9f);
  glColor4f(0.2f, 0.9f, 0.7f, 0.6f), glMultiTexCoord2f(GL_TEXTURE0, 1, 0),
      glMultiTexCoord2f(GL_TEXTURE1, 1, 0), glVertex2f(x1, -0.9f);
  glColor4f(0.7f, 0.3f, 0.9f, 0.3f), glMultiTexCoord2f(GL_TEXTURE0, 1, 1),
      glMultiTexCoord2f(GL_TEXTURE1, 1, 1), glVertex2f(x1, 0.9f);
  glColor4f(0.5f, 0.5f, 0.6f, 0.8f), glMultiTexCoord2f(GL_TEXTURE0, 0, 1),
      glMultiTexCoord2f(GL_TEXTURE1, 0, 1), glVertex2f(x0, 0.9f);
  glEnd();
}

static void texture(GLuint name, int seed) {
  GLubyte texels[4 * 4 * 4];
  texture_gradient(texels, 4, 4);
  for (int i = 0; i < 64; i += 4) texels[i + seed % 3] = (GLubyte)(255 - texels[i + seed % 3]);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_2D);
}

static void combine(GLenum rgb, GLenum alpha) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.3f, 0.2f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  GLuint names[2];
  glGenTextures(2, names);
  texture(names[0], 0);
  const GLfloat constant[4] = {0.3f, 0.6f, 0.9f, 0.45f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
  if (harness_variant(&h, "functions")) {
    static const GLenum rgb[8] = {GL_REPLACE,     GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                                  GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    static const GLenum alpha[8] = {GL_MODULATE, GL_ADD,     GL_ADD_SIGNED, GL_INTERPOLATE,
                                    GL_SUBTRACT, GL_REPLACE, GL_MODULATE,   GL_ADD};
    for (int i = 0; i < 8; ++i) {
      combine(rgb[i], alpha[i]);
      shaded_quad(-0.98f + 0.245f * i, -0.98f + 0.245f * i + 0.21f);
    }
  }
  if (harness_variant(&h, "operands")) {
    static const GLenum operands[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                       GL_ONE_MINUS_SRC_ALPHA};
    combine(GL_INTERPOLATE, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_PREVIOUS);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4);
    for (int i = 0; i < 6; ++i) {
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, operands[i % 4]);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, operands[(i + 1) % 4]);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, operands[(i + 2) % 4]);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, operands[2 + i % 2]);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, operands[2 + (i + 1) % 2]);
      if (i == 3) glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
      shaded_quad(-0.98f + 0.327f * i, -0.98f + 0.327f * i + 0.29f);
    }
  }
  if (harness_variant(&h, "crossbar")) {
    combine(GL_MODULATE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    texture(names[1], 1);
    combine(GL_INTERPOLATE, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PREVIOUS);
    shaded_quad(-0.95f, -0.05f);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT);
    shaded_quad(0.05f, 0.95f);
  }
  return harness_finish(&h);
}
