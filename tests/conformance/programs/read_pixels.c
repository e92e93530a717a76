/* glReadPixels: formats (RGBA, RGB, BGRA, LUMINANCE, ALPHA, RED, GREEN,
 * BLUE, LUMINANCE_ALPHA, DEPTH_COMPONENT) and types (UNSIGNED_BYTE, FLOAT),
 * pack alignment 1/2/4/8, GL_PACK_ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS, a
 * rectangle partly outside the window (those pixels are undefined by the
 * spec: the destination is pre-filled and only inside pixels are printed),
 * and glReadBuffer(GL_FRONT/GL_BACK). A text program: each read prints its
 * packed bytes (floats with 4 decimals) so any layout difference shows. */
// conformance-class: text
// conformance-case: 16x12
// conformance-case: 33x7 odd
#include <string.h>

#include "harness.h"

static FILE* out;
static unsigned char dest[8192];

static int components(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    case GL_RGB:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    default:
      return 1;
  }
}

static void read_case(const char* name, int x, int y, int w, int h, GLenum format, GLenum type,
                      int alignment, int row_length, int skip_pixels, int skip_rows) {
  memset(dest, 0xEE, sizeof dest);
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
  glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels);
  glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
  glReadPixels(x, y, w, h, format, type, dest);
  fprintf(out, "%s: error 0x%04x\n", name, glGetError());
  int size = type == GL_FLOAT ? 4 : 1;
  int n = components(format);
  int pixels_per_row = row_length > 0 ? row_length : w;
  int row_bytes = pixels_per_row * n * size;
  row_bytes = (row_bytes + alignment - 1) / alignment * alignment;
  int total = (skip_rows + h) * row_bytes;
  if (total > (int)sizeof dest) total = sizeof dest;
  /* print every packed byte of the destination region, row by row */
  for (int r = 0; r < skip_rows + h && (r + 1) * row_bytes <= (int)sizeof dest; ++r) {
    fprintf(out, " row %d:", r);
    for (int b = 0; b < row_bytes; b += size) {
      const unsigned char* p = dest + r * row_bytes + b;
      if (size == 4) {
        float v;
        memcpy(&v, p, 4);
        if (memcmp(p, "\xEE\xEE\xEE\xEE", 4) == 0)
          fprintf(out, " --");
        else
          fprintf(out, " %.4f", v);
      } else {
        fprintf(out, " %02x", *p);
      }
    }
    fprintf(out, "\n");
  }
  (void)total;
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  glClearColor(0.1f, 0.2f, 0.3f, 0.8f); /* sums below 1: LUMINANCE does not clamp */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, h.width, 0, h.height, -1, 1);
  glEnable(GL_DEPTH_TEST);
  /* flat-coloured cells with exactly representable colours and depths */
  glColor4f(1, 0, 0, 1);
  glRectf(0, 0, 3, 2);
  glColor4ub(0, 128, 51, 102);
  glBegin(GL_QUADS);
  glVertex3f(3, 0, 0.5f), glVertex3f(6, 0, 0.5f), glVertex3f(6, 3, 0.5f), glVertex3f(3, 3, 0.5f);
  glEnd();
  glColor4ub(17, 34, 85, 0);
  glBegin(GL_QUADS);
  glVertex3f(0, 2, -0.5f), glVertex3f(3, 2, -0.5f), glVertex3f(3, 5, -0.5f),
      glVertex3f(0, 5, -0.5f);
  glEnd();
  glFinish();
  static const GLenum formats[] = {GL_RGBA, GL_RGB,   GL_BGRA, GL_LUMINANCE,      GL_ALPHA,
                                   GL_RED,  GL_GREEN, GL_BLUE, GL_LUMINANCE_ALPHA};
  static const char* names[] = {"RGBA", "RGB",   "BGRA", "LUMINANCE",      "ALPHA",
                                "RED",  "GREEN", "BLUE", "LUMINANCE_ALPHA"};
  char name[96];
  for (int i = 0; i < 9; ++i) {
    snprintf(name, sizeof name, "%s ubyte", names[i]);
    read_case(name, 1, 0, 5, 4, formats[i], GL_UNSIGNED_BYTE, 1, 0, 0, 0);
    snprintf(name, sizeof name, "%s float", names[i]);
    read_case(name, 2, 1, 3, 3, formats[i], GL_FLOAT, 4, 0, 0, 0);
  }
  for (int a = 1; a <= 8; a *= 2) {
    snprintf(name, sizeof name, "RGB ubyte alignment %d", a);
    read_case(name, 0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, a, 0, 0, 0);
    snprintf(name, sizeof name, "LUMINANCE ubyte alignment %d", a);
    read_case(name, 1, 1, 5, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, a, 0, 0, 0);
  }
  read_case("RGBA row_length 7 skip 2,1", 0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, 4, 7, 2, 1);
  read_case("RGB row_length 5 skip 1,2 align 2", 1, 0, 3, 4, GL_RGB, GL_UNSIGNED_BYTE, 2, 5, 1, 2);
  read_case("DEPTH float", 1, 0, 5, 4, GL_DEPTH_COMPONENT, GL_FLOAT, 4, 0, 0, 0);
  read_case("RGBA at the top-right corner", h.width - 3, h.height - 2, 3, 2, GL_RGBA,
            GL_UNSIGNED_BYTE, 4, 0, 0, 0);
  read_case("zero size", 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, 4, 0, 0, 0);
  glReadBuffer(GL_BACK);
  fprintf(out, "glReadBuffer(GL_BACK): error 0x%04x\n", glGetError());
  read_case("RGBA after ReadBuffer(BACK)", 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 4, 0, 0, 0);
  glReadBuffer(GL_FRONT);
  fprintf(out, "glReadBuffer(GL_FRONT): error 0x%04x\n", glGetError());
  read_case("RGBA after ReadBuffer(FRONT)", 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 4, 0, 0, 0);
  /* glGetPolygonStipple packs through the same state (§6.1.6): skip rows,
   * alignment and LSB_FIRST move and mirror the 32x32 bitmap */
  GLubyte pattern[128];
  for (int k = 0; k < 128; ++k) pattern[k] = (GLubyte)(k * 37 + 1);
  glPolygonStipple(pattern);
  memset(dest, 0xEE, sizeof dest);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 40);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 8);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glGetPolygonStipple(dest);
  fprintf(out, "glGetPolygonStipple row_length 40 skip 8,1 align 8 lsb_first: error 0x%04x\n",
          glGetError());
  for (int r = 0; r < 34; ++r) {
    fprintf(out, " row %d:", r);
    for (int b = 0; b < 8; ++b) fprintf(out, " %02x", dest[r * 8 + b]);
    fprintf(out, "\n");
  }
  fclose(out);
  harness_end(&h);
  return 0;
}
