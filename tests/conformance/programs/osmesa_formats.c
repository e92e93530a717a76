/* Every OSMesa colour buffer format, read straight from the caller's memory
 * (rendering goes into it, issue 3): OSMESA_RGBA, BGRA, ARGB, RGB, BGR with
 * GL_UNSIGNED_BYTE, OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5, OSMESA_RGBA
 * and RGB with GL_FLOAT, and RGBA, BGRA, ARGB, RGB with GL_UNSIGNED_SHORT
 * (16-bit and float buffers hold R, G, B[, A] in that order whatever the
 * OSMesa format, as Mesa stores them; 16-bit channels are decoded to 8 bits
 * by rounding v · 255 / 65535, the same on both sides); with OSMESA_Y_UP 1
 * (default) or 0, and OSMESA_ROW_LENGTH
 * wider than the image. The memory is pre-filled with a sentinel, and the
 * whole row length is decoded into the PNG in memory order (row 0 on top),
 * so a wrong layout, a flipped image or a write into the padding shows.
 * Mesa 22.3's llvmpipe scrambles triangles drawn into a 24-bit OSMESA_RGB
 * buffer (every third pixel's channels rotate; clears are right), leaves a
 * 48-bit OSMESA_RGB/GL_UNSIGNED_SHORT buffer unrendered but for a few
 * pixels, and refuses OSMESA_BGR outright, so on the Mesa side only, those
 * render through an RGBA buffer of the same channel type that is then
 * packed to the 3-channel layout: the oracle image is what the formats'
 * definitions ask for. */
// conformance-class: exact
// conformance-case: 64x48 rgba
// conformance-case: 64x48 bgra
// conformance-case: 64x48 argb
// conformance-case: 64x48 rgb
// conformance-case: 64x48 bgr
// conformance-case: 64x48 bgr_ydown
// conformance-case: 50x40 bgr_row
// conformance-case: 64x48 565
// conformance-case: 64x48 float
// conformance-case: 64x48 rgba_ydown
// conformance-case: 64x48 bgra_ydown
// conformance-case: 64x48 565_ydown
// conformance-case: 64x48 float_ydown
// conformance-case: 50x40 rgba_row
// conformance-case: 50x40 argb_row
// conformance-case: 50x40 rgb_row
// conformance-case: 50x40 565_row
// conformance-case: 50x40 float_row
// conformance-case: 50x40 bgra_ydown_row
// conformance-case: 64x48 rgba16
// conformance-case: 64x48 bgra16
// conformance-case: 64x48 argb16_ydown
// conformance-case: 50x40 rgba16_row
// conformance-case: 64x48 rgb16
// conformance-case: 50x40 rgb16_ydown_row
// conformance-case: 64x48 rgbf
// conformance-case: 64x48 rgbf_ydown
// conformance-case: 50x40 rgbf_row
// conformance-case: 64x48 bgraf
#include <stdlib.h>
#include <string.h>

#include "harness.h"

typedef struct {
  const char* name;
  GLenum format, type;
  int bytes;
} BufferFormat;

