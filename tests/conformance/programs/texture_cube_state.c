/* Cube-map and compressed-texture state and errors (GL 1.3; spec §3.8.1,
 * §3.8.3, §3.8.6, §3.8.10, §6.1.3–6.1.4). Cube maps: the binding, the
 * enable, glTexParameter on GL_TEXTURE_CUBE_MAP, images on each face and
 * their level parameters, glGetTexImage of a face, GL_PROXY_TEXTURE_CUBE_MAP,
 * GL_GENERATE_MIPMAP on one face, glTexSubImage2D / glCopyTexImage2D /
 * glCopyTexSubImage2D on faces, glPushAttrib(GL_TEXTURE_BIT), display lists,
 * and the errors (non-square faces, GL_TEXTURE_CUBE_MAP as an image target,
 * a face as a 1D target, sub-images of unspecified faces, queries of
 * GL_TEXTURE_CUBE_MAP). Compression: GL_TEXTURE_COMPRESSION_HINT (glHint,
 * glGet, GL_HINT_BIT), the generic compressed internal formats accepted by
 * glTexImage2D, and the errors of glCompressedTex* and
 * glGetCompressedTexImage (and their ARB names) for formats neither
 * implementation supports, bad targets and glBegin. Left out, where
 * Mesa's llvmpipe differs because it does compress (it supports S3TC, RGTC
 * …, the spec lets Candela support none): GL_NUM_COMPRESSED_TEXTURE_FORMATS,
 * GL_COMPRESSED_TEXTURE_FORMATS, and GL_TEXTURE_COMPRESSED /
 * GL_TEXTURE_INTERNAL_FORMAT / GL_TEXTURE_COMPRESSED_IMAGE_SIZE of an
 * image of a generic compressed format (Candela's answers, the base format
 * and an uncompressed image, are in its gl tests); the exact
 * GL_MAX_CUBE_MAP_TEXTURE_SIZE (printed as at least 1024); and
 * GL_GENERATE_MIPMAP set while some faces are empty (Mesa 22 regenerates
 * every face of the cube and crashes on the empty ones; the spec makes each
 * face its own mipmap array, as Candela does). */
// conformance-class: text
// conformance-case: 32x32
#define GL_GLEXT_PROTOTYPES 1
#include <stdlib.h>
#include <string.h>

#include "error_report.h"
#include "harness.h"

static GLubyte pixels[16 * 16 * 4];

static void fill(int size, int seed) {
  for (int i = 0; i < size * size; ++i) {
    pixels[4 * i] = (GLubyte)(seed * 40 + i);
    pixels[4 * i + 1] = (GLubyte)(seed * 13 + 3 * i);
    pixels[4 * i + 2] = (GLubyte)(255 - seed * 20 - i);
    pixels[4 * i + 3] = (GLubyte)(200 + seed);
  }
}

static void print_level(GLenum target, GLint level) {
  static const GLenum names[] = {GL_TEXTURE_WIDTH,    GL_TEXTURE_HEIGHT,
                                 GL_TEXTURE_BORDER,   GL_TEXTURE_INTERNAL_FORMAT,
                                 GL_TEXTURE_RED_SIZE, GL_TEXTURE_ALPHA_SIZE};
  fprintf(out, "  level 0x%04x %d:", target, level);
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    GLint v = -7;
    glGetTexLevelParameteriv(target, level, names[i], &v);
    fprintf(out, " %d", v);
  }
  fprintf(out, "\n");
  report("level parameters");
}

static void print_binding(const char* when) {
  GLint binding = -7;
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &binding);
  fprintf(out, "%s: cube binding %d enabled %d\n", when, binding, glIsEnabled(GL_TEXTURE_CUBE_MAP));
}

