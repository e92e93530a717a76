/* The exact values OSMesa colour buffers of every channel type hold and
 * give back: RGBA and BGRA with GL_UNSIGNED_SHORT (16-bit channels, R G B A
 * in memory for both), RGBA and RGB with GL_FLOAT, RGB_565, RGBA and BGRA
 * with GL_UNSIGNED_BYTE. For each: glGet(GL_RED_BITS …), the memory after a
 * whole-buffer clear, a scissored clear and a colour-masked clear (llvmpipe
 * rounds its own clear and the quad it draws for a partial clear
 * differently), after points of known colours, and glReadPixels of
 * cleared pixels into every type, for 48 clear colours (random, exact ties
 * of 8 and 16 bits, below 0 and above 1). Memory is printed as integers or
 * as the bits of the floats, so any difference in rounding shows.
 * OSMESA_RGB with GL_UNSIGNED_SHORT is left out: Mesa 22.3 accepts it but
 * renders nothing into it (osmesa_formats checks the layout). A text
 * program. */
// conformance-class: text
// conformance-case: 8x4
#include <stdint.h>
#include <string.h>

#include "harness.h"

typedef struct {
  const char* name;
  GLenum format, type;
  int bytes; /* per pixel */
} BufferKind;

static const BufferKind kKinds[] = {
    {"RGBA/UNSIGNED_SHORT", OSMESA_RGBA, GL_UNSIGNED_SHORT, 8},
    {"BGRA/UNSIGNED_SHORT", OSMESA_BGRA, GL_UNSIGNED_SHORT, 8},
    {"RGBA/FLOAT", OSMESA_RGBA, GL_FLOAT, 16},
    {"RGB/FLOAT", OSMESA_RGB, GL_FLOAT, 12},
    {"RGB_565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2},
    {"RGBA/UNSIGNED_BYTE", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4},
    {"BGRA/UNSIGNED_BYTE", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4},
};

static const struct {
  GLenum type;
  int bytes; /* for GL_RGBA */
} kReadTypes[] = {
    {GL_UNSIGNED_BYTE, 4},
    {GL_BYTE, 4},
    {GL_UNSIGNED_SHORT, 8},
    {GL_SHORT, 8},
    {GL_UNSIGNED_INT, 16},
    {GL_INT, 16},
    {GL_FLOAT, 16},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2},
    {GL_UNSIGNED_INT_8_8_8_8, 4},
    {GL_UNSIGNED_INT_10_10_10_2, 4},
};

enum { kWidth = 8, kHeight = 4 };
static unsigned char memory[kWidth * kHeight * 16];
static uint64_t seed = 12345;

static unsigned next_random(void) {
  seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  return (unsigned)(seed >> 33);
}

/* A clear colour channel: random, an exact 8- or 16-bit tie, or out of range. */
static float random_channel(void) {
  float u = (float)(next_random() % 1000000) / 1000000.0f;
  switch (next_random() % 6) {
    case 0:
      return -u;
    case 1:
      return 1.0f + u;
    case 2:
      return ((float)(next_random() % 255) + 0.5f) / 255.0f;
    case 3:
      return ((float)(next_random() % 65535) + 0.5f) / 65535.0f;
    default:
      return u;
  }
}

/* The bytes of pixel (x, y) of the buffer (y up, row length = width). */
static void print_pixel(FILE* out, const BufferKind* k, int x, int y) {
  const unsigned char* p = memory + ((size_t)y * kWidth + (size_t)x) * (size_t)k->bytes;
  if (k->type == GL_UNSIGNED_SHORT || k->type == GL_UNSIGNED_SHORT_5_6_5) {
    for (int i = 0; i < k->bytes / 2; ++i) {
      uint16_t v;
      memcpy(&v, p + 2 * i, 2);
      fprintf(out, " %u", v);
    }
  } else if (k->type == GL_FLOAT) {
    for (int i = 0; i < k->bytes / 4; ++i) {
      uint32_t v;
      memcpy(&v, p + 4 * i, 4);
      fprintf(out, " %08x", v);
    }
  } else {
    for (int i = 0; i < k->bytes; ++i) fprintf(out, " %u", p[i]);
  }
}

static void print_read_back(FILE* out, int x, int y) {
  for (size_t t = 0; t < sizeof kReadTypes / sizeof kReadTypes[0]; ++t) {
    unsigned char bytes[16];
    memset(bytes, 0, sizeof bytes);
    glReadPixels(x, y, 1, 1, GL_RGBA, kReadTypes[t].type, bytes);
    fprintf(out, " ");
    for (int i = 0; i < kReadTypes[t].bytes; ++i) fprintf(out, "%02x", bytes[i]);
  }
  unsigned char luminance;
  glReadPixels(x, y, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &luminance);
  fprintf(out, " L%u\n", luminance);
}

static void exercise(FILE* out, const BufferKind* k) {
  OSMesaContext context = OSMesaCreateContextExt(k->format, 16, 0, 0, NULL);
  memset(memory, 0x5A, sizeof memory);
  if (!context || !OSMesaMakeCurrent(context, memory, k->type, kWidth, kHeight)) {
    fprintf(out, "%s: refused\n", k->name);
    if (context) OSMesaDestroyContext(context);
    return;
  }
  GLint bits[4];
  glGetIntegerv(GL_RED_BITS, &bits[0]);
  glGetIntegerv(GL_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_BLUE_BITS, &bits[2]);
  glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
  fprintf(out, "%s: bits %d %d %d %d\n", k->name, bits[0], bits[1], bits[2], bits[3]);

  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 2, 1);
  glClearColor(0.3f, 0.6f, 0.9f, 0.7f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(0.7f, 0.0f, 0.55f, 0.15f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kWidth, 0, kHeight, -1, 1);
  static const float colors[4][4] = {{1, 0, 0, 1},
                                     {0.3f, 0.6f, 0.9f, 0.7f},
                                     {0.5f, 0.25f, 0.125f, 0.0625f},
                                     {0.01f, 0.99f, 0.333f, 0.667f}};
  glBegin(GL_POINTS);
  for (int i = 0; i < 4; ++i) {
    glColor4fv(colors[i]);
    glVertex2f(2.5f + (float)i, 2.5f);
  }
  glEnd();
  glFinish();
  fprintf(out, "  masked clear over scissored clear:");
  print_pixel(out, k, 0, 0);
  fprintf(out, "\n  masked clear over whole clear:");
  print_pixel(out, k, 5, 1);
  fprintf(out, "\n  points:");
  for (int i = 0; i < 4; ++i) print_pixel(out, k, 2 + i, 2);
  fprintf(out, "\n  read back of the masked pixel:");
  print_read_back(out, 0, 0);
  for (int n = 0; n < 48; ++n) {
    float c[4];
    for (int i = 0; i < 4; ++i) c[i] = random_channel();
    glClearColor(c[0], c[1], c[2], c[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    fprintf(out, "  clear %.9g %.9g %.9g %.9g:", c[0], c[1], c[2], c[3]);
    print_pixel(out, k, 3, 1);
    fprintf(out, "; read");
    print_read_back(out, 3, 1);
  }
  fprintf(out, "  err 0x%04x\n", glGetError());
  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(context);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  FILE* out = harness_open_text(&h);
  for (size_t k = 0; k < sizeof kKinds / sizeof kKinds[0]; ++k) exercise(out, &kKinds[k]);
  fclose(out);
  return 0;
}
