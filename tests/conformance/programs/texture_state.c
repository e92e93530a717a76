/* Texture state and errors (spec §3.8, §6.1.3–6.1.4, tables 6.19–6.22):
 * the initial values of glGetTexParameter, glGetTexEnv, glGetTexGen and
 * glGetTexLevelParameter; texture objects (glGenTextures, glIsTexture,
 * glBindTexture to a second target, glDeleteTextures reverting the
 * binding); level parameters after glTexImage with several internal
 * formats and borders, and of the proxy targets; glTexSubImage and
 * glGetTexImage (luminance and intensity read back as RGBA); eye planes
 * under a modelview; glPushAttrib(GL_TEXTURE_BIT); display lists; every
 * error of glGetError's kind (wrong enums, levels, borders, sizes, packed
 * types, scales, glBegin) and NaN / huge values without a crash. One line
 * per value or check; Mesa's and Candela's outputs must be identical.
 * Left out: component sizes of reduced-precision formats (Mesa stores
 * GL_RGBA4 in 4 bits, Candela in 8), unit counts (Mesa has 8 units),
 * borders (Gallium's Mesa strips them: a 6 x 4 level with border 1 reads
 * back as 4 x 2 with border 0; Candela keeps them as the spec says, see its
 * gl tests) and GL_ZERO / GL_ONE combiner sources (Mesa's
 * ATI_texture_env_combine3; GL 1.5 has no such source). */
// conformance-class: text
// conformance-case: 32x32
#include <math.h>
#include <string.h>

#include "error_report.h"
#include "harness.h"

static void print_parameters(GLenum target) {
  static const GLenum names[] = {
      GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
      GL_TEXTURE_WRAP_T,     GL_TEXTURE_WRAP_R,     GL_TEXTURE_BASE_LEVEL,
      GL_TEXTURE_MAX_LEVEL,  GL_TEXTURE_RESIDENT,   GL_GENERATE_MIPMAP};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    GLint v = -7;
    glGetTexParameteriv(target, names[i], &v);
    fprintf(out, "  tex parameter 0x%04x = 0x%x\n", names[i], v);
  }
  static const GLenum floats[] = {GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_PRIORITY,
                                  GL_TEXTURE_LOD_BIAS};
  for (size_t i = 0; i < sizeof floats / sizeof floats[0]; ++i) {
    GLfloat f = -7;
    glGetTexParameterfv(target, floats[i], &f);
    fprintf(out, "  tex parameter 0x%04x = %g\n", floats[i], f);
  }
  GLfloat border[4] = {-7, -7, -7, -7};
  GLint iborder[4] = {-7, -7, -7, -7};
  glGetTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
  glGetTexParameteriv(target, GL_TEXTURE_BORDER_COLOR, iborder);
  fprintf(out, "  border %g %g %g %g / %d %d %d %d\n", border[0], border[1], border[2], border[3],
          iborder[0], iborder[1], iborder[2], iborder[3]);
  report("parameters");
}

static void print_env(void) {
  static const GLenum names[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,    GL_COMBINE_ALPHA,
                                 GL_SOURCE0_RGB,      GL_SOURCE1_RGB,    GL_SOURCE2_RGB,
                                 GL_SOURCE0_ALPHA,    GL_SOURCE1_ALPHA,  GL_SOURCE2_ALPHA,
                                 GL_OPERAND0_RGB,     GL_OPERAND1_RGB,   GL_OPERAND2_RGB,
                                 GL_OPERAND0_ALPHA,   GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA,
                                 GL_RGB_SCALE,        GL_ALPHA_SCALE};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    GLint v = -7;
    glGetTexEnviv(GL_TEXTURE_ENV, names[i], &v);
    fprintf(out, "  env 0x%04x = 0x%x\n", names[i], v);
  }
  GLfloat color[4] = {-7, -7, -7, -7}, bias = -7;
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
  fprintf(out, "  env colour %g %g %g %g, lod bias %g\n", color[0], color[1], color[2], color[3],
          bias);
  report("env");
}

static void print_texgen(void) {
  for (GLenum coord = GL_S; coord <= GL_Q; ++coord) {
    GLint mode = -7;
    GLdouble object[4] = {-7, -7, -7, -7};
    GLfloat eye[4] = {-7, -7, -7, -7};
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
    glGetTexGendv(coord, GL_OBJECT_PLANE, object);
    glGetTexGenfv(coord, GL_EYE_PLANE, eye);
    fprintf(out, "  texgen 0x%04x mode 0x%x object %g %g %g %g eye %g %g %g %g\n", coord, mode,
            object[0], object[1], object[2], object[3], eye[0], eye[1], eye[2], eye[3]);
  }
  report("texgen");
}

