/* The pixel transfer and pixel map state (spec 1.5 §3.6.3, tables 6.17 and
 * 6.18): glPixelTransfer of every parameter with glGet of each, the ten
 * maps set by glPixelMapfv / uiv / usv and read back by glGetPixelMapfv /
 * uiv / usv in every type (so the conversions between float and integer
 * entries show), their _SIZE queries and initial one-entry maps, the
 * errors (a size below 1 or above GL_MAX_PIXEL_MAP_TABLE, a
 * non-power-of-two index map, bad enums, calls between glBegin and glEnd,
 * the ARB_imaging parameters, which are not supported), glPushAttrib of
 * GL_PIXEL_MODE_BIT, display lists; then glReadPixels of the stencil
 * buffer in every type, with and without index shift, offset and
 * GL_MAP_STENCIL. Left out, where Mesa departs from the spec (Candela
 * follows the spec, its gl tests check it): a non-power-of-two
 * GL_PIXEL_MAP_I_TO_I, which Mesa accepts (its power-of-two check starts at
 * GL_PIXEL_MAP_S_TO_S), and glGetPixelMapuiv of the index maps (Mesa
 * converts I_TO_I entries as colours and copies the float bits of S_TO_S
 * ones), a GL_BITMAP stencil read without index shift, offset or map
 * (llvmpipe loops printing "Unsupported format/type"), glClearIndex in a
 * display list (Mesa's replays the float's bits as an integer) and
 * glIndex under glPushAttrib(GL_CURRENT_BIT) (Mesa's pending current index
 * comes back after the pop). Also the colour-index state of an RGBA context: glClearIndex,
 * glIndexMask, glIndex, glIndexPointer with their queries, attribute
 * groups and display lists. Prints one line per check; the outputs must
 * be identical. */
// conformance-class: text
// conformance-case: 16x16
#include <math.h>
#include <string.h>

#include "error_report.h"
#include "harness.h"

static const GLenum kMaps[10] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R,
                                 GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A,
                                 GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B,
                                 GL_PIXEL_MAP_A_TO_A};

static void report_maps(const char* what) {
  for (int m = 0; m < 10; ++m) {
    GLint size = -1;
    glGetIntegerv(GL_PIXEL_MAP_I_TO_I_SIZE + (GLenum)m, &size);
    GLfloat f[256];
    GLuint ui[256];
    GLushort us[256];
    memset(f, 0, sizeof f);
    memset(ui, 0, sizeof ui);
    memset(us, 0, sizeof us);
    glGetPixelMapfv(kMaps[m], f);
    glGetPixelMapuiv(kMaps[m], ui);
    glGetPixelMapusv(kMaps[m], us);
    fprintf(out, "%s: map 0x%04x size %d:", what, kMaps[m], size);
    /* glGetPixelMapuiv of the index maps: Mesa's departs from the spec (header). */
    for (int i = 0; i < size && i < 8; ++i)
      if (m < 2)
        fprintf(out, " %.6g/-/%u", f[i], us[i]);
      else
        fprintf(out, " %.6g/%u/%u", f[i], ui[i], us[i]);
    fprintf(out, "\n");
  }
  report("  after the map queries");
}

static void report_transfer(const char* what) {
  static const GLenum kNames[] = {GL_MAP_COLOR,   GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET,
                                  GL_RED_SCALE,   GL_RED_BIAS,    GL_GREEN_SCALE, GL_GREEN_BIAS,
                                  GL_BLUE_SCALE,  GL_BLUE_BIAS,   GL_ALPHA_SCALE, GL_ALPHA_BIAS,
                                  GL_DEPTH_SCALE, GL_DEPTH_BIAS};
  fprintf(out, "%s:", what);
  for (size_t i = 0; i < sizeof kNames / sizeof kNames[0]; ++i) {
    GLfloat f = -7;
    GLint n = -7;
    GLboolean b = 7;
    glGetFloatv(kNames[i], &f);
    glGetIntegerv(kNames[i], &n);
    glGetBooleanv(kNames[i], &b);
    fprintf(out, " %g/%d/%d", f, n, b);
  }
  fprintf(out, "\n");
  report("  after the transfer queries");
}