static void cube_state(void) {
  GLint max = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &max);
  fprintf(out, "max cube map size >= 1024: %d\n", max >= 1024);
  print_binding("initial");
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
  glEnable(GL_TEXTURE_CUBE_MAP);
  print_binding("bound");
  report("bind cube map");
  CHECK(glBindTexture(GL_TEXTURE_2D, names[0]));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
  GLint v = -7, wrap = -7;
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &v);
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &wrap);
  fprintf(out, "  cube min filter 0x%x wrap r 0x%x\n", v, wrap);
  for (int face = 0; face < 6; ++face) {
    fill(8, face);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, face == 2 ? GL_RGB8 : GL_RGBA, 8, 8, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    report("face image");
  }
  for (int face = 0; face < 6; ++face) print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0);
  print_level(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 1);
  GLubyte back[8 * 8 * 4];
  memset(back, 0, sizeof back);
  glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  -Z texels: %d %d %d %d / %d %d %d %d\n", back[0], back[1], back[2], back[3],
          back[252], back[253], back[254], back[255]);
  glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  +Y texel alpha (RGB8): %d\n", back[3]);
  report("get face image");
  fill(4, 9);
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                        pixels));
  glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  +X after sub image: %d %d\n", back[4 * (2 * 8 + 2)], back[4 * (5 * 8 + 5) + 1]);
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, 1, 1, 0, 0, 2, 2));
  glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  -X after copy: %d %d %d\n", back[4 * 9], back[4 * 9 + 1], back[4 * 9 + 2]);
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 1, GL_RGBA, 0, 0, 4, 4, 0));
  print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 1);
  /* GL_GENERATE_MIPMAP builds each face's chain from its base. */
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[1]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
  for (int face = 0; face < 6; ++face) {
    fill(16, 3 + face);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 16, 16, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, pixels);
    report("face image, generated mipmaps");
  }
  print_level(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 2);
  print_level(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 4);
  print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1);
  glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 3, GL_RGBA, GL_UNSIGNED_BYTE, back);
  fprintf(out, "  +Z level 3 texel: %d %d %d %d\n", back[0], back[1], back[2], back[3]);
  /* Proxies. */
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL));
  print_level(GL_PROXY_TEXTURE_CUBE_MAP, 0);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_CUBE_MAP, 0);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 1, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL));
  print_level(GL_PROXY_TEXTURE_CUBE_MAP, 1);
  /* glPushAttrib(GL_TEXTURE_BIT) saves the binding, the enable and the
   * bound object's parameters. */
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
  glPushAttrib(GL_TEXTURE_BIT);
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[1]);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_CUBE_MAP, names[1]);
  print_binding("pushed, changed");
  glPopAttrib();
  print_binding("popped");
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &v);
  fprintf(out, "  popped min filter 0x%x\n", v);
  report("attrib");
  /* A display list holds the face image. */
  GLuint list = glGenLists(1);
  fill(2, 5);
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 3, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               pixels);
  glEndList();
  print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 3);
  glCallList(list);
  print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 3);
  glDeleteLists(list, 1);
  glDeleteTextures(2, names);
  print_binding("deleted");
}

static void cube_errors(void) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  fill(8, 1);
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z + 1, 0, GL_RGBA, 8, 8, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, pixels));
  CHECK(glTexImage1D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, -1, GL_RGBA, 8, 8, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, pixels));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE,
                        pixels));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 0, 0, 8, 6, 0));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 8, 8, 0));
  CHECK(glCopyTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 8, 8, 0));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, 0, 0, 0, 0, 2, 2));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 6, 6, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                        pixels));
  GLint v = -7;
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_WIDTH, &v));
  fprintf(out, "  width %d\n", v);
  GLubyte back[8 * 8 * 4];
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, back));
  CHECK(glGetTexImage(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, back));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, -8, -8, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, pixels));
  CHECK_IN_BEGIN(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 8, 0, GL_RGBA,
                              GL_UNSIGNED_BYTE, pixels));
  /* A complete mipmapped cube map drawn with degenerate directions: zero,
   * NaN, infinite and huge (s, t, r), q = 0; no error, no crash. */
  for (int face = 0; face < 6; ++face)
    for (int level = 0, size = 8; size >= 1; ++level, size /= 2)
      glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, GL_RGBA, size, size, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, pixels);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glEnable(GL_TEXTURE_CUBE_MAP);
  const float nan = strtof("nan", NULL), inf = strtof("inf", NULL);
  glBegin(GL_TRIANGLES);
  glTexCoord3f(0, 0, 0), glVertex2f(-1, -1);
  glTexCoord3f(nan, 1, 0), glVertex2f(1, -1);
  glTexCoord3f(inf, -inf, 1e30f), glVertex2f(0, 1);
  glTexCoord4f(1, 2, 3, 0), glVertex2f(-1, 1);
  glTexCoord4f(-1e-30f, 1e-30f, 0, 1), glVertex2f(1, 1);
  glTexCoord3f(1, 1, 1), glVertex2f(0, -1);
  glEnd();
  glFinish();
  report("degenerate directions drawn");
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDeleteTextures(1, &name);
}