static void print_level(GLenum target, GLint level) {
  static const GLenum names[] = {GL_TEXTURE_WIDTH,          GL_TEXTURE_HEIGHT,
                                 GL_TEXTURE_BORDER,         GL_TEXTURE_INTERNAL_FORMAT,
                                 GL_TEXTURE_RED_SIZE,       GL_TEXTURE_ALPHA_SIZE,
                                 GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE};
  fprintf(out, "  level 0x%04x/%d:", target, level);
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    GLint v = -7;
    glGetTexLevelParameteriv(target, level, names[i], &v);
    fprintf(out, " %d", v);
  }
  fprintf(out, "\n");
  report("level parameters");
}

static void print_binding(const char* what) {
  GLint one = -7, two = -7;
  glGetIntegerv(GL_TEXTURE_BINDING_1D, &one);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &two);
  fprintf(out, "  %s: binding 1D %d 2D %d\n", what, one, two);
}

static void objects(void) {
  GLuint names[3] = {0, 0, 0};
  CHECK(glGenTextures(3, names));
  fprintf(out, "  names %u %u %u, is texture before bind %d\n", names[0], names[1], names[2],
          glIsTexture(names[0]));
  CHECK(glBindTexture(GL_TEXTURE_2D, names[0]));
  fprintf(out, "  is texture after bind %d, name 0 %d, unused 999 %d\n", glIsTexture(names[0]),
          glIsTexture(0), glIsTexture(999));
  CHECK(glBindTexture(GL_TEXTURE_1D, names[0]));
  CHECK(glBindTexture(GL_TEXTURE_1D, names[1]));
  print_binding("bound");
  CHECK(glDeleteTextures(1, names));
  print_binding("after delete");
  CHECK(glBindTexture(0x1234, names[2]));
  CHECK(glGenTextures(-1, names));
  CHECK(glDeleteTextures(-1, names));
  GLboolean resident[2] = {7, 7};
  fprintf(out, "  resident %d\n", glAreTexturesResident(1, &names[1], resident));
  report("glAreTexturesResident");
  const GLclampf priority = 0.25f;
  CHECK(glPrioritizeTextures(1, &names[1], &priority));
  GLfloat p = -7;
  glBindTexture(GL_TEXTURE_1D, names[1]);
  glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY, &p);
  fprintf(out, "  priority %g\n", p);
  CHECK(glBindTexture(GL_TEXTURE_1D, 0));
}

static void images(void) {
  static const GLint formats[] = {
      GL_RGBA,      GL_RGB,   3,      4, 1, 2, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA,
      GL_INTENSITY, GL_RGBA8, GL_RGB8};
  GLubyte texels[4 * 10 * 10];
  for (int i = 0; i < 400; ++i) texels[i] = (GLubyte)(i * 7);
  for (size_t i = 0; i < sizeof formats / sizeof formats[0]; ++i) {
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, formats[i], 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    print_level(GL_TEXTURE_2D, 0);
  }
  CHECK(glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_2D, 1);
  print_level(GL_TEXTURE_2D, 2);
  CHECK(glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  print_level(GL_TEXTURE_1D, 0);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_2D, 0);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL));
  print_level(GL_PROXY_TEXTURE_2D, 0);
  CHECK(glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  print_level(GL_PROXY_TEXTURE_1D, 0);

  /* sub-image and read-back, luminance and intensity as RGBA */
  const GLubyte two_by_two[4] = {10, 20, 30, 40};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                     two_by_two));
  const GLubyte patch = 99;
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &patch));
  GLubyte back[16];
  memset(back, 7, sizeof back);
  CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back));
  fprintf(out, " ");
  for (int i = 0; i < 16; ++i) fprintf(out, " %d", back[i]);
  fprintf(out, "\n");
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                     two_by_two));
  GLfloat fback[16];
  CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, fback));
  fprintf(out, " ");
  for (int i = 0; i < 16; ++i) fprintf(out, " %.4f", fback[i]);
  fprintf(out, "\n");
  memset(back, 7, sizeof back);
  CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, back));
  fprintf(out, "  luminance %d %d %d %d\n", back[0], back[1], back[2], back[3]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void image_errors(void) {
  GLubyte texels[4 * 8 * 8] = {0};
  CHECK(glTexImage2D(0x1234, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 40, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0x1234, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, texels));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
  CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 3));
  CHECK(glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
  CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 4, 4));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage1D(GL_TEXTURE_1D, 5, 0, 0, 0, 2));
  GLubyte back[64];
  CHECK(glGetTexImage(GL_TEXTURE_2D, 0, 0x1234, GL_UNSIGNED_BYTE, back));
  CHECK(glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back));
  CHECK(glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, back));
  CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, back));
  GLint v;
  CHECK(glGetTexLevelParameteriv(0x1234, 0, GL_TEXTURE_WIDTH, &v));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, 0x1234, &v));
}