static void set_maps(void) {
  GLfloat f[8] = {0.0f, 0.25f, -0.5f, 1.5f, 0.125f, 0.999f, 3.7f, 7.2f};
  GLuint ui[4] = {0, 0x80000000u, 0xFFFFFFFFu, 12345u};
  GLushort us[2] = {0x8000, 0xFFFF};
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 8, f));
  CHECK(glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, ui));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, f));
  CHECK(glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 4, ui));
  CHECK(glPixelMapusv(GL_PIXEL_MAP_I_TO_B, 2, us));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, f + 1));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 7, f));
  CHECK(glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 3, ui));
  CHECK(glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 2, us));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, f + 3));
  report_maps("set");
  GLfloat s[3] = {2.6f, -1.0f, 300.4f};
  CHECK(glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, s));
  GLushort ius[4] = {7, 65535, 3, 0};
  CHECK(glPixelMapusv(GL_PIXEL_MAP_I_TO_I, 4, ius));
  report_maps("index maps again");
}

static void check_map_errors(void) {
  static GLfloat f[300];
  static GLuint ui[300];
  static GLushort us[300];
  for (int i = 0; i < 300; ++i) f[i] = (GLfloat)i / 300.0f;
  GLint max = 0;
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
  fprintf(out, "GL_MAX_PIXEL_MAP_TABLE %d\n", max);
  CHECK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, f));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, f));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, max + 1, f));
  CHECK(glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, max + 1, ui));
  CHECK(glPixelMapusv(GL_PIXEL_MAP_B_TO_B, max + 1, us));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, max, f));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, f));
  CHECK(glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 6, ui));
  CHECK(glPixelMapusv(GL_PIXEL_MAP_I_TO_A, 255, us));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 5, f));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_B, max, f));
  CHECK(glPixelMapfv(0x1234, 4, f));
  CHECK(glPixelMapfv(0x1234, 3, f));
  CHECK(glPixelMapfv(0x1234, 0, f));
  CHECK(glPixelMapfv(GL_PIXEL_MAP_I_TO_I_SIZE, 2, f));
  CHECK(glPixelMapuiv(GL_RED_SCALE, 2, ui));
  CHECK(glPixelMapusv(GL_PIXEL_MAP_A_TO_A + 1, 2, us));
  CHECK(glGetPixelMapfv(0x1234, f));
  CHECK(glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I_SIZE, ui));
  CHECK(glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I - 1, us));
  CHECK_IN_BEGIN(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, f));
  CHECK_IN_BEGIN(glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 2, ui));
  CHECK_IN_BEGIN(glPixelMapusv(GL_PIXEL_MAP_R_TO_R, 2, us));
  CHECK_IN_BEGIN(glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f));
  CHECK_IN_BEGIN(glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, ui));
  CHECK_IN_BEGIN(glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us));
  report_maps("after the errors");
}

static void check_transfer(void) {
  report_transfer("initial");
  CHECK(glPixelTransferi(GL_MAP_COLOR, 5));
  CHECK(glPixelTransferf(GL_MAP_STENCIL, 0.25f));
  CHECK(glPixelTransferf(GL_INDEX_SHIFT, 2.6f));
  CHECK(glPixelTransferi(GL_INDEX_OFFSET, -3));
  CHECK(glPixelTransferf(GL_RED_SCALE, 0.5f));
  CHECK(glPixelTransferf(GL_RED_BIAS, -0.25f));
  CHECK(glPixelTransferi(GL_GREEN_SCALE, 2));
  CHECK(glPixelTransferf(GL_GREEN_BIAS, 1.5f));
  CHECK(glPixelTransferf(GL_BLUE_SCALE, -1.0f));
  CHECK(glPixelTransferf(GL_BLUE_BIAS, 0.125f));
  CHECK(glPixelTransferf(GL_ALPHA_SCALE, 1000.0f));
  CHECK(glPixelTransferf(GL_ALPHA_BIAS, 0.75f));
  CHECK(glPixelTransferf(GL_DEPTH_SCALE, 0.5f));
  CHECK(glPixelTransferf(GL_DEPTH_BIAS, 0.25f));
  report_transfer("set");
  CHECK(glPixelTransferf(GL_INDEX_SHIFT, -1.4f));
  CHECK(glPixelTransferf(GL_INDEX_OFFSET, 2.5f));
  CHECK(glPixelTransferi(GL_MAP_COLOR, 0));
  report_transfer("index again");
  CHECK(glPixelTransferf(0x1234, 1.0f));
  CHECK(glPixelTransferi(GL_PIXEL_MAP_I_TO_I, 1));
  CHECK(glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, 2.0f));
  CHECK(glPixelTransferf(GL_POST_CONVOLUTION_RED_BIAS, 2.0f));
  CHECK(glPixelTransferi(GL_ZOOM_X, 2));
  CHECK_IN_BEGIN(glPixelTransferf(GL_RED_SCALE, 3.0f));
  CHECK_IN_BEGIN(glPixelTransferi(GL_INDEX_SHIFT, 3));
  report_transfer("after the errors");
}