static void compression(void) {
  GLint v = -7;
  glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
  fprintf(out, "compression hint 0x%x\n", v);
  CHECK(glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST));
  glPushAttrib(GL_HINT_BIT);
  CHECK(glHint(GL_TEXTURE_COMPRESSION_HINT, GL_FASTEST));
  glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
  fprintf(out, "  pushed, set: 0x%x\n", v);
  glPopAttrib();
  glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
  fprintf(out, "  popped: 0x%x\n", v);
  CHECK(glHint(GL_TEXTURE_COMPRESSION_HINT, GL_RGBA));
  static const GLenum generic[] = {
      GL_COMPRESSED_ALPHA,     GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
      GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB,       GL_COMPRESSED_RGBA};
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  fill(8, 2);
  for (size_t i = 0; i < sizeof generic / sizeof generic[0]; ++i) {
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)generic[i], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    GLint w = -7;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    fprintf(out, "  generic 0x%04x: width %d\n", generic[i], w);
    report("generic compressed format");
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v);
  fprintf(out, "  GL_RGBA compressed %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v));
  static const GLubyte data[64] = {0};
  GLubyte back[64];
  CHECK(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGB, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, 16, data));
  CHECK(glCompressedTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 0x1234, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_COMPRESSED_RGBA, 4, 4, 4, 0, 16, data));
  CHECK(glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, 16, data));
  CHECK(glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_RGBA, 16, data));
  CHECK(glGetCompressedTexImage(GL_TEXTURE_2D, 3, back));
  CHECK(glCompressedTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage1D(GL_TEXTURE_2D, 0, 0, 4, GL_RGBA, 16, data));
  CHECK(glCompressedTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, 16, data));
  CHECK(glGetCompressedTexImage(GL_TEXTURE_2D, 0, back));
  CHECK(glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, back));
  CHECK(glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, back));
  CHECK(glGetCompressedTexImage(GL_TEXTURE_2D, -1, back));
  CHECK(glGetCompressedTexImage(0x1234, 0, back));
  CHECK(glCompressedTexImage2DARB(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data));
  CHECK(glCompressedTexSubImage2DARB(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK(glGetCompressedTexImageARB(GL_TEXTURE_2D, 0, back));
  CHECK(glGetCompressedTexImageARB(GL_TEXTURE_1D, 0, back));
  CHECK_IN_BEGIN(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data));
  CHECK_IN_BEGIN(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, data));
  CHECK_IN_BEGIN(glGetCompressedTexImage(GL_TEXTURE_2D, 0, back));
  /* Compiled into a list, the error comes when the list runs. */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data);
  glEndList();
  report("compile compressed image");
  CHECK(glCallList(list));
  glDeleteLists(list, 1);
  glDeleteTextures(1, &name);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  setvbuf(out, NULL, _IONBF, 0); /* all lines written before any crash */
  report("initial");
  cube_state();
  cube_errors();
  compression();
  fclose(out);
  harness_end(&h);
  return 0;
}