static void parameter_errors(void) {
  const float nan = nanf("");
  CHECK(glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  CHECK(glTexParameteri(GL_TEXTURE_2D, 0x1234, GL_LINEAR));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, 1));
  CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, nan));
  CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, 1e30f));
  CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 7.0f));
  CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1e30f));
  CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.5f));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER));
  CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
  const GLfloat border[4] = {-1, 0.25f, 2, 0.5f};
  CHECK(glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border));
  const GLint iborder[4] = {0x7FFFFFFF, 0, 0x40000000, -5};
  CHECK(glTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, iborder));
  print_parameters(GL_TEXTURE_2D);
  print_parameters(GL_TEXTURE_1D);

  CHECK(glTexEnvi(0x1234, GL_TEXTURE_ENV_MODE, GL_MODULATE));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, 0x1234, GL_MODULATE));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR));
  CHECK(glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f));
  CHECK(glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, nan));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE1));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_LINEAR));
  CHECK(glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_ADD));
  CHECK(glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5f));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE));
  CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA));
  CHECK(glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f));
  const GLint icolor[4] = {0x7FFFFFFF, 0x40000000, 0, -0x40000000};
  CHECK(glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, icolor));
  CHECK(glGetTexEnviv(0x1234, GL_TEXTURE_ENV_MODE, (GLint[4]){0}));
  CHECK(glGetTexEnviv(GL_TEXTURE_ENV, 0x1234, (GLint[4]){0}));
  print_env();

  CHECK(glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
  CHECK(glTexGeni(GL_S, 0x1234, GL_OBJECT_LINEAR));
  CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
  CHECK(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
  CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
  CHECK(glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
  CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
  const GLdouble plane[4] = {1, 2, 3, 4};
  CHECK(glTexGendv(GL_R, GL_OBJECT_PLANE, plane));
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(1, 2, 3);
  glScalef(2, 2, 2);
  const GLfloat eye[4] = {1, 0, 0, 1};
  CHECK(glTexGenfv(GL_Q, GL_EYE_PLANE, eye));
  glPopMatrix();
  CHECK(glGetTexGeniv(GL_S, 0x1234, (GLint[4]){0}));
  print_texgen();
  CHECK(glActiveTexture(0x1234));
  CHECK(glActiveTexture(GL_TEXTURE1));
  GLint active = -7;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  fprintf(out, "  active texture 0x%x\n", active);
  print_env(); /* unit 1: the defaults */
  CHECK(glActiveTexture(GL_TEXTURE0));
}

static void in_begin_end(void) {
  GLubyte texel[4] = {0};
  GLuint name = 0;
  CHECK_IN_BEGIN(glBindTexture(GL_TEXTURE_2D, 0));
  CHECK_IN_BEGIN(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  CHECK_IN_BEGIN(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD));
  CHECK_IN_BEGIN(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
  CHECK_IN_BEGIN(
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel));
  CHECK_IN_BEGIN(glGenTextures(1, &name));
  CHECK_IN_BEGIN(glActiveTexture(GL_TEXTURE0));
}

static void attrib_and_lists(void) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  CHECK(glPushAttrib(GL_TEXTURE_BIT));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glActiveTexture(GL_TEXTURE1);
  CHECK(glPopAttrib());
  GLint filter = -7, mode = -7, gen = -7, active = -7;
  print_binding("after pop");
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &filter);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &gen);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  fprintf(out, "  after pop: filter 0x%x mode 0x%x gen 0x%x active 0x%x\n", filter, mode, gen,
          active);

  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEndList();
  print_binding("after compile");
  glCallList(list);
  print_binding("after call");
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &filter);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  fprintf(out, "  after call: mag filter 0x%x mode 0x%x\n", filter, mode);
  report("attrib and lists");
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  report("initial");
  print_binding("initial");
  print_parameters(GL_TEXTURE_2D);
  print_env();
  print_texgen();
  print_level(GL_TEXTURE_2D, 0);
  objects();
  images();
  image_errors();
  parameter_errors();
  in_begin_end();
  attrib_and_lists();
  fclose(out);
  harness_end(&h);
  return 0;
}