static void check_attrib_and_lists(void) {
  GLfloat two[2] = {0.5f, 1.0f};
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferf(GL_RED_SCALE, 4.0f);
  glPixelTransferi(GL_MAP_STENCIL, 1);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, two);
  report_transfer("pushed and changed");
  report_maps("pushed and changed");
  glPopAttrib();
  report("glPopAttrib");
  report_transfer("popped");
  report_maps("popped");
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT);
  glPixelTransferf(GL_RED_SCALE, 4.0f);
  glPopAttrib();
  report_transfer("other groups popped");

  GLuint list = glGenLists(1);
  GLfloat four[4] = {1.0f, 0.75f, 0.5f, 0.25f};
  glNewList(list, GL_COMPILE);
  glPixelTransferf(GL_GREEN_BIAS, 0.375f);
  glPixelTransferi(GL_INDEX_OFFSET, 9);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, four);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 3, four); /* an error when the list runs */
  glEndList();
  report("compiled");
  report_transfer("after compiling");
  four[0] = 0.0f; /* the list holds the values of compile time */
  glCallList(list);
  report("called");
  report_transfer("after calling");
  report_maps("after calling");
  glDeleteLists(list, 1);
}

/* The stencil buffer read in every type, then with shift, offset and map. */
static void check_stencil_reads(void) {
  static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT,          GL_BITMAP};
  static const char* kTypeNames[] = {"ubyte", "byte", "ushort", "short",
                                     "uint",  "int",  "float",  "bitmap"};
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  const GLint values[4] = {1, 200, 0x7F, 0xFF};
  for (int i = 0; i < 4; ++i) {
    glScissor(i, 0, 1, 1);
    glClearStencil(values[i]);
    glClear(GL_STENCIL_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  glPixelTransferi(GL_MAP_STENCIL, 0);
  for (int pass = 0; pass < 4; ++pass) {
    if (pass == 3) {
      GLfloat map[2] = {-1.0f, 300.0f};
      glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, map);
    }
    if (pass == 1) {
      glPixelTransferi(GL_INDEX_SHIFT, 1);
      glPixelTransferi(GL_INDEX_OFFSET, -5);
    }
    if (pass == 2) {
      GLuint map[4] = {10, 20, 30, 40};
      glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, map);
      glPixelTransferi(GL_MAP_STENCIL, 1);
    }
    for (size_t t = 0; t < sizeof kTypes / sizeof kTypes[0]; ++t) {
      /* Without a transfer llvmpipe loops on GL_BITMAP (header). */
      if (pass == 0 && kTypes[t] == GL_BITMAP) continue;
      unsigned char bytes[64];
      memset(bytes, 0xAB, sizeof bytes);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, kTypes[t], bytes);
      fprintf(out, "stencil pass %d %s:", pass, kTypeNames[t]);
      for (int i = 0; i < 4; ++i) {
        switch (kTypes[t]) {
          case GL_UNSIGNED_BYTE:
            fprintf(out, " %u", bytes[i]);
            break;
          case GL_BYTE:
            fprintf(out, " %d", ((signed char*)bytes)[i]);
            break;
          case GL_UNSIGNED_SHORT:
            fprintf(out, " %u", ((GLushort*)bytes)[i]);
            break;
          case GL_SHORT:
            fprintf(out, " %d", ((GLshort*)bytes)[i]);
            break;
          case GL_UNSIGNED_INT:
            fprintf(out, " %u", ((GLuint*)bytes)[i]);
            break;
          case GL_INT:
            fprintf(out, " %d", ((GLint*)bytes)[i]);
            break;
          case GL_FLOAT:
            fprintf(out, " %g", ((GLfloat*)bytes)[i]);
            break;
          default:
            fprintf(out, " %02x", bytes[i]);
            break;
        }
      }
      fprintf(out, "\n");
      report("  glReadPixels");
    }
  }
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  glPixelTransferi(GL_MAP_STENCIL, 0);
  unsigned char bytes[64];
  CHECK(glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT_5_6_5, bytes));
  CHECK(glReadPixels(0, 0, 2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, bytes));
  CHECK(glReadPixels(0, 0, 2, 1, GL_COLOR_INDEX, GL_BITMAP, bytes));
  CHECK(glReadPixels(0, 0, 2, 1, GL_RGBA, GL_BITMAP, bytes));
  CHECK(glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_BITMAP, bytes));
  CHECK_IN_BEGIN(glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_INT, bytes));
}

