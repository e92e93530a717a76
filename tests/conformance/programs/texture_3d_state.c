/* 3D texture state and errors (OpenGL 1.5 spec §3.8.1–3.8.2, §6.1.3–6.1.4,
 * tables 6.15–6.20): GL_MAX_3D_TEXTURE_SIZE, GL_TEXTURE_BINDING_3D, the
 * GL_TEXTURE_3D enable, the unpack and pack image height / skip images,
 * GL_TEXTURE_WRAP_R, glGetTexLevelParameter (GL_TEXTURE_DEPTH) of 3D
 * levels and of GL_PROXY_TEXTURE_3D, glGetTexImage of a 3D level with the
 * pack modes, GL_GENERATE_MIPMAP's 3D levels, the EXT_texture3D names,
 * glPushAttrib(GL_TEXTURE_BIT), display lists, and the errors of
 * glTexImage3D, glTexSubImage3D and glCopyTexSubImage3D (targets, levels,
 * borders, sizes, depth over the maximum, formats, NaN parameters, inside
 * glBegin). One line per value or check; Mesa's and Candela's outputs must
 * be identical. Left out: border texels (Gallium's Mesa strips them,
 * texture_state.c) and sizes past the texel memory (Mesa's limit is its
 * own, Candela's kMaxTextureTexels). */
// conformance-class: text
// conformance-case: 32x32
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <string.h>

#include "error_report.h"
#include "harness.h"

static void print_ints(const char* what, const GLenum* names, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    GLint v = -7;
    glGetIntegerv(names[i], &v);
    fprintf(out, "  %s 0x%04x = %d\n", what, names[i], v);
  }
  report(what);
}

static void print_level(GLenum target, GLint level) {
  static const GLenum names[] = {
      GL_TEXTURE_WIDTH,    GL_TEXTURE_HEIGHT,     GL_TEXTURE_DEPTH,          GL_TEXTURE_BORDER,
      GL_TEXTURE_RED_SIZE, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_INTERNAL_FORMAT};
  fprintf(out, "  level 0x%04x %d:", target, level);
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    GLint v = -7;
    glGetTexLevelParameteriv(target, level, names[i], &v);
    fprintf(out, " %d", v);
  }
  fprintf(out, "\n");
  report("level parameters");
}

static void limits_and_bindings(void) {
  static const GLenum names[] = {
      GL_MAX_3D_TEXTURE_SIZE, GL_TEXTURE_BINDING_3D, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
      GL_PACK_IMAGE_HEIGHT,   GL_PACK_SKIP_IMAGES,   GL_TEXTURE_BINDING_2D};
  print_ints("initial", names, sizeof names / sizeof names[0]);
  fprintf(out, "  3D enabled %d\n", glIsEnabled(GL_TEXTURE_3D));
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_3D, name);
  glEnable(GL_TEXTURE_3D);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 7);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 3);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 5);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 2);
  print_ints("after bind", names, sizeof names / sizeof names[0]);
  fprintf(out, "  3D enabled %d, is texture %d\n", glIsEnabled(GL_TEXTURE_3D), glIsTexture(name));
  CHECK(glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1));
  CHECK(glPixelStorei(GL_PACK_SKIP_IMAGES, -3));
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
  CHECK(glBindTexture(GL_TEXTURE_2D, name));
  glDisable(GL_TEXTURE_3D);
}

static void parameters(void) {
  GLint wrap = -7;
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &wrap);
  fprintf(out, "  wrap r initial 0x%x\n", wrap);
  static const GLenum modes[] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT,
                                 GL_REPEAT};
  for (size_t i = 0; i < sizeof modes / sizeof modes[0]; ++i) {
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, (GLint)modes[i]);
    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &wrap);
    fprintf(out, "  wrap r 0x%x\n", wrap);
  }
  report("wrap r");
  CHECK(glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_LINEAR));
  CHECK(glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, NAN));
  CHECK(glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, NAN));
  CHECK(glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_PRIORITY, INFINITY));
  CHECK(glTexParameteri(GL_PROXY_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT));
}

static void levels(void) {
  static GLubyte texels[16 * 8 * 4 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = (GLubyte)(i * 13 + i / 7);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 2, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_3D, 0);
  print_level(GL_TEXTURE_3D, 1);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 2, GL_LUMINANCE_ALPHA, 3, 5, 1, 0, GL_LUMINANCE_ALPHA,
                     GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_3D, 2);
  CHECK(glTexImage3DEXT(GL_TEXTURE_3D, 3, GL_ALPHA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_TEXTURE_3D, 3);
  /* The 2D levels of glGetTexLevelParameter report a depth of 1. */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  print_level(GL_TEXTURE_2D, 0);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_DEPTH, &(GLint){0}));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, -1, GL_TEXTURE_DEPTH, &(GLint){0}));
}

