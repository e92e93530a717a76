/* The OSMesa API itself: OSMesaGetCurrentContext, OSMesaGetIntegerv
 * (width, height, format, type, row length, y up), OSMesaGetColorBuffer
 * (returns the caller's memory), OSMesaGetDepthBuffer (size), OSMesaGetProc
 * Address (a known entry point is found, a made-up one is not),
 * OSMesaCreateContextAttribs, releasing the current context, a second
 * context current in turn, and re-binding a context to a smaller buffer
 * (the viewport is set only by the first MakeCurrent). A text program. */
// conformance-class: text
// conformance-case: 24x16
#include <stdlib.h>

#include "harness.h"

static FILE* out;

static void integers(const char* when) {
  static const GLint names[] = {OSMESA_WIDTH, OSMESA_HEIGHT,     OSMESA_FORMAT,
                                OSMESA_TYPE,  OSMESA_ROW_LENGTH, OSMESA_Y_UP};
  fprintf(out, "%s: OSMesaGetIntegerv width height format type row_length y_up =", when);
  for (int k = 0; k < 6; ++k) {
    GLint v = -7;
    OSMesaGetIntegerv(names[k], &v);
    fprintf(out, " %d", v);
  }
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  fprintf(out, "; viewport %d %d %d %d; err 0x%04x\n", viewport[0], viewport[1], viewport[2],
          viewport[3], glGetError());
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  fprintf(out, "current is ours: %d\n", OSMesaGetCurrentContext() == h.context);
  integers("first context");
  GLint w = -1, hh = -1, format = -1, z_bytes = -1;
  void* buffer = NULL;
  GLboolean ok = OSMesaGetColorBuffer(h.context, &w, &hh, &format, &buffer);
  fprintf(out, "OSMesaGetColorBuffer: %d %d %d format 0x%x ours %d\n", ok, w, hh, format,
          buffer == h.buffer);
  w = hh = -1;
  ok = OSMesaGetDepthBuffer(h.context, &w, &hh, &z_bytes, &buffer);
  fprintf(out, "OSMesaGetDepthBuffer: %d %d %d non-null %d\n", ok, w, hh, buffer != NULL);
  fprintf(out, "OSMesaGetProcAddress(glBegin) found: %d\n",
          OSMesaGetProcAddress("glBegin") != NULL);
  fprintf(out, "OSMesaGetProcAddress(glDrawRangeElements) found: %d\n",
          OSMesaGetProcAddress("glDrawRangeElements") != NULL);
  fprintf(out, "OSMesaGetProcAddress(notAFunction) found: %d\n",
          OSMesaGetProcAddress("notAFunction") != NULL);
  fprintf(out, "OSMesaGetProcAddress(OSMesaMakeCurrent) found: %d\n",
          OSMesaGetProcAddress("OSMesaMakeCurrent") != NULL);

  OSMesaPixelStore(OSMESA_ROW_LENGTH, h.width + 3);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  integers("after OSMesaPixelStore(ROW_LENGTH, w+3), (Y_UP, 0)");

  static const int attribs[] = {OSMESA_FORMAT,
                                OSMESA_BGRA,
                                OSMESA_DEPTH_BITS,
                                16,
                                OSMESA_STENCIL_BITS,
                                0,
                                OSMESA_PROFILE,
                                OSMESA_COMPAT_PROFILE,
                                0};
  OSMesaContext second = OSMesaCreateContextAttribs(attribs, NULL);
  fprintf(out, "OSMesaCreateContextAttribs(BGRA): %d\n", second != NULL);
  unsigned char* small = calloc(8 * 6, 4);
  ok = OSMesaMakeCurrent(second, small, GL_UNSIGNED_BYTE, 8, 6);
  fprintf(out, "MakeCurrent(second, 8x6): %d current is second: %d\n", ok,
          OSMesaGetCurrentContext() == second);
  integers("second context");
  GLint depth_bits = -1;
  glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  fprintf(out, "second context depth bits %d\n", depth_bits);

  ok = OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, h.width, h.height);
  integers("first context again (its state kept)");
  unsigned char* smaller = calloc(5 * 4, 4);
  ok = OSMesaMakeCurrent(h.context, smaller, GL_UNSIGNED_BYTE, 5, 4);
  fprintf(out, "MakeCurrent(first, 5x4): %d\n", ok);
  integers("first context on a 5x4 buffer");
  ok = OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, h.width, h.height);
  ok = OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, 0, h.height);
  fprintf(out, "MakeCurrent with width 0: %d\n", ok);
  ok = OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, h.width, h.height);
  OSMesaDestroyContext(second);
  fprintf(out, "current after destroying the other: first %d\n",
          OSMesaGetCurrentContext() == h.context);
  /* which (format, type) pairs each side accepts; BGR is left out: Mesa 22.3
   * refuses it, a limitation of Mesa's, not a behaviour to copy */
  static const struct {
    const char* name;
    GLenum format, type;
  } kPairs[] = {{"RGBA/UNSIGNED_BYTE", OSMESA_RGBA, GL_UNSIGNED_BYTE},
                {"BGRA/UNSIGNED_BYTE", OSMESA_BGRA, GL_UNSIGNED_BYTE},
                {"ARGB/UNSIGNED_BYTE", OSMESA_ARGB, GL_UNSIGNED_BYTE},
                {"RGB/UNSIGNED_BYTE", OSMESA_RGB, GL_UNSIGNED_BYTE},
                {"RGB_565/UNSIGNED_SHORT_5_6_5", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5},
                {"RGBA/FLOAT", OSMESA_RGBA, GL_FLOAT},
                {"RGBA/UNSIGNED_SHORT", OSMESA_RGBA, GL_UNSIGNED_SHORT},
                {"RGB/FLOAT", OSMESA_RGB, GL_FLOAT}};
  static float memory[16 * 16 * 4];
  for (size_t k = 0; k < sizeof kPairs / sizeof kPairs[0]; ++k) {
    OSMesaContext c = OSMesaCreateContextExt(kPairs[k].format, 16, 0, 0, NULL);
    int bound = c && OSMesaMakeCurrent(c, memory, kPairs[k].type, 16, 16);
    fprintf(out, "format %s: create %d make current %d\n", kPairs[k].name, c != NULL, bound);
    if (c) OSMesaDestroyContext(c);
  }
  ok = OSMesaMakeCurrent(h.context, h.buffer, GL_UNSIGNED_BYTE, h.width, h.height);
  fprintf(out, "final err 0x%04x\n", glGetError());
  fclose(out);
  harness_end(&h);
  free(small);
  free(smaller);
  return 0;
}