static void report_index_state(const char* what) {
  GLfloat clear = -7, current = -7, raster = -7;
  GLint mask = -7, mask_float_as_int = -7, type = -7, stride = -7;
  GLfloat mask_float = -7;
  GLvoid* pointer = (GLvoid*)1;
  glGetFloatv(GL_INDEX_CLEAR_VALUE, &clear);
  glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
  glGetFloatv(GL_INDEX_WRITEMASK, &mask_float);
  mask_float_as_int = (GLint)mask_float;
  glGetFloatv(GL_CURRENT_INDEX, &current);
  glGetFloatv(GL_CURRENT_RASTER_INDEX, &raster);
  glGetIntegerv(GL_INDEX_ARRAY_TYPE, &type);
  glGetIntegerv(GL_INDEX_ARRAY_STRIDE, &stride);
  glGetPointerv(GL_INDEX_ARRAY_POINTER, &pointer);
  fprintf(out,
          "%s: clear %g mask 0x%08x (%d as float) current %g raster %g array %d type 0x%04x "
          "stride %d pointer %s\n",
          what, clear, (unsigned)mask, mask_float_as_int, current, raster,
          glIsEnabled(GL_INDEX_ARRAY), type, stride,
          pointer == NULL             ? "null"
          : pointer == (GLvoid*)kMaps ? "kMaps"
                                      : "other");
  report("  after the index queries");
}

/* Colour-index state in an RGBA context: kept, reported, saved, listed. */
static void check_index_state(void) {
  report_index_state("initial");
  CHECK(glClearIndex(3.5f));
  CHECK(glIndexMask(0xF0F0u));
  CHECK(glIndexi(7));
  CHECK(glIndexPointer(GL_SHORT, 6, kMaps));
  CHECK(glEnableClientState(GL_INDEX_ARRAY));
  report_index_state("set");
  CHECK(glIndexub(200));
  report_index_state("glIndexub");
  CHECK(glIndexd(-2.25));
  report_index_state("glIndexd");
  CHECK(glIndexPointer(GL_BYTE, 0, kMaps));
  CHECK(glIndexPointer(GL_UNSIGNED_SHORT, 0, kMaps));
  CHECK(glIndexPointer(GL_FLOAT, -1, kMaps));
  CHECK(glIndexPointer(0x1234, -1, kMaps));
  CHECK(glIndexPointer(GL_UNSIGNED_BYTE, 3, kMaps));
  CHECK(glIndexPointer(GL_DOUBLE, 0, kMaps));
  CHECK_IN_BEGIN(glClearIndex(1.0f));
  CHECK_IN_BEGIN(glIndexMask(1));
  CHECK_IN_BEGIN(glIndexf(5.0f));
  CHECK_IN_BEGIN(glIndexPointer(GL_INT, 0, kMaps));
  report_index_state("after the errors");

  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glClearIndex(-4.0f);
  glIndexMask(0);
  glIndexf(11.0f);
  report_index_state("pushed colour buffer and changed");
  glPopAttrib();
  report_index_state("popped colour buffer");
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glIndexPointer(GL_FLOAT, 4, NULL);
  glDisableClientState(GL_INDEX_ARRAY);
  report_index_state("pushed client and changed");
  glPopClientAttrib();
  report_index_state("popped client");

  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glIndexMask(0x1u);
  glIndexf(21.0f);
  glIndexPointer(GL_INT, 8, NULL); /* client state: executed, not compiled */
  glEndList();
  report_index_state("compiled");
  glCallList(list);
  report_index_state("called");
  glDeleteLists(list, 1);

  static const GLfloat interleaved[9] = {0};
  glEnableClientState(GL_INDEX_ARRAY);
  glInterleavedArrays(GL_V3F, 0, interleaved);
  report_index_state("glInterleavedArrays");
  glDisableClientState(GL_VERTEX_ARRAY);
}