static void readback(void) {
  static GLubyte texels[3 * 2 * 4 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = (GLubyte)(i * 11 + 3);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 3, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  GLubyte back[512];
  memset(back, 0xEE, sizeof back);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 3);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGB, GL_UNSIGNED_BYTE, back);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  fprintf(out, "  packed:");
  for (int i = 0; i < 3 * 3 * 3 * 5; ++i) fprintf(out, " %d", back[i]);
  fprintf(out, "\n");
  report("glGetTexImage 3D");
  GLubyte sub[2 * 2 * 2 * 4];
  for (size_t i = 0; i < sizeof sub; ++i) sub[i] = (GLubyte)(200 + i);
  CHECK(glTexSubImage3DEXT(GL_TEXTURE_3D, 0, 1, 0, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub));
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  after sub image:");
  for (int i = 0; i < 3 * 2 * 4 * 4; ++i) fprintf(out, " %d", back[i]);
  fprintf(out, "\n");
  report("glTexSubImage3D");
}

static void proxies(void) {
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 64, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL));
  print_level(GL_PROXY_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL));
  print_level(GL_PROXY_TEXTURE_3D, 0);
  CHECK(
      glTexImage3D(GL_PROXY_TEXTURE_3D, 4, GL_RGB, 256, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_3D, 4);
  CHECK(
      glTexImage3D(GL_PROXY_TEXTURE_3D, 3, GL_RGB, 128, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_3D, 3);
  CHECK(
      glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB, 2048, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, 7, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(
      glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4, 4, -4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexSubImage3D(GL_PROXY_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
}

static void image_errors(void) {
  static GLubyte texels[8 * 8 * 8 * 4];
  CHECK(glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(
      glTexImage3D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, -1, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, -2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 2, GL_RGBA, 1024, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, 0, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_CLEAR, texels));
  CHECK(
      glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RED + 100, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5,
                     texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, texels));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 5, 3, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_3D, 0);
  /* Sub-image errors against the 5 x 3 x 7 level 0. */
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 4, 0, 0, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 6, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, -1, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 1, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 12, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_BITMAP, texels));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 6, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 4, 0, 0, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 1, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, -1, 1));
  CHECK(glCopyTexSubImage3DEXT(GL_TEXTURE_3D, 0, 1, 1, 3, 0, 0, 2, 2));
  CHECK_IN_BEGIN(
      glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK_IN_BEGIN(
      glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK_IN_BEGIN(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glGetTexImage(GL_TEXTURE_3D, 12, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glGetTexImage(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
}

static void generate(void) {
  static GLubyte texels[8 * 4 * 2 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = (GLubyte)(i * 29);
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_3D, name);
  glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  for (int level = 0; level <= 4; ++level) print_level(GL_TEXTURE_3D, level);
}

static void attrib_and_lists(void) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_3D, names[0]);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glPushAttrib(GL_TEXTURE_BIT);
  glEnable(GL_TEXTURE_3D);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
  glBindTexture(GL_TEXTURE_3D, names[1]);
  glPopAttrib();
  GLint binding = -7, wrap = -7;
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &binding);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &wrap);
  fprintf(out, "  after pop: binding %d (names %u %u) wrap r 0x%x enabled %d\n", binding, names[0],
          names[1], wrap, glIsEnabled(GL_TEXTURE_3D));
  report("push/pop");

  static GLubyte texels[2 * 2 * 2 * 4];
  for (size_t i = 0; i < sizeof texels; ++i) texels[i] = (GLubyte)(i * 31);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glEndList();
  report("compile");
  print_level(GL_PROXY_TEXTURE_3D, 0);
  memset(texels, 0, sizeof texels); /* the list holds its own copy */
  glCallList(list);
  report("call");
  GLubyte back[32];
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  from list:");
  for (int i = 0; i < 32; ++i) fprintf(out, " %d", back[i]);
  fprintf(out, "\n");
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  report("initial");
  limits_and_bindings();
  parameters();
  levels();
  readback();
  proxies();
  image_errors();
  generate();
  attrib_and_lists();
  fclose(out);
  harness_end(&h);
  return 0;
}