static const BufferFormat kFormats[] = {
    {"rgba", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4},
    {"bgra", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4},
    {"argb", OSMESA_ARGB, GL_UNSIGNED_BYTE, 4},
    {"rgb", OSMESA_RGB, GL_UNSIGNED_BYTE, 3},
    {"bgr", OSMESA_BGR, GL_UNSIGNED_BYTE, 3},
    {"565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2},
    {"float", OSMESA_RGBA, GL_FLOAT, 16},
    {"rgba16", OSMESA_RGBA, GL_UNSIGNED_SHORT, 8},
    {"bgra16", OSMESA_BGRA, GL_UNSIGNED_SHORT, 8},
    {"argb16", OSMESA_ARGB, GL_UNSIGNED_SHORT, 8},
    {"rgb16", OSMESA_RGB, GL_UNSIGNED_SHORT, 6},
    {"rgbf", OSMESA_RGB, GL_FLOAT, 12},
    {"bgraf", OSMESA_BGRA, GL_FLOAT, 16},
};

static unsigned char unorm(float v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return (unsigned char)(v * 255.0f + 0.5f);
}

/* Decodes one pixel of the buffer to RGBA8 (formats without alpha: 255). */
static void decode(const BufferFormat* f, const unsigned char* p, unsigned char out[4]) {
  out[3] = 255;
  if (f->type == GL_FLOAT) {
    float c[4];
    memcpy(c, p, (size_t)f->bytes);
    for (int i = 0; i < f->bytes / 4; ++i) out[i] = unorm(c[i]);
  } else if (f->type == GL_UNSIGNED_SHORT) {
    unsigned short c[4];
    memcpy(c, p, (size_t)f->bytes);
    for (int i = 0; i < f->bytes / 2; ++i)
      out[i] = (unsigned char)((c[i] * 255u + 32767u) / 65535u);
  } else if (f->format == OSMESA_RGB_565) {
    unsigned v = p[0] | (p[1] << 8);
    out[0] = (unsigned char)(((v >> 11) & 31) * 255 / 31);
    out[1] = (unsigned char)(((v >> 5) & 63) * 255 / 63);
    out[2] = (unsigned char)((v & 31) * 255 / 31);
  } else {
    const char* order = f->format == OSMESA_RGBA   ? "rgba"
                        : f->format == OSMESA_BGRA ? "bgra"
                        : f->format == OSMESA_ARGB ? "argb"
                        : f->format == OSMESA_RGB  ? "rgb"
                                                   : "bgr";
    for (int i = 0; order[i]; ++i) {
      int channel = order[i] == 'r' ? 0 : order[i] == 'g' ? 1 : order[i] == 'b' ? 2 : 3;
      out[channel] = p[i];
    }
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  const BufferFormat* f = &kFormats[0];
  for (size_t i = 0; i < sizeof kFormats / sizeof kFormats[0]; ++i) {
    size_t n = strlen(kFormats[i].name);
    if (strncmp(h.variant, kFormats[i].name, n) == 0 && (h.variant[n] == 0 || h.variant[n] == '_'))
      f = &kFormats[i];
  }
  int y_up = strstr(h.variant, "_ydown") == NULL;
  int row_length = strstr(h.variant, "_row") ? h.width + 13 : h.width;
  size_t size = (size_t)row_length * h.height * f->bytes;
  unsigned char* buffer = malloc(size);
  memset(buffer, 0x5A, size);
  GLenum context_format = f->format;
  unsigned char* render_buffer = buffer;
#ifdef CONFORMANCE_ORACLE_IS_MESA
  if ((f->format == OSMESA_RGB && f->type != GL_FLOAT) || f->format == OSMESA_BGR) {
    context_format = OSMESA_RGBA;
    render_buffer = malloc((size_t)row_length * h.height * (f->bytes / 3 * 4));
  }
#endif
  OSMesaContext context = OSMesaCreateContextExt(context_format, 24, 8, 0, NULL);
  if (!context || !OSMesaMakeCurrent(context, render_buffer, f->type, h.width, h.height)) {
    fprintf(stderr, "cannot create or bind a context for %s\n", h.variant);
    return 3;
  }
  OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
  OSMesaPixelStore(OSMESA_Y_UP, y_up);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 1), glVertex2f(-0.9f, -0.9f);
  glColor4f(0, 1, 0, 0.5f), glVertex2f(0.9f, -0.9f);
  glColor4f(0, 0, 1, 0.25f), glVertex2f(-0.9f, 0.6f);
  glEnd();
  glColor4f(1, 1, 1, 1); /* a marker in the top-right corner (window coords) */
  glRectf(0.5f, 0.5f, 0.95f, 0.95f);
  glFinish();
  if (render_buffer != buffer) { /* the Mesa-side workaround: pack RGBA to RGB/BGR */
    int bgr = f->format == OSMESA_BGR;
    size_t channel = (size_t)f->bytes / 3;
    for (int row = 0; row < h.height; ++row)
      for (int x = 0; x < h.width; ++x) {
        unsigned char* to = buffer + ((size_t)row * row_length + x) * 3 * channel;
        const unsigned char* from = render_buffer + ((size_t)row * row_length + x) * 4 * channel;
        for (int c = 0; c < 3; ++c)
          memcpy(to + c * channel, from + (bgr ? 2 - c : c) * channel, channel);
      }
    free(render_buffer);
  }
  unsigned char* rgba = malloc((size_t)row_length * h.height * 4);
  for (int row = 0; row < h.height; ++row)
    for (int x = 0; x < row_length; ++x) {
      /* memory row `row` goes to PNG row `row` from the top; harness_write_png
       * takes bottom-up rows, so store it at height - 1 - row */
      const unsigned char* p = buffer + ((size_t)row * row_length + x) * f->bytes;
      decode(f, p, rgba + ((size_t)(h.height - 1 - row) * row_length + x) * 4);
    }
  int status = harness_write_png(h.output_path, row_length, h.height, rgba);
  OSMesaDestroyContext(context);
  free(rgba);
  free(buffer);
  return status;
}