/* The error of every format × type pair of glReadPixels, glDrawPixels and
 * glTexImage2D (1 × 1 images; GL_STENCIL_INDEX × GL_BITMAP is read with an
 * index offset, as llvmpipe loops on it without a transfer). */
static void check_format_type_matrix(void) {
  static const GLenum kFormats[] = {GL_COLOR_INDEX,
                                    GL_STENCIL_INDEX,
                                    GL_DEPTH_COMPONENT,
                                    GL_RED,
                                    GL_GREEN,
                                    GL_BLUE,
                                    GL_ALPHA,
                                    GL_RGB,
                                    GL_RGBA,
                                    GL_BGR,
                                    GL_BGRA,
                                    GL_LUMINANCE,
                                    GL_LUMINANCE_ALPHA};
  static const GLenum kTypes[] = {GL_BITMAP,
                                  GL_UNSIGNED_BYTE,
                                  GL_BYTE,
                                  GL_UNSIGNED_SHORT,
                                  GL_SHORT,
                                  GL_UNSIGNED_INT,
                                  GL_INT,
                                  GL_FLOAT,
                                  GL_UNSIGNED_BYTE_3_3_2,
                                  GL_UNSIGNED_BYTE_2_3_3_REV,
                                  GL_UNSIGNED_SHORT_5_6_5,
                                  GL_UNSIGNED_SHORT_5_6_5_REV,
                                  GL_UNSIGNED_SHORT_4_4_4_4,
                                  GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                  GL_UNSIGNED_SHORT_5_5_5_1,
                                  GL_UNSIGNED_SHORT_1_5_5_5_REV,
                                  GL_UNSIGNED_INT_8_8_8_8,
                                  GL_UNSIGNED_INT_8_8_8_8_REV,
                                  GL_UNSIGNED_INT_10_10_10_2,
                                  GL_UNSIGNED_INT_2_10_10_10_REV,
                                  0x1234};
  static GLubyte data[64];
  for (size_t f = 0; f < sizeof kFormats / sizeof kFormats[0]; ++f) {
    fprintf(out, "format 0x%04x read/draw/teximage:", kFormats[f]);
    for (size_t t = 0; t < sizeof kTypes / sizeof kTypes[0]; ++t) {
      const int bitmap_stencil = kFormats[f] == GL_STENCIL_INDEX && kTypes[t] == GL_BITMAP;
      if (bitmap_stencil) glPixelTransferi(GL_INDEX_OFFSET, 1);
      glReadPixels(0, 0, 1, 1, kFormats[f], kTypes[t], data);
      const GLenum read = glGetError();
      if (bitmap_stencil) glPixelTransferi(GL_INDEX_OFFSET, 0);
      glDrawPixels(0, 0, kFormats[f], kTypes[t], data);
      const GLenum draw = glGetError();
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, kFormats[f], kTypes[t], data);
      const GLenum tex = glGetError();
      fprintf(out, " %x/%x/%x", read, draw, tex);
    }
    fprintf(out, "\n");
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  report_maps("initial");
  check_transfer();
  set_maps();
  check_map_errors();
  check_attrib_and_lists();
  check_stencil_reads();
  check_index_state();
  check_format_type_matrix();
  fclose(out);
  harness_end(&h);
  return 0;
}
